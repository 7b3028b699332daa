# BML blocks and English instructions on the same task managers, with
# expectations on the BML feedback (docs/bml.md).
seed 3
at 0: ava, bml "speech_nods.xml"
at 1: ben, walk to the table
at 1: ben, bml <bml id="b2"><gaze id="g1" target="ava" start="0.2" end="1.5"/></bml>
expect between 0.8 and 0.87: bml1:h1 stroke
expect by 3.3: bml1:s1 tm2
expect by 5.2: bml1 end
expect by 2.6: b2:g1 end
expect between 1.6 and 2.4: ben looks at ava
expect by 3: ben is doing walk
