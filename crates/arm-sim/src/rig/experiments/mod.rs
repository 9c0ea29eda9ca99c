//! The chapter 6 experiments on the rig, each returning its numbers beside the thesis's, its plots
//! and its data: `identify-force` and `identify-impedance` (6.2), `closed-loop` (6.3–6.4), `kff`
//! (6.5), `contact` (6.6) and `limits` (6.7).
//!
//! Where the thesis's account rests on a model assumption (a linear plant), the experiments run
//! the actuator three ways so that each nonlinearity's share is visible: as given; with a
//! lossless gear train (no backlash, unit efficiency); and under the linear model's assumptions
//! (also no Coulomb friction or stiction, an ideal current drive, no sensor noise).

pub mod closed_loop;
pub mod contact;
pub mod identify;
pub mod limits;

use super::sine::{Excitation, SineResult, SineTest};
use super::sweep::{progress_bar, run_jobs, Job};
use super::world::{Fixture, RigError};
use crate::model::ArmModel;
use crate::report::RenderedPlot;
use sea_joint::params::DriveMode;
use sea_joint::ActuatorParams;
use serde::Serialize;

/// The experiments, as `arm-sim rig` names them (its argument's values, with `all`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Experiment {
    /// 6.2: swept-sine motor torque, output clamped, fit of T_l/T_m.
    IdentifyForce,
    /// 6.2: motor unpowered, output moved by the position motor, fit of T_l/θ_l.
    IdentifyImpedance,
    /// 6.3–6.4: closed-loop force transfer and impedance, backlash on/off, with a torque bias.
    ClosedLoop,
    /// 6.5: closed-loop impedance for K_ff in {0, 0.27, 0.31, 0.54}.
    Kff,
    /// 6.6: square-wave and sine torque against aluminium and rubber, and with the shaft moving.
    Contact,
    /// 6.7: largest torque tracked within 10 % over the impedance plane, vs eq 4.4.
    Limits,
}

impl Experiment {
    /// Every experiment, in the thesis's order.
    pub const ALL: [Experiment; 6] = [
        Experiment::IdentifyForce,
        Experiment::IdentifyImpedance,
        Experiment::ClosedLoop,
        Experiment::Kff,
        Experiment::Contact,
        Experiment::Limits,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Experiment::IdentifyForce => "identify-force",
            Experiment::IdentifyImpedance => "identify-impedance",
            Experiment::ClosedLoop => "closed-loop",
            Experiment::Kff => "kff",
            Experiment::Contact => "contact",
            Experiment::Limits => "limits",
        }
    }
}

/// What every experiment needs.
#[derive(Debug, Clone)]
pub struct RigContext {
    /// The rig model (`models/sea_rig.urdf`).
    pub model: ArmModel,
    /// The actuator under test.
    pub actuator: ActuatorParams,
    /// Where the actuator came from (for the report).
    pub actuator_source: String,
    /// Draw progress bars on stderr.
    pub progress: bool,
    /// Grid size of the limits maps (cells per side).
    pub limits_grid: usize,
}

/// One number (or statement) of the simulation beside the thesis's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// What is compared, with its unit.
    pub quantity: String,
    /// The simulation's value.
    pub simulation: String,
    /// The thesis's value ("—" where it gives none).
    pub thesis: String,
    /// Where in the thesis.
    pub section: String,
    /// Agreement, or the likely reason for the difference.
    pub note: String,
}

impl Comparison {
    /// A row.
    pub fn new(
        quantity: impl Into<String>,
        simulation: impl Into<String>,
        thesis: impl Into<String>,
        section: impl Into<String>,
        note: impl Into<String>,
    ) -> Self {
        Self {
            quantity: quantity.into(),
            simulation: simulation.into(),
            thesis: thesis.into(),
            section: section.into(),
            note: note.into(),
        }
    }
}

/// What one experiment produced.
#[derive(Debug, Clone, Serialize)]
pub struct ExperimentOutput {
    /// Which experiment.
    pub experiment: Experiment,
    /// Title for the report.
    pub title: String,
    /// The thesis's section.
    pub section: String,
    /// How it was run, in a few sentences.
    pub method: String,
    /// Simulation beside thesis.
    pub comparisons: Vec<Comparison>,
    /// What the simulation shows that the table does not say.
    pub findings: Vec<String>,
    /// The experiment's data (sweeps, fits, metrics), for the JSON summary.
    pub data: serde_json::Value,
    /// The plots' file names.
    pub plot_files: Vec<String>,
    /// Wall-clock time of the experiment, s.
    pub wall_time_s: f64,
    /// SVG plots.
    #[serde(skip)]
    pub plots: Vec<RenderedPlot>,
}

/// What an experiment is and how it was run: the head of its [`ExperimentOutput`].
#[derive(Debug, Clone)]
pub struct Heading {
    /// Which experiment.
    pub experiment: Experiment,
    /// Title for the report.
    pub title: String,
    /// The thesis's section.
    pub section: String,
    /// How it was run, in a few sentences.
    pub method: String,
}

impl Heading {
    /// The experiment's output, its plot files and wall time left for [`run_experiment`] to
    /// fill in.
    pub fn output(
        self,
        comparisons: Vec<Comparison>,
        findings: Vec<String>,
        data: serde_json::Value,
        plots: Vec<RenderedPlot>,
    ) -> ExperimentOutput {
        let Heading {
            experiment,
            title,
            section,
            method,
        } = self;
        ExperimentOutput {
            experiment,
            title,
            section,
            method,
            comparisons,
            findings,
            data,
            plot_files: Vec::new(),
            wall_time_s: 0.0,
            plots,
        }
    }
}

/// A named actuator variant of an experiment.
#[derive(Debug, Clone)]
pub struct Variant {
    /// Short label (legend, JSON key).
    pub label: String,
    /// The actuator.
    pub actuator: ActuatorParams,
}

/// The actuator with a lossless gear train: no backlash, unit efficiency both ways.
pub fn lossless_gear_train(p: &ActuatorParams) -> ActuatorParams {
    let mut q = p.clone();
    q.gearbox.backlash_rad = 0.0;
    q.gearbox.forward_efficiency = 1.0;
    q.gearbox.backdrive_efficiency = 1.0;
    q
}

/// The actuator under the linear model's assumptions (`sea_joint::analysis::LinearModel`): the
/// lossless gear train, no Coulomb friction or stiction (viscous friction and spring damping
/// kept), an ideal current drive, no sensor noise.
pub fn linear_assumptions(p: &ActuatorParams) -> ActuatorParams {
    let mut q = lossless_gear_train(p);
    q.friction.coulomb_nm = 0.0;
    q.friction.stiction_nm = 0.0;
    q.spring.hysteresis_nm = 0.0;
    q.motor.drive = DriveMode::IdealCurrent;
    q.sensors.enabled = false;
    q
}

/// The three variants of the identification and closed-loop sweeps.
pub fn standard_variants(p: &ActuatorParams) -> Vec<Variant> {
    vec![
        Variant {
            label: "as given".to_string(),
            actuator: p.clone(),
        },
        Variant {
            label: "lossless gear train".to_string(),
            actuator: lossless_gear_train(p),
        },
        Variant {
            label: "linear assumptions".to_string(),
            actuator: linear_assumptions(p),
        },
    ]
}

/// The rig step of the sweeps, s: 0.5 ms, so the 1 kHz controller ticks every other step and
/// the highest sweep frequency (300 rad/s) has 42 steps a period.
pub const SWEEP_DT_S: f64 = 5e-4;
/// Sweep frequencies, rad/s: 3 to 300, 30 points log-spaced (the thesis's Bode plots span
/// about 1–300 rad/s; below 3 rad/s one point costs more than the rest together).
pub const SWEEP_RANGE_RAD_S: (f64, f64, usize) = (3.0, 300.0, 30);

/// A sweep test at `w` with the sweeps' timing: settle at least 1.5 s and 3 periods (the slowest
/// open-loop transient, `1/(ζ·ωn)` = 0.26 s, decays 300-fold in 1.5 s), then measure whole
/// periods covering at least 1 s, and at least 4.
pub fn sweep_test(fixture: Fixture, w: f64, excitation: Excitation) -> SineTest {
    let period = std::f64::consts::TAU / w;
    SineTest {
        fixture,
        w_rad_s: w,
        excitation,
        settle_s: 1.5,
        settle_periods: 3.0,
        measure_periods: ((1.0 / period).ceil() as usize).max(4),
        dt_s: SWEEP_DT_S,
    }
}

/// Runs a batch of sweeps (one per entry of `sweeps`: actuator and fixture) on all cores with one
/// progress bar, sweep `i` at frequency `w` driven by `excitation(i, w)`; results per sweep, in
/// frequency order.
pub fn run_sweeps(
    ctx: &RigContext,
    label: &str,
    freqs: &[f64],
    sweeps: &[(ActuatorParams, Fixture)],
    excitation: &dyn Fn(usize, f64) -> Excitation,
) -> Result<Vec<Vec<SineResult>>, RigError> {
    let jobs: Vec<Job> = sweeps
        .iter()
        .enumerate()
        .flat_map(|(i, (actuator, fixture))| {
            freqs.iter().map(move |&w| Job {
                actuator: actuator.clone(),
                test: sweep_test(fixture.clone(), w, excitation(i, w)),
            })
        })
        .collect();
    let bar = progress_bar(jobs.len(), label, ctx.progress);
    let results = run_jobs(&ctx.model, &jobs, &bar)?;
    bar.finish_and_clear();
    Ok(results
        .chunks(freqs.len().max(1))
        .map(<[SineResult]>::to_vec)
        .collect())
}

/// Runs `experiment`.
pub fn run_experiment(
    ctx: &RigContext,
    experiment: Experiment,
) -> Result<ExperimentOutput, RigError> {
    let start = std::time::Instant::now();
    let mut out = match experiment {
        Experiment::IdentifyForce => identify::identify_force(ctx),
        Experiment::IdentifyImpedance => identify::identify_impedance(ctx),
        Experiment::ClosedLoop => closed_loop::closed_loop(ctx),
        Experiment::Kff => closed_loop::kff(ctx),
        Experiment::Contact => contact::contact(ctx),
        Experiment::Limits => limits::limits(ctx),
    }?;
    out.plot_files = out.plots.iter().map(|p| p.file_name.clone()).collect();
    out.wall_time_s = start.elapsed().as_secs_f64();
    Ok(out)
}

/// A Bode-plot series.
pub(crate) fn bode_series(
    label: impl Into<String>,
    freqs: &[f64],
    response: Vec<num_complex::Complex64>,
) -> crate::plot::BodeSeries {
    crate::plot::BodeSeries {
        label: label.into(),
        frequencies_rad_s: freqs.to_vec(),
        response,
    }
}

/// A Bode plot of `series`, rendered as `file_name`.
pub(crate) fn bode_plot(
    file_name: &str,
    title: &str,
    magnitude_label: &str,
    series: Vec<crate::plot::BodeSeries>,
    legend: crate::plot::LegendCorner,
) -> Result<RenderedPlot, RigError> {
    Ok(RenderedPlot {
        file_name: file_name.to_string(),
        svg: crate::plot::render_bode(&crate::plot::BodePlot {
            title: title.to_string(),
            magnitude_label: magnitude_label.to_string(),
            series,
            legend,
        })?,
    })
}

/// One Bode series per simulated run, labelled `simulation, LABEL`, at `freqs`.
pub(crate) fn simulated_series<'a>(
    labels: impl IntoIterator<Item = &'a str>,
    freqs: &[f64],
    responses: &[Vec<num_complex::Complex64>],
) -> Vec<crate::plot::BodeSeries> {
    labels
        .into_iter()
        .zip(responses)
        .map(|(label, g)| bode_series(format!("simulation, {label}"), freqs, g.clone()))
        .collect()
}

/// A sweep's responses as JSON: frequencies, magnitudes, phases in degrees.
pub(crate) fn sweep_json(freqs: &[f64], g: &[num_complex::Complex64]) -> serde_json::Value {
    serde_json::json!({
        "frequency_rad_s": freqs,
        "magnitude": g.iter().map(|z| z.norm()).collect::<Vec<_>>(),
        "phase_deg": g.iter().map(|z| z.arg().to_degrees()).collect::<Vec<_>>(),
    })
}

/// `x` with 3 significant figures.
pub(crate) fn sig3(x: f64) -> String {
    crate::table::sig(x, 3)
}

/// Frequency of the largest `|response|`, rad/s, and that magnitude.
pub(crate) fn peak(freqs: &[f64], response: &[num_complex::Complex64]) -> (f64, f64) {
    freqs
        .iter()
        .zip(response)
        .map(|(&w, g)| (w, g.norm()))
        .fold((f64::NAN, f64::NEG_INFINITY), |best, p| {
            if p.1 > best.1 {
                p
            } else {
                best
            }
        })
}
