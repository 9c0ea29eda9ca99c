//! A joint ready to embed: `Send + Sync`, seeded per instance, saved and restored losslessly.
//!
//! Properties (all exact, bit for bit: the joint is deterministic, so anything less means a
//! field is missing from the flat state or a seed leaks between joints):
//! - a joint restored from another's flat state, or cloned from it, continues with the same
//!   torques and the same state as the original, over explicit and coupled steps, command
//!   changes and controller ticks, with sensor noise on;
//! - the same seed gives the same torques; another seed different ones (the preset's noise
//!   reaches the torque through the controller); `new` uses the parameters' seed;
//! - a bad flat state is refused with an error naming the problem, and leaves the joint as it
//!   was.

use sea_joint::coupling::{self, DofInput, StepSpec};
use sea_joint::{williamson1995, Command, JointReset, SeaJoint, StateError};

fn assert_send_sync<T: Send + Sync>() {}

#[test]
fn joint_is_send_and_sync() {
    assert_send_sync::<SeaJoint>();
}

/// A varied drive: explicit and coupled steps of three lengths, a command change.
fn drive(j: &mut SeaJoint, from: usize, steps: usize) -> Vec<u64> {
    let mut torques = Vec::new();
    for k in from..from + steps {
        let t = k as f64 * 7e-4;
        if k % 97 == 0 {
            let cmd = if (k / 97) % 2 == 0 {
                Command::Torque { torque_nm: 0.8 }
            } else {
                Command::Position {
                    target_rad: 0.1,
                    velocity_rad_s: 0.0,
                    feedforward_nm: 0.0,
                }
            };
            j.set_command(cmd).expect("finite");
        }
        let dt = [1e-3, 4e-4, 7e-4][k % 3];
        let (q, qd) = (0.05 * (9.0 * t).sin(), 0.45 * (9.0 * t).cos());
        let tau = if k % 2 == 0 {
            j.step(dt, q, qd).expect("step")
        } else {
            let dof = DofInput {
                angle_rad: q,
                velocity_rad_s: qd,
                other_dv_rad_s: -0.4 * dt,
            };
            let spec = StepSpec {
                dt_s: dt,
                substeps: 2,
            };
            coupling::step_one(j, spec, dof, 20.0)
                .expect("coupled")
                .torque_nm
        };
        torques.push(tau.to_bits());
    }
    torques
}

fn state(j: &SeaJoint) -> Vec<f64> {
    let mut s = vec![0.0; SeaJoint::STATE_LEN];
    j.write_state(&mut s).expect("length");
    s
}

fn bits(s: &[f64]) -> Vec<u64> {
    s.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn restored_and_cloned_joints_replay_bit_for_bit() {
    let mut a = SeaJoint::with_seed(williamson1995(), 7).expect("preset");
    a.reset_holding(0.02, 0.3).expect("finite");
    drive(&mut a, 0, 1500);
    let saved = state(&a);
    let mut clone = a.clone();
    let mut b = SeaJoint::new(williamson1995()).expect("preset");
    b.read_state(&saved).expect("same params");
    assert_eq!(
        bits(&state(&b)),
        bits(&saved),
        "read then write changes the state"
    );
    let ta = drive(&mut a, 1500, 1500);
    let tb = drive(&mut b, 1500, 1500);
    let tc = drive(&mut clone, 1500, 1500);
    assert_eq!(ta, tb, "restored joint diverged");
    assert_eq!(ta, tc, "cloned joint diverged");
    assert_eq!(bits(&state(&a)), bits(&state(&b)));
    assert_eq!(b.seed(), 7, "the seed travels with the state");
    assert_eq!(a.energy(), b.energy());
    assert_eq!(a.events(), b.events());
    assert_eq!(a.stats(), b.stats());
    assert_eq!(a.telemetry(), b.telemetry());
    assert_eq!(a.ticks(), b.ticks());
}

#[test]
fn seeds_are_per_joint() {
    let p = williamson1995();
    assert!(p.sensors.enabled && p.sensors.torque.noise_v_rms > 0.0);
    let run = |j: &mut SeaJoint| drive(j, 0, 800);
    let mut by_params = SeaJoint::new(p.clone()).expect("preset");
    let mut same = SeaJoint::with_seed(p.clone(), p.sensors.seed).expect("preset");
    assert_eq!(run(&mut by_params), run(&mut same));
    let mut s1 = SeaJoint::with_seed(p.clone(), 1).expect("preset");
    let mut s1b = SeaJoint::with_seed(p.clone(), 1).expect("preset");
    let mut s2 = SeaJoint::with_seed(p.clone(), 2).expect("preset");
    let (t1, t1b, t2) = (run(&mut s1), run(&mut s1b), run(&mut s2));
    assert_eq!(t1, t1b);
    assert_ne!(t1, t2, "another seed gave the same torques");
    // A reset re-seeds: with the joint's own seed the run repeats, with a new one it follows
    // that seed.
    s1.reset_to(&JointReset::default(), None).expect("finite");
    assert_eq!(run(&mut s1), t1);
    s1.reset_to(&JointReset::default(), Some(2))
        .expect("finite");
    assert_eq!(s1.seed(), 2);
    assert_eq!(run(&mut s1), t2);
}

#[test]
fn reset_holding_preloads_the_spring() {
    let p = williamson1995();
    let mut j = SeaJoint::new(p.clone()).expect("preset");
    for torque in [0.7, -1.1, 0.0] {
        j.reset_holding(0.3, torque).expect("finite");
        assert!((j.load_torque_nm() - torque).abs() < 1e-12 * (1.0 + torque.abs()));
        assert_eq!(j.motor_velocity_rad_s(), 0.0);
        assert_eq!(j.time_s(), 0.0);
    }
    assert!(j.reset_holding(0.0, f64::NAN).is_err());
}

#[test]
fn bad_states_are_refused_and_leave_the_joint_alone() {
    let p = williamson1995();
    let mut j = SeaJoint::new(p.clone()).expect("preset");
    drive(&mut j, 0, 300);
    let good = state(&j);
    let before = bits(&good);
    let refused = |j: &mut SeaJoint, s: &[f64]| {
        let e = j.read_state(s).expect_err("bad state accepted");
        assert_eq!(bits(&state(j)), before, "a refused state changed the joint");
        e
    };
    assert!(matches!(
        refused(&mut j, &good[1..]),
        StateError::Length {
            got: 140,
            expected: 141
        }
    ));
    let mut s = good.clone();
    s[0] = 1.0;
    assert!(matches!(
        refused(&mut j, &s),
        StateError::Header { index: 0, .. }
    ));
    let mut other = p.clone();
    other.spring.stiffness_positive_nm_per_rad *= 2.0;
    let foreign = state(&SeaJoint::new(other).expect("valid"));
    let e = refused(&mut j, &foreign);
    assert!(matches!(e, StateError::OtherParams { .. }), "{e}");
    assert!(e.to_string().contains("other actuator parameters"));
    // Every value but the header and digest made non-finite is refused, naming its field.
    for i in 4..SeaJoint::STATE_LEN {
        let mut s = good.clone();
        s[i] = f64::NAN;
        if j.read_state(&s).is_ok() {
            // Only the learnt slope may be NaN (not known yet): the joint must still step.
            let mut k = j.clone();
            k.step(1e-3, 0.0, 0.0).expect("step");
            j.read_state(&good).expect("good");
            continue;
        }
        let e = refused(&mut j, &s);
        assert!(
            matches!(e, StateError::Value { index, .. } if index == i),
            "{i}: {e}"
        );
    }
    // A clock far ahead of its tick counter would make the next step run every tick between.
    let mut far = SeaJoint::new(p).expect("preset");
    let mut s = state(&far);
    let time_index = (0..SeaJoint::STATE_LEN)
        .find(|&i| {
            let mut t = s.clone();
            t[i] = 1e9;
            matches!(
                far.read_state(&t),
                Err(StateError::Value { field: "time", .. })
            )
        })
        .expect("the clock is checked");
    s[time_index] = 1e9;
    assert!(far.read_state(&s).is_err());
    // A clock so late that a sub-step rounds to nothing, with a tick counter and velocity
    // clock that agree with it: the step would not move. Refused by its range.
    let mut late = state(&far);
    late[time_index] = 5e12;
    let ticks = (5e12 / far.params().controller.period_s()) as u64;
    late[time_index + 1] = (ticks >> 32) as f64;
    late[time_index + 2] = (ticks & 0xffff_ffff) as f64;
    let e = far
        .read_state(&late)
        .expect_err("a clock at 5e12 s was accepted");
    assert!(e.to_string().contains("[0, 1e9]"), "{e}");
}

#[test]
fn an_all_zero_noise_generator_is_refused() {
    let j = SeaJoint::new(williamson1995()).expect("preset");
    let good = state(&j);
    let mut zeroed = None;
    for start in 4..SeaJoint::STATE_LEN - 8 {
        let mut s = good.clone();
        s[start..start + 8].fill(0.0);
        let mut k = j.clone();
        if let Err(StateError::Value { field, .. }) = k.read_state(&s) {
            if field == "noise generator word" {
                zeroed = Some(start);
                break;
            }
        }
    }
    assert!(zeroed.is_some(), "an all-zero generator was accepted");
}

#[test]
fn a_reset_joint_replays_a_fresh_one() {
    // Everything a reset clears must be what a new joint starts with: the drive's output, the
    // mechanics' cached rotation, the desired current (the last two were kept before).
    let mut used = SeaJoint::with_seed(williamson1995(), 3).expect("preset");
    drive(&mut used, 0, 700);
    let to = JointReset {
        load_angle_rad: 0.1,
        ..JointReset::default()
    };
    used.reset_to(&to, None).expect("finite");
    used.set_command(Command::Off).expect("finite");
    let mut fresh = SeaJoint::with_seed(williamson1995(), 3).expect("preset");
    fresh.reset_to(&to, None).expect("finite");
    assert_eq!(bits(&state(&used)), bits(&state(&fresh)));
    assert_eq!(drive(&mut used, 0, 700), drive(&mut fresh, 0, 700));
}
