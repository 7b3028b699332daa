# Large gaze shifts, from the shelf on ava's right to the rug on her left
# (about 135°) and back: the gaze is eye plus head throughout (the trace's
# gaze_dir never runs ahead of them); tests/runtime/gaze_figures_test.cpp
# checks it from this story's trace.
scene default
seed 3
end 8
at 0: ava, look at the shelf
at 2.5: ava, look at the rug
at 5: ava, look at the shelf
expect by 1.5: ava looks at the shelf
expect between 3 and 4.5: ava looks at the rug
expect between 5.5 and 8: ava looks at the shelf
