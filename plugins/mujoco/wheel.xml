<!-- One wheel of 1500 kg on a vertical slide (a rig with a damper of
     15 kN s/m, which carries nothing at rest), parked on the plane z = 0
     with the default tyre: the example of docs/hosts.md. -->
<mujoco model="skog wheel">
  <extension>
    <plugin plugin="skog.tyre"/>
  </extension>
  <option timestep="0.001" integrator="implicitfast"/>
  <worldbody>
    <geom name="ground" type="plane" size="5 5 0.1" contype="0" conaffinity="0"/>
    <body name="wheel" pos="0 0 0.68">
      <joint name="rig" type="slide" axis="0 0 1" damping="15000"/>
      <inertial pos="0 0 0" mass="1500" diaginertia="60 60 60"/>
      <geom type="cylinder" size="0.666 0.3" euler="90 0 0" contype="0" conaffinity="0"/>
      <plugin plugin="skog.tyre">
        <config key="axis" value="0 1 0"/>
      </plugin>
    </body>
  </worldbody>
</mujoco>
