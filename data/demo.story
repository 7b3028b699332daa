# The built-in demo: two agents in the default room follow instructions,
# look at what they are told and answer questions.
scene default
seed 7
at 0: ava, walk to the table
at 0: ben, look at the ball
at 2: ben, walk to the shelf slowly
at 3: ava, look at the red cup
at 6: ava, where is the ball?
at 6.5: ben, look at ava and then walk to the door
at 9: ava, what are you looking at?
at 10: ava, walk to the chair
