# bench_startup's `vhuman test` run: 10 s of the default room, two agents
# walking and looking, checked by a few expectations (all of which hold).
scene default
seed 7
end 10
at 0: ava, walk to the door
at 0: ben, look at the ball
at 3: ben, walk to the shelf
expect by 1.5: ava looks at the door
expect by 10: ava is near the door
expect by 10: ben is near the shelf
