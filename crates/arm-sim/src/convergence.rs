//! Whether a scenario's step settings resolve its headline results.
//!
//! A scenario runs at its own physics step `dt` with its own count of rapier sub-steps. How
//! far that is from the answer is measured against a *reference*: the same scenario at
//! `dt / factor` (10 by default) with 4 rapier sub-steps, everything else equal. The headline
//! results compared are the ones a user reads off a run — per joint the peak gearbox torque and
//! the peak spring twist, per surface the impulse and, on compliant surfaces, the peak normal
//! force — and a setting *holds* when every one lies within [`TOLERANCE`] (3 %) of the
//! reference. A rigid surface's peak force is left out: rapier resolves a rigid impact within one
//! step, so its peak is the impact's impulse over `dt` and grows without bound as `dt` shrinks
//! (54 N at 1 ms, 626 N at 0.1 ms, 1279 N at 50 µs on the aluminium strike when aluminium was
//! rigid, now `aluminium_rigid`); its impulse converges. Hertzian surfaces (aluminium, steel:
//! `docs/contact.md`) are compliant, and their peak force is compared.
//!
//! Relative deviations of small numbers mean nothing (a wrist that carries 0.01 N·m while the
//! shoulder carries 3), so each deviation is taken relative to the larger of the reference
//! value and a tenth of the largest reference value of the same kind in the scenario (the
//! peak gearbox torques of all joints, say). The table prints the reference values, so a reader
//! sees which rows that floor touched.
//!
//! Whether the reference itself is converged is measured the same way, with `--check-reference`:
//! it is compared with a run at half its step.

use crate::contact::MaterialKind;
use crate::scenario::LoadedScenario;
use crate::sim::{run, RunOptions, RunResult, SimError, Variant};
use serde::Serialize;

/// The largest relative deviation from the reference for a setting to hold.
pub const TOLERANCE: f64 = 0.03;
/// rapier sub-steps of the reference runs.
pub const REFERENCE_SUBSTEPS: usize = 4;
/// Values below this fraction of the largest value of their kind are compared relative to it.
const FLOOR_FRACTION: f64 = 0.1;

/// A physics step and rapier sub-step count.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepSetting {
    /// Physics step, s.
    pub dt_s: f64,
    /// rapier sub-steps per step.
    pub substeps: usize,
}

/// One headline result, as the setting and the reference found it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Headline {
    /// What it is, e.g. `shoulder_pitch peak gearbox torque`.
    pub quantity: String,
    /// Its unit.
    pub unit: &'static str,
    /// With the setting.
    pub value: f64,
    /// With the reference.
    pub reference: f64,
    /// `|value − reference| / max(|reference|, floor)` (see the module docs).
    pub deviation: f64,
}

/// A scenario's setting against its reference.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Convergence {
    /// Scenario name.
    pub scenario: String,
    /// The setting checked.
    pub setting: StepSetting,
    /// The reference's.
    pub reference: StepSetting,
    /// Every headline result.
    pub headlines: Vec<Headline>,
    /// Whether both runs stayed finite and bounded.
    pub both_ran: bool,
}

impl Convergence {
    /// The largest deviation (infinite when a run diverged).
    pub fn worst(&self) -> f64 {
        if !self.both_ran {
            return f64::INFINITY;
        }
        self.headlines
            .iter()
            .map(|h| h.deviation)
            .fold(0.0, f64::max)
    }

    /// Whether every headline result lies within [`TOLERANCE`] of the reference.
    pub fn holds(&self) -> bool {
        self.worst() <= TOLERANCE
    }
}

/// `scenario` with its physics step and sub-steps replaced.
fn with_setting(scenario: &LoadedScenario, setting: StepSetting) -> LoadedScenario {
    let mut s = scenario.clone();
    s.scenario.world.dt_s = setting.dt_s;
    s.scenario.world.substeps = setting.substeps;
    s
}

/// Runs the SEA arm of `scenario` at `setting`.
pub fn run_at(scenario: &LoadedScenario, setting: StepSetting) -> Result<RunResult, SimError> {
    run(
        &with_setting(scenario, setting),
        &RunOptions {
            variant: Variant::Sea,
            log: None,
            ..RunOptions::default()
        },
    )
}

/// Whether each of `scenario`'s surfaces is compliant, in scenario order (a surface whose
/// material does not resolve counts as rigid: loading the scenario refuses it anyway).
pub fn compliant_surfaces(scenario: &LoadedScenario) -> Vec<bool> {
    scenario
        .scenario
        .surfaces
        .iter()
        .map(|s| {
            s.material
                .resolve()
                .is_ok_and(|(m, _)| m.kind == MaterialKind::Compliant)
        })
        .collect()
}

/// The headline results of two runs of one scenario, `value` from `a`, `reference` from `b`;
/// `compliant[k]` says whether surface `k` is compliant.
pub fn headlines(a: &RunResult, b: &RunResult, compliant: &[bool]) -> Vec<Headline> {
    let mut out = Vec::new();
    type Pick<T> = fn(&T) -> f64;
    let joint_kinds: [(&str, &'static str, Pick<crate::metrics::JointMetrics>); 2] = [
        ("peak gearbox torque", "N·m", |j| j.peak_gearbox_torque_nm),
        ("peak spring twist", "rad", |j| j.peak_spring_twist_rad),
    ];
    for (label, unit, pick) in joint_kinds {
        let floor = FLOOR_FRACTION * b.joints.iter().map(|j| pick(j).abs()).fold(0.0, f64::max);
        for (ja, jb) in a.joints.iter().zip(&b.joints) {
            out.push(headline(
                format!("{} {label}", jb.name),
                unit,
                pick(ja),
                pick(jb),
                floor,
            ));
        }
    }
    let contact_kinds: [(
        &str,
        &'static str,
        Pick<crate::metrics::ContactMetrics>,
        bool,
    ); 2] = [
        ("peak force", "N", |c| c.peak_force_n, true),
        ("impulse", "N·s", |c| c.impulse_ns, false),
    ];
    for (label, unit, pick, compliant_only) in contact_kinds {
        let counted = |k: usize| !compliant_only || compliant.get(k).copied().unwrap_or(false);
        let floor = FLOOR_FRACTION
            * b.contacts
                .iter()
                .enumerate()
                .filter(|(k, _)| counted(*k))
                .map(|(_, c)| pick(&c.metrics).abs())
                .fold(0.0, f64::max);
        for (k, (ca, cb)) in a.contacts.iter().zip(&b.contacts).enumerate() {
            if !counted(k) {
                continue;
            }
            out.push(headline(
                format!("{} {label}", cb.name),
                unit,
                pick(&ca.metrics),
                pick(&cb.metrics),
                floor,
            ));
        }
    }
    out
}

fn headline(
    quantity: String,
    unit: &'static str,
    value: f64,
    reference: f64,
    floor: f64,
) -> Headline {
    let scale = reference.abs().max(floor);
    let deviation = if scale > 0.0 {
        (value - reference).abs() / scale
    } else if value == reference {
        0.0
    } else {
        f64::INFINITY
    };
    Headline {
        quantity,
        unit,
        value,
        reference,
        deviation,
    }
}

/// Compares two finished runs of a scenario (`name`, surfaces `compliant`) at `setting` and
/// `reference`.
pub fn compare(
    name: &str,
    compliant: &[bool],
    (setting, a): (StepSetting, &RunResult),
    (reference, b): (StepSetting, &RunResult),
) -> Convergence {
    Convergence {
        scenario: name.to_string(),
        setting,
        reference,
        headlines: headlines(a, b, compliant),
        both_ran: a.diverged_at_s.is_none() && b.diverged_at_s.is_none(),
    }
}

/// The reference setting of a scenario whose step is `dt_s`: `dt_s / factor`, 4 sub-steps.
pub fn reference_setting(dt_s: f64, factor: u32) -> StepSetting {
    StepSetting {
        dt_s: dt_s / f64::from(factor.max(1)),
        substeps: REFERENCE_SUBSTEPS,
    }
}

/// Markdown for a set of comparisons: one summary row per scenario, then the details.
pub fn markdown(rows: &[Convergence]) -> String {
    let mut s = String::new();
    s.push_str("| scenario | setting | reference | worst headline deviation | within 3 % |\n");
    s.push_str("|---|---|---|---|---|\n");
    for r in rows {
        let worst = r
            .headlines
            .iter()
            .max_by(|a, b| a.deviation.total_cmp(&b.deviation));
        let what = match worst {
            Some(h) if r.both_ran => format!("{:.2} % ({})", 100.0 * h.deviation, h.quantity),
            _ => "a run diverged".to_string(),
        };
        s.push_str(&format!(
            "| {} | {} µs × {} | {} µs × {} | {} | {} |\n",
            r.scenario,
            fmt_us(r.setting.dt_s),
            r.setting.substeps,
            fmt_us(r.reference.dt_s),
            r.reference.substeps,
            what,
            if r.holds() { "yes" } else { "**no**" }
        ));
    }
    for r in rows {
        s.push_str(&format!(
            "\n**{}** ({} µs × {} against {} µs × {})\n\n| headline | setting | reference | deviation |\n|---|---|---|---|\n",
            r.scenario,
            fmt_us(r.setting.dt_s),
            r.setting.substeps,
            fmt_us(r.reference.dt_s),
            r.reference.substeps
        ));
        for h in &r.headlines {
            s.push_str(&format!(
                "| {} | {:.5} {u} | {:.5} {u} | {:.2} % |\n",
                h.quantity,
                h.value,
                h.reference,
                100.0 * h.deviation,
                u = h.unit
            ));
        }
    }
    s
}

fn fmt_us(dt_s: f64) -> String {
    let us = dt_s * 1e6;
    if (us - us.round()).abs() < 1e-9 {
        format!("{us:.0}")
    } else {
        format!("{us}")
    }
}

#[cfg(test)]
mod tests {
    use super::headline;

    #[test]
    fn small_values_are_measured_against_the_floor() {
        let h = headline("x".into(), "N", 0.011, 0.010, 0.3);
        assert!((h.deviation - 0.001 / 0.3).abs() < 1e-12);
        let h = headline("x".into(), "N", 3.09, 3.0, 0.3);
        assert!((h.deviation - 0.03).abs() < 1e-12);
        assert_eq!(headline("x".into(), "N", 0.0, 0.0, 0.0).deviation, 0.0);
        assert!(headline("x".into(), "N", 1.0, 0.0, 0.0)
            .deviation
            .is_infinite());
    }
}
