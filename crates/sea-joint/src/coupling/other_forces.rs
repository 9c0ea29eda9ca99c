//! The other forces' velocity change, learnt from the last step.

/// Estimates [`super::DofInput::other_dv_rad_s`] for a host that cannot compute it (rapier's
/// pipeline resolves gravity, contacts and joint limits inside its own step): the DOF's
/// velocity change over the last step, less the part the SEAs' own torques caused, scaled to
/// the coming step's length. Exact for forces that change slowly; a force that starts within a
/// step (an impact) reaches the prediction one step late.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct OtherForces {
    /// `(velocity at the start of the last step, its dt, its own_dv)`.
    last: Option<(f64, f64, f64)>,
}

impl OtherForces {
    /// Nothing learnt yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// The estimate for a step of `dt_s` that starts at `velocity_rad_s`, rad/s (0 before the
    /// first recorded step, and whenever the estimate is not finite).
    pub fn estimate(&self, velocity_rad_s: f64, dt_s: f64) -> f64 {
        let dv = self
            .last
            .map_or(0.0, |(v, dt, own)| (velocity_rad_s - v - own) * (dt_s / dt));
        if dv.is_finite() {
            dv
        } else {
            0.0
        }
    }

    /// Records a step of `dt_s` that started at `velocity_rad_s`, in which the SEAs' torques
    /// were predicted to change the velocity by `own_dv_rad_s` ([`super::DofOutput`]); `None`
    /// when that share is unknown (no inverse mass), which forgets the step rather than count
    /// the SEAs' torque as a force from elsewhere.
    pub fn record(&mut self, velocity_rad_s: f64, dt_s: f64, own_dv_rad_s: Option<f64>) {
        self.last = own_dv_rad_s.map(|own| (velocity_rad_s, dt_s, own));
    }

    /// Forgets the last step: call it after setting the DOF's velocity by hand, which would
    /// otherwise be taken for a force acting over the next step.
    pub fn forget(&mut self) {
        self.last = None;
    }
}
