<!-- Rummage object library: Cooking pot, 24 cm across, 16 cm tall.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "pot" (models/objects/catalog.json). Mass 1.6 kg, sliding friction 0.5. -->
<mujoco model="pot">
  <compiler angle="radian"/>
  <worldbody>
    <body name="pot" pos="0 0 1">
      <freejoint/>
      <geom type="cylinder" size="0.12 0.08" pos="0 0 0" mass="1.6" friction="0.5 0.01 0.001" rgba="0.35 0.35 0.40 1"/>
    </body>
  </worldbody>
</mujoco>
