# Someone enters the room: cleo comes in at the door and walks to the table;
# ben, who sees her come in, is told to look at her and says what he sees.
scene default
seed 7
at 1: world, bring in cleo at the door
at 1.5: cleo, walk to the table
when ben sees cleo: ben, look at cleo
when cleo reaches the table: cleo, where is the red cup?
at 2.5: ben, what are you looking at?
expect at 0.5: ben never sees cleo
expect by 3: ben looks at cleo
expect by 15: cleo is near the table
expect by 16: cleo says "table"
expect by 3: ben says "cleo"
