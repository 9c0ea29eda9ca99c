//! The metric table is the one place a metric is declared: every key it names is where the run's
//! JSON has it, and a metric added to the table at run time shows in the terminal table, the
//! JSON and the sweep CSV with no other edit. A peak the step does not resolve prints as
//! `unresolved` in the terminal table while the CSV and the JSON keep its number and flag; the
//! verdict shows in words in the terminal and by name in the CSV.
//!
//! Tolerance: none — the values are copied, not computed again.

use arm_sim::scenario::load_scenario;
use arm_sim::sim::{run, RunOptions, RunResult};
use arm_sim::summary::{Metric, MetricTable, Scope, Shown, Value};

fn short_run() -> RunResult {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/strike_rubber.toml"
    );
    let mut sc = load_scenario(path.as_ref()).expect("shipped scenario");
    sc.scenario.world.duration_s = 1.0;
    run(&sc, &RunOptions::default()).expect("run")
}

fn at<'a>(v: &'a serde_json::Value, key: &str) -> Option<&'a serde_json::Value> {
    key.split('.').try_fold(v, |v, k| v.get(k))
}

#[test]
fn every_standard_key_is_where_the_json_has_it() {
    let r = short_run();
    let table = MetricTable::standard();
    let own = serde_json::to_value(&r).expect("serialise");
    for m in table.metrics() {
        let Some(key) = m.key else { continue };
        let object = match m.scope {
            Scope::Run => Some(&own),
            Scope::Surface => own["contacts"].get(0),
            Scope::Joint => own["joints"].get(0),
        }
        .expect("the run has a surface and joints");
        // A body-region key is only there when the surface is one (the pad is not).
        if key.starts_with("injury.") {
            assert!(object["injury"].is_null(), "{key}");
            continue;
        }
        assert!(at(object, key).is_some(), "`{key}` is not in the JSON");
    }
    // The table adds nothing the result already says: the JSON is the result's own.
    assert_eq!(table.json(&r).expect("json"), own);
}

#[test]
fn a_new_metric_shows_everywhere_without_other_edits() {
    let r = short_run();
    let mut table = MetricTable::standard();
    table.push(Metric {
        key: Some("peak_spring_twist_mrad"),
        column: Some("peak_spring_twist_mrad"),
        label: "peak spring twist",
        unit: "mrad",
        digits: 2,
        scope: Scope::Joint,
        shown: Shown::Always,
        read: |r, i| {
            r.joints
                .get(i)
                .map(|j| Value::Number(j.peak_spring_twist_rad * 1e3))
        },
    });
    // The joint the strike twists most.
    let k = (0..r.joints.len())
        .max_by(|&a, &b| {
            r.joints[a]
                .peak_spring_twist_rad
                .total_cmp(&r.joints[b].peak_spring_twist_rad)
        })
        .expect("joints");
    let twist = r.joints[k].peak_spring_twist_rad * 1e3;
    assert!(twist > 0.0);

    let terminal = table.render(&[&r]);
    let row = format!("{}: peak spring twist (mrad)", r.joints[k].name);
    let line = terminal
        .lines()
        .find(|l| l.starts_with(&row))
        .unwrap_or_else(|| panic!("no row `{row}` in\n{terminal}"));
    assert!(line.ends_with(&format!("{twist:.2}")), "{line}");

    let json = table.json(&r).expect("json");
    assert_eq!(json["joints"][k]["peak_spring_twist_mrad"], twist);

    let columns: Vec<&str> = table.columns().collect();
    let cells = table.csv_cells(&r);
    let c = columns
        .iter()
        .position(|c| *c == "peak_spring_twist_mrad")
        .expect("a CSV column");
    let largest = r
        .joints
        .iter()
        .map(|j| j.peak_spring_twist_rad * 1e3)
        .fold(0.0f64, f64::max);
    assert_eq!(cells[c], format!("{largest}"));
    assert_eq!(cells.len(), columns.len());
}

#[test]
fn an_unresolved_peak_prints_as_unresolved_and_keeps_its_number() {
    let mut r = short_run();
    let surface = r.contacts[0].name.clone();
    let table = MetricTable::standard();
    let columns: Vec<&str> = table.columns().collect();
    let col = |name: &str| columns.iter().position(|c| *c == name).expect(name);
    for resolved in [true, false] {
        r.contacts[0].metrics.peak_resolved = resolved;
        let peak = r.contacts[0].metrics.peak_force_n;
        let terminal = table.render(&[&r]);
        let line = terminal
            .lines()
            .find(|l| l.contains(&format!("{surface} (")) && l.contains("peak force (N)"))
            .unwrap_or_else(|| panic!("no peak row in\n{terminal}"));
        if resolved {
            assert!(line.ends_with(&format!("{peak:.1}")), "{line}");
        } else {
            assert!(line.ends_with("unresolved"), "{line}");
        }
        let cells = table.csv_cells(&r);
        assert_eq!(cells[col("peak_force_n")], format!("{peak}"));
        assert_eq!(cells[col("peak_resolved")], resolved.to_string());
        let json = table.json(&r).expect("json");
        assert_eq!(json["contacts"][0]["peak_force_n"], peak);
        assert_eq!(json["contacts"][0]["peak_resolved"], resolved);
    }
    let verdict = r.contacts[0].metrics.verdict;
    assert_eq!(table.csv_cells(&r)[col("verdict")], verdict.key());
    let terminal = table.render(&[&r]);
    assert!(
        terminal
            .lines()
            .any(|l| l.contains("verdict") && l.ends_with(verdict.label())),
        "{terminal}"
    );
}
