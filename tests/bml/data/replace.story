# REPLACE: ava's second block stops the first (its gazes end at once) and
# runs in its place.
at 0: ava, bml "gaze_overlap.xml"
at 1.5: ava, bml "replace2.xml"
expect by 1.6: bml1 end
expect between 1.4 and 1.6: r2 start
expect by 4.5: r2:g1 end
expect between 1.6 and 4: ava never is doing look at
