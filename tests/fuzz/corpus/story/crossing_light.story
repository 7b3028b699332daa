# A crossing light changes while ava watches it (the paper's limit monitoring):
# she is told to monitor it, and the script switches its state.
scene default
seed 7
at 0: ava, monitor the crossing light
at 2: world, set the light to yellow
at 4: world, set the light to red
end 8
expect by 1: ava looks at the crossing light
expect at 3: ava sees the crossing light
expect between 4 and 8: ava looks at the crossing light
expect at 5: ava is doing monitor
