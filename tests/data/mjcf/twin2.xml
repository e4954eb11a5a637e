<!-- Two-link arm of tests/derive/test_mjcf.py, the MJCF twin of twin2.urdf: the same bodies,
     joints, friction and limits, written the MJCF way (angles in degrees). -->
<mujoco model="twin2">
  <compiler angle="degree" autolimits="true"/>
  <worldbody>
    <body name="base_link">
      <body name="link1" pos="0 0 0.3" euler="0 0 90">
        <joint name="j1" axis="0 0 1" damping="0.1" frictionloss="0.2" actuatorfrcrange="-10 10"/>
        <inertial pos="0.25 0 0" mass="1.5" diaginertia="0.001 0.03 0.03"/>
        <body name="link2" pos="0.5 0 0" euler="90 0 0">
          <joint name="j2" axis="0 0 1" range="-90 90" actuatorfrcrange="-6 6"/>
          <inertial pos="0.2 0.01 0" mass="0.8" diaginertia="0.0008 0.011 0.0115"/>
          <body name="tool" pos="0.4 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
