# A minute of idling: spontaneous looking with small saccades between larger
# shifts, and blinks. tests/runtime/gaze_figures_test.cpp measures the blink
# rate and timing and the idle fixation durations from this story's trace.
scene default
seed 4
end 60
expect at 30: ava is idle
