//! Hertz's peak force: a 50 g steel ball of radius 10 mm strikes a fixed steel plate at 0.5 m/s
//! with no damping (restitution 1) and no friction, without gravity, as a free body (impulses)
//! and on a one-link pendulum (a multibody link: the held force of the implicit midpoint). The
//! largest step force is within 2 % of `F = k·δ_max^(3/2)`, `k = (4/3)·E*·√R`,
//! `δ_max = (15·m·v²/(16·E*·√R))^(2/5)` (Johnson, *Contact Mechanics*, §11.4), with `E*` of steel
//! on steel (200 GPa, ν = 0.29: 109 GPa), `R` the ball's radius (the plate's face is flat) and `m`
//! the ball's mass, or the pendulum's effective mass at the ball.
//!
//! The contact lasts `t = 2.868·(m²/(R·E*²·v))^(1/5)` = 96 µs; stepped at 1 µs that is 96 steps.
//! The errors, against the 2 % bound (the brief's):
//! - sampling: the largest step force is within half a step of the peak, where the force is
//!   flat: low by at most about `(π·dt/t)²/8` = 1.3e-4;
//! - the step scheme: symplectic Euler (free body) and the implicit midpoint (link) err on the
//!   energy by order `(ω·dt)²` with `ω ≈ π/t`: 1e-3, which moves `δ_max` by less;
//! - `f64` poses (rapier's `Real`): the ball is within 20 mm of the origin, where `f64` resolves
//!   4e-18 m, against `δ_max` = 16 µm: 3e-13 on the depth, 4e-13 on the force.
//!
//! So the peak should be good to a few 1e-3 (measured: +0.008 % free, −0.022 % on the link);
//! 2 % leaves room without hiding a wrong law (the lumped law's `1/N_eff` share, a wrong radius
//! or modulus, are all tens of per cent away).

mod hertz;

const SPEED_M_S: f64 = 0.5;
const DT_S: f64 = 1e-6;

#[test]
fn free_ball_peak_force_is_hertz() {
    let measured = hertz::free_impact(hertz::steel(1.0), hertz::steel(1.0), SPEED_M_S, DT_S);
    let expected = hertz::closed_form(hertz::MASS_KG, SPEED_M_S);
    let err = measured.peak_n / expected.peak_force_n - 1.0;
    println!(
        "free ball: peak {:.2} N vs Hertz {:.2} N ({:+.3} %), δ_max {:.3e} m",
        measured.peak_n,
        expected.peak_force_n,
        100.0 * err,
        expected.max_compression_m
    );
    assert!(err.abs() < 0.02, "peak force error {err:.4}");
}

#[test]
fn link_ball_peak_force_is_hertz() {
    let measured = hertz::link_impact(hertz::steel(1.0), hertz::steel(1.0), SPEED_M_S, DT_S);
    let expected = hertz::closed_form(hertz::link_effective_mass_kg(), SPEED_M_S);
    let err = measured.peak_n / expected.peak_force_n - 1.0;
    println!(
        "link ball: peak {:.2} N vs Hertz {:.2} N ({:+.3} %)",
        measured.peak_n,
        expected.peak_force_n,
        100.0 * err
    );
    assert!(err.abs() < 0.02, "peak force error {err:.4}");
}
