# Watching the red cup while the body turns 60° to the left: eyes and head
# counter-rotate (VOR), so the gaze stays on the cup in the world
# (human-data.md: gaze stabilisation). tests/runtime/gaze_figures_test.cpp
# measures the error from this story's trace: < 2° throughout the turn.
scene default
seed 3
end 5
at 0: ava, watch the red cup
at 1.5: ava, turn left 60 degrees
expect by 1: ava looks at the red cup
expect between 1 and 5: ava always looks at the red cup
