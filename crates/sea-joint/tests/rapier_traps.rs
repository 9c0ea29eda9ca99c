//! The rapier behaviours an SEA drive must undo or respect, each shown and then shown handled.
//!
//! 1. Every free angular multibody DOF gets a default damping of 0.1 N·m·s/rad: a free
//!    0.05 kg·m² link loses velocity as `exp(−0.1·t/0.05)` (e⁻² after 1 s, to the 1e-3 rad/s of
//!    the implicit sub-step rule, `(1 + d·h/J)^(−4000)` vs `exp(−2)`, differing by 6.8e-5 rad/s;
//!    measured 6e-5). After `SeaDrive::attach` the damping, any rapier motor and spring on the
//!    DOF are gone, and a link with no SEA torque keeps its speed to `f64` round-off over 1 s:
//!    1e-14 rad/s (measured: exactly, nothing changes it), and its angle, 4000 sub-steps of
//!    2.5e-4 rad summed, to 1e-12 rad (4000·ε = 8.9e-13; measured 8.2e-14). With rapier's `f32`
//!    build these were 1e-5 rad/s and 1e-4 rad.
//! 2. A fixed base is a free 6-DOF root until forward kinematics first runs (7 DOFs instead of
//!    1). `attach` and `SingleLinkRig` settle it; the base then stays exactly where it was under
//!    gravity (compared bit for bit) and the DOF layout never moves.
//! 3. Mass properties are zero until a body's first step: the drive skips its prediction for
//!    that one step and counts it, instead of failing.
//! 4. User torques persist in rapier: the drive takes back the torque it added last step before
//!    adding the new one, so its torque never accumulates and others' torques (contact forces,
//!    the user's) on the same bodies stay (`f64` sums: 1e-14 N·m on 7 N·m, measured exact; 1e-5
//!    N·m with rapier's `f32` build).
//! 5. Bad input is an error naming the joint, never a panic.
mod support;

use rapier3d::dynamics::{
    JointAxis, MassProperties, MultibodyJointHandle, RevoluteJointBuilder, RigidBodyBuilder,
    RigidBodyHandle, RigidBodyType, SphericalJointBuilder,
};
use rapier3d::math::Vector;
use rapier3d::pipeline::PhysicsWorld;
use sea_joint::rapier::{AttachOptions, RapierAdapterError, SeaDrive, SingleLinkRig};
use sea_joint::{williamson1995, Command, SeaJoint};

const J: f64 = 0.05;

fn dof_of(world: &PhysicsWorld, h: MultibodyJointHandle) -> usize {
    let (mb, id) = world.multibody_joints.get(h).expect("joint");
    mb.link(id).expect("link").assembly_id()
}

fn set_velocity(world: &mut PhysicsWorld, h: MultibodyJointHandle, w: f64) {
    let dof = dof_of(world, h);
    let (mb, _) = world.multibody_joints.get_mut(h).expect("joint");
    mb.generalized_velocity_mut()[dof] = w;
}

fn damping_of(world: &PhysicsWorld, h: MultibodyJointHandle) -> f64 {
    let dof = dof_of(world, h);
    let (mb, _) = world.multibody_joints.get(h).expect("joint");
    mb.damping()[dof]
}

#[test]
fn rapier_default_damping_slows_a_free_link() {
    let mut rig = SingleLinkRig::new(J, 1.0, 0.0).expect("rig");
    rig.world.gravity = Vector::ZERO;
    assert_eq!(damping_of(&rig.world, rig.joint), 0.1);
    set_velocity(&mut rig.world, rig.joint, 1.0);
    for _ in 0..1000 {
        rig.world.step();
    }
    let expected = (-0.1 * 1.0 / J).exp();
    let w = rig.velocity_rad_s();
    println!("no drive, 1 s: ω = {w:.5} rad/s, exp(−d·t/J) = {expected:.5}");
    assert!((w - expected).abs() < 1e-3, "ω = {w}");
}

#[test]
fn attach_clears_damping_motor_and_spring_and_a_free_link_keeps_its_velocity() {
    let mut rig = SingleLinkRig::new(J, 1.0, 0.0).expect("rig");
    rig.world.gravity = Vector::ZERO;
    {
        let (mb, id) = rig
            .world
            .multibody_joints
            .get_mut(rig.joint)
            .expect("joint");
        let link = mb.link_mut(id).expect("link");
        link.joint
            .data
            .set_motor_velocity(JointAxis::AngX, 3.0, 1.0);
        link.joint.set_spring(3, 10.0, 0.2);
    }
    set_velocity(&mut rig.world, rig.joint, 1.0);
    // Deflection inside the backlash band and the motor moving with the link: no torque.
    let mut sea = SeaJoint::new(support::ideal_passive()).expect("valid");
    sea.reset(0.0, 1.0, 0.0, 1.0).expect("finite");
    let mut drive = SeaDrive::new();
    let id = drive
        .attach(
            "coaster",
            &rig.world.bodies,
            &mut rig.world.multibody_joints,
            rig.joint,
            rig.axis,
            sea,
        )
        .expect("attach");
    assert_eq!(damping_of(&rig.world, rig.joint), 0.0);
    {
        let (mb, id) = rig.world.multibody_joints.get(rig.joint).expect("joint");
        let joint = mb.link(id).expect("link").joint();
        assert!(joint.data.motor_axes.is_empty());
        assert_eq!(joint.spring(3), (0.0, 0.0));
    }
    for _ in 0..1000 {
        rig.step(&mut drive).expect("step");
        assert_eq!(drive.attachment(id).expect("attached").torque_nm(), 0.0);
    }
    let w = rig.velocity_rad_s();
    println!("drive attached, no SEA torque, 1 s: ω = {w:.7} rad/s");
    assert!((w - 1.0).abs() < 1e-14, "ω = {w}");
    assert!((rig.angle_rad() - 1.0).abs() < 1e-12);
}

#[test]
fn attach_can_keep_rapier_damping_on_request() {
    let mut rig = SingleLinkRig::new(J, 1.0, 0.0).expect("rig");
    let mut drive = SeaDrive::new();
    let options = AttachOptions {
        rapier_damping_nm_s_per_rad: 0.25,
        ..AttachOptions::default()
    };
    drive
        .attach_with(
            "damped",
            &rig.world.bodies,
            &mut rig.world.multibody_joints,
            rig.joint,
            rig.axis,
            SeaJoint::new(williamson1995()).expect("valid"),
            options,
        )
        .expect("attach");
    assert_eq!(damping_of(&rig.world, rig.joint), 0.25);
}

/// A fixed base and a pendulum link built the plain rapier way, nothing settled.
fn raw_pendulum() -> (PhysicsWorld, RigidBodyHandle, MultibodyJointHandle) {
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = 1e-3;
    let base = world.insert_body(RigidBodyBuilder::fixed().translation(Vector::new(0.0, 2.0, 0.0)));
    let link = world.insert_body(
        RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .translation(Vector::new(0.0, 2.0, 0.0))
            .additional_mass_properties(MassProperties::new(
                Vector::new(0.1, 0.0, 0.0),
                1.0,
                Vector::splat(0.04),
            )),
    );
    let joint = world
        .multibody_joints
        .insert(base, link, RevoluteJointBuilder::new(Vector::Z), true)
        .expect("joint");
    (world, base, joint)
}

#[test]
fn fixed_base_is_a_free_root_until_settled_and_then_stays_put() {
    let (mut world, base, joint) = raw_pendulum();
    // The trap: before any forward kinematics the fixed base is a free 6-DOF root.
    let (mb, _) = world.multibody_joints.get(joint).expect("joint");
    assert_eq!(mb.ndofs(), 7);
    assert_eq!(dof_of(&world, joint), 6);
    // attach settles it: the DOF layout is final at once.
    let mut drive = SeaDrive::new();
    let id = drive
        .attach(
            "pendulum",
            &world.bodies,
            &mut world.multibody_joints,
            joint,
            JointAxis::AngX,
            SeaJoint::new(support::ideal_passive()).expect("valid"),
        )
        .expect("attach");
    let (mb, _) = world.multibody_joints.get(joint).expect("joint");
    assert_eq!(mb.ndofs(), 1);
    assert_eq!(dof_of(&world, joint), 0);
    assert_eq!(damping_of(&world, joint), 0.0);
    let base_pose = *world.bodies[base].position();
    let mut min_angle: f64 = 0.0;
    for _ in 0..2000 {
        support::step_world(&mut drive, &mut world);
        let (mb, _) = world.multibody_joints.get(joint).expect("joint");
        assert_eq!(mb.ndofs(), 1);
        let angle = drive.attachment(id).expect("attached").rapier_angle_rad();
        min_angle = min_angle.min(angle);
    }
    let rb = &world.bodies[base];
    assert_eq!(*rb.position(), base_pose);
    assert_eq!(rb.linvel(), Vector::ZERO);
    assert_eq!(rb.angvel(), Vector::ZERO);
    assert_eq!(damping_of(&world, joint), 0.0);
    // Gravity swung the pendulum down (COM on +X, so it turns −Z; the unpowered SEA's motor is
    // a free flywheel behind the spring, so it swings far).
    println!("pendulum: lowest angle {min_angle:.4} rad, base unmoved");
    assert!(min_angle < -0.05, "lowest angle {min_angle}");
    // The first step saw zero mass properties (rapier computes them at the first step).
    assert_eq!(drive.prediction_fallbacks(), 1);
}

#[test]
fn the_rig_settles_its_root_and_mass_at_once() {
    let mut rig = SingleLinkRig::new(0.05, 1.0, 0.1).expect("rig");
    let (mb, _) = rig.world.multibody_joints.get(rig.joint).expect("joint");
    assert_eq!(mb.ndofs(), 1);
    let base_pose = *rig.world.bodies[rig.base].position();
    let mut drive = SeaDrive::new();
    drive
        .attach(
            "rig",
            &rig.world.bodies,
            &mut rig.world.multibody_joints,
            rig.joint,
            rig.axis,
            SeaJoint::new(support::ideal_passive()).expect("valid"),
        )
        .expect("attach");
    for _ in 0..500 {
        rig.step(&mut drive).expect("step");
    }
    assert_eq!(*rig.world.bodies[rig.base].position(), base_pose);
    assert_eq!(drive.prediction_fallbacks(), 0);
    assert!(rig.angle_rad() < -0.01);
}

#[test]
fn the_drive_takes_back_only_its_own_torque() {
    let mut rig = SingleLinkRig::new(J, 1.0, 0.0).expect("rig");
    rig.world.gravity = Vector::ZERO;
    let mut sea = SeaJoint::new(support::ideal_controlled()).expect("valid");
    sea.set_command(Command::MotorTorque { torque_nm: 1.0 })
        .expect("finite");
    let mut drive = SeaDrive::new();
    let id = drive
        .attach(
            "owned",
            &rig.world.bodies,
            &mut rig.world.multibody_joints,
            rig.joint,
            rig.axis,
            sea,
        )
        .expect("attach");
    for _ in 0..50 {
        rig.step(&mut drive).expect("step");
    }
    rig.world.bodies[rig.link].add_torque(Vector::new(0.0, 0.0, 7.0), true);
    let w = &mut rig.world;
    drive
        .apply(
            &w.integration_parameters,
            &mut w.bodies,
            &mut w.multibody_joints,
        )
        .expect("apply");
    let torque = drive.attachment(id).expect("attached").torque_nm();
    assert!(torque.abs() > 0.01);
    // The 7 N·m someone else added stays; last step's SEA torque was taken back and this
    // step's added.
    let user = w.bodies[rig.link].user_torque();
    assert!(
        (user.z - (7.0 + torque)).abs() < 1e-14,
        "{user:?} vs 7 + {torque}"
    );
    assert_eq!((user.x, user.y), (0.0, 0.0));
}

fn error_text(e: &RapierAdapterError) -> String {
    e.to_string()
}

#[test]
fn bad_input_is_an_error_naming_the_joint() {
    let sea = || SeaJoint::new(williamson1995()).expect("valid");
    let mut rig = SingleLinkRig::new(J, 1.0, 0.0).expect("rig");
    let mut drive = SeaDrive::new();
    let w = &mut rig.world;
    let attach = |drive: &mut SeaDrive, w: &mut PhysicsWorld, name: &str, h, axis| {
        drive.attach(name, &w.bodies, &mut w.multibody_joints, h, axis, sea())
    };

    let e = attach(
        &mut drive,
        w,
        "ghost",
        MultibodyJointHandle::invalid(),
        JointAxis::AngX,
    )
    .expect_err("unknown");
    assert!(matches!(e, RapierAdapterError::UnknownHandle { .. }));
    assert!(error_text(&e).contains("ghost"));

    let root = MultibodyJointHandle(rig.base.0);
    let e = attach(&mut drive, w, "root", root, JointAxis::AngX).expect_err("root");
    assert!(matches!(e, RapierAdapterError::RootLink { .. }));
    assert!(error_text(&e).contains("root"));

    for axis in [JointAxis::LinX, JointAxis::AngY] {
        let e = attach(&mut drive, w, "sideways", rig.joint, axis).expect_err("axis");
        assert!(
            matches!(e, RapierAdapterError::NotFreeAngular { .. }),
            "{e}"
        );
        assert!(error_text(&e).contains("sideways"));
    }

    let ball_body = w.insert_body(
        RigidBodyBuilder::dynamic().additional_mass_properties(MassProperties::new(
            Vector::ZERO,
            1.0,
            Vector::splat(0.01),
        )),
    );
    let ball = w
        .multibody_joints
        .insert(rig.link, ball_body, SphericalJointBuilder::new(), true)
        .expect("ball joint");
    let e = attach(&mut drive, w, "ball", ball, JointAxis::AngX).expect_err("spherical");
    assert!(
        matches!(e, RapierAdapterError::NotRevolute { count: 3, .. }),
        "{e}"
    );
    assert!(error_text(&e).contains("ball"));

    let kin_body = w.insert_body(
        RigidBodyBuilder::dynamic().additional_mass_properties(MassProperties::new(
            Vector::ZERO,
            1.0,
            Vector::splat(0.01),
        )),
    );
    let kinematic = w
        .multibody_joints
        .insert_kinematic(
            rig.link,
            kin_body,
            RevoluteJointBuilder::new(Vector::X),
            true,
        )
        .expect("kinematic joint");
    let e = attach(&mut drive, w, "puppet", kinematic, JointAxis::AngX).expect_err("kinematic");
    assert!(matches!(e, RapierAdapterError::Kinematic { .. }), "{e}");
    assert!(error_text(&e).contains("puppet"));

    attach(&mut drive, w, "first", rig.joint, JointAxis::AngX).expect("attach");
    let e = attach(&mut drive, w, "second", rig.joint, JointAxis::AngX).expect_err("twice");
    assert!(matches!(e, RapierAdapterError::AlreadyAttached { .. }));
    assert!(error_text(&e).contains("second") && error_text(&e).contains("first"));

    let bad = AttachOptions {
        rapier_damping_nm_s_per_rad: -1.0,
        ..AttachOptions::default()
    };
    let e = drive
        .attach_with(
            "negative",
            &w.bodies,
            &mut w.multibody_joints,
            kinematic,
            JointAxis::AngX,
            sea(),
            bad,
        )
        .expect_err("option");
    assert!(matches!(e, RapierAdapterError::BadOption { .. }));
    assert!(error_text(&e).contains("negative"));

    let mut params = w.integration_parameters;
    for dt in [0.0, -1e-3, f64::NAN] {
        params.dt = dt;
        let e = drive
            .apply(&params, &mut w.bodies, &mut w.multibody_joints)
            .expect_err("dt");
        assert!(matches!(e, RapierAdapterError::BadStep { .. }));
    }

    // A link body turned fixed (rapier itself would panic in its next step).
    w.bodies[rig.link].set_body_type(RigidBodyType::Fixed, true);
    let e = drive
        .apply(
            &w.integration_parameters,
            &mut w.bodies,
            &mut w.multibody_joints,
        )
        .expect_err("fixed link");
    assert!(matches!(e, RapierAdapterError::BadLinkBody { .. }), "{e}");
    assert!(error_text(&e).contains("first"));
    w.bodies[rig.link].set_body_type(RigidBodyType::Dynamic, true);

    // The joint removed after attaching: the link is now the root of its own multibody.
    w.multibody_joints.remove(rig.joint, true);
    let e = drive
        .apply(
            &w.integration_parameters,
            &mut w.bodies,
            &mut w.multibody_joints,
        )
        .expect_err("removed");
    assert!(matches!(e, RapierAdapterError::RootLink { .. }), "{e}");
    assert!(error_text(&e).contains("first"));

    let e = SingleLinkRig::new(0.01, 1.0, 0.2).expect_err("inertia below m·r²");
    assert!(matches!(e, RapierAdapterError::BadRig { .. }));
}

#[test]
fn a_refused_apply_leaves_the_last_torques_in_place() {
    // Two SEAs on a chain; the second's joint is removed after a step. `apply` must refuse
    // before it takes back any torque: the first link keeps the torque of the last step
    // (it used to be taken back before the second attachment was checked).
    let mut rig = SingleLinkRig::new(J, 1.0, 0.0).expect("rig");
    rig.world.gravity = Vector::ZERO;
    let w = &mut rig.world;
    let tip_body = w.insert_body(
        RigidBodyBuilder::dynamic().additional_mass_properties(MassProperties::new(
            Vector::ZERO,
            1.0,
            Vector::splat(0.01),
        )),
    );
    let tip = w
        .multibody_joints
        .insert(
            rig.link,
            tip_body,
            RevoluteJointBuilder::new(Vector::X),
            true,
        )
        .expect("tip joint");
    let mut drive = SeaDrive::new();
    for (name, h) in [("first", rig.joint), ("second", tip)] {
        let mut sea = SeaJoint::new(williamson1995()).expect("valid");
        sea.reset(0.0, 0.0, 0.02, 0.0).expect("finite");
        let id = drive
            .attach(name, &w.bodies, &mut w.multibody_joints, h, rig.axis, sea)
            .expect("attach");
        drive
            .joint_mut(id)
            .expect("attached")
            .set_command(Command::Torque { torque_nm: 0.5 })
            .expect("finite");
    }
    drive
        .apply(
            &w.integration_parameters,
            &mut w.bodies,
            &mut w.multibody_joints,
        )
        .expect("first step");
    let before = w.bodies[rig.link].user_torque();
    assert!(before.length() > 0.0, "no torque applied");
    w.multibody_joints.remove(tip, true);
    let e = drive
        .apply(
            &w.integration_parameters,
            &mut w.bodies,
            &mut w.multibody_joints,
        )
        .expect_err("removed joint");
    assert!(error_text(&e).contains("second"), "{e}");
    assert_eq!(w.bodies[rig.link].user_torque(), before);
}
