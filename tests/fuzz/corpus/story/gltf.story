# Everything the glTF export animates: walking, a scripted move, a removal and
# someone entering late.
seed 2
at 0: ava, walk to the table
at 0.5: world, move the ball to 0 0 -2 over 1s
at 1: world, remove the blue cup
at 1.5: world, bring in cleo at the door
at 2: cleo, walk to the rug
