# The same gestures with different Effort (EMOTE): ava is Sudden and Strong,
# ben Sustained and Light; both wave and point while the other watches.
scene default
seed 7
ava effort sudden strong direct
ben effort sustained light indirect
at 0: ava, wave
at 0: ben, look at ava
at 3: ben, wave
at 3: ava, look at ben
at 7: ava, point at the lamp
at 7: ben, point at the painting
expect at 0.5: ava is doing wave
expect by 1: ben looks at ava
expect at 3.5: ben is doing wave
expect by 4: ava looks at ben
expect by 8: ava looks at the lamp
expect by 8: ben looks at the painting
# The Sudden wave is over in under two seconds; the Sustained one is still going
# three seconds in.
expect at 2.5: ava never is doing wave
expect at 6: ben is doing wave
