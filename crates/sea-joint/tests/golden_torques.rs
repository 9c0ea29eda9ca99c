//! The golden torque sequences every binding is checked against, bit for bit.
//!
//! `tests/data/golden_torques.json` holds, for two seeds of the preset, the torques (as the
//! hexadecimal bits of the `f64`) of a fixed protocol of explicit and coupled steps. This test
//! checks that the Rust joint reproduces them exactly; the Python tests
//! (`crates/sea-joint-py/tests`) and the C program (`crates/sea-joint-capi/tests/c`) run the
//! same protocol through their bindings and compare with the same file, so the four agree bit
//! for bit or a test fails. The protocol uses only `+ − ×` (no libm call) so that every
//! language computes the same inputs.
//!
//! Protocol, step `k` = 0..400, `x = (k mod 200)·0.01 − 1`, `q = 0.05·x`, `q̇ = 0.45·(1 − x²)`,
//! command `Torque { 0.8 }` from the start: `explicit` is `step(1e-3, q, q̇)`; `coupled` (a fresh
//! joint) is `coupling::step_one` with `dt` 1e-3, 2 sub-steps, `other_dv = −0.4e-3` rad/s and
//! inverse inertia 20 /(kg·m²).
//!
//! A change to the joint's physics changes the file: regenerate it with
//! `SEA_BLESS=1 cargo test -p sea-joint --test golden_torques` and say why in the commit.

use sea_joint::coupling::{self, DofInput, StepSpec};
use sea_joint::{williamson1995, Command, SeaJoint};
use std::collections::BTreeMap;

const SEEDS: [u64; 2] = [5, 6];
const STEPS: usize = 400;

fn inputs(k: usize) -> (f64, f64) {
    let x = (k % 200) as f64 * 0.01 - 1.0;
    (0.05 * x, 0.45 * (1.0 - x * x))
}

fn protocol(seed: u64, coupled: bool) -> Vec<String> {
    let mut j = SeaJoint::with_seed(williamson1995(), seed).expect("preset");
    j.set_command(Command::Torque { torque_nm: 0.8 })
        .expect("finite");
    (0..STEPS)
        .map(|k| {
            let (q, qd) = inputs(k);
            let tau = if coupled {
                let dof = DofInput {
                    angle_rad: q,
                    velocity_rad_s: qd,
                    other_dv_rad_s: -0.4e-3,
                };
                let spec = StepSpec {
                    dt_s: 1e-3,
                    substeps: 2,
                };
                coupling::step_one(&mut j, spec, dof, 20.0)
                    .expect("coupled")
                    .torque_nm
            } else {
                j.step(1e-3, q, qd).expect("step")
            };
            format!("{:016x}", tau.to_bits())
        })
        .collect()
}

fn generate() -> serde_json::Value {
    let mut seeds = BTreeMap::new();
    for seed in SEEDS {
        seeds.insert(
            seed.to_string(),
            serde_json::json!({
                "explicit": protocol(seed, false),
                "coupled": protocol(seed, true),
            }),
        );
    }
    serde_json::json!({
        "preset": "williamson1995",
        "steps": STEPS,
        "seeds": seeds,
    })
}

#[test]
fn rust_reproduces_the_golden_torques() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/golden_torques.json");
    let fresh = generate();
    if std::env::var_os("SEA_BLESS").is_some() {
        let text = serde_json::to_string_pretty(&fresh).expect("json") + "\n";
        std::fs::write(&path, text).expect("write golden file");
    }
    let text = std::fs::read_to_string(&path).expect("golden file (SEA_BLESS=1 writes it)");
    let golden: serde_json::Value = serde_json::from_str(&text).expect("json");
    assert_eq!(golden, fresh, "the joint's torques changed");
    // The two seeds must differ, or the file could not tell a seed that is ignored.
    assert_ne!(
        golden["seeds"]["5"]["explicit"], golden["seeds"]["6"]["explicit"],
        "two seeds gave the same torques"
    );
}
