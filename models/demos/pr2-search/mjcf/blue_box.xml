<!-- Rummage demo object: Blue box, 12 x 8 x 24 cm.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "blue_box" (models/demos/pr2-search/catalog.json). Mass 0.7 kg. -->
<mujoco model="blue_box">
  <compiler angle="radian"/>
  <worldbody>
    <body name="blue_box" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.06 0.04 0.12" mass="0.7" friction="0.7 0.01 0.001" rgba="0.15 0.35 0.85 1"/>
    </body>
  </worldbody>
</mujoco>
