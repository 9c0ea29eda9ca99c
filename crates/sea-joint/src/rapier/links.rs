//! Reading a multibody's links: which DOF an axis is, and whether the links can be driven.

use super::RapierAdapterError;
use rapier3d::dynamics::{JointAxis, Multibody, MultibodyJointHandle, MultibodyLink, RigidBodySet};
use rapier3d::math::Vector;

/// The free angular DOFs of a joint from its locked-axes bits: how many, and the first as
/// `(spatial axis index, index among the joint's free DOFs)`.
pub(super) fn free_angular(locked_bits: u8) -> (u32, Option<(usize, usize)>) {
    let is_free = |i: usize| locked_bits & (1 << i) == 0;
    let free_lin = (0..3).filter(|&i| is_free(i)).count();
    let count = (3..6).filter(|&i| is_free(i)).count() as u32;
    let first = (3..6).find(|&i| is_free(i)).map(|a| (a, free_lin));
    (count, first)
}

pub(super) fn unit_axis(index: usize) -> Vector {
    match index {
        0 => Vector::X,
        1 => Vector::Y,
        _ => Vector::Z,
    }
}

/// Checks that every link body of `mb` exists and that non-root ones are dynamic, which
/// `Multibody::forward_kinematics` assumes (it panics otherwise).
pub(super) fn check_link_bodies(
    mb: &Multibody,
    bodies: &RigidBodySet,
    name: &str,
) -> Result<(), RapierAdapterError> {
    for link in mb.links() {
        let body = link.rigid_body_handle();
        match bodies.get(body) {
            None => {
                return Err(RapierAdapterError::BadLinkBody {
                    name: name.to_string(),
                    body,
                    problem: "missing from the RigidBodySet",
                })
            }
            Some(rb) if !link.is_root() && !rb.is_dynamic() => {
                return Err(RapierAdapterError::BadLinkBody {
                    name: name.to_string(),
                    body,
                    problem: "not dynamic",
                })
            }
            Some(_) => {}
        }
    }
    Ok(())
}

/// The DOF of `link`'s joint that `axis` drives, as an index among the joint's free DOFs:
/// `axis` must be the joint's one free angular DOF. The check `attach` and every step make.
pub(super) fn revolute_dof(
    link: &MultibodyLink,
    axis: JointAxis,
    name: &str,
    handle: MultibodyJointHandle,
) -> Result<usize, RapierAdapterError> {
    let axis_index = axis as usize;
    let locked = link.joint().data.locked_axes.bits();
    if axis_index < 3 || locked & (1 << axis_index) != 0 {
        return Err(RapierAdapterError::NotFreeAngular {
            name: name.to_string(),
            handle,
            axis,
        });
    }
    let (count, free) = free_angular(locked);
    match free {
        Some((_, local)) if count == 1 => Ok(local),
        _ => Err(RapierAdapterError::NotRevolute {
            name: name.to_string(),
            handle,
            count,
        }),
    }
}
