<!--
  mjarm: a four-joint arm (R R R P) with a two-finger gripper, written for this project to
  exercise the MJCF path (not a model of a product; provenance in robots/README.md).

  Written to use what MuJoCo resolves on compiling: defaults classes and childclass, angles in
  degrees, every orientation form (euler, xyaxes, quat, axisangle, zaxis), inertia from geoms
  (capsules and boxes of density 1000 kg/m^3) beside an explicit <inertial>, a jointless body
  mid-chain (the elbow housing), joint ref, armature, damping, frictionloss, actuatorfrcrange,
  two motors on each shoulder joint (gear x forcerange), and fingers coupled by a tendon and
  a joint equality (locked in the derived model: the chain ends at the site "tcp").
  Contacts are off (contype = conaffinity = 0) so that MuJoCo as the plant has none.
-->
<mujoco model="mjarm">
  <compiler angle="degree" inertiafromgeom="auto" autolimits="true"/>
  <option gravity="0 0 -9.81" timestep="0.001"/>

  <default>
    <geom contype="0" conaffinity="0" density="1000"/>
    <default class="arm">
      <joint type="hinge" axis="0 0 1" damping="0.5" armature="0.02" frictionloss="0.1"
             actuatorfrcrange="-40 40"/>
      <geom type="capsule" size="0.04"/>
      <motor gear="20" forcerange="-1 1"/>
      <default class="wrist">
        <joint damping="0.2" armature="0.005"/>
        <geom type="box" size="0.03 0.03 0.05"/>
        <motor gear="100" forcerange="-0.6 0.6"/>
      </default>
    </default>
    <default class="finger">
      <joint type="slide" damping="1" range="0 0.04"/>
      <geom type="box" size="0.005 0.01 0.02" mass="0.02"/>
    </default>
  </default>

  <worldbody>
    <body name="pedestal" pos="0 0 0.1">
      <geom type="cylinder" size="0.08 0.1"/>
      <body name="link1" childclass="arm" pos="0 0 0.1" euler="0 0 30">
        <joint name="shoulder_yaw" range="-170 170"/>
        <geom fromto="0 0 0 0 0 0.2"/>
        <body name="link2" pos="0 0 0.2" xyaxes="0 1 0 0 0 1">
          <joint name="shoulder_pitch" ref="15" range="-100 100"/>
          <geom fromto="0 0 0 0.4 0 0"/>
          <body name="elbow_housing" pos="0.4 0 0" quat="0.9238795 0 0 0.3826834">
            <inertial pos="0.01 0 0.005" mass="0.5" diaginertia="0.0010 0.0012 0.0008"/>
            <body name="link3" pos="0.05 0 0" axisangle="1 0 0 90">
              <joint name="elbow" damping="0.3" range="-150 150"/>
              <geom fromto="0 0 0 0.3 0 0" size="0.03"/>
              <body name="link4" childclass="wrist" pos="0.3 0 0" zaxis="1 0 0">
                <joint name="wrist_slide" type="slide" range="-0.05 0.05"
                       actuatorfrcrange="-60 60"/>
                <geom/>
                <body name="hand" pos="0 0 0.08" euler="0 0 90">
                  <geom size="0.05 0.02 0.01"/>
                  <site name="tcp" pos="0 0 0.06"/>
                  <body name="finger_left" childclass="finger" pos="0 0.02 0.03">
                    <joint name="finger_left_joint" axis="0 1 0"/>
                    <geom/>
                  </body>
                  <body name="finger_right" childclass="finger" pos="0 -0.02 0.03">
                    <joint name="finger_right_joint" axis="0 -1 0"/>
                    <geom/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <fixed name="grip">
      <joint joint="finger_left_joint" coef="0.5"/>
      <joint joint="finger_right_joint" coef="0.5"/>
    </fixed>
  </tendon>

  <equality>
    <joint name="fingers_together" joint1="finger_left_joint" joint2="finger_right_joint"/>
  </equality>

  <actuator>
    <motor name="shoulder_yaw_a" joint="shoulder_yaw" class="arm"/>
    <motor name="shoulder_yaw_b" joint="shoulder_yaw" class="arm"/>
    <motor name="shoulder_pitch_a" joint="shoulder_pitch" class="arm"/>
    <motor name="shoulder_pitch_b" joint="shoulder_pitch" class="arm"/>
    <motor name="elbow_motor" joint="elbow" class="arm" gear="30"/>
    <motor name="wrist_motor" joint="wrist_slide" class="wrist"/>
    <position name="grip_motor" tendon="grip" kp="50" ctrlrange="0 0.04"/>
  </actuator>
</mujoco>
