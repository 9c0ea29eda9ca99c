//! Contact between the arm and what it strikes: hard surfaces (metals, polymers) by Hertz's
//! elastic contact and soft ones (a rubber pad, human body regions: a lumped stiffness and a
//! damping) through forces the project computes, and `aluminium_rigid` through rapier's own
//! contact solver.
//!
//! Rapier's contact softness is a single global setting, so a soft surface cannot be expressed
//! through it. For each collider registered as a compliant surface:
//! - [`CompliantHooks`] (a rapier `PhysicsHooks`) drops every contact pair involving it from
//!   rapier's narrow phase, so the rigid solver never pushes it;
//! - [`CompliantContacts::apply_forces`], called before each rapier step, recomputes the contact
//!   geometry from the current poses (parry contact manifolds: penetration, normal, points),
//!   evaluates the Hunt–Crossley normal force `F = k·δⁿ·(1 + (3/2)·α·δ̇)` clamped at zero (no
//!   adhesion) and regularised Coulomb friction, and gives both bodies the equal and opposite
//!   impulses `F·dt`; rapier's step then moves them (a symplectic Euler step for the contact).
//!
//! Pairs with no compliant surface are rapier's as before; [`rigid_contact_force`] reads back
//! the force of those contacts so hard strikes are reported in newtons too.
//!
//! Units: SI throughout, in `f64` (the workspace uses rapier's `f64` build, `rapier3d-f64`).
//!
//! - [`material`](mod@material): [`Material`] and the named materials (aluminium, steel, nylon,
//!   ABS, aluminium_rigid, rubber), their
//!   sources and their registry ([`MATERIAL_NAMES`]).
//! - [`hunt_crossley`]: the force laws on their own, and the damping for a restitution.
//! - [`hertz`]: Hertz's elastic contact: a pair's effective modulus and radius, its stiffness,
//!   the shapes' local radii, the closed forms of an impact.
//! - [`hooks`]: the rapier hook.
//! - [`compliant`]: the registry and the per-step force pass ([`CompliantContacts`]), which
//!   orchestrates:
//!   - `pairs`: the broad phase, rapier's pair filters and parry's manifolds as contact points;
//!   - `motion`: the bodies' velocities from their displacement over the last step;
//!   - `held`: the implicit midpoint of a pair on a multibody link (with `implicit`, its solve,
//!     and `link_mass`, the link's inverse effective masses);
//!   - `forces`: the force law on the points and the wrenches on both bodies.
//! - `surfaces`: the registered surfaces, shared by the force pass and the hooks.
//! - [`rigid_force`]: rapier's rigid contact force on a collider.
//! - [`world`]: a minimal world stepping both in the right order.

pub mod compliant;
pub mod error;
mod forces;
mod held;
pub mod hertz;
pub mod hooks;
pub mod hunt_crossley;
mod implicit;
mod link_mass;
pub mod material;
mod motion;
mod pairs;
pub mod rigid_force;
mod surfaces;
pub mod world;

pub use compliant::{
    CompliantContacts, ContactSample, FRICTION_REGULARISATION_M_S, PARTICIPATION_GAP_M,
};
pub use error::ContactError;
pub use hooks::{CompliantHooks, COMPLIANT_ACTIVE_HOOKS};
pub use material::{material, Elastic, Material, MaterialKind, MATERIAL_NAMES};
pub use rigid_force::{rigid_contact_force, RigidContactForce};
pub use world::ContactWorld;
