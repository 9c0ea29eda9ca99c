//! The time-series observer: joint torques, spring twists and (at the end) contact forces, for
//! the run's plots.

use super::frame::{Frame, Observer};
use super::measure::Measurements;
use super::result::RunSeries;
use super::world::ArmWorld;
use super::SimError;

/// Records a [`RunSeries`] frame by frame; the contact forces come from the [`Measurements`],
/// which keep them anyway.
#[derive(Debug)]
pub struct SeriesRecorder {
    series: RunSeries,
}

impl SeriesRecorder {
    /// Empty series for `world`, with room for `steps` steps.
    pub fn new(world: &ArmWorld, steps: u64) -> Self {
        let n = steps as usize;
        Self {
            series: RunSeries {
                time_s: Vec::with_capacity(n),
                joints: world.joints.iter().map(|j| j.name.clone()).collect(),
                // Not `vec![Vec::with_capacity(n); k]`: a cloned `Vec` keeps none of the
                // capacity, so all but one would grow step by step.
                joint_torque_nm: (0..world.joints.len())
                    .map(|_| Vec::with_capacity(n))
                    .collect(),
                spring_twist_rad: (0..world.joints.len())
                    .map(|_| Vec::with_capacity(n))
                    .collect(),
                surfaces: world.surfaces.iter().map(|x| x.name.clone()).collect(),
                contact_force_n: vec![Vec::new(); world.surfaces.len()],
            },
        }
    }

    /// The series, with the contact forces of `measurements`.
    pub fn finish(mut self, measurements: &Measurements) -> RunSeries {
        for (out, samples) in self
            .series
            .contact_force_n
            .iter_mut()
            .zip(measurements.contact_forces())
        {
            *out = samples.to_vec();
        }
        self.series
    }
}

impl Observer for SeriesRecorder {
    fn observe(&mut self, frame: &Frame<'_>) -> Result<(), SimError> {
        let s = &mut self.series;
        s.time_s.push(frame.time_s);
        for (k, j) in frame.world.joints.iter().enumerate() {
            if let Some(att) = frame.world.drive.attachment(j.id) {
                s.joint_torque_nm[k].push(att.torque_nm());
                s.spring_twist_rad[k].push(att.joint().spring_twist_rad());
            }
        }
        Ok(())
    }
}
