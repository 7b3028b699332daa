# Sitting down and knocking (issue #15 part 5): ava walks to the chair's
# front, turns her back to it and sits down on it; ben walks to the door and
# knocks on it.
scene default
seed 7
at 0: ava, sit down on the chair
at 0: ben, knock on the door
expect by 1: ava is doing walk
expect between 5 and 9: ava is doing sitting down
expect by 9.5: ava says "sitting on the chair"
expect by 8: ben is doing knock
expect by 8: ben is near the door
expect between 9.5 and 10: ava is always idle
