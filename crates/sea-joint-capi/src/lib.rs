//! # sea-joint-capi
//!
//! The C ABI of the [`sea_core`] series elastic actuator model (the `sea-joint` crate). It builds
//! `libsea_joint_c.so` and `libsea_joint_c.a`; the header is `include/sea_joint.h`, generated from
//! this crate by cbindgen (see `build.rs`, and the test `header` that keeps the checked-in copy
//! equal to a fresh generation).
//!
//! Conventions, the same for every function:
//!
//! - Objects are opaque handles ([`SeaParams`], [`SeaJoint`], [`SeaCoupler`]) made by a
//!   `*_new`, `*_preset`, `*_from_toml` or `*_clone` function that writes the handle into an
//!   out-pointer, and released by the matching `*_free`, which accepts NULL.
//! - Every function that can fail returns a [`SeaStatus`]; [`SeaStatus::SEA_OK`] is 0. On an
//!   error, [`sea_last_error_message`] gives a sentence naming what was wrong, for this thread.
//!   Out-pointers are written only on success (handle out-pointers are set to NULL on failure).
//! - NULL pointers, bad lengths, non-finite numbers and unknown enum values are reported as
//!   errors, never undefined behaviour; a Rust panic is caught at the boundary and reported as
//!   [`SeaStatus::SEA_ERR_PANIC`].
//! - Units are SI: s, rad, rad/s, N·m, A, J. Angles and torques are at the joint (gearbox
//!   output).
//! - A handle may move between threads, but must not be used by two threads at once.
//! - Panics are caught only when the library is built with `panic = "unwind"` (cargo's
//!   default); with `panic = "abort"` a bug aborts the process instead.
//!
//! Modules, one job each:
//!
//! - [`error`]: the status codes, the thread-local last error message, the panic guard.
//! - [`ffi`]: checked conversions of raw pointers and C strings (crate-internal).
//! - [`params`]: [`SeaParams`] handles: presets, TOML in and out, the lossless variant.
//! - [`joint`]: [`SeaJoint`] handles: create, clone, reset, step.
//! - [`command`]: [`SeaCommand`] and the per-mode command setters.
//! - [`coupled`]: the energy-consistent coupled steps, one joint or n joints of one body.
//! - [`coupler`]: [`SeaCoupler`] handles: the n-joint step with its buffers kept, allocation-free
//!   per step.
//! - [`state`]: the flat lossless state vector (save and restore).
//! - [`telemetry`]: [`SeaTelemetry`], everything observable about a joint in one call.
#![warn(missing_docs)]
#![deny(unsafe_op_in_unsafe_fn)]

pub mod command;
pub mod coupled;
pub mod coupler;
pub mod error;
mod ffi;
pub mod joint;
pub mod params;
pub mod state;
pub mod telemetry;

pub use command::*;
pub use coupled::*;
pub use coupler::*;
pub use error::*;
pub use joint::*;
pub use params::*;
pub use state::*;
pub use telemetry::*;

/// The version of this library, e.g. `"0.1.0"`, as a NUL-terminated static string (never NULL,
/// never freed).
#[no_mangle]
pub extern "C" fn sea_version() -> *const std::ffi::c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}
