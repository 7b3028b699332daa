<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ben">
  <locomotion id="l1" target="table" manner="WALK"/>
  <gazeShift id="gs1" target="ava" start="l1:end"/>
</bml>
