//! A sweep file's text through the reader (TOML, the format, the row count and its bound, the
//! parameter paths against the base scenario) and, when it is valid, its first rows and last row
//! through the plan and the row check: no input may panic, hang or abort, and every refusal
//! must be an input error.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::PathBuf;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // Beside the shipped sweeps, so `scenario = "strike_link_body.toml"` resolves.
    let path = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/sweeps/fuzz.toml"
    ));
    let sweep = match arm_sim::sweep::parse_sweep(&path, text, 100_000) {
        Ok(s) => s,
        Err(e) => {
            assert!(arm_sim::input_error::is_input_error(&e), "{e}");
            return;
        }
    };
    let last = sweep.rows.saturating_sub(1);
    for id in (0..sweep.rows.min(3)).chain([last]) {
        let row = arm_sim::sweep::row(&sweep, id);
        if let Err(e) = arm_sim::sweep::plan::row_scenario(&sweep, &row) {
            assert!(arm_sim::input_error::is_input_error(&e), "{e}");
        }
    }
    let _ = arm_sim::sweep::plan::plan_hash(&sweep);
});
