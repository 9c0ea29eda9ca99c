//! `arm-sim bench`: how fast a scenario steps on one core, and where the time goes.
//!
//! Each timing is the median of `--repeat` runs. The scenario runs as `arm-sim run` runs it
//! (timeline, gravity compensation, metrics and plot series; no log), with the clock read
//! around each part of the physics step: the compliant contacts' force pass, the SEA drive
//! (`SeaDrive::apply`: every joint's model and the coupling) and rapier's step. The runner's own
//! overhead is the run's time less its physics steps. A last timing steps the same world with
//! the SEAs left out (joints unpowered and undriven: rapier and contacts only); that arm falls
//! and touches differently, so it is a reference for rapier's cost, not a difference to take.
//! Reading the clock costs about 0.1 µs a step, inside the runner's time.

use crate::cli::out::outln;
use anyhow::Context;
use arm_sim::scenario::load_scenario;
use arm_sim::sim::{run, ArmWorld, RunOptions, Variant};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `arm-sim bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// The scenario to time.
    #[arg(default_value = "scenarios/strike_aluminium.toml")]
    pub scenario: PathBuf,
    /// Runs per timing; the median is reported.
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    /// rapier sub-steps per step, replacing the scenario's `world.substeps`.
    #[arg(long)]
    pub substeps: Option<usize>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Runs the benchmark.
pub fn run_bench(args: &BenchArgs) -> anyhow::Result<()> {
    let mut scenario = load_scenario(&args.scenario)?;
    if let Some(n) = args.substeps {
        anyhow::ensure!(
            (1..=64).contains(&n),
            "--substeps {n}: must be between 1 and 64"
        );
        scenario.scenario.world.substeps = n;
    }
    let scenario = scenario;
    let s = &scenario.scenario;
    let steps = (s.world.duration_s / s.world.dt_s).round() as usize;
    let repeat = args.repeat.max(1);
    // (run, physics step, drive, contacts, rapier) per repeat, s.
    let mut runs = Vec::new();
    for _ in 0..repeat {
        let r = run(
            &scenario,
            &RunOptions {
                variant: Variant::Sea,
                log: None,
                time_phases: true,
                ..RunOptions::default()
            },
        )
        .context("running the scenario")?;
        let p = r.phase_times.unwrap_or_default();
        runs.push([
            r.wall_time_s,
            p.step_s(),
            p.drive_s,
            p.contacts_s,
            p.rapier_s,
        ]);
    }
    let column = |k: usize| median(runs.iter().map(|r| r[k]).collect());
    let (full, step, drive, contacts, rapier) =
        (column(0), column(1), column(2), column(3), column(4));
    let mut without = Vec::new();
    for _ in 0..repeat {
        let mut w = ArmWorld::build(&scenario, Variant::Sea, s.world.dt_s)?;
        let t0 = Instant::now();
        for _ in 0..steps {
            w.step_without_seas()?;
        }
        without.push(t0.elapsed().as_secs_f64());
    }
    let without = median(without);
    let per_step = |t: f64| t / steps as f64 * 1e6;
    let overhead = full - step;
    let rows = [
        ("runner (SEAs, timeline, metrics)", full),
        ("  physics step", step),
        ("    SEA drive (6 joints + coupling)", drive),
        ("    compliant contacts", contacts),
        ("    rapier", rapier),
        ("  runner's own overhead", overhead),
        ("physics step without SEAs", without),
    ];
    if args.json {
        let v: Vec<serde_json::Value> = rows
            .iter()
            .map(|(n, t)| {
                serde_json::json!({"case": n.trim(), "wall_s": t, "step_us": per_step(*t), "steps_per_s": steps as f64 / t,
                    "real_time_factor": s.world.duration_s / t})
            })
            .collect();
        outln!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "scenario": s.name, "steps": steps, "dt_s": s.world.dt_s,
                "substeps": s.world.substeps, "repeat": repeat, "cases": v,
                "sea_share_of_step": drive / step, "overhead_share_of_step": overhead / step
            }))?
        );
    } else {
        outln!(
            "arm-sim bench: {} ({} steps of {} s, {} rapier sub-steps, median of {repeat})",
            s.name,
            steps,
            s.world.dt_s,
            s.world.substeps
        );
        outln!(
            "{:36} {:>10} {:>12} {:>12}",
            "",
            "µs/step",
            "steps/s",
            "× real time"
        );
        for (n, t) in rows {
            outln!(
                "{n:36} {:>10.2} {:>12.0} {:>12.1}",
                per_step(t),
                steps as f64 / t,
                s.world.duration_s / t
            );
        }
        outln!(
            "SEA drive: {:.1} % of the physics step; the runner's own overhead: {:.1} % of it",
            100.0 * drive / step,
            100.0 * overhead / step
        );
    }
    Ok(())
}
