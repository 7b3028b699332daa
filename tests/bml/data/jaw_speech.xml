<?xml version="1.0" encoding="UTF-8"?>
<!-- Two sentences: the jaw opens while the voice sounds and closes in the pause between them. -->
<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ava">
  <speech id="s1"><text>Hello there. My name is Ava.</text></speech>
</bml>
