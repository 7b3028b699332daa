<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ava">
  <head id="h1" lexeme="NOD" start="h2:end"/>
  <head id="h2" lexeme="SHAKE" start="h1:end"/>
</bml>
