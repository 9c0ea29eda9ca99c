//! The bodies' motion over the last step, from their poses: the velocities the compliant force
//! law reads.
//!
//! Velocities come from the bodies' displacement over the last step, not from rapier's
//! velocities: after a substepped step those lead the motion by `(N − 1)/(2N)·a·dt` for every
//! acceleration `a` rapier spreads over the substeps (gravity, joints), so a body resting on a pad
//! under gravity would read as pressing in (see `docs/contact.md`). Rapier's velocity stands in
//! on a body's first step in contact and after [`Motion::forget`].

use rapier3d::dynamics::{RigidBody, RigidBodyHandle};
use rapier3d::glamx::{DQuat, DVec3};

/// A body's pose when the forces were last computed, to difference its motion over the step.
#[derive(Debug, Clone, Copy)]
struct BodyPose {
    body: RigidBodyHandle,
    rotation: DQuat,
    translation: DVec3,
}

/// The poses of the bodies in contact at the last and at the present call, and the step between.
#[derive(Debug, Clone, Default)]
pub(super) struct Motion {
    previous: Vec<BodyPose>,
    current: Vec<BodyPose>,
    /// The step since the previous call, s (`None` when it was unusable or forgotten).
    since: Option<f64>,
    /// The step the present call announced, s.
    next: Option<f64>,
}

impl Motion {
    /// Starts a call: the poses recorded last call become "before", and the coming step (`dt`,
    /// s, when usable) is remembered as the time the next call's displacements span.
    pub(super) fn begin(&mut self, dt: Option<f64>) {
        std::mem::swap(&mut self.previous, &mut self.current);
        self.current.clear();
        self.since = std::mem::replace(&mut self.next, dt);
    }

    /// Forgets every pose, so the next call takes velocities from rapier.
    pub(super) fn forget(&mut self) {
        self.previous.clear();
        self.current.clear();
        self.next = None;
    }

    /// Notes the body's current pose for the next call (once per body).
    pub(super) fn record(&mut self, (rb, body): (&RigidBody, RigidBodyHandle)) {
        if !self.current.iter().any(|p| p.body == body) {
            let pose = rb.position();
            self.current.push(BodyPose {
                body,
                rotation: pose.rotation,
                translation: pose.translation,
            });
        }
    }

    /// Velocity of the body's material point at `point`, m/s: its displacement over the last
    /// step when the body's pose then is known, rapier's velocity otherwise; zero without a body.
    pub(super) fn velocity_at(
        &self,
        body: Option<(&RigidBody, RigidBodyHandle)>,
        point: DVec3,
    ) -> DVec3 {
        let Some((rb, handle)) = body else {
            return DVec3::ZERO;
        };
        let before = self.previous.iter().find(|p| p.body == handle);
        if let (Some(before), Some(since)) = (before, self.since) {
            // Where the material point now at `point` was a step ago.
            let now = rb.position();
            let local = now.rotation.inverse() * (point - now.translation);
            let then = before.rotation * local + before.translation;
            return (point - then) / since;
        }
        let com = rb.mass_properties().world_com;
        rb.linvel() + rb.angvel().cross(point - com)
    }
}
