//! What the runner shows after each step ([`Frame`]), and what watches it ([`Observer`]): the
//! metrics, the time series, the MCAP log, or a user's own.

use super::world::ArmWorld;
use super::SimError;
use sea_joint::Command;

/// The state after one step of [`Runner::advance`](super::Runner::advance).
#[derive(Clone, Copy)]
pub struct Frame<'a> {
    /// Steps taken so far (this one included).
    pub step: u64,
    /// Simulated time at the end of the step, s.
    pub time_s: f64,
    /// The world, as the step left it.
    pub world: &'a ArmWorld,
    /// Normal force on each of `world.surfaces` this step, N.
    pub forces_n: &'a [f64],
    /// The command each joint of `world.joints` is under (`None` before its first).
    pub commands: &'a [Option<Command>],
    /// Whether this step ended the run as diverged (a non-finite or runaway joint state).
    pub diverged: bool,
}

impl std::fmt::Debug for Frame<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Frame")
            .field("step", &self.step)
            .field("time_s", &self.time_s)
            .field("forces_n", &self.forces_n)
            .field("diverged", &self.diverged)
            .finish_non_exhaustive()
    }
}

/// Something that watches a run frame by frame. An error stops the run.
pub trait Observer {
    /// Called once per step, in step order.
    fn observe(&mut self, frame: &Frame<'_>) -> Result<(), SimError>;
}
