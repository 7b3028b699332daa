# Watching the ball while the script rolls it across in front of ava, 2.7 m
# ahead, at about 10 °/s, 25 °/s and 55 °/s round her eyes, with a pause of
# 0.8 s before each (long enough for the gaze to settle after the overshoot
# that follows a stop) (issue 16 part 3). tests/runtime/gaze_figures_test.cpp
# measures from the trace the pursuit's onset latency (people: 100–150 ms),
# its gain (≈ 1 below 30 °/s), the catch-up saccades and the head's share of
# the gaze's motion, rising with the ball's speed.
scene default
seed 4
end 9
at 0: world, move the ball to -2.3 0 0.2
at 0: ava, watch the ball
at 1: world, move the ball to -0.7 0 0.2 over 3.2s
at 5: world, move the ball to -3 0 0.2 over 1.8s
at 7.2: world, move the ball to 0 0 0.2 over 1s
expect by 1: ava looks at the ball
expect between 1.4 and 4.2: ava always looks at the ball
expect between 5.4 and 6.8: ava always looks at the ball
expect at 8.9: ava looks at the ball
