# Limit monitoring while walking (ava.md): ava monitors the crossing light,
# here green, while she walks to the door beside it.
# tests/runtime/gaze_figures_test.cpp counts her glances at it on yellow and
# on green from the two stories' traces: yellow ≥ 2 × green.
scene default
seed 7
end 14
at 0: world, set the light to green
at 0: ava, monitor the crossing light
at 0.5: ava, walk slowly to the door
expect by 1: ava looks at the crossing light
expect by 14: ava is near the door
