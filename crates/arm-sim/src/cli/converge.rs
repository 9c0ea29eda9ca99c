//! `arm-sim converge`: each scenario's step settings against a converged reference, as a table
//! (see `arm_sim::convergence`).

use crate::cli::out::{out, outln};
use crate::cli::UsageError;
use anyhow::Context;
use arm_sim::convergence::{
    compare, compliant_surfaces, markdown, reference_setting, run_at, StepSetting,
};
use arm_sim::output::write_file_atomically;
use arm_sim::scenario::load_scenario;
use clap::Args;
use rayon::prelude::*;
use std::path::PathBuf;

/// The shipped scenarios on rapier's rigid contact and the lumped rubber pad, the default set (the
/// Hertzian ones step at 25 and 6.25 µs, and test `hard_surface_dt_convergence` checks their
/// step; their references at a tenth of it would take minutes).
const SHIPPED: [&str; 6] = [
    "scenarios/strike_aluminium.toml",
    "scenarios/strike_rubber.toml",
    "scenarios/press_square_aluminium.toml",
    "scenarios/press_square_rubber.toml",
    "scenarios/forearm_collision.toml",
    "scenarios/shock_load_drop.toml",
];

/// Arguments of `arm-sim converge`.
#[derive(Debug, Args)]
pub struct ConvergeArgs {
    /// The scenario files (default: the six shipped scenarios that step at 1 or 0.2 ms).
    pub scenarios: Vec<PathBuf>,
    /// rapier sub-steps to check, replacing each scenario's own `world.substeps`; repeat for
    /// several (one table row each).
    #[arg(long)]
    pub substeps: Vec<usize>,
    /// The reference runs at the scenario's step divided by this, with 4 sub-steps.
    #[arg(long, default_value_t = 10)]
    pub reference_factor: u32,
    /// Also compare each reference with a run at half its step (is the reference converged?).
    #[arg(long)]
    pub check_reference: bool,
    /// Write the Markdown table here as well as printing it.
    #[arg(long, value_name = "FILE")]
    pub markdown: Option<PathBuf>,
    /// Print JSON instead of Markdown.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command; exits 0 whether or not every setting holds (the table says).
pub fn run(args: &ConvergeArgs) -> anyhow::Result<()> {
    for &n in &args.substeps {
        if !(1..=64).contains(&n) {
            return Err(UsageError(format!("--substeps {n}: must be between 1 and 64")).into());
        }
    }
    if !(1..=1000).contains(&args.reference_factor) {
        return Err(UsageError(format!(
            "--reference-factor {}: must be between 1 and 1000",
            args.reference_factor
        ))
        .into());
    }
    let paths: Vec<PathBuf> = if args.scenarios.is_empty() {
        SHIPPED.iter().map(PathBuf::from).collect()
    } else {
        args.scenarios.clone()
    };
    let scenarios = paths
        .iter()
        .map(|p| load_scenario(p).with_context(|| format!("reading {}", p.display())))
        .collect::<anyhow::Result<Vec<_>>>()?;
    // Every run of every scenario is independent: (scenario, setting) pairs on all cores. Job
    // kinds: 0 the reference, 1 its check, 2.. the settings.
    let mut jobs = Vec::new();
    for (k, s) in scenarios.iter().enumerate() {
        let w = &s.scenario.world;
        let reference = reference_setting(w.dt_s, args.reference_factor);
        jobs.push((k, 0, reference));
        if args.check_reference {
            jobs.push((k, 1, reference_setting(reference.dt_s, 2)));
        }
        let counts = if args.substeps.is_empty() {
            vec![w.substeps]
        } else {
            args.substeps.clone()
        };
        for (i, substeps) in counts.into_iter().enumerate() {
            let setting = StepSetting {
                dt_s: w.dt_s,
                substeps,
            };
            jobs.push((k, 2 + i, setting));
        }
    }
    let results = jobs
        .par_iter()
        .map(|&(k, which, setting)| {
            run_at(&scenarios[k], setting)
                .map(|r| (k, which, setting, r))
                .with_context(|| format!("running {} at {setting:?}", paths[k].display()))
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let mut rows = Vec::new();
    for (k, s) in scenarios.iter().enumerate() {
        let name = &s.scenario.name;
        let compliant = compliant_surfaces(s);
        let of = |which: usize| {
            results
                .iter()
                .find(|r| r.0 == k && r.1 == which)
                .map(|r| (r.2, &r.3))
        };
        let Some(reference) = of(0) else { continue };
        for which in 2.. {
            let Some(setting) = of(which) else { break };
            rows.push(compare(name, &compliant, setting, reference));
        }
        if let Some(check) = of(1) {
            let label = format!("{name} (reference against half its step)");
            rows.push(compare(&label, &compliant, reference, check));
        }
    }
    let text = markdown(&rows);
    if let Some(path) = &args.markdown {
        write_file_atomically(path, text.as_bytes())
            .with_context(|| format!("writing {}", path.display()))?;
    }
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        out!("{text}");
    }
    Ok(())
}
