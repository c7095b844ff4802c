<!-- Rummage demo object: Brown box, 28 x 6 x 26 cm.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "brown_box" (models/demos/pr2-search/catalog.json). Mass 0.6 kg. -->
<mujoco model="brown_box">
  <compiler angle="radian"/>
  <worldbody>
    <body name="brown_box" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.14 0.03 0.13" mass="0.6" friction="0.7 0.01 0.001" rgba="0.55 0.35 0.20 1"/>
    </body>
  </worldbody>
</mujoco>
