//! The virtual test rig of thesis section 5.8 and the chapter 6 experiments run on it.
//!
//! - [`world`]: `models/sea_rig.urdf` in rapier, its one joint driven by a SEA through
//!   [`sea_joint::rapier::SeaDrive`], the output clamped, free, moved by a position motor or
//!   pressed against a plate.
//! - [`sine`], [`fourier`], [`sweep`]: sinusoidal tests, their single-frequency Fourier analysis
//!   and parallel sweeps.
//! - [`fit`]: second-order fits to the sweeps (eq 6.1, 6.3).
//! - [`thesis`]: the thesis's chapter 6 results as data.

pub mod experiments;
pub mod fit;
pub mod fourier;
pub mod report;
pub mod sine;
pub mod sweep;
pub mod thesis;
pub mod world;

pub use fit::{fit_second_order, Numerator, SecondOrderFit};
pub use sine::{run_sine, Excitation, SineResult, SineTest};
pub use world::{Fixture, RigError, RigSample, RigWorld};
