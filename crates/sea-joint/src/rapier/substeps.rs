//! How many sub-steps rapier's solver divides a step into: the one rule everything that holds
//! a force over rapier's sub-steps reads its sub-step `h = dt/N` from — the SEA drive's coupling
//! (`super::step`) and arm-sim's held contacts on multibody links. The rule is on
//! [`solver_substeps`].

use rapier3d::dynamics::{IntegrationParameters, RigidBody};

/// The number of sub-steps rapier's solver will take for a multibody in a scene of `bodies`
/// (pass every body of the `RigidBodySet`): `num_solver_iterations` (at least 1) plus the
/// largest `additional_solver_iterations` of a body that is neither fixed nor asleep.
///
/// rapier 0.36 takes `num_solver_iterations` sub-steps plus the largest extra of the bodies
/// solved together. Its solve groups are the awake island's connected components, but a scene
/// with multibodies is solved as one group at the largest count of any of them
/// (`staged_island_solver/init.rs`), so the rule takes the largest over the bodies in the awake
/// island: those neither fixed nor asleep (kinematic bodies form groups of their own). Test:
/// `rapier_energy`, a free body elsewhere asking for four more sub-steps keeps the drive
/// energy-consistent, and told the four of the link alone it blows up; a body asleep does not
/// count (rapier leaves it out, and counting it blew the same test up once the body fell
/// asleep).
///
/// The SEA drive and arm-sim's contacts both count at the start of the step, before rapier's: a
/// sleeping body with extra iterations that the contact forces wake in between is counted by the
/// drive (which runs after them) and not by the contacts, for that one step.
pub fn solver_substeps<'a>(
    params: &IntegrationParameters,
    bodies: impl IntoIterator<Item = &'a RigidBody>,
) -> usize {
    let extra = bodies
        .into_iter()
        .filter(|rb| !rb.is_fixed() && !rb.is_sleeping())
        .map(RigidBody::additional_solver_iterations)
        .max()
        .unwrap_or(0);
    params.num_solver_iterations.max(1) + extra
}

#[cfg(test)]
mod tests {
    use super::*;
    use rapier3d::dynamics::{RigidBodyBuilder, RigidBodySet};

    #[test]
    fn the_largest_extra_of_an_awake_body_that_is_not_fixed() {
        let mut bodies = RigidBodySet::new();
        let params = IntegrationParameters::default();
        assert_eq!(solver_substeps(&params, bodies.iter().map(|(_, rb)| rb)), 4);
        bodies.insert(RigidBodyBuilder::fixed().additional_solver_iterations(9));
        bodies.insert(RigidBodyBuilder::dynamic().additional_solver_iterations(2));
        assert_eq!(solver_substeps(&params, bodies.iter().map(|(_, rb)| rb)), 6);
        bodies.insert(RigidBodyBuilder::kinematic_velocity_based().additional_solver_iterations(3));
        bodies.insert(
            RigidBodyBuilder::dynamic()
                .sleeping(true)
                .additional_solver_iterations(9),
        );
        assert_eq!(solver_substeps(&params, bodies.iter().map(|(_, rb)| rb)), 7);
        let none = IntegrationParameters {
            num_solver_iterations: 0,
            ..params
        };
        assert_eq!(solver_substeps(&none, []), 1);
    }
}
