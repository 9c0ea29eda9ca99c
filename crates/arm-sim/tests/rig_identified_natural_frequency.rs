//! The rig's open-loop force identification (thesis 6.2) recovers the natural frequency of the
//! actuator's own linear model: under the linear model's assumptions (lossless gear train, no
//! Coulomb friction, ideal current drive and sensors) the identified `ωn` is within 3 % of
//! `√(k/J)`.
//!
//! Tolerance: the 3 %. What remains between the rig and the model is the 1 kHz
//! controller's zero-order hold on the command (a 0.5 ms delay: phase only, no shift of `ωn`),
//! the coupling to rapier at the 0.5 ms rig step, and the fit over a sampled sweep; the full
//! 30-point sweep of `arm-sim rig identify-force` lands at 0.3 %. This test uses 14 points
//! around the resonance to keep its run time short.

use arm_sim::model::ArmModel;
use arm_sim::rig::experiments::{linear_assumptions, sweep_test};
use arm_sim::rig::sweep::log_spaced;
use arm_sim::rig::{fit_second_order, run_sine, Excitation, Fixture, Numerator};
use sea_joint::analysis::LinearModel;
use std::path::Path;

#[test]
fn identified_natural_frequency_is_within_3_percent_of_the_model() {
    let model =
        ArmModel::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/sea_rig.urdf"))
            .expect("the shipped rig model loads");
    let actuator = linear_assumptions(&model.joints[0].actuator);
    let lin = LinearModel::from_params(&actuator);
    let freqs = log_spaced(8.0, 150.0, 14);
    let g: Vec<_> = freqs
        .iter()
        .map(|&w| {
            let amplitude_nm = (1.0 / lin.force_tf_open_loop(w).norm()).min(1.0);
            let test = sweep_test(
                Fixture::Clamped,
                w,
                Excitation::MotorTorque {
                    amplitude_nm,
                    bias_nm: 0.0,
                },
            );
            run_sine(&model, &actuator, &test).expect("runs").transfer()
        })
        .collect();
    let fit = fit_second_order(Numerator::Constant, &freqs, &g).expect("fits");
    let wn = lin.natural_frequency_rad_s();
    let err = fit.natural_frequency_rad_s / wn - 1.0;
    assert!(
        err.abs() < 0.03,
        "identified ωn {} rad/s against √(k/J) = {wn} rad/s ({:+.2} %)",
        fit.natural_frequency_rad_s,
        100.0 * err
    );
}
