//! The sweep file format (`SWEEP.toml`): a base scenario, the actuator variants, and the
//! parameters to vary over a grid or a seeded random sample.
//!
//! ```toml
//! name = "strike_link_regions"
//! scenario = "strike_link_chest.toml"      # relative to this file
//! variants = ["sea", "stiff"]              # sea, stiff, stiff-open-loop
//!
//! [grid]                                    # every combination of the lists
//! "timeline[0].action.speed_rad_s" = [1.0, 2.0, 4.0]
//! "surfaces[0].material" = ["body:chest", "body:hand_fingers"]
//!
//! [random]                                  # and/or: `samples` rows drawn per grid point
//! samples = 10
//! seed = 7
//! "arm.initial_pose_rad.rig_output" = { uniform = [0.0, 0.2] }
//! ```
//!
//! A parameter is the dotted path of a value in the base scenario file (`a.b[2].c`); the value
//! must exist there (so a misspelt path is an error, not a silently ignored key), and each value
//! swept must make a valid scenario, which is checked for every row before anything runs.

use crate::overrides::{lookup, OverrideError};
use crate::sim::Variant;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// What can be wrong with a sweep file or its results.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The file cannot be read.
    #[error("cannot read sweep file `{path}`: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The file is not valid TOML or does not match the format.
    #[error("sweep file `{path}`: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// What was wrong.
        message: String,
    },
    /// A field with a bad value.
    #[error("sweep file `{path}`: `{field}` = {value}: {reason}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// The field.
        field: String,
        /// Its value.
        value: String,
        /// Why.
        reason: String,
    },
    /// A row's scenario is invalid.
    #[error("sweep file `{path}`, row {row} ({params}): {source}")]
    Row {
        /// The sweep file.
        path: PathBuf,
        /// The row.
        row: usize,
        /// Its parameters.
        params: String,
        /// Why its scenario is invalid.
        source: Box<crate::scenario::ScenarioError>,
    },
    /// A results table that cannot be read or written.
    #[error("results table `{path}`: {message}")]
    Table {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// `--shard` out of range.
    #[error("invalid shard `{0}`: give I/N with 0 ≤ I < N")]
    Shard(String),
    /// A results table that is not this sweep's: written by another plan (the plan hash
    /// differs), or with rows the plan does not have.
    #[error("results table `{path}` does not belong to sweep `{sweep}`: {message}")]
    Foreign {
        /// The table.
        path: PathBuf,
        /// The sweep file.
        sweep: PathBuf,
        /// What does not match.
        message: String,
    },
    /// SIGINT/SIGTERM stopped the sweep; the rows it finished are in the partial table.
    #[error("interrupted by a signal: the finished rows are in `{partial}`; run the same command again to resume")]
    Interrupted {
        /// The partial table.
        partial: PathBuf,
    },
    /// An output that cannot be written where it was asked for (another process holds it).
    #[error(transparent)]
    Output(#[from] crate::output::OutputError),
}

/// The sweep file, its rows and `--shard` are the caller's input; a results table that cannot
/// be read or written, or that another process is writing, is not.
impl crate::input_error::InputError for SweepError {
    fn is_input_error(&self) -> bool {
        match self {
            SweepError::Table { .. } | SweepError::Interrupted { .. } => false,
            SweepError::Output(e) => crate::input_error::InputError::is_input_error(e),
            _ => true,
        }
    }
}

/// A random parameter's distribution.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum Distribution {
    /// Uniform over `[lo, hi]`.
    Uniform([f64; 2]),
    /// One of the values, equally likely.
    Choice(Vec<toml::Value>),
}

/// The `[random]` table.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RandomSpec {
    /// Rows drawn per grid point.
    pub samples: usize,
    /// Seed of the draws.
    #[serde(default)]
    pub seed: u64,
    /// Parameters and their distributions.
    #[serde(flatten)]
    pub parameters: BTreeMap<String, Distribution>,
}

/// The `[envelope]` table: what the safety-envelope report needs beyond the results.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeSpec {
    /// The parameter whose values are the poses of the report (rows with equal values of it
    /// form one pose); none: one pose.
    #[serde(default)]
    pub pose_parameter: Option<String>,
    /// The robot's effective mass at the contact point per variant, kg, for the standard's
    /// closed form `v_max = F_max/√(μ·k)`; a variant left out gets no closed form.
    #[serde(default)]
    pub robot_effective_mass_kg: BTreeMap<String, f64>,
}

/// A whole sweep file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Name, for the report.
    pub name: String,
    /// The base scenario, relative to the sweep file.
    pub scenario: PathBuf,
    /// Actuator variants: `sea`, `stiff`, `stiff-open-loop`.
    #[serde(default = "default_variants")]
    pub variants: Vec<String>,
    /// Physics step for the stiff variants, s (they need a far shorter one: see the README);
    /// the SEA rows use the scenario's own.
    #[serde(default = "default_stiff_dt")]
    pub stiff_dt_s: f64,
    /// Grid parameters: every combination of the lists.
    #[serde(default)]
    pub grid: BTreeMap<String, Vec<toml::Value>>,
    /// Random parameters.
    #[serde(default)]
    pub random: Option<RandomSpec>,
    /// The envelope report's settings.
    #[serde(default)]
    pub envelope: Option<EnvelopeSpec>,
}

fn default_variants() -> Vec<String> {
    vec!["sea".to_string()]
}

fn default_stiff_dt() -> f64 {
    2.5e-5
}

/// A variant by its name in the sweep file.
pub fn parse_variant(name: &str) -> Option<Variant> {
    match name {
        "sea" => Some(Variant::Sea),
        "stiff" => Some(Variant::Stiff),
        "stiff-open-loop" => Some(Variant::StiffOpenLoop),
        _ => None,
    }
}

/// Why a parameter path is refused: it names no value of the base scenario.
pub(super) fn unknown_parameter(e: OverrideError) -> String {
    format!("unknown parameter of the base scenario: {e}")
}

/// A sweep file with its location.
#[derive(Debug, Clone)]
pub struct LoadedSweep {
    /// The file's contents.
    pub sweep: SweepFile,
    /// Its path.
    pub path: PathBuf,
    /// The base scenario's path, resolved.
    pub scenario_path: PathBuf,
    /// The base scenario as TOML, for the overrides.
    pub scenario_toml: toml::Value,
    /// The variants, parsed.
    pub variants: Vec<Variant>,
    /// How many rows it has ([`super::plan::row_count`]).
    pub rows: usize,
    /// Its plan hash ([`super::plan::plan_hash`]).
    pub plan_hash: String,
}

/// The most random samples per grid point.
pub const MAX_SAMPLES: usize = 1_000_000;

/// Reads and checks a sweep file, refusing more than
/// [`DEFAULT_MAX_ROWS`](super::plan::DEFAULT_MAX_ROWS) rows (each row's scenario is checked by
/// [`super::plan::row_scenario`]).
pub fn load_sweep(path: &Path) -> Result<LoadedSweep, SweepError> {
    load_sweep_limited(path, super::plan::DEFAULT_MAX_ROWS)
}

/// [`load_sweep`], refusing more than `max_rows` rows (`arm-sim sweep --max-rows`).
pub fn load_sweep_limited(path: &Path, max_rows: usize) -> Result<LoadedSweep, SweepError> {
    let text = std::fs::read_to_string(path).map_err(|source| SweepError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_sweep(path, &text, max_rows)
}

/// [`load_sweep_limited`] from the sweep file's text (`path` names it in messages; the base
/// scenario is read from disk, relative to it): for tools, and for fuzzing the reader (`fuzz/`).
pub fn parse_sweep(path: &Path, text: &str, max_rows: usize) -> Result<LoadedSweep, SweepError> {
    let sweep: SweepFile = toml::from_str(text).map_err(|e| SweepError::Parse {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let bad = |field: &str, value: String, reason: &str| SweepError::Invalid {
        path: path.to_path_buf(),
        field: field.to_string(),
        value,
        reason: reason.to_string(),
    };
    let scenario_path = path
        .parent()
        .unwrap_or(Path::new("."))
        .join(&sweep.scenario);
    let scenario_text = std::fs::read_to_string(&scenario_path).map_err(|e| {
        bad(
            "scenario",
            scenario_path.display().to_string(),
            &format!("cannot read it: {e}"),
        )
    })?;
    let scenario_toml: toml::Value = toml::from_str(&scenario_text).map_err(|e| {
        bad(
            "scenario",
            scenario_path.display().to_string(),
            &format!("not valid TOML: {e}"),
        )
    })?;
    if let Some(reason) = crate::output::file_name_problem(&sweep.name) {
        return Err(bad(
            "name",
            format!("{:?}", sweep.name),
            &format!("{reason}; {}", crate::output::FILE_NAME_RULE),
        ));
    }
    if sweep.variants.is_empty() {
        return Err(bad("variants", "[]".to_string(), "must name at least one"));
    }
    let mut variants = Vec::new();
    for v in &sweep.variants {
        variants.push(parse_variant(v).ok_or_else(|| {
            bad(
                "variants",
                format!("\"{v}\""),
                "unknown variant (known: sea, stiff, stiff-open-loop)",
            )
        })?);
    }
    // Each row's duration checks the step count (`plan::row_scenario`); the range is checked
    // here, so `stiff_dt_s = 1.0` is refused even before the rows are made.
    let max_dt = crate::scenario::load::MAX_DT_S;
    if !(sweep.stiff_dt_s.is_finite() && sweep.stiff_dt_s > 0.0 && sweep.stiff_dt_s <= max_dt) {
        return Err(bad(
            "stiff_dt_s",
            format!("{:?}", sweep.stiff_dt_s),
            &format!("must be in (0, {max_dt}] s, and give 1 to 1e8 steps over each row's run"),
        ));
    }
    for (name, values) in &sweep.grid {
        if values.is_empty() {
            return Err(bad(
                &format!("grid.\"{name}\""),
                "[]".to_string(),
                "empty range: give at least one value",
            ));
        }
        lookup(&scenario_toml, name).map_err(|e| {
            bad(
                &format!("grid.\"{name}\""),
                name.clone(),
                &unknown_parameter(e),
            )
        })?;
    }
    if let Some(r) = &sweep.random {
        if !(1..=MAX_SAMPLES).contains(&r.samples) {
            return Err(bad(
                "random.samples",
                r.samples.to_string(),
                &format!("must be in [1, {MAX_SAMPLES}]"),
            ));
        }
        for (name, d) in &r.parameters {
            let field = format!("random.\"{name}\"");
            lookup(&scenario_toml, name)
                .map_err(|e| bad(&field, name.clone(), &unknown_parameter(e)))?;
            if sweep.grid.contains_key(name) {
                return Err(bad(&field, name.clone(), "is also a grid parameter"));
            }
            match d {
                Distribution::Uniform([lo, hi]) => {
                    if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                        return Err(bad(
                            &field,
                            format!("uniform = [{lo}, {hi}]"),
                            "empty range: needs finite lo ≤ hi",
                        ));
                    }
                }
                Distribution::Choice(v) if v.is_empty() => {
                    return Err(bad(&field, "choice = []".to_string(), "empty range"));
                }
                Distribution::Choice(_) => {}
            }
        }
    }
    if let Some(e) = &sweep.envelope {
        if let Some(p) = &e.pose_parameter {
            let known = sweep.grid.contains_key(p)
                || sweep
                    .random
                    .as_ref()
                    .is_some_and(|r| r.parameters.contains_key(p));
            if !known {
                return Err(bad(
                    "envelope.pose_parameter",
                    p.clone(),
                    "is not a parameter of this sweep",
                ));
            }
        }
        for (v, m) in &e.robot_effective_mass_kg {
            if parse_variant(v).is_none() {
                return Err(bad(
                    "envelope.robot_effective_mass_kg",
                    v.clone(),
                    "unknown variant",
                ));
            }
            if !(m.is_finite() && *m > 0.0) {
                return Err(bad(
                    &format!("envelope.robot_effective_mass_kg.{v}"),
                    m.to_string(),
                    "must be finite and > 0",
                ));
            }
        }
    }
    let mut loaded = LoadedSweep {
        sweep,
        path: path.to_path_buf(),
        scenario_path,
        scenario_toml,
        variants,
        rows: 0,
        plan_hash: String::new(),
    };
    let sizes = || {
        let mut s: Vec<String> = loaded
            .sweep
            .grid
            .values()
            .map(|v| v.len().to_string())
            .collect();
        if let Some(r) = &loaded.sweep.random {
            s.push(format!("{} samples", r.samples));
        }
        s.push(format!("{} variants", loaded.variants.len()));
        s.join(" × ")
    };
    loaded.rows = match super::plan::row_count(&loaded) {
        None => {
            return Err(bad(
                "grid",
                sizes(),
                "the number of rows overflows: sweep fewer parameters or values",
            ))
        }
        Some(n) if n > max_rows => {
            return Err(bad(
                "grid",
                format!("{} = {n} rows", sizes()),
                &format!("more than the {max_rows} allowed; pass `--max-rows {n}` if you mean it"),
            ))
        }
        Some(n) => n,
    };
    loaded.plan_hash = super::plan::plan_hash(&loaded);
    Ok(loaded)
}
