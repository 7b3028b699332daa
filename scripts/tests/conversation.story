# A talk between two agents (human-data.md, gaze in conversation): ava walks
# up to ben and tells him a long story. ben, addressed by name, looks at ava
# and turns to face her; ava looks away as she begins, at ben at her pauses
# and towards the end. tests/runtime/gaze_figures_test.cpp measures the
# listener's and speaker's shares of gaze at the other from the trace.
scene default
seed 11
end 42
at 0: ava, walk to ben
at 6: ava, say "the red cup is on the table, next to the blue cup, and the ball is on the floor by the shelf. I put the keys on the shelf this morning, so you can take them when you go. The lamp in the corner is broken, so please do not switch it on. The painting on the wall is new, I bought it last week at the market near the river, and I think it looks good here." to ben
expect by 7: ben looks at ava
expect by 9: ava says "red cup"
expect between 31 and 32: ava always looks at ben
