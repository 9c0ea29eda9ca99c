//! Energy bookkeeping of one joint.
//!
//! Flows accumulate over the run, in J. With `motor_work` the electromagnetic work on the rotor
//! and `load_work` the work the actuator does on the load, the mechanical balance is
//!
//! `motor_work = Δ(kinetic + spring) + gearbox_loss + friction_loss + spring_loss + load_work`
//!
//! and the electrical one `electrical_input = winding_loss + Δmagnetic + back-EMF work`, where the
//! back-EMF work equals `motor_work` when `Ke = Kt` in SI units (the 3557K's data sheet figures
//! differ by 2.5 %, so the preset's two balances differ by that much).

use serde::{Deserialize, Serialize};

/// Cumulative energy flows, J.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct EnergyLedger {
    /// Energy drawn from the supply (negative when regenerating), J.
    pub electrical_input_j: f64,
    /// Electromagnetic work done on the rotor, `∫ Kt·i·ω_rotor dt`, J.
    pub motor_work_j: f64,
    /// Resistive loss in the winding, J.
    pub winding_loss_j: f64,
    /// Loss in the gear mesh from its efficiency, J.
    pub gearbox_loss_j: f64,
    /// Motor-side friction loss (Coulomb, Stribeck, viscous), J.
    pub friction_loss_j: f64,
    /// Loss in spring damping and hysteresis, J.
    pub spring_loss_j: f64,
    /// Work done by the actuator on the load, `∫ T_l·ω_l dt`, J. Energy leaving the actuator
    /// into the world is positive: a passivity observer accumulates this. When the engine's load
    /// angle differs from where the previous call's linear motion left it, the spring energy that
    /// jump adds or frees is counted here too.
    pub load_work_j: f64,
}

impl EnergyLedger {
    /// Sum of all dissipation, J.
    pub fn dissipated_j(&self) -> f64 {
        self.winding_loss_j + self.gearbox_loss_j + self.friction_loss_j + self.spring_loss_j
    }

    /// Every flow with its field name, in declaration order: what bindings and the flat state
    /// iterate over, so a new flow is added in one place.
    pub fn named(&self) -> [(&'static str, f64); 7] {
        [
            ("electrical_input_j", self.electrical_input_j),
            ("motor_work_j", self.motor_work_j),
            ("winding_loss_j", self.winding_loss_j),
            ("gearbox_loss_j", self.gearbox_loss_j),
            ("friction_loss_j", self.friction_loss_j),
            ("spring_loss_j", self.spring_loss_j),
            ("load_work_j", self.load_work_j),
        ]
    }
}
