at 0: world, bring in ../../victim/keep at the door
