<!-- Behaviours tied to a walk's end wait for the measured arrival. -->
<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ben">
  <locomotion id="l1" target="door" manner="WALK"/>
  <head id="h1" lexeme="NOD" start="l1:end+0.5"/>
  <gaze id="g1" target="ava" start="l1:start" end="l1:end"/>
</bml>
