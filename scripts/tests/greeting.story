# Greetings and lines said to someone: the speaker looks at the one it speaks
# to, and the one addressed by name looks at the speaker (Kendon 1967).
scene default
seed 2
end 8
at 0: ava, greet ben
at 3: ben, say "hello ava, nice to see you" to ava
at 5.5: ava, tell ben that the cup is on the table
expect by 1.5: ava looks at ben
expect by 1.5: ben looks at ava
expect by 4.5: ava looks at ben
expect by 4.5: ben looks at ava
expect by 1: ava says "Hello, ben"
expect by 7: ava says "cup"
