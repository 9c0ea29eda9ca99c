//! The compliant contacts of a world: the registry of soft surfaces and, each step, the
//! orchestration of the force pass — broad phase and manifolds (`pairs`), the bodies' motion
//! (`motion`), the implicit midpoint of pairs on multibody links (`held`), the force law on the
//! points (`forces`) — applied to both bodies before rapier steps.
//!
#![doc = include_str!("../../../../docs/contact.md")]

use super::error::ContactError;
use super::forces::{pair_forces, Wrench};
use super::held::{HeldSolver, HeldStep};
use super::hertz::effective_modulus_pa;
use super::hooks::{CompliantHooks, COMPLIANT_ACTIVE_HOOKS};
use super::hunt_crossley::ContactLaw;
use super::material::{Material, MaterialKind};
use super::motion::Motion;
use super::pairs::{admissible, body_of, BroadPhase, ContactPoint, EdgeRadii, PairCache};
use super::surfaces::SurfaceEntry;
use rapier3d::dynamics::{IntegrationParameters, MultibodyJointSet, RigidBodyHandle, RigidBodySet};
use rapier3d::geometry::{ColliderHandle, ColliderSet};
use sea_joint::rapier::solver_substeps;

/// Default width of the band over which a manifold point that lifts off stops counting towards
/// the per-point stiffness `k/N_eff`, m (see the module documentation). Wide against the
/// penetrations of a resting contact on the rubber pad (0.1 mm for 1 kg), so a corner leaving
/// or meeting the pad redistributes the load over about 10 mrad of a 0.1 m box's tilt.
pub const PARTICIPATION_GAP_M: f64 = 1e-3;

/// Default velocity regularisation of Coulomb friction, m/s: the friction force is
/// `μ·F_n·s/√(s² + ε²)` at slip speed `s`, full Coulomb friction (within 0.5 %) above 10 mm/s.
/// Small against the sliding speeds of a strike (0.1–1 m/s), large against the
/// velocity noise of the solver.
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
    /// Colliders that are not surfaces but whose material a Hertzian pair needs (the arm's
    /// links): [`CompliantContacts::set_partner_material`].
    partners: Vec<SurfaceEntry>,
    friction_regularisation_m_s: f64,
    participation_gap_m: f64,
    pairs: Vec<PairCache>,
    broad_phase: BroadPhase,
    points: Vec<ContactPoint>,
    wrenches: Vec<Wrench>,
    /// Bodies that take the contact as a held force instead of an impulse (multibody links).
    force_bodies: Vec<RigidBodyHandle>,
    /// The forces put on those bodies at the last call, to take back at the next.
    held: Vec<Wrench>,
    motion: Motion,
    samples: Vec<ContactSample>,
    unsupported: Vec<(ColliderHandle, ColliderHandle)>,
    held_solver: HeldSolver,
    /// Calls of [`CompliantContacts::apply_forces`] so far.
    calls: u64,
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
            partners: Vec::new(),
            friction_regularisation_m_s: FRICTION_REGULARISATION_M_S,
            participation_gap_m: PARTICIPATION_GAP_M,
            pairs: Vec::new(),
            broad_phase: BroadPhase::default(),
            points: Vec::new(),
            wrenches: Vec::new(),
            force_bodies: Vec::new(),
            held: Vec::new(),
            motion: Motion::default(),
            samples: Vec::new(),
            unsupported: Vec::new(),
            held_solver: HeldSolver::default(),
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

    /// Sets the material of a collider that is not a surface (an arm link, say), for the
    /// Hertzian surfaces it touches: their pair's effective modulus, damping and friction come
    /// from both materials. A collider with no material set meets a Hertzian surface as a rigid
    /// body (infinite modulus, the surface's own damping, friction and edge radius). The material
    /// is validated (fields named `<material name>.<field>`); it does not make the collider a
    /// surface, and the pairs of lumped (non-Hertzian) surfaces ignore it.
    pub fn set_partner_material(
        &mut self,
        collider: ColliderHandle,
        material: Material,
    ) -> Result<(), ContactError> {
        material.validate(&material.name)?;
        match self.partners.iter_mut().find(|s| s.collider == collider) {
            Some(entry) => entry.material = material,
            None => self.partners.push(SurfaceEntry { collider, material }),
        }
        Ok(())
    }

    /// The material set for a non-surface collider ([`CompliantContacts::set_partner_material`]).
    pub fn partner_material(&self, collider: ColliderHandle) -> Option<&Material> {
        self.partners
            .iter()
            .find(|s| s.collider == collider)
            .map(|s| &s.material)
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
        self.motion.forget();
        for p in &mut self.pairs {
            p.history = None;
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
    /// (`sea_joint::rapier::solver_substeps` of it and `bodies`, the count the SEA drive uses)
    /// sets the coordinate the held forces on multibody links are evaluated in; `multibody_joints` gives those links' velocities and mass matrices.
    ///
    /// A pair is considered when: both colliders are enabled and not sensors, they are on
    /// different bodies, at least one body is dynamic, their collision and solver groups allow
    /// it, and their bounding boxes overlap. Joints with contacts disabled are not consulted.
    /// Two registered surfaces touching are one pair (reported with the earlier-registered one
    /// as `surface`), their laws in series.
    ///
    /// Nothing is allocated by this pass once every pair has been met once; parry's manifolds
    /// of a pair it solves by GJK and EPA (a cylinder, a rounded box) allocate EPA's polytope in
    /// each step the shapes are within the participation band (`step_allocations`).
    pub fn apply_forces(
        &mut self,
        params: &IntegrationParameters,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
        multibody_joints: &MultibodyJointSet,
    ) -> &[ContactSample] {
        let dt = params.dt;
        // rapier's sub-steps, counted as the SEA drive counts them.
        let substeps = solver_substeps(params, bodies.iter().map(|(_, rb)| rb));
        self.samples.clear();
        self.wrenches.clear();
        self.unsupported.clear();
        self.calls += 1;
        let dt_valid = dt.is_finite() && dt > 0.0;
        // The poses recorded last call are this call's "before".
        self.motion.begin(dt_valid.then_some(dt));
        // Forget pairs whose colliders are gone (their handles are never reused).
        self.pairs
            .retain(|p| colliders.get(p.surface).is_some() && colliders.get(p.other).is_some());

        let bodies_ref: &RigidBodySet = bodies;
        self.broad_phase.update(colliders, bodies_ref);
        let band = self.participation_gap_m;
        for (si, surface) in self.surfaces.iter().enumerate() {
            let (Some(co_s), Some(pose_s)) = (
                colliders.get(surface.collider),
                self.broad_phase.pose_of(surface.collider),
            ) else {
                continue;
            };
            let body_s = body_of(co_s, bodies_ref);
            for other in self.broad_phase.overlapping(surface.collider, colliders) {
                let (oh, co_o) = (other.handle, other.collider);
                // A pair of two surfaces is handled once, by the earlier-registered one.
                let other_surface = self.surfaces.iter().position(|s| s.collider == oh);
                if other_surface.is_some_and(|oi| oi < si) {
                    continue;
                }
                let body_o = body_of(co_o, bodies_ref);
                if !admissible(co_s, co_o, body_s, body_o) {
                    continue;
                }
                for body in [body_s, body_o].into_iter().flatten() {
                    self.motion.record(body);
                }

                let pair_index = match self
                    .pairs
                    .iter()
                    .position(|p| p.surface == surface.collider && p.other == oh)
                {
                    Some(i) => i,
                    None => {
                        self.pairs.push(PairCache::new(surface.collider, oh));
                        self.pairs.len() - 1
                    }
                };
                let other_material = match other_surface {
                    Some(oi) => Some((&self.surfaces[oi].material, true)),
                    None => self
                        .partners
                        .iter()
                        .find(|p| p.collider == oh)
                        .map(|p| (&p.material, false)),
                };
                let (law, edges) = pair_law(&surface.material, other_material);
                let cache = &mut self.pairs[pair_index];
                if cache
                    .points(
                        (co_s, &pose_s),
                        (co_o, &other.pose),
                        (body_s, body_o),
                        band,
                        edges,
                        &self.motion,
                        &mut self.points,
                    )
                    .is_err()
                {
                    self.unsupported.push((surface.collider, oh));
                    continue;
                }
                if !self.points.iter().any(|p| p.depth_m > 0.0) {
                    cache.history = None;
                    continue;
                }
                // A held force acts over the whole coming step: evaluate the law at the
                // penetration and rate of the middle of the step (`super::held`).
                let held = [body_s, body_o]
                    .iter()
                    .any(|b| b.is_some_and(|(_, h)| self.force_bodies.contains(&h)));
                if held && dt_valid {
                    self.held_solver.apply(
                        &mut self.points,
                        &mut cache.history,
                        &HeldStep {
                            call: self.calls,
                            law: &law,
                            force_bodies: &self.force_bodies,
                            band_m: band,
                            dt,
                            substeps,
                            multibody_joints,
                            bodies: bodies_ref,
                            pair: [body_s, body_o],
                        },
                    );
                } else {
                    cache.history = None;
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
                rb.add_force(-w.force, false);
                rb.add_torque(-w.torque, false);
            }
        }
        if dt_valid {
            for w in &self.wrenches {
                let Some(rb) = bodies.get_mut(w.body) else {
                    continue;
                };
                if self.force_bodies.contains(&w.body) {
                    rb.add_force(w.force, true);
                    rb.add_torque(w.torque, true);
                    self.held.push(Wrench {
                        body: w.body,
                        force: w.force,
                        torque: w.torque,
                    });
                } else {
                    rb.apply_impulse(w.force * dt, true);
                    rb.apply_torque_impulse(w.torque * dt, true);
                }
            }
        }
        &self.samples
    }
}

/// The law of a pair from the surface's material and the other collider's (`true` when that one
/// is a registered surface too, `None` when unknown), with the two sides' edge radii when the law
/// is Hertzian:
/// - a Hertzian surface against a Hertzian or a rigid material, or an unknown one (rigid):
///   Hertz's law of the pair (`E*` from both, a rigid side contributing nothing to the
///   compliance), the mean of the two damping and friction values (the surface's own against an
///   unknown side), the unknown or rigid side's edges taken as the surface's;
/// - a Hertzian surface against a lumped compliant material: the lumped one's law alone (the
///   metal takes a negligible share of the penetration next to rubber or tissue);
/// - a lumped surface against another lumped surface: the two in series;
/// - a lumped surface against anything else: its own law.
fn pair_law(
    surface: &Material,
    other: Option<(&Material, bool)>,
) -> (ContactLaw, Option<EdgeRadii>) {
    let lumped = |m: &Material| m.kind == MaterialKind::Compliant && m.elastic.is_none();
    let Some(elastic) = surface.elastic else {
        return match other {
            Some((o, true)) if lumped(o) => (ContactLaw::series(surface, o), None),
            _ => (ContactLaw::single(surface), None),
        };
    };
    match other {
        Some((o, _)) if lumped(o) => (ContactLaw::single(o), None),
        Some((o, _)) => {
            let other_elastic = o.elastic;
            let e_star = effective_modulus_pa(&elastic, other_elastic.as_ref());
            let damping = if other_elastic.is_some() {
                0.5 * (surface.damping + o.damping)
            } else {
                surface.damping
            };
            let friction = 0.5 * (surface.friction + o.friction);
            let edge_o = other_elastic.map_or(elastic.edge_radius_m, |e| e.edge_radius_m);
            (
                ContactLaw::hertz(e_star, damping, friction),
                Some((elastic.edge_radius_m, edge_o)),
            )
        }
        None => (
            ContactLaw::hertz(
                effective_modulus_pa(&elastic, None),
                surface.damping,
                surface.friction,
            ),
            Some((elastic.edge_radius_m, elastic.edge_radius_m)),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rapier3d::math::Vector;
    use rapier3d::prelude::{ColliderBuilder, RigidBodyBuilder};

    fn params_for(dt: f64) -> IntegrationParameters {
        IntegrationParameters {
            dt,
            ..IntegrationParameters::default()
        }
    }

    #[test]
    fn registration_refuses_rigid_and_bad_materials_and_unknown_colliders() {
        let mut colliders = ColliderSet::new();
        let pad = colliders.insert(ColliderBuilder::cuboid(0.1, 0.1, 0.1));
        let mut contacts = CompliantContacts::new();
        assert_eq!(
            contacts.add_surface(pad, Material::aluminium_rigid()),
            Err(ContactError::RigidSurface {
                name: "aluminium_rigid".to_string()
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
        let p_ball = bodies[ball_body].linvel().y * 1.0;
        let p_pad = bodies[pad_body].linvel().y * 3.0;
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
    fn pair_laws_follow_both_materials() {
        let (al, steel, rubber) = (Material::aluminium(), Material::steel(), Material::rubber());
        let (ea, es) = (al.elastic.expect("hertz"), steel.elastic.expect("hertz"));
        // Hertz against Hertz: E* of both, mean damping and friction, both edge radii.
        let (law, edges) = pair_law(&al, Some((&steel, false)));
        assert!(law.per_point());
        assert_eq!(edges, Some((ea.edge_radius_m, es.edge_radius_m)));
        let e_star = 1.0 / ((1.0 - 0.33f64.powi(2)) / 68.9e9 + (1.0 - 0.29f64.powi(2)) / 200e9);
        // (4/3)·E*·δ^1.5 at δ = 1e-5 (the point's √R multiplies it later).
        let expected = 4.0 / 3.0 * e_star * 1e-5f64.powf(1.5);
        assert!((law.elastic_force_n(1e-5) - expected).abs() < 1e-9 * expected);
        assert!((law.alpha_s_per_m(1e-5) - 0.5 * (al.damping + steel.damping)).abs() < 1e-12);
        assert!((law.friction() - 0.6).abs() < 1e-12);
        // Against a rigid or unknown partner: E* of the surface alone, its own damping.
        for other in [Some((&Material::aluminium_rigid(), false)), None] {
            let (law, edges) = pair_law(&al, other);
            let e_alone = 68.9e9 / (1.0 - 0.33f64.powi(2));
            let expected = 4.0 / 3.0 * e_alone * 1e-5f64.powf(1.5);
            assert!((law.elastic_force_n(1e-5) - expected).abs() < 1e-9 * expected);
            assert_eq!(law.alpha_s_per_m(1e-5), al.damping);
            assert_eq!(edges, Some((ea.edge_radius_m, ea.edge_radius_m)));
        }
        // Hertz against rubber, either way round: the rubber's lumped law alone.
        for (a, b) in [(&al, &rubber), (&rubber, &al)] {
            let (law, edges) = pair_law(a, Some((b, true)));
            assert!(!law.per_point());
            assert_eq!(edges, None);
            assert_eq!(law, ContactLaw::single(&rubber));
        }
        // Rubber against rubber: in series, as before.
        let (law, _) = pair_law(&rubber, Some((&rubber, true)));
        assert_eq!(law, ContactLaw::series(&rubber, &rubber));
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
