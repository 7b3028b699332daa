<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" xmlns:vh="http://vhuman.org/bml" id="bml1" characterId="ava">
  <speech id="s1"><text>Look at <sync id="t1"/>that cup.</text></speech>
  <gesture id="g1" lexeme="WAVE" vh:manner="slowly and carefully"/>
  <head id="h1" lexeme="NOD"/>
  <constraint id="c1">
    <synchronize ref="s1:t1"><sync ref="g1:stroke"/></synchronize>
    <after ref="s1:end"><sync ref="h1:start"/></after>
  </constraint>
</bml>
