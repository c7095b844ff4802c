<!-- Rummage demo object: Green cup, 8 cm across, 10 cm tall (the target).
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "green_cup" (models/demos/pr2-search/catalog.json). Mass 0.3 kg. -->
<mujoco model="green_cup">
  <compiler angle="radian"/>
  <worldbody>
    <body name="green_cup" pos="0 0 1">
      <freejoint/>
      <geom type="cylinder" size="0.04 0.05" mass="0.3" friction="0.7 0.01 0.001" rgba="0.20 0.70 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
