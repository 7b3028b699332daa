# A third person joins a talk (human-data.md, gaze in conversation): ava
# walks up to ben and tells him a long story; cleo comes in at the door and
# walks up to ben while ava talks. Her joining draws a glance from each of
# the two; then they go back to the talk.
scene default
seed 5
end 30
at 0: ava, walk to ben
at 6: ava, say "the red cup is on the table, next to the blue cup, and the ball is on the floor by the shelf. I put the keys on the shelf this morning, so you can take them when you go. The lamp in the corner is broken, so please do not switch it on." to ben
at 7: world, bring in cleo at the door
at 8: cleo, walk to ben
expect by 7.5: ben looks at ava
expect between 12 and 22: ava looks at cleo
expect between 12 and 22: ben looks at cleo
