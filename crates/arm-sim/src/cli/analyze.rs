//! `arm-sim analyze`: load an actuator (preset or TOML file), apply gain overrides, and report its
//! linear analysis; optionally write Bode plots and performance-limit maps as SVG.

use crate::cli::out::outln;
use anyhow::Context;
use arm_sim::output::{create_dir_all, write_file_atomically};
use arm_sim::report::{render_plots, ActuatorSource, AnalysisReport};
use clap::Args;
use sea_joint::ActuatorParams;
use serde::Serialize;
use std::path::PathBuf;

/// The preset analysed when neither `--preset` nor `--actuator` is given.
const DEFAULT_PRESET: &str = "williamson1995";

/// Arguments of `arm-sim analyze`.
#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// A named actuator preset (default: williamson1995).
    #[arg(long, value_name = "NAME", conflicts_with = "actuator")]
    pub preset: Option<String>,
    /// An actuator description in TOML (the format of `ActuatorParams`).
    #[arg(long, value_name = "FILE.toml")]
    pub actuator: Option<PathBuf>,
    /// Override the proportional gain K (dimensionless, N·m per N·m).
    #[arg(long, allow_negative_numbers = true)]
    pub kp: Option<f64>,
    /// Override the integral time T_i, s.
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub ti: Option<f64>,
    /// Override the derivative time T_d, s.
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub td: Option<f64>,
    /// Override the integral roll-off τ, rad/s.
    #[arg(long, value_name = "RAD_S", allow_negative_numbers = true)]
    pub tau: Option<f64>,
    /// Override the load-acceleration feedforward gain K_ff (dimensionless, must be < 1).
    #[arg(long, allow_negative_numbers = true)]
    pub kff: Option<f64>,
    /// Override the controller rate used by the sampled-loop analysis, Hz.
    #[arg(long, value_name = "HZ", allow_negative_numbers = true)]
    pub rate_hz: Option<f64>,
    /// Print JSON (units named in the keys) instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Analyse the actuator's stiff baseline instead (the same motor, gearbox and gains with the
    /// arm's load cell in place of the spring; see `arm_sim::model::stiff_baseline`).
    #[arg(long)]
    pub stiff_baseline: bool,
    /// Write Bode plots and performance-limit maps as SVG into DIR (created if needed).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

impl AnalyzeArgs {
    /// The overrides given, as `--flag value` text for messages.
    fn overrides_text(&self) -> String {
        [
            ("--kp", self.kp),
            ("--ti", self.ti),
            ("--td", self.td),
            ("--tau", self.tau),
            ("--kff", self.kff),
            ("--rate-hz", self.rate_hz),
        ]
        .iter()
        .filter_map(|(flag, v)| v.map(|v| format!("{flag} {v}")))
        .collect::<Vec<_>>()
        .join(" ")
    }

    /// Writes the overrides into `p`. Validation is left to `ActuatorParams::validate`, so that
    /// a bad value is reported under the field it lands in (`controller.pid.kp`, ...).
    fn apply_overrides(&self, p: &mut ActuatorParams) {
        let c = &mut p.controller;
        if let Some(v) = self.kp {
            c.pid.kp = v;
        }
        if let Some(v) = self.ti {
            c.pid.ti_s = v;
        }
        if let Some(v) = self.td {
            c.pid.td_s = v;
        }
        if let Some(v) = self.tau {
            c.pid.tau_rad_s = v;
        }
        if let Some(v) = self.kff {
            c.kff = v;
        }
        // The rate goes into the parameters rather than only into the sampled loop, so that it
        // is validated with everything that depends on it (the computation delay must stay
        // shorter than one tick); `SampledLoop::from_params` then picks it up.
        if let Some(v) = self.rate_hz {
            c.rate_hz = v;
        }
    }
}

/// The JSON document printed by `--json`: the report, and the plot files when `--plot` was given.
#[derive(Debug, Serialize)]
struct JsonOutput<'a> {
    #[serde(flatten)]
    report: &'a AnalysisReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    plot_files: Option<Vec<String>>,
}

/// Loads the actuator the arguments name.
fn load(args: &AnalyzeArgs) -> anyhow::Result<(ActuatorParams, ActuatorSource)> {
    match (&args.preset, &args.actuator) {
        (Some(_), Some(_)) => Err(super::UsageError(
            "give either --preset or --actuator, not both".to_string(),
        )
        .into()),
        (_, Some(path)) => {
            let p = ActuatorParams::from_toml_file(path)?;
            Ok((p, ActuatorSource::File(path.clone())))
        }
        (preset, None) => {
            let name = preset.as_deref().unwrap_or(DEFAULT_PRESET);
            let p = sea_joint::preset(name)?;
            Ok((p, ActuatorSource::Preset(name.to_string())))
        }
    }
}

/// Runs `arm-sim analyze`.
pub fn run(args: &AnalyzeArgs) -> anyhow::Result<()> {
    let (mut params, source) = load(args)?;
    if args.stiff_baseline {
        params = arm_sim::model::stiff_baseline(&params);
    }
    let overrides = args.overrides_text();
    if !overrides.is_empty() {
        args.apply_overrides(&mut params);
        params.validate().with_context(|| {
            format!("the command-line overrides ({overrides}) make the actuator invalid")
        })?;
    }
    let report = AnalysisReport::compute(&params, &source)?;
    // Render every plot before printing or writing anything, so a failure leaves no partial
    // output behind.
    let plots = match &args.plot {
        Some(_) => render_plots(&params).context("cannot draw the plots")?,
        None => Vec::new(),
    };
    let mut written = Vec::new();
    if let Some(dir) = &args.plot {
        create_dir_all(dir)?;
        for plot in &plots {
            let path = dir.join(&plot.file_name);
            write_file_atomically(&path, plot.svg.as_bytes())?;
            written.push(path);
        }
    }
    if args.json {
        // stdout stays one JSON document: the files written go in it.
        let out = JsonOutput {
            report: &report,
            plot_files: args
                .plot
                .as_ref()
                .map(|_| written.iter().map(|p| p.display().to_string()).collect()),
        };
        outln!(
            "{}",
            serde_json::to_string_pretty(&out).context("cannot format the JSON")?
        );
    } else {
        outln!("{}", report.to_table());
        if args.plot.is_some() {
            outln!("\nwrote {} plot files:", written.len());
            for p in &written {
                outln!("  {}", p.display());
            }
        }
    }
    Ok(())
}
