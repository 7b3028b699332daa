# The second expectation cannot hold: the lamp is across the room.
at 0: ava, walk to the table
expect by 1: ava is near the lamp
expect by 5: ava is near the table
