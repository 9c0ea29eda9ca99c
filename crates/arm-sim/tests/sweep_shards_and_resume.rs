//! A sweep's table does not depend on how it was run: shards merged equal the unsharded run row
//! for row, and a sweep killed half-way (its `TABLE.partial` holding some rows and a torn last
//! line, no `TABLE` yet) and resumed ends with the same table, having run only the missing
//! rows, and without the partial file.

use arm_sim::sweep::{load_sweep, merge, read_table, run_sweep, Table};
use indicatif::ProgressBar;
use std::io::Write;
use std::path::{Path, PathBuf};

fn sweep_file(dir: &Path) -> PathBuf {
    // A small sweep of the shipped strike scenario: 3 speeds × 2 regions, SEA only.
    let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let text = format!(
        "name = \"small\"\nscenario = \"{}\"\nvariants = [\"sea\"]\n\n[grid]\n\
         \"timeline[0].action.speed_rad_s\" = [1.0, 2.0, 3.0]\n\
         \"surfaces[0].material\" = [\"body:chest\", \"body:hand_fingers\"]\n",
        scenarios.join("sweeps/strike_link_body.toml").display()
    );
    let path = dir.join("small.toml");
    std::fs::write(&path, text).expect("write sweep file");
    path
}

fn run(sweep: &Path, table: &Path, i: usize, n: usize) -> Table {
    let s = load_sweep(sweep).expect("loads");
    run_sweep(&s, table, i, n, &ProgressBar::hidden())
        .expect("runs")
        .table
}

#[test]
fn shards_merge_to_the_unsharded_table_and_resume_continues_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let sweep = sweep_file(dir.path());
    let whole = run(&sweep, &dir.path().join("whole.csv"), 0, 1);
    assert_eq!(whole.rows.len(), 6);

    let a = dir.path().join("a.csv");
    let b = dir.path().join("b.csv");
    let ta = run(&sweep, &a, 0, 2);
    let tb = run(&sweep, &b, 1, 2);
    assert_eq!(ta.rows.len() + tb.rows.len(), 6);
    let merged = merge(&[(a, ta), (b, tb)]).expect("merges");
    assert_eq!(
        merged, whole,
        "shards merged must equal the unsharded table"
    );

    // Killed half-way: two rows written to the unfinished table, a third cut off mid-line.
    let resumed_table = dir.path().join("resumed.csv");
    let partial = arm_sim::sweep::run::partial_path(&resumed_table);
    let text = std::fs::read_to_string(dir.path().join("whole.csv")).expect("read");
    let lines: Vec<&str> = text.lines().collect();
    let mut f = std::fs::File::create(&partial).expect("create");
    writeln!(f, "{}\n{}\n{}", lines[0], lines[1], lines[2]).expect("write");
    write!(f, "{}", &lines[3][..lines[3].len() / 2]).expect("write");
    drop(f);
    let before = read_table(&partial).expect("a torn last line is dropped");
    assert_eq!(before.rows.len(), 2);
    let s = load_sweep(&sweep).expect("loads");
    assert!(
        !resumed_table.exists(),
        "an unfinished sweep has no finished table"
    );
    let resumed = run_sweep(&s, &resumed_table, 0, 1, &ProgressBar::hidden()).expect("resumes");
    assert_eq!(resumed.skipped, 2);
    assert_eq!(resumed.ran, 4);
    assert_eq!(
        resumed.table, whole,
        "resumed table must equal the uninterrupted one"
    );
    assert_eq!(
        std::fs::read_to_string(&resumed_table).expect("read"),
        text,
        "the file itself ends identical"
    );
    assert!(
        !partial.exists(),
        "the partial file is gone once the table is whole"
    );
}

#[test]
fn a_second_sweep_on_the_same_table_is_refused_while_the_first_holds_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let sweep = sweep_file(dir.path());
    let table = dir.path().join("results.csv");
    // Another process (here: a lock held as `arm-sim sweep` holds it) writes this table.
    let held = arm_sim::output::OutputLock::acquire(&table).expect("lock");
    let s = load_sweep(&sweep).expect("loads");
    let e = run_sweep(&s, &table, 0, 1, &ProgressBar::hidden()).expect_err("refused");
    assert!(
        e.to_string().contains("another arm-sim process is writing"),
        "{e}"
    );
    assert!(!arm_sim::input_error::is_input_error(&e));
    assert!(!arm_sim::sweep::run::partial_path(&table).exists());
    drop(held);
}
