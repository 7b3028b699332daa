# EMOTE's demonstration (the paper's Figs. 3-5): the same five goal keypoints
# performed with Indirect, Direct, Light and Strong Effort, one after another,
# by ava, seen from in front. `vhuman run scripts/emote-demo.story --sheet 20`
# tiles the frames into a contact sheet like the paper's figures.
scene default
seed 3
camera -1.5 1.5 0.6 looking at -1.5 1.1 -2.5
at 0: ava, demonstrate with an indirect effort
at 7: ava, demonstrate with a direct effort
at 14: ava, demonstrate lightly
at 21: ava, demonstrate strongly
end 28
expect at 1: ava is doing demonstrate
expect at 8: ava is doing demonstrate
expect at 15: ava is doing demonstrate
expect at 22: ava is doing demonstrate
expect at 6.9: ava is idle
expect at 13.9: ava is idle
expect at 20.9: ava is idle
expect at 27.9: ava is idle
