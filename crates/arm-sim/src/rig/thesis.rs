//! The thesis's chapter 6 results as data (`data/williamson1995_ch6.toml`, embedded), so the rig
//! report and the tests compare against the same numbers.

use super::fit::{Numerator, SecondOrderFit};
use num_complex::Complex64;
use serde::Deserialize;

/// The embedded data file.
pub const THESIS_CH6_TOML: &str = include_str!("../../data/williamson1995_ch6.toml");

/// A transfer function the thesis identified: `c·β(s)/(s² + a₁s + a₀)`.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ThesisTransfer {
    /// Section, equation and figure.
    pub section: String,
    /// What was measured.
    pub what: String,
    /// `constant` or `second_order`.
    pub numerator: String,
    /// Numerator coefficient.
    pub c: f64,
    /// `a₁`, 1/s.
    pub a1: f64,
    /// `a₀`, 1/s².
    pub a0: f64,
    /// ωn the thesis quotes, rad/s.
    pub natural_frequency_rad_s: f64,
    /// ζ the thesis quotes.
    pub damping_ratio: f64,
    /// The thesis's remarks.
    pub note: String,
}

impl ThesisTransfer {
    /// As a [`SecondOrderFit`] (rms error 0), for plotting and evaluation.
    pub fn as_fit(&self) -> SecondOrderFit {
        SecondOrderFit {
            numerator: if self.numerator == "constant" {
                Numerator::Constant
            } else {
                Numerator::SecondOrder
            },
            c: self.c,
            d: 0.0,
            a1: self.a1,
            a0: self.a0,
            natural_frequency_rad_s: self.a0.sqrt(),
            damping_ratio: self.a1 / (2.0 * self.a0.sqrt()),
            rms_relative_error: 0.0,
        }
    }
}

/// Table 6.2 and 6.4.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ThesisClosedLoop {
    /// Section.
    pub section: String,
    /// Real parts of Table 6.2's predicted poles, rad/s.
    pub predicted_poles_re: Vec<f64>,
    /// Imaginary parts, rad/s.
    pub predicted_poles_im: Vec<f64>,
    /// The extra under-damped "pole" of the measured force response, rad/s.
    pub extra_resonance_force_rad_s: f64,
    /// The same in the measured impedance, rad/s.
    pub extra_resonance_impedance_rad_s: f64,
    /// High-frequency closed-loop impedance, as a stiffness, N·m/rad.
    pub high_frequency_impedance_nm_per_rad: f64,
    /// The thesis's remarks.
    pub note: String,
}

impl ThesisClosedLoop {
    /// The predicted poles.
    pub fn predicted_poles(&self) -> Vec<Complex64> {
        self.predicted_poles_re
            .iter()
            .zip(&self.predicted_poles_im)
            .map(|(&re, &im)| Complex64::new(re, im))
            .collect()
    }
}

/// 6.5.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ThesisKff {
    /// Section.
    pub section: String,
    /// The K_ff values measured.
    pub values: Vec<f64>,
    /// The value chosen.
    pub chosen: f64,
    /// The thesis's remarks.
    pub note: String,
}

/// 6.6.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ThesisContact {
    /// Section.
    pub section: String,
    /// The thesis's remarks.
    pub note: String,
}

/// 6.7.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ThesisLimits {
    /// Section.
    pub section: String,
    /// The test frequencies, rad/s.
    pub frequencies_rad_s: Vec<f64>,
    /// The tracking-error tolerance.
    pub error_tolerance: f64,
    /// Peak torque at 62.8 rad/s, N·m.
    pub peak_torque_at_62_8_nm: f64,
    /// Re Z of that peak, N·m/rad.
    pub peak_impedance_at_62_8_nm_per_rad: f64,
    /// Typical largest torque at 37.7 rad/s, N·m.
    pub peak_torque_at_37_7_nm: f64,
    /// The thesis's remarks.
    pub note: String,
}

/// Everything in the data file.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ThesisCh6 {
    /// Eq 6.1.
    pub force_open_loop: ThesisTransfer,
    /// Eq 6.3.
    pub impedance_open_loop: ThesisTransfer,
    /// 6.3–6.4.
    pub closed_loop: ThesisClosedLoop,
    /// 6.5.
    pub kff: ThesisKff,
    /// 6.6.
    pub contact: ThesisContact,
    /// 6.7.
    pub limits: ThesisLimits,
}

impl ThesisCh6 {
    /// The embedded data. It is checked by a unit test, so parsing cannot fail in a build that
    /// passed its tests.
    pub fn embedded() -> Self {
        toml::from_str(THESIS_CH6_TOML).expect("data/williamson1995_ch6.toml parses (unit-tested)")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_data_parses_and_matches_the_quoted_poles() {
        let t = ThesisCh6::embedded();
        let f = t.force_open_loop.as_fit();
        // The thesis quotes ωn and ζ from its own fits; they follow from a0 and a1.
        assert!((f.natural_frequency_rad_s - 38.406).abs() < 0.01);
        assert!((f.damping_ratio - 0.1027).abs() < 0.0005);
        let z = t.impedance_open_loop.as_fit();
        assert!((z.natural_frequency_rad_s - 36.14).abs() < 0.01);
        assert!((z.damping_ratio - 0.1280).abs() < 0.0005);
        assert_eq!(t.closed_loop.predicted_poles().len(), 5);
        assert_eq!(t.kff.values, vec![0.0, 0.27, 0.31, 0.54]);
    }
}
