# A crossing light changes while ava waits in front of it (the paper's limit
# monitoring); she is told to watch it, and the script switches its state.
scene default
seed 7
at 0: ava, look at the crossing light
at 2: world, set the light to yellow
at 4: world, set the light to red
expect by 1: ava looks at the crossing light
expect at 3: ava sees the crossing light
expect at 5: ava looks at the crossing light
