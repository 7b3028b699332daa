<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ava">
  <faceLexeme id="f1" lexeme="OPEN_MOUTH" amount="0.8" start="0.5" end="2"/>
  <faceFacs id="f2" au="1" amount="0.5" start="f1:attackPeak"/>
  <faceLexeme id="f3" lexeme="RAISE_BROWS" start="f1:end" end="f1:end+1"/>
</bml>
