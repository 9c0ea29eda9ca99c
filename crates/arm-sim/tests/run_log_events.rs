//! `/events` carries every limit monitor of `sea_joint::JointEvents` (it used to log four of
//! the five, leaving out `gearbox_continuous`, and wrote "peak ratio 0.000" for both
//! saturations), each with its peak ratio, a physical one for the saturations too (their peak
//! was once a flag's sentinel, 2.0, so for a while they logged their episode number instead).
//!
//! The full aluminium strike takes the shoulder's gearbox to 2.6 N·m (README), over its
//! 1.8 N·m continuous and 2.4 N·m intermittent ratings, so both gearbox monitors must log an
//! episode, and its joints' controllers ask for more than their current limits on the way
//! (current saturation). Every event of a monitor reports the peak ratio it had when its
//! episode began: above 1, since it was over its limit then.

mod common;

use common::{arm_sim, stderr};
use std::path::Path;

#[test]
fn every_monitor_reaches_the_log_with_a_real_detail() {
    let dir = tempfile::tempdir().expect("tempdir");
    let scenario =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/strike_aluminium.toml");
    let log = dir.path().join("strike.mcap");
    let o = arm_sim(&[
        "run",
        scenario.to_str().expect("utf8"),
        "--mcap",
        log.to_str().expect("utf8"),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let bytes = std::fs::read(&log).expect("log");
    let mut events = Vec::new();
    for m in mcap::MessageStream::new(&bytes).expect("stream") {
        let m = m.expect("message");
        if m.channel.topic == "/events" {
            let v: serde_json::Value = serde_json::from_slice(&m.data).expect("json");
            events.push(v);
        }
    }
    let of_kind = |kind: &str| {
        events
            .iter()
            .filter(|e| e["kind"] == kind)
            .collect::<Vec<_>>()
    };
    for kind in [
        "gearbox_continuous",
        "gearbox_overload",
        "current_saturation",
    ] {
        assert!(!of_kind(kind).is_empty(), "no {kind} event in {events:?}");
    }
    for e in events.iter().filter(|e| e["kind"] != "diverged") {
        let detail = e["detail"].as_str().expect("detail");
        let ratio: f64 = detail
            .strip_prefix("peak ratio ")
            .and_then(|r| r.parse().ok())
            .unwrap_or_else(|| panic!("{e}: detail {detail:?}"));
        assert!(ratio > 1.0, "{e}");
    }
}
