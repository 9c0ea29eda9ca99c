//! The metric table: the one list of what a run reports — each metric's name, unit, where it
//! lives and how it is read from a [`RunResult`] — which the terminal table (`arm-sim run`), the
//! JSON summary and a sweep's CSV are all made from.
//!
//! Adding a metric is one row in [`MetricTable::standard`] (or [`MetricTable::push`] at run
//! time): it then shows in the terminal table, in the JSON (under its `key`, unless the result's
//! own serialisation already has it there) and, if it names a `column`, in the CSV, without
//! further edits.
//!
//! The built-in metrics are fields of the typed results ([`crate::metrics::ContactMetrics`],
//! [`crate::metrics::JointMetrics`], [`crate::safety::injury::InjuryMetrics`]), whose serde
//! serialisation is the JSON; the table names them, and a test checks that every key it names
//! is where it says.

use crate::sim::RunResult;
use serde_json::Value as Json;

/// What a metric is measured on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scope {
    /// The whole run (JSON: the run object).
    Run,
    /// Each surface (JSON: `contacts[i]`; the CSV reports one surface per row: the first body
    /// region, else the first surface).
    Surface,
    /// Each joint (JSON: `joints[i]`; the CSV reports the largest value over the joints).
    Joint,
}

/// One value of a metric.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number in the metric's unit, printed with its `digits`.
    Number(f64),
    /// A count.
    Count(u64),
    /// A yes/no.
    Flag(bool),
    /// Text.
    Text(String),
    /// A number the physics step did not resolve (a contact peak from too few samples): the
    /// terminal prints `unresolved`, the CSV and the JSON keep the number (the JSON beside its
    /// flag, `peak_resolved`).
    Unresolved(f64),
}

/// Reads a metric from a run: the run, and the surface or joint index for those scopes (0 for
/// [`Scope::Run`]). `None`: not measured (printed `—`, an empty CSV cell, absent from the JSON).
pub type ReadFn = fn(&RunResult, usize) -> Option<Value>;

/// When the terminal table shows a metric's row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shown {
    /// Always.
    Always,
    /// Only when one of the runs has a value (for example the injury measures, which only body
    /// regions have).
    WhenMeasured,
    /// Never (CSV or JSON only).
    Never,
}

/// One metric.
#[derive(Debug, Clone, Copy)]
pub struct Metric {
    /// Its key in the JSON, a dotted path within its scope's object (`injury.hic15`); `None`
    /// when it is not in the JSON (a wall-clock figure, a composite of other metrics).
    pub key: Option<&'static str>,
    /// Its column in a sweep's CSV, `None` for none.
    pub column: Option<&'static str>,
    /// What the terminal table calls it.
    pub label: &'static str,
    /// Its unit, printed after the label (empty for none).
    pub unit: &'static str,
    /// Decimals printed in the terminal table.
    pub digits: usize,
    /// What it is measured on.
    pub scope: Scope,
    /// When the terminal table shows it.
    pub shown: Shown,
    /// How it is read.
    pub read: ReadFn,
}

/// The metrics a run reports, in the order they are printed (and the CSV's columns, in the
/// order of the metrics that have one).
#[derive(Debug, Clone)]
pub struct MetricTable {
    metrics: Vec<Metric>,
}

fn num(x: f64) -> Option<Value> {
    Some(Value::Number(x))
}

fn surface(r: &RunResult, i: usize) -> Option<&crate::sim::SurfaceResult> {
    r.contacts.get(i)
}

fn injury(r: &RunResult, i: usize) -> Option<&crate::safety::injury::InjuryMetrics> {
    surface(r, i).and_then(|s| s.injury.as_ref())
}

fn joint(r: &RunResult, i: usize) -> Option<&crate::metrics::JointMetrics> {
    r.joints.get(i)
}

/// A metric shown always, in the JSON under `key` and in the CSV under `column`.
const fn metric(
    key: Option<&'static str>,
    column: Option<&'static str>,
    label: &'static str,
    unit: &'static str,
    digits: usize,
    scope: Scope,
    read: ReadFn,
) -> Metric {
    Metric {
        key,
        column,
        label,
        unit,
        digits,
        scope,
        shown: Shown::Always,
        read,
    }
}

const fn when_measured(m: Metric) -> Metric {
    Metric {
        shown: Shown::WhenMeasured,
        ..m
    }
}

const fn hidden(m: Metric) -> Metric {
    Metric {
        shown: Shown::Never,
        ..m
    }
}

impl MetricTable {
    /// The metrics `arm-sim` reports.
    pub fn standard() -> Self {
        use Scope::{Joint, Run, Surface};
        let metrics = vec![
            // The CSV's `status` column: `ok` or `diverged` (a failed run says `error: …`).
            hidden(metric(
                None,
                Some("status"),
                "status",
                "",
                0,
                Run,
                |r, _| {
                    Some(Value::Text(
                        if r.diverged_at_s.is_some() {
                            "diverged"
                        } else {
                            "ok"
                        }
                        .to_string(),
                    ))
                },
            )),
            metric(
                Some("stable"),
                Some("stable"),
                "stable",
                "",
                0,
                Run,
                |r, _| Some(Value::Flag(r.stable)),
            ),
            metric(
                Some("diverged_at_s"),
                None,
                "diverged at",
                "s",
                3,
                Run,
                |r, _| r.diverged_at_s.map(Value::Number),
            ),
            metric(None, None, "real-time factor", "×", 1, Run, |r, _| {
                num(r.simulated_s / r.wall_time_s.max(1e-9))
            }),
            hidden(metric(
                Some("name"),
                Some("surface"),
                "surface",
                "",
                0,
                Surface,
                |r, i| surface(r, i).map(|s| Value::Text(s.name.clone())),
            )),
            hidden(metric(
                Some("injury.region"),
                Some("region"),
                "region",
                "",
                0,
                Surface,
                |r, i| injury(r, i).map(|x| Value::Text(x.region.clone())),
            )),
            when_measured(metric(
                Some("impact_speed_m_s"),
                Some("impact_speed_m_s"),
                "impact speed",
                "m/s",
                3,
                Surface,
                |r, i| surface(r, i).and_then(|s| s.impact_speed_m_s.map(Value::Number)),
            )),
            metric(
                Some("peak_force_n"),
                Some("peak_force_n"),
                "peak force",
                "N",
                1,
                Surface,
                |r, i| {
                    surface(r, i).map(|s| match s.metrics.peak_resolved {
                        true => Value::Number(s.metrics.peak_force_n),
                        false => Value::Unresolved(s.metrics.peak_force_n),
                    })
                },
            ),
            metric(
                Some("peak_width_steps"),
                None,
                "peak width at half height",
                "steps",
                0,
                Surface,
                |r, i| surface(r, i).map(|s| Value::Count(s.metrics.peak_width_steps)),
            ),
            hidden(metric(
                Some("peak_resolved"),
                Some("peak_resolved"),
                "peak resolved",
                "",
                0,
                Surface,
                |r, i| surface(r, i).map(|s| Value::Flag(s.metrics.peak_resolved)),
            )),
            metric(
                Some("first_impact_steps"),
                None,
                "first impact",
                "steps",
                0,
                Surface,
                |r, i| surface(r, i).and_then(|s| s.metrics.first_impact_steps.map(Value::Count)),
            ),
            metric(
                Some("impulse_ns"),
                Some("impulse_ns"),
                "impulse",
                "N·s",
                3,
                Surface,
                |r, i| surface(r, i).and_then(|s| num(s.metrics.impulse_ns)),
            ),
            metric(
                Some("bounces"),
                Some("bounces"),
                "bounces",
                "",
                0,
                Surface,
                |r, i| surface(r, i).map(|s| Value::Count(u64::from(s.metrics.bounces))),
            ),
            metric(
                Some("settling_time_s"),
                None,
                "settling time",
                "s",
                3,
                Surface,
                |r, i| surface(r, i).and_then(|s| s.metrics.settling_time_s.map(Value::Number)),
            ),
            metric(
                Some("oscillation_amplitude_n"),
                None,
                "residual oscillation",
                "N",
                3,
                Surface,
                |r, i| surface(r, i).and_then(|s| num(s.metrics.oscillation_amplitude_n)),
            ),
            metric(
                Some("residual_floor_n"),
                None,
                "floor for settled",
                "N",
                3,
                Surface,
                |r, i| surface(r, i).and_then(|s| num(s.metrics.residual_floor_n)),
            ),
            // The verdict: its key in the JSON and CSV, its words in the terminal (below).
            hidden(metric(
                Some("verdict"),
                Some("verdict"),
                "verdict",
                "",
                0,
                Surface,
                |r, i| surface(r, i).map(|s| Value::Text(s.metrics.verdict.key().to_string())),
            )),
            metric(
                Some("oscillation_frequency_hz"),
                None,
                "its frequency",
                "Hz",
                0,
                Surface,
                |r, i| {
                    surface(r, i).map(|s| {
                        let m = &s.metrics;
                        match m.oscillation_resolved {
                            true => Value::Number(m.oscillation_frequency_hz),
                            false => {
                                Value::Text(format!("{:.0} unresolved", m.oscillation_frequency_hz))
                            }
                        }
                    })
                },
            ),
            metric(None, None, "verdict", "", 0, Surface, |r, i| {
                surface(r, i).map(|s| Value::Text(s.metrics.verdict.label().to_string()))
            }),
            metric(Some("stable"), None, "stable", "", 0, Surface, |r, i| {
                surface(r, i).map(|s| Value::Flag(s.metrics.stable))
            }),
            hidden(metric(
                Some("injury.applicable_limit_n"),
                Some("applicable_limit_n"),
                "permissible force",
                "N",
                1,
                Surface,
                |r, i| injury(r, i).and_then(|x| x.applicable_limit_n.map(Value::Number)),
            )),
            hidden(metric(
                Some("injury.peak_force_ratio"),
                Some("peak_force_ratio"),
                "peak / permissible force",
                "",
                2,
                Surface,
                |r, i| injury(r, i).and_then(|x| num(x.peak_force_ratio)),
            )),
            hidden(metric(
                Some("injury.within_limits"),
                Some("within_limits"),
                "within limits",
                "",
                0,
                Surface,
                |r, i| injury(r, i).map(|x| Value::Flag(x.within_limits)),
            )),
            // The three above in one cell for the terminal.
            when_measured(metric(
                None,
                None,
                "peak / permissible force (ISO/TS 15066)",
                "",
                0,
                Surface,
                |r, i| {
                    injury(r, i).map(|inj| {
                        let verdict = if inj.within_limits { "within" } else { "OVER" };
                        Value::Text(match inj.applicable_limit_n {
                            Some(l) => format!("{:.2} of {l} N, {verdict}", inj.peak_force_ratio),
                            None => format!("no contact permitted, {verdict}"),
                        })
                    })
                },
            )),
            when_measured(metric(
                Some("injury.transferred_energy_j"),
                Some("transferred_energy_j"),
                "transferred energy",
                "J",
                3,
                Surface,
                |r, i| injury(r, i).and_then(|x| num(x.transferred_energy_j)),
            )),
            when_measured(metric(
                Some("injury.hic15"),
                Some("hic15"),
                "HIC15",
                "",
                2,
                Surface,
                |r, i| injury(r, i).and_then(|x| x.hic15.map(Value::Number)),
            )),
            hidden(metric(
                Some("injury.hic36"),
                Some("hic36"),
                "HIC36",
                "",
                2,
                Surface,
                |r, i| injury(r, i).and_then(|x| x.hic36.map(Value::Number)),
            )),
            metric(
                Some("peak_gearbox_torque_nm"),
                Some("peak_gearbox_torque_nm"),
                "peak gearbox torque",
                "N·m",
                3,
                Joint,
                |r, i| joint(r, i).and_then(|j| num(j.peak_gearbox_torque_nm)),
            ),
            metric(
                Some("gearbox_rating_ratio"),
                Some("gearbox_rating_ratio"),
                "gearbox / rating",
                "",
                2,
                Joint,
                |r, i| joint(r, i).and_then(|j| num(j.gearbox_rating_ratio)),
            ),
            metric(
                Some("yield_ratio"),
                Some("yield_ratio"),
                "spring twist / yield",
                "",
                2,
                Joint,
                |r, i| joint(r, i).and_then(|j| num(j.yield_ratio)),
            ),
        ];
        Self { metrics }
    }

    /// Adds a metric at the end.
    pub fn push(&mut self, metric: Metric) {
        self.metrics.push(metric);
    }

    /// The metrics, in order.
    pub fn metrics(&self) -> &[Metric] {
        &self.metrics
    }

    /// The CSV's result columns, in order.
    pub fn columns(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.metrics.iter().filter_map(|m| m.column)
    }

    /// The CSV cells of `run`, one per [`MetricTable::columns`]: surface metrics of the reported
    /// surface (the first body region, else the first surface), joint metrics the largest over
    /// the joints (numbers; 0 without joints).
    pub fn csv_cells(&self, run: &RunResult) -> Vec<String> {
        let reported = run
            .contacts
            .iter()
            .position(|c| c.injury.is_some())
            .unwrap_or(0);
        self.metrics
            .iter()
            .filter(|m| m.column.is_some())
            .map(|m| match m.scope {
                Scope::Run => csv_cell((m.read)(run, 0)),
                Scope::Surface => csv_cell((m.read)(run, reported)),
                Scope::Joint => {
                    let max = (0..run.joints.len())
                        .filter_map(|j| match (m.read)(run, j) {
                            Some(Value::Number(x) | Value::Unresolved(x)) => Some(x),
                            Some(Value::Count(n)) => Some(n as f64),
                            _ => None,
                        })
                        .fold(0.0f64, f64::max);
                    csv_number(max)
                }
            })
            .collect()
    }

    /// `run` as JSON: its own serialisation, with every metric of the table that it lacks added
    /// under the metric's key.
    pub fn json(&self, run: &RunResult) -> serde_json::Result<Json> {
        let mut value = serde_json::to_value(run)?;
        for m in &self.metrics {
            let Some(key) = m.key else { continue };
            let indices = match m.scope {
                Scope::Run => 1,
                Scope::Surface => run.contacts.len(),
                Scope::Joint => run.joints.len(),
            };
            for i in 0..indices {
                let Some(v) = (m.read)(run, i) else { continue };
                let object = match m.scope {
                    Scope::Run => Some(&mut value),
                    Scope::Surface => value.get_mut("contacts").and_then(|c| c.get_mut(i)),
                    Scope::Joint => value.get_mut("joints").and_then(|c| c.get_mut(i)),
                };
                if let Some(object) = object {
                    insert_missing(object, key, json_value(v));
                }
            }
        }
        Ok(value)
    }

    /// The terminal table of `runs` side by side (their variants as column headings), with
    /// the surfaces and joints of the first run.
    pub fn render(&self, runs: &[&RunResult]) -> String {
        let Some(first) = runs.first() else {
            return String::new();
        };
        let mut rows: Vec<(String, Vec<String>)> = Vec::new();
        let mut add = |m: &Metric, name: String, index: usize| {
            let values: Vec<Option<Value>> = runs.iter().map(|r| (m.read)(r, index)).collect();
            let show = match m.shown {
                Shown::Always => true,
                Shown::WhenMeasured => values.iter().any(Option::is_some),
                Shown::Never => false,
            };
            if show {
                let unit = match m.unit {
                    "" | "×" => String::new(),
                    u => format!(" ({u})"),
                };
                rows.push((
                    format!("{name}{}{unit}", m.label),
                    values.into_iter().map(|v| terminal_cell(v, m)).collect(),
                ));
            }
        };
        for m in self.metrics.iter().filter(|m| m.scope == Scope::Run) {
            add(m, String::new(), 0);
        }
        for (i, c) in first.contacts.iter().enumerate() {
            for m in self.metrics.iter().filter(|m| m.scope == Scope::Surface) {
                add(m, format!("{} ({}): ", c.name, c.material), i);
            }
        }
        for (i, j) in first.joints.iter().enumerate() {
            for m in self.metrics.iter().filter(|m| m.scope == Scope::Joint) {
                add(m, format!("{}: ", j.name), i);
            }
        }
        let w0 = rows
            .iter()
            .map(|r| r.0.chars().count())
            .max()
            .unwrap_or(10)
            .max(10);
        let mut out = format!("{:w0$}", "");
        for r in runs {
            out.push_str(&format!(" {:>15}", r.variant.label()));
        }
        out.push('\n');
        for (name, vals) in rows {
            out.push_str(&format!("{name:w0$}"));
            for v in vals {
                out.push_str(&format!(" {v:>15}"));
            }
            out.push('\n');
        }
        out
    }
}

impl Default for MetricTable {
    fn default() -> Self {
        Self::standard()
    }
}

/// A number as the CSV writes it: shortest round-trip text, empty for NaN, `inf`/`-inf`.
pub fn csv_number(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else if x.is_nan() {
        String::new()
    } else if x > 0.0 {
        "inf".to_string()
    } else {
        "-inf".to_string()
    }
}

fn csv_cell(v: Option<Value>) -> String {
    match v {
        None => String::new(),
        Some(Value::Number(x) | Value::Unresolved(x)) => csv_number(x),
        Some(Value::Count(n)) => n.to_string(),
        Some(Value::Flag(b)) => b.to_string(),
        Some(Value::Text(t)) => t,
    }
}

fn terminal_cell(v: Option<Value>, m: &Metric) -> String {
    let digits = m.digits;
    match v {
        None => "—".to_string(),
        Some(Value::Number(x)) if m.unit == "×" => format!("{x:.digits$}×"),
        Some(Value::Number(x)) => format!("{x:.digits$}"),
        Some(Value::Count(n)) => n.to_string(),
        Some(Value::Flag(true)) => "yes".to_string(),
        Some(Value::Flag(false)) => "NO".to_string(),
        Some(Value::Text(t)) => t,
        Some(Value::Unresolved(_)) => "unresolved".to_string(),
    }
}

fn json_value(v: Value) -> Json {
    match v {
        Value::Number(x) | Value::Unresolved(x) => {
            serde_json::Number::from_f64(x).map_or(Json::Null, Json::Number)
        }
        Value::Count(n) => Json::from(n),
        Value::Flag(b) => Json::Bool(b),
        Value::Text(t) => Json::String(t),
    }
}

/// Puts `value` at the dotted `key` under `object` unless something is there already.
fn insert_missing(object: &mut Json, key: &str, value: Json) {
    let mut at = object;
    let mut parts = key.split('.').peekable();
    while let Some(part) = parts.next() {
        let Some(map) = at.as_object_mut() else {
            return;
        };
        if parts.peek().is_none() {
            map.entry(part.to_string()).or_insert(value);
            return;
        }
        at = map
            .entry(part.to_string())
            .or_insert_with(|| Json::Object(Default::default()));
    }
}
