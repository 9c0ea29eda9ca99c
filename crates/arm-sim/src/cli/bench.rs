//! `arm-sim bench`: how fast a scenario steps on one core, with and without the SEAs.
//!
//! Four timings, each the median of `--repeat` runs: the whole runner (timeline, gravity
//! compensation, metrics; no log), the world's physics step alone with the SEAs, the time spent
//! inside that step in the SEA drive (`SeaDrive::apply`: every joint's model and the coupling),
//! and the step with the SEAs left out (joints unpowered and undriven, rapier and contacts
//! only). The SEAs' share is the drive's time over the step's: the unpowered arm moves and
//! touches differently, so the difference of the two steps also holds rapier's own extra work.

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
    let mut full = Vec::new();
    for _ in 0..repeat {
        let r = run(
            &scenario,
            &RunOptions {
                variant: Variant::Sea,
                log: None,
                ..RunOptions::default()
            },
        )
        .context("running the scenario")?;
        full.push(r.wall_time_s);
    }
    // (whole loop, time inside the SEA drive), s.
    let time_world = |seas: bool| -> anyhow::Result<(f64, f64)> {
        let (mut times, mut sea_times) = (Vec::new(), Vec::new());
        for _ in 0..repeat {
            let mut w = ArmWorld::build(&scenario, Variant::Sea, s.world.dt_s)?;
            let mut sea = std::time::Duration::ZERO;
            let t0 = Instant::now();
            for _ in 0..steps {
                if seas {
                    sea += w.step_timed()?;
                } else {
                    w.step_without_seas()?;
                }
            }
            times.push(t0.elapsed().as_secs_f64());
            sea_times.push(sea.as_secs_f64());
        }
        Ok((median(times), median(sea_times)))
    };
    let (with, sea) = time_world(true)?;
    let (without, _) = time_world(false)?;
    let full = median(full);
    let per_step = |t: f64| t / steps as f64 * 1e6;
    let rows = [
        ("runner (SEAs, metrics)", full),
        ("physics step with SEAs", with),
        ("  of which the SEA drive", sea),
        ("physics step without SEAs", without),
    ];
    if args.json {
        let v: Vec<serde_json::Value> = rows
            .iter()
            .map(|(n, t)| {
                serde_json::json!({"case": n, "wall_s": t, "step_us": per_step(*t), "steps_per_s": steps as f64 / t,
                    "real_time_factor": s.world.duration_s / t})
            })
            .collect();
        outln!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({"scenario": s.name, "steps": steps, "dt_s": s.world.dt_s, "substeps": s.world.substeps, "repeat": repeat, "cases": v, "sea_share_of_step": sea / with})
            )?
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
            "{:28} {:>10} {:>12} {:>12}",
            "",
            "µs/step",
            "steps/s",
            "× real time"
        );
        for (n, t) in rows {
            outln!(
                "{n:28} {:>10.1} {:>12.0} {:>12.1}",
                per_step(t),
                steps as f64 / t,
                s.world.duration_s / t
            );
        }
        outln!(
            "SEAs' share of the physics step (drive time / step time): {:.1} %",
            100.0 * sea / with
        );
    }
    Ok(())
}
