# Involuntary attention by distractibility: cleo walks in while both agents
# stand idle. ava (distractibility 1) is captured and looks at her; ben
# (distractibility 0) keeps his eyes on the lamp he was told to watch.
scene default
seed 2
ava distractibility 1
ben distractibility 0
at 0: ben, watch the lamp
at 1: world, bring in cleo at the door
at 1.5: cleo, walk to the table
expect by 8: ava looks at cleo
expect between 1 and 8: ben never looks at cleo
