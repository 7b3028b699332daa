# Idling: nobody has anything to do; nothing is held and nobody walks.
scene default
seed 7
end 6
expect between 0 and 6: ava always is idle
expect between 0 and 6: ben never is doing walk
