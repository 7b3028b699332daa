<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ava">
  <posture id="p1"><stance type="SITTING"/></posture>
  <posture id="p2" stance="LYING" start="p1:end"/>
</bml>
