//! What a joint keeps between coupled steps.

use crate::joint::mechanics::Mechanics;

/// The coupled step's memory of one joint, kept inside the [`crate::SeaJoint`] so that a host
/// that saves, restores or copies a joint (its flat state includes this) replays coupled steps
/// bit for bit.
#[derive(Debug, Clone)]
pub(crate) struct CouplingMemory {
    /// The prediction's own copy of the joint's mechanics: its rotation cache is keyed on the
    /// engine's step, not on the joint's sub-step.
    pub(crate) mech: Mechanics,
    /// `(dt, −∂τ̄/∂v̄)` of the last coupled step that had an inverse mass, s and N·m·s/rad:
    /// Newton's starting slope for the next step of the same `dt`.
    pub(crate) slope: Option<(f64, f64)>,
}

impl CouplingMemory {
    pub(crate) fn new(mech: Mechanics) -> Self {
        Self { mech, slope: None }
    }

    /// The slope to start from for a step of `dt`, NaN if none is known.
    pub(crate) fn slope_for(&self, dt: f64) -> f64 {
        self.slope.filter(|s| s.0 == dt).map_or(f64::NAN, |s| s.1)
    }
}
