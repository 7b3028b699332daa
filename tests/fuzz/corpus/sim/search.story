# Visual search (the paper's search behaviour): ava looks for the keys, which
# lie on the shelf behind her left; she turns, finds them and says so. Then she
# fetches the red cup and puts it on the shelf.
scene default
seed 7
at 0: ava, look for the keys
after ava finishes: ava, pick up the red cup
after ava finishes: ava, put the red cup on the shelf
expect between 0 and 0.5: ava never looks at the keys
expect by 6: ava looks at the keys
expect by 6: ava says "keys"
expect by 20: ava holds the red cup
expect by 18: the red cup is on the shelf
