# A quarter of an hour of two idle agents, then one walks: the long run of cli.long_run_memory_flat.
at 900: ava, walk to the table
