camera 0 2 -1e6 looking at 0 0 0
at 0: ava, wave
