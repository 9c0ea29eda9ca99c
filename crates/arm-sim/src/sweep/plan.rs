//! The rows of a sweep: every grid combination × random sample × variant, numbered in a fixed
//! order so that a row's id, and its parameters, do not depend on how the sweep is sharded or
//! resumed; and the scenario of each row, built by overriding the base scenario's values.

use super::spec::{unknown_parameter, Distribution, LoadedSweep, SweepError};
use crate::overrides::set;
use crate::scenario::{validate, LoadedScenario, Scenario, ScenarioError};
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

/// Every row of `sweep`, in id order.
pub fn plan(sweep: &LoadedSweep) -> Vec<Row> {
    let grid: Vec<(&String, &Vec<toml::Value>)> = sweep.sweep.grid.iter().collect();
    let combos: usize = grid.iter().map(|(_, v)| v.len()).product();
    let samples = sweep.sweep.random.as_ref().map_or(1, |r| r.samples);
    let mut rows = Vec::new();
    for c in 0..combos {
        let mut rem = c;
        let mut grid_params = Vec::new();
        // The last parameter varies fastest.
        let mut picks = vec![0; grid.len()];
        for (k, (_, values)) in grid.iter().enumerate().rev() {
            picks[k] = rem % values.len();
            rem /= values.len();
        }
        for (k, (name, values)) in grid.iter().enumerate() {
            grid_params.push(((*name).clone(), values[picks[k]].clone()));
        }
        for s in 0..samples {
            let mut params = grid_params.clone();
            if let Some(r) = &sweep.sweep.random {
                let mut state = splitmix(r.seed ^ splitmix((c * samples + s) as u64));
                for (name, d) in &r.parameters {
                    let v = match d {
                        Distribution::Uniform([lo, hi]) => {
                            toml::Value::Float(lo + (hi - lo) * unit(&mut state))
                        }
                        Distribution::Choice(values) => {
                            let i = ((unit(&mut state) * values.len() as f64) as usize)
                                .min(values.len() - 1);
                            values[i].clone()
                        }
                    };
                    params.push((name.clone(), v));
                }
            }
            for &variant in &sweep.variants {
                rows.push(Row {
                    id: rows.len(),
                    variant,
                    params: params.clone(),
                });
            }
        }
    }
    rows
}

/// The rows of shard `index` of `count` (ids ≡ index mod count).
pub fn shard(rows: Vec<Row>, index: usize, count: usize) -> Vec<Row> {
    rows.into_iter().filter(|r| r.id % count == index).collect()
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
    Ok(LoadedScenario {
        scenario,
        path: sweep.scenario_path.clone(),
    })
}
