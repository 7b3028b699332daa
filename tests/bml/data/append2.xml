<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="a2" characterId="ava" composition="APPEND">
  <head id="h1" lexeme="SHAKE"/>
</bml>
