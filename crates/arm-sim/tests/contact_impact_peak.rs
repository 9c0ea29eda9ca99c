//! A 1-DOF undamped impact: a free 1 kg ball at 0.5 m/s strikes a compliant pad (linear,
//! `k = 1e5 N/m`, `α = 0`, no friction) on a free 3 kg body, without gravity. The peak contact
//! force is within 5 % of `v·√(k·μ)` = 136.9 N, `μ = (1/m₁ + 1/m₂)⁻¹ = 0.75 kg`.
//!
//! Undamped linear contact is a half sine of the relative motion: `F(t) = v·√(k·μ)·sin(ω·t)`,
//! `ω = √(k/μ) = 365 rad/s`, lasting `T_c = π·√(μ/k) = 8.6 ms`. At `dt = 1e-4 s` (`ω·dt =
//! 0.037`, 86 steps per contact) the errors are:
//! - sampling: the largest sample is at most half a step from the peak, low by at most
//!   `1 − cos(π·dt/(2·T_c)) = 1.7e-4`;
//! - the explicit step: the force is computed once per step and given as a velocity kick before
//!   rapier moves the bodies, i.e. symplectic Euler, which conserves `v² + ω²x² − ω²·dt·x·v`
//!   exactly; at the peak (`v` ≈ 0) that puts `x_max` within `(ω·dt)²/4 ≈ 3e-4` of `v/ω`;
//! - first touch falls inside a step: an energy error of order `(ω·dt)² ≈ 0.1 %`.
//!
//! So the peak should be good to a few 1e-4. 5 % is the brief's bound; it would still hold at a
//! step ten times longer (the same kick-drift scheme of `m·ẍ = −k·x` at `ω·dt = 0.37` peaks
//! within 1 % of `v/ω` whatever the phase of first touch).

use arm_sim::contact::{ContactWorld, Material, MaterialKind};
use rapier3d::prelude::{ColliderBuilder, RigidBodyBuilder, Vector};

const M1_KG: f64 = 1.0;
const M2_KG: f64 = 3.0;
const K_N_PER_M: f64 = 1e5;
const V_M_S: f64 = 0.5;
const DT_S: f64 = 1e-4;

#[test]
fn peak_force_is_v_sqrt_k_mu() {
    let mut world = ContactWorld::new([0.0; 3], DT_S).expect("valid world");
    // The pad: a free slab whose -x face, at x = -0.01, is the compliant surface.
    let pad_body = world.bodies.insert(RigidBodyBuilder::dynamic());
    let pad = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(0.01, 0.1, 0.1).mass(M2_KG),
        pad_body,
        &mut world.bodies,
    );
    let material = Material {
        name: "undamped pad".to_string(),
        kind: MaterialKind::Compliant,
        stiffness_n_per_m: K_N_PER_M,
        damping: 0.0,
        exponent: 1.0,
        friction: 0.0,
        restitution: 1.0,
        elastic: None,
    };
    world
        .contacts
        .install(&mut world.colliders, pad, material)
        .expect("compliant material");
    // The ball, 1 mm short of the face, moving into it along +x through both centres of mass.
    let radius = 0.02;
    let ball_body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(-0.01 - radius - 0.001, 0.0, 0.0))
            .linvel(Vector::new(V_M_S, 0.0, 0.0)),
    );
    world.colliders.insert_with_parent(
        ColliderBuilder::ball(radius).mass(M1_KG),
        ball_body,
        &mut world.bodies,
    );

    let mu = 1.0 / (1.0 / M1_KG + 1.0 / M2_KG);
    let expected_peak = V_M_S * (K_N_PER_M * mu).sqrt();
    let expected_duration = std::f64::consts::PI * (mu / K_N_PER_M).sqrt();
    let (mut peak, mut steps_in_contact) = (0.0f64, 0usize);
    for _ in 0..400 {
        let samples = world.step();
        if let Some(s) = samples.first() {
            peak = peak.max(s.normal_force_n);
            if s.normal_force_n > 0.0 {
                steps_in_contact += 1;
            }
        }
    }
    let ratio = peak / expected_peak;
    let duration = steps_in_contact as f64 * DT_S;
    let (v1, v2) = (
        world.bodies[ball_body].linvel().x,
        world.bodies[pad_body].linvel().x,
    );
    println!(
        "peak {peak:.3} N vs v·√(kμ) {expected_peak:.3} N (ratio {ratio:.4}); contact \
         {duration:.5} s vs π√(μ/k) {expected_duration:.5} s; after: ball {v1:.4} m/s, pad \
         {v2:.4} m/s (elastic: {:.4}, {:.4})",
        (M1_KG - M2_KG) / (M1_KG + M2_KG) * V_M_S,
        2.0 * M1_KG / (M1_KG + M2_KG) * V_M_S
    );
    assert!((ratio - 1.0).abs() < 0.05, "peak ratio {ratio}");
}
