//! Which colliders touch a compliant surface this step, and where: a sweep-and-prune broad phase
//! over the colliders' bounding boxes at the current poses, the pair filters rapier would apply,
//! and parry's contact manifolds turned into the pair's points.
//!
//! The broad phase is the project's own, not rapier's: rapier's pairs date from the previous
//! step's collision detection (and there are none before the first step), while the forces are
//! computed from the poses the coming step starts from. Bounding boxes are computed once per
//! collider per step and sorted along `x`; each surface then meets only the colliders whose
//! `x` interval overlaps its own, in collider order, so the pairs and their order (which the
//! force sums follow) are those an all-pairs search would find.
//!
//! The geometry is recomputed every step with parry's contact manifolds rather than the single
//! deepest point (`parry::query::contact`): a flat face resting on a pad touches it along a
//! patch, and forcing it at one corner would tip the body (see `docs/contact.md`).

use super::motion::Motion;
use rapier3d::dynamics::{RigidBody, RigidBodyHandle, RigidBodySet};
use rapier3d::geometry::{Collider, ColliderHandle, ColliderSet};
use rapier3d::glamx::DVec3;
use rapier3d::math::Pose;
use rapier3d::parry::bounding_volume::{Aabb, BoundingVolume};
use rapier3d::parry::query::{
    ContactManifold, ContactManifoldsWorkspace, DefaultQueryDispatcher, PersistentQueryDispatcher,
};
use rapier3d::parry::shape::Shape;
use rapier3d::parry::utils::PoseOpt;
use sea_joint::coupling::OtherForces;

/// One manifold point of the pair being processed (penetrating, or within the participation
/// band), f64, world frame.
#[derive(Debug, Clone, Copy)]
pub(super) struct ContactPoint {
    pub(super) point: DVec3,
    pub(super) normal: DVec3,
    /// Penetration, m: positive when penetrating, negative for a gap.
    pub(super) depth_m: f64,
    /// Velocity of the other collider's material point relative to the surface's, m/s.
    pub(super) relative_velocity: DVec3,
    /// The point's factor on its law's stiffness: `√R` (m^½) of its Hertzian contact, `R` the
    /// effective radius of the two shapes there; 1 for a lumped law.
    pub(super) stiffness_factor: f64,
}

/// The edge radii (m) of a Hertzian pair's two sides, surface first: what their corners and
/// edges are taken to be rounded to (see [`super::hertz::local_radius_m`]).
pub(super) type EdgeRadii = (f64, f64);

/// The subshape a manifold's points are expressed in: the shape itself, or the part of a
/// compound.
fn subshape(shape: &dyn Shape, index: u32) -> &dyn Shape {
    match shape.as_compound() {
        Some(c) => c
            .shapes()
            .get(index as usize)
            .map_or(shape, |(_, part)| part.as_ref()),
        None => shape,
    }
}

/// `√R` of a Hertzian point from the two shapes' local radii at their points (in their own
/// frames). A point flat on both sides, which Hertz's theory does not cover (a box's clipped
/// face-to-face contact has a corner or an edge at every point, so it only arises at the
/// classification's margin), takes the larger edge radius.
fn hertz_factor(
    (shape_s, p_s): (&dyn Shape, DVec3),
    (shape_o, p_o): (&dyn Shape, DVec3),
    (edge_s, edge_o): EdgeRadii,
) -> f64 {
    let r = super::hertz::effective_radius_m(
        super::hertz::local_radius_m(shape_s, p_s, edge_s),
        super::hertz::local_radius_m(shape_o, p_o, edge_o),
    );
    if r.is_finite() {
        r.sqrt()
    } else {
        edge_s.max(edge_o).sqrt()
    }
}

/// A body and its handle, as the pair's two sides are passed around (`None`: no parent body).
pub(super) type BodyRef<'a> = Option<(&'a RigidBody, RigidBodyHandle)>;

/// One enabled, non-sensor collider this step: its pose and bounding box.
#[derive(Debug, Clone, Copy)]
struct Entry {
    /// Position in `ColliderSet::iter` order, which the pairs are visited in.
    order: usize,
    handle: ColliderHandle,
    pose: Pose,
    aabb: Aabb,
}

/// The broad phase: every enabled collider's bounding box at the current poses, sorted by its
/// lower `x` bound. Buffers are reused from step to step.
#[derive(Debug, Clone, Default)]
pub(super) struct BroadPhase {
    entries: Vec<Entry>,
    candidates: Vec<usize>,
}

/// A collider met by a surface in the broad phase: its handle, the collider and its world pose.
pub(super) struct Candidate<'a> {
    pub(super) handle: ColliderHandle,
    pub(super) collider: &'a Collider,
    pub(super) pose: Pose,
}

impl BroadPhase {
    /// Computes every enabled, non-sensor collider's pose and bounding box.
    pub(super) fn update(&mut self, colliders: &ColliderSet, bodies: &RigidBodySet) {
        self.entries.clear();
        for (order, (handle, co)) in colliders.iter().enumerate() {
            if !co.is_enabled() || co.is_sensor() {
                continue;
            }
            let pose = world_pose(co, bodies);
            let aabb = co.shape().compute_aabb(&pose);
            self.entries.push(Entry {
                order,
                handle,
                pose,
                aabb,
            });
        }
        self.entries
            .sort_unstable_by(|a, b| a.aabb.mins.x.total_cmp(&b.aabb.mins.x));
    }

    /// The surface's world pose this step, `None` when it is missing, disabled or a sensor.
    pub(super) fn pose_of(&self, surface: ColliderHandle) -> Option<Pose> {
        self.entries
            .iter()
            .find(|e| e.handle == surface)
            .map(|e| e.pose)
    }

    /// The colliders whose bounding boxes overlap `surface`'s, in collider order (the surface
    /// itself left out). Empty when the surface is missing, disabled or a sensor.
    pub(super) fn overlapping<'a>(
        &'a mut self,
        surface: ColliderHandle,
        colliders: &'a ColliderSet,
    ) -> impl Iterator<Item = Candidate<'a>> + 'a {
        self.candidates.clear();
        if let Some(s) = self.entries.iter().find(|e| e.handle == surface).copied() {
            // Sorted by lower x bound: everything past the surface's upper x bound is clear of it.
            let end = self
                .entries
                .partition_point(|e| e.aabb.mins.x <= s.aabb.maxs.x);
            self.candidates.extend(
                self.entries[..end]
                    .iter()
                    .enumerate()
                    .filter(|(_, e)| e.handle != surface && e.aabb.intersects(&s.aabb))
                    .map(|(i, _)| i),
            );
            let entries = &self.entries;
            self.candidates.sort_unstable_by_key(|&i| entries[i].order);
        }
        let entries = &self.entries;
        self.candidates.iter().filter_map(move |&i| {
            let e = &entries[i];
            colliders.get(e.handle).map(|collider| Candidate {
                handle: e.handle,
                collider,
                pose: e.pose,
            })
        })
    }
}

/// Whether rapier would let the two colliders touch: different bodies, at least one of them
/// dynamic, and collision and solver groups that allow it (joints with contacts disabled are not
/// consulted).
pub(super) fn admissible(a: &Collider, b: &Collider, body_a: BodyRef, body_b: BodyRef) -> bool {
    if a.parent().is_some() && a.parent() == b.parent() {
        return false;
    }
    if !body_a.is_some_and(|(rb, _)| rb.is_dynamic())
        && !body_b.is_some_and(|(rb, _)| rb.is_dynamic())
    {
        return false;
    }
    a.collision_groups().test(b.collision_groups()) && a.solver_groups().test(b.solver_groups())
}

/// The collider's parent body and its handle, when it has one in `bodies`.
pub(super) fn body_of<'a>(co: &Collider, bodies: &'a RigidBodySet) -> BodyRef<'a> {
    co.parent().and_then(|h| bodies.get(h).map(|rb| (rb, h)))
}

/// Parry's persistent contact state for one (surface, other) pair, kept across steps so that
/// composite shapes (meshes) reuse their workspace and no pair reallocates once warmed up.
pub(super) struct PairCache {
    pub(super) surface: ColliderHandle,
    pub(super) other: ColliderHandle,
    manifolds: Vec<ContactManifold<(), ()>>,
    workspace: Option<ContactManifoldsWorkspace>,
    /// For a held pair (`super::held`): the number of the force pass it last stepped in, and
    /// the other forces' velocity change at its centre learnt from that step.
    pub(super) history: Option<(u64, OtherForces)>,
}

impl PairCache {
    /// A pair met for the first time.
    pub(super) fn new(surface: ColliderHandle, other: ColliderHandle) -> Self {
        Self {
            surface,
            other,
            manifolds: Vec::new(),
            workspace: None,
            history: None,
        }
    }

    /// Replaces `points` with the pair's manifold points up to `band_m` apart (they carry no
    /// force while apart but count towards the per-point stiffness), with their velocities
    /// from `motion`; `edges` for a Hertzian pair, whose points then carry their `√R`.
    /// `Err(())` when parry cannot compute manifolds for the two shapes.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn points(
        &mut self,
        (shape_s, pose_s): (&Collider, &Pose),
        (shape_o, pose_o): (&Collider, &Pose),
        (body_s, body_o): (BodyRef, BodyRef),
        band_m: f64,
        edges: Option<EdgeRadii>,
        motion: &Motion,
        points: &mut Vec<ContactPoint>,
    ) -> Result<(), ()> {
        let pos12 = pose_s.inv_mul(pose_o);
        DefaultQueryDispatcher
            .contact_manifolds(
                &pos12,
                shape_s.shape(),
                shape_o.shape(),
                band_m,
                &mut self.manifolds,
                &mut self.workspace,
            )
            .map_err(|_| ())?;
        points.clear();
        for m in &self.manifolds {
            let world1 = m.subshape_pos1().prepend_to(pose_s);
            let world2 = m.subshape_pos2().prepend_to(pose_o);
            let normal = (world1.rotation * m.local_n1).normalize_or_zero();
            if normal == DVec3::ZERO {
                continue;
            }
            let (sub_s, sub_o) = (
                subshape(shape_s.shape(), m.subshape1),
                subshape(shape_o.shape(), m.subshape2),
            );
            for c in m.points.iter().filter(|c| c.dist < band_m) {
                let p1 = world1 * c.local_p1;
                let p2 = world2 * c.local_p2;
                // Midway between the two surfaces' points: the same point of application on
                // both bodies, so the pair exerts no net torque.
                let point = 0.5 * (p1 + p2);
                points.push(ContactPoint {
                    point,
                    normal,
                    depth_m: -c.dist,
                    relative_velocity: motion.velocity_at(body_o, point)
                        - motion.velocity_at(body_s, point),
                    stiffness_factor: edges.map_or(1.0, |edges| {
                        hertz_factor((sub_s, c.local_p1), (sub_o, c.local_p2), edges)
                    }),
                });
            }
        }
        Ok(())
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
