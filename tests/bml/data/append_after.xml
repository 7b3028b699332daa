<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" xmlns:bmla="http://www.asap-project.org/bmla"
     id="b2" characterId="ben" bmla:appendAfter="b1">
  <head id="h1" lexeme="SHAKE"/>
</bml>
