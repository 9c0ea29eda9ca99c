//! The registered surfaces, as both the force pass (`compliant.rs`) and rapier's physics hooks
//! (`hooks.rs`) read them; kept apart so that neither of those imports the other.

use super::material::Material;
use rapier3d::geometry::ColliderHandle;

/// A registered surface: its collider and material (shared with
/// [`CompliantHooks`](super::CompliantHooks)).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SurfaceEntry {
    pub(crate) collider: ColliderHandle,
    pub(crate) material: Material,
}
