//! The six-DOF arm on 1e4 N·m/rad springs (216× the thesis spring), motors off, falling under
//! gravity at 1 ms, stays bounded for 2 s, and every velocity prediction of the coupling
//! converges. The light links' spring modes have `ω·dt` of about 4 (wrist pitch) to 15 (wrist
//! roll) there, so a step's backlash-band crossings defeat a short Newton iteration: with the
//! old budget of six iterations, 135 of the first 237 predictions stopped with relative
//! residuals up to 1 and the arm diverged at 0.237 s (docs/coupling.md, "The stiff arm's
//! divergence"). This test fails on either.
//!
//! The energy audit (as in `coupling_joint_limit_energy`: the links' kinetic and potential
//! energy plus the joints' stored energy, less what the actuators put in) is checked until the
//! first joint limit acts in the prediction (at 0.30 s, the elbow), where nothing in the world
//! dissipates or pushes by position: its rise may be at most 1e-3 of the arm's peak kinetic
//! energy in that window. Measured 1.6e-4 J against 0.36 J (4.4e-4; 4.5e-4 with rapier's `f32`
//! build, so round-off never set it: `f64`'s is 3e-16 J of the audit's energy). What remains is
//! not the coupling's (its drift with a constant mass matrix is 1.9e-7 of the energy it moves,
//! docs/coupling.md) but rapier's step of a configuration-dependent mass matrix and
//! velocity-product forces over a step in which the wrist turns by up to 0.05 rad, which has no
//! closed-form size, so the bound is the measurement with a margin of about two, far below what
//! a non-converging prediction makes (a divergence).
//! After the limits act the audit is not bounded here: rapier's limit pushes a penetrating link
//! back by position, work no velocity accounts for (measured 0.6 % of an impact's kinetic energy
//! in `coupling_joint_limit_energy`, 13 % with rapier's `f32` build).

mod arm_energy;

use arm_energy::arm_energy;
use arm_sim::scenario::parse_scenario;
use arm_sim::sim::{Runner, Variant};

#[test]
fn the_stiff_spring_arm_stays_bounded_in_free_motion_at_1_ms() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("models/cog_arm.urdf");
    let text = format!(
        r#"
name = "stiff_arm_free"
description = "the six-DOF arm on 1e4 N·m/rad springs, motors off, falling under gravity"
[world]
gravity_m_s2 = [0.0, 0.0, -9.81]
dt_s = 0.001
substeps = 1
duration_s = 2.0
seed = 1
[arm]
urdf = "{}"
initial_pose_rad = {{ shoulder_pitch = 0.4 }}
gravity_compensation = false
actuator_override = {{ spring = {{ stiffness_positive_nm_per_rad = 1e4, stiffness_negative_nm_per_rad = 1e4 }} }}
[[timeline]]
at_s = 0.0
joint = "*"
action = {{ kind = "off" }}
"#,
        urdf.display()
    );
    let scenario = parse_scenario(&root.join("stiff_arm_free.toml"), &text).expect("scenario");
    let mut runner = Runner::new(&scenario, Variant::Sea, None).expect("world");
    let (mut e0, mut low, mut rise, mut peak_ke, mut first_limit) =
        (None, f64::INFINITY, 0.0f64, 0.0f64, None);
    let (mut early_low, mut early_rise, mut early_ke) = (f64::INFINITY, 0.0f64, 0.0f64);
    while let Some(frame) = runner.advance().expect("step") {
        let t = frame.time_s;
        let w = frame.world;
        let (ke, pe) = arm_energy(w);
        let (mut stored, mut input) = (0.0, 0.0);
        for j in &w.joints {
            let sea = w.drive.attachment(j.id).expect("attached").joint();
            let e = sea.energy();
            stored += sea.stored_energy_j();
            input += e.motor_work_j - e.gearbox_loss_j - e.friction_loss_j - e.spring_loss_j;
        }
        let total = ke + pe + stored - input;
        let excess = total - *e0.get_or_insert(total);
        assert!(excess.is_finite(), "non-finite energy at {t} s");
        low = low.min(excess);
        rise = rise.max(excess - low);
        peak_ke = peak_ke.max(ke);
        if first_limit.is_none() && w.drive.prediction_stopped() > 0 {
            first_limit = Some(t);
        }
        if first_limit.is_none() {
            early_low = early_low.min(excess);
            early_rise = early_rise.max(excess - early_low);
            early_ke = early_ke.max(ke);
        }
    }
    let drive = &runner.world().drive;
    println!(
        "peak KE {peak_ke:.4e} J, largest rise {rise:.4e} J, before the first limit ({first_limit:?} s) {early_rise:.4e} J of peak KE {early_ke:.4e} J, \
         unconverged {}, stopped {}",
        drive.prediction_unconverged(),
        drive.prediction_stopped()
    );
    assert_eq!(runner.diverged_at_s(), None, "the run diverged");
    assert_eq!(
        drive.prediction_unconverged(),
        0,
        "some velocity predictions did not converge"
    );
    assert!(
        first_limit.is_some(),
        "no joint limit acted: the audited window is the whole run"
    );
    assert!(
        early_rise <= 1e-3 * early_ke,
        "before the first limit the arm gained {early_rise:.3e} J (bound 1e-3 of {early_ke:.3e} J)"
    );
}
