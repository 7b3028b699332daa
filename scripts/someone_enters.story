# Someone enters the room: cleo comes in at the door and walks to the table;
# ben, told to look at her, follows her.
scene default
seed 7
at 1: world, bring in cleo at the door
at 1.5: cleo, walk to the table
at 2: ben, look at cleo
when cleo reaches the table: cleo, where is the red cup?
expect by 3: ben looks at cleo
expect by 15: cleo is near the table
expect by 16: cleo says "table"
