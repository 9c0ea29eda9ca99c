//! Helpers shared by the CLI-process tests: run the built `arm-sim` binary, write actuator TOML
//! files derived from the thesis preset and scenarios derived from a shipped one, and check a
//! failure is a clean bad-input exit.

#![allow(dead_code)] // Each test file uses only some of these.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `arm-sim` with `args`.
pub fn arm_sim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_arm-sim"))
        .args(args)
        .output()
        .expect("the arm-sim binary runs")
}

/// stdout as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts `o` is a bad-input failure: exit code 2, an `error:` message on stderr containing
/// every one of `needles`, no panic, and nothing on stdout (no half-printed report).
pub fn assert_bad_input(o: &Output, needles: &[&str]) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "exit code; stderr:\n{err}");
    assert!(!err.contains("panicked"), "panicked:\n{err}");
    assert!(
        err.starts_with("error: "),
        "stderr should start with `error: `:\n{err}"
    );
    for n in needles {
        assert!(err.contains(n), "stderr should mention `{n}`:\n{err}");
    }
    assert!(
        o.stdout.is_empty(),
        "stdout should be empty:\n{}",
        stdout(o)
    );
}

/// The thesis preset as a TOML table, to edit.
pub fn preset_table() -> toml::Table {
    toml::from_str(&sea_joint::williamson1995().to_toml_string()).expect("the preset's TOML parses")
}

/// Sets `table[path...] = value` for a dotted path like `motor.rotor_inertia_kg_m2`.
pub fn set(table: &mut toml::Table, dotted: &str, value: toml::Value) {
    let mut parts: Vec<&str> = dotted.split('.').collect();
    let last = parts.pop().expect("a non-empty path");
    let mut t = table;
    for p in parts {
        t = t
            .get_mut(p)
            .and_then(toml::Value::as_table_mut)
            .unwrap_or_else(|| panic!("no table `{p}` in the preset"));
    }
    t.insert(last.to_string(), value);
}

/// Writes `text` to `name` in `dir` and returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write the test file");
    p
}

/// Writes the preset with `dotted` set to `value` into `dir/name`.
pub fn preset_with(dir: &Path, name: &str, dotted: &str, value: toml::Value) -> PathBuf {
    let mut t = preset_table();
    set(&mut t, dotted, value);
    write(dir, name, &toml::to_string(&t).expect("serialise TOML"))
}

/// The text of the shipped scenario `scenarios/NAME.toml` with its URDF path made absolute, so a
/// copy runs from any folder.
pub fn shipped_scenario(name: &str) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("models/cog_arm.urdf");
    std::fs::read_to_string(root.join(format!("scenarios/{name}.toml")))
        .expect("a shipped scenario")
        .replace(
            "\"../models/cog_arm.urdf\"",
            &format!("{:?}", urdf.display().to_string()),
        )
}

// Seeded mutations of input files, for the mutation tests (reader_mutations, cli_mutants).

/// splitmix64, as the sweeps use: the same mutants everywhere.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

pub const EXTREMES: [&str; 16] = [
    "1e308",
    "-1e308",
    "nan",
    "inf",
    "-inf",
    "0",
    "-0.0",
    "1e-300",
    "1e19",
    "1e30",
    "-1e25",
    "9223372036854775807",
    "18446744073709551616",
    "1e-12",
    "\"x\"",
    "[]",
];

/// Byte ranges of the numbers in `text` (a digit run with its sign, point and exponent).
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit()
            && (i == 0 || !b[i - 1].is_ascii_alphanumeric() && b[i - 1] != b'_')
        {
            let start = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            let mut j = i;
            while j < b.len()
                && (b[j].is_ascii_digit() || matches!(b[j], b'.' | b'e' | b'E' | b'-' | b'+'))
            {
                j += 1;
            }
            out.push((start, j));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

pub fn mutate(text: &str, rng: &mut Rng) -> String {
    let nums = numbers(text);
    if rng.below(2) == 0 && !nums.is_empty() {
        // A field mutation: one number (XML attributes hold several; either way one value).
        let (a, b) = nums[rng.below(nums.len())];
        let v = EXTREMES[rng.below(EXTREMES.len())];
        let v = if text.trim_start().starts_with('<') {
            v.trim_matches('"')
        } else {
            v
        };
        return format!("{}{v}{}", &text[..a], &text[b..]);
    }
    let mut bytes = text.as_bytes().to_vec();
    for _ in 0..1 + rng.below(4) {
        let at = rng.below(bytes.len());
        match rng.below(4) {
            0 => bytes[at] ^= 1 << rng.below(7),
            1 => bytes.insert(at, b"[]{}=\"<>/.,#\n0-9eE "[rng.below(19)]),
            2 => {
                bytes.remove(at);
            }
            _ => {
                let end = (at + 1 + rng.below(64)).min(bytes.len());
                let piece = bytes[at..end].to_vec();
                bytes.splice(at..at, piece);
            }
        }
        if bytes.is_empty() {
            break;
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}
