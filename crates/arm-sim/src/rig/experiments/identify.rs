//! Open-loop identification (thesis 6.2): swept sines, single-frequency Fourier analysis, and a
//! second-order fit, for the force transfer `T_l/T_m` (output clamped, eq 6.1) and the impedance
//! `T_l/θ_l` (motor unpowered, output moved by the position motor, eq 6.3).

use super::{
    bode_plot, bode_series, peak, run_sweeps, sig3, standard_variants, sweep_json, Comparison,
    Experiment, ExperimentOutput, Heading, RigContext, SWEEP_RANGE_RAD_S,
};
use crate::plot::{BodeSeries, LegendCorner};
use crate::rig::fit::{fit_second_order, Numerator, SecondOrderFit};
use crate::rig::sine::Excitation;
use crate::rig::sweep::log_spaced;
use crate::rig::thesis::ThesisCh6;
use crate::rig::world::{Fixture, RigError};
use num_complex::Complex64;
use sea_joint::analysis::LinearModel;
use sea_joint::{ActuatorParams, Command};
use serde_json::json;

/// Largest motor-torque amplitude of the force sweep, N·m.
const FORCE_AMPLITUDE_MAX_NM: f64 = 1.0;
/// Output-torque amplitude the force sweep aims at (the amplitude is `min(max, this/|G_lin|)`),
/// N·m: well inside the 4 N·m rating at the resonance, and large against the backlash band's
/// torque-free play.
const OUTPUT_TORQUE_TARGET_NM: f64 = 1.0;
/// Largest motion amplitude of the impedance sweep, rad.
const MOTION_AMPLITUDE_MAX_RAD: f64 = 0.05;

/// The open-loop impedance model of an unpowered motor (no servo, no feedforward).
fn unpowered(p: &ActuatorParams) -> LinearModel {
    let mut q = p.clone();
    q.controller.enabled = false;
    LinearModel::from_params(&q)
}

fn fit_json(f: &SecondOrderFit) -> serde_json::Value {
    let poles: Vec<[f64; 2]> = f.poles().iter().map(|p| [p.re, p.im]).collect();
    json!({
        "poles_rad_s": poles,
        "numerator": f.numerator,
        "c": f.c, "d": f.d, "a1": f.a1, "a0": f.a0,
        "natural_frequency_rad_s": f.natural_frequency_rad_s,
        "damping_ratio": f.damping_ratio,
        "rms_relative_error": f.rms_relative_error,
    })
}

fn peak_json(freqs: &[f64], g: &[Complex64]) -> serde_json::Value {
    let (w, m) = peak(freqs, g);
    json!({"frequency_rad_s": w, "magnitude": m})
}

/// Why the full actuator's fit departs from the linear one, as separate probes (each
/// nonlinearity alone, the same sweep) found it.
const NONLINEAR_NOTE: &str = "backlash alone (the preset's assumed 0.5°) breaks the \
    resonance: near ωn the shaped drive moves the motor by about ±4 mrad, inside the ±4.4 mrad \
    band, so it rattles without loading the spring; the gearbox efficiency alone (0.60 both \
    ways, a loss proportional to the transmitted torque) roughly doubles ζ. The thesis's clean \
    resonance with ζ = 0.10 says its gear train had less effective backlash and loss at these \
    small oscillating loads than the preset assumes";

/// Fits with a larger RMS relative error than this are reported as no fit: their coefficients
/// describe no resonance of the data.
const FIT_VALID_RMS: f64 = 0.25;

/// `value` of a fit, or "no fit" when the fit is not valid.
fn fitted(f: &SecondOrderFit, value: f64) -> String {
    if f.rms_relative_error <= FIT_VALID_RMS {
        sig3(value)
    } else {
        format!(
            "no fit (RMS error {} %)",
            sig3(100.0 * f.rms_relative_error)
        )
    }
}

/// `identify-force`.
pub fn identify_force(ctx: &RigContext) -> Result<ExperimentOutput, RigError> {
    let thesis = ThesisCh6::embedded().force_open_loop;
    let (lo, hi, n) = SWEEP_RANGE_RAD_S;
    let freqs = log_spaced(lo, hi, n);
    let variants = standard_variants(&ctx.actuator);
    let models: Vec<LinearModel> = variants
        .iter()
        .map(|v| LinearModel::from_params(&v.actuator))
        .collect();
    let sweeps: Vec<_> = variants
        .iter()
        .map(|v| (v.actuator.clone(), Fixture::Clamped))
        .collect();
    let results = run_sweeps(ctx, "identify-force", &freqs, &sweeps, &|i, w| {
        Excitation::MotorTorque {
            amplitude_nm: (OUTPUT_TORQUE_TARGET_NM / models[i].force_tf_open_loop(w).norm())
                .min(FORCE_AMPLITUDE_MAX_NM),
            bias_nm: 0.0,
        }
    })?;
    let responses: Vec<Vec<Complex64>> = results
        .iter()
        .map(|r| r.iter().map(|x| x.transfer()).collect())
        .collect();
    let mut fits = Vec::new();
    for (v, g) in variants.iter().zip(&responses) {
        fits.push(
            fit_second_order(Numerator::Constant, &freqs, g).map_err(|source| RigError::Fit {
                what: format!("identify-force, {}", v.label),
                source,
            })?,
        );
    }
    let wn_model = models[0].natural_frequency_rad_s();
    let zeta_model = models[0].damping_ratio();
    let mut comparisons = Vec::new();
    for (v, f) in variants.iter().zip(&fits) {
        comparisons.push(Comparison::new(
            format!("ωn, {} (rad/s)", v.label),
            fitted(f, f.natural_frequency_rad_s),
            sig3(thesis.natural_frequency_rad_s),
            &thesis.section,
            format!(
                "√(k/J) of the preset's model: {}; fit RMS error {} %",
                sig3(wn_model),
                sig3(100.0 * f.rms_relative_error)
            ),
        ));
        comparisons.push(Comparison::new(
            format!("ζ, {}", v.label),
            fitted(f, f.damping_ratio),
            sig3(thesis.damping_ratio),
            &thesis.section,
            format!("b/(2√(kJ)) of the model: {}", sig3(zeta_model)),
        ));
        comparisons.push(Comparison::new(
            format!("DC gain c/a₀, {}", v.label),
            fitted(f, f.c / f.a0),
            "1.01 (1494/1475, once scaled from current to motor torque)",
            &thesis.section,
            "1 for the lossless linear plant",
        ));
    }
    let lin = &fits[2];
    let as_given = &fits[0];
    let lossless = &fits[1];
    let findings = vec![
        format!(
            "Under the linear model's assumptions the sweep identifies ωn = {} rad/s and ζ = {} \
             against √(k/J) = {} and b/(2√(kJ)) = {}: the rig, the Fourier analysis and the fit \
             recover the model.",
            sig3(lin.natural_frequency_rad_s),
            sig3(lin.damping_ratio),
            sig3(wn_model),
            sig3(zeta_model)
        ),
        format!(
            "With the thesis's voltage drive and friction but a lossless gear train, ωn = {} \
             rad/s (ζ = {}). The drive's back-EMF compensation works from the encoder velocity, \
             differenced at 250 Hz and held, about 4 ms late, so part of the back-EMF acts on \
             the motor as a delayed force; with the velocity estimated at every 1 kHz tick \
             instead, a probe brought ωn back within 2.5 % of √(k/J). The preset's J (0.03 kg·m², \
             the thesis's inference from ωn = 38.4 rad/s) assumes an ideal drive.",
            sig3(lossless.natural_frequency_rad_s),
            sig3(lossless.damping_ratio)
        ),
        format!(
            "The actuator as given fits a second-order model with {} % RMS error: \
             {NONLINEAR_NOTE}. This is a disagreement with the preset's assumed backlash and \
             efficiency, not a property of SEAs; the preset was not tuned to remove it.",
            sig3(100.0 * as_given.rms_relative_error)
        ),
    ];
    let thesis_model = {
        // The thesis's numerator is per unit current; scaled to motor torque it is about a0.
        let mut f = thesis.as_fit();
        f.c = f.a0;
        f
    };
    let dense = log_spaced(lo, hi, 300);
    let mut plot_series: Vec<BodeSeries> = variants
        .iter()
        .zip(&responses)
        .map(|(v, g)| bode_series(format!("simulation, {}", v.label), &freqs, g.clone()))
        .collect();
    plot_series.push(bode_series(
        "fit (linear assumptions)",
        &dense,
        dense.iter().map(|&w| lin.response(w)).collect(),
    ));
    plot_series.push(bode_series(
        "thesis eq 6.1 (scaled to motor torque)",
        &dense,
        dense.iter().map(|&w| thesis_model.response(w)).collect(),
    ));
    let plots = vec![bode_plot(
        "identify_force_bode.svg",
        "Open-loop force transfer T_l/T_m, output clamped (thesis 6.2, Fig 6-1)",
        "|T_l/T_m|",
        plot_series,
        LegendCorner::LowerLeft,
    )?];
    let data = json!({
        "variants": variants.iter().zip(&responses).zip(&fits).map(|((v, g), f)| json!({
            "label": v.label,
            "sweep": sweep_json(&freqs, g),
            "fit": fit_json(f),
            "peak": peak_json(&freqs, g),
        })).collect::<Vec<_>>(),
        "model_natural_frequency_rad_s": wn_model,
        "model_damping_ratio": zeta_model,
        "thesis": fit_json(&thesis.as_fit()),
    });
    let heading = Heading {
        experiment: Experiment::IdentifyForce,
        title: "Open-loop force transfer, output clamped".to_string(),
        section: thesis.section.clone(),
        method: format!(
            "Output clamped (joint limits [0, 0]). Open-loop motor torque (Command::MotorTorque) \
         A·sin(ωt) at {n} frequencies from {lo} to {hi} rad/s, A = min({FORCE_AMPLITUDE_MAX_NM}, \
         {OUTPUT_TORQUE_TARGET_NM}/|G_lin(ω)|) N·m so the output torque stays near \
         {OUTPUT_TORQUE_TARGET_NM} N·m; each frequency settles ≥ 1.5 s and 3 periods, then \
         whole periods (≥ 1 s, ≥ 4) are Fourier-analysed at ω. T_m is the commanded motor \
         torque at the joint (the thesis's input was motor current). Fit: \
         c/(s² + a₁s + a₀) by Sanathanan–Koerner iteration on the relative error."
        ),
    };
    Ok(heading.output(comparisons, findings, data, plots))
}

/// `identify-impedance`.
pub fn identify_impedance(ctx: &RigContext) -> Result<ExperimentOutput, RigError> {
    let thesis = ThesisCh6::embedded().impedance_open_loop;
    let (lo, hi, n) = SWEEP_RANGE_RAD_S;
    let freqs = log_spaced(lo, hi, n);
    let variants = standard_variants(&ctx.actuator);
    let models: Vec<LinearModel> = variants.iter().map(|v| unpowered(&v.actuator)).collect();
    let sweeps: Vec<_> = variants
        .iter()
        .map(|v| (v.actuator.clone(), Fixture::Driven))
        .collect();
    let results = run_sweeps(ctx, "identify-impedance", &freqs, &sweeps, &|i, w| {
        Excitation::Motion {
            amplitude_rad: (OUTPUT_TORQUE_TARGET_NM / models[i].impedance_open_loop(w).norm())
                .min(MOTION_AMPLITUDE_MAX_RAD),
            command: Command::Off,
        }
    })?;
    let responses: Vec<Vec<Complex64>> = results
        .iter()
        .map(|r| r.iter().map(|x| x.impedance()).collect())
        .collect();
    let mut fits = Vec::new();
    for (v, z) in variants.iter().zip(&responses) {
        let fit = |numerator| {
            fit_second_order(numerator, &freqs, z).map_err(|source| RigError::Fit {
                what: format!("identify-impedance, {}", v.label),
                source,
            })
        };
        fits.push((
            fit(Numerator::SecondOrder)?,
            fit(Numerator::SecondOrderDamped)?,
        ));
    }
    let k = ctx.actuator.spring.mean_stiffness_nm_per_rad();
    let wn_model = models[0].natural_frequency_rad_s();
    let mut comparisons = Vec::new();
    for (v, (f, fd)) in variants.iter().zip(&fits) {
        comparisons.push(Comparison::new(
            format!("ωn, {} (rad/s)", v.label),
            format!(
                "{} (thesis form: {})",
                fitted(fd, fd.natural_frequency_rad_s),
                fitted(f, f.natural_frequency_rad_s)
            ),
            sig3(thesis.natural_frequency_rad_s),
            &thesis.section,
            format!(
                "√(k/J) = {}; fit with the s term: RMS error {} %",
                sig3(wn_model),
                sig3(100.0 * fd.rms_relative_error)
            ),
        ));
        comparisons.push(Comparison::new(
            format!("ζ, {}", v.label),
            format!(
                "{} (thesis form: {})",
                fitted(fd, fd.damping_ratio),
                fitted(f, f.damping_ratio)
            ),
            sig3(thesis.damping_ratio),
            &thesis.section,
            "",
        ));
        comparisons.push(Comparison::new(
            format!(
                "numerator c (high-frequency stiffness), {} (N·m/rad)",
                v.label
            ),
            format!("{} (thesis form: {})", fitted(fd, fd.c), fitted(f, f.c)),
            sig3(thesis.c),
            &thesis.section,
            format!("−k of the preset: {}", sig3(-k)),
        ));
    }
    let (lin, lin_d) = &fits[2];
    let findings = vec![
        format!(
            "The thesis's form −c·s²/(s² + a₁s + a₀) has no term for the motor's viscous \
             damping b, which makes the unpowered actuator a damper −b·s at low frequency; under \
             the linear assumptions it fits with {} % RMS error, the form with an s term with {} % \
             (ωn = {} rad/s against √(k/J) = {}).",
            sig3(100.0 * lin.rms_relative_error),
            sig3(100.0 * lin_d.rms_relative_error),
            sig3(lin_d.natural_frequency_rad_s),
            sig3(wn_model)
        ),
        format!(
            "The thesis's identified ωn (36.1 rad/s) is below its force-transfer ωn (38.4); it \
             suspected bearing friction with the shaft moving. The simulation with friction and \
             backlash gives ωn = {} rad/s (with the s term; RMS error {} %). The same \
             nonlinearities act as in the force sweep: {NONLINEAR_NOTE}.",
            fitted(&fits[0].1, fits[0].1.natural_frequency_rad_s),
            sig3(100.0 * fits[0].1.rms_relative_error)
        ),
    ];
    let dense = log_spaced(lo, hi, 300);
    let mut plot_series: Vec<BodeSeries> = variants
        .iter()
        .zip(&responses)
        .map(|(v, z)| bode_series(format!("simulation, {}", v.label), &freqs, z.clone()))
        .collect();
    plot_series.push(bode_series(
        "fit with s term (linear assumptions)",
        &dense,
        dense.iter().map(|&w| lin_d.response(w)).collect(),
    ));
    plot_series.push(bode_series(
        "thesis eq 6.3",
        &dense,
        dense.iter().map(|&w| thesis.as_fit().response(w)).collect(),
    ));
    let plots = vec![bode_plot(
        "identify_impedance_bode.svg",
        "Open-loop impedance T_l/θ_l, motor unpowered (thesis 6.2, Fig 6-2)",
        "|Z| re 1 N·m/rad",
        plot_series,
        LegendCorner::LowerRight,
    )?];
    let data = json!({
        "variants": variants.iter().zip(&responses).zip(&fits).map(|((v, z), (f, fd))| json!({
            "label": v.label,
            "sweep": sweep_json(&freqs, z),
            "fit_thesis_form": fit_json(f),
            "fit_with_s_term": fit_json(fd),
        })).collect::<Vec<_>>(),
        "model_natural_frequency_rad_s": wn_model,
        "thesis": fit_json(&thesis.as_fit()),
    });
    let heading = Heading {
        experiment: Experiment::IdentifyImpedance,
        title: "Open-loop impedance, motor unpowered".to_string(),
        section: thesis.section.clone(),
        method: format!(
            "Motor unpowered (Command::Off). The position motor (rapier's implicit joint motor, \
         5000 N·m/rad, 5 N·m·s/rad) moves the output by a·sin(ωt) at {n} frequencies from \
         {lo} to {hi} rad/s, a = min({MOTION_AMPLITUDE_MAX_RAD} rad, \
         {OUTPUT_TORQUE_TARGET_NM} N·m/|Z_lin(ω)|); Z = T_l/θ_l from the measured angle. \
         Fits: the thesis's −c·s²/(s² + a₁s + a₀), and (c·s² + d·s)/(s² + a₁s + a₀)."
        ),
    };
    Ok(heading.output(comparisons, findings, data, plots))
}
