//! The scenario's declared limits checked against a run's result.

use super::result::RunResult;
use crate::scenario::LimitsSpec;

impl LimitsSpec {
    /// The limits `run` breached, in words (empty when none).
    pub fn check(&self, run: &RunResult) -> Vec<String> {
        let mut breaches = Vec::new();
        if let Some(max) = self.max_contact_force_n {
            for c in run.contacts.iter().filter(|c| c.metrics.peak_force_n > max) {
                breaches.push(format!(
                    "contact force on `{}` peaked at {:.1} N > {max} N",
                    c.name, c.metrics.peak_force_n
                ));
            }
        }
        for j in run
            .joints
            .iter()
            .filter(|j| j.yield_ratio > self.max_yield_ratio)
        {
            breaches.push(format!(
                "spring of `{}` twisted to {:.2}× its yield angle > {}",
                j.name, j.yield_ratio, self.max_yield_ratio
            ));
        }
        if let Some(max) = self.max_gearbox_rating_ratio {
            for j in run.joints.iter().filter(|j| j.gearbox_rating_ratio > max) {
                breaches.push(format!(
                    "gearbox of `{}` reached {:.2}× its intermittent rating > {max}",
                    j.name, j.gearbox_rating_ratio
                ));
            }
        }
        if self.require_stable && !run.stable {
            if let Some(t) = run.diverged_at_s {
                breaches.push(format!("the run diverged at {t:.3} s"));
            } else {
                for c in run.contacts.iter().filter(|c| !c.metrics.stable) {
                    let m = &c.metrics;
                    breaches.push(format!(
                        "contact on `{}` is not stable: {} ({:.3} N at {:.0} Hz over the final \
                     window; floor {:.3} N){}",
                        c.name,
                        m.verdict.label(),
                        m.oscillation_amplitude_n,
                        m.oscillation_frequency_hz,
                        m.residual_floor_n,
                        if m.oscillation_resolved {
                            ""
                        } else {
                            "; the step does not resolve that oscillation: rerun at a shorter step"
                        }
                    ));
                }
            }
        }
        breaches
    }
}
