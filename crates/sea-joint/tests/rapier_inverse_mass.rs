//! `MultibodyInverseMass` is rapier's own mass matrix, in `f64` and at the present
//! configuration.
//!
//! A chain of four links on revolute joints about different axes, one of them kinematic, the
//! others with armatures, in a generic pose, damping and springs off, at rest without
//! gravity: after one step (which leaves the pose as it was) rapier's factor
//! `Multibody::inv_augmented_mass` is of the same matrix, so `M⁻¹` from both must agree to the
//! round-off of two `f64` factorisations of a 3×3 matrix, DOF for DOF in the reduced numbering,
//! the kinematic DOF left out: measured 1.6e-15 of the largest entry (6.0e-7 with rapier's `f32`
//! build); allowed 2e-14, about ten times that. With rapier's default joint damping on, its
//! factor is of the augmented matrix (`h·d` on the diagonal) and differs by more (measured:
//! 1.4e-3; checked above 1e-5).
//!
//! After rapier's steps the configuration the multibody holds is the present one: loading before
//! and after `Multibody::forward_kinematics` gives the same bits. That is what lets a user that
//! cannot run it (arm-sim's contacts, which see the multibodies read-only) load the matrix the
//! SEA drive loads after running it.

use rapier3d::dynamics::{MassProperties, Multibody, RevoluteJointBuilder, RigidBodyBuilder};
use rapier3d::math::Vector;
use rapier3d::pipeline::PhysicsWorld;
use sea_joint::rapier::MultibodyInverseMass;

/// The chain: `(world, a handle of its multibody's joints)`.
fn chain() -> (PhysicsWorld, rapier3d::dynamics::MultibodyJointHandle) {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = 1e-3;
    let mut parent = world.insert_body(RigidBodyBuilder::fixed());
    let links = [
        (Vector::Z, 1.0, Vector::new(0.2, 0.0, 0.0), false),
        (Vector::Y, 0.5, Vector::new(0.15, 0.05, 0.0), false),
        (Vector::X, 0.3, Vector::new(0.1, 0.0, 0.03), true),
        (Vector::Z, 0.2, Vector::new(0.05, -0.02, 0.01), false),
    ];
    let mut last = None;
    for (k, (axis, mass, com, kinematic)) in links.into_iter().enumerate() {
        let body = world.insert_body(
            RigidBodyBuilder::dynamic()
                .can_sleep(false)
                .additional_mass_properties(MassProperties::new(
                    com,
                    mass,
                    Vector::new(0.002, 0.003, 0.004) * (k + 1) as f64,
                )),
        );
        let joint = RevoluteJointBuilder::new(axis).local_anchor1(if k == 0 {
            Vector::ZERO
        } else {
            Vector::new(0.3, 0.0, 0.0)
        });
        let handle = if kinematic {
            world
                .multibody_joints
                .insert_kinematic(parent, body, joint, true)
        } else {
            world.multibody_joints.insert(parent, body, joint, true)
        };
        last = handle;
        world.bodies[body].recompute_mass_properties_from_colliders(&world.colliders);
        parent = body;
    }
    let handle = last.expect("inserted");
    let (mb, _) = world.multibody_joints.get_mut(handle).expect("multibody");
    mb.forward_kinematics(&world.bodies, true);
    for (k, angle) in [0.4f64, -0.7, 0.3, 1.1].into_iter().enumerate() {
        if let Some(link) = mb.link_mut(k + 1) {
            link.joint.apply_displacement(&[angle]);
        }
    }
    mb.forward_kinematics(&world.bodies, true);
    mb.update_rigid_bodies(&mut world.bodies, true);
    for (g, a) in mb.armature_mut().iter_mut().enumerate() {
        *a = 0.001 * g as f64;
    }
    (world, handle)
}

/// `M⁻¹` from both, column by column in the reduced numbering: `(ours, rapier's)`.
fn both(mb: &Multibody, world: &PhysicsWorld) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let mut inverse = MultibodyInverseMass::new();
    assert!(inverse.load(mb, &world.bodies));
    let n = inverse.dofs();
    let lu = mb.inv_augmented_mass();
    assert_eq!(
        lu.l().nrows(),
        n,
        "rapier's factor leaves the kinematic DOF out too"
    );
    let mut ours = Vec::new();
    let mut theirs = Vec::new();
    for c in 0..n {
        let mut x = vec![0.0; n];
        x[c] = 1.0;
        assert!(inverse.solve(&mut x));
        ours.push(x);
        let mut y = rapier3d::na::DVector::<f64>::zeros(n);
        y[c] = 1.0;
        assert!(lu.solve_mut(&mut y));
        theirs.push(y.iter().copied().collect());
    }
    (ours, theirs)
}

fn largest_difference(a: &[Vec<f64>], b: &[Vec<f64>]) -> (f64, f64) {
    let diff = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let scale = a.iter().flatten().map(|x| x.abs()).fold(0.0, f64::max);
    (diff, scale)
}

#[test]
fn matches_rapiers_factor_without_damping() {
    let (mut world, handle) = chain();
    {
        let (mb, _) = world.multibody_joints.get_mut(handle).expect("multibody");
        mb.damping_mut().fill(0.0);
    }
    world.step();
    let (mb, _) = world.multibody_joints.get(handle).expect("multibody");
    let mut inverse = MultibodyInverseMass::new();
    assert!(inverse.load(mb, &world.bodies));
    assert_eq!(mb.ndofs(), 4);
    assert_eq!(inverse.dofs(), 3);
    let reduced: Vec<_> = (0..5).map(|d| inverse.reduced_index(d)).collect();
    assert_eq!(reduced, [Some(0), Some(1), None, Some(2), None]);
    let (ours, theirs) = both(mb, &world);
    let (diff, scale) = largest_difference(&ours, &theirs);
    println!("undamped: largest difference {diff:.3e} of {scale:.3e}");
    assert!(diff < 2e-14 * scale, "{diff:.3e} of {scale:.3e}");
    // A wrong-sized vector is refused.
    assert!(!inverse.solve(&mut [1.0; 4]));
}

#[test]
fn rapiers_factor_adds_the_damping() {
    // rapier's default 0.1 N·m·s/rad on each angular DOF, h = 0.25 ms: 2.5e-5 kg·m² more on
    // the diagonal of rapier's matrix.
    let (mut world, handle) = chain();
    world.step();
    let (mb, _) = world.multibody_joints.get(handle).expect("multibody");
    let (ours, theirs) = both(mb, &world);
    let (diff, scale) = largest_difference(&ours, &theirs);
    println!("rapier's default damping: largest difference {diff:.3e} of {scale:.3e}");
    assert!(diff > 1e-5 * scale, "{diff:.3e} of {scale:.3e}");
}

#[test]
fn not_factorised_without_mass_properties() {
    let mut world = PhysicsWorld::new();
    let base = world.insert_body(RigidBodyBuilder::fixed());
    let link = world.insert_body(RigidBodyBuilder::dynamic());
    let handle = world
        .multibody_joints
        .insert(base, link, RevoluteJointBuilder::new(Vector::Z), true)
        .expect("joint");
    let (mb, _) = world.multibody_joints.get_mut(handle).expect("multibody");
    mb.forward_kinematics(&world.bodies, true);
    let mut inverse = MultibodyInverseMass::new();
    assert!(!inverse.load(mb, &world.bodies));
    assert!(!inverse.is_factorised());
    assert_eq!(inverse.dofs(), 1);
    assert!(!inverse.solve(&mut [1.0]));
}

#[test]
fn after_a_step_the_configuration_is_already_the_present_one() {
    // rapier's step ends with forward kinematics, so a user that cannot run it (arm-sim's
    // contacts, before the drive) loads the matrix the drive loads after running it.
    let (mut world, handle) = chain();
    world.gravity = Vector::new(0.0, -9.81, 0.0);
    for _ in 0..20 {
        world.step();
    }
    let (mb, _) = world.multibody_joints.get_mut(handle).expect("multibody");
    let mut before = MultibodyInverseMass::new();
    assert!(before.load(mb, &world.bodies));
    mb.forward_kinematics(&world.bodies, true);
    let mut after = MultibodyInverseMass::new();
    assert!(after.load(mb, &world.bodies));
    for c in 0..before.dofs() {
        let mut x = vec![0.0; before.dofs()];
        x[c] = 1.0;
        let mut y = x.clone();
        assert!(before.solve(&mut x) && after.solve(&mut y));
        assert_eq!(x, y, "column {c}");
    }
}

/// `inverse_block` is the block of `M⁻¹` that `solve` gives column by column, for any choice
/// and order of DOFs: both are exact in `f64` up to the round-off of six-term sums (1e-12 of
/// the largest entry is a thousand times that).
#[test]
fn the_inverse_block_is_the_solves_block() {
    let (mut world, handle) = chain();
    world.step();
    let (mb, _) = world.multibody_joints.get(handle).expect("multibody");
    let mut inverse = MultibodyInverseMass::new();
    assert!(inverse.load(mb, &world.bodies));
    let n = inverse.dofs();
    let columns: Vec<Vec<f64>> = (0..n)
        .map(|c| {
            let mut x = vec![0.0; n];
            x[c] = 1.0;
            assert!(inverse.solve(&mut x));
            x
        })
        .collect();
    let scale = columns
        .iter()
        .flatten()
        .map(|x| x.abs())
        .fold(0.0, f64::max);
    let (mut scratch, mut w) = (Vec::new(), Vec::new());
    for dofs in [vec![0, 1, 2], vec![2, 0], vec![1], vec![2, 1, 0]] {
        assert!(inverse.inverse_block(&dofs, &mut scratch, &mut w));
        let k = dofs.len();
        for (a, &da) in dofs.iter().enumerate() {
            for (b, &db) in dofs.iter().enumerate() {
                let d = (w[a * k + b] - columns[db][da]).abs();
                assert!(
                    d <= 1e-12 * scale,
                    "{dofs:?} ({a}, {b}): {d:e} of {scale:e}"
                );
            }
        }
    }
    // An index past the reduced DOFs is refused, with the block zeroed.
    assert!(!inverse.inverse_block(&[0, n], &mut scratch, &mut w));
    assert!(w.iter().all(|&x| x == 0.0) && w.len() == 4);
}
