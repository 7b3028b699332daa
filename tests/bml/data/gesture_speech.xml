<?xml version="1.0" encoding="UTF-8"?>
<!-- Gestures aligned to speech sync points: a beat on "this", a point at the
     table on "there"; the beat's preparation starts before the speech. -->
<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ava">
  <speech id="s1"><text><sync id="w0"/>This <sync id="w1"/>one goes over <sync id="w4"/>there.</text></speech>
  <gesture id="g1" lexeme="BEAT" mode="RIGHT_HAND" stroke="s1:w0"/>
  <pointing id="p1" target="table" mode="LEFT_HAND" stroke="s1:w4"/>
</bml>
