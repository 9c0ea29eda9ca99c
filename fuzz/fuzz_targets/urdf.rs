//! A URDF's text through the reader with cog_arm's actuator table (the nesting bound, XML, URDF,
//! the tree, every mass, inertia, size, origin, axis and limit): no input may panic, hang,
//! overflow the stack or abort, and every refusal must be an input error.
#![no_main]

use arm_sim::model::ArmModel;
use libfuzzer_sys::fuzz_target;
use std::path::Path;

const TABLE: &str = include_str!("../../models/cog_arm.actuators.toml");

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let urdf = Path::new("fuzz.urdf");
    let table = Path::new("fuzz.actuators.toml");
    if let Err(e) = ArmModel::from_texts(urdf, text, table, TABLE) {
        assert!(arm_sim::input_error::is_input_error(&e), "{e}");
    }
});
