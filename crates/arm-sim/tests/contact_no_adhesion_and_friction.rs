//! Two properties of the compliant contact away from the static case:
//!
//! 1. No adhesion: the normal force never goes negative while the surfaces separate, even where
//!    the Hunt–Crossley law `k·δ·(1 + (3/2)·α·δ̇)` would pull (`δ̇ < −2/(3α)`). Checked where the
//!    law is clearly adhesive (a ball pulled out of the pad at 1 m/s with `α = 1 s/m`: the
//!    unclamped law gives −50 N at 1 mm) and on a driven separation (a ball resting in a heavily
//!    damped pad, `α = 10 s/m`, pulled off by 10·m·g). The clamp is exact (`max(0, ·)`), so the
//!    bound is exact too: no sample below 0 N, and a ball pulled out keeps its velocity to
//!    rapier's `f64` rounding (2e-15 m/s, a few ε of 1 m/s; measured: exactly) because nothing
//!    pulls it back (1e-6 m/s with rapier's `f32` build). A free bounce would not test this:
//!    Hunt–Crossley's exit speed only approaches `2/(3α)` from above, so its force never reaches
//!    zero before separation.
//! 2. Friction: a 1 kg block sliding at 1 m/s on a pad with `μ = 0.5` decelerates at `μ·g` =
//!    4.905 m/s², within 2 %. Fitted over the slip speeds 0.9 to 0.2 m/s, where the
//!    regularisation `s/√(s² + ε²)` (ε = 1 mm/s) is within `ε²/(2s²) ≤ 1.3e-5` of 1; the mean
//!    normal force over the window is `m·g` up to `m·Δv_y/(g·T)` relative: the block starts at
//!    its static penetration, level, and rocks once the friction torque (`μ·m·g·h`, h = 50 mm
//!    below the centre of mass) suddenly loads its front edge; the rocking decays under the
//!    pad's damping and leaves `v_y` of order 1e-3 m/s against `g·T` ≈ 1.4 m/s. So the error
//!    should be a few tenths of a percent at most (measured: ratio 0.99994); 2 % leaves room for
//!    a window that cuts a rocking cycle.

use arm_sim::contact::{ContactWorld, Material, MaterialKind};
use rapier3d::prelude::{ColliderBuilder, ColliderHandle, RigidBodyBuilder, Vector};

const K_N_PER_M: f64 = 1e5;

fn pad_material(alpha_s_per_m: f64, friction: f64) -> Material {
    Material {
        name: "pad".to_string(),
        kind: MaterialKind::Compliant,
        stiffness_n_per_m: K_N_PER_M,
        damping: alpha_s_per_m,
        exponent: 1.0,
        friction,
        restitution: 0.5,
        elastic: None,
    }
}

/// A fixed pad, top face at y = 0, registered compliant.
fn add_pad(world: &mut ContactWorld, material: Material) -> ColliderHandle {
    let body = world.bodies.insert(RigidBodyBuilder::fixed());
    let pad = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(1.0, 0.01, 0.5).translation(Vector::new(0.0, -0.01, 0.0)),
        body,
        &mut world.bodies,
    );
    world
        .contacts
        .install(&mut world.colliders, pad, material)
        .expect("compliant material");
    pad
}

#[test]
fn no_adhesive_force_when_pulled_out_fast() {
    let alpha = 1.0;
    let mut world = ContactWorld::new([0.0; 3], 1e-4).expect("valid world");
    add_pad(&mut world, pad_material(alpha, 0.0));
    // 1 mm into the pad, leaving it upwards at 1 m/s: δ̇ = −1 m/s < −2/(3α).
    let (radius, depth, speed) = (0.02f64, 1e-3f64, 1.0f64);
    let ball = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(0.0, radius - depth, 0.0))
            .linvel(Vector::new(0.0, speed, 0.0)),
    );
    world.colliders.insert_with_parent(
        ColliderBuilder::ball(radius).mass(1.0),
        ball,
        &mut world.bodies,
    );

    let mut contact_steps = 0;
    let mut most_adhesive_law = f64::INFINITY;
    for _ in 0..50 {
        let samples = world.step();
        for s in samples {
            contact_steps += 1;
            let law = K_N_PER_M * s.penetration_m * (1.0 + 1.5 * alpha * s.penetration_rate_m_s);
            most_adhesive_law = most_adhesive_law.min(law);
            assert!(s.normal_force_n >= 0.0, "adhesive sample {s:?}");
            assert_eq!(
                s.normal_force_n, 0.0,
                "pulled out faster than 2/(3α): {s:?}"
            );
        }
        let v = world.bodies[ball].linvel().y;
        assert!((v - speed).abs() < 2e-15, "pulled back: v = {v} m/s");
    }
    println!(
        "{contact_steps} steps in contact, unclamped law down to {most_adhesive_law:.2} N, \
         applied 0 N; exit velocity {} m/s",
        world.bodies[ball].linvel().y
    );
    assert!(contact_steps >= 9, "1 mm at 1 m/s is 10 steps of 0.1 ms");
    assert!(
        most_adhesive_law < -40.0,
        "the law was adhesive: {most_adhesive_law}"
    );
}

#[test]
fn no_adhesive_force_on_driven_separation() {
    let (alpha, g) = (10.0, 9.81);
    let mut world = ContactWorld::new([0.0, -g, 0.0], 1e-4).expect("valid world");
    add_pad(&mut world, pad_material(alpha, 0.0));
    let radius = 0.02f64;
    let ball = world
        .bodies
        .insert(RigidBodyBuilder::dynamic().translation(Vector::new(0.0, radius - 9.81e-5, 0.0)));
    world.colliders.insert_with_parent(
        ColliderBuilder::ball(radius).mass(1.0),
        ball,
        &mut world.bodies,
    );
    // Rest in the pad first, then pull off with 10·m·g, a user force the contact forces must
    // leave alone.
    for _ in 0..2000 {
        world.step();
    }
    let pull = Vector::new(0.0, 10.0 * g, 0.0);
    world.bodies[ball].add_force(pull, true);

    let (mut min_force, mut most_adhesive_law, mut clamped_steps) = (f64::INFINITY, 0.0f64, 0);
    for _ in 0..300 {
        let samples = world.step();
        for s in samples {
            min_force = min_force.min(s.normal_force_n);
            let law = K_N_PER_M * s.penetration_m * (1.0 + 1.5 * alpha * s.penetration_rate_m_s);
            most_adhesive_law = most_adhesive_law.min(law);
            if law < 0.0 {
                clamped_steps += 1;
            }
        }
        assert!(min_force >= 0.0, "adhesive force {min_force}");
    }
    // The pull is still the body's only user force (contact forces go in as impulses).
    assert_eq!(world.bodies[ball].user_force(), pull);
    println!(
        "driven separation: least force {min_force:.3} N, unclamped law down to \
         {most_adhesive_law:.3} N over {clamped_steps} clamped steps; ball at {} m/s",
        world.bodies[ball].linvel().y
    );
    assert!(
        clamped_steps > 0,
        "the separation never reached the adhesive range"
    );
    assert!(world.contacts.samples().is_empty(), "the ball left the pad");
}

#[test]
fn sliding_block_decelerates_at_mu_g() {
    let (mu, g, mass, half) = (0.5, 9.81, 1.0, 0.05f64);
    let dt = 1e-3;
    let mut world = ContactWorld::new([0.0, -g, 0.0], dt).expect("valid world");
    add_pad(&mut world, pad_material(10.0, mu));
    // Start at the static penetration m·g/k, sliding along +x.
    let block = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(-0.5, half - (mass * g / K_N_PER_M), 0.0))
            .linvel(Vector::new(1.0, 0.0, 0.0)),
    );
    world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(half, half, half).mass(mass),
        block,
        &mut world.bodies,
    );

    // Least-squares slope of vx(t) over the window 0.9 > vx > 0.2 m/s.
    let (mut n, mut st, mut sv, mut stt, mut stv) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let mut max_tilt = 0.0f64;
    let mut normal_sum = 0.0;
    for _ in 0..400 {
        let normal: f64 = world.step().iter().map(|s| s.normal_force_n).sum();
        let rb = &world.bodies[block];
        let (t, vx) = (world.time_s(), rb.linvel().x);
        max_tilt = max_tilt.max(rb.rotation().to_scaled_axis().length());
        if vx < 0.9 && vx > 0.2 {
            n += 1.0;
            st += t;
            sv += vx;
            stt += t * t;
            stv += t * vx;
            normal_sum += normal;
        }
    }
    let slope = (n * stv - st * sv) / (n * stt - st * st);
    let deceleration = -slope;
    let ratio = deceleration / (mu * g);
    let final_v = world.bodies[block].linvel().x;
    println!(
        "deceleration {deceleration:.4} m/s² vs μ·g {:.4} m/s² (ratio {ratio:.5}) over {n} \
         steps; mean normal force / m·g {:.5}; largest tilt {max_tilt:.2e} rad; final vx \
         {final_v:.2e} m/s",
        mu * g,
        normal_sum / n / (mass * g)
    );
    assert!((ratio - 1.0).abs() < 0.02, "ratio {ratio}");
}
