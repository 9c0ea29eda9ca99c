//! The rigid-contact force helper: a 2 kg box resting on a rigid (aluminium) floor, solved by
//! rapier's own contact, reads `m·g` = 19.62 N upward within 1 %, and the floor reads the
//! opposite; checked at rapier's default step (1/60 s) and at the 1 ms step compliant scenarios
//! use, with a compliant pad (and a ball on it) in the same world, so the hooks run in the
//! same steps and must leave the rigid pair alone.
//!
//! Tolerance: at rest the box's momentum does not change, so over each step the contact impulse
//! equals `m·g·dt` exactly; what remains is the solver's residual motion (rapier's soft contact
//! settles the penetration to its allowed error and then holds it, velocities of order 1e-4 m/s
//! change the impulse by `m·Δv`, 1e-4 of `m·g·dt` at 1/60 s) and rapier's `f64` rounding
//! (1e-16, negligible). Averaging over the last 0.1 s removes any step-to-step jitter; 1 % is
//! ample and the brief's bound. Measured: +4.1e-8 at 1/60 s, +2.8e-7 at 1 ms (mean and worst
//! single step alike).

use arm_sim::contact::{ContactWorld, Material};
use rapier3d::prelude::{ColliderBuilder, RigidBodyBuilder, Vector};

const MASS_KG: f64 = 2.0;
const G_M_S2: f64 = 9.81;

fn resting_box_force(dt_s: f64) -> ([f64; 3], [f64; 3], f64) {
    let mut world = ContactWorld::new([0.0, -G_M_S2, 0.0], dt_s).expect("valid world");
    let floor_body = world.bodies.insert(RigidBodyBuilder::fixed());
    let mut floor = ColliderBuilder::cuboid(1.0, 0.05, 1.0)
        .translation(Vector::new(0.0, -0.05, 0.0))
        .build();
    Material::aluminium_rigid().apply_to_collider(&mut floor);
    let floor = world
        .colliders
        .insert_with_parent(floor, floor_body, &mut world.bodies);
    let half = 0.05f64;
    let box_body = world
        .bodies
        .insert(RigidBodyBuilder::dynamic().translation(Vector::new(0.0, half, 0.0)));
    let mut block = ColliderBuilder::cuboid(half, half, half)
        .mass(MASS_KG)
        .build();
    Material::aluminium_rigid().apply_to_collider(&mut block);
    let block = world
        .colliders
        .insert_with_parent(block, box_body, &mut world.bodies);

    // A compliant pad elsewhere, with a ball resting on it, so the hooks are active in the same
    // step: they must leave the rigid pair to rapier.
    let pad_body = world.bodies.insert(RigidBodyBuilder::fixed());
    let pad = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(0.1, 0.01, 0.1).translation(Vector::new(3.0, -0.01, 0.0)),
        pad_body,
        &mut world.bodies,
    );
    world
        .contacts
        .install(&mut world.colliders, pad, Material::rubber())
        .expect("compliant");
    let ball_body = world
        .bodies
        .insert(RigidBodyBuilder::dynamic().translation(Vector::new(3.0, 0.02, 0.0)));
    world.colliders.insert_with_parent(
        ColliderBuilder::ball(0.02).mass(1.0),
        ball_body,
        &mut world.bodies,
    );

    let steps = (1.0 / dt_s).round() as usize;
    let averaged = (0.1 / dt_s).round() as usize;
    let (mut on_box, mut on_floor, mut worst) = ([0.0; 3], [0.0; 3], 0.0f64);
    for i in 0..steps {
        world.step();
        if i >= steps - averaged {
            let b = world.rigid_contact_force(block).expect("valid dt");
            let f = world.rigid_contact_force(floor).expect("valid dt");
            assert_eq!(b.pairs_in_contact, 1);
            for k in 0..3 {
                on_box[k] += b.force_world_n[k] / averaged as f64;
                on_floor[k] += f.force_world_n[k] / averaged as f64;
            }
            worst = worst.max((b.normal_force_n / (MASS_KG * G_M_S2) - 1.0).abs());
        }
    }
    (on_box, on_floor, worst)
}

#[test]
fn box_on_rigid_floor_reads_mg() {
    let weight = MASS_KG * G_M_S2;
    for dt in [1.0 / 60.0, 1e-3] {
        let (on_box, on_floor, worst) = resting_box_force(dt);
        println!(
            "dt {dt:.5} s: on the box {on_box:?} N, on the floor {on_floor:?} N, m·g {weight} N; \
             mean error {:+.2e}, worst single step {worst:.2e}",
            on_box[1] / weight - 1.0
        );
        assert!((on_box[1] / weight - 1.0).abs() < 0.01, "box {on_box:?}");
        assert!(
            (on_floor[1] / weight + 1.0).abs() < 0.01,
            "floor {on_floor:?}"
        );
        assert!(on_box[0].abs() < 0.01 * weight && on_box[2].abs() < 0.01 * weight);
    }
}
