//! The performance-limit test of thesis 6.7: at each test frequency, over a grid of output
//! impedances set by the position motor, the largest torque the actuator tracks, next to the
//! saturation theory of chapter 4 — as heat maps.
//!
//! # What "tracked within 10 %" means here
//!
//! The thesis ramps the commanded force up and down and keeps the largest with a tracking error
//! under 10 %, but does not define the error. Measured against the command itself, sample by
//! sample, the torque loop's own phase lag (9° at 12 rad/s in the linear model, about 19° in
//! the simulation) is already a 16–33 % error with no saturation at all, yet the thesis's Fig
//! 6-14 finds nearly 4 N·m at 12 rad/s; so its error cannot count the loop's lag. Here the
//! error of a run is the RMS difference between the output torque and a sinusoid of the
//! commanded amplitude at the output's own phase (means removed), over the RMS of the command
//! ([`crate::rig::sine::SineResult::shape_error`]): amplitude error and distortion, not lag. As
//! the thesis observed of its own measure, it is large at small torques (backlash, friction and
//! the 8-bit converters distort them), smallest in between, and large again when the current or
//! the voltage saturates and clips the waveform; so, like its tester, the search keeps the
//! largest passing torque: it walks a geometric ladder of amplitudes down from the rating and
//! stops at the first that passes. The map's value is the output torque amplitude (the
//! fundamental of `T_l`) of that run; 0 when no amplitude passes (the thesis's "hole").
//!
//! The motion is set so that the impedance the actuator actually presents is near the grid's:
//! a calibration run at 1 N·m with the motion `T̂_d/Z` measures the loop's response
//! `G = T̂_l/T̂_d` at that point, and the search then moves the shaft by `G·T̂_d/Z`. The
//! achieved impedances are in the data, and their mean distance from the grid in the table.

use super::{sig3, Comparison, Experiment, ExperimentOutput, Heading, RigContext, SWEEP_DT_S};
use crate::model::ArmModel;
use crate::plot::{render_heatmap, HeatMap, Marker};
use crate::report::RenderedPlot;
use crate::rig::sine::{run_sine, Excitation, SineTest};
use crate::rig::sweep::progress_bar;
use crate::rig::thesis::ThesisCh6;
use crate::rig::world::{Fixture, RigError};
use num_complex::Complex64;
use rayon::prelude::*;
use sea_joint::analysis::{LimitKind, PerformanceLimits};
use sea_joint::ActuatorParams;
use serde::Serialize;
use serde_json::json;

/// The test frequencies, rad/s: the five the issue names from 6.7 (2, 4, 6, 7 and 10 Hz).
pub const LIMIT_FREQUENCIES_RAD_S: [f64; 5] = [12.0, 25.0, 37.7, 44.0, 62.8];
/// The smallest amplitude of the ladder, N·m.
pub const LADDER_MIN_NM: f64 = 0.25;
/// Rungs of the ladder from the rating down to [`LADDER_MIN_NM`]: 16, so each is 20 % below
/// the one above (4 N·m · 0.8^k ... with the last at 0.25 N·m, 16^(1/15) = 1.20).
pub const LADDER_RUNGS: usize = 16;
/// The calibration run's amplitude, N·m.
const CALIBRATION_NM: f64 = 1.0;
/// Periods settled before measuring (the integral pole at 14 rad/s decays by e^-4 in two
/// periods at 12 rad/s), and periods measured.
const SETTLE_PERIODS: f64 = 3.0;
const MEASURE_PERIODS: usize = 2;

/// One cell of a map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CellResult {
    /// Target impedance, N·m/rad.
    pub target_re: f64,
    /// Target impedance, N·m/rad.
    pub target_im: f64,
    /// Largest output torque amplitude tracked within the tolerance, N·m (0: none).
    pub max_torque_nm: f64,
    /// The commanded amplitude that gave it, N·m (0: none).
    pub command_nm: f64,
    /// Its error (see the module docs); the smallest error of the ladder when none passed.
    pub error: f64,
    /// `|T̂_l/T̂_d|` of the calibration run: the loop's gain at this point.
    pub loop_gain: f64,
    /// The impedance the reference run presented, N·m/rad.
    pub achieved_re: f64,
    /// The impedance the reference run presented, N·m/rad.
    pub achieved_im: f64,
}

fn test(w: f64, amplitude: f64, motion: Complex64) -> SineTest {
    SineTest {
        fixture: Fixture::Driven,
        w_rad_s: w,
        excitation: Excitation::TorqueWithMotion {
            amplitude_nm: amplitude,
            motion_re_rad_per_nm: motion.re,
            motion_im_rad_per_nm: motion.im,
        },
        settle_s: 0.3,
        settle_periods: SETTLE_PERIODS,
        measure_periods: MEASURE_PERIODS,
        dt_s: SWEEP_DT_S,
    }
}

/// The largest torque tracked at frequency `w` and impedance `z`, with `tolerance` (see the
/// module docs) and torques up to `max_nm`.
pub fn max_tracked_torque(
    model: &ArmModel,
    actuator: &ActuatorParams,
    w: f64,
    z: Complex64,
    tolerance: f64,
    max_nm: f64,
) -> Result<CellResult, RigError> {
    let mut motion = 1.0 / z;
    let calibration = run_sine(model, actuator, &test(w, CALIBRATION_NM, motion))?;
    let g = calibration.torque / calibration.excitation;
    if g.norm().is_finite() && g.norm() > 0.0 {
        motion = g / z;
    }
    let mut cell = CellResult {
        target_re: z.re,
        target_im: z.im,
        max_torque_nm: 0.0,
        command_nm: 0.0,
        error: f64::INFINITY,
        loop_gain: g.norm(),
        achieved_re: f64::NAN,
        achieved_im: f64::NAN,
    };
    let ratio = (LADDER_MIN_NM / max_nm).powf(1.0 / (LADDER_RUNGS - 1) as f64);
    for k in 0..LADDER_RUNGS {
        let a = max_nm * ratio.powi(k as i32);
        let r = run_sine(model, actuator, &test(w, a, motion))?;
        let achieved = r.impedance();
        if r.shape_error <= tolerance {
            cell.max_torque_nm = r.torque.norm();
            cell.command_nm = a;
            cell.error = r.shape_error;
            cell.achieved_re = achieved.re;
            cell.achieved_im = achieved.im;
            return Ok(cell);
        }
        if r.shape_error < cell.error {
            cell.error = r.shape_error;
            cell.achieved_re = achieved.re;
            cell.achieved_im = achieved.im;
        }
    }
    Ok(cell)
}

/// The map's half width at `w`, N·m/rad: wide enough for the zero at 0, the motor mass `Jω²`
/// and the bare spring `−k` (as `arm-sim analyze`'s maps).
fn half_width(limits: &PerformanceLimits, w: f64) -> f64 {
    (2.0 * limits.stiffness_nm_per_rad).max(1.5 * limits.inertia_kg_m2 * w * w)
}

/// Grid axis: `n` cell centres across `[−half, half]` (an even `n` leaves out Z = 0, where the
/// motion would be infinite).
pub fn grid_axis(half: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| -half + half * (2 * i + 1) as f64 / n as f64)
        .collect()
}

/// The saturation theory the simulated actuator should meet: eq 4.4 with the motor torque the
/// drive can deliver through the gearbox (`N·K_t·I_max·η_forward`, the 7.0 N·m current limit of
/// the preset), and eq 4.11's supply-voltage limit, the smaller of the two, capped at the
/// rating.
pub fn actuator_theory(p: &ActuatorParams) -> PerformanceLimits {
    let mut l = PerformanceLimits::from_params(p);
    l.max_motor_torque_nm = p.max_motor_torque_nm() * p.gearbox.forward_efficiency;
    l
}

/// `limits`.
pub fn limits(ctx: &RigContext) -> Result<ExperimentOutput, RigError> {
    let thesis = ThesisCh6::embedded().limits;
    let p = &ctx.actuator;
    let rated = p.rated_output_torque_nm;
    let eq44 = PerformanceLimits::from_params(p);
    let ours = actuator_theory(p);
    let n = ctx.limits_grid.max(2);
    let cells: Vec<(usize, Complex64)> = LIMIT_FREQUENCIES_RAD_S
        .iter()
        .enumerate()
        .flat_map(|(fi, &w)| {
            let axis = grid_axis(half_width(&eq44, w), n);
            let axis2 = axis.clone();
            axis.into_iter().flat_map(move |im| {
                axis2
                    .clone()
                    .into_iter()
                    .map(move |re| (fi, Complex64::new(re, im)))
            })
        })
        .collect();
    let bar = progress_bar(cells.len(), "limits", ctx.progress);
    let results: Vec<Result<CellResult, RigError>> = cells
        .par_iter()
        .map(|&(fi, z)| {
            let r = max_tracked_torque(
                &ctx.model,
                p,
                LIMIT_FREQUENCIES_RAD_S[fi],
                z,
                thesis.error_tolerance,
                rated,
            );
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    let results: Vec<CellResult> = results.into_iter().collect::<Result<_, _>>()?;
    let mut plots = Vec::new();
    let mut comparisons = Vec::new();
    let mut per_freq = Vec::new();
    for (fi, &w) in LIMIT_FREQUENCIES_RAD_S.iter().enumerate() {
        let cells = &results[fi * n * n..(fi + 1) * n * n];
        let half = half_width(&eq44, w);
        let axis = grid_axis(half, n);
        let sim: Vec<f64> = cells.iter().map(|c| c.max_torque_nm).collect();
        let theory44: Vec<f64> = cells
            .iter()
            .map(|c| {
                eq44.capped_limit(
                    LimitKind::CurrentSaturation,
                    w,
                    Complex64::new(c.target_re, c.target_im),
                )
            })
            .collect();
        let theory_ours: Vec<f64> = cells
            .iter()
            .map(|c| {
                let z = Complex64::new(c.target_re, c.target_im);
                ours.capped_limit(LimitKind::CurrentSaturation, w, z)
                    .min(ours.capped_limit(LimitKind::VoltageSaturation, w, z))
            })
            .collect();
        let (imax, best) =
            sim.iter().enumerate().fold(
                (0, f64::NEG_INFINITY),
                |b, (i, &v)| if v > b.1 { (i, v) } else { b },
            );
        let hole = sim.iter().filter(|&&v| v <= 0.0).count();
        let hole44 = theory44.iter().filter(|&&v| v < LADDER_MIN_NM).count();
        let mut gains: Vec<f64> = cells.iter().map(|c| c.loop_gain).collect();
        gains.sort_by(f64::total_cmp);
        let median_gain = gains[gains.len() / 2];
        let rel: Vec<f64> = sim
            .iter()
            .zip(&theory_ours)
            .filter(|(_, t)| **t > 0.0)
            .map(|(s, t)| (s - t).abs() / t)
            .collect();
        let mut sorted = rel.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted.get(sorted.len() / 2).copied().unwrap_or(f64::NAN);
        let deviations: Vec<f64> = cells
            .iter()
            .map(|c| {
                let target = Complex64::new(c.target_re, c.target_im);
                (Complex64::new(c.achieved_re, c.achieved_im) - target).norm() / target.norm()
            })
            .filter(|d| d.is_finite())
            .collect();
        let achieved_dev = deviations.iter().sum::<f64>() / deviations.len().max(1) as f64;
        let thesis_note = match w {
            x if (x - 12.0).abs() < 0.5 => "good, similar to the saturation model (Fig 6-14)".to_string(),
            x if (x - 25.0).abs() < 0.5 => "a hole larger than predicted (Fig 6-15)".to_string(),
            x if (x - 37.7).abs() < 0.5 => format!("about {} N·m where theory gives 4; larger hole (Fig 6-16)", thesis.peak_torque_at_37_7_nm),
            x if (x - 44.0).abs() < 0.5 => "forces mainly at spring-like Re Z < 0; matches once efficiency is included (Figs 6-17, 6-18)".to_string(),
            _ => format!(
                "peak {} N·m at Re Z = {} N·m/rad (Fig 6-20)",
                thesis.peak_torque_at_62_8_nm, thesis.peak_impedance_at_62_8_nm_per_rad
            ),
        };
        comparisons.push(Comparison::new(
            format!("{} rad/s: largest tracked torque (N·m) at Z (N·m/rad); cells without force", w),
            format!(
                "{} at {} {:+}j; {} of {} cells",
                sig3(best),
                sig3(cells[imax].target_re),
                sig3(cells[imax].target_im),
                hole,
                n * n
            ),
            thesis_note,
            &thesis.section,
            format!(
                "median |sim − theory|/theory {} % (eq 4.4 and 4.11 with η and the current limit, capped at {} N·m); eq 4.4 at 4 N·m leaves {} cells under {} N·m; median loop gain |T_l/T_d| {}; achieved Z within {} % of the grid's on average",
                sig3(100.0 * median),
                rated,
                hole44,
                LADDER_MIN_NM,
                sig3(median_gain),
                sig3(100.0 * achieved_dev)
            ),
        ));
        let markers = vec![
            Marker {
                re: eq44.inertia_kg_m2 * w * w,
                im: 0.0,
                label: "Jω²".to_string(),
            },
            Marker {
                re: -eq44.stiffness_nm_per_rad,
                im: 0.0,
                label: "−k".to_string(),
            },
        ];
        let map = |title: String, values: Vec<f64>| HeatMap {
            title,
            re_range_nm_per_rad: (axis[0], axis[n - 1]),
            im_range_nm_per_rad: (axis[0], axis[n - 1]),
            columns: n,
            rows: n,
            values,
            value_label: "largest torque, N·m".to_string(),
            value_range: Some((0.0, rated)),
            log_scale: false,
            markers: markers.clone(),
        };
        let tag = format!("{w}").replace('.', "_");
        plots.push(RenderedPlot {
            file_name: format!("limits_{tag}_simulation.svg"),
            svg: render_heatmap(&map(
                format!("Simulated largest torque within 10 %, {w} rad/s (6.7)"),
                sim.clone(),
            ))?,
        });
        plots.push(RenderedPlot {
            file_name: format!("limits_{tag}_theory.svg"),
            svg: render_heatmap(&map(
                format!("Saturation theory (eq 4.4/4.11, η, current limit), {w} rad/s"),
                theory_ours.clone(),
            ))?,
        });
        plots.push(RenderedPlot {
            file_name: format!("limits_{tag}_eq4_4.svg"),
            svg: render_heatmap(&map(
                format!("Eq 4.4 with T_max = {rated} N·m (the thesis's theory), {w} rad/s"),
                theory44.clone(),
            ))?,
        });
        per_freq.push(json!({
            "frequency_rad_s": w,
            "axis_nm_per_rad": axis,
            "cells": cells,
            "theory_eq4_4_nm": theory44,
            "theory_actuator_nm": theory_ours,
            "median_relative_difference": median,
            "cells_without_force": hole,
            "mean_achieved_impedance_deviation": achieved_dev,
            "median_loop_gain": median_gain,
        }));
    }
    let data = json!({
        "grid": n,
        "tolerance": thesis.error_tolerance,
        "ladder_nm": [LADDER_MIN_NM, rated, LADDER_RUNGS],
        "frequencies": per_freq,
    });
    let low = &data["frequencies"][0]["median_relative_difference"];
    let findings = vec![format!(
        "At 12 rad/s the simulated map and the saturation theory differ by a median {} % per \
         cell. The simulated actuator's motor reaches {} N·m through the gearbox \
         (N·K_t·I_max·η), so where the current limit binds it does better than the thesis's \
         eq 4.4 with 4 N·m; the maps cap everything at the {} N·m rating as the thesis's do.",
        sig3(100.0 * low.as_f64().unwrap_or(f64::NAN)),
        sig3(ours.max_motor_torque_nm),
        rated
    )];
    let heading = Heading {
        experiment: Experiment::Limits,
        title: "Performance limits over the impedance plane".to_string(),
        section: thesis.section.clone(),
        method: format!(
            "At each of {:?} rad/s, a {n} × {n} grid of impedances Z (cell centres over ±max(2k, \
         1.5Jω²)). Desired torque A·sin(ωt) with the loop closed while the position motor \
         moves the shaft to present Z; the largest A of a {LADDER_RUNGS}-rung geometric ladder \
         from {rated} down to {LADDER_MIN_NM} N·m whose output stays within {} % of a \
         sinusoid of amplitude A (amplitude error and distortion, not the loop's phase lag: \
         see the module docs of `rig::experiments::limits`). Value: the output torque \
         amplitude of that run.",
            LIMIT_FREQUENCIES_RAD_S,
            100.0 * thesis.error_tolerance
        ),
    };
    Ok(heading.output(comparisons, findings, data, plots))
}
