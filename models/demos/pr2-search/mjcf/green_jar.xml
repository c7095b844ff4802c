<!-- Rummage demo object: Green storage jar, 12 x 20 x 24 cm.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "green_jar" (models/demos/pr2-search/catalog.json). Mass 0.8 kg. -->
<mujoco model="green_jar">
  <compiler angle="radian"/>
  <worldbody>
    <body name="green_jar" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.06 0.10 0.12" mass="0.8" friction="0.7 0.01 0.001" rgba="0.35 0.62 0.18 1"/>
    </body>
  </worldbody>
</mujoco>
