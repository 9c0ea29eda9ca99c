//! Run logs in MCAP, viewable in Foxglove.
//!
//! One JSON-encoded channel per kind of data, each with its JSON schema declared; link poses on
//! `/tf` as `foxglove.FrameTransforms`, with frame names equal to the URDF's link names so the
//! URDF layer of Foxglove's 3D panel moves with them. Timestamps come from the step count
//! (`step · dt`), never from the wall clock, so the same scenario gives the same log.
//!
//! A log is written to `NAME.PID.partial` and renamed when it is finished; a run that ends on an
//! error still finishes its log (so it is readable) and records `status = aborted` with the error
//! in the log's `run` metadata.

mod messages;
mod writer;

pub use messages::*;
pub use writer::{LogError, RunLog, RunStatus, Topic, TOPICS};
