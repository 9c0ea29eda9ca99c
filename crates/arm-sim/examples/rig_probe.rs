use arm_sim::model::ArmModel;
use arm_sim::rig::*;
use sea_joint::Command;
use std::path::Path;
fn main() {
    let model = ArmModel::load(Path::new("models/sea_rig.urdf")).unwrap();
    let p0 = model.joints[0].actuator.clone();
    let mut ideal = p0.clone();
    ideal.gearbox.forward_efficiency = 1.0;
    ideal.gearbox.backdrive_efficiency = 1.0;
    ideal.gearbox.backlash_rad = 0.0;
    ideal.friction.coulomb_nm = 0.0;
    ideal.friction.stiction_nm = 0.0;
    let mut cur = ideal.clone();
    cur.motor.drive = sea_joint::params::DriveMode::IdealCurrent;
    cur.sensors.enabled = false;
    let mut noeff = p0.clone();
    noeff.gearbox.forward_efficiency = 1.0;
    noeff.gearbox.backdrive_efficiency = 1.0;
    let ws = sweep::log_spaced(5.0, 250.0, 25);
    for (name, p) in [
        ("preset", &p0),
        ("eta=1", &noeff),
        ("ideal", &ideal),
        ("ideal+current", &cur),
    ] {
        let lin = sea_joint::analysis::LinearModel::from_params(p);
        let mut g = vec![];
        let mut z = vec![];
        for &w in &ws {
            let a = (1.0 / lin.force_tf_open_loop(w).norm()).min(1.0);
            let test = SineTest {
                fixture: Fixture::Clamped,
                w_rad_s: w,
                excitation: Excitation::MotorTorque {
                    amplitude_nm: a,
                    bias_nm: 1.5,
                },
                settle_s: 1.5,
                settle_periods: 2.0,
                measure_periods: 4,
                dt_s: 5e-4,
            };
            g.push(run_sine(&model, p, &test).unwrap().transfer());
            let mut q = p.clone();
            q.controller.kff = 0.0;
            let lz = sea_joint::analysis::LinearModel::from_params(&q).impedance_open_loop(w);
            let az = (1.0 / lz.norm()).min(0.05);
            let test = SineTest {
                fixture: Fixture::Driven,
                w_rad_s: w,
                excitation: Excitation::Motion {
                    amplitude_rad: az,
                    command: Command::MotorTorque { torque_nm: 1.5 },
                },
                settle_s: 1.5,
                settle_periods: 2.0,
                measure_periods: 4,
                dt_s: 5e-4,
            };
            z.push(run_sine(&model, p, &test).unwrap().impedance());
        }
        if name == "preset" || name == "eta=1" {
            for (w, gg) in ws.iter().zip(&g) {
                let l = lin.force_tf_open_loop(*w);
                println!(
                    "  {name} w {:.1} |G| {:.3} arg {:.1}  lin {:.3} {:.1}",
                    w,
                    gg.norm(),
                    gg.arg().to_degrees(),
                    l.norm(),
                    l.arg().to_degrees()
                );
            }
        }
        let f = fit_second_order(Numerator::Constant, &ws, &g).unwrap();
        let fz = fit_second_order(Numerator::SecondOrder, &ws, &z).unwrap();
        println!("{name}: force wn {:.2} zeta {:.4} c {:.1} a0 {:.1} rms {:.3} | imp wn {:.2} zeta {:.4} c {:.1} rms {:.3} | sqrt(k/J) {:.2}", f.natural_frequency_rad_s, f.damping_ratio, f.c, f.a0, f.rms_relative_error, fz.natural_frequency_rad_s, fz.damping_ratio, fz.c, fz.rms_relative_error, lin.natural_frequency_rad_s());
    }
}
