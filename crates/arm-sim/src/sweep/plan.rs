//! The rows of a sweep: every grid combination × random sample × variant, numbered in a fixed
//! order so that a row's id, and its parameters, do not depend on how the sweep is sharded or
//! resumed; and the scenario of each row, built by overriding the base scenario's values.

use super::spec::{unknown_parameter, Distribution, LoadedSweep, SweepError};
use crate::overrides::set;
use crate::scenario::{step_problem, validate, LoadedScenario, Scenario, ScenarioError};
use crate::sim::Variant;

/// One run of the sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Position in the whole sweep (0-based), the same in every shard.
    pub id: usize,
    /// The actuators.
    pub variant: Variant,
    /// Parameter path and value, in the sweep file's order (grid then random, by name).
    pub params: Vec<(String, toml::Value)>,
}

impl Row {
    /// `path=value, ...` for messages.
    pub fn describe(&self) -> String {
        let mut s: Vec<String> = self
            .params
            .iter()
            .map(|(p, v)| format!("{p}={}", value_text(v)))
            .collect();
        s.push(format!("variant={}", self.variant.file_label()));
        s.join(", ")
    }
}

/// A TOML value as one table cell: strings bare, numbers as TOML writes them.
pub fn value_text(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// splitmix64: a seed per row from the sweep's seed and the row's draw index.
fn splitmix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = x;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Uniform in [0, 1) from a state, advancing it.
fn unit(state: &mut u64) -> f64 {
    *state = splitmix(*state);
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

/// Rows a sweep may have unless its caller allows more ([`super::spec::load_sweep_limited`]):
/// about a day of runs on a few cores, and a table of tens of megabytes.
pub const DEFAULT_MAX_ROWS: usize = 100_000;

/// How many rows `sweep` has: grid combinations × random samples × variants, or `None` when the
/// product does not fit a `usize` (a grid of 16 parameters × 16 values would wrap to 0).
pub fn row_count(sweep: &LoadedSweep) -> Option<usize> {
    let samples = sweep.sweep.random.as_ref().map_or(1, |r| r.samples);
    sweep
        .sweep
        .grid
        .values()
        .try_fold(1usize, |n, v| n.checked_mul(v.len()))?
        .checked_mul(samples)?
        .checked_mul(sweep.variants.len())
}

/// Row `id` of `sweep` (`id` < [`row_count`]), computed from its id alone: the last grid
/// parameter varies fastest, then the random sample, then the variant.
pub fn row(sweep: &LoadedSweep, id: usize) -> Row {
    let variants = sweep.variants.len().max(1);
    let samples = sweep.sweep.random.as_ref().map_or(1, |r| r.samples).max(1);
    let variant = sweep.variants[id % variants];
    let draw = id / variants;
    let (c, s) = (draw / samples, draw % samples);
    let mut params = Vec::new();
    let mut picks = Vec::with_capacity(sweep.sweep.grid.len());
    let mut rem = c;
    for values in sweep.sweep.grid.values().rev() {
        picks.push(rem % values.len().max(1));
        rem /= values.len().max(1);
    }
    for ((name, values), pick) in sweep.sweep.grid.iter().zip(picks.into_iter().rev()) {
        params.push((name.clone(), values[pick].clone()));
    }
    if let Some(r) = &sweep.sweep.random {
        // Seeded by the draw's index, so a row's values do not depend on the others.
        let mut state = splitmix(r.seed ^ splitmix((c * samples + s) as u64));
        for (name, d) in &r.parameters {
            let v = match d {
                Distribution::Uniform([lo, hi]) => {
                    toml::Value::Float(lo + (hi - lo) * unit(&mut state))
                }
                Distribution::Choice(values) => {
                    let i =
                        ((unit(&mut state) * values.len() as f64) as usize).min(values.len() - 1);
                    values[i].clone()
                }
            };
            params.push((name.clone(), v));
        }
    }
    Row {
        id,
        variant,
        params,
    }
}

/// Every row of `sweep`, in id order, made one at a time as the iterator is advanced (a sweep
/// of a million rows holds one at a time).
pub fn rows(sweep: &LoadedSweep) -> impl Iterator<Item = Row> + '_ {
    (0..row_count(sweep).unwrap_or(0)).map(move |id| row(sweep, id))
}

/// Every row of `sweep`, in id order, collected ([`rows`] without the collecting).
pub fn plan(sweep: &LoadedSweep) -> Vec<Row> {
    rows(sweep).collect()
}

/// The rows of shard `index` of `count` (ids ≡ index mod count), made lazily.
pub fn shard(sweep: &LoadedSweep, index: usize, count: usize) -> impl Iterator<Item = Row> + '_ {
    let total = row_count(sweep).unwrap_or(0);
    (index..total)
        .step_by(count.max(1))
        .map(move |id| row(sweep, id))
}

/// FNV-1a, 64 bits: a hash that is the same on every platform and in every version of Rust (the
/// standard library's is neither), so a table's plan hash can be checked anywhere.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// What decides a sweep's rows and their results, as text: the base scenario (as parsed), the
/// variants, the stiff rows' step (when there are stiff rows), the grid and the random sample.
/// The sweep's name and its `[envelope]` settings are left out: they change the report, not
/// the rows.
fn plan_text(sweep: &LoadedSweep) -> String {
    let mut t = String::from("arm-sim sweep plan 1\n");
    t.push_str(&format!("scenario {}\n", sweep.scenario_toml));
    t.push_str(&format!("variants {:?}\n", sweep.sweep.variants));
    if sweep.variants.iter().any(|v| *v != Variant::Sea) {
        t.push_str(&format!("stiff_dt_s {:e}\n", sweep.sweep.stiff_dt_s));
    }
    for (name, values) in &sweep.sweep.grid {
        let values: Vec<String> = values.iter().map(ToString::to_string).collect();
        t.push_str(&format!("grid {name:?} [{}]\n", values.join(", ")));
    }
    if let Some(r) = &sweep.sweep.random {
        t.push_str(&format!("random samples {} seed {}\n", r.samples, r.seed));
        for (name, d) in &r.parameters {
            match d {
                Distribution::Uniform([lo, hi]) => {
                    t.push_str(&format!("random {name:?} uniform {lo:e} {hi:e}\n"));
                }
                Distribution::Choice(values) => {
                    let values: Vec<String> = values.iter().map(ToString::to_string).collect();
                    t.push_str(&format!("random {name:?} choice [{}]\n", values.join(", ")));
                }
            }
        }
    }
    t
}

/// The plan hash of `sweep` (16 hex digits), written in every row of its table: a table whose
/// rows carry another hash belongs to another sweep, or to this one before its grid, sample,
/// variants, stiff step or base scenario changed, and is refused on merge and resume.
pub fn plan_hash(sweep: &LoadedSweep) -> String {
    format!("{:016x}", fnv1a(plan_text(sweep).as_bytes()))
}

/// The scenario of `row`: the base with the row's values, checked.
pub fn row_scenario(sweep: &LoadedSweep, row: &Row) -> Result<LoadedScenario, SweepError> {
    let row_err = |source: ScenarioError| SweepError::Row {
        path: sweep.path.clone(),
        row: row.id,
        params: row.describe(),
        source: Box::new(source),
    };
    let mut value = sweep.scenario_toml.clone();
    for (path, v) in &row.params {
        set(&mut value, path, v.clone()).map_err(|e| SweepError::Invalid {
            path: sweep.path.clone(),
            field: path.clone(),
            value: value_text(v),
            reason: unknown_parameter(e),
        })?;
    }
    let scenario: Scenario = value.try_into().map_err(|e: toml::de::Error| {
        row_err(ScenarioError::Parse {
            path: sweep.scenario_path.clone(),
            message: e.to_string(),
        })
    })?;
    validate(&scenario, &sweep.scenario_path).map_err(row_err)?;
    // The stiff rows step at the sweep's own step over this row's duration.
    if row.variant != Variant::Sea {
        if let Some(reason) = step_problem(sweep.sweep.stiff_dt_s, scenario.world.duration_s) {
            return Err(SweepError::Invalid {
                path: sweep.path.clone(),
                field: "stiff_dt_s".into(),
                value: format!("{:?}", sweep.sweep.stiff_dt_s),
                reason: format!("row {} ({}): {reason}", row.id, row.describe()),
            });
        }
    }
    Ok(LoadedScenario {
        scenario,
        path: sweep.scenario_path.clone(),
    })
}
