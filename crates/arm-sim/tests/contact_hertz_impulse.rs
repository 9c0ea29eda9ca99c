//! The impulse of a damped Hertzian impact: a 50 g steel ball of radius 10 mm strikes a fixed
//! plate at 1 m/s, both of a steel whose restitution is 0.5 at 1 m/s (the Hunt–Crossley damping
//! `α` from `arm_sim::contact::hunt_crossley::alpha_for_restitution`, the exact relation
//! `a·(1 + e) = ln((1 + a)/(1 − a·e))`, `a = (3/2)·α·v`), no friction, without gravity. The
//! impulse `Σ F·dt` and the rebound are within 2 % of `m·v·(1 + e)` and `e·v`, free and on a
//! pendulum link (effective mass `m_eff` at the ball). A second impact at 0.5 m/s checks the
//! restitution's dependence on speed, `e(α·v)`, as the same relation gives it (0.673).
//!
//! At a 1 µs step the contact lasts about 80 steps. The damping force uses the penetration rate
//! of the step's start (free body: symplectic Euler, whose dissipation per step is first-order
//! accurate, so the rebound errs by order `(1 − e)·dt/t` ≈ 0.6 %); the implicit midpoint of the
//! link takes it at mid-step (second order). `f64` velocities (rapier's `Real`) resolve 1e-16
//! m/s. Measured: impulse +0.0003 % and rebound +0.001 % free at 1 m/s, +0.0002 % and
//! +0.001 % at 0.5 m/s, +0.008 % and +0.025 % on the link. 2 % is the brief's bound; the
//! first-order `α = (1 − e)/v` this replaces would give `e` = 0.66 (a 10 % larger impulse), and
//! no damping an impulse 33 % larger.

mod hertz;

use arm_sim::contact::hunt_crossley::restitution_for_alpha;

const DT_S: f64 = 1e-6;

fn check(measured: hertz::Measured, mass_kg: f64, speed_m_s: f64, e: f64, what: &str) {
    let expected = mass_kg * speed_m_s * (1.0 + e);
    let err = measured.impulse_n_s / expected - 1.0;
    let rebound_err = measured.rebound_m_s / (e * speed_m_s) - 1.0;
    println!(
        "{what} at {speed_m_s} m/s: impulse {:.5e} N·s vs m·v·(1 + e) {expected:.5e} N·s \
         ({:+.3} %), rebound {:.4} m/s vs e·v {:.4} m/s ({:+.3} %), e = {e:.4}",
        measured.impulse_n_s,
        100.0 * err,
        measured.rebound_m_s,
        e * speed_m_s,
        100.0 * rebound_err
    );
    assert!(err.abs() < 0.02, "{what}: impulse error {err:.4}");
    assert!(
        rebound_err.abs() < 0.02,
        "{what}: rebound error {rebound_err:.4}"
    );
}

#[test]
fn free_ball_impulse_is_m_v_one_plus_e() {
    let steel = hertz::steel(0.5);
    let m = hertz::MASS_KG;
    check(
        hertz::free_impact(steel.clone(), steel.clone(), 1.0, DT_S),
        m,
        1.0,
        0.5,
        "free ball",
    );
    // Both sides' damping, averaged (equal here), at half the speed.
    let e = restitution_for_alpha(steel.damping, 0.5);
    assert!((e - 0.673).abs() < 1e-3, "{e}");
    check(
        hertz::free_impact(steel.clone(), steel, 0.5, DT_S),
        m,
        0.5,
        e,
        "free ball",
    );
}

#[test]
fn link_ball_impulse_is_m_v_one_plus_e() {
    let steel = hertz::steel(0.5);
    check(
        hertz::link_impact(steel.clone(), steel, 1.0, DT_S),
        hertz::link_effective_mass_kg(),
        1.0,
        0.5,
        "link ball",
    );
}
