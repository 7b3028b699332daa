# Walking to a goal while glancing at the destination (the paper's locomotion
# attention): ava walks to the lamp; her gaze goes to the lamp and the ground.
scene default
seed 7
at 0: ava, walk to the lamp
expect by 1.5: ava looks at the lamp
expect between 0.1 and 1: ava is always doing walk
expect by 12: ava reaches the lamp
expect by 14: ava is idle
