//! One step of the drive: per multibody, the attached DOFs' state, the inverse mass block `W`,
//! the coupled step of [`crate::coupling`], and the torques on the links.

use super::links::{check_link_bodies, revolute_dof, unit_axis};
use super::mass::MultibodyInverseMass;
use super::{Attachment, Coupling, RapierAdapterError};
use crate::coupling::{Coupler, CouplingError, DofInput, DofOutput, DofStop, JointSlots, StepSpec};
use crate::SeaJoint;
use rapier3d::dynamics::{JointAxesMask, Multibody, MultibodyLink, RigidBodyHandle, RigidBodySet};
use rapier3d::math::Vector;

/// Per-attachment working values of one step.
#[derive(Debug, Clone, Copy)]
pub(super) struct Work {
    attachment: usize,
    reduced: usize,
    child: RigidBodyHandle,
    parent: RigidBodyHandle,
    axis_world: Vector,
}

/// Buffers reused from step to step (they grow with the largest multibody and never shrink).
#[derive(Debug, Clone, Default)]
pub(super) struct Scratch {
    pub(super) done: Vec<bool>,
    pub(super) group: Vec<usize>,
    pub(super) work: Vec<Work>,
    pub(super) dofs: Vec<DofInput>,
    /// The attached DOFs' joint limits that rapier will enforce this step.
    pub(super) stops: Vec<DofStop>,
    pub(super) out: Vec<DofOutput>,
    inverse_mass: MultibodyInverseMass,
    /// The attached DOFs' reduced indices, and the columns of `L⁻¹` for them.
    reduced: Vec<usize>,
    column: Vec<f64>,
    w: Vec<f64>,
    coupler: Coupler,
}

/// The joints of one multibody's attachments, in the order of its `Work` rows, as the
/// coupled step sees them.
struct GroupSlots<'a> {
    attachments: &'a mut [Attachment],
    pub(super) work: &'a [Work],
}

impl JointSlots for GroupSlots<'_> {
    fn count(&self) -> usize {
        self.work.len()
    }
    fn slot(&mut self, i: usize) -> &mut SeaJoint {
        &mut self.attachments[self.work[i].attachment].joint
    }
}

/// What one [`SeaDrive::apply`] needs to know about the step.
#[derive(Debug, Clone, Copy)]
pub(super) struct StepSettings {
    pub(super) dt: f64,
    /// rapier's sub-steps per step ([`super::solver_substeps`], or the drive's override).
    pub(super) substeps: usize,
    pub(super) coupling: Coupling,
    /// Whether to run the multibody's forward kinematics first (`SeaDrive`'s
    /// `kinematics_current`).
    pub(super) forward_kinematics: bool,
}

/// The drive's diagnostic counters (see [`SeaDrive::prediction_fallbacks`] and
/// [`SeaDrive::prediction_unconverged`]).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Counters {
    pub(super) fallbacks: u64,
    pub(super) unconverged: u64,
    pub(super) stopped: u64,
}

/// One step of the attachments in `scratch.group`, all on the multibody `mb`.
pub(super) fn drive_multibody(
    attachments: &mut [Attachment],
    scratch: &mut Scratch,
    settings: &StepSettings,
    counters: &mut Counters,
    mb: &mut Multibody,
    bodies: &mut RigidBodySet,
) -> Result<(), RapierAdapterError> {
    let StepSettings {
        dt,
        substeps,
        coupling,
        forward_kinematics,
    } = *settings;
    check_link_bodies(mb, bodies, &attachments[scratch.group[0]].name)?;
    // rapier's step ends with a forward kinematics (after its last sub-step's integration), so
    // after one the poses and body jacobians are current; before the first step, or after the
    // user moved things by hand, this settles the root and makes them so.
    if forward_kinematics {
        mb.forward_kinematics(bodies, true);
    }

    // Before a body's first step rapier has not computed its mass properties yet (they are
    // zero): the prediction is then skipped for this step.
    let mass_ok = scratch.inverse_mass.load(mb, bodies);
    if !mass_ok {
        counters.fallbacks += 1;
    }

    // The attached DOFs: state, and the velocity change from other forces.
    scratch.work.clear();
    scratch.dofs.clear();
    scratch.stops.clear();
    for &ai in &scratch.group {
        let att = &attachments[ai];
        let unknown = || RapierAdapterError::UnknownHandle {
            name: att.name.clone(),
            handle: att.handle,
        };
        let child = RigidBodyHandle(att.handle.0);
        let link = mb
            .links()
            .find(|l| l.rigid_body_handle() == child)
            .ok_or_else(unknown)?;
        let axis_index = att.axis as usize;
        let local = revolute_dof(link, att.axis, &att.name, att.handle)?;
        let Some(reduced) = scratch
            .inverse_mass
            .reduced_index(link.assembly_id() + local)
        else {
            return Err(RapierAdapterError::Kinematic {
                name: att.name.clone(),
                handle: att.handle,
            });
        };
        let parent = link.parent_id().and_then(|p| mb.link(p)).ok_or_else(|| {
            RapierAdapterError::RootLink {
                name: att.name.clone(),
                handle: att.handle,
            }
        })?;
        let rotation = parent.local_to_world().rotation * link.joint().data.local_frame1.rotation;
        let angle = link.joint().coords()[axis_index];
        let velocity = mb.joint_velocity(link)[local];
        scratch.dofs.push(DofInput {
            angle_rad: angle,
            velocity_rad_s: velocity,
            other_dv_rad_s: att.other_forces.estimate(velocity, dt),
        });
        scratch.stops.push(limit_stop(link, axis_index));
        scratch.work.push(Work {
            attachment: ai,
            reduced,
            child,
            parent: parent.rigid_body_handle(),
            axis_world: rotation * unit_axis(axis_index - 3),
        });
    }

    // W = the attached block of M⁻¹.
    let na = scratch.work.len();
    scratch.reduced.clear();
    scratch
        .reduced
        .extend(scratch.work.iter().map(|wk| wk.reduced));
    if mass_ok {
        scratch
            .inverse_mass
            .inverse_block(&scratch.reduced, &mut scratch.column, &mut scratch.w);
    } else {
        scratch.w.clear();
        scratch.w.resize(na * na, 0.0);
    }

    // A nearly singular mass matrix can factor and still overflow its inverse: no prediction.
    let w_finite = scratch.w.iter().all(|x| x.is_finite());
    if mass_ok && !w_finite {
        counters.fallbacks += 1;
    }
    let mass_ok = mass_ok && w_finite;

    // The coupled step (sea_joint::coupling): the prediction, then the joints along it.
    scratch.out.clear();
    scratch.out.resize(na, DofOutput::default());
    scratch.coupler.set_coupling(coupling);
    let spec = StepSpec { dt_s: dt, substeps };
    let mut slots = GroupSlots {
        attachments,
        work: &scratch.work,
    };
    let report = scratch
        .coupler
        .step_with_stops(
            spec,
            &mut slots,
            &scratch.dofs,
            mass_ok.then_some(&scratch.w[..]),
            &scratch.stops,
            &mut scratch.out,
        )
        .map_err(|e| {
            let name = |dof: usize| attachments[scratch.work[dof].attachment].name.clone();
            match e {
                CouplingError::Step { dof, source } => RapierAdapterError::Step {
                    name: name(dof),
                    source,
                },
                other => RapierAdapterError::Coupling {
                    name: name(0),
                    source: other,
                },
            }
        })?;
    if report.unconverged() {
        counters.unconverged += 1;
    }
    if report.constrained > 0 {
        counters.stopped += 1;
    }
    for ((wk, dof), out) in scratch.work.iter().zip(&scratch.dofs).zip(&scratch.out) {
        let att = &mut attachments[wk.attachment];
        att.torque_nm = out.torque_nm;
        att.load_angle_rad = out.load_angle_rad;
        att.load_velocity_rad_s = out.load_velocity_rad_s;
        att.rapier_angle_rad = dof.angle_rad;
        att.rapier_velocity_rad_s = dof.velocity_rad_s;
        // Without a mass matrix the own share of the velocity change is unknown: forget the
        // step rather than count it as a force from elsewhere.
        att.other_forces
            .record(dof.velocity_rad_s, dt, mass_ok.then_some(out.own_dv_rad_s));
    }

    // Put the torques on the links, and remember them to take back next step.
    for (wk, out) in scratch.work.iter().zip(&scratch.out) {
        let torque = wk.axis_world * out.torque_nm;
        if let Some(rb) = bodies.get_mut(wk.child) {
            rb.add_torque(torque, true);
        }
        if let Some(rb) = bodies.get_mut(wk.parent) {
            rb.add_torque(-torque, true);
        }
        attachments[wk.attachment].applied = Some((wk.child, wk.parent, torque));
    }
    Ok(())
}

/// The stop rapier's limit on the DOF `axis_index` of `link`'s joint puts in this step's solve:
/// rapier 0.36 (`unit_joint_limit_constraint`) enables a limit only while the coordinate at the
/// start of the step is strictly past it, and then only lets it push back.
fn limit_stop(link: &MultibodyLink, axis_index: usize) -> DofStop {
    let data = &link.joint().data;
    if !data
        .limit_axes
        .contains(JointAxesMask::from_bits_truncate(1 << axis_index))
    {
        return DofStop::Free;
    }
    let q = link.joint().coords()[axis_index];
    let limits = data.limits[axis_index];
    if q >= limits.max {
        DofStop::Upper
    } else if q <= limits.min {
        DofStop::Lower
    } else {
        DofStop::Free
    }
}
