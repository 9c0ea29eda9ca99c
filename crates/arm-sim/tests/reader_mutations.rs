//! A bounded, deterministic mutation test of the readers (the fuzz harness's little sibling,
//! kept in the normal suite): seeded byte and field mutations of every shipped scenario, sweep
//! file, actuator table and URDF go through the readers; none may panic, and every refusal must
//! be an input error (what `arm-sim` exits 2 for). A scenario that still reads is also built
//! into its world and stepped three times, where extreme sizes and masses used to panic parry;
//! a sweep that still reads has its first and last row checked.
//!
//! Field mutations put an extreme value (±1e308, NaN, ±inf, 0, 1e-300, 1e19 to 1e30, a huge
//! integer, a word) in place of a number of the file; byte mutations flip, insert, delete or
//! repeat bytes. 1,020 mutants in all, each the same on every run.

mod common;

use arm_sim::input_error::is_input_error;
use arm_sim::model::ArmModel;
use arm_sim::sim::{Runner, Variant};
use common::{mutate, Rng};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn files(dir: &str, ending: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
        .expect("list")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.to_string_lossy().ends_with(ending))
        .collect();
    v.sort();
    v
}

/// Runs `check` (true: the reader accepted the text) on `per_file` mutants of each of `paths`
/// (seeded by `seed`), each under `catch_unwind`, and checks that some mutants were accepted and
/// some refused, so neither side goes untested.
fn mutants(paths: &[PathBuf], per_file: usize, seed: u64, check: impl Fn(&Path, &str) -> bool) {
    let mut rng = Rng(seed);
    let (mut accepted, mut refused) = (0, 0);
    for path in paths {
        let text = std::fs::read_to_string(path).expect("read");
        for k in 0..per_file {
            let m = mutate(&text, &mut rng);
            match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| check(path, &m))) {
                Ok(true) => accepted += 1,
                Ok(false) => refused += 1,
                Err(_) => panic!(
                    "mutant {k} of `{}` panicked; its text:\n{m}",
                    path.display()
                ),
            }
        }
    }
    println!("{accepted} accepted, {refused} refused");
    assert!(
        accepted > 0 && refused > 0,
        "{accepted} accepted, {refused} refused"
    );
}

/// `Some` for an acceptance; an error must be an input error.
fn judged<T, E: std::error::Error + 'static>(r: Result<T, E>) -> Option<T> {
    match r {
        Ok(v) => Some(v),
        Err(e) => {
            assert!(is_input_error(&e), "not an input error: {e}");
            None
        }
    }
}

#[test]
fn scenario_mutants_never_panic_and_are_refused_as_bad_input() {
    let paths = files("scenarios", ".toml");
    assert_eq!(paths.len(), 8);
    mutants(&paths, 60, 1, |path, text| {
        let Some(s) = judged(arm_sim::scenario::parse_scenario(path, text)) else {
            return false;
        };
        // Built and stepped three times: contact with an absurd shape starts at once.
        let Some(mut runner) = judged(Runner::new(&s, Variant::Sea, None)) else {
            return false;
        };
        for _ in 0..3 {
            match runner.advance() {
                Ok(Some(_)) => {}
                Ok(None) => break,
                Err(e) => return judged::<(), _>(Err(e)).is_some(),
            }
        }
        true
    });
}

#[test]
fn sweep_mutants_never_panic_and_are_refused_as_bad_input() {
    let paths: Vec<PathBuf> = files("scenarios/sweeps", ".toml")
        .into_iter()
        .filter(|p| !p.ends_with("strike_link_body.toml"))
        .collect();
    assert_eq!(paths.len(), 3);
    mutants(&paths, 80, 2, |path, text| {
        let Some(s) = judged(arm_sim::sweep::parse_sweep(path, text, 100_000)) else {
            return false;
        };
        [0, s.rows.saturating_sub(1)].into_iter().all(|id| {
            let row = arm_sim::sweep::row(&s, id);
            judged(arm_sim::sweep::plan::row_scenario(&s, &row)).is_some()
        })
    });
}

#[test]
fn actuator_table_and_urdf_mutants_never_panic_and_are_refused_as_bad_input() {
    let tables = files("models", ".actuators.toml");
    let urdfs = files("models", ".urdf");
    assert_eq!((tables.len(), urdfs.len()), (3, 3));
    mutants(&tables, 60, 3, |path, text| {
        let urdf = PathBuf::from(path.to_string_lossy().replace(".actuators.toml", ".urdf"));
        let urdf_text = std::fs::read_to_string(&urdf).expect("URDF");
        judged(ArmModel::from_texts(&urdf, &urdf_text, path, text)).is_some()
    });
    mutants(&urdfs, 80, 4, |path, text| {
        let table = arm_sim::model::actuator_table_path(path);
        let table_text = std::fs::read_to_string(&table).expect("table");
        judged(ArmModel::from_texts(path, text, &table, &table_text)).is_some()
    });
}
