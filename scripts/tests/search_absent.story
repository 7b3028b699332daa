# Searching for something out of sight: the keys were left behind the tall
# cabinet, where nobody can see them. ava sweeps her field of view, turns round,
# sweeps again, and says she can't find them.
scene default
seed 5
at 0: world, move the keys to -3 0 3.85
at 0.5: ava, look for the keys
expect by 40: ava says "can't find the keys"
expect between 0.5 and 40: ava never sees the keys
