//! A run log written by `RunLog` reads back with the `mcap` crate: every channel with its schema,
//! every message on it, timestamps from the step count, and the `run` metadata with its status,
//! also when the run was aborted; and the same bytes whether it goes to a file (renamed from
//! `NAME.PID.partial` when closed) or to memory (`RunLog<Cursor<Vec<u8>>>`, sans-IO).
//!
//! Tolerance: none — the log is bytes; counts and stamps must match exactly.

use arm_sim::log::{Event, FrameTransforms, RunLog, RunStatus, Topic, TOPICS};
use std::collections::BTreeMap;

fn meta() -> BTreeMap<String, String> {
    BTreeMap::from([("scenario".to_string(), "test".to_string())])
}

fn write(path: &std::path::Path, status: RunStatus) -> [u64; 5] {
    let mut log = RunLog::create(path, 1e-3, meta()).expect("create");
    let counts = fill(&mut log);
    log.close(status).expect("close");
    counts
}

fn fill<W: std::io::Write + std::io::Seek>(log: &mut RunLog<W>) -> [u64; 5] {
    for step in 0..50u64 {
        log.write(
            Topic::Joints,
            step,
            &serde_json::json!({"time_s": step as f64 * 1e-3, "joints": []}),
        )
        .expect("w");
        log.write(Topic::Tf, step, &FrameTransforms { transforms: vec![] })
            .expect("w");
        if step % 10 == 0 {
            let ev = Event {
                time_s: 0.0,
                kind: "spring_yield".into(),
                source: "elbow".into(),
                detail: "1.2".into(),
            };
            log.write(Topic::Events, step, &ev).expect("w");
        }
    }
    log.counts()
}

#[test]
fn a_log_in_memory_has_the_bytes_of_a_log_on_disk() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("run.mcap");
    write(&path, RunStatus::Complete);
    let mut log = RunLog::new(
        std::io::Cursor::new(Vec::new()),
        std::path::Path::new("(memory)"),
        1e-3,
        meta(),
    )
    .expect("new");
    fill(&mut log);
    let memory = log
        .finish(RunStatus::Complete)
        .expect("finish")
        .into_inner();
    assert_eq!(memory, std::fs::read(&path).expect("read"));
}

#[test]
fn every_channel_and_message_reads_back() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("run.mcap");
    let counts = write(&path, RunStatus::Complete);
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .expect("list")
        .map(|e| e.expect("entry").file_name())
        .filter(|n| n.to_string_lossy().ends_with(".partial"))
        .collect();
    assert!(left.is_empty(), "partial files left: {left:?}");
    let bytes = std::fs::read(&path).expect("read");
    let mut per_topic: BTreeMap<String, u64> = BTreeMap::new();
    let mut last_time = BTreeMap::new();
    for m in mcap::MessageStream::new(&bytes).expect("stream") {
        let m = m.expect("message");
        let schema = m.channel.schema.as_ref().expect("schema declared");
        assert_eq!(schema.encoding, "jsonschema");
        assert_eq!(m.channel.message_encoding, "json");
        serde_json::from_slice::<serde_json::Value>(&m.data).expect("valid JSON");
        *per_topic.entry(m.channel.topic.clone()).or_default() += 1;
        last_time.insert(m.channel.topic.clone(), m.log_time);
    }
    for (i, topic) in TOPICS.iter().enumerate() {
        assert_eq!(
            per_topic.get(*topic).copied().unwrap_or(0),
            counts[i],
            "{topic}"
        );
    }
    assert_eq!(per_topic["/joints"], 50);
    assert_eq!(last_time["/joints"], 49 * 1_000_000);
    let summary = mcap::Summary::read(&bytes)
        .expect("summary")
        .expect("present");
    assert_eq!(summary.channels.len(), 5);
    let meta = read_run_meta(&bytes);
    assert_eq!(meta.get("status").map(String::as_str), Some("complete"));
    assert_eq!(meta.get("messages.joints").map(String::as_str), Some("50"));
}

#[test]
fn an_aborted_run_still_gives_a_readable_log_marked_aborted() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("aborted.mcap");
    write(&path, RunStatus::Aborted("NaN in joint elbow".into()));
    let bytes = std::fs::read(&path).expect("read");
    assert_eq!(
        mcap::MessageStream::new(&bytes).expect("stream").count(),
        105
    );
    let meta = read_run_meta(&bytes);
    assert_eq!(meta.get("status").map(String::as_str), Some("aborted"));
    assert!(meta.get("error").is_some_and(|e| e.contains("NaN")));
}

fn read_run_meta(bytes: &[u8]) -> BTreeMap<String, String> {
    for record in mcap::read::LinearReader::new(bytes).expect("reader") {
        if let Ok(mcap::records::Record::Metadata(m)) = record {
            if m.name == "run" {
                return m.metadata;
            }
        }
    }
    BTreeMap::new()
}
