# One expectation that holds.
at 0: ava, walk to the table
expect by 5: ava is near the table
