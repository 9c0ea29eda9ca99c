//! `arm-sim rig contact --out DIR --json` writes the whole report: `report.md` with the
//! simulation-beside-thesis table and a link to every plot, `summary.json` equal to what it
//! printed, and every SVG the summary names, each a complete SVG document.

mod common;
use common::*;

#[test]
fn contact_experiment_writes_report_json_and_plots() {
    let d = tempfile::tempdir().expect("temp dir");
    let out = d.path().join("rig");
    let o = arm_sim(&[
        "rig",
        "contact",
        "--json",
        "--out",
        out.to_str().unwrap_or_default(),
    ]);
    assert_eq!(o.status.code(), Some(0), "stderr:\n{}", stderr(&o));
    let printed: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("stdout is JSON");
    let written: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("summary.json")).expect("summary.json written"),
    )
    .expect("summary.json is JSON");
    assert_eq!(printed, written);
    let experiments = written["experiments"].as_array().expect("experiments");
    assert_eq!(experiments.len(), 1);
    let e = &experiments[0];
    assert_eq!(e["experiment"], "contact");
    assert!(!e["comparisons"].as_array().expect("comparisons").is_empty());
    for surface in e["data"]["surfaces"].as_array().expect("surfaces") {
        assert_eq!(surface["hold_stable"], true, "{surface}");
    }
    let report = std::fs::read_to_string(out.join("report.md")).expect("report.md written");
    assert!(report.contains("| quantity | simulation | thesis | section | note |"));
    let plots = e["plot_files"].as_array().expect("plot files");
    assert!(!plots.is_empty());
    for p in plots {
        let name = p.as_str().expect("file name");
        assert!(report.contains(&format!("({name})")), "report links {name}");
        let svg = std::fs::read_to_string(out.join(name)).expect("plot written");
        assert!(svg.trim_end().ends_with("</svg>"), "{name} is a whole SVG");
    }
}
