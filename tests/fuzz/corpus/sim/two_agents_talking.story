# Two agents follow instructions at once, and answer questions.
scene default
seed 7
at 0: ava, walk to the table
at 0: ben, look at the ball
at 2: ben, walk to the shelf slowly
at 3: ava, look at the red cup
at 6: ava, where is the ball?
at 7: ben, what are you looking at?
after ava finishes: ava, walk to the chair
expect at 1: ava is doing walk
expect by 1: ben looks at the ball
expect by 5: ava is near the table
expect by 5: ava looks at the red cup
expect by 7: ava says "floor"
expect by 8: ben says "looking at"
expect by 20: ben is near the shelf
expect by 25: ava is near the chair
