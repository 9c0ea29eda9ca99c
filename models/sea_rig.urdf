<?xml version="1.0" encoding="utf-8"?>
<!--
  sea_rig.urdf: the one-joint test rig of thesis section 5.8, for the chapter 6 experiments
  (`arm-sim rig`).

  Source: M. Williamson, Series Elastic Actuators, MIT 1995, section 5.8: "a test rig was devised
  that allowed the position of the actuator shaft to be moved in a controlled fashion,
  independently of the torque output of the actuator ... the end being driven by a RH-14-6002
  (24V, 20W) motor, with a harmonic drive gearbox". The thesis gives no dimensions, so every
  number below is chosen here and says where it comes from.

  Units: SI (m, kg, kg·m², rad, N·m, rad/s). The joint axis is the base's +z; the rig lies flat,
  so gravity (−z) puts no torque on the joint.

  One revolute joint, `rig_output`: the SEA's output shaft. Its actuator is in
  sea_rig.actuators.toml (the `williamson1995` preset; the preset or actuator options of `arm-sim rig` replaces
  it). What holds the shaft's other end is not in this file but chosen per experiment by the rig
  (crates/arm-sim/src/rig/world.rs):
    clamped  the joint's limits set to [0, 0]: a rigid clamp (6.2, "with the actuator output
             shaft clamped");
    free     nothing;
    driven   rapier's implicit joint motor as the position-controlled harmonic-drive motor,
             with its rotor's reflected inertia added to the output link (stiffness, damping
             and inertia stated and explained in world.rs);
    surface  a fixed plate beside the pad at the lever's tip, aluminium (rapier's rigid contact)
             or rubber (the project's compliant contact), pressed by positive torque (6.6).

  Inertia tensors about each link's centre of mass, in the link frame, from the formulas of
  cog_arm.urdf (solid cylinder, box, sphere I = 2 m r² / 5) and the parallel-axis theorem.
-->
<robot name="sea_rig">

  <!--
    base_link: the bench, fixed to the world. Mass 5 kg (chosen); being fixed, it does not enter
    the dynamics. Shape: a plate 0.20 × 0.20 × 0.02 m below the joint (z from −0.05 to −0.03),
    clear of the lever. Inertia, box formula: Ixx = Iyy = 5 (0.20² + 0.02²) / 12 = 0.01683,
    Izz = 5 (0.20² + 0.20²) / 12 = 0.03333.
  -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.01683" ixy="0" ixz="0" iyy="0.01683" iyz="0" izz="0.03333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry>
        <box size="0.20 0.20 0.02"/>
      </geometry>
    </collision>
  </link>

  <!--
    rig_output: the SEA's output shaft, axis +z. Limits ±3.1 rad: the lever may turn almost a
    full turn either way (the position motor moves it by up to about 1 rad in the limits test).
    Effort 4.0 N·m (the actuator's rating, thesis 5.1) and velocity 8.25 rad/s (the motor's
    no-load speed through the 66:1 gearbox) as in cog_arm.urdf; damping and friction 0, all of
    them being in the SEA model.
  -->
  <joint name="rig_output" type="revolute">
    <parent link="base_link"/>
    <child link="output_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="4.0" velocity="8.25"/>
    <dynamics damping="0" friction="0"/>
  </joint>

  <!--
    output_link: the output shaft's hub, a lever and a pad (all chosen):
      hub    solid cylinder r = 0.02 m, h = 0.03 m on the axis, 0.100 kg (a steel coupling);
      lever  aluminium bar along +x from the axis, 0.100 × 0.020 × 0.010 m, 2700 kg/m³:
             0.0540 kg, centre at x = 0.05;
      pad    steel sphere r = 0.01 m at x = 0.11, 7850 kg/m³: 0.03288 kg.
    Total 0.18688 kg, centre of mass at x = (0.054 × 0.05 + 0.03288 × 0.11) / 0.18688 = 0.03380.
    Inertia about the joint axis: hub 2.000e-5 + lever 0.054 (0.10² + 0.02²) / 12 + 0.054 × 0.05²
    + pad 2/5 × 0.03288 × 0.01² + 0.03288 × 0.11² = 6.010e-4 kg·m²; about the centre of mass
    Izz = 6.010e-4 − 0.18688 × 0.03380² = 3.875e-4. Ixx = 2.107e-5 (hub, bar and sphere about
    the lever's long axis), Iyy = 3.836e-4 (as Izz without the bar's width). The pad's effective
    mass at its centre is 6.010e-4 / 0.11² = 0.0497 kg, which with the rubber pad's 1e5 N/m
    gives a contact frequency of 1419 rad/s: the contact experiments step at 0.1 ms for it.
  -->
  <link name="output_link">
    <inertial>
      <origin xyz="0.033802 0 0" rpy="0 0 0"/>
      <mass value="0.186882"/>
      <inertia ixx="2.1065e-5" ixy="0" ixz="0" iyy="3.8361e-4" iyz="0" izz="3.8746e-4"/>
    </inertial>
    <collision>
      <origin xyz="0.11 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.01"/>
      </geometry>
    </collision>
  </link>
</robot>
