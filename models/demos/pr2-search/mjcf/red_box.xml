<!-- Rummage demo object: Red box, 14 x 8 x 20 cm.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "red_box" (models/demos/pr2-search/catalog.json). Mass 0.5 kg. -->
<mujoco model="red_box">
  <compiler angle="radian"/>
  <worldbody>
    <body name="red_box" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.07 0.04 0.10" mass="0.5" friction="0.7 0.01 0.001" rgba="0.80 0.10 0.10 1"/>
    </body>
  </worldbody>
</mujoco>
