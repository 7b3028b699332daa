# Waiting for a light that is behind: ava, turned away from the crossing
# light, is told to walk to the door when it turns green. What she waits for
# lies beyond what eyes and head reach (about 160° round), so she turns her
# body toward it and checks it (issue 16 part 2), instead of leaving the
# monitor request unanswerable.
scene default
seed 3
end 9
at 0: world, set the light to red
at 0: ava, turn right 90 degrees
at 2.5: ava, when the crossing light is green, walk to the door
expect between 2.5 and 8: ava looks at the crossing light
expect between 2.5 and 9: ava never is doing walk
