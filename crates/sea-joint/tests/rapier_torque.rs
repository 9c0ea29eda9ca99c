//! The SEA torque really reaches the joint DOF, along the right axis, with the reaction on the
//! parent.
//!
//! Property: with no gravity and nothing else acting, a link driven by an SEA in
//! `Command::MotorTorque` has `J·Δω/dt` equal, step by step, to the torque the drive applied
//! (the joint's mean torque over the step, `Attachment::torque_nm`). The reaction `−τ` on a
//! free parent link conserves the pair's angular momentum, a joint axis that is not a world
//! axis gets its torque along the right world direction, and one drive serving two separate
//! multibodies puts each joint's torque on its own link.
//!
//! Tolerances. rapier integrates in `f64`: a velocity of ~10 rad/s carries ~2e-15 rad/s of
//! round-off per step, i.e. ~2e-12 rad/s² in `Δω/dt`, ~1e-13 N·m on a 0.05 kg·m² link; the
//! comparison allows 5e-13 N·m plus 2e-13 of the torque (measured: 8.9e-14 N·m at most, at
//! torques up to 1.4 N·m). The torque on a tilted axis is along it to a few round-offs of the
//! sum: 1e-14 of `1 + |τ|` (measured 1.3e-16), and the spin it makes is off the axis by at most
//! 1e-13 of its size (measured 3e-32). The angular momentum of the free pair is zero up to the
//! same round-off accumulated over the run's 500 steps (500·ε = 1.1e-13): 2e-13 of the largest
//! `J·ω` of one link (measured 4.4e-15). With rapier's `f32` build these were 2e-4 N·m plus
//! 1e-4 of the torque, 1e-5, 1e-4 and 1e-4.
mod support;

use rapier3d::dynamics::{MassProperties, RevoluteJointBuilder, RigidBodyBuilder};
use rapier3d::math::{Pose, Rotation, Vector};
use rapier3d::pipeline::PhysicsWorld;
use sea_joint::rapier::{SeaDrive, SingleLinkRig};
use sea_joint::{Command, SeaJoint};

const J: f64 = 0.05;

fn driven_sea(torque_nm: f64) -> SeaJoint {
    let mut sea = SeaJoint::new(support::ideal_controlled()).expect("valid");
    sea.set_command(Command::MotorTorque { torque_nm })
        .expect("finite");
    sea
}

fn velocity(world: &PhysicsWorld, h: rapier3d::dynamics::MultibodyJointHandle) -> f64 {
    let (mb, id) = world.multibody_joints.get(h).expect("joint");
    mb.joint_velocity(mb.link(id).expect("link"))[0]
}

#[test]
fn link_acceleration_equals_torque_over_inertia() {
    let mut rig = SingleLinkRig::new(J, 1.0, 0.0).expect("rig");
    rig.world.gravity = Vector::ZERO;
    let mut drive = SeaDrive::new();
    let id = drive
        .attach(
            "wrist",
            &rig.world.bodies,
            &mut rig.world.multibody_joints,
            rig.joint,
            rig.axis,
            driven_sea(1.0),
        )
        .expect("attach");
    let j = J;
    let mut worst: f64 = 0.0;
    let mut peak_torque: f64 = 0.0;
    for _ in 0..400 {
        let w0 = rig.velocity_rad_s();
        rig.step(&mut drive).expect("step");
        let w1 = rig.velocity_rad_s();
        let torque = drive.attachment(id).expect("attached").torque_nm();
        let from_motion = j * (w1 - w0) / 1e-3;
        let err = (from_motion - torque).abs();
        assert!(
            err <= 5e-13 + 2e-13 * torque.abs(),
            "J·Δω/dt = {from_motion}, applied {torque}"
        );
        worst = worst.max(err);
        peak_torque = peak_torque.max(torque.abs());
    }
    println!(
        "J·Δω/dt vs applied torque: worst error {worst:.2e} N·m (peak torque {peak_torque:.3} N·m)"
    );
    // The motor torque wound the spring up and drove the link forward about +Z.
    assert!(peak_torque > 0.5, "peak torque {peak_torque}");
    assert!(rig.velocity_rad_s() > 1.0);
    assert!(rig.world.bodies[rig.link].angvel().z > 1.0);
    let base = &rig.world.bodies[rig.base];
    assert_eq!(base.angvel(), Vector::ZERO);
}

#[test]
fn reaction_on_a_free_parent_conserves_angular_momentum() {
    let (j1, j2) = (0.08f64, J);
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = 1e-3;
    let base = world.insert_body(RigidBodyBuilder::fixed());
    let mut link = |j: f64| {
        let h = world.insert_body(
            RigidBodyBuilder::dynamic()
                .can_sleep(false)
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    1.0,
                    Vector::splat(j),
                )),
        );
        world.bodies[h].recompute_mass_properties_from_colliders(&world.colliders);
        h
    };
    let (l1, l2) = (link(j1), link(j2));
    let axis = RevoluteJointBuilder::new(Vector::Z);
    let free = world
        .multibody_joints
        .insert(base, l1, axis, true)
        .expect("free joint");
    let driven = world
        .multibody_joints
        .insert(l1, l2, axis, true)
        .expect("driven joint");
    let mut drive = SeaDrive::new();
    drive
        .attach(
            "elbow",
            &world.bodies,
            &mut world.multibody_joints,
            driven,
            rapier3d::dynamics::JointAxis::AngX,
            driven_sea(1.0),
        )
        .expect("attach");
    // The un-driven joint keeps rapier's 0.1 N·m·s/rad default damping, which would bleed
    // momentum into the base: take it out.
    {
        let (mb, id) = world.multibody_joints.get_mut(free).expect("free joint");
        let dof = mb.link(id).expect("link").assembly_id();
        mb.damping_mut()[dof] = 0.0;
    }
    let mut peak: f64 = 0.0;
    let mut worst: f64 = 0.0;
    for _ in 0..500 {
        support::step_world(&mut drive, &mut world);
        let (w1, w2) = (velocity(&world, free), velocity(&world, driven));
        let (a, b) = (j1 * w1, j2 * (w1 + w2));
        peak = peak.max(a.abs()).max(b.abs());
        worst = worst.max((a + b).abs());
    }
    println!("free parent: peak link momentum {peak:.3e}, worst total {worst:.2e} N·m·s");
    assert!(peak > 0.01, "the SEA must move the pair: {peak}");
    assert!(
        worst <= 2e-13 * peak,
        "total angular momentum {worst} vs {peak}"
    );
}

#[test]
fn torque_follows_a_tilted_axis() {
    // Base and link turned 90° about Y: the revolute's local Z axis is world +X, and the link
    // must spin about it and nowhere else.
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = 1e-3;
    let turn = Rotation::from_axis_angle(Vector::Y, std::f64::consts::FRAC_PI_2);
    let base = world.insert_body(
        RigidBodyBuilder::fixed().pose(Pose::from_parts(Vector::new(0.0, 1.0, 0.0), turn)),
    );
    let link = world.insert_body(
        RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .pose(Pose::from_parts(Vector::new(0.0, 1.0, 0.0), turn))
            .additional_mass_properties(MassProperties::new(Vector::ZERO, 1.0, Vector::splat(J))),
    );
    world.bodies[link].recompute_mass_properties_from_colliders(&world.colliders);
    let joint = world
        .multibody_joints
        .insert(base, link, RevoluteJointBuilder::new(Vector::Z), true)
        .expect("joint");
    let world_axis = turn * Vector::Z;
    let mut drive = SeaDrive::new();
    let id = drive
        .attach(
            "tilted",
            &world.bodies,
            &mut world.multibody_joints,
            joint,
            rapier3d::dynamics::JointAxis::AngX,
            driven_sea(1.0),
        )
        .expect("attach");
    let j = J;
    for _ in 0..300 {
        let w0 = velocity(&world, joint);
        drive
            .apply(
                &world.integration_parameters,
                &mut world.bodies,
                &mut world.multibody_joints,
            )
            .expect("apply");
        // The torque the drive put on the link is along the joint axis in world frame.
        let user = world.bodies[link].user_torque();
        let torque = drive.attachment(id).expect("attached").torque_nm();
        let along = user.dot(world_axis);
        let across = (user - world_axis * user.dot(world_axis)).length();
        assert!((along - torque).abs() <= 1e-14 * (1.0 + torque.abs()));
        assert!(across <= 1e-14 * (1.0 + torque.abs()));
        world.step();
        let w1 = velocity(&world, joint);
        let err = (j * (w1 - w0) / 1e-3 - torque).abs();
        assert!(err <= 5e-13 + 2e-13 * torque.abs(), "err {err}");
    }
    let spin = world.bodies[link].angvel();
    let off_axis = (spin - world_axis * spin.dot(world_axis)).length();
    assert!(spin.dot(world_axis) > 1.0, "spin {spin:?}");
    assert!(off_axis < 1e-13 * spin.length(), "spin {spin:?}");
}

#[test]
fn one_drive_serves_separate_multibodies() {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = 1e-3;
    let mut drive = SeaDrive::new();
    let mut rigs = Vec::new();
    for (i, (j, torque)) in [(0.05f64, 1.0), (0.02f64, -0.5)].into_iter().enumerate() {
        let base = world.insert_body(RigidBodyBuilder::fixed());
        let link = world.insert_body(
            RigidBodyBuilder::dynamic()
                .can_sleep(false)
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    1.0,
                    Vector::splat(j),
                )),
        );
        world.bodies[link].recompute_mass_properties_from_colliders(&world.colliders);
        let joint = world
            .multibody_joints
            .insert(base, link, RevoluteJointBuilder::new(Vector::Z), true)
            .expect("joint");
        let id = drive
            .attach(
                format!("arm {i}"),
                &world.bodies,
                &mut world.multibody_joints,
                joint,
                rapier3d::dynamics::JointAxis::AngX,
                driven_sea(torque),
            )
            .expect("attach");
        rigs.push((joint, id, j, torque));
    }
    for _ in 0..300 {
        let before: Vec<f64> = rigs.iter().map(|r| velocity(&world, r.0)).collect();
        support::step_world(&mut drive, &mut world);
        for (r, w0) in rigs.iter().zip(before) {
            let torque = drive.attachment(r.1).expect("attached").torque_nm();
            let err = (r.2 * (velocity(&world, r.0) - w0) / 1e-3 - torque).abs();
            assert!(err <= 5e-13 + 2e-13 * torque.abs(), "{err}");
        }
    }
    for r in &rigs {
        assert!(
            velocity(&world, r.0) * r.3 > 0.5,
            "each arm follows its own command"
        );
    }
}
