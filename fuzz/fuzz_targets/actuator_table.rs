//! An actuator table's text through the reader with cog_arm's URDF (TOML, presets, overrides,
//! full parameter tables, every parameter range, the joints against the URDF): no input may
//! panic, hang or abort, and every refusal must be an input error.
#![no_main]

use arm_sim::model::ArmModel;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

const URDF: &str = include_str!("../../models/cog_arm.urdf");

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let urdf = Path::new("cog_arm.urdf");
    let table = Path::new("fuzz.actuators.toml");
    if let Err(e) = ArmModel::from_texts(urdf, URDF, table, text) {
        assert!(arm_sim::input_error::is_input_error(&e), "{e}");
    }
});
