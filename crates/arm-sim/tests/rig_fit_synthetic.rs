//! The second-order fit of the rig (thesis 6.2's "Matlab was then used to fit a simple transfer
//! function model") recovers a known system to 1 %: the thesis's own eq 6.1 and eq 6.3, sampled
//! at a sweep's 30 frequencies with a deterministic ±0.5 % magnitude and ±0.3° phase error on
//! every point.
//!
//! Tolerance: 1 %, the issue's. Errors of ±0.5 % spread over 30 points average down, so a fit
//! that weights the points by their relative error lands well inside 1 %. Levy's unweighted
//! equations, which favour high frequencies, miss eq 6.3's ζ by 2 % on these data (checked by
//! switching the weighting off): that is the failure this guards.

use arm_sim::rig::fit::{fit_second_order, Numerator};
use arm_sim::rig::sweep::log_spaced;
use num_complex::Complex64;

fn perturbed(w: &[f64], g: impl Fn(f64) -> Complex64) -> Vec<Complex64> {
    w.iter()
        .enumerate()
        .map(|(i, &w)| {
            // A fixed pattern: alternating signs with a slow wobble.
            let s = if i % 2 == 0 { 1.0 } else { -1.0 };
            let mag = 1.0 + 0.005 * s * (0.5 + 0.5 * (i as f64 * 0.7).cos());
            let phase = (0.3f64).to_radians() * -s;
            g(w) * Complex64::from_polar(mag, phase)
        })
        .collect()
}

fn check(numerator: Numerator, c: f64, a1: f64, a0: f64) {
    let w = log_spaced(3.0, 300.0, 30);
    let model = |w: f64| {
        let s = Complex64::new(0.0, w);
        let n = match numerator {
            Numerator::Constant => Complex64::new(c, 0.0),
            _ => c * s * s,
        };
        n / (s * s + a1 * s + a0)
    };
    let g = perturbed(&w, model);
    let f = fit_second_order(numerator, &w, &g).expect("fits");
    let wn = a0.sqrt();
    let zeta = a1 / (2.0 * wn);
    for (what, got, want) in [
        ("ωn", f.natural_frequency_rad_s, wn),
        ("ζ", f.damping_ratio, zeta),
        ("c", f.c, c),
    ] {
        assert!(
            (got / want - 1.0).abs() < 0.01,
            "{numerator:?}: {what} = {got}, want {want} within 1 %"
        );
    }
}

#[test]
fn recovers_eq_6_1_to_1_percent() {
    check(Numerator::Constant, 59.0, 7.89, 1475.0);
}

#[test]
fn recovers_eq_6_3_to_1_percent() {
    check(Numerator::SecondOrder, -44.0, 9.25, 1306.0);
}
