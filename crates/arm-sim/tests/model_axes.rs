//! Each joint's axis (and origin) in the world frame at the zero pose is as designed in
//! `models/cog_arm.urdf`, both in the model's own f64 kinematics and in rapier after insertion,
//! with the base at the identity and at a turned, raised base pose; and a positive joint
//! coordinate in rapier turns the child the way the model's kinematics (the URDF's right-hand rule
//! about the axis) says.
//!
//! Design, arm outstretched along +x, z up (see the URDF header): shoulder_pitch −y,
//! shoulder_roll +z, elbow_yaw +x, elbow_pitch −y, wrist_pitch −y, wrist_roll +x; origins at the
//! shoulder (0), the elbow (0.30 m) and the wrist (0.58 m).
//!
//! Tolerances:
//! - f64 kinematics: the URDF's numbers are exact and the rotations are identities at the zero
//!   pose, so 1e-12 (a few ulps of 1 m).
//! - rapier: poses are `f64` (ε = 2.2e-16) and composed a handful of times (base pose, parent
//!   body pose, joint frame, `from_rotation_arc`): a unit axis errs by a few ε, a position by a
//!   few ε of the base's 1.2 m offset plus the 0.58 m reach; allowed 2e-14 for both (≈ 90ε;
//!   measured 1.9e-15 at most). With rapier's `f32` build (ε = 1.19e-7) this was 1e-5.

use arm_sim::model::ArmModel;
use rapier3d::prelude::*;
use std::path::Path;

const DESIGN_AXES: [(&str, [f64; 3]); 6] = [
    ("shoulder_pitch", [0.0, -1.0, 0.0]),
    ("shoulder_roll", [0.0, 0.0, 1.0]),
    ("elbow_yaw", [1.0, 0.0, 0.0]),
    ("elbow_pitch", [0.0, -1.0, 0.0]),
    ("wrist_pitch", [0.0, -1.0, 0.0]),
    ("wrist_roll", [1.0, 0.0, 0.0]),
];
const DESIGN_ORIGINS: [[f64; 3]; 6] = [
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0],
    [0.30, 0.0, 0.0],
    [0.30, 0.0, 0.0],
    [0.58, 0.0, 0.0],
    [0.58, 0.0, 0.0],
];
/// rapier's pose round-off allowed, m and unit-vector components (header).
const RAPIER_TOL: f64 = 2e-14;

fn arm() -> ArmModel {
    ArmModel::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/cog_arm.urdf"))
        .expect("load cog_arm")
}

fn v64(v: Vector) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// A base pose turned 30° about z and raised 1.2 m, as a scenario would place a shoulder.
fn raised_base() -> Pose {
    Pose::from_parts(
        Vector::new(0.1, -0.2, 1.2),
        Rotation::from_axis_angle(Vector::Z, 30f64.to_radians()),
    )
}

#[test]
fn model_kinematics_match_the_design() {
    let arm = arm();
    let names: Vec<&str> = arm.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, DESIGN_AXES.map(|(n, _)| n), "joint names and order");
    let q0 = arm.zero_configuration();
    let axes = arm.joint_axes_world(&q0).expect("axes");
    let origins = arm.joint_origins_world(&q0).expect("origins");
    for (k, (name, design)) in DESIGN_AXES.iter().enumerate() {
        assert!(
            close(axes[k], *design, 1e-12),
            "{name}: axis {:?}, designed {design:?}",
            axes[k]
        );
        assert!(
            close(origins[k], DESIGN_ORIGINS[k], 1e-12),
            "{name}: origin {:?}, designed {:?}",
            origins[k],
            DESIGN_ORIGINS[k]
        );
    }
    // The sign convention of the header: positive shoulder_pitch and elbow_pitch raise the hand.
    let hand = arm
        .links
        .iter()
        .position(|l| l.name == "hand_link")
        .expect("hand link");
    for joint in ["shoulder_pitch", "elbow_pitch", "wrist_pitch"] {
        let mut q = q0.clone();
        let k = names.iter().position(|n| *n == joint).expect("joint");
        q[k] = 0.3;
        let poses = arm.link_poses(&q).expect("poses");
        let (rot, pos) = poses[hand];
        let com_z: f64 = (0..3)
            .map(|c| rot[2][c] * arm.links[hand].com[c])
            .sum::<f64>()
            + pos[2];
        assert!(
            com_z > 0.0,
            "{joint} = +0.3 should raise the hand, hand COM z = {com_z}"
        );
    }
}

#[test]
fn rapier_axes_match_the_design() {
    let arm = arm();
    for base in [Pose::IDENTITY, raised_base()] {
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut multibody_joints = MultibodyJointSet::new();
        let handles = arm
            .insert(&mut bodies, &mut colliders, &mut multibody_joints, base)
            .expect("insert");
        for (k, (name, design)) in DESIGN_AXES.iter().enumerate() {
            let spec = arm.joint(name).expect("joint spec");
            let h = handles.joint(name).expect("joint handle");
            let (multibody, link_id) = multibody_joints.get(h).expect("multibody link");
            let link = multibody.link(link_id).expect("link");
            let parent = handles.link(&spec.parent_link).expect("parent body");
            let child = handles.link(&spec.child_link).expect("child body");
            assert_eq!(
                link.rigid_body_handle(),
                child,
                "{name}: the joint moves its child"
            );
            let frame1 = link.joint().data.local_frame1;
            let parent_pose = *bodies[parent].position();
            let axis = v64(parent_pose.rotation * (frame1.rotation * Vector::X));
            let origin = v64(parent_pose * frame1.translation);
            let want_axis = v64(base.rotation * Vector::new(design[0], design[1], design[2]));
            let o = DESIGN_ORIGINS[k];
            let want_origin = v64(base * Vector::new(o[0], o[1], o[2]));
            assert!(
                close(axis, want_axis, RAPIER_TOL),
                "{name}: rapier axis {axis:?}, designed {want_axis:?}"
            );
            assert!(
                close(origin, want_origin, RAPIER_TOL),
                "{name}: rapier origin {origin:?}, designed {want_origin:?}"
            );
        }
    }
}

#[test]
fn a_positive_rapier_coordinate_turns_the_child_as_the_model_does() {
    let arm = arm();
    let angle = 0.4;
    for (k, spec) in arm.joints.iter().enumerate() {
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut multibody_joints = MultibodyJointSet::new();
        let handles = arm
            .insert(
                &mut bodies,
                &mut colliders,
                &mut multibody_joints,
                Pose::IDENTITY,
            )
            .expect("insert");
        let h = handles.joint(&spec.name).expect("joint handle");
        let Some((multibody, link_id)) = multibody_joints.get_mut(h) else {
            panic!("{}: no multibody", spec.name);
        };
        let assembly_id = multibody.link(link_id).expect("link").assembly_id();
        let mut disp = vec![0.0; multibody.ndofs()];
        disp[assembly_id] = angle;
        multibody.apply_displacements(&disp);
        multibody.forward_kinematics(&bodies, false);

        let mut q = arm.zero_configuration();
        q[k] = angle;
        let want = arm.link_poses(&q).expect("model poses");
        let (multibody, _) = multibody_joints.get(h).expect("multibody");
        for (name, body) in &handles.links {
            let i = arm
                .links
                .iter()
                .position(|l| &l.name == name)
                .expect("link");
            let link_id = multibody_joints
                .rigid_body_link(*body)
                .expect("every arm body is a multibody link")
                .id;
            let link = multibody.link(link_id).expect("link");
            let got = link.local_to_world();
            let (rot, pos) = want[i];
            assert!(
                close(v64(got.translation), pos, RAPIER_TOL),
                "{} = {angle}: {name} at {:?} in rapier, {pos:?} in the model",
                spec.name,
                got.translation
            );
            for (c, unit) in [Vector::X, Vector::Y, Vector::Z].into_iter().enumerate() {
                let col = v64(got.rotation * unit);
                let want_col = rot.map(|row| row[c]);
                assert!(
                    close(col, want_col, RAPIER_TOL),
                    "{} = {angle}: {name} axis {c} is {col:?} in rapier, {want_col:?} in the model",
                    spec.name
                );
            }
        }
    }
}
