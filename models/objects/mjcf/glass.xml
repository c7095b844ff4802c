<!-- Rummage object library: Drinking glass, 7 cm across, 12 cm tall.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "glass" (models/objects/catalog.json). Mass 0.22 kg, sliding friction 0.6. -->
<mujoco model="glass">
  <compiler angle="radian"/>
  <worldbody>
    <body name="glass" pos="0 0 1">
      <freejoint/>
      <geom type="cylinder" size="0.035 0.06" pos="0 0 0" mass="0.22" friction="0.6 0.01 0.001" rgba="0.60 0.85 0.90 1"/>
    </body>
  </worldbody>
</mujoco>
