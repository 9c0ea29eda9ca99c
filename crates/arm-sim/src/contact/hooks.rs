//! The physics hook that keeps rapier's rigid solver away from compliant surfaces.
//!
//! Rapier's contact softness is one global setting, so a soft pad cannot be expressed through it.
//! Instead every pair that involves a registered compliant surface is filtered out of rapier's
//! narrow phase ([`PhysicsHooks::filter_contact_pair`] returning `None`: no manifold, no solver
//! contact, no impulse), and [`CompliantContacts::apply_forces`](super::CompliantContacts::apply_forces)
//! applies the Hunt–Crossley force in its place. Rapier only calls the filter for pairs where at
//! least one collider carries [`ActiveHooks::FILTER_CONTACT_PAIRS`]
//! ([`COMPLIANT_ACTIVE_HOOKS`]), which is why the surfaces must carry it.
//!
//! Returning `None` rather than `Some(SolverFlags::empty())` also spares rapier computing
//! manifolds nobody reads (the project recomputes the geometry at the current poses anyway); the
//! cost is that rapier emits no collision events for compliant pairs.

use super::surfaces::SurfaceEntry;
use rapier3d::geometry::{ColliderHandle, SolverFlags};
use rapier3d::pipeline::{ActiveHooks, PairFilterContext, PhysicsHooks};

/// The hook flags a compliant surface's collider must carry, so that rapier asks
/// [`CompliantHooks`] about its pairs: set them with `ColliderBuilder::active_hooks` or
/// `Collider::set_active_hooks`, or let
/// [`CompliantContacts::install`](super::CompliantContacts::install) do it.
pub const COMPLIANT_ACTIVE_HOOKS: ActiveHooks = ActiveHooks::FILTER_CONTACT_PAIRS;

/// Rapier physics hooks that drop every contact pair involving a registered compliant surface
/// and leave every other pair as rapier would solve it. Borrowed from
/// [`CompliantContacts::hooks`](super::CompliantContacts::hooks) and passed to
/// `PhysicsPipeline::step`.
///
/// To combine with hooks of your own, call [`CompliantHooks::is_compliant_pair`] from them.
#[derive(Debug, Clone, Copy)]
pub struct CompliantHooks<'a> {
    surfaces: &'a [SurfaceEntry],
}

impl<'a> CompliantHooks<'a> {
    pub(crate) fn new(surfaces: &'a [SurfaceEntry]) -> Self {
        Self { surfaces }
    }

    /// Whether either collider is a registered compliant surface (so rapier must not solve the
    /// pair).
    pub fn is_compliant_pair(&self, collider1: ColliderHandle, collider2: ColliderHandle) -> bool {
        self.surfaces
            .iter()
            .any(|s| s.collider == collider1 || s.collider == collider2)
    }
}

impl PhysicsHooks for CompliantHooks<'_> {
    fn filter_contact_pair(&self, context: &PairFilterContext) -> Option<SolverFlags> {
        if self.is_compliant_pair(context.collider1, context.collider2) {
            None
        } else {
            // Rapier's default for a pair it solves (what it would do without the hook).
            Some(SolverFlags::COMPUTE_RIGID_IMPULSES)
        }
    }
}
