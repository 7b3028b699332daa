<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
  <head id="h1" lexeme="NOD">
</bml>
