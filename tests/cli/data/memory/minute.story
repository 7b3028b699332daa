# A minute of two idle agents, then one walks: the short run of cli.long_run_memory_flat.
at 60: ava, walk to the table
