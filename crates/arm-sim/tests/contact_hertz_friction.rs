//! Friction on a Hertzian pair: a 1 kg steel box (100 × 60 × 20 mm, its corners and edges taken
//! as rounded to 1 mm) slides at 0.5 m/s on a fixed steel plate under gravity. Its four corners
//! are Hertzian contacts; friction is the pair's Coulomb coefficient, the mean of the two
//! steels' 0.6, regularised below 1 mm/s. The box must slow at `μ·g`: after 50 ms its speed is
//! `0.5 − 0.6·9.81·0.05` = 0.2057 m/s, the 0.294 m/s it lost within 2 % (measured: 0.2072 m/s,
//! 0.5 % less lost).
//!
//! At 10 µs steps each corner's contact (about 2.5 N, `dF/dδ` ≈ 6e6 N/m on a quarter of the
//! box's mass: `ω·dt` ≈ 0.05) is well resolved. The box starts resting on its corners at zero
//! penetration, so it rings on them (Hunt–Crossley damping all but vanishes at such small
//! speeds); the friction follows the normal force, whose mean over the 50 ms (about 40 periods
//! of the ringing) is `m·g` to within the part of a period left over, under 1 %. The friction
//! torque also loads the leading corners, which leaves the sum unchanged. The regularisation
//! costs `ε²/(2·s²)`, under 1e-5 above 0.2 m/s. So 2 % leaves room without hiding a wrong
//! coefficient (the next plausible slip, the lumped law's `1/N_eff` or one corner's force, is off
//! by tens of per cent).

use arm_sim::contact::{ContactWorld, Material};
use rapier3d::dynamics::RigidBodyBuilder;
use rapier3d::geometry::ColliderBuilder;
use rapier3d::math::Vector;

const DT_S: f64 = 1e-5;
const G: f64 = 9.81;
const V0: f64 = 0.5;
const T_S: f64 = 0.05;

#[test]
fn box_slides_to_a_stop_at_mu_g() {
    let mut world = ContactWorld::new([0.0, 0.0, -G], DT_S).expect("valid world");
    let plate_body = world
        .bodies
        .insert(RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -0.05)));
    let plate = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(0.5, 0.5, 0.05).build(),
        plate_body,
        &mut world.bodies,
    );
    world
        .contacts
        .install(&mut world.colliders, plate, Material::steel())
        .expect("a Hertzian plate");
    let body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(0.0, 0.0, 0.01))
            .linvel(Vector::new(V0, 0.0, 0.0))
            .can_sleep(false),
    );
    let block = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(0.05, 0.03, 0.01).mass(1.0).build(),
        body,
        &mut world.bodies,
    );
    world
        .contacts
        .set_partner_material(block, Material::steel())
        .expect("steel");
    let steps = (T_S / DT_S).round() as usize;
    for _ in 0..steps {
        world.step();
    }
    let v = world.bodies[body].linvel().x;
    let expected = V0 - 0.6 * G * T_S;
    let lost_err = (V0 - v) / (V0 - expected) - 1.0;
    println!(
        "after {T_S} s: {v:.5} m/s vs v0 − μ·g·t {expected:.5} m/s (speed lost {:+.3} %)",
        100.0 * lost_err
    );
    assert!(lost_err.abs() < 0.02, "speed lost error {lost_err:.4}");
}
