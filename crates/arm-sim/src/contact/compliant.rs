//! The registry of compliant surfaces and the per-step force computation: which colliders are
//! soft, what they are made of, and, each step, the Hunt–Crossley and friction forces between
//! them and whatever they touch, applied to both bodies before rapier steps.
//!
//! The forces go to rapier as impulses `F·dt` on both bodies' velocities before the step, not
//! as `add_force`: rapier holds a user force constant over the `N` substeps of its step while it
//! moves the bodies, a scheme that grows a stiff contact's oscillation by `(ω·dt)²·(N − 1)/(4N)`
//! per step (`ω = √(k/m)`): 1.9 % a step for 1 kg resting on the rubber pad at `dt` = 1 ms,
//! more than the pad's damping takes out, so the body would start to bounce. A velocity kick
//! followed by rapier's drift is the symplectic Euler step: no growth, stable for `ω·dt < 2`.
//! Impulses also do not persist from step to step, as user forces do until reset.
//!
//! Multibody links are the exception ([`CompliantContacts::use_forces_for`]): rapier derives
//! their velocities from the multibody's, so they can only take a held force. For those pairs
//! the force is the implicit midpoint rule (`super::implicit`): the law at the middle of the
//! step, at the depths and rates the force itself and everything else will produce by then,
//! with the pair's points coupled through the multibody's mass matrix (`super::link_mass`). It
//! conserves a linear contact's energy while the contact holds up to `ω·dt` ≈ 1.4, where the
//! force at the explicit midpoint (the depth the present rate alone reaches) lost the energy
//! balance by 110 % already at 0.5 (test `contact_link_implicit`). Touch-down and lift-off
//! inside a step still cost an energy error of order `(ω·dt)²`.
//!
//! Velocities come from the bodies' displacement over the last step, not from rapier's
//! velocities: after a substepped step those lead the motion by `(N − 1)/(2N)·a·dt` for every
//! acceleration `a` rapier spreads over the substeps (gravity, joints), so a body resting on a
//! pad under gravity reads as pressing in at `0.375·g·dt` (4 substeps), and the damping would
//! hold it up (5.5 % short of `m·g/k` with `α = 10 s/m` at 1 ms). The displacement is the
//! velocity symplectic Euler uses; rapier's velocity stands in on a body's first step in contact
//! (no previous pose), and after [`CompliantContacts::forget_motion`].
//!
//! The geometry is recomputed every step from the bodies' current poses with parry's contact
//! manifolds (not read from rapier's narrow phase, whose manifolds date from the previous step's
//! collision detection and, for compliant pairs, are switched off anyway). A manifold rather than
//! the single deepest point (`parry::query::contact`) because a flat face resting on a pad
//! touches it along a patch: forcing it at one corner would tip the body, and the deepest corner
//! would jump from step to step.
//!
//! Spreading one lumped law over several points. The material's `k` is the stiffness of the
//! whole contact, so a face pressed in evenly at `N` points must give `k·δⁿ`, as a single point
//! would. Each point is a spring of `k/N_eff` (with its own Hunt–Crossley damping), where `N_eff`
//! counts the pair's manifold points: 1 for each penetrating point, and a weight falling smoothly
//! from 1 to 0 for a point whose gap grows from 0 to [`PARTICIPATION_GAP_M`]. Two reasons:
//! - it is conservative while the set of points holds still (the elastic forces are the gradient
//!   of `Σ k/N_eff·δᵢⁿ⁺¹/(n+1)`): laws that give the pair `k·δ_max` and share it by depth are
//!   not, and were seen to pump a sliding block into rocking;
//! - no force jumps when a corner lifts off or touches down: the others stiffen or soften as the
//!   corner's gap crosses the band, instead of all at once.
//!
//! The price: within the band the redistribution is not conservative, and a tilted face whose
//! points all count pushes with `k` times their mean penetration, less than a single point at
//! the deepest one would (a box on one edge, its other two corners clear of the band, is back to
//! `k/2` on each of the two edge points).

use super::error::ContactError;
use super::hooks::{CompliantHooks, COMPLIANT_ACTIVE_HOOKS};
use super::hunt_crossley::{friction_fraction, hunt_crossley_n, ContactLaw};
use super::implicit::{midpoint_shifts, MAX_POINTS};
use super::link_mass::LinkInverseMass;
use super::material::{Material, MaterialKind};
use super::surfaces::SurfaceEntry;
use rapier3d::dynamics::{
    IntegrationParameters, MultibodyJointSet, RigidBody, RigidBodyHandle, RigidBodySet,
};
use rapier3d::geometry::{Collider, ColliderHandle, ColliderSet};
use rapier3d::glamx::{DQuat, DVec3};
use rapier3d::math::Pose;
use rapier3d::parry::bounding_volume::BoundingVolume;
use rapier3d::parry::query::{
    ContactManifold, ContactManifoldsWorkspace, DefaultQueryDispatcher, PersistentQueryDispatcher,
};
use rapier3d::parry::utils::PoseOpt;

/// Default width of the band over which a manifold point that lifts off stops counting towards
/// the per-point stiffness `k/N_eff`, m (see the module documentation). Wide against the
/// penetrations of a resting contact on the rubber pad (0.1 mm for 1 kg), so a corner leaving
/// or meeting the pad redistributes the load over about 10 mrad of a 0.1 m box's tilt.
pub const PARTICIPATION_GAP_M: f64 = 1e-3;

/// Default velocity regularisation of Coulomb friction, m/s: the friction force is
/// `μ·F_n·s/√(s² + ε²)` at slip speed `s`, full Coulomb friction (within 0.5 %) above 10 mm/s.
/// Small against the sliding speeds of a strike (0.1–1 m/s), large against f32 velocity noise.
pub const FRICTION_REGULARISATION_M_S: f64 = 1e-3;

/// One compliant contact this step: a registered surface against another collider.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSample {
    /// The compliant surface's collider.
    pub surface: ColliderHandle,
    /// The collider it touches (rigid, or a compliant surface registered after `surface`).
    pub other: ColliderHandle,
    /// Normal force, N, never negative: the sum over the contact points of the clamped
    /// Hunt–Crossley force. The other body is pushed along `normal_world`, the surface's body the
    /// opposite way.
    pub normal_force_n: f64,
    /// Magnitude of the friction force, N (the vector sum over the contact points).
    pub friction_force_n: f64,
    /// Deepest penetration, m (positive).
    pub penetration_m: f64,
    /// Penetration rate, m/s, positive pressing in: the penetrating points' rates weighted by
    /// their elastic forces, from the bodies' displacement over the last step (see the module
    /// documentation); for a pair on a multibody link, the mean rate over the coming step that
    /// its held force was taken at.
    pub penetration_rate_m_s: f64,
    /// Point of application, world frame, m: the centre of pressure of the contact points (their
    /// elastic-force-weighted centre while the normal force is zero).
    pub point_world: [f64; 3],
    /// Unit contact normal, world frame, pointing out of the surface towards the other collider.
    pub normal_world: [f64; 3],
}

/// Parry's persistent contact state for one (surface, other) pair, kept across steps so that
/// composite shapes (meshes) reuse their workspace and no pair reallocates once warmed up.
struct PairCache {
    surface: ColliderHandle,
    other: ColliderHandle,
    manifolds: Vec<ContactManifold<(), ()>>,
    workspace: Option<ContactManifoldsWorkspace>,
    /// The last step of a held pair (see [`HeldRecord`]); `None` when it was not in contact.
    held_last: Option<HeldRecord>,
}

/// What a held pair remembers of its last step, to tell the velocity change its own force
/// caused from the one everything else caused (gravity, joint torques, other contacts).
#[derive(Debug, Clone, Copy)]
struct HeldRecord {
    /// Separation velocity at the pair's centre at the start of that step, m/s.
    normal_velocity: f64,
    /// The change of it the pair's own force was predicted to cause over the step, m/s.
    own_dv: f64,
    /// The step, s.
    dt: f64,
    /// The [`CompliantContacts::apply_forces`] call it was made in.
    call: u64,
}

/// One manifold point of the pair being processed (penetrating, or within the participation
/// band), f64, world frame.
#[derive(Debug, Clone, Copy)]
struct ContactPoint {
    point: DVec3,
    normal: DVec3,
    /// Penetration, m: positive when penetrating, negative for a gap.
    depth_m: f64,
    /// Velocity of the other collider's material point relative to the surface's, m/s.
    relative_velocity: DVec3,
}

/// A body's pose when the forces were last computed, to difference its motion over the step.
#[derive(Debug, Clone, Copy)]
struct BodyPose {
    body: RigidBodyHandle,
    rotation: DQuat,
    translation: DVec3,
}

/// Force and torque (about the body's centre of mass) accumulated on one body this step.
#[derive(Debug, Clone, Copy)]
struct Wrench {
    body: RigidBodyHandle,
    force: DVec3,
    torque: DVec3,
}

/// The compliant surfaces of a world, and the forces between them and what they touch.
///
/// Each step, in this order:
/// 1. `contacts.apply_forces(&params, &mut bodies, &colliders, &multibody_joints)`: computes this
///    step's forces from the current poses and velocities and gives both bodies their impulses
///    `F·dt` (held forces on multibody links);
/// 2. `pipeline.step(..., &contacts.hooks(), ...)` with the same `dt`: rapier moves the bodies,
///    and does not solve the compliant pairs itself.
///
/// On free rigid bodies the forces are explicit (computed once per step from the step's initial
/// state), so the step must resolve the contact: `ω·dt < 2` for stability, `ω = √(k/m)`, and `dt` well below the
/// contact period `2π/ω` for accuracy (20 ms for the rubber pad, `k = 1e5 N/m`, and 1 kg: 1 ms
/// gives 20 steps per period; an undamped impact's peak force is then good to about
/// `(ω·dt)²/4`, 2.5 %). Call it once per step: the velocities come from the displacement since
/// the last call.
pub struct CompliantContacts {
    surfaces: Vec<SurfaceEntry>,
    friction_regularisation_m_s: f64,
    participation_gap_m: f64,
    pairs: Vec<PairCache>,
    points: Vec<ContactPoint>,
    wrenches: Vec<Wrench>,
    /// Bodies that take the contact as a held force instead of an impulse (multibody links).
    force_bodies: Vec<RigidBodyHandle>,
    /// The forces put on those bodies at the last call, to take back at the next.
    held: Vec<Wrench>,
    previous_poses: Vec<BodyPose>,
    current_poses: Vec<BodyPose>,
    last_dt: Option<f64>,
    samples: Vec<ContactSample>,
    unsupported: Vec<(ColliderHandle, ColliderHandle)>,
    midpoint: MidpointScratch,
    /// Calls of [`CompliantContacts::apply_forces`] so far.
    calls: u64,
}

/// Buffers of the implicit midpoint of held pairs, reused from pair to pair.
#[derive(Debug, Clone, Default)]
struct MidpointScratch {
    link_mass: LinkInverseMass,
    /// The points' positions and normals, their separation velocities (m/s), coupling,
    /// depths, rates and the solved rate lowerings.
    point_dirs: Vec<(DVec3, DVec3)>,
    normal_velocities: Vec<f64>,
    coupling: Vec<f64>,
    depths: Vec<f64>,
    rates: Vec<f64>,
    shifts: Vec<f64>,
}

impl std::fmt::Debug for CompliantContacts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Parry's manifold workspaces have no `Debug`; the pairs are summarised by their count.
        f.debug_struct("CompliantContacts")
            .field("surfaces", &self.surfaces)
            .field(
                "friction_regularisation_m_s",
                &self.friction_regularisation_m_s,
            )
            .field("participation_gap_m", &self.participation_gap_m)
            .field("cached_pairs", &self.pairs.len())
            .field("samples", &self.samples)
            .field("unsupported", &self.unsupported)
            .finish_non_exhaustive()
    }
}

impl Default for CompliantContacts {
    fn default() -> Self {
        Self::new()
    }
}

impl CompliantContacts {
    /// An empty registry, friction regularised by [`FRICTION_REGULARISATION_M_S`], points
    /// counted over [`PARTICIPATION_GAP_M`].
    pub fn new() -> Self {
        Self {
            surfaces: Vec::new(),
            friction_regularisation_m_s: FRICTION_REGULARISATION_M_S,
            participation_gap_m: PARTICIPATION_GAP_M,
            pairs: Vec::new(),
            points: Vec::new(),
            wrenches: Vec::new(),
            force_bodies: Vec::new(),
            held: Vec::new(),
            previous_poses: Vec::new(),
            current_poses: Vec::new(),
            last_dt: None,
            samples: Vec::new(),
            unsupported: Vec::new(),
            midpoint: MidpointScratch::default(),
            calls: 0,
        }
    }

    /// Registers `collider` as a compliant surface of `material` (replacing its material if it
    /// is already registered). The material is validated (fields named `<material name>.<field>`
    /// in the error) and must be [`MaterialKind::Compliant`].
    ///
    /// The collider must carry [`COMPLIANT_ACTIVE_HOOKS`] for rapier to ask the hooks about it;
    /// [`CompliantContacts::install`] sets them too, [`CompliantContacts::check_hooks`] checks.
    pub fn add_surface(
        &mut self,
        collider: ColliderHandle,
        material: Material,
    ) -> Result<(), ContactError> {
        material.validate(&material.name)?;
        if material.kind != MaterialKind::Compliant {
            return Err(ContactError::RigidSurface {
                name: material.name,
            });
        }
        match self.surfaces.iter_mut().find(|s| s.collider == collider) {
            Some(entry) => entry.material = material,
            None => self.surfaces.push(SurfaceEntry { collider, material }),
        }
        Ok(())
    }

    /// [`CompliantContacts::add_surface`], and adds [`COMPLIANT_ACTIVE_HOOKS`] to the collider's
    /// hook flags (keeping any it has). Nothing changes if the collider is missing or the
    /// material is refused.
    pub fn install(
        &mut self,
        colliders: &mut ColliderSet,
        collider: ColliderHandle,
        material: Material,
    ) -> Result<(), ContactError> {
        if colliders.get(collider).is_none() {
            return Err(ContactError::UnknownCollider { collider });
        }
        self.add_surface(collider, material)?;
        if let Some(co) = colliders.get_mut(collider) {
            co.set_active_hooks(co.active_hooks() | COMPLIANT_ACTIVE_HOOKS);
        }
        Ok(())
    }

    /// Checks that every registered surface is in `colliders` and carries
    /// [`COMPLIANT_ACTIVE_HOOKS`] (without them rapier would solve the contact rigidly as well):
    /// the first failing surface, in registration order, is named.
    pub fn check_hooks(&self, colliders: &ColliderSet) -> Result<(), ContactError> {
        for s in &self.surfaces {
            let co = colliders
                .get(s.collider)
                .ok_or(ContactError::UnknownCollider {
                    collider: s.collider,
                })?;
            if !co.active_hooks().contains(COMPLIANT_ACTIVE_HOOKS) {
                return Err(ContactError::MissingHooks {
                    collider: s.collider,
                });
            }
        }
        Ok(())
    }

    /// Unregisters a surface, returning its material. Its collider keeps its hook flags, which
    /// are then harmless: the hooks let rapier solve pairs of unregistered colliders.
    pub fn remove_surface(&mut self, collider: ColliderHandle) -> Option<Material> {
        let i = self.surfaces.iter().position(|s| s.collider == collider)?;
        self.pairs
            .retain(|p| p.surface != collider && p.other != collider);
        Some(self.surfaces.remove(i).material)
    }

    /// The material of a registered surface.
    pub fn material(&self, collider: ColliderHandle) -> Option<&Material> {
        self.surfaces
            .iter()
            .find(|s| s.collider == collider)
            .map(|s| &s.material)
    }

    /// The registered surfaces, in registration order.
    pub fn surfaces(&self) -> impl Iterator<Item = (ColliderHandle, &Material)> {
        self.surfaces.iter().map(|s| (s.collider, &s.material))
    }

    /// The friction velocity regularisation `ε`, m/s (see [`FRICTION_REGULARISATION_M_S`]).
    pub fn friction_regularisation_m_s(&self) -> f64 {
        self.friction_regularisation_m_s
    }

    /// Sets the friction velocity regularisation `ε`, m/s: finite and positive.
    pub fn set_friction_regularisation_m_s(&mut self, value: f64) -> Result<(), ContactError> {
        if !(value.is_finite() && value > 0.0) {
            return Err(ContactError::InvalidValue {
                field: "friction_regularisation_m_s".to_string(),
                value,
                reason: "must be finite and positive",
            });
        }
        self.friction_regularisation_m_s = value;
        Ok(())
    }

    /// The band over which a lifting point stops counting towards `N_eff`, m (see
    /// [`PARTICIPATION_GAP_M`]).
    pub fn participation_gap_m(&self) -> f64 {
        self.participation_gap_m
    }

    /// Sets the participation band, m: finite and positive.
    pub fn set_participation_gap_m(&mut self, value: f64) -> Result<(), ContactError> {
        if !(value.is_finite() && value > 0.0) {
            return Err(ContactError::InvalidValue {
                field: "participation_gap_m".to_string(),
                value,
                reason: "must be finite and positive",
            });
        }
        self.participation_gap_m = value;
        Ok(())
    }

    /// The physics hooks to pass to `PhysicsPipeline::step`: they stop rapier from solving any
    /// pair that involves a registered surface.
    pub fn hooks(&self) -> CompliantHooks<'_> {
        CompliantHooks::new(&self.surfaces)
    }

    /// Makes the contact forces on `bodies` held forces (`add_force`/`add_torque`, taken back at
    /// the next call) instead of velocity impulses. Needed for multibody links, whose velocities
    /// rapier derives from the multibody's generalised velocities: an impulse on the rigid body
    /// would be overwritten, a force enters the multibody's dynamics.
    pub fn use_forces_for(&mut self, bodies: impl IntoIterator<Item = RigidBodyHandle>) {
        self.force_bodies.extend(bodies);
    }

    /// The contacts of the last [`CompliantContacts::apply_forces`].
    pub fn samples(&self) -> &[ContactSample] {
        &self.samples
    }

    /// Pairs of the last [`CompliantContacts::apply_forces`] whose bounding boxes overlapped but
    /// whose shapes parry cannot compute contact manifolds for: they got no force (the other
    /// collider may sink into the surface), so a scenario should refuse them.
    pub fn unsupported_pairs(&self) -> &[(ColliderHandle, ColliderHandle)] {
        &self.unsupported
    }

    /// Forgets the bodies' poses of the last call, so the next [`CompliantContacts::apply_forces`]
    /// takes velocities from rapier rather than from the displacement since: call it after moving
    /// a body by hand (a teleport would otherwise read as a huge velocity).
    pub fn forget_motion(&mut self) {
        self.previous_poses.clear();
        self.current_poses.clear();
        self.last_dt = None;
        for p in &mut self.pairs {
            p.held_last = None;
        }
    }

    /// Computes this step's compliant contact forces from the current poses and velocities,
    /// applies them (equal and opposite) to the bodies as impulses `F·dt`, and returns the
    /// contacts (forces in N).
    ///
    /// `params` must be the coming rapier step's: its `dt` (s) turns the forces
    /// into impulses, and bounds friction so that no step can reverse a slip (the regularised
    /// friction acts as a dashpot `μ·F_n/ε` near zero slip, far too stiff for an explicit step
    /// at rest otherwise). A `dt` that is not finite and positive applies nothing (the contacts
    /// are still computed and returned, with no friction). Its sub-step count
    /// (`num_solver_iterations`) sets the coordinate the held forces on multibody links are
    /// evaluated in; `multibody_joints` gives those links' velocities and mass matrices.
    ///
    /// A pair is considered when: both colliders are enabled and not sensors, they are on
    /// different bodies, at least one body is dynamic, their collision and solver groups allow
    /// it, and their bounding boxes overlap. Joints with contacts disabled are not consulted.
    /// Two registered surfaces touching are one pair (reported with the earlier-registered one
    /// as `surface`), their laws in series.
    ///
    /// Nothing is allocated once every pair has been met once.
    pub fn apply_forces(
        &mut self,
        params: &IntegrationParameters,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        multibody_joints: &MultibodyJointSet,
    ) -> &[ContactSample] {
        let dt = f64::from(params.dt);
        let substeps = params.num_solver_iterations.max(1);
        self.samples.clear();
        self.wrenches.clear();
        self.unsupported.clear();
        self.calls += 1;
        // The poses recorded last call are this call's "before"; the step since lasted `since`.
        std::mem::swap(&mut self.previous_poses, &mut self.current_poses);
        self.current_poses.clear();
        // Forget pairs whose colliders are gone (their handles are never reused).
        self.pairs
            .retain(|p| colliders.get(p.surface).is_some() && colliders.get(p.other).is_some());

        let dt_valid = dt.is_finite() && dt > 0.0;
        let since = std::mem::replace(&mut self.last_dt, dt_valid.then_some(dt));
        let bodies_ref: &RigidBodySet = bodies;
        for (si, surface) in self.surfaces.iter().enumerate() {
            let Some(co_s) = colliders.get(surface.collider) else {
                continue;
            };
            if !co_s.is_enabled() || co_s.is_sensor() {
                continue;
            }
            let pose_s = world_pose(co_s, bodies_ref);
            let aabb_s = co_s.shape().compute_aabb(&pose_s);
            let body_s = co_s
                .parent()
                .and_then(|h| bodies_ref.get(h).map(|rb| (rb, h)));
            let rb_s = body_s.map(|b| b.0);

            for (oh, co_o) in colliders.iter() {
                if oh == surface.collider || !co_o.is_enabled() || co_o.is_sensor() {
                    continue;
                }
                // A pair of two surfaces is handled once, by the earlier-registered one.
                let other_surface = self.surfaces.iter().position(|s| s.collider == oh);
                if other_surface.is_some_and(|oi| oi < si) {
                    continue;
                }
                if co_s.parent().is_some() && co_s.parent() == co_o.parent() {
                    continue;
                }
                let body_o = co_o
                    .parent()
                    .and_then(|h| bodies_ref.get(h).map(|rb| (rb, h)));
                let rb_o = body_o.map(|b| b.0);
                if !rb_s.is_some_and(RigidBody::is_dynamic)
                    && !rb_o.is_some_and(RigidBody::is_dynamic)
                {
                    continue;
                }
                if !co_s.collision_groups().test(co_o.collision_groups())
                    || !co_s.solver_groups().test(co_o.solver_groups())
                {
                    continue;
                }
                let pose_o = world_pose(co_o, bodies_ref);
                if !aabb_s.intersects(&co_o.shape().compute_aabb(&pose_o)) {
                    continue;
                }
                for body in [body_s, body_o].into_iter().flatten() {
                    record_pose(&mut self.current_poses, body);
                }

                let pair_index = match self
                    .pairs
                    .iter()
                    .position(|p| p.surface == surface.collider && p.other == oh)
                {
                    Some(i) => i,
                    None => {
                        self.pairs.push(PairCache {
                            surface: surface.collider,
                            other: oh,
                            manifolds: Vec::new(),
                            workspace: None,
                            held_last: None,
                        });
                        self.pairs.len() - 1
                    }
                };
                let cache = &mut self.pairs[pair_index];
                let pos12 = pose_s.inv_mul(&pose_o);
                // Points up to the participation band apart: they carry no force but still
                // count towards the per-point stiffness.
                let band = self.participation_gap_m;
                if DefaultQueryDispatcher
                    .contact_manifolds(
                        &pos12,
                        co_s.shape(),
                        co_o.shape(),
                        band as f32,
                        &mut cache.manifolds,
                        &mut cache.workspace,
                    )
                    .is_err()
                {
                    self.unsupported.push((surface.collider, oh));
                    continue;
                }

                self.points.clear();
                for m in &cache.manifolds {
                    let world1 = m.subshape_pos1().prepend_to(&pose_s);
                    let world2 = m.subshape_pos2().prepend_to(&pose_o);
                    let normal = (world1.rotation * m.local_n1)
                        .as_dvec3()
                        .normalize_or_zero();
                    if normal == DVec3::ZERO {
                        continue;
                    }
                    for c in m.points.iter().filter(|c| f64::from(c.dist) < band) {
                        let p1 = (world1 * c.local_p1).as_dvec3();
                        let p2 = (world2 * c.local_p2).as_dvec3();
                        // Midway between the two surfaces' points: the same point of
                        // application on both bodies, so the pair exerts no net torque.
                        let point = 0.5 * (p1 + p2);
                        self.points.push(ContactPoint {
                            point,
                            normal,
                            depth_m: -f64::from(c.dist),
                            relative_velocity: velocity_at(
                                body_o,
                                point,
                                &self.previous_poses,
                                since,
                            ) - velocity_at(
                                body_s,
                                point,
                                &self.previous_poses,
                                since,
                            ),
                        });
                    }
                }
                if !self.points.iter().any(|p| p.depth_m > 0.0) {
                    self.pairs[pair_index].held_last = None;
                    continue;
                }
                let law = match other_surface {
                    Some(oi) => ContactLaw::series(&surface.material, &self.surfaces[oi].material),
                    None => ContactLaw::single(&surface.material),
                };
                // A held force acts over the whole coming step: evaluate the law at the
                // penetration and rate of the middle of the step, with the rate lowered by what
                // the force itself does over the first half (`super::implicit`).
                // Held at its start value the force lags the motion and pumps energy into a stiff
                // contact; at the explicit midpoint the hand on the rubber pad still went
                // unstable at 1 ms (ω·dt ≈ 1 on its effective mass).
                let held = [body_s, body_o]
                    .iter()
                    .any(|b| b.is_some_and(|(_, h)| self.force_bodies.contains(&h)));
                if held && dt_valid {
                    self.midpoint.apply(
                        &mut self.points,
                        &mut self.pairs[pair_index].held_last,
                        &HeldStep {
                            call: self.calls,
                            law: &law,
                            force_bodies: &self.force_bodies,
                            band_m: self.participation_gap_m,
                            dt,
                            substeps,
                            multibody_joints,
                            bodies: bodies_ref,
                            pair: [body_s, body_o],
                        },
                    );
                } else {
                    self.pairs[pair_index].held_last = None;
                }

                let sample = pair_forces(
                    &law,
                    &self.points,
                    body_s,
                    body_o,
                    dt_valid.then_some(dt),
                    band,
                    self.friction_regularisation_m_s,
                    &mut self.wrenches,
                    surface.collider,
                    oh,
                );
                self.samples.push(sample);
            }
        }

        for w in self.held.drain(..) {
            if let Some(rb) = bodies.get_mut(w.body) {
                rb.add_force(-w.force.as_vec3(), false);
                rb.add_torque(-w.torque.as_vec3(), false);
            }
        }
        if dt_valid {
            for w in &self.wrenches {
                let Some(rb) = bodies.get_mut(w.body) else {
                    continue;
                };
                if self.force_bodies.contains(&w.body) {
                    rb.add_force(w.force.as_vec3(), true);
                    rb.add_torque(w.torque.as_vec3(), true);
                    self.held.push(Wrench {
                        body: w.body,
                        force: w.force,
                        torque: w.torque,
                    });
                } else {
                    rb.apply_impulse((w.force * dt).as_vec3(), true);
                    rb.apply_torque_impulse((w.torque * dt).as_vec3(), true);
                }
            }
        }
        &self.samples
    }
}

/// What [`MidpointScratch::apply`] needs to know about a held pair's step.
struct HeldStep<'a> {
    /// The number of the present [`CompliantContacts::apply_forces`] call.
    call: u64,
    law: &'a ContactLaw,
    force_bodies: &'a [RigidBodyHandle],
    band_m: f64,
    dt: f64,
    substeps: usize,
    multibody_joints: &'a MultibodyJointSet,
    bodies: &'a RigidBodySet,
    pair: [Option<(&'a RigidBody, RigidBodyHandle)>; 2],
}

impl MidpointScratch {
    /// Moves a held pair's `points` to the middle of the coming step under their own force and
    /// everything else's, by the implicit midpoint rule (`super::implicit`), and updates the
    /// pair's `record`.
    ///
    /// rapier's sub-steps are trapezoidal in the coordinate shifted back by half a sub-step at
    /// the current velocity (as in `sea_joint::rapier`), so the points' normal rates are taken
    /// current (a link's from the multibody's generalised velocities) and their depths in that
    /// coordinate. The velocity change due to other forces over the step is the last step's
    /// measured change less what the pair's own force was predicted to do. Where the coupling
    /// cannot be had (a link's multibody before its first step, more than [`MAX_POINTS`]
    /// points) the pair's own force stays at the explicit midpoint.
    fn apply(
        &mut self,
        points: &mut [ContactPoint],
        record: &mut Option<HeldRecord>,
        step: &HeldStep<'_>,
    ) {
        let HeldStep {
            call: _,
            law,
            force_bodies,
            band_m,
            dt,
            substeps,
            multibody_joints,
            bodies,
            pair,
        } = *step;
        let [body_s, body_o] = pair;
        // As the SEA coupling counts them: rapier's sub-steps plus the most extra iterations a
        // body of the pair asks for (an island's bodies all take its largest).
        let extra = pair
            .iter()
            .flatten()
            .map(|(rb, _)| rb.additional_solver_iterations())
            .max()
            .unwrap_or(0);
        let h = dt / (substeps + extra) as f64;
        // Each body's share of the points' separation velocities and, for up to MAX_POINTS
        // points, of their coupling; a link's rows are computed once for both.
        let n = points.len();
        let mut coupled = n <= MAX_POINTS;
        self.point_dirs.clear();
        self.point_dirs
            .extend(points.iter().map(|p| (p.point, p.normal)));
        self.normal_velocities.clear();
        self.normal_velocities.resize(n, 0.0);
        self.coupling.clear();
        self.coupling.resize(if coupled { n * n } else { 0 }, 0.0);
        for (body, sign) in [(body_s, -1.0), (body_o, 1.0)] {
            let Some((rb, handle)) = body else {
                continue;
            };
            let held = force_bodies.contains(&handle);
            let link = if held {
                self.link_mass
                    .load(multibody_joints, bodies, handle, &self.point_dirs, coupled)
            } else {
                None
            };
            if let Some(solved) = link {
                for (v, link_v) in self
                    .normal_velocities
                    .iter_mut()
                    .zip(self.link_mass.velocities())
                {
                    *v += sign * link_v;
                }
                coupled = coupled && solved && self.link_mass.add_coupling(&mut self.coupling);
                continue;
            }
            let com = rb.mass_properties().world_com.as_dvec3();
            for (v, &(point, normal)) in self.normal_velocities.iter_mut().zip(&self.point_dirs) {
                *v += sign
                    * (rb.linvel().as_dvec3() + rb.angvel().as_dvec3().cross(point - com))
                        .dot(normal);
            }
            if held {
                // A held body that is not a usable link: no coupling for the pair.
                coupled = false;
            } else if coupled && rb.is_dynamic() {
                // A free body takes the pair's force as an impulse at the step's start, so its
                // mean velocity over the step moves by the whole `dt·W·F`, twice a held body's
                // share.
                for (i, &(pi, ni)) in self.point_dirs.iter().enumerate() {
                    for (j, &(pj, nj)) in self.point_dirs.iter().enumerate() {
                        self.coupling[i * n + j] += 2.0 * rigid_coupling(rb, pi, ni, pj, nj);
                    }
                }
            }
        }
        for (p, &v_n) in points.iter_mut().zip(&self.normal_velocities) {
            let old = p.relative_velocity.dot(p.normal);
            p.relative_velocity += (v_n - old) * p.normal;
            // Depth grows with the penetration rate −v_n.
            p.depth_m += 0.5 * h * v_n;
        }
        // The pair's centre, weighted by depth: where its normal velocity is remembered.
        let weight: f64 = points.iter().map(|p| p.depth_m.max(0.0)).sum();
        let centre = |values: &mut dyn Iterator<Item = f64>| -> f64 {
            if weight > 0.0 {
                points
                    .iter()
                    .zip(values)
                    .map(|(p, x)| p.depth_m.max(0.0) * x)
                    .sum::<f64>()
                    / weight
            } else {
                0.0
            }
        };
        let v_centre = centre(&mut points.iter().map(|p| p.relative_velocity.dot(p.normal)));
        let other_dv = record.filter(|r| r.call + 1 == step.call).map_or(0.0, |r| {
            let dv = (v_centre - r.normal_velocity - r.own_dv) * (dt / r.dt);
            if dv.is_finite() {
                dv
            } else {
                0.0
            }
        });

        self.shifts.clear();
        self.shifts.resize(n, 0.0);
        // Mean penetration rates over the step without the pair's own force: the present ones
        // less half the velocity change everything else causes.
        self.rates.clear();
        self.rates.extend(
            points
                .iter()
                .map(|p| -p.relative_velocity.dot(p.normal) - 0.5 * other_dv),
        );
        // The solved rate lowerings are the pair's own share; the mean rates include the rest.
        if coupled {
            let mid = |p: &ContactPoint, rate: f64| p.depth_m + 0.5 * dt * rate;
            let n_eff: f64 = points
                .iter()
                .zip(&self.rates)
                .map(|(p, &r)| participation(mid(p, r), band_m))
                .sum();
            self.depths.clear();
            self.depths.extend(points.iter().map(|p| p.depth_m));
            coupled = midpoint_shifts(
                law,
                &self.depths,
                &self.rates,
                n_eff.max(1.0),
                dt,
                &self.coupling,
                &mut self.shifts,
            );
        }
        let own_shift = centre(&mut self.shifts.iter().copied());
        for ((p, s), rate) in points.iter_mut().zip(&self.shifts).zip(&self.rates) {
            let mean_rate = rate - s;
            p.depth_m += 0.5 * dt * mean_rate;
            let now = -p.relative_velocity.dot(p.normal);
            p.relative_velocity += (now - mean_rate) * p.normal;
        }
        // Without a solved own share (or a centre) the next step could not tell the pair's own
        // velocity change from the rest's: remember nothing.
        *record = (coupled && weight > 0.0).then_some(HeldRecord {
            normal_velocity: v_centre,
            own_dv: 2.0 * own_shift,
            dt,
            call: step.call,
        });
    }
}

/// The collider's world pose from its parent body's current pose (the collider's own cached
/// pose is only refreshed by rapier's step, so it lags a body moved by hand).
fn world_pose(co: &Collider, bodies: &RigidBodySet) -> Pose {
    match (
        co.parent().and_then(|h| bodies.get(h)),
        co.position_wrt_parent(),
    ) {
        (Some(rb), Some(rel)) => *rb.position() * *rel,
        _ => *co.position(),
    }
}

/// Notes the body's current pose for the next call (once per body).
fn record_pose(poses: &mut Vec<BodyPose>, (rb, body): (&RigidBody, RigidBodyHandle)) {
    if !poses.iter().any(|p| p.body == body) {
        let pose = rb.position();
        poses.push(BodyPose {
            body,
            rotation: pose.rotation.as_dquat(),
            translation: pose.translation.as_dvec3(),
        });
    }
}

/// Velocity of the body's material point at `point`, m/s: its displacement over the last step
/// (`since`, s) when the body's pose then is known, rapier's velocity otherwise; zero without a
/// body.
fn velocity_at(
    body: Option<(&RigidBody, RigidBodyHandle)>,
    point: DVec3,
    previous: &[BodyPose],
    since: Option<f64>,
) -> DVec3 {
    let Some((rb, handle)) = body else {
        return DVec3::ZERO;
    };
    let before = previous.iter().find(|p| p.body == handle);
    if let (Some(before), Some(since)) = (before, since) {
        // Where the material point now at `point` was a step ago.
        let now = rb.position();
        let local = now.rotation.as_dquat().inverse() * (point - now.translation.as_dvec3());
        let then = before.rotation * local + before.translation;
        return (point - then) / since;
    }
    let com = rb.mass_properties().world_com.as_dvec3();
    rb.linvel().as_dvec3() + rb.angvel().as_dvec3().cross(point - com)
}

/// Inverse effective mass of the body at `point` along the unit `dir`, 1/kg: what a unit impulse
/// there changes the point's velocity by. Zero for a missing or non-dynamic body.
fn inverse_mass_along(rb: Option<&RigidBody>, point: DVec3, dir: DVec3) -> f64 {
    match rb.filter(|rb| rb.is_dynamic()) {
        Some(rb) => rigid_coupling(rb, point, dir, point, dir),
        None => 0.0,
    }
}

/// Velocity change of the rigid body's material point `pi` along `ni` per unit impulse at `pj`
/// along `nj`, 1/kg.
fn rigid_coupling(rb: &RigidBody, pi: DVec3, ni: DVec3, pj: DVec3, nj: DVec3) -> f64 {
    let mp = rb.mass_properties();
    let com = mp.world_com.as_dvec3();
    let (ri_x_n, rj_x_n) = ((pi - com).cross(ni), (pj - com).cross(nj));
    let angular = (mp.effective_world_inv_inertia * rj_x_n.as_vec3()).as_dvec3();
    ni.dot(mp.effective_inv_mass.as_dvec3() * nj) + ri_x_n.dot(angular)
}

/// Adds `force` at `point` to the body's accumulated wrench (dynamic bodies only).
fn accumulate(
    wrenches: &mut Vec<Wrench>,
    body: Option<(&RigidBody, RigidBodyHandle)>,
    point: DVec3,
    force: DVec3,
) {
    let Some((rb, handle)) = body.filter(|(rb, _)| rb.is_dynamic()) else {
        return;
    };
    let torque = (point - rb.mass_properties().world_com.as_dvec3()).cross(force);
    match wrenches.iter_mut().find(|w| w.body == handle) {
        Some(w) => {
            w.force += force;
            w.torque += torque;
        }
        None => wrenches.push(Wrench {
            body: handle,
            force,
            torque,
        }),
    }
}

/// How much a manifold point counts towards `N_eff`: 1 when penetrating, falling smoothly
/// (cubic smoothstep, zero slope at both ends) to 0 as its gap grows to `band_m`.
fn participation(depth_m: f64, band_m: f64) -> f64 {
    if depth_m >= 0.0 {
        return 1.0;
    }
    let s = (1.0 + depth_m / band_m).clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

/// The forces of one pair from its manifold points: accumulates them on both bodies and returns
/// the pair's sample. `dt` is `None` when the step length is unusable (no friction).
#[allow(clippy::too_many_arguments)]
fn pair_forces(
    law: &ContactLaw,
    points: &[ContactPoint],
    body_s: Option<(&RigidBody, RigidBodyHandle)>,
    body_o: Option<(&RigidBody, RigidBodyHandle)>,
    dt: Option<f64>,
    band_m: f64,
    regularisation_m_s: f64,
    wrenches: &mut Vec<Wrench>,
    surface: ColliderHandle,
    other: ColliderHandle,
) -> ContactSample {
    let (rb_s, rb_o) = (body_s.map(|b| b.0), body_o.map(|b| b.0));
    // At least 1: the caller only passes pairs with a penetrating point.
    let n_eff: f64 = points
        .iter()
        .map(|p| participation(p.depth_m, band_m))
        .sum();
    let elastic = |p: &ContactPoint| law.elastic_force_n(p.depth_m) / n_eff;
    // Penetration rate, positive pressing in: the other body moving into the surface.
    let rate = |p: &ContactPoint| -p.relative_velocity.dot(p.normal);
    let normal_of =
        |p: &ContactPoint| hunt_crossley_n(elastic(p), law.alpha_s_per_m(p.depth_m), rate(p));
    // First pass for the totals: the friction bound shares out the normal force, the reported
    // rate and the fallback centre are weighted by the elastic force.
    let normal_total: f64 = points.iter().map(normal_of).sum();
    let elastic_total: f64 = points.iter().map(elastic).sum();
    let depth_max = points.iter().map(|p| p.depth_m).fold(0.0, f64::max);

    let mut friction_total = DVec3::ZERO;
    let (mut rate_sum, mut centre_weighted, mut centre_elastic) = (0.0, DVec3::ZERO, DVec3::ZERO);
    let (mut normal_weighted, mut normal_elastic) = (DVec3::ZERO, DVec3::ZERO);
    for p in points.iter().filter(|p| p.depth_m > 0.0) {
        let (e, f_n) = (elastic(p), normal_of(p));
        let w = if elastic_total > 0.0 {
            e / elastic_total
        } else {
            // Penetrations so small that δⁿ underflows.
            0.0
        };
        rate_sum += w * rate(p);
        centre_weighted += f_n * p.point;
        centre_elastic += w * p.point;
        normal_weighted += f_n * p.normal;
        normal_elastic += w * p.normal;

        let v_n = p.relative_velocity.dot(p.normal);
        let v_t = p.relative_velocity - v_n * p.normal;
        let slip = v_t.length();
        let mut friction = DVec3::ZERO;
        if slip > 0.0 && f_n > 0.0 && law.friction() > 0.0 {
            let dir = v_t / slip;
            let coulomb = law.friction() * f_n * friction_fraction(slip, regularisation_m_s);
            // The bound: this point's share of the force that would stop the slip in one step,
            // so friction can slow a slip to rest but never reverse it.
            let bound = dt.map_or(0.0, |dt| {
                let inv_mass =
                    inverse_mass_along(rb_s, p.point, dir) + inverse_mass_along(rb_o, p.point, dir);
                if inv_mass > 0.0 {
                    (f_n / normal_total) * slip / (inv_mass * dt)
                } else {
                    f64::INFINITY
                }
            });
            friction = -coulomb.min(bound) * dir;
        }
        friction_total += friction;
        // On the other body; the surface's body gets the opposite, at the same point.
        let force = f_n * p.normal + friction;
        accumulate(wrenches, body_o, p.point, force);
        accumulate(wrenches, body_s, p.point, -force);
    }

    let (point, normal) = if normal_total > 0.0 {
        (
            centre_weighted / normal_total,
            normal_weighted.normalize_or_zero(),
        )
    } else {
        (centre_elastic, normal_elastic.normalize_or_zero())
    };
    ContactSample {
        surface,
        other,
        normal_force_n: normal_total,
        friction_force_n: friction_total.length(),
        penetration_m: depth_max,
        penetration_rate_m_s: rate_sum,
        point_world: point.to_array(),
        normal_world: normal.to_array(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rapier3d::math::Vector;
    use rapier3d::prelude::{ColliderBuilder, RigidBodyBuilder};

    fn params_for(dt: f64) -> IntegrationParameters {
        IntegrationParameters {
            dt: dt as f32,
            ..IntegrationParameters::default()
        }
    }

    #[test]
    fn participation_is_one_inside_and_fades_over_the_band() {
        assert_eq!(participation(1e-4, 1e-3), 1.0);
        assert_eq!(participation(0.0, 1e-3), 1.0);
        assert!((participation(-0.5e-3, 1e-3) - 0.5).abs() < 1e-12);
        assert_eq!(participation(-1e-3, 1e-3), 0.0);
        assert_eq!(participation(-2e-3, 1e-3), 0.0);
    }

    #[test]
    fn registration_refuses_rigid_and_bad_materials_and_unknown_colliders() {
        let mut colliders = ColliderSet::new();
        let pad = colliders.insert(ColliderBuilder::cuboid(0.1, 0.1, 0.1));
        let mut contacts = CompliantContacts::new();
        assert_eq!(
            contacts.add_surface(pad, Material::aluminium()),
            Err(ContactError::RigidSurface {
                name: "aluminium".to_string()
            })
        );
        let mut bad = Material::rubber();
        bad.friction = -0.1;
        let err = contacts
            .add_surface(pad, bad)
            .expect_err("negative friction");
        assert!(err.to_string().contains("rubber.friction"), "{err}");
        assert!(contacts
            .install(
                &mut colliders,
                ColliderHandle::invalid(),
                Material::rubber()
            )
            .is_err());
        assert_eq!(contacts.surfaces().count(), 0);
        assert!(colliders[pad].active_hooks().is_empty());

        contacts
            .install(&mut colliders, pad, Material::rubber())
            .expect("compliant");
        assert!(colliders[pad]
            .active_hooks()
            .contains(COMPLIANT_ACTIVE_HOOKS));
        assert_eq!(contacts.material(pad), Some(&Material::rubber()));
        let hooks = contacts.hooks();
        assert!(hooks.is_compliant_pair(ColliderHandle::invalid(), pad));
        assert!(!hooks.is_compliant_pair(ColliderHandle::invalid(), ColliderHandle::invalid()));
        assert_eq!(contacts.remove_surface(pad), Some(Material::rubber()));
        assert!(contacts.set_friction_regularisation_m_s(0.0).is_err());
        assert!(contacts.set_participation_gap_m(f64::NAN).is_err());
    }

    #[test]
    fn impulses_are_equal_and_opposite_and_leave_user_forces_alone() {
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        // Two free bodies at rest overlapping by 1 mm: a pad slab and a ball above it, off centre.
        let pad_body = bodies.insert(RigidBodyBuilder::dynamic());
        let pad = colliders.insert_with_parent(
            ColliderBuilder::cuboid(0.1, 0.01, 0.1).mass(3.0),
            pad_body,
            &mut bodies,
        );
        let ball_body = bodies.insert(RigidBodyBuilder::dynamic().translation(Vector::new(
            0.03,
            0.01 + 0.02 - 1e-3,
            0.0,
        )));
        colliders.insert_with_parent(
            ColliderBuilder::ball(0.02).mass(1.0),
            ball_body,
            &mut bodies,
        );
        let own = Vector::new(0.3, -0.7, 0.1);
        bodies[pad_body].add_force(own, false);

        let mut contacts = CompliantContacts::new();
        contacts
            .install(&mut colliders, pad, Material::rubber())
            .expect("compliant");
        let dt = 1e-3;
        let samples = contacts
            .apply_forces(
                &params_for(dt),
                &mut bodies,
                &colliders,
                &MultibodyJointSet::new(),
            )
            .to_vec();
        assert_eq!(samples.len(), 1);
        let s = samples[0];
        // k·δ = 1e5 · 1e-3, at rest so no damping; along +y out of the pad, under the ball.
        assert!((s.normal_force_n - 100.0).abs() < 0.01, "{s:?}");
        assert!((s.normal_world[1] - 1.0).abs() < 1e-6, "{s:?}");
        assert!((s.point_world[0] - 0.03).abs() < 1e-6, "{s:?}");
        // Momentum kicks: +F·dt on the ball, −F·dt on the pad.
        let p_ball = f64::from(bodies[ball_body].linvel().y) * 1.0;
        let p_pad = f64::from(bodies[pad_body].linvel().y) * 3.0;
        assert!((p_ball - 100.0 * dt).abs() < 1e-5, "{p_ball}");
        assert!((p_ball + p_pad).abs() < 1e-6, "{p_ball} {p_pad}");
        // The ball's force passes through its centre; the pad's is off centre by 0.03 m.
        assert!(bodies[ball_body].angvel().length() < 1e-6);
        assert!(bodies[pad_body].angvel().z < 0.0);
        // The caller's own force is untouched.
        assert_eq!(bodies[pad_body].user_force(), own);
        assert_eq!(bodies[ball_body].user_force(), Vector::ZERO);
    }

    #[test]
    fn two_surfaces_touching_are_one_pair_in_series() {
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let lower_body = bodies.insert(RigidBodyBuilder::fixed());
        let lower = colliders.insert_with_parent(
            ColliderBuilder::cuboid(0.1, 0.01, 0.1),
            lower_body,
            &mut bodies,
        );
        // A ball-ended soft region 2 mm into the pad.
        let upper_body = bodies.insert(RigidBodyBuilder::dynamic().translation(Vector::new(
            0.0,
            0.01 + 0.02 - 2e-3,
            0.0,
        )));
        let upper = colliders.insert_with_parent(
            ColliderBuilder::ball(0.02).mass(1.0),
            upper_body,
            &mut bodies,
        );
        let mut contacts = CompliantContacts::new();
        let soft = Material {
            name: "region".to_string(),
            friction: 0.4,
            ..Material::rubber()
        };
        contacts
            .install(&mut colliders, lower, Material::rubber())
            .expect("compliant");
        contacts
            .install(&mut colliders, upper, soft)
            .expect("compliant");
        let samples = contacts.apply_forces(
            &params_for(1e-3),
            &mut bodies,
            &colliders,
            &MultibodyJointSet::new(),
        );
        assert_eq!(samples.len(), 1, "{samples:?}");
        let s = samples[0];
        assert_eq!((s.surface, s.other), (lower, upper));
        // Two 1e5 N/m layers in series: 5e4 N/m over 2 mm.
        assert!((s.normal_force_n - 100.0).abs() < 0.01, "{s:?}");
    }
}
