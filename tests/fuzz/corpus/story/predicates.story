# Every predicate that the runtime decides, in one quick story.
scene default
seed 1
ava distractibility 0.5
at 0: ava, walk to the table
at 0.5: world, move the ball to 0 0 -2 over 1s
at 3: world, remove the blue cup
at 4: ben, where is the red cup?
expect at 0: the red cup is on the table
expect by 4: ava is near the table
expect between 0 and 2: ava never is near the lamp
expect by 5: ben says "table"
expect at 2: ava sees the table
expect at 4: ava is idle
