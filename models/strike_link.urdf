<?xml version="1.0" encoding="utf-8"?>
<!--
  strike_link.urdf: one SEA joint swinging a forearm-and-hand link, for collision-safety studies
  (scenarios/sweeps/strike_link_body.toml and the sweeps built on it). It is cog_arm.urdf's elbow with
  everything beyond it held rigid: the same masses and lengths, so the same load inertia
  (1.62e-2 kg·m², the elbow_pitch row of models/README.md) and the same position-loop gains.

  Units: SI. The joint axis is the base's +z; the link swings in the horizontal plane, so
  gravity (−z) puts no torque on it.

  Link (from cog_arm.urdf, see its header for the sources):
    forearm tube  0.102 kg, 0.28 m, centre 0.14 m from the elbow
    wrist hub     0.040 kg at 0.28 m (solid cylinder r = 0.02 m about the axis)
    hand          0.080 kg, here a sphere r = 0.03 m centred 0.36 m from the elbow: the striking
                  face. (cog_arm's hand is a paddle; a sphere gives one contact point whose
                  lever arm, 0.36 m, does not change through the strike.)
  Total 0.222 kg, centre of mass at (0.102 × 0.14 + 0.04 × 0.28 + 0.08 × 0.36) / 0.222 = 0.2445 m.
  Inertia about the joint axis: 0.102 × 0.28² / 3 + 0.04 × 0.28² + 0.5 × 0.04 × 0.02²
  + 0.08 × 0.36² + 0.4 × 0.08 × 0.03² = 1.6206e-2 kg·m²; about the centre of mass
  Izz = 1.6206e-2 − 0.222 × 0.2445² = 2.935e-3. Ixx (about the link's long axis, tube and
  sphere): 0.102 × 0.0125² + 0.4 × 0.08 × 0.03² + 0.5 × 0.04 × 0.02² = 5.0e-5; Iyy = Izz.
  Effective mass at the hand's centre: 1.6206e-2 / 0.36² = 0.125 kg with the SEA's spring
  decoupling the motor; (1.6206e-2 + 0.030) / 0.36² = 0.357 kg with a rigid drive (the motor's
  reflected 0.03 kg·m² added).
-->
<robot name="strike_link">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>

  <!-- elbow: axis +z; limits ±3.1 rad; effort 4.0 N·m and velocity 8.25 rad/s as cog_arm's. -->
  <joint name="elbow" type="revolute">
    <parent link="base_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="4.0" velocity="8.25"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <link name="forearm_link">
    <inertial>
      <origin xyz="0.24450 0 0" rpy="0 0 0"/>
      <mass value="0.222"/>
      <inertia ixx="5.0e-5" ixy="0" ixz="0" iyy="2.935e-3" iyz="0" izz="2.935e-3"/>
    </inertial>
    <collision>
      <origin xyz="0.36 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
  </link>
</robot>
