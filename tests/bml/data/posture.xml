<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ava">
  <posture id="p1"><stance type="SITTING"/></posture>
  <posture id="p2" start="p1:end"><stance type="STANDING"/></posture>
  <posture id="p3" stance="LYING" start="p2:end"/>
</bml>
