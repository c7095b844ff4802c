<!-- Rummage object library: Spice jar, 5 cm across, 9 cm tall: a glass body under a lid.
     One body with a free joint; its bounding box, centred on the body origin, matches the catalog entry
     "spice_jar" (models/objects/catalog.json). Mass 0.12 kg, sliding friction 0.6. -->
<mujoco model="spice_jar">
  <compiler angle="radian"/>
  <worldbody>
    <body name="spice_jar" pos="0 0 1">
      <freejoint/>
      <geom type="cylinder" size="0.025 0.0375" pos="0 0 -0.0075" mass="0.1" friction="0.6 0.01 0.001" rgba="0.90 0.55 0.10 1"/>
      <geom type="cylinder" size="0.025 0.0075" pos="0 0 0.0375" mass="0.02" friction="0.6 0.01 0.001" rgba="0.15 0.15 0.15 1"/>
    </body>
  </worldbody>
</mujoco>
