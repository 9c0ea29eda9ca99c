use arm_sim::model::ArmModel;
use arm_sim::rig::experiments::*;
use arm_sim::rig::*;
use sea_joint::Command;
use std::path::Path;
fn main() {
    let model = ArmModel::load(Path::new("models/sea_rig.urdf")).unwrap();
    let p0 = model.joints[0].actuator.clone();
    let mut p = linear_assumptions(&p0);
    p.controller.kff = 0.0;
    let m = sea_joint::analysis::LinearModel::from_params(&p);
    for dt in [5e-4, 1e-4] {
        for &w in &[3.0, 10.7, 30.0] {
            let mut t = sweep_test(
                Fixture::Driven,
                w,
                Excitation::Motion {
                    amplitude_rad: 0.02,
                    command: Command::Torque { torque_nm: 0.0 },
                },
            );
            t.dt_s = dt;
            let res = run_sine(&model, &p, &t).unwrap();
            println!(
                "dt {dt} w {w}: Z sim {:.3} model {:.3}",
                res.impedance(),
                m.impedance_closed_loop(w)
            );
        }
    }
    // unpowered: compare
    let mut q = p.clone();
    q.controller.enabled = false;
    let mq = sea_joint::analysis::LinearModel::from_params(&q);
    for &w in &[3.0, 10.7, 30.0] {
        let res = run_sine(
            &model,
            &q,
            &sweep_test(
                Fixture::Driven,
                w,
                Excitation::Motion {
                    amplitude_rad: 0.02,
                    command: Command::Off,
                },
            ),
        )
        .unwrap();
        println!(
            "off w {w}: Z sim {:.3} model {:.3}",
            res.impedance(),
            mq.impedance_open_loop(w)
        );
    }
}
