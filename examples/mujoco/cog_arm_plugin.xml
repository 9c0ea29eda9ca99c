<!-- Written by examples/mujoco/cog_arm_plugin.py --write (do not edit by hand): cog_arm.xml
     in scenarios/strike_aluminium.toml's world, a sea_joint.sea plugin SEA on every joint.
     Load the plugin first: sea_joint.mujoco.load_plugin(). -->
<mujoco model="cog_arm">
  <extension>
    <plugin plugin="sea_joint.sea">
      <instance name="arm">
        <config key="preset" value="williamson1995" />
        <config key="command" value="position" />
        <config key="preload" value="gravity" />
        <config key="seed" value="1" />
      </instance>
    </plugin>
  </extension>
  <compiler angle="radian" inertiafromgeom="false" />
  <option timestep="0.001" />
  <default>
    <default class="arm">
      <geom conaffinity="0" friction="0.5" rgba="0.7 0.7 0.75 1" />
    </default>
  </default>
  <worldbody>
    <geom name="plate" size="0.12 0.12 0.01" pos="0.62 0 -0.11" type="box" contype="0" priority="1" friction="0.55" solref="0.002" rgba="0.8 0.8 0.85 1" />
    <body name="base_link">
      <inertial pos="-0.1 0 0" mass="3" diaginertia="0.0164 0.0136 0.01" />
      <geom name="base_link_collision" class="arm" size="0.06 0.08 0.1" pos="-0.1 0 0" type="box" />
      <body name="shoulder_link">
        <inertial pos="0 0 0" mass="0.1" diaginertia="5.25e-05 5.25e-05 4.5e-05" />
        <joint name="shoulder_pitch" range="-2.6 1.6" axis="0 -1 0" />
        <geom name="shoulder_link_collision" class="arm" size="0.03 0.03" type="cylinder" />
        <body name="upper_arm_link">
          <inertial pos="0.15 0 0" quat="0.5 0.5 0.5 0.5" mass="0.146956" diaginertia="0.00112944 0.00112944 5.4539e-05" />
          <joint name="shoulder_roll" range="-1.6 1.6" />
          <geom name="upper_arm_link_collision" class="arm" size="0.02 0.15" pos="0.15 0 0" quat="0.707107 0 0.707107 0" type="cylinder" />
          <body name="elbow_link" pos="0.3 0 0">
            <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.06" diaginertia="2.1875e-05 2.1875e-05 1.875e-05" />
            <joint name="elbow_yaw" range="-1.6 1.6" axis="1 0 0" />
            <geom name="elbow_link_collision" class="arm" size="0.025 0.025" quat="0.707107 0.707107 0 0" type="cylinder" />
            <body name="forearm_link">
              <inertial pos="0.14 0 0" quat="0.5 0.5 0.5 0.5" mass="0.101533" diaginertia="0.000673687 0.000673687 2.06747e-05" />
              <joint name="elbow_pitch" range="-0.1 2.6" axis="0 -1 0" />
              <geom name="forearm_link_collision" class="arm" size="0.015 0.14" pos="0.14 0 0" quat="0.707107 0 0.707107 0" type="cylinder" />
              <body name="wrist_link" pos="0.28 0 0">
                <inertial pos="0 0 0" quat="0.5 0.5 0.5 0.5" mass="0.04" diaginertia="9.33333e-06 9.33333e-06 8e-06" />
                <joint name="wrist_pitch" range="-1.4 1.22" axis="0 -1 0" />
                <geom name="wrist_link_collision" class="arm" size="0.02 0.02" quat="0.707107 0 0.707107 0" type="cylinder" />
                <body name="hand_link">
                  <inertial pos="0.08 0 0" quat="0 0.707107 0 0.707107" mass="0.08" diaginertia="0.000138667 0.000100167 4.68333e-05" />
                  <joint name="wrist_roll" range="-1.4 1.4" axis="1 0 0" />
                  <geom name="hand_link_collision" class="arm" size="0.06 0.04 0.0125" pos="0.08 0 0" type="box" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <plugin name="sea_shoulder_pitch" plugin="sea_joint.sea" instance="arm" joint="shoulder_pitch" ctrlrange="-2.6 1.6" ctrllimited="true" />
    <plugin name="sea_shoulder_roll" plugin="sea_joint.sea" instance="arm" joint="shoulder_roll" ctrlrange="-1.6 1.6" ctrllimited="true" />
    <plugin name="sea_elbow_yaw" plugin="sea_joint.sea" instance="arm" joint="elbow_yaw" ctrlrange="-1.6 1.6" ctrllimited="true" />
    <plugin name="sea_elbow_pitch" plugin="sea_joint.sea" instance="arm" joint="elbow_pitch" ctrlrange="-0.1 2.6" ctrllimited="true" />
    <plugin name="sea_wrist_pitch" plugin="sea_joint.sea" instance="arm" joint="wrist_pitch" ctrlrange="-1.4 1.22" ctrllimited="true" />
    <plugin name="sea_wrist_roll" plugin="sea_joint.sea" instance="arm" joint="wrist_roll" ctrlrange="-1.4 1.4" ctrllimited="true" />
  </actuator>
  <keyframe>
    <key name="raised" qpos="0.4 0 0 0 0 0" ctrl="0.4 0 0 0 0 0" />
  </keyframe>
</mujoco>
