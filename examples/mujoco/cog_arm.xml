<!-- cog_arm.xml: cog_arm.urdf in MJCF, written by urdf_to_mjcf.py (do not edit by hand:
     edit the URDF and run `python examples/mujoco/urdf_to_mjcf.py`). Masses, inertia
     tensors, joint axes, limits and collision shapes are the URDF's; see the script's doc for
     how each maps onto arm-sim's rapier model. Euler integrator at 1 ms: the integrator
     sea_joint.mujoco.SeaActuators needs. -->
<mujoco model="cog_arm">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <default>
    <joint damping="0" armature="0" frictionloss="0"/>
    <default class="arm">
      <geom contype="1" conaffinity="0" friction="0.5 0.005 0.0001" rgba="0.7 0.7 0.75 1"/>
    </default>
  </default>
  <worldbody>
    <body name="base_link">
      <inertial pos="-0.1 0 0" mass="3" fullinertia="0.0164 0.0136 0.01 0 0 0"/>
      <geom name="base_link_collision" type="box" size="0.06 0.08 0.1" pos="-0.1 0 0" class="arm"/>
      <body name="shoulder_link">
        <inertial pos="0 0 0" mass="0.1" fullinertia="5.25e-05 5.25e-05 4.5e-05 0 0 0"/>
        <joint name="shoulder_pitch" type="hinge" axis="0 -1 0" range="-2.6 1.6"/>
        <geom name="shoulder_link_collision" type="cylinder" size="0.03 0.03" class="arm"/>
        <body name="upper_arm_link">
          <inertial pos="0.15 0 0" mass="0.146956" fullinertia="5.4539e-05 0.00112944 0.00112944 0 0 0"/>
          <joint name="shoulder_roll" type="hinge" axis="0 0 1" range="-1.6 1.6"/>
          <geom name="upper_arm_link_collision" type="cylinder" size="0.02 0.15" pos="0.15 0 0" quat="0.707106781186548 0 0.707106781186547 0" class="arm"/>
          <body name="elbow_link" pos="0.3 0 0">
            <inertial pos="0 0 0" mass="0.06" fullinertia="2.1875e-05 1.875e-05 2.1875e-05 0 0 0"/>
            <joint name="elbow_yaw" type="hinge" axis="1 0 0" range="-1.6 1.6"/>
            <geom name="elbow_link_collision" type="cylinder" size="0.025 0.025" quat="0.707106781186548 0.707106781186547 0 0" class="arm"/>
            <body name="forearm_link">
              <inertial pos="0.14 0 0" mass="0.101533" fullinertia="2.06747e-05 0.000673687 0.000673687 0 0 0"/>
              <joint name="elbow_pitch" type="hinge" axis="0 -1 0" range="-0.1 2.6"/>
              <geom name="forearm_link_collision" type="cylinder" size="0.015 0.14" pos="0.14 0 0" quat="0.707106781186548 0 0.707106781186547 0" class="arm"/>
              <body name="wrist_link" pos="0.28 0 0">
                <inertial pos="0 0 0" mass="0.04" fullinertia="8e-06 9.33333e-06 9.33333e-06 0 0 0"/>
                <joint name="wrist_pitch" type="hinge" axis="0 -1 0" range="-1.4 1.22"/>
                <geom name="wrist_link_collision" type="cylinder" size="0.02 0.02" quat="0.707106781186548 0 0.707106781186547 0" class="arm"/>
                <body name="hand_link">
                  <inertial pos="0.08 0 0" mass="0.08" fullinertia="4.68333e-05 0.000100167 0.000138667 0 0 0"/>
                  <joint name="wrist_roll" type="hinge" axis="1 0 0" range="-1.4 1.4"/>
                  <geom name="hand_link_collision" type="box" size="0.06 0.04 0.0125" pos="0.08 0 0" class="arm"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
