<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" xmlns:ext="http://example.org/ext" id="bml1" characterId="ava">
  <headDirectionShift id="f1" target="lamp"/>
  <ext:blink id="b1"/>
  <head id="h1" lexeme="NOD" ext:speed="2"/>
</bml>
