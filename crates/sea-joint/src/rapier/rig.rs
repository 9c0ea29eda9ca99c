//! A one-link test rig: a fixed base and one link on a revolute multibody joint.

use super::{RapierAdapterError, SeaDrive};
use rapier3d::dynamics::{
    JointAxis, MassProperties, MultibodyJointHandle, RevoluteJointBuilder, RigidBodyBuilder,
    RigidBodyHandle,
};
use rapier3d::math::Vector;
use rapier3d::pipeline::PhysicsWorld;

/// A fixed base and one link on a revolute multibody joint about the world Z axis through the
/// origin, in a [`PhysicsWorld`] with `dt` = 1 ms and gravity `(0, −9.81, 0)` (set
/// `world.gravity` to change it).
///
/// The link's centre of mass sits `com_offset_m` from the axis along +X; its inertia about the
/// joint axis is exactly `inertia_kg_m2` (the parallel-axis share `m·r²` is taken out of the
/// principal inertia at the centre of mass). The link never sleeps, so a test sees every step.
///
/// The base is a fixed body at the multibody's root. rapier creates that root as a free 6-DOF
/// joint and only collapses it when forward kinematics first runs; the rig runs it at once, so
/// the DOF layout is final before the first step and the base cannot move.
pub struct SingleLinkRig {
    /// The rapier world.
    pub world: PhysicsWorld,
    /// The fixed base (root of the multibody).
    pub base: RigidBodyHandle,
    /// The link.
    pub link: RigidBodyHandle,
    /// The revolute joint between them.
    pub joint: MultibodyJointHandle,
    /// Its free axis (`AngX` of the revolute joint's frame, aligned with world Z).
    pub axis: JointAxis,
}

impl std::fmt::Debug for SingleLinkRig {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // rapier's PhysicsWorld has no Debug.
        f.debug_struct("SingleLinkRig")
            .field("base", &self.base)
            .field("link", &self.link)
            .field("joint", &self.joint)
            .field("axis", &self.axis)
            .finish_non_exhaustive()
    }
}

impl SingleLinkRig {
    /// Builds the rig: `inertia_kg_m2` about the joint axis, `mass_kg`, centre of mass
    /// `com_offset_m` from the axis. Needs `inertia_kg_m2 > mass_kg·com_offset_m²`.
    pub fn new(
        inertia_kg_m2: f64,
        mass_kg: f64,
        com_offset_m: f64,
    ) -> Result<Self, RapierAdapterError> {
        let bad = |what, value, expected| RapierAdapterError::BadRig {
            what,
            value,
            expected,
        };
        if !(mass_kg.is_finite() && mass_kg > 0.0) {
            return Err(bad("mass_kg", mass_kg, "finite and > 0"));
        }
        if !com_offset_m.is_finite() {
            return Err(bad("com_offset_m", com_offset_m, "finite"));
        }
        let at_com = inertia_kg_m2 - mass_kg * com_offset_m * com_offset_m;
        if !(inertia_kg_m2.is_finite() && at_com > 0.0) {
            return Err(bad(
                "inertia_kg_m2",
                inertia_kg_m2,
                "finite and > mass_kg·com_offset_m²",
            ));
        }
        let mut world = PhysicsWorld::new();
        world.integration_parameters.dt = 1e-3;
        let base = world.insert_body(RigidBodyBuilder::fixed());
        let com = Vector::new(com_offset_m, 0.0, 0.0);
        let i = at_com;
        let link = world.insert_body(
            RigidBodyBuilder::dynamic()
                .can_sleep(false)
                .additional_mass_properties(MassProperties::new(
                    com,
                    mass_kg,
                    Vector::new(i, i, i),
                )),
        );
        let revolute = RevoluteJointBuilder::new(Vector::Z);
        let Some(joint) = world.multibody_joints.insert(base, link, revolute, true) else {
            return Err(bad(
                "joint",
                0.0,
                "insertable (base and link not yet joined)",
            ));
        };
        // rapier computes mass properties at a body's first step; do it now so the first
        // `SeaDrive::apply` sees the real link.
        world.bodies[link].recompute_mass_properties_from_colliders(&world.colliders);
        if let Some((mb, _)) = world.multibody_joints.get_mut(joint) {
            mb.forward_kinematics(&world.bodies, true);
            mb.update_rigid_bodies(&mut world.bodies, true);
        }
        Ok(Self {
            world,
            base,
            link,
            joint,
            axis: JointAxis::AngX,
        })
    }

    /// One step: [`SeaDrive::apply`], then the world's step.
    pub fn step(&mut self, drive: &mut SeaDrive) -> Result<(), RapierAdapterError> {
        let w = &mut self.world;
        drive.apply(
            &w.integration_parameters,
            &mut w.bodies,
            &mut w.multibody_joints,
        )?;
        w.step();
        Ok(())
    }

    /// The joint's angle (rapier coordinate), rad.
    pub fn angle_rad(&self) -> f64 {
        self.world
            .multibody_joints
            .get(self.joint)
            .and_then(|(mb, id)| mb.link(id))
            .map_or(f64::NAN, |l| l.joint().coords()[self.axis as usize])
    }

    /// The joint's velocity (the multibody's generalised velocity, current after a step),
    /// rad/s.
    pub fn velocity_rad_s(&self) -> f64 {
        self.world
            .multibody_joints
            .get(self.joint)
            .and_then(|(mb, id)| mb.link(id).map(|l| mb.joint_velocity(l)))
            .and_then(|v| v.get(0).copied())
            .map_or(f64::NAN, f64::from)
    }
}
