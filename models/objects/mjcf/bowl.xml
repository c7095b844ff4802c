<!-- Rummage object library: Cereal bowl, 16 cm across, 8 cm tall.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "bowl" (models/objects/catalog.json). Mass 0.35 kg, sliding friction 0.7. -->
<mujoco model="bowl">
  <compiler angle="radian"/>
  <worldbody>
    <body name="bowl" pos="0 0 1">
      <freejoint/>
      <geom type="cylinder" size="0.08 0.04" pos="0 0 0" mass="0.35" friction="0.7 0.01 0.001" rgba="0.55 0.35 0.20 1"/>
    </body>
  </worldbody>
</mujoco>
