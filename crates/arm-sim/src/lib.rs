//! # arm-sim
//!
//! Simulation of compliant arms driven by series elastic actuators, and the library behind the
//! `arm-sim` command-line tool.
//!
//! - [`report`]: the `analyze` command's numbers for one actuator (natural frequency, closed-loop
//!   poles, passivity of the continuous and the sampled loop), and its plots.
//! - [`spring`]: the `spring` command's report of a sized spring (thesis section 5.3).
//! - [`plot`]: SVG Bode plots and impedance-plane heat maps.
//! - [`safety`]: the ISO/TS 15066 body model and injury measures (HIC).
//! - [`rig`]: the virtual test rig of thesis 5.8 and the chapter 6 experiments (`arm-sim rig`).
//! - [`summary`]: the metric table that the terminal table, the JSON and a sweep's CSV are made
//!   from.
//! - [`table`], [`output`]: readable tables, and files written whole or not at all.
//! - [`overrides`]: dotted-path overrides of TOML values (actuator overrides, sweep parameters).
//! - [`input_error`]: which errors are the caller's input being wrong (the CLI's exit code 2).
//! - [`interrupt`]: SIGINT/SIGTERM stop a run at the next step, its log closed as interrupted.
#![warn(missing_docs)]

pub mod contact;
pub mod convergence;
pub mod input_error;
pub mod interrupt;
pub mod log;
pub mod metrics;
pub mod model;
pub mod output;
pub mod overrides;
pub mod plot;
pub mod report;
pub mod rig;
pub mod safety;
pub mod scenario;
pub mod sim;
pub mod spring;
pub mod summary;
pub mod sweep;
pub mod table;
