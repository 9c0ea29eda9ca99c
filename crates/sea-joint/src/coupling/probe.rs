//! The prediction's model of a joint over one engine step.

use crate::joint::mechanics::{MechState, Mechanics};
use crate::SeaJoint;

/// A prediction of a [`SeaJoint`]'s motor side over one engine step, from its present state:
/// the joint's own closed-form mechanics (motor inertia on the two-sided spring with its
/// backlash band, spring damping and hysteresis, viscous and Coulomb friction, stiction) under
/// the gear torque of the present winding current, with the mesh efficiency of the present
/// power direction. What it leaves out is what the engine step cannot know in advance: the
/// winding current's change within the step and the controller's ticks. It only predicts where
/// the load will go: what the joint then really does is what the engine applies.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Probe {
    state: MechState,
    gear_torque: f64,
}

impl Probe {
    /// The model of `joint` from its present state.
    pub(crate) fn new(joint: &SeaJoint) -> Self {
        Self {
            state: joint.mech_state(),
            gear_torque: joint.gear_torque_nm(),
        }
    }

    /// Mean torque on the load over `dt` while it moves from `q0` at velocity `v`, N·m.
    /// `mech` is the joint's coupling copy of its mechanics (kept apart from the one the joint
    /// steps with, so that its cache of the oscillator's rotation is keyed on the engine step
    /// rather than on the joint's sub-step).
    pub(crate) fn mean_torque(&self, mech: &mut Mechanics, q0: f64, v: f64, dt: f64) -> f64 {
        let mut s = self.state;
        mech.advance(&mut s, dt, self.gear_torque, q0, v)
            .load_impulse
            / dt
    }
}
