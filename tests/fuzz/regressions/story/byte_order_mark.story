at 0: ava, wave
