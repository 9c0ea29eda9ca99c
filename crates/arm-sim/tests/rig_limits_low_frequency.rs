//! The performance-limit test (thesis 6.7) agrees with the saturation theory at low frequency,
//! where the thesis found they agree (Fig 6-14, 12 rad/s): on a 4 × 4 grid of impedances the
//! largest torque tracked within 10 % is within 10 % of eq 4.4 (with the gearbox efficiency and
//! the drive's current limit, and eq 4.11's voltage limit, capped at the 4 N·m rating).
//!
//! Tolerance: at 12 rad/s every cell of this grid (|Z| ≥ 32 N·m/rad) is at the rating in the
//! theory, and the search's first rung is the rating; a run passes only if its output stays
//! within 10 % of a sinusoid of the commanded amplitude, so a passing run's output amplitude is
//! within 10 % of 4 N·m by construction. A cell that fails the top rung lands at least one
//! 20 % rung lower and breaks the bound. (Near Z = 0 the theory and the simulation part:
//! backlash and friction distort the small torques of the huge motions there; that is outside
//! this grid.)

use arm_sim::model::ArmModel;
use arm_sim::rig::experiments::limits::{actuator_theory, grid_axis, max_tracked_torque};
use num_complex::Complex64;
use sea_joint::analysis::LimitKind;
use std::path::Path;

#[test]
fn twelve_rad_s_map_matches_the_saturation_theory() {
    let model =
        ArmModel::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/sea_rig.urdf"))
            .expect("the shipped rig model loads");
    let p = &model.joints[0].actuator;
    let theory = actuator_theory(p);
    let w = 12.0;
    let half = 2.0 * theory.stiffness_nm_per_rad;
    let axis = grid_axis(half, 4);
    for &im in &axis {
        for &re in &axis {
            let z = Complex64::new(re, im);
            let predicted = theory
                .capped_limit(LimitKind::CurrentSaturation, w, z)
                .min(theory.capped_limit(LimitKind::VoltageSaturation, w, z));
            let cell =
                max_tracked_torque(&model, p, w, z, 0.10, p.rated_output_torque_nm).expect("runs");
            let diff = (cell.max_torque_nm - predicted).abs() / predicted;
            assert!(
                diff <= 0.10,
                "Z = {z}: simulated {} N·m (command {}, error {}), theory {predicted} N·m",
                cell.max_torque_nm,
                cell.command_nm,
                cell.error
            );
        }
    }
}
