//! Fitting a second-order model to measured frequency-response points (thesis 6.2, where Matlab
//! fitted `59/(s² + 7.89 s + 1475)` to the force sweep and `−44 s²/(s² + 9.25 s + 1306)` to the
//! impedance sweep).
//!
//! The model is `G(s) = c·β(s)/(s² + a₁·s + a₀)` with `β = 1` (a force transfer) or `β = s²`
//! (an impedance). Multiplying out, `G·(a₀ + a₁·s) − c·β = −s²·G` is linear in `(a₀, a₁, c)`
//! (Levy's method); its real and imaginary parts at each frequency give two equations. Levy's
//! equations weight each point by `|D(jω)|`, which favours high frequencies, so they are
//! re-solved with weights `1/|D_prev(jω)|` from the previous solution (Sanathanan–Koerner
//! iteration) until the coefficients settle: the fixed point minimises the actual relative
//! error where the data fit the model.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

/// Sanathanan–Koerner iterations (each one solves a 3-unknown least-squares problem).
const ITERATIONS: usize = 20;

/// The numerator's shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Numerator {
    /// `c`: a force transfer, `T_l/T_m` (eq 6.1).
    Constant,
    /// `c·s²`: an impedance, `T_l/θ_l`, in the thesis's form (eq 6.3).
    SecondOrder,
    /// `c·s² + d·s`: an impedance with motor-side damping (eq 3.5 with `b`: at low frequency
    /// the unpowered actuator is a damper `−b·s` as much as a mass).
    SecondOrderDamped,
}

/// A fitted `c·β(s)/(s² + a₁·s + a₀)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SecondOrderFit {
    /// The numerator's shape.
    pub numerator: Numerator,
    /// The numerator coefficient `c` (N·m per N·m·s⁻² for a force transfer, N·m/rad for an
    /// impedance).
    pub c: f64,
    /// The numerator's `s` coefficient `d` ([`Numerator::SecondOrderDamped`] only, else 0).
    pub d: f64,
    /// `a₁`, 1/s.
    pub a1: f64,
    /// `a₀`, 1/s².
    pub a0: f64,
    /// Natural frequency `√a₀`, rad/s.
    pub natural_frequency_rad_s: f64,
    /// Damping ratio `a₁/(2√a₀)`.
    pub damping_ratio: f64,
    /// RMS over the points of `|G_fit − G|/|G|`.
    pub rms_relative_error: f64,
}

impl SecondOrderFit {
    /// The fitted response at `w_rad_s`.
    pub fn response(&self, w_rad_s: f64) -> Complex64 {
        eval(self.numerator, [self.c, self.d], self.a1, self.a0, w_rad_s)
    }

    /// The poles, rad/s (a complex pair when under-damped).
    pub fn poles(&self) -> [Complex64; 2] {
        let disc = Complex64::new(self.a1 * self.a1 / 4.0 - self.a0, 0.0).sqrt();
        let centre = Complex64::new(-self.a1 / 2.0, 0.0);
        [centre + disc, centre - disc]
    }
}

/// The numerator's basis functions at `s`: `N(s) = Σ coeff_i·basis_i(s)` (the second is 0 when
/// the form has one coefficient).
fn basis(numerator: Numerator, s: Complex64) -> [Complex64; 2] {
    let zero = Complex64::new(0.0, 0.0);
    match numerator {
        Numerator::Constant => [Complex64::new(1.0, 0.0), zero],
        Numerator::SecondOrder => [s * s, zero],
        Numerator::SecondOrderDamped => [s * s, s],
    }
}

fn unknowns(numerator: Numerator) -> usize {
    match numerator {
        Numerator::SecondOrderDamped => 4,
        _ => 3,
    }
}

fn eval(numerator: Numerator, c: [f64; 2], a1: f64, a0: f64, w: f64) -> Complex64 {
    let s = Complex64::new(0.0, w);
    let b = basis(numerator, s);
    (c[0] * b[0] + c[1] * b[1]) / (s * s + a1 * s + a0)
}

/// Why a fit failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    /// Too few usable points.
    #[error("a second-order fit needs at least 2 finite points at distinct positive frequencies; got {0}")]
    TooFewPoints(usize),
    /// The least-squares problem is singular (e.g. all points at one frequency).
    #[error("the fit's least-squares problem is singular")]
    Singular,
}

/// Fits `numerator` over `s² + a₁s + a₀` to the responses `g` at `w_rad_s` (rad/s). Points that
/// are not finite, or at a non-positive frequency, are skipped.
pub fn fit_second_order(
    numerator: Numerator,
    w_rad_s: &[f64],
    g: &[Complex64],
) -> Result<SecondOrderFit, FitError> {
    let points: Vec<(f64, Complex64)> = w_rad_s
        .iter()
        .zip(g)
        .filter(|(w, g)| w.is_finite() && **w > 0.0 && g.re.is_finite() && g.im.is_finite())
        .filter(|(_, g)| g.norm() > 0.0)
        .map(|(&w, &g)| (w, g))
        .collect();
    if points.len() < 2 {
        return Err(FitError::TooFewPoints(points.len()));
    }
    // Each equation is also divided by |G| so that the error is relative (a resonance peak
    // would otherwise outweigh every other point).
    let mut weights: Vec<f64> = points.iter().map(|(_, g)| 1.0 / g.norm()).collect();
    let m = unknowns(numerator);
    if points.len() * 2 < m {
        return Err(FitError::TooFewPoints(points.len()));
    }
    // Unknowns (a0, a1, c, [d]).
    let mut coeffs = [0.0; 4];
    for _ in 0..ITERATIONS {
        let rows = 2 * points.len();
        let mut a = DMatrix::<f64>::zeros(rows, m);
        let mut b = DVector::<f64>::zeros(rows);
        for (i, ((w, g), wt)) in points.iter().zip(&weights).enumerate() {
            let s = Complex64::new(0.0, *w);
            let nb = basis(numerator, s);
            let cols = [*g, *g * s, -nb[0], -nb[1]];
            let rhs = -s * s * *g;
            for (r, part) in [(2 * i, 0), (2 * i + 1, 1)] {
                let pick = |z: Complex64| if part == 0 { z.re } else { z.im };
                for (c, col) in cols.iter().take(m).enumerate() {
                    a[(r, c)] = wt * pick(*col);
                }
                b[r] = wt * pick(rhs);
            }
        }
        let svd = a.svd(true, true);
        let x = svd.solve(&b, 1e-12).map_err(|_| FitError::Singular)?;
        if !x.iter().all(|v| v.is_finite()) || svd.singular_values.min() <= 0.0 {
            return Err(FitError::Singular);
        }
        let mut next = [0.0; 4];
        next[..m].copy_from_slice(x.as_slice());
        let settled = next
            .iter()
            .zip(&coeffs)
            .all(|(n, o)| (n - o).abs() <= 1e-12 * n.abs().max(1e-300));
        coeffs = next;
        if settled {
            break;
        }
        for ((w, g), wt) in points.iter().zip(weights.iter_mut()) {
            let s = Complex64::new(0.0, *w);
            let d = s * s + coeffs[1] * s + coeffs[0];
            *wt = 1.0 / (d.norm() * g.norm()).max(1e-300);
        }
        // The relative weighting above already divides by |G|; SK divides by |D| as well, so
        // the equation error becomes the relative model error.
    }
    let [a0, a1, c, d] = coeffs;
    let rms = (points
        .iter()
        .map(|(w, g)| ((eval(numerator, [c, d], a1, a0, *w) - g).norm() / g.norm()).powi(2))
        .sum::<f64>()
        / points.len() as f64)
        .sqrt();
    let wn = if a0 > 0.0 { a0.sqrt() } else { f64::NAN };
    Ok(SecondOrderFit {
        numerator,
        c,
        d,
        a1,
        a0,
        natural_frequency_rad_s: wn,
        damping_ratio: a1 / (2.0 * wn),
        rms_relative_error: rms,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn synthetic(
        numerator: Numerator,
        c: [f64; 2],
        a1: f64,
        a0: f64,
    ) -> (Vec<f64>, Vec<Complex64>) {
        let w: Vec<f64> = (0..30).map(|i| 3.0 * 1.15f64.powi(i)).collect();
        let g = w.iter().map(|&w| eval(numerator, c, a1, a0, w)).collect();
        (w, g)
    }

    #[test]
    fn recovers_exact_second_order_systems() {
        for (numerator, c) in [
            (Numerator::Constant, [59.0, 0.0]),
            (Numerator::SecondOrder, [-44.0, 0.0]),
            (Numerator::SecondOrderDamped, [-45.6, -360.0]),
        ] {
            let (w, g) = synthetic(numerator, c, 7.89, 1475.0);
            let f = fit_second_order(numerator, &w, &g).expect("fits");
            assert!((f.a0 / 1475.0 - 1.0).abs() < 1e-9, "{f:?}");
            assert!((f.a1 / 7.89 - 1.0).abs() < 1e-9, "{f:?}");
            assert!((f.c / c[0] - 1.0).abs() < 1e-9, "{f:?}");
            assert!((f.d - c[1]).abs() < 1e-6 * c[1].abs().max(1.0), "{f:?}");
            assert!(f.rms_relative_error < 1e-9, "{f:?}");
        }
    }

    #[test]
    fn too_few_points_is_an_error() {
        assert_eq!(
            fit_second_order(Numerator::Constant, &[1.0], &[Complex64::new(1.0, 0.0)]),
            Err(FitError::TooFewPoints(1))
        );
    }
}
