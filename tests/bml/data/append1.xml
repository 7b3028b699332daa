<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="a1" characterId="ava">
  <head id="h1" lexeme="NOD"/>
  <wait id="w1" duration="1"/>
</bml>
