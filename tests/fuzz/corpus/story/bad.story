scene default
seed 3
at 1: ava walk to the table
