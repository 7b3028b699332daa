# The built-in demo: two agents in the default room follow instructions at
# once, fetch and carry things, wait for a crossing light while watching it,
# and answer questions.
scene default
seed 7
at 0: ava, pick up the red cup
at 0: ben, look at the ball
at 1: world, set the light to red
at 2: ben, when the light turns green, walk to the door
at 7: world, set the light to green
at 8: ava, put the red cup on the shelf
at 9: ben, where is the red cup?
at 12: ava, what are you holding?
at 16: ava, turn on the lamp
at 17: ben, look for the keys
