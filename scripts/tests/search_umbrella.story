# Looking for something that is not in the room at all: ava searches for it
# like a hidden thing (her eyes and head sweep the field, she turns round and
# sweeps again) and only then says there is none (issue 16 part 4). Before,
# she answered "I don't see an umbrella here." at once, without looking.
scene default
seed 5
at 0.5: ava, look for the umbrella
expect between 0.5 and 3: ava is doing search
expect between 0.5 and 6: ava never says "umbrella"
expect by 25: ava says "I looked everywhere and there is no umbrella."
