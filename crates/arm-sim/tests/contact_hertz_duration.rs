//! Hertz's contact duration: the undamped, frictionless impact of `contact_hertz_peak_force` (a
//! 50 g steel ball of radius 10 mm on a fixed steel plate at 0.5 m/s, free and on a pendulum
//! link) lasts within 2 % of `t = 2.868·(m²/(R·E*²·v))^(1/5)` = 96 µs (Johnson, *Contact
//! Mechanics*, §11.4: `2.94·δ_max/v`; the constant is derived in `arm_sim::contact::hertz`).
//!
//! The duration is the time the ball's surface spends below the plate's, from the ball's
//! height at each 1 µs step with the two crossings interpolated linearly (the gap is nearly
//! linear in time there, the force being zero at the crossing). The errors: the interpolation,
//! of order `(dt/t)²` = 1e-4; the step scheme's energy error, of order `(π·dt/t)²` = 1e-3, which
//! changes the duration by less; `f64` heights (rapier's `Real`), 4e-18 m at 0.5 m/s: 9e-18 s,
//! 1e-13 of `t`. So a few 1e-3 at most (measured: −0.006 % free, +0.010 % on the link); 2 % is
//! the brief's bound, and a wrong law (linear, or a wrong radius: the
//! duration scales as `R^(-1/5)`, so a factor of 2 in `R` moves it 13 %) is well outside it.

mod hertz;

const SPEED_M_S: f64 = 0.5;
const DT_S: f64 = 1e-6;

#[test]
fn free_ball_contact_lasts_hertz_time() {
    let measured = hertz::free_impact(hertz::steel(1.0), hertz::steel(1.0), SPEED_M_S, DT_S);
    let expected = hertz::closed_form(hertz::MASS_KG, SPEED_M_S);
    let err = measured.duration_s / expected.duration_s - 1.0;
    println!(
        "free ball: contact {:.3} µs vs Hertz {:.3} µs ({:+.3} %)",
        1e6 * measured.duration_s,
        1e6 * expected.duration_s,
        100.0 * err
    );
    assert!(err.abs() < 0.02, "duration error {err:.4}");
}

#[test]
fn link_ball_contact_lasts_hertz_time() {
    let measured = hertz::link_impact(hertz::steel(1.0), hertz::steel(1.0), SPEED_M_S, DT_S);
    let expected = hertz::closed_form(hertz::link_effective_mass_kg(), SPEED_M_S);
    let err = measured.duration_s / expected.duration_s - 1.0;
    println!(
        "link ball: contact {:.3} µs vs Hertz {:.3} µs ({:+.3} %)",
        1e6 * measured.duration_s,
        1e6 * expected.duration_s,
        100.0 * err
    );
    assert!(err.abs() < 0.02, "duration error {err:.4}");
}
