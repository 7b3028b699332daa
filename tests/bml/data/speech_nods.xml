<?xml version="1.0" encoding="UTF-8"?>
<!-- Speech with sync-timed nods: each nod's stroke lands on a word. -->
<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ava">
  <speech id="s1">
    <text>Hello there, <sync id="tm1"/> I am Ava, and this one, over here, <sync id="tm2"/> is my room.</text>
  </speech>
  <head id="h1" lexeme="NOD" stroke="s1:tm1"/>
  <head id="h2" lexeme="NOD" repetition="2" amount="0.8" stroke="s1:tm2"/>
</bml>
