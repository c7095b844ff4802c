<!-- Rummage object library: Detergent carton, 10 x 7 x 24 cm.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "detergent" (models/objects/catalog.json). Mass 1.1 kg, sliding friction 0.6. -->
<mujoco model="detergent">
  <compiler angle="radian"/>
  <worldbody>
    <body name="detergent" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.05 0.035 0.12" pos="0 0 0" mass="1.1" friction="0.6 0.01 0.001" rgba="0.15 0.35 0.85 1"/>
    </body>
  </worldbody>
</mujoco>
