//! A scenario file's text through the reader (TOML, the schema, every range check) and, when it
//! is valid, through building its world and three steps: no input may panic, hang or abort, and
//! every refusal must be an input error (exit 2).
#![no_main]

use arm_sim::sim::{Runner, Variant};
use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // In the shipped scenarios' folder, so `../models/cog_arm.urdf` resolves.
    let path = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/fuzz.toml"
    ));
    let scenario = match arm_sim::scenario::parse_scenario(&path, text) {
        Ok(s) => s,
        Err(e) => {
            assert!(arm_sim::input_error::is_input_error(&e), "{e}");
            return;
        }
    };
    // A long scenario is still only stepped three times.
    match Runner::new(&scenario, Variant::Sea, None) {
        Ok(mut runner) => {
            for _ in 0..3 {
                if !matches!(runner.advance(), Ok(Some(_))) {
                    break;
                }
            }
        }
        Err(e) => assert!(arm_sim::input_error::is_input_error(&e), "{e}"),
    }
});
