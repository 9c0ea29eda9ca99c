//! Closed-loop sweeps: the torque loop's force transfer and impedance against the linear
//! prediction (thesis 6.3–6.4), with backlash on and off and with a torque bias; and the
//! impedance against K_ff (6.5).

use super::{
    bode_plot, bode_series, linear_assumptions, run_sweeps, sig3, simulated_series, sweep_json,
    Comparison, Experiment, ExperimentOutput, Heading, RigContext, SWEEP_RANGE_RAD_S,
};
use crate::plot::{BodeSeries, LegendCorner};
use crate::rig::sine::Excitation;
use crate::rig::sweep::log_spaced;
use crate::rig::thesis::ThesisCh6;
use crate::rig::world::{Fixture, RigError};
use num_complex::Complex64;
use sea_joint::analysis::{LinearModel, SampledLoop};
use sea_joint::{ActuatorParams, Command};
use serde_json::json;

/// Torque bias of the biased runs, N·m: the thesis's way of keeping the gear train on one side
/// of the backlash (6.4).
const BIAS_NM: f64 = 1.5;
/// Output-torque amplitude the unbiased sweeps aim at, N·m.
const TARGET_NM: f64 = 0.5;
/// Output-torque amplitude of the biased sweeps, N·m: small against the bias, so the spring
/// never unloads ("small torques had to be used", 6.4).
const BIASED_TARGET_NM: f64 = 0.3;
/// Largest motion amplitude of the impedance sweeps, rad.
const MOTION_MAX_RAD: f64 = 0.05;

/// The largest resonance of a sampled response: an interior local maximum of `|g|` at least
/// 10 % above the smallest value after it and above the value at the lowest frequency (a peak,
/// not a plateau, a low-pass roll-off or a rise to the last point).
/// `(frequency, magnitude)`.
fn resonance(freqs: &[f64], g: &[Complex64]) -> Option<(f64, f64)> {
    let m: Vec<f64> = g.iter().map(|z| z.norm()).collect();
    (1..m.len().saturating_sub(1))
        .filter(|&i| m[i] >= m[i - 1] && m[i] > m[i + 1])
        .filter(|&i| {
            let after = m[i + 1..].iter().fold(f64::INFINITY, |a, &b| a.min(b));
            m[i] >= 1.1 * after && m[i] >= 1.1 * m[0]
        })
        .map(|i| (freqs[i], m[i]))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

fn resonance_text(r: Option<(f64, f64)>) -> String {
    match r {
        Some((w, m)) => format!("{} at {} rad/s", sig3(m), sig3(w)),
        None => "none".to_string(),
    }
}

/// First frequency where `|g|` falls below `1/√2` of its value at the lowest frequency, rad/s
/// (linear interpolation in log frequency); NaN if it never does.
fn bandwidth(freqs: &[f64], g: &[Complex64]) -> f64 {
    let m: Vec<f64> = g.iter().map(|z| z.norm()).collect();
    let level = m[0] / std::f64::consts::SQRT_2;
    for i in 1..m.len() {
        if m[i] < level {
            let t = (m[i - 1] - level) / (m[i - 1] - m[i]);
            return (freqs[i - 1].ln() + t * (freqs[i] / freqs[i - 1]).ln()).exp();
        }
    }
    f64::NAN
}

/// Index of the frequency nearest `w` (log distance).
fn nearest(freqs: &[f64], w: f64) -> usize {
    freqs
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 / w).ln().abs().total_cmp(&(b.1 / w).ln().abs()))
        .map_or(0, |(i, _)| i)
}

/// A closed-loop run: label, actuator, torque bias, target amplitude.
struct Run {
    label: &'static str,
    actuator: ActuatorParams,
    bias_nm: f64,
    target_nm: f64,
}

fn runs(p: &ActuatorParams) -> Vec<Run> {
    let mut no_backlash = p.clone();
    no_backlash.gearbox.backlash_rad = 0.0;
    vec![
        Run {
            label: "backlash on",
            actuator: p.clone(),
            bias_nm: 0.0,
            target_nm: TARGET_NM,
        },
        Run {
            label: "backlash off",
            actuator: no_backlash,
            bias_nm: 0.0,
            target_nm: TARGET_NM,
        },
        Run {
            label: "backlash on, 1.5 N·m bias",
            actuator: p.clone(),
            bias_nm: BIAS_NM,
            target_nm: BIASED_TARGET_NM,
        },
    ]
}

/// `closed-loop`.
pub fn closed_loop(ctx: &RigContext) -> Result<ExperimentOutput, RigError> {
    let thesis = ThesisCh6::embedded().closed_loop;
    let (lo, hi, n) = SWEEP_RANGE_RAD_S;
    let freqs = log_spaced(lo, hi, n);
    let runs = runs(&ctx.actuator);
    let model = LinearModel::from_params(&ctx.actuator);
    // The force sweeps (output clamped), then the impedance sweeps (output moved), run by run.
    let sweeps: Vec<_> = [Fixture::Clamped, Fixture::Driven]
        .iter()
        .flat_map(|f| runs.iter().map(|r| (r.actuator.clone(), f.clone())))
        .collect();
    let results = run_sweeps(ctx, "closed-loop", &freqs, &sweeps, &|i, w| {
        let r = &runs[i % runs.len()];
        if i < runs.len() {
            Excitation::Torque {
                amplitude_nm: (r.target_nm / model.force_tf_closed_loop(w).norm())
                    .min(2.0 * r.target_nm),
                bias_nm: r.bias_nm,
            }
        } else {
            Excitation::Motion {
                amplitude_rad: (r.target_nm / model.impedance_closed_loop(w).norm())
                    .min(MOTION_MAX_RAD),
                command: Command::Torque {
                    torque_nm: r.bias_nm,
                },
            }
        }
    })?;
    let force: Vec<Vec<Complex64>> = results[..runs.len()]
        .iter()
        .map(|r| r.iter().map(|x| x.transfer()).collect())
        .collect();
    let imp: Vec<Vec<Complex64>> = results[runs.len()..]
        .iter()
        .map(|r| r.iter().map(|x| x.impedance()).collect())
        .collect();
    let dense = log_spaced(lo, hi, 300);
    let pred_force: Vec<Complex64> = dense
        .iter()
        .map(|&w| model.force_tf_closed_loop(w))
        .collect();
    let pred_imp: Vec<Complex64> = dense
        .iter()
        .map(|&w| model.impedance_closed_loop(w))
        .collect();
    let open_imp: Vec<Complex64> = {
        let mut q = ctx.actuator.clone();
        q.controller.enabled = false;
        let m = LinearModel::from_params(&q);
        dense.iter().map(|&w| m.impedance_open_loop(w)).collect()
    };
    let pred_res = resonance(&dense, &pred_force);
    let pred_bw = bandwidth(&dense, &pred_force);
    let i63 = nearest(&freqs, thesis.extra_resonance_force_rad_s);
    let w63 = freqs[i63];
    let pred63 = model.force_tf_closed_loop(w63).norm();
    let mut comparisons = Vec::new();
    let poles = model.closed_loop_poles();
    comparisons.push(Comparison::new(
        "closed-loop poles of the linear model (rad/s)",
        poles
            .iter()
            .map(|p| format!("{} {:+}j", sig3(p.re), sig3(p.im)))
            .collect::<Vec<_>>()
            .join(", "),
        "−3.85 ± 38.2j, −65.7 ± 75.5j, −13.9",
        &thesis.section,
        "Table 6.2 also lists the open-loop plant pair −3.85 ± 38.2j; the model's cubic has the other three",
    ));
    let mut extra = Vec::new();
    for (r, g) in runs.iter().zip(&force) {
        let res = resonance(&freqs, g);
        let ratio63 = g[i63].norm() / pred63;
        extra.push((res, ratio63, bandwidth(&freqs, g)));
        comparisons.push(Comparison::new(
            format!("force transfer, {}: resonance; |T_l/T_d| at {} rad/s; −3 dB bandwidth", r.label, sig3(w63)),
            format!(
                "{}; {}; {} rad/s",
                resonance_text(res),
                sig3(g[i63].norm()),
                sig3(bandwidth(&freqs, g))
            ),
            format!(
                "measured: an under-damped pole near {} rad/s, higher gain than predicted at low frequency",
                sig3(thesis.extra_resonance_force_rad_s)
            ),
            &thesis.section,
            format!(
                "prediction: resonance {}; {}; {} rad/s. Low-frequency gain {} (predicted {})",
                resonance_text(pred_res),
                sig3(pred63),
                sig3(pred_bw),
                sig3(g[0].norm()),
                sig3(model.force_tf_closed_loop(freqs[0]).norm())
            ),
        ));
    }
    let k = ctx.actuator.spring.mean_stiffness_nm_per_rad();
    let pred_imp_res = resonance(&dense, &pred_imp);
    for (r, z) in runs.iter().zip(&imp) {
        let last = z.len() - 1;
        comparisons.push(Comparison::new(
            format!(
                "closed-loop impedance, {}: |Z| at {} rad/s; resonance (N·m/rad)",
                r.label,
                sig3(freqs[last])
            ),
            format!(
                "{}; {}",
                sig3(z[last].norm()),
                resonance_text(resonance(&freqs, z))
            ),
            format!(
                "high-frequency {}; under-damped near {} rad/s",
                sig3(thesis.high_frequency_impedance_nm_per_rad),
                sig3(thesis.extra_resonance_impedance_rad_s)
            ),
            &thesis.section,
            format!(
                "prediction {}; {}. k = {}, k(1 − K_ff) = {}",
                sig3(model.impedance_closed_loop(freqs[last]).norm()),
                resonance_text(pred_imp_res),
                sig3(k),
                sig3(k * (1.0 - ctx.actuator.controller.kff))
            ),
        ));
    }
    // Does backlash make the extra resonance? Reproduced if the run with backlash has a
    // resonance near the thesis's and the runs without backlash's effect do not.
    let near = |r: Option<(f64, f64)>| r.is_some_and(|(w, _)| (40.0..=80.0).contains(&w));
    let (on, off, biased) = (extra[0], extra[1], extra[2]);
    let reproduced = near(on.0) && !near(off.0) && !near(biased.0);
    let findings = vec![
        if reproduced {
            format!(
                "Reproduced: with backlash the force response has a resonance ({}) that the \
                 runs without backlash ({}) and with the {BIAS_NM} N·m bias ({}) do not: the \
                 simulation supports the thesis's account that backlash makes the extra pole \
                 and a bias removes it.",
                resonance_text(on.0),
                resonance_text(off.0),
                resonance_text(biased.0)
            )
        } else {
            format!(
                "Not reproduced: no run shows the thesis's extra resonance between 40 and \
                 80 rad/s (backlash on: {}; off: {}; biased: {}). At {} rad/s the response is \
                 {}× the linear prediction with backlash, {}× without it and {}× with the bias: \
                 in this model backlash only takes gain away, the way a dead band does when \
                 nothing excites a limit cycle. The simulated band is the preset's assumed \
                 0.5°; a larger band, or the thesis's fixed-point arithmetic, may be what made \
                 its pole.",
                resonance_text(on.0),
                resonance_text(off.0),
                resonance_text(biased.0),
                sig3(w63),
                sig3(on.1),
                sig3(off.1),
                sig3(biased.1)
            )
        },
        format!(
            "−3 dB bandwidths: backlash on {} rad/s, off {} rad/s, biased {} rad/s; linear \
             prediction {} rad/s.",
            sig3(on.2),
            sig3(off.2),
            sig3(biased.2),
            sig3(pred_bw)
        ),
    ];
    let mut fs = simulated_series(runs.iter().map(|r| r.label), &freqs, &force);
    fs.push(bode_series(
        "linear prediction".to_string(),
        &dense,
        pred_force,
    ));
    let mut zs = simulated_series(runs.iter().map(|r| r.label), &freqs, &imp);
    zs.push(bode_series(
        "linear prediction".to_string(),
        &dense,
        pred_imp,
    ));
    zs.push(bode_series(
        "open loop, unpowered (eq 3.5)".to_string(),
        &dense,
        open_imp,
    ));
    let plots = vec![
        bode_plot(
            "closed_loop_force_bode.svg",
            "Closed-loop force transfer T_l/T_d, output clamped (6.4, Figs 6-6, 6-7)",
            "|T_l/T_d|",
            fs,
            LegendCorner::LowerLeft,
        )?,
        bode_plot(
            "closed_loop_impedance_bode.svg",
            "Closed-loop impedance T_l/θ_l (6.4, Fig 6-8)",
            "|Z| re 1 N·m/rad",
            zs,
            LegendCorner::LowerRight,
        )?,
    ];
    let data = json!({
        "runs": runs.iter().zip(force.iter().zip(&imp)).map(|(r, (g, z))| json!({
            "label": r.label,
            "bias_nm": r.bias_nm,
            "backlash_rad": r.actuator.gearbox.backlash_rad,
            "force": sweep_json(&freqs, g),
            "impedance": sweep_json(&freqs, z),
        })).collect::<Vec<_>>(),
        "extra_resonance_reproduced": reproduced,
        "predicted_force_resonance": pred_res,
        "predicted_force_bandwidth_rad_s": pred_bw,
        "model_poles": poles.iter().map(|p| [p.re, p.im]).collect::<Vec<_>>(),
    });
    let heading = Heading {
        experiment: Experiment::ClosedLoop,
        title: "Closed torque loop: force transfer and impedance".to_string(),
        section: thesis.section.clone(),
        method: format!(
            "Torque loop closed with the actuator's gains. Force: output clamped, desired torque \
         bias + A·sin(ωt), A = min(2·target, target/|G_cl,lin(ω)|), target {TARGET_NM} N·m \
         ({BIASED_TARGET_NM} N·m on the {BIAS_NM} N·m bias). Impedance: desired torque \
         held at the bias while the position motor moves the output by \
         min({MOTION_MAX_RAD} rad, target/|Z_cl,lin(ω)|). Runs: backlash as given, backlash \
         0, and backlash as given with the bias. {n} frequencies, {lo}–{hi} rad/s."
        ),
    };
    Ok(heading.output(comparisons, findings, data, plots))
}

/// `kff`.
pub fn kff(ctx: &RigContext) -> Result<ExperimentOutput, RigError> {
    let thesis = ThesisCh6::embedded().kff;
    let (lo, hi, n) = SWEEP_RANGE_RAD_S;
    let freqs = log_spaced(lo, hi, n);
    let bases = [
        ("as given", ctx.actuator.clone()),
        ("linear assumptions", linear_assumptions(&ctx.actuator)),
    ];
    // (variant, K_ff, actuator), variant-major.
    let cases: Vec<(&str, f64, ActuatorParams)> = bases
        .iter()
        .flat_map(|(label, base)| {
            thesis.values.iter().map(move |&kff| {
                let mut p = base.clone();
                p.controller.kff = kff;
                (*label, kff, p)
            })
        })
        .collect();
    let models: Vec<LinearModel> = cases
        .iter()
        .map(|c| LinearModel::from_params(&c.2))
        .collect();
    let sweeps: Vec<_> = cases
        .iter()
        .map(|c| (c.2.clone(), Fixture::Driven))
        .collect();
    let results = run_sweeps(ctx, "kff", &freqs, &sweeps, &|i, w| Excitation::Motion {
        amplitude_rad: (TARGET_NM / models[i].impedance_closed_loop(w).norm()).min(MOTION_MAX_RAD),
        command: Command::Torque { torque_nm: 0.0 },
    })?;
    let imp: Vec<Vec<Complex64>> = results
        .iter()
        .map(|r| r.iter().map(|x| x.impedance()).collect())
        .collect();
    let i10 = nearest(&freqs, 10.0);
    let w10 = freqs[i10];
    let mut comparisons = Vec::new();
    let mut low = Vec::new();
    for ((c, z), m) in cases.iter().zip(&imp).zip(&models) {
        let sim = z[i10].norm();
        let pred = m.impedance_closed_loop(w10).norm();
        let sampled = SampledLoop::from_params(&c.2).impedance(w10).norm();
        low.push(sim);
        comparisons.push(Comparison::new(
            format!(
                "|Z({} rad/s)|, K_ff = {}, {} (N·m/rad)",
                sig3(w10),
                c.1,
                c.0
            ),
            sig3(sim),
            if (c.1 - thesis.chosen).abs() < 1e-12 {
                "lower with larger K_ff; 0.27 chosen".to_string()
            } else {
                "lower with larger K_ff".to_string()
            },
            &thesis.section,
            format!(
                "linear prediction {}; sampled-data (1 kHz, sensor filters) {}",
                sig3(pred),
                sig3(sampled)
            ),
        ));
    }
    let k = thesis.values.len();
    let monotone = |v: &[f64]| v.windows(2).all(|w| w[1] <= w[0]);
    let (given, linear) = (&low[..k], &low[k..]);
    let list = |v: &[f64]| v.iter().map(|x| sig3(*x)).collect::<Vec<_>>().join(" → ");
    let findings =
        vec![
            format!(
            "Under the linear assumptions (ideal sensing and drive, no friction or backlash) the \
             impedance at {} rad/s {} with K_ff ({}), as the linear model and the thesis say.",
            sig3(w10),
            if monotone(linear) { "falls" } else { "does not fall monotonically" },
            list(linear)
        ),
            format!(
            "With the actuator as given it {} ({}), {}. The feedforward torque K_ff·J·θ̈_l comes \
             from the load acceleration, estimated by differencing the encoder (1440 counts per \
             motor turn, 6.6e-5 rad at the joint) twice at 250 Hz: a resolution of about \
             4 rad/s², as large as the test motion's own acceleration at this frequency, so the \
             feedforward adds mostly quantisation noise here — the thesis's \"the signal is \
             noisy\" — and friction and backlash set the low-frequency impedance.",
            if monotone(given) { "falls" } else { "does not fall" },
            list(given),
            if monotone(given) { "as in the thesis" } else { "unlike the thesis" }
        ),
        ];
    let dense = log_spaced(lo, hi, 300);
    let mut zs: Vec<BodeSeries> = cases
        .iter()
        .zip(&imp)
        .take(k)
        .map(|(c, z)| bode_series(format!("simulation, K_ff = {}", c.1), &freqs, z.clone()))
        .collect();
    for (c, m) in cases.iter().zip(&models).take(k) {
        zs.push(bode_series(
            format!("linear, K_ff = {}", c.1),
            &dense,
            dense.iter().map(|&w| m.impedance_closed_loop(w)).collect(),
        ));
    }
    let plots = vec![bode_plot(
        "kff_impedance_bode.svg",
        "Closed-loop impedance against K_ff (6.5, Fig 6-9)",
        "|Z| re 1 N·m/rad",
        zs,
        LegendCorner::LowerRight,
    )?];
    let data = json!({
        "cases": cases.iter().zip(&imp).map(|(c, z)| json!({
            "variant": c.0, "kff": c.1, "impedance": sweep_json(&freqs, z),
        })).collect::<Vec<_>>(),
        "low_frequency_rad_s": w10,
        "low_frequency_magnitude_as_given": given,
        "low_frequency_magnitude_linear": linear,
        "monotone_as_given": monotone(given),
        "monotone_linear": monotone(linear),
    });
    let heading = Heading {
        experiment: Experiment::Kff,
        title: "Closed-loop impedance against K_ff".to_string(),
        section: thesis.section.clone(),
        method: format!(
            "Desired torque 0 with the loop closed; the position motor moves the output by \
         min({MOTION_MAX_RAD} rad, {TARGET_NM} N·m/|Z_cl,lin(ω)|); K_ff in {:?}, the rest \
         of the actuator as given, and again under the linear assumptions. {n} frequencies, \
         {lo}–{hi} rad/s.",
            thesis.values
        ),
    };
    Ok(heading.output(comparisons, findings, data, plots))
}
