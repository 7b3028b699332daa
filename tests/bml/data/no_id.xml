<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" characterId="ava">
  <head id="h1" lexeme="NOD"/>
</bml>
