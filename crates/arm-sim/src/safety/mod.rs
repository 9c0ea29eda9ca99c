//! Collision safety: the ISO/TS 15066:2016 Annex A body model and injury measures.
//!
//! What a strike by the arm would do to a person, so a scenario can be judged against the limits
//! of power-and-force-limited collaborative operation rather than against numbers chosen by eye.
//!
//! - [`body`]: the twelve body regions of ISO/TS 15066 Annex A (permissible quasi-static and
//!   transient forces, effective stiffness and mass), the speed and force of a linear-spring
//!   collision with each, and a compliant contact [`Material`](crate::contact::Material) for each.
//! - [`hic`](mod@hic): the Head Injury Criterion (HIC15, HIC36) of a sampled acceleration pulse.
//!
//! Units: SI throughout (N, N/m, kg, m/s, J, s), except acceleration for HIC, which is in g as
//! the criterion is defined.

pub mod body;
pub mod hic;
pub mod injury;

pub use body::{body_region, BodyRegion, UnknownRegion, BODY_REGIONS};
pub use hic::{hic, hic15, hic36, HicError, HicResult, HIC15_WINDOW_S, HIC36_WINDOW_S};
