//! A link on a 1e4 N·m/rad spring (55× the thesis spring) driven into its URDF joint limit by
//! its position loop at 1 ms stays on the limit and the arm makes no energy there: the
//! coupling's prediction knows the limit stops the link (`sea_joint::coupling::DofStop`, rapier's
//! limit on a DOF at or past it).
//!
//! The energy audit: `E = Σ links (½·m·v² + ½·ω·I·ω + m·g·z) + Σ joints (motor kinetic + spring)`
//! less what the actuators put in, `Σ (motor_work − gearbox, friction and spring losses)`. Its
//! change can only fall where the world dissipates (the limit's inelastic stop; the drive zeroes
//! rapier's joint damping) and rises only by numerical error.
//!
//! - While the link sits on its limit (0.5–2 s) it may rise by at most 1e-8 J (3e-7 of the
//!   link's kinetic energy at impact, 0.035 J): the `f64` round-off of the audit's 1.5 J of
//!   potential energy is 3e-16 J, and the coupling's own drift with a spring 200× the thesis's is
//!   1.9e-7 of the energy it moves (docs/coupling.md), 7e-9 J of the impact's. Measured
//!   2.9e-11 J. With rapier's `f32` build the round-off was 2e-7 J, the drift 4e-5 and the
//!   bound 1e-4 J. Without the stop the audit rose 0.07 J in that window (the prediction moved
//!   the stopped link, and the joint booked each step's difference as work on it).
//! - Over the whole run it may rise by at most a quarter of the impact's kinetic energy. That
//!   rise is rapier's, at the bounces just after the impact: its limit lets a link penetrate for
//!   one step and then pushes it back by position (its `erp` bias) against the SEA's torque, work
//!   `τ·δ` that no velocity accounts for; measured 2.1e-4 J (0.6 %) with rapier's `f64` build
//!   (4.6e-3 J, 13 %, at a 1.1e-4 rad bounce under 22 N·m with its `f32` build). The prediction
//!   does not model that push (docs/coupling.md, "Stops": limits).

mod arm_energy;

use arm_energy::arm_energy;
use arm_sim::scenario::parse_scenario;
use arm_sim::sim::{Runner, Variant};

#[test]
fn a_stiff_spring_link_on_its_joint_limit_gains_no_energy() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("models/strike_link.urdf");
    let text = format!(
        r#"
name = "link_limit"
description = "a 1e4 N·m/rad SEA link driven into its joint limit"
[world]
gravity_m_s2 = [0.0, 0.0, -9.81]
dt_s = 0.001
duration_s = 2.0
seed = 1
[arm]
urdf = "{}"
initial_pose_rad = {{ elbow = 2.9 }}
actuator_override = {{ spring = {{ stiffness_positive_nm_per_rad = 1e4, stiffness_negative_nm_per_rad = 1e4 }} }}
[[timeline]]
at_s = 0.0
joint = "elbow"
action = {{ kind = "move", target_rad = 3.5, speed_rad_s = 2.0 }}
"#,
        urdf.display()
    );
    let scenario = parse_scenario(&root.join("link_limit.toml"), &text).expect("scenario");
    let mut runner = Runner::new(&scenario, Variant::Sea, None).expect("world");
    let (mut e0, mut low, mut rise, mut peak_ke) = (None, f64::INFINITY, 0.0f64, 0.0f64);
    let (mut settled_low, mut settled_rise) = (f64::INFINITY, 0.0f64);
    while let Some(frame) = runner.advance().expect("step") {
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
        assert!(
            excess.is_finite(),
            "non-finite energy at {} s",
            frame.time_s
        );
        low = low.min(excess);
        rise = rise.max(excess - low);
        peak_ke = peak_ke.max(ke);
        if frame.time_s >= 0.5 {
            settled_low = settled_low.min(excess);
            settled_rise = settled_rise.max(excess - settled_low);
        }
    }
    assert_eq!(runner.diverged_at_s(), None, "the run diverged");
    let stopped = runner.world().drive.prediction_stopped();
    println!(
        "peak link KE {peak_ke:.4e} J, largest rise {rise:.4e} J, on the limit {settled_rise:.4e} J, \
         stopped steps {stopped}"
    );
    assert!(
        stopped > 1000,
        "the link sat on its limit for only {stopped} steps"
    );
    assert!(
        settled_rise <= 1e-8,
        "on its limit the arm gained {settled_rise:.3e} J (bound 1e-8 J)"
    );
    assert!(
        rise <= 0.25 * peak_ke,
        "the arm gained {rise:.3e} J over some interval (bound 25 % of {peak_ke:.3e} J)"
    );
}
