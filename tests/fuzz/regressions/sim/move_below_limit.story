at 0: world, move the ball to 0 -10001 0
at 0: ben, look at the ball
