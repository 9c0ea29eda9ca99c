//! The metrics observer: per-surface contact traces (with the impact speed) and per-joint
//! traces, turned into the run's [`SurfaceResult`]s and [`JointMetrics`] at the end.

use super::frame::{Frame, Observer};
use super::result::SurfaceResult;
use super::world::ArmWorld;
use super::SimError;
use crate::metrics::{ContactTrace, JointMetrics, JointTrace};
use crate::safety::injury::injury_metrics;

/// Watches the contacts and joints of a run (see the module docs).
#[derive(Debug)]
pub struct Measurements {
    dt_s: f64,
    contacts: Vec<ContactTrace>,
    joints: Vec<JointTrace>,
    impact_speed_m_s: Vec<Option<f64>>,
}

impl Measurements {
    /// Traces for `world`'s surfaces and joints, sized for `steps` steps of `dt_s`, s.
    pub fn new(world: &ArmWorld, dt_s: f64, steps: u64) -> Self {
        Self {
            dt_s,
            contacts: world
                .surfaces
                .iter()
                .map(|_| ContactTrace::new(dt_s, steps as usize))
                .collect(),
            joints: vec![JointTrace::default(); world.joints.len()],
            impact_speed_m_s: vec![None; world.surfaces.len()],
        }
    }

    /// The normal force samples of each surface so far, N.
    pub fn contact_forces(&self) -> impl Iterator<Item = &[f64]> {
        self.contacts.iter().map(ContactTrace::samples)
    }

    /// The results per surface and per joint. A diverged run's contacts are not stable: it says
    /// nothing about their stability but that it is absent.
    pub fn results(
        &self,
        world: &ArmWorld,
        diverged: bool,
    ) -> (Vec<SurfaceResult>, Vec<JointMetrics>) {
        let contacts = world
            .surfaces
            .iter()
            .zip(&self.contacts)
            .zip(&self.impact_speed_m_s)
            .map(|((surf, tr), impact)| {
                let mut metrics = tr.metrics();
                if diverged {
                    metrics.mark_diverged();
                }
                SurfaceResult {
                    name: surf.name.clone(),
                    material: surf.material.name.clone(),
                    metrics,
                    impact_speed_m_s: *impact,
                    injury: surf
                        .region
                        .as_ref()
                        .map(|r| injury_metrics(r, tr.samples(), self.dt_s, surf.mass_kg)),
                }
            })
            .collect();
        let joints = world
            .joints
            .iter()
            .zip(&self.joints)
            .filter_map(|(j, tr)| world.drive.joint(j.id).map(|sea| tr.metrics(&j.name, sea)))
            .collect();
        (contacts, joints)
    }
}

impl Observer for Measurements {
    fn observe(&mut self, frame: &Frame<'_>) -> Result<(), SimError> {
        let world = frame.world;
        for (trace, f) in self.contacts.iter_mut().zip(frame.forces_n) {
            trace.push(*f);
        }
        for (k, surf) in world.surfaces.iter().enumerate() {
            if self.impact_speed_m_s[k].is_none() && frame.forces_n[k] > 0.0 {
                self.impact_speed_m_s[k] = world
                    .samples_on(surf.collider)
                    .map(|c| c.penetration_rate_m_s)
                    .reduce(f64::max);
            }
        }
        for (k, j) in world.joints.iter().enumerate() {
            if let Some(att) = world.drive.attachment(j.id) {
                self.joints[k].observe(att.joint());
            }
        }
        Ok(())
    }
}
