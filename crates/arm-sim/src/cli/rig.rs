//! `arm-sim rig`: the chapter 6 experiments on the virtual test rig, with a Markdown report,
//! a JSON summary and SVG plots.

use crate::cli::out::outln;
use anyhow::Context;
use arm_sim::model::ArmModel;
use arm_sim::output::{create_dir_all, write_file_atomically};
use arm_sim::rig::experiments::{run_experiment, Experiment, RigContext};
use arm_sim::rig::report::RigReport;
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{Args, ValueEnum};
use sea_joint::ActuatorParams;
use std::io::IsTerminal;
use std::path::PathBuf;

/// The rig model shipped with the project, found from the working directory or, failing that,
/// from the source tree the binary was built from.
fn default_model() -> PathBuf {
    let local = PathBuf::from("models/sea_rig.urdf");
    if local.exists() {
        local
    } else {
        PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../models/sea_rig.urdf"
        ))
    }
}

/// The experiments one `arm-sim rig` runs: one, or every one for `all`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Experiments(pub Vec<Experiment>);

/// The experiment argument's values: each [`Experiment`]'s own (its `ValueEnum`), and `all`.
fn experiments() -> impl TypedValueParser<Value = Experiments> {
    let all = PossibleValue::new("all").help("Every experiment, one report");
    let values = Experiment::value_variants()
        .iter()
        .filter_map(ValueEnum::to_possible_value)
        .chain([all]);
    PossibleValuesParser::new(values).map(|name| {
        Experiments(match <Experiment as ValueEnum>::from_str(&name, false) {
            Ok(e) => vec![e],
            Err(_) => Experiment::ALL.to_vec(), // `all`, the one other value
        })
    })
}

/// Arguments of `arm-sim rig`.
#[derive(Debug, Args)]
pub struct RigArgs {
    /// The experiment.
    #[arg(value_parser = experiments())]
    pub experiment: Experiments,
    /// A named actuator preset (default: the rig model's own actuator table, williamson1995).
    #[arg(long, value_name = "NAME", conflicts_with = "actuator")]
    pub preset: Option<String>,
    /// An actuator description in TOML (the format of `ActuatorParams`).
    #[arg(long, value_name = "FILE.toml")]
    pub actuator: Option<PathBuf>,
    /// The rig model (default: models/sea_rig.urdf).
    #[arg(long, value_name = "FILE.urdf")]
    pub model: Option<PathBuf>,
    /// Cells per side of the limits maps.
    #[arg(long, default_value_t = 12)]
    pub grid: usize,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Print the JSON summary instead of the Markdown report.
    #[arg(long)]
    pub json: bool,
    /// Write report.md, summary.json and the SVG plots into DIR (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// Runs `arm-sim rig`.
pub fn run_rig(args: &RigArgs) -> anyhow::Result<()> {
    if args.grid < 2 || args.grid > 64 {
        return Err(super::UsageError(format!(
            "invalid value {} for `--grid`: must be 2 to 64",
            args.grid
        ))
        .into());
    }
    if args.threads == Some(0) {
        return Err(super::UsageError("invalid value 0 for `--threads`".to_string()).into());
    }
    let model_path = args.model.clone().unwrap_or_else(default_model);
    let model = ArmModel::load(&model_path)?;
    let (actuator, source) = match (&args.preset, &args.actuator) {
        (_, Some(path)) => (
            ActuatorParams::from_toml_file(path)?,
            format!("file {}", path.display()),
        ),
        (Some(name), None) => (sea_joint::preset(name)?, format!("preset {name}")),
        (None, None) => {
            let Some(j) = model.joints.first() else {
                anyhow::bail!("the rig model {} has no joint", model_path.display());
            };
            (
                j.actuator.clone(),
                format!("actuator table {}", model.actuator_table_path.display()),
            )
        }
    };
    let threads = args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("cannot start the worker threads")?;
    let ctx = RigContext {
        model,
        actuator: actuator.clone(),
        actuator_source: source.clone(),
        progress: std::io::stderr().is_terminal(),
        limits_grid: args.grid,
    };
    let mut outputs = Vec::new();
    for &e in &args.experiment.0 {
        if ctx.progress {
            eprintln!("running {} ...", e.name());
        }
        let out = pool
            .install(|| run_experiment(&ctx, e))
            .with_context(|| format!("experiment {}", e.name()))?;
        outputs.push(out);
    }
    let command: Vec<String> = std::env::args().collect();
    let report = RigReport {
        actuator: actuator.name.clone(),
        actuator_source: source,
        model: model_path.display().to_string(),
        threads,
        command: format!(
            "arm-sim {}",
            command
                .iter()
                .skip(1)
                .cloned()
                .collect::<Vec<_>>()
                .join(" ")
        ),
        experiments: outputs,
    };
    let json = serde_json::to_string_pretty(&report).context("cannot format the JSON")?;
    let markdown = report.to_markdown();
    // Everything is computed and rendered before any file is written.
    if let Some(dir) = &args.out {
        create_dir_all(dir)?;
        for e in &report.experiments {
            for p in &e.plots {
                write_file_atomically(&dir.join(&p.file_name), p.svg.as_bytes())?;
            }
        }
        write_file_atomically(&dir.join("summary.json"), json.as_bytes())?;
        write_file_atomically(&dir.join("report.md"), markdown.as_bytes())?;
    }
    if args.json {
        outln!("{json}");
    } else {
        outln!("{markdown}");
        if let Some(dir) = &args.out {
            outln!(
                "wrote {}/report.md, summary.json and the plots",
                dir.display()
            );
        }
    }
    Ok(())
}
