<!-- Rummage object library: Food can, 7 cm across, 11 cm tall.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "can" (models/objects/catalog.json). Mass 0.4 kg, sliding friction 0.5. -->
<mujoco model="can">
  <compiler angle="radian"/>
  <worldbody>
    <body name="can" pos="0 0 1">
      <freejoint/>
      <geom type="cylinder" size="0.035 0.055" pos="0 0 0" mass="0.4" friction="0.5 0.01 0.001" rgba="0.80 0.10 0.10 1"/>
    </body>
  </worldbody>
</mujoco>
