<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="r2" characterId="ava" composition="REPLACE">
  <gesture id="g1" lexeme="WAVE"/>
</bml>
