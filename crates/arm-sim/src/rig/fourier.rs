//! Single-frequency Fourier analysis (thesis 6.2): the complex amplitude of one known frequency in
//! a sampled signal, over a whole number of periods so that the mean and the other harmonics of
//! that frequency drop out.

use num_complex::Complex64;

/// The complex amplitude `X` of frequency `w_rad_s` in `values` sampled at `times_s`, such that
/// `x(t) ≈ Re(X·e^{jωt})` = `|X|·cos(ωt + arg X)`:
/// `X = (2/N)·Σ x_k·e^{−jωt_k}`, exact for a sinusoid when the samples are evenly spaced and
/// span a whole number of periods. NaN if the slices are empty or of different lengths.
pub fn complex_amplitude(values: &[f64], times_s: &[f64], w_rad_s: f64) -> Complex64 {
    if values.is_empty() || values.len() != times_s.len() {
        return Complex64::new(f64::NAN, f64::NAN);
    }
    let sum: Complex64 = values
        .iter()
        .zip(times_s)
        .map(|(&x, &t)| x * Complex64::from_polar(1.0, -w_rad_s * t))
        .sum();
    sum * (2.0 / values.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_amplitude_and_phase_and_ignores_offset_and_harmonics() {
        let w = 7.0;
        let period = std::f64::consts::TAU / w;
        let n = 3000;
        let dt = 3.0 * period / n as f64;
        let times: Vec<f64> = (0..n).map(|k| 0.5 + k as f64 * dt).collect();
        let values: Vec<f64> = times
            .iter()
            .map(|&t| 1.5 + 2.0 * (w * t + 0.3).cos() + 0.7 * (3.0 * w * t).sin())
            .collect();
        let x = complex_amplitude(&values, &times, w);
        assert!((x.norm() - 2.0).abs() < 1e-9, "{x}");
        assert!((x.arg() - 0.3).abs() < 1e-9, "{x}");
        assert!(complex_amplitude(&[], &[], w).re.is_nan());
    }
}
