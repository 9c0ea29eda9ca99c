//! SIGINT or SIGTERM stops `arm-sim run` at the next step: the MCAP log is closed and renamed
//! into place with `status = interrupted` in its `run` metadata, and reads back with the `mcap`
//! crate's ordinary readers (summary, messages); the JSON summary and the plots of what was
//! measured so far are written (`interrupted_at_s` in the JSON); the exit code is 1. A second
//! signal ends the process at once (exit 1, nothing more written).

mod common;
use common::stderr;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// The aluminium strike at a 0.2 ms step: 15,000 steps, seconds of running.
fn long_scenario(dir: &Path) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("models/cog_arm.urdf");
    let text = std::fs::read_to_string(root.join("scenarios/strike_aluminium.toml"))
        .expect("scenario")
        .replace("dt_s = 0.001", "dt_s = 0.0002")
        .replace(
            "\"../models/cog_arm.urdf\"",
            &format!("{:?}", urdf.display().to_string()),
        );
    let path = dir.join("s.toml");
    std::fs::write(&path, text).expect("write");
    path
}

/// Starts `arm-sim run` into `out` and waits until it is writing its log.
fn start(scenario: &Path, out: &Path) -> Child {
    let mut child = Command::new(env!("CARGO_BIN_EXE_arm-sim"))
        .args([
            "run",
            scenario.to_str().expect("utf8"),
            "--out",
            out.to_str().expect("utf8"),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    let partial = out.join(format!("strike_aluminium_sea.mcap.{}.partial", child.id()));
    let started = Instant::now();
    while !partial.exists() {
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "no log started"
        );
        assert!(child.try_wait().expect("poll").is_none(), "ended early");
        std::thread::sleep(Duration::from_millis(10));
    }
    // A few hundred steps into the run.
    std::thread::sleep(Duration::from_millis(300));
    child
}

fn signal(child: &Child, name: &str) {
    let ok = Command::new("kill")
        .args([&format!("-{name}"), &child.id().to_string()])
        .status()
        .expect("kill runs")
        .success();
    assert!(ok, "kill -{name}");
}

/// Whether `signal` (its number) is still pending for process `pid`.
fn pending(pid: u32, signal: u32) -> bool {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    status
        .lines()
        .filter(|l| l.starts_with("SigPnd:") || l.starts_with("ShdPnd:"))
        .any(|l| {
            let mask = u64::from_str_radix(l.split_whitespace().nth(1).unwrap_or("0"), 16);
            mask.is_ok_and(|m| m & (1 << (signal - 1)) != 0)
        })
}

fn run_meta(bytes: &[u8]) -> std::collections::BTreeMap<String, String> {
    for record in mcap::read::LinearReader::new(bytes).expect("reader") {
        if let Ok(mcap::records::Record::Metadata(m)) = record {
            if m.name == "run" {
                return m.metadata;
            }
        }
    }
    Default::default()
}

#[test]
fn sigint_and_sigterm_close_the_log_as_interrupted_and_write_the_results_so_far() {
    for sig in ["INT", "TERM"] {
        let dir = tempfile::tempdir().expect("tempdir");
        let scenario = long_scenario(dir.path());
        let out = dir.path().join("out");
        let child = start(&scenario, &out);
        signal(&child, sig);
        let o = child.wait_with_output().expect("ends");
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "SIG{sig}: {err}");
        assert!(err.contains("interrupted by a signal"), "{err}");
        assert!(!err.contains("panicked"), "{err}");

        let log = out.join("strike_aluminium_sea.mcap");
        let bytes = std::fs::read(&log).expect("the log is in place");
        let summary = mcap::Summary::read(&bytes)
            .expect("summary reads")
            .expect("the log has its summary");
        assert_eq!(summary.channels.len(), 5);
        let mut joints = 0u64;
        for m in mcap::MessageStream::new(&bytes).expect("stream") {
            if m.expect("each message reads").channel.topic == "/joints" {
                joints += 1;
            }
        }
        let meta = run_meta(&bytes);
        assert_eq!(
            meta.get("status").map(String::as_str),
            Some("interrupted"),
            "{meta:?}"
        );
        assert_eq!(meta.get("messages.joints"), Some(&joints.to_string()));
        assert!(joints > 0 && joints < 15_000, "{joints} steps logged");

        let json: serde_json::Value = serde_json::from_slice(
            &std::fs::read(out.join("strike_aluminium.json")).expect("the JSON is written"),
        )
        .expect("JSON");
        let at = json["sea"]["interrupted_at_s"]
            .as_f64()
            .expect("interrupted_at_s");
        assert!(at > 0.0 && at < 3.0, "{at}");
        assert_eq!(json["sea"]["steps"].as_u64(), Some(joints));
        assert!(out.join("strike_aluminium_sea.svg").exists());
        let left: Vec<_> = std::fs::read_dir(&out)
            .expect("list")
            .map(|e| e.expect("entry").file_name())
            .filter(|n| n.to_string_lossy().contains(".partial"))
            .collect();
        assert!(left.is_empty(), "{left:?}");
    }
}

#[test]
fn a_second_signal_exits_at_once() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scenario = long_scenario(dir.path());
    let out = dir.path().join("out");
    let child = start(&scenario, &out);
    signal(&child, "INT");
    // Once the first is delivered (its handler has set the flag), the second.
    let started = Instant::now();
    while pending(child.id(), 2) {
        assert!(
            started.elapsed() < Duration::from_secs(10),
            "never delivered"
        );
        std::thread::sleep(Duration::from_millis(1));
    }
    signal(&child, "INT");
    let o = child.wait_with_output().expect("ends");
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(!stderr(&o).contains("panicked"));
    // The clean stop (log, plots, JSON) did not get to the JSON.
    assert!(!out.join("strike_aluminium.json").exists());
}

#[test]
fn an_interrupted_sweep_keeps_its_finished_rows_and_resumes() {
    let dir = tempfile::tempdir().expect("tempdir");
    let base =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps/strike_link_body.toml");
    let sweep = dir.path().join("s.toml");
    std::fs::write(
        &sweep,
        format!(
            "name = \"small\"\nscenario = {:?}\n[grid]\n\
             \"timeline[0].action.speed_rad_s\" = [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5]\n",
            base.display().to_string()
        ),
    )
    .expect("write");
    let out = dir.path().join("out");
    let args = [
        "sweep",
        sweep.to_str().expect("utf8"),
        "--out",
        out.to_str().expect("utf8"),
        "--jobs",
        "1",
    ];
    let child = Command::new(env!("CARGO_BIN_EXE_arm-sim"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    let partial = out.join("results.csv.partial");
    let started = Instant::now();
    while std::fs::read_to_string(&partial)
        .map(|t| t.lines().count())
        .unwrap_or(0)
        < 2
    {
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "no row finished"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    signal(&child, "INT");
    let o = child.wait_with_output().expect("ends");
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("interrupted by a signal"), "{err}");
    assert!(
        !out.join("results.csv").exists(),
        "an interrupted sweep has no whole table"
    );
    let kept = arm_sim::sweep::read_table(&partial).expect("the partial table reads");
    assert!(
        !kept.rows.is_empty() && kept.rows.len() < 8,
        "{} rows",
        kept.rows.len()
    );
    let again = common::arm_sim(&args);
    assert_eq!(again.status.code(), Some(0), "{}", stderr(&again));
    let table = arm_sim::sweep::read_table(&out.join("results.csv")).expect("whole table");
    assert_eq!(table.rows.len(), 8);
}
