<!-- Rummage object library: Stack of five dinner plates, 24 cm across, 10 cm tall.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "plate_stack" (models/objects/catalog.json). Mass 2.5 kg, sliding friction 0.6. -->
<mujoco model="plate_stack">
  <compiler angle="radian"/>
  <worldbody>
    <body name="plate_stack" pos="0 0 1">
      <freejoint/>
      <geom type="cylinder" size="0.12 0.05" pos="0 0 0" mass="2.5" friction="0.6 0.01 0.001" rgba="0.95 0.95 0.90 1"/>
    </body>
  </worldbody>
</mujoco>
