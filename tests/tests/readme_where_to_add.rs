//! The README's "Where to add X" table stays true: every file it names exists, every symbol it
//! names (`MATERIALS`, `MetricTable::standard`, ...) is defined in the file of its row, and every
//! test it names as the check exists. The tests themselves do the adding (see each row).
//!
//! Tolerance: none — a missing file or name is a stale table.

use std::path::Path;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

/// The table's rows: its cells, backticks kept.
fn rows() -> Vec<Vec<String>> {
    let readme = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    let section = readme
        .split("## Where to add X")
        .nth(1)
        .expect("a `Where to add X` section")
        .split("\n## ")
        .next()
        .expect("its text")
        .to_string();
    section
        .lines()
        .filter(|l| l.starts_with("| ") && !l.starts_with("| to add") && !l.starts_with("|---"))
        .map(|l| {
            l.trim_matches('|')
                .split(" | ")
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect()
}

/// The `code` spans of a cell.
fn spans(cell: &str) -> Vec<&str> {
    cell.split('`').skip(1).step_by(2).collect()
}

#[test]
fn every_file_symbol_and_test_the_table_names_exists() {
    let rows = rows();
    assert!(rows.len() >= 8, "the table has its rows: {rows:?}");
    for row in &rows {
        assert_eq!(row.len(), 4, "four columns: {row:?}");
        // Paths named in full (a `NAME` or `*` stands for what is to be added).
        for f in row.iter().flat_map(|c| spans(c)).filter(|s| {
            (s.starts_with("crates/") || s.starts_with("scenarios/"))
                && !s.contains("NAME")
                && !s.contains('*')
        }) {
            assert!(root().join(f).exists(), "`{f}` in {row:?} does not exist");
        }
        // The symbols of the "edit" column are defined in its file.
        let edit = &row[1];
        let Some(file) = spans(edit)
            .into_iter()
            .find(|s| s.starts_with("crates/") && s.ends_with(".rs") && !s.contains("NAME"))
        else {
            continue;
        };
        let source = std::fs::read_to_string(root().join(file)).expect("the file");
        for symbol in spans(edit)
            .into_iter()
            .filter(|s| s.chars().next().is_some_and(char::is_uppercase) && !s.contains(' '))
        {
            let last = symbol.rsplit("::").next().expect("a name");
            assert!(
                source.contains(last),
                "`{symbol}` is not in `{file}` (row {row:?})"
            );
        }
    }
}

#[test]
fn the_checks_the_table_names_exist() {
    let tests = [
        "crates/arm-sim/tests/material_registry.rs",
        "crates/arm-sim/tests/summary_metric_table.rs",
        "crates/arm-sim/tests/run_observers.rs",
    ];
    let readme = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    for t in tests {
        assert!(readme.contains(t), "the table names `{t}`");
        assert!(root().join(t).exists(), "`{t}` exists");
    }
    let cli = std::fs::read_to_string(root().join("crates/arm-sim/src/cli/mod.rs")).expect("cli");
    assert!(cli.contains("fn library_enums_are_the_command_line_values"));
    let preset =
        std::fs::read_to_string(root().join("crates/sea-joint/src/preset.rs")).expect("preset");
    assert!(preset.contains("mod registry_tests"));
}
