//! A 1 kg ball resting on the rubber-pad preset (`k = 1e5 N/m`, `α = 0.2 s/m`) at a 1 ms step,
//! released 20 µm from equilibrium, stays on the pad and its oscillation decays.
//!
//! This is why the contact forces enter rapier as velocity impulses before the step rather than
//! as `add_force`: rapier holds a user force over its 4 substeps while it moves the body, which
//! multiplies a stiff contact's oscillation by about `1 + (ω·dt)²·3/16` per step (`ω·dt` = 0.32
//! here: +1.9 % a step), far more than the rubber's damping removes, and the ball was seen to
//! hop off the pad within 0.1 s. A kick then drift is the symplectic Euler step, which adds no
//! energy for `ω·dt < 2`.
//!
//! Expected decay: at rest the Hunt–Crossley damping is a dashpot `(3/2)·α·m·g = 2.9 N·s/m`,
//! damping ratio `ζ = 2.9/(2·√(k·m)) = 0.0047`, so the amplitude falls by `e^(−ζ·ω·t)` = 0.26
//! between the first and the last 0.1 s of 1 s (symplectic Euler neither adds nor removes energy
//! on average). The bound, a factor below 0.5, leaves room for the sampling of the peaks.

use arm_sim::contact::{ContactWorld, Material};
use rapier3d::prelude::{ColliderBuilder, RigidBodyBuilder, Vector};

#[test]
fn ball_resting_on_rubber_at_1_ms_stays_put() {
    let (mass, g, dt, radius) = (1.0, 9.81, 1e-3, 0.02);
    let mut world = ContactWorld::new([0.0, -g, 0.0], dt).expect("valid world");
    let pad_body = world.bodies.insert(RigidBodyBuilder::fixed());
    let pad = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(0.2, 0.01, 0.2).translation(Vector::new(0.0, -0.01, 0.0)),
        pad_body,
        &mut world.bodies,
    );
    let rubber = Material::rubber();
    let equilibrium_y = radius - mass * g / rubber.stiffness_n_per_m;
    world
        .contacts
        .install(&mut world.colliders, pad, rubber)
        .expect("compliant");
    let ball = world
        .bodies
        .insert(RigidBodyBuilder::dynamic().translation(Vector::new(
            0.0,
            equilibrium_y - 2e-5,
            0.0,
        )));
    world.colliders.insert_with_parent(
        ColliderBuilder::ball(radius).mass(mass),
        ball,
        &mut world.bodies,
    );

    let mut amplitude = [0.0f64; 10];
    for i in 0..1000 {
        let in_contact = !world.step().is_empty();
        assert!(in_contact, "the ball left the pad at step {i}");
        let y = world.bodies[ball].translation().y;
        amplitude[i / 100] = amplitude[i / 100].max((y - equilibrium_y).abs());
    }
    let ratio = amplitude[9] / amplitude[0];
    println!("largest |y − y_eq| per 0.1 s: {amplitude:?}; last/first {ratio:.3}");
    assert!(ratio < 0.5, "not decaying: {amplitude:?}");
}
