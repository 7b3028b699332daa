# A ball rolls behind a person: ben watches the ball while the script moves it
# behind ava and out again (the paper's visual tracking); his gaze stays on it.
scene default
seed 7
at 0: ben, watch the ball
at 2: world, move the ball to -1.5 0 -3.2 over 2s
at 5: world, move the ball to 0.5 0 -3 over 2s
expect by 1.5: ben looks at the ball
expect between 2.5 and 3.5: ben always looks at the ball
expect between 5.5 and 7: ben always looks at the ball
expect at 1: ben sees ava
expect by 8: the ball is on the floor
