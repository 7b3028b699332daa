<?xml version="1.0" encoding="UTF-8"?>
<!-- Gaze with an explicit relax (held until 2.5 s), and one without (the default hold). -->
<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1" characterId="ava">
  <gaze id="gz1" target="red_cup" influence="EYES" start="0.5" relax="2.5"/>
  <gaze id="gz2" target="lamp" start="gz1:end+0.5"/>
</bml>
