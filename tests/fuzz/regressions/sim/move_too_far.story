at 0: world, move the ball to 1e20 0 0
at 0: ava, look at the ball
