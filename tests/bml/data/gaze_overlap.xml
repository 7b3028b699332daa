<?xml version="1.0" encoding="UTF-8"?>
<!-- Overlapping gazes: the lamp from 0 to 3 s, ben from 1 to 2 s; the later,
     shorter gaze wins the eyes while it lasts, then they go back. -->
<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ava">
  <gaze id="gz1" target="lamp" start="0" end="3"/>
  <gaze id="gz2" target="ben" influence="HEAD" start="1" end="2"/>
</bml>
