//! The MCAP writer of a run: channels, timestamps from the step count, finish-or-mark-aborted.
//! Sans-IO in the `mcap` crate's way: [`RunLog`] writes to any `Write + Seek` (a `Vec` in a
//! `Cursor` for tests and embedding); [`RunLog::create`] puts it in a
//! [`PartialFile`](crate::output::PartialFile) that [`RunLog::close`] renames into place.

use super::messages::*;
use crate::output::{PartialFile, WriteError};
use serde::Serialize;
use std::collections::BTreeMap;
use std::io::{Seek, Write};
use std::path::{Path, PathBuf};

/// The topics every run log has, in channel order.
pub const TOPICS: [&str; 5] = ["/joints", "/commands", "/contacts", "/events", "/tf"];

/// Why a log could not be written.
#[derive(Debug, thiserror::Error)]
pub enum LogError {
    /// The file could not be created, written or renamed.
    #[error("cannot write log `{path}`: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The MCAP writer failed.
    #[error("cannot write log `{path}`: {message}")]
    Mcap {
        /// The file.
        path: PathBuf,
        /// The writer's message.
        message: String,
    },
}

/// How a run ended, recorded in the log's `run` metadata.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RunStatus {
    /// The run reached its end.
    Complete,
    /// The run stopped on an error.
    Aborted(String),
    /// The run was stopped by a signal (SIGINT, SIGTERM) before its end; the text says where.
    Interrupted(String),
}

impl From<WriteError> for LogError {
    fn from(e: WriteError) -> Self {
        LogError::Io {
            path: e.path,
            source: e.source,
        }
    }
}

/// An open run log, writing to `W`.
pub struct RunLog<W: Write + Seek = PartialFile> {
    writer: mcap::Writer<W>,
    channels: [u16; 5],
    sequence: u32,
    dt_ns: u64,
    /// The file's name, or what stands for it in messages.
    final_path: PathBuf,
    counts: [u64; 5],
    meta: BTreeMap<String, String>,
}

impl<W: Write + Seek> std::fmt::Debug for RunLog<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RunLog")
            .field("path", &self.final_path)
            .field("counts", &self.counts)
            .finish()
    }
}

/// Which channel a message goes to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Topic {
    /// `/joints`.
    Joints = 0,
    /// `/commands`.
    Commands = 1,
    /// `/contacts`.
    Contacts = 2,
    /// `/events`.
    Events = 3,
    /// `/tf`.
    Tf = 4,
}

impl RunLog<PartialFile> {
    /// Opens `path.PID.partial` for a run with physics step `dt_s`; `meta` goes into the `run`
    /// metadata record with the final status.
    pub fn create(
        path: &Path,
        dt_s: f64,
        meta: BTreeMap<String, String>,
    ) -> Result<Self, LogError> {
        let file = PartialFile::create(path)?;
        Self::new(file, path, dt_s, meta)
    }

    /// [`RunLog::finish`], then renames the file to its final name, which it returns.
    pub fn close(self, status: RunStatus) -> Result<PathBuf, LogError> {
        Ok(self.finish(status)?.commit()?)
    }
}

impl<W: Write + Seek> RunLog<W> {
    /// Starts a log in `out` for a run with physics step `dt_s`; `name` stands for the output in
    /// error messages; `meta` goes into the `run` metadata record with the final status.
    pub fn new(
        out: W,
        name: &Path,
        dt_s: f64,
        meta: BTreeMap<String, String>,
    ) -> Result<Self, LogError> {
        let mcap_err = |e: mcap::McapError| LogError::Mcap {
            path: name.to_path_buf(),
            message: e.to_string(),
        };
        let mut writer = mcap::WriteOptions::new()
            .profile("")
            .library(concat!("arm-sim ", env!("CARGO_PKG_VERSION")))
            .create(out)
            .map_err(mcap_err)?;
        let schemas = [
            ("arm_sim.JointStates", joint_states_schema()),
            ("arm_sim.JointCommands", joint_commands_schema()),
            ("arm_sim.Contacts", contacts_schema()),
            ("arm_sim.Event", event_schema()),
            ("foxglove.FrameTransforms", frame_transforms_schema()),
        ];
        let mut channels = [0u16; 5];
        for (i, (name, schema)) in schemas.iter().enumerate() {
            let sid = writer
                .add_schema(name, "jsonschema", schema.as_bytes())
                .map_err(mcap_err)?;
            channels[i] = writer
                .add_channel(sid, TOPICS[i], "json", &BTreeMap::new())
                .map_err(mcap_err)?;
        }
        Ok(Self {
            writer,
            channels,
            sequence: 0,
            dt_ns: (dt_s * 1e9).round() as u64,
            final_path: name.to_path_buf(),
            counts: [0; 5],
            meta,
        })
    }

    /// Log time of a step, ns.
    pub fn step_time_ns(&self, step: u64) -> u64 {
        step * self.dt_ns
    }

    /// Writes `message` on `topic` stamped with `step`.
    pub fn write<T: Serialize>(
        &mut self,
        topic: Topic,
        step: u64,
        message: &T,
    ) -> Result<(), LogError> {
        let data = serde_json::to_vec(message).map_err(|e| LogError::Mcap {
            path: self.final_path.clone(),
            message: e.to_string(),
        })?;
        let t = self.step_time_ns(step);
        let header = mcap::records::MessageHeader {
            channel_id: self.channels[topic as usize],
            sequence: self.sequence,
            log_time: t,
            publish_time: t,
        };
        self.sequence = self.sequence.wrapping_add(1);
        self.writer
            .write_to_known_channel(&header, &data)
            .map_err(|e| LogError::Mcap {
                path: self.final_path.clone(),
                message: e.to_string(),
            })?;
        self.counts[topic as usize] += 1;
        Ok(())
    }

    /// Messages written per topic, in [`TOPICS`] order.
    pub fn counts(&self) -> [u64; 5] {
        self.counts
    }

    /// Writes the `run` metadata with `status`, ends the MCAP file and returns its writer.
    pub fn finish(mut self, status: RunStatus) -> Result<W, LogError> {
        let path = self.final_path.clone();
        let mcap_err = |e: mcap::McapError| LogError::Mcap {
            path: path.clone(),
            message: e.to_string(),
        };
        let mut meta = std::mem::take(&mut self.meta);
        match &status {
            RunStatus::Complete => {
                meta.insert("status".into(), "complete".into());
            }
            RunStatus::Aborted(why) => {
                meta.insert("status".into(), "aborted".into());
                meta.insert("error".into(), why.clone());
            }
            RunStatus::Interrupted(why) => {
                meta.insert("status".into(), "interrupted".into());
                meta.insert("reason".into(), why.clone());
            }
        }
        for (topic, n) in TOPICS.iter().zip(self.counts) {
            meta.insert(
                format!("messages{}", topic.replace('/', ".")),
                n.to_string(),
            );
        }
        self.writer
            .write_metadata(&mcap::records::Metadata {
                name: "run".into(),
                metadata: meta,
            })
            .map_err(mcap_err)?;
        self.writer.finish().map_err(mcap_err)?;
        Ok(self.writer.into_inner())
    }
}
