<!-- Rummage object library: Ceramic mug, 8 cm across, 10 cm tall.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "cup" (models/objects/catalog.json). Mass 0.3 kg, sliding friction 0.7. -->
<mujoco model="cup">
  <compiler angle="radian"/>
  <worldbody>
    <body name="cup" pos="0 0 1">
      <freejoint/>
      <geom type="cylinder" size="0.04 0.05" pos="0 0 0" mass="0.3" friction="0.7 0.01 0.001" rgba="0.20 0.70 0.25 1"/>
    </body>
  </worldbody>
</mujoco>
