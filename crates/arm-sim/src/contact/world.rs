//! A rapier world with compliant contacts stepped in the right order: contact forces from the
//! current state first, then whatever must act over the step (the SEA drive), then rapier's step
//! with the hooks that keep it off the compliant pairs. The one place the pipeline is assembled:
//! the arm's world (`sim::world`), the rig and the contact tests all step through it.

use super::compliant::{CompliantContacts, ContactSample};
use super::error::ContactError;
use super::rigid_force::{rigid_contact_force, RigidContactForce};
use rapier3d::dynamics::{
    CCDSolver, ImpulseJointSet, IntegrationParameters, IslandManager, MultibodyJointSet,
    RigidBodySet, SoftBodySet,
};
use rapier3d::geometry::{BroadPhaseBvh, ColliderHandle, ColliderSet, NarrowPhase};
use rapier3d::glamx::DVec3;
use rapier3d::pipeline::PhysicsPipeline;

/// Rapier's sets and pipeline, plus the compliant contacts, stepped together.
pub struct ContactWorld {
    /// Gravity, m/s², world frame.
    pub gravity_m_s2: [f64; 3],
    /// Rapier's step parameters; `dt` is the step, s.
    pub integration_parameters: IntegrationParameters,
    /// The rigid bodies.
    pub bodies: RigidBodySet,
    /// The colliders.
    pub colliders: ColliderSet,
    /// Impulse joints.
    pub impulse_joints: ImpulseJointSet,
    /// Multibody joints.
    pub multibody_joints: MultibodyJointSet,
    /// The compliant surfaces.
    pub contacts: CompliantContacts,
    /// Rapier's narrow phase (its rigid contact pairs, for [`ContactWorld::rigid_contact_force`]).
    pub narrow_phase: NarrowPhase,
    islands: IslandManager,
    broad_phase: BroadPhaseBvh,
    soft_bodies: SoftBodySet,
    ccd_solver: CCDSolver,
    pipeline: PhysicsPipeline,
    time_s: f64,
}

impl std::fmt::Debug for ContactWorld {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Most of rapier's sets have no `Debug`.
        f.debug_struct("ContactWorld")
            .field("gravity_m_s2", &self.gravity_m_s2)
            .field("integration_parameters", &self.integration_parameters)
            .field("bodies", &self.bodies.len())
            .field("colliders", &self.colliders.len())
            .field("contacts", &self.contacts)
            .field("time_s", &self.time_s)
            .finish_non_exhaustive()
    }
}

impl ContactWorld {
    /// An empty world with gravity `gravity_m_s2` (m/s²) and step `dt_s` (s), rapier's other
    /// parameters at their defaults. Both must be finite, the step positive.
    pub fn new(gravity_m_s2: [f64; 3], dt_s: f64) -> Result<Self, ContactError> {
        if let Some(&g) = gravity_m_s2.iter().find(|g| !g.is_finite()) {
            return Err(ContactError::InvalidValue {
                field: "gravity_m_s2".to_string(),
                value: g,
                reason: "must be finite",
            });
        }
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(ContactError::InvalidValue {
                field: "dt_s".to_string(),
                value: dt_s,
                reason: "the step length must be finite and positive",
            });
        }
        let integration_parameters = IntegrationParameters {
            dt: dt_s,
            ..IntegrationParameters::default()
        };
        Ok(Self {
            gravity_m_s2,
            integration_parameters,
            bodies: RigidBodySet::new(),
            colliders: ColliderSet::new(),
            impulse_joints: ImpulseJointSet::new(),
            multibody_joints: MultibodyJointSet::new(),
            contacts: CompliantContacts::new(),
            narrow_phase: NarrowPhase::new(),
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            soft_bodies: SoftBodySet::new(),
            ccd_solver: CCDSolver::new(),
            pipeline: PhysicsPipeline::new(),
            time_s: 0.0,
        })
    }

    /// Simulated time, s: the number of steps times their length.
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// One step: the compliant forces from the current state, then rapier's step (which leaves
    /// the compliant pairs to those forces). Returns the step's compliant contacts.
    pub fn step(&mut self) -> &[ContactSample] {
        match self.step_with(|_, _, _| Ok::<(), std::convert::Infallible>(())) {
            Ok(samples) => samples,
            Err(never) => match never {},
        }
    }

    /// [`ContactWorld::step`] with `before_rapier` run between the compliant forces and rapier's
    /// step, where forces that rapier must hold over the step go: a `SeaDrive::apply`, say. Its
    /// error stops the step before rapier runs (the compliant forces then stay on the bodies).
    pub fn step_with<E>(
        &mut self,
        before_rapier: impl FnOnce(
            &IntegrationParameters,
            &mut RigidBodySet,
            &mut MultibodyJointSet,
        ) -> Result<(), E>,
    ) -> Result<&[ContactSample], E> {
        let dt = self.integration_parameters.dt;
        self.contacts.apply_forces(
            &self.integration_parameters,
            &mut self.bodies,
            &self.colliders,
            &self.multibody_joints,
        );
        if let Err(e) = before_rapier(
            &self.integration_parameters,
            &mut self.bodies,
            &mut self.multibody_joints,
        ) {
            // rapier will not step: what the contacts remember of this step (poses, held
            // pairs' velocities) must not be read as the motion of one.
            self.contacts.forget_motion();
            return Err(e);
        }
        let gravity = DVec3::from_array(self.gravity_m_s2);
        self.pipeline.step(
            gravity,
            &self.integration_parameters,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibody_joints,
            &mut self.soft_bodies,
            &mut self.ccd_solver,
            &self.contacts.hooks(),
            &(),
        );
        self.time_s += dt;
        Ok(self.contacts.samples())
    }

    /// The normal force rapier's rigid contacts exerted on `collider` during the last step.
    pub fn rigid_contact_force(
        &self,
        collider: ColliderHandle,
    ) -> Result<RigidContactForce, ContactError> {
        rigid_contact_force(&self.narrow_phase, collider, self.integration_parameters.dt)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_gravity_or_step_is_refused() {
        let err = ContactWorld::new([0.0, f64::NAN, 0.0], 1e-3).expect_err("NaN gravity");
        assert!(err.to_string().contains("gravity_m_s2"), "{err}");
        for dt in [0.0, -1.0, f64::INFINITY] {
            let err = ContactWorld::new([0.0; 3], dt).expect_err("bad step");
            assert!(err.to_string().contains("dt_s"), "{err}");
        }
        let mut world = ContactWorld::new([0.0, -9.81, 0.0], 1e-3).expect("valid");
        assert!(world.step().is_empty());
        assert_eq!(world.time_s(), 1e-3);
    }

    #[test]
    fn step_with_runs_its_closure_before_rapier_and_stops_on_its_error() {
        let mut world = ContactWorld::new([0.0, -9.81, 0.0], 1e-3).expect("valid");
        let body = world.bodies.insert(
            rapier3d::dynamics::RigidBodyBuilder::dynamic()
                .additional_mass(1.0)
                .build(),
        );
        // A force put on in the closure acts over this very step: 20 N up against the 9.81 N
        // weight of 1 kg gives +10.19 m/s².
        world
            .step_with(|_, bodies, _| {
                bodies[body].add_force(DVec3::new(0.0, 20.0, 0.0), true);
                Ok::<(), ()>(())
            })
            .expect("no error");
        let vy = world.bodies[body].linvel().y;
        assert!((vy - (20.0 - 9.81) * 1e-3).abs() < 1e-5, "vy = {vy}");
        let t = world.time_s();
        let err = world
            .step_with(|_, _, _| Err("refused"))
            .expect_err("closure error");
        assert_eq!(err, "refused");
        assert_eq!(world.time_s(), t, "rapier must not have stepped");
    }
}
