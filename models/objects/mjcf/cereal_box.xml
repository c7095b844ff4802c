<!-- Rummage object library: Cereal box, 19 x 7 x 27 cm.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "cereal_box" (models/objects/catalog.json). Mass 0.5 kg, sliding friction 0.8. -->
<mujoco model="cereal_box">
  <compiler angle="radian"/>
  <worldbody>
    <body name="cereal_box" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.095 0.035 0.135" pos="0 0 0" mass="0.5" friction="0.8 0.01 0.001" rgba="0.95 0.80 0.20 1"/>
    </body>
  </worldbody>
</mujoco>
