//! `arm-sim run`: run a scenario headless, print SEA beside the stiff baseline, write plots, a
//! JSON summary and an MCAP log, and fail when a limit the scenario declares is breached.

use crate::cli::out::{out, outln};
use crate::cli::{UsageError, EXIT_LIMIT_BREACHED};
use anyhow::Context;
use arm_sim::output::{
    create_dir_all, refuse_overwriting_inputs, write_file_atomically, OutputLock,
};
use arm_sim::plot::{render_timeseries, Panel, TimePlot, TimeSeries};
use arm_sim::scenario::load_scenario;
use arm_sim::sim::{run, ArmWorld, RunOptions, RunResult, Variant};
use arm_sim::summary::MetricTable;
use clap::Args;
use std::path::{Path, PathBuf};

/// Arguments of `arm-sim run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The scenario files (TOML), run one after the other.
    #[arg(required = true, num_args = 1..)]
    pub scenarios: Vec<PathBuf>,
    /// Also run a stiff baseline: `stiff` (same motors and gains, a load cell for the spring)
    /// or `stiff-open-loop` (the same without the torque servo). Repeat for both.
    #[arg(long, value_enum)]
    pub baseline: Vec<Variant>,
    /// Print the summary as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write the SEA run's MCAP log here, the baselines' beside it (`FILE.stiff.mcap`, ...);
    /// only with a single scenario.
    #[arg(long, value_name = "FILE")]
    pub mcap: Option<PathBuf>,
    /// Physics step of every run of a scenario when a baseline is asked for, s (when it is
    /// shorter than the scenario's own). A load cell on the light links rings at up to about
    /// 2e4 rad/s, which the SEA arm's 1 ms step leaves unresolved (ω·dt ≫ 1, and the stiff arm
    /// then "diverges" for numerical reasons); and the columns are only comparable at one step.
    #[arg(long, value_name = "SECONDS", default_value_t = 2.5e-5)]
    pub compare_dt_s: f64,
    /// Write, per scenario, time-series plots (`NAME_VARIANT.svg`), MCAP logs
    /// (`NAME_VARIANT.mcap`) and the summary (`NAME.json`) into DIR.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// What `run` prints and writes.
#[derive(Debug)]
struct Summary<'a> {
    scenario: &'a str,
    sea: &'a RunResult,
    baselines: Vec<&'a RunResult>,
}

/// Runs the command; `Ok(code)` is the exit code (limits breached or not).
pub fn run_command(args: &RunArgs) -> anyhow::Result<u8> {
    // SIGINT/SIGTERM stop the run at its next step instead of killing it mid-log.
    arm_sim::interrupt::install().context("cannot install the signal handlers")?;
    crate::cli::positive_flag("--compare-dt-s", args.compare_dt_s)?;
    if args.mcap.is_some() && args.scenarios.len() > 1 {
        return Err(UsageError(
            "`--mcap FILE` takes a single scenario; use `--out DIR` for several".into(),
        )
        .into());
    }
    // Read every scenario first: a typo in the last file should not cost the runs before it.
    let scenarios = args
        .scenarios
        .iter()
        .map(|p| load_scenario(p))
        .collect::<Result<Vec<_>, _>>()?;
    let mut names = std::collections::BTreeSet::new();
    for (path, sc) in args.scenarios.iter().zip(&scenarios) {
        if !names.insert(sc.scenario.name.clone()) {
            return Err(UsageError(format!(
                "scenario `{}` in `{}` has the same name as an earlier one; outputs are named after scenarios",
                sc.scenario.name,
                path.display()
            ))
            .into());
        }
        // The comparison step must give each scenario a sane number of steps: 1e-300 s
        // allocated for 3e300 steps.
        if !args.baseline.is_empty() {
            let dt = args.compare_dt_s.min(sc.scenario.world.dt_s);
            if let Some(reason) = arm_sim::scenario::step_problem(dt, sc.scenario.world.duration_s)
            {
                return Err(UsageError(format!(
                    "invalid value {:?} for `--compare-dt-s` with scenario `{}`: {reason}",
                    args.compare_dt_s,
                    path.display()
                ))
                .into());
            }
        }
        // Build each world once now, so a bad URDF or joint name in the last file is reported
        // before any run writes anything.
        ArmWorld::build(sc, Variant::Sea, sc.scenario.world.dt_s)?;
    }
    let mut variants = vec![Variant::Sea];
    variants.extend(&args.baseline);
    // No output may replace a file the runs read: a scenario, its URDF or actuator table.
    let inputs: Vec<PathBuf> = args
        .scenarios
        .iter()
        .cloned()
        .chain(scenarios.iter().flat_map(|sc| {
            let urdf = sc.urdf_path();
            [arm_sim::model::actuator_table_path(&urdf), urdf]
        }))
        .collect();
    let mut outputs = Vec::new();
    for sc in &scenarios {
        let name = &sc.scenario.name;
        outputs.extend(variants.iter().filter_map(|&v| log_path(args, name, v)));
        if let Some(dir) = &args.out {
            outputs.extend(output_files(dir, name, &variants));
        }
    }
    refuse_overwriting_inputs(outputs.iter().map(PathBuf::as_path), &inputs)?;
    // One writer per set of outputs: a second `run` into the same `--out` (of the same
    // scenario) or the same `--mcap` is refused while this one holds them, instead of the two
    // interleaving. Held until the command ends.
    let _locks = scenarios
        .iter()
        .filter_map(|sc| match (&args.mcap, &args.out) {
            (Some(file), _) => Some(file.clone()),
            (None, Some(dir)) => Some(dir.join(&sc.scenario.name)),
            (None, None) => None,
        })
        .map(|what| OutputLock::acquire(&what))
        .collect::<Result<Vec<_>, _>>()?;
    let mut code = 0;
    let mut interrupted = None;
    let mut summaries = Vec::new();
    let metrics = MetricTable::standard();
    for (path, scenario) in args.scenarios.iter().zip(&scenarios) {
        let name = &scenario.scenario.name;
        let log_for = |variant: Variant| log_path(args, name, variant);
        let mut results = Vec::new();
        for &variant in &variants {
            // With baselines, every variant steps at the comparison step (see `--compare-dt-s`).
            let dt_s = (!args.baseline.is_empty())
                .then_some(args.compare_dt_s.min(scenario.scenario.world.dt_s));
            let opts = RunOptions {
                variant,
                log: log_for(variant),
                dt_s,
                ..RunOptions::default()
            };
            let result = run(scenario, &opts)
                .with_context(|| format!("running `{}` ({})", path.display(), variant.label()))?;
            let stopped = result.interrupted_at_s.is_some();
            results.push(result);
            if stopped {
                break;
            }
        }
        let (sea, baselines) = results.split_first().context("no run")?;
        let summary = Summary {
            scenario: name,
            sea,
            baselines: baselines.iter().collect(),
        };
        let json = summary_json(&summary, &metrics)?;
        if let Some(dir) = &args.out {
            write_outputs(dir, &summary, &json)?;
        }
        if !args.json {
            out!("{}", render_table(&summary, &metrics));
            outln!();
        }
        summaries.push(json);
        if let Some(t) = results.iter().find_map(|r| r.interrupted_at_s) {
            // What was measured so far is written (and printed below); the limits of a run cut
            // short say nothing, and the later scenarios are not started.
            interrupted = Some(format!(
                "interrupted by a signal at {t:.4} s of `{}`: its results so far are written \
                 (`interrupted_at_s` in the JSON, `status = interrupted` in the logs); later \
                 scenarios were not run",
                path.display()
            ));
            break;
        }
        if !sea.breaches.is_empty() {
            for b in &sea.breaches {
                eprintln!("{name}: limit breached: {b}");
            }
            code = EXIT_LIMIT_BREACHED;
        }
    }
    if args.json {
        let value = if summaries.len() == 1 {
            summaries.remove(0)
        } else {
            serde_json::Value::Array(summaries)
        };
        outln!("{}", serde_json::to_string_pretty(&value)?);
    }
    if let Some(why) = interrupted {
        anyhow::bail!(why);
    }
    Ok(code)
}

/// Where the MCAP log of scenario `name`'s `variant` run goes, if anywhere.
fn log_path(args: &RunArgs, name: &str, variant: Variant) -> Option<PathBuf> {
    match (&args.mcap, &args.out) {
        (Some(file), _) if variant == Variant::Sea => Some(file.clone()),
        (Some(file), _) => Some(file.with_extension(format!("{}.mcap", variant.file_label()))),
        (None, Some(dir)) => Some(dir.join(format!("{name}_{}.mcap", variant.file_label()))),
        (None, None) => None,
    }
}

/// The plots and the summary [`write_outputs`] writes for scenario `name` into `dir`.
fn output_files(dir: &Path, name: &str, variants: &[Variant]) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = variants
        .iter()
        .map(|v| match v {
            Variant::Sea => dir.join(format!("{name}_sea.svg")),
            other => dir.join(format!("{name}_{}.svg", other.label())),
        })
        .collect();
    files.push(dir.join(format!("{name}.json")));
    files
}

/// The side-by-side table, from the metric table.
fn render_table(s: &Summary, metrics: &MetricTable) -> String {
    let runs: Vec<&RunResult> = std::iter::once(s.sea)
        .chain(s.baselines.iter().copied())
        .collect();
    let mut out = format!("arm-sim run: {}\n", s.scenario);
    out.push_str(&metrics.render(&runs));
    for r in &runs {
        for b in &r.breaches {
            out.push_str(&format!("{}: limit breached: {b}\n", r.variant.label()));
        }
        if let Some(l) = &r.log {
            out.push_str(&format!("{} log: {}\n", r.variant.label(), l.display()));
        }
    }
    out
}

/// The summary as JSON, every run with the metric table's metrics.
fn summary_json(s: &Summary, metrics: &MetricTable) -> anyhow::Result<serde_json::Value> {
    Ok(serde_json::json!({
        "scenario": s.scenario,
        "sea": metrics.json(s.sea)?,
        "baselines": s
            .baselines
            .iter()
            .map(|b| metrics.json(b))
            .collect::<Result<Vec<_>, _>>()?,
    }))
}

fn plot(r: &RunResult, name: &str) -> anyhow::Result<String> {
    let s = &r.series;
    let series = |names: &[String], data: &[Vec<f64>], scale: f64| -> Vec<TimeSeries> {
        names
            .iter()
            .zip(data)
            .map(|(n, v)| TimeSeries {
                label: n.clone(),
                values: v.iter().map(|x| x * scale).collect(),
            })
            .collect()
    };
    let plot = TimePlot {
        title: format!("{name} — {}", r.variant.label()),
        time_s: s.time_s.clone(),
        panels: vec![
            Panel {
                y_label: "joint torque (N·m)".into(),
                series: series(&s.joints, &s.joint_torque_nm, 1.0),
            },
            Panel {
                y_label: "spring twist (mrad)".into(),
                series: series(&s.joints, &s.spring_twist_rad, 1e3),
            },
            Panel {
                y_label: "contact force (N)".into(),
                series: series(&s.surfaces, &s.contact_force_n, 1.0),
            },
        ],
    };
    Ok(render_timeseries(&plot)?)
}

fn write_outputs(dir: &Path, s: &Summary, json: &serde_json::Value) -> anyhow::Result<()> {
    // Render everything first, then write: nothing half-written.
    let runs: Vec<&RunResult> = std::iter::once(s.sea)
        .chain(s.baselines.iter().copied())
        .collect();
    let variants: Vec<Variant> = runs.iter().map(|r| r.variant).collect();
    let mut contents = runs
        .iter()
        .map(|r| Ok(plot(r, s.scenario)?.into_bytes()))
        .collect::<anyhow::Result<Vec<_>>>()?;
    contents.push(serde_json::to_vec_pretty(json)?);
    create_dir_all(dir)?;
    for (path, bytes) in output_files(dir, s.scenario, &variants)
        .iter()
        .zip(contents)
    {
        write_file_atomically(path, &bytes)?;
    }
    Ok(())
}
