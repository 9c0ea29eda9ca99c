//! A 2 kg box resting on a compliant pad (linear, `n = 1`, `k = 1e5 N/m`) under gravity settles
//! at the penetration `δ = m·g/k = 1.962e-4 m`, to 1e-13 of it (the brief asks 1 %); rapier's
//! rigid contact takes no part.
//!
//! Tolerance: at rest the Hunt–Crossley damping vanishes (`δ̇ = 0`, taken from the box's
//! displacement over the step, which is exactly zero at rest; rapier's own velocity would read
//! `0.375·g·dt` pressing in after its 4 substeps, and the damping would then hold the box 5.5 %
//! short) and the explicit step's fixed point is exactly `k·δ = m·g`, so the integrator adds no
//! steady bias. What is left:
//! - the residual oscillation: with `α = 10 s/m` the equilibrium acts as a dashpot
//!   `(3/2)·α·m·g = 294 N·s/m`, damping ratio 0.33 at `ω = √(k/m) = 224 rad/s`; after 1 s it has
//!   decayed by `e^(−ζ·ω·t) ≈ e^(−73)`;
//! - `f64` rounding (rapier's `Real`): body positions near 0.05 m resolve to 1.1e-17 m, 5.6e-14
//!   of `δ` (the depth is a difference of such positions); parry's box–box clipping is exact up
//!   to that rounding.
//!
//! So the error should be of order 1e-13 at most; the test allows 1e-13, about twice the
//! rounding (measured: −1.8e-15 from parry's penetration, +5.3e-15 from the body's height).
//! With rapier's `f32` build the rounding was 2e-5 of `δ` and the bound the brief's 1 %.
//! The box is dropped from first touch (`δ = 0`, at rest) and the last 0.1 s are averaged.

use arm_sim::contact::{ContactWorld, Material, MaterialKind};
use rapier3d::prelude::{ColliderBuilder, RigidBodyBuilder, Vector};

const MASS_KG: f64 = 2.0;
const STIFFNESS_N_PER_M: f64 = 1e5;
const G_M_S2: f64 = 9.81;
const HALF_SIDE_M: f64 = 0.05;

#[test]
fn box_on_pad_settles_at_mg_over_k() {
    let mut world = ContactWorld::new([0.0, -G_M_S2, 0.0], 1e-3).expect("valid world");
    let pad_body = world.bodies.insert(RigidBodyBuilder::fixed());
    // Pad top face at y = 0.
    let pad = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(0.2, 0.01, 0.2).translation(Vector::new(0.0, -0.01, 0.0)),
        pad_body,
        &mut world.bodies,
    );
    let material = Material {
        name: "test pad".to_string(),
        kind: MaterialKind::Compliant,
        stiffness_n_per_m: STIFFNESS_N_PER_M,
        damping: 10.0,
        exponent: 1.0,
        friction: 0.8,
        restitution: 0.0,
        elastic: None,
    };
    world
        .contacts
        .install(&mut world.colliders, pad, material)
        .expect("compliant material");

    let box_body = world
        .bodies
        .insert(RigidBodyBuilder::dynamic().translation(Vector::new(0.0, HALF_SIDE_M, 0.0)));
    let box_collider = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(HALF_SIDE_M, HALF_SIDE_M, HALF_SIDE_M).mass(MASS_KG),
        box_body,
        &mut world.bodies,
    );

    let expected_m = MASS_KG * G_M_S2 / STIFFNESS_N_PER_M;
    let (steps, averaged) = (1100, 100);
    let (mut sum_sample, mut sum_pose, mut sum_force) = (0.0, 0.0, 0.0);
    for i in 0..steps {
        let samples = world.step();
        if i >= steps - averaged {
            assert_eq!(samples.len(), 1, "one contact pair: {samples:?}");
            sum_sample += samples[0].penetration_m;
            sum_force += samples[0].normal_force_n;
            let y = world.bodies[box_body].translation().y;
            sum_pose += HALF_SIDE_M - y;
        }
    }
    let n = averaged as f64;
    let (from_sample, from_pose, force) = (sum_sample / n, sum_pose / n, sum_force / n);
    let rel = |x: f64| (x - expected_m) / expected_m;
    println!(
        "m·g/k = {expected_m:.6e} m; parry penetration {from_sample:.6e} m ({:+.2e}); \
         body height {from_pose:.6e} m ({:+.2e}); normal force {force:.5} N vs m·g {:.5} N",
        rel(from_sample),
        rel(from_pose),
        MASS_KG * G_M_S2
    );
    assert!(rel(from_sample).abs() < 1e-13, "penetration {from_sample}");
    assert!(rel(from_pose).abs() < 1e-13, "pose {from_pose}");

    // Level: the four bottom corners share the load, so the box does not tip.
    let tilt = world.bodies[box_body].rotation().to_scaled_axis().length();
    assert!(tilt < 1e-4, "tilt {tilt} rad");
    // Rapier did not solve the pair: no manifold of its own.
    let rapier_pair = world.narrow_phase.contact_pair(pad, box_collider);
    assert!(
        rapier_pair.is_none_or(|p| !p.has_any_active_contact()),
        "rapier has an active contact for the compliant pair"
    );
}
