//! A sweep refuses tables that are not its own, on resume and on merge (exit 2): a shard of
//! another sweep with the same columns, a table written before the grid changed, a row id
//! outside the plan; a table with two different rows of one id is refused too. A sweep whose
//! rows failed exits non-zero after writing its table. And the shipped collision-safety table
//! (`docs/sweep/results.csv`) still carries, row for row, the values the plan gives each id, so
//! the lazily made rows are the rows that were run.

mod common;
use common::*;
use std::path::{Path, PathBuf};

fn sweep_file(dir: &Path, name: &str, speeds: &str, extra: &str) -> PathBuf {
    let scenario =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps/strike_link_body.toml");
    let text = format!(
        "name = \"small\"\nscenario = {:?}\nvariants = [\"sea\"]\n{extra}\n[grid]\n\
         \"timeline[0].action.speed_rad_s\" = [{speeds}]\n\"world.duration_s\" = [0.3]\n",
        scenario.display().to_string()
    );
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write sweep file");
    path
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf8")
}

#[test]
fn a_resume_after_the_grid_changed_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = sweep_file(dir.path(), "a.toml", "1.0, 2.0", "");
    let out = dir.path().join("out");
    let o = arm_sim(&["sweep", s(&file), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let table = std::fs::read_to_string(out.join("results.csv")).expect("table");
    // The same file, one speed changed: "2 already done" kept the old rows.
    sweep_file(dir.path(), "a.toml", "1.0, 3.0", "");
    let o = arm_sim(&["sweep", s(&file), "--out", s(&out)]);
    assert_bad_input(&o, &["results.csv", "does not belong", "plan hash"]);
    assert_eq!(
        std::fs::read_to_string(out.join("results.csv")).expect("table"),
        table,
        "the table was changed"
    );
}

#[test]
fn merge_refuses_foreign_shards_rows_outside_the_plan_and_conflicting_rows() {
    let dir = tempfile::tempdir().expect("temp dir");
    let a = sweep_file(dir.path(), "a.toml", "1.0, 2.0", "");
    let b = sweep_file(dir.path(), "b.toml", "1.0, 3.0", "");
    let out_a = dir.path().join("a");
    let o = arm_sim(&["sweep", s(&a), "--out", s(&out_a), "--shard", "1/2"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let shard = out_a.join("results.shard-1-of-2.csv");
    let merged = dir.path().join("merged");

    // A shard of sweep a, merged as b's: same columns, other values.
    let o = arm_sim(&["sweep-merge", s(&b), s(&shard), "--out", s(&merged)]);
    assert_bad_input(
        &o,
        &["results.shard-1-of-2.csv", "does not belong", "b.toml"],
    );

    // A row with an id the plan does not have.
    let text = std::fs::read_to_string(&shard).expect("read");
    let row1 = text.lines().nth(1).expect("row 1");
    let extra = dir.path().join("extra.csv");
    std::fs::write(&extra, format!("{text}{}\n", row1.replacen("1,", "7,", 1))).expect("write");
    let o = arm_sim(&["sweep-merge", s(&a), s(&extra), "--out", s(&merged)]);
    assert_bad_input(&o, &["extra.csv", "row 7 is outside the plan"]);

    // Two different rows with one id in one table.
    let twice = dir.path().join("twice.csv");
    let other = row1.replace(",ok,", ",error: made up,");
    assert_ne!(other, row1);
    std::fs::write(&twice, format!("{text}{other}\n")).expect("write");
    let o = arm_sim(&["sweep-merge", s(&a), s(&twice), "--out", s(&merged)]);
    assert_ne!(o.status.code(), Some(0));
    assert!(
        stderr(&o).contains("a second, different row with id 1"),
        "{}",
        stderr(&o)
    );
    assert!(!merged.join("results.csv").exists());

    // Its own shard merges (partial: one of two rows).
    let o = arm_sim(&["sweep-merge", s(&a), s(&shard), "--out", s(&merged)]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("PARTIAL"), "{}", stdout(&o));
}

#[test]
fn a_sweep_whose_rows_fail_exits_non_zero_after_writing_its_table() {
    let dir = tempfile::tempdir().expect("temp dir");
    // A joint the arm does not have: each row's world cannot be built, so each run fails.
    let file = sweep_file(dir.path(), "a.toml", "1.0", "");
    let text = std::fs::read_to_string(&file).expect("read").replace(
        "[grid]\n",
        "[grid]\n\"timeline[0].joint\" = [\"no_such_joint\"]\n",
    );
    std::fs::write(&file, text).expect("write");
    let out = dir.path().join("out");
    let o = arm_sim(&["sweep", s(&file), "--out", s(&out)]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("1 of 1 rows failed"), "{err}");
    let table = std::fs::read_to_string(out.join("results.csv")).expect("the table is written");
    assert!(table.contains("error:"), "{table}");
}

#[test]
fn the_shipped_envelope_table_is_the_plan_row_for_row() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let sweep = arm_sim::sweep::load_sweep(&root.join("scenarios/sweeps/link_regions.toml"))
        .expect("loads");
    let path = root.join("docs/sweep/results.csv");
    let table = arm_sim::sweep::read_table(&path).expect("reads");
    assert_eq!(table.rows.len(), sweep.rows);
    arm_sim::sweep::table::check_table(&sweep, &path, &table).expect("every row is the plan's");
}

#[test]
fn rows_are_made_from_their_id_alone() {
    let dir = tempfile::tempdir().expect("temp dir");
    let values: Vec<String> = (0..1000).map(|i| format!("{}.0", 1 + i)).collect();
    let list = values.join(", ");
    let scenario =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps/strike_link_body.toml");
    let path = dir.path().join("big.toml");
    std::fs::write(
        &path,
        format!(
            "name = \"big\"\nscenario = {:?}\nvariants = [\"sea\", \"stiff\"]\n[grid]\n\
             \"timeline[0].action.speed_rad_s\" = [{list}]\n\
             \"timeline[0].action.target_rad\" = [{list}]\n\"timeline[0].at_s\" = [{list}]\n",
            scenario.display().to_string()
        ),
    )
    .expect("write");
    // Two billion rows, allowed explicitly: the last one is made without the others.
    let sweep = arm_sim::sweep::load_sweep_limited(&path, usize::MAX).expect("loads");
    assert_eq!(sweep.rows, 2_000_000_000);
    let last = arm_sim::sweep::row(&sweep, sweep.rows - 1);
    assert_eq!(last.variant, arm_sim::sim::Variant::Stiff);
    assert!(
        last.params
            .iter()
            .all(|(_, v)| v.as_float() == Some(1000.0)),
        "{last:?}"
    );
    let third = arm_sim::sweep::rows(&sweep).nth(3).expect("row 3");
    assert_eq!(third, arm_sim::sweep::row(&sweep, 3));
    assert_eq!(third.params[2].1.as_float(), Some(2.0), "{third:?}");
}
