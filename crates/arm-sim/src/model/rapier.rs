//! Inserting an [`ArmModel`] into rapier's sets, with `rapier3d-urdf`'s multibody joints.

use super::error::ModelError;
use super::math::symmetric_eigen;
use super::urdf::check_structure;
use super::{ArmHandles, ArmModel, LinkSpec};
use rapier3d::dynamics::{MassProperties, MultibodyJointSet, RigidBodySet};
use rapier3d::geometry::ColliderSet;
use rapier3d::math::{Matrix, Pose, Rotation, Vector};
use rapier3d_urdf::{UrdfLoaderOptions, UrdfMultibodyOptions, UrdfRobot};
use std::path::Path;

impl ArmModel {
    /// Inserts the arm into rapier's sets with its base link fixed at `base_pose` (the pose of the
    /// base link's frame in the world), through `rapier3d-urdf`'s
    /// `insert_using_multibody_joints`: one multibody in reduced coordinates, every joint at 0.
    ///
    /// - Every link becomes a rigid body with the mass, centre of mass and inertia tensor of its
    ///   [`LinkSpec`], set here rather than by `rapier3d-urdf`, which ignores the
    ///   rotation of `<inertial><origin>` and diagonalises the tensor with glam's closed-form solver
    ///   (found with rapier's `f32` build), which mis-assigns the principal axes of small, nearly symmetric tensors. The base link's body
    ///   is fixed.
    /// - Every `<collision>` element becomes a collider, with rapier's default friction (0.5) and
    ///   restitution (0). A link's first collider carries the link's mass properties (so rapier
    ///   derives the body's from it without re-diagonalising); any further collider has density
    ///   0. Contacts between the arm's own links are off (the hubs overlap the tubes at the
    ///   joints); contacts with anything else are on. A collider a scenario adds to an arm body
    ///   later should have density 0 too, and then rapier sums mass properties with its closed-form
    ///   solver again (see `link_mass_properties` in this file).
    /// - Joint limits become rapier joint limits. Joints have no motors, damping or friction: the
    ///   series elastic actuators supply every joint torque.
    ///
    /// The bodies' mass properties are up to date on return (no physics step needed). On `Err`
    /// the sets may hold part of the arm; that cannot happen for a model that `load` accepted.
    pub fn insert(
        &self,
        bodies: &mut RigidBodySet,
        colliders: &mut ColliderSet,
        multibody_joints: &mut MultibodyJointSet,
        base_pose: Pose,
    ) -> Result<ArmHandles, ModelError> {
        let options = UrdfLoaderOptions {
            create_colliders_from_collision_shapes: true,
            create_colliders_from_visual_shapes: false,
            // Set below from the LinkSpecs instead.
            apply_imported_mass_props: false,
            enable_joint_collisions: false,
            make_roots_fixed: true,
            shift: base_pose,
            ..UrdfLoaderOptions::default()
        };
        // `robot` is a public field: check again that rapier3d-urdf can take it without panicking.
        check_structure(&self.urdf_path, &self.robot)?;
        let mesh_dir = self.urdf_path.parent().unwrap_or(Path::new("."));
        let mut robot = UrdfRobot::from_robot(&self.robot, options, mesh_dir);

        let link_names: Vec<String> = robot
            .links
            .iter()
            .map(|l| self.robot.links[l.urdf_link_index].name.clone())
            .collect();
        let joint_names: Vec<String> = robot
            .joints
            .iter()
            .map(|j| self.robot.joints[j.urdf_joint_index].name.clone())
            .collect();

        for (link, name) in robot.links.iter_mut().zip(&link_names) {
            let Some(spec) = self.link(name) else {
                return Err(ModelError::InvalidStructure {
                    path: self.urdf_path.clone(),
                    message: format!("link `{name}` has no LinkSpec"),
                });
            };
            let mprops = link_mass_properties(spec);
            match link.colliders.first_mut() {
                // Carried by the link's first collider, in that collider's frame: rapier then
                // builds the body's mass properties from it by a plain change of frame. Set as
                // the body's "additional" mass properties instead, they would be summed with the
                // colliders' zero masses, and rapier re-diagonalises every such sum with the closed-form
                // solver described at `link_mass_properties`.
                Some(first) => {
                    let to_collider = first.collider.position().inverse();
                    first.collider.set_mass_properties(
                        MassProperties::with_principal_inertia_frame(
                            to_collider * mprops.local_com,
                            mprops.mass(),
                            mprops.principal_inertia(),
                            to_collider.rotation * mprops.principal_inertia_local_frame,
                        ),
                    );
                }
                None => link.body.set_additional_mass_properties(mprops, false),
            }
        }

        let handles = robot.insert_using_multibody_joints(
            bodies,
            colliders,
            multibody_joints,
            UrdfMultibodyOptions::DISABLE_SELF_CONTACTS,
        );

        let mut out = ArmHandles {
            links: Vec::with_capacity(handles.links.len()),
            joints: Vec::with_capacity(handles.joints.len()),
            colliders: Vec::new(),
        };
        for (link, name) in handles.links.iter().zip(&link_names) {
            if let Some(body) = bodies.get_mut(link.body) {
                body.recompute_mass_properties_from_colliders(colliders);
            }
            out.links.push((name.clone(), link.body));
            out.colliders
                .extend(link.colliders.iter().map(|c| (name.clone(), c.handle)));
        }
        for (joint, name) in handles.joints.iter().zip(&joint_names) {
            let Some(handle) = joint.joint else {
                return Err(ModelError::Insert {
                    joint: name.clone(),
                    reason: "rapier refused it (it would close a kinematic loop, or join two \
                             fixed bodies)"
                        .to_string(),
                });
            };
            out.joints.push((name.clone(), handle));
        }
        Ok(out)
    }
}

/// The mass properties of `spec` in rapier's form, in the link frame.
///
/// The tensor is diagonalised here, in f64. `MassProperties::with_inertia_matrix` (which
/// `rapier3d-urdf` uses) diagonalises with glam's closed-form solver, whose eigenvector step (in `f32`, the build this
/// was found with)
/// gives up below an absolute threshold (a squared cross product under 1e-20): a tensor whose
/// smallest principal moment is single and lies within about 1e-5 kg·m² of the other two (a
/// small hub, say diag(5.25e-5, 5.25e-5, 4.5e-5)) comes back with its moments on the wrong
/// axes.
fn link_mass_properties(spec: &LinkSpec) -> MassProperties {
    let (moments, axes) = symmetric_eigen(&spec.inertia_kg_m2);
    let principal = Vector::new(
        moments[0].max(0.0),
        moments[1].max(0.0),
        moments[2].max(0.0),
    );
    let column = |c: usize| Vector::new(axes[0][c], axes[1][c], axes[2][c]);
    let frame =
        Rotation::from_mat3(&Matrix::from_cols(column(0), column(1), column(2))).normalize();
    let com = Vector::new(spec.com[0], spec.com[1], spec.com[2]);
    MassProperties::with_principal_inertia_frame(com, spec.mass_kg, principal, frame)
}
