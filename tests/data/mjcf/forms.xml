<!-- Orientation forms, radians, several joints in one body (anchors off the body origin),
     joint ref on hinge and slide joints, armature, inertia from geoms, a jointless mid-chain
     body and a locked side branch: tests/derive/test_mjcf.py checks the generated package
     against MuJoCo itself. -->
<mujoco model="forms">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option gravity="0.5 -1 -9.6"/>
  <default>
    <geom contype="0" conaffinity="0" density="800"/>
    <default class="link">
      <joint armature="0.01" damping="0.05"/>
      <geom type="capsule" size="0.03"/>
    </default>
  </default>
  <worldbody>
    <body name="mount" pos="0.1 0.2 0.3" axisangle="0 0 1 0.3">
      <body name="l1" childclass="link" pos="0 0 0.1" xyaxes="0 1 0 -1 0 0">
        <joint name="a" type="hinge" axis="0 0 1" ref="0.2"/>
        <joint name="b" type="hinge" axis="0 1 0" pos="0.02 0 0.01"/>
        <geom fromto="0 0 0 0.3 0 0.05"/>
        <body name="spacer" pos="0.3 0 0.05" zaxis="0 1 1">
          <geom type="box" size="0.02 0.03 0.04"/>
          <body name="side" pos="0 0.05 0">
            <joint name="side_hinge" axis="1 0 0" ref="0.4"/>
            <geom type="sphere" size="0.02"/>
          </body>
          <body name="l2" pos="0 0 0.1" quat="0.8 0.2 0.4 0.4">
            <joint name="c" type="slide" axis="0.6 0 0.8" ref="0.05" armature="0.2"/>
            <geom fromto="0 0 0 0 0.2 0"/>
            <body name="l3" pos="0 0.2 0" euler="0.1 0.2 0.3">
              <joint name="d" axis="1 1 0" pos="0 0.01 0" ref="1.5707963267948966"/>
              <geom type="ellipsoid" size="0.03 0.05 0.07" pos="0.05 0 0" euler="0.3 0 0"/>
              <site name="tip" pos="0.1 0 0" euler="0 1.5707963267948966 0"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
