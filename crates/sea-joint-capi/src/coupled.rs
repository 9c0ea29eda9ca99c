//! The energy-consistent coupled steps: one joint on one degree of freedom, or n joints on the
//! n degrees of freedom of one body (coupled through the body's inverse mass matrix).
//!
//! The host engine integrates each load with `substeps` symplectic-Euler sub-steps of
//! `dt_s / substeps`, holding the returned torque constant over the step. It passes, per degree
//! of freedom, the angle and velocity at the start of the step and the change of velocity that
//! every force except the SEAs will cause over the step (0 for a free hinge without gravity).

use sea_core::coupling::{self, DofInput, DofOutput, StepSpec};

use crate::coupler::SeaCoupler;
use crate::error::{guard, FfiError, SeaStatus};
use crate::ffi;
use crate::joint::SeaJoint;

/// What a coupled step gives back for one degree of freedom.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SeaCoupledOutput {
    /// Torque to apply to the load over the whole step, N·m (positive along the joint axis).
    pub torque_nm: f64,
    /// The (shifted) load angle the joint was stepped with, rad.
    pub load_angle_rad: f64,
    /// The mean load velocity the joint was stepped with, rad/s.
    pub load_velocity_rad_s: f64,
    /// The change of load velocity the SEA torques cause over the step, `dt·(W·τ)`, rad/s.
    pub own_dv_rad_s: f64,
}

impl From<DofOutput> for SeaCoupledOutput {
    fn from(o: DofOutput) -> Self {
        Self {
            torque_nm: o.torque_nm,
            load_angle_rad: o.load_angle_rad,
            load_velocity_rad_s: o.load_velocity_rad_s,
            own_dv_rad_s: o.own_dv_rad_s,
        }
    }
}

/// How the n-joint coupled step's velocity prediction (Newton's method) went.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SeaCoupledReport {
    /// Whether the velocity was predicted (always, through this API: an inverse mass is given).
    pub predicted: bool,
    /// Whether Newton's relative residual fell below 1e-12.
    pub converged: bool,
    /// Whether the prediction stopped short of convergence by more than round-off (relative
    /// residual above 1e-9): expected never; a count that grows means the joint's model and
    /// the host disagree. The torques are still usable.
    pub unconverged: bool,
    /// Newton iterations taken.
    pub iterations: usize,
    /// The smallest relative residual reached, rad/s per `1 + |mean velocity|` rad/s.
    pub residual: f64,
}

impl From<coupling::StepReport> for SeaCoupledReport {
    fn from(r: coupling::StepReport) -> Self {
        Self {
            predicted: r.predicted,
            converged: r.converged,
            unconverged: r.unconverged(),
            iterations: r.iterations,
            residual: r.residual,
        }
    }
}

/// Checks `dt_s` and `substeps` before anything is stepped.
pub(crate) fn spec(dt_s: f64, substeps: usize) -> Result<StepSpec, FfiError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(FfiError::invalid(format!(
            "step length dt_s = {dt_s} s must be finite and > 0"
        )));
    }
    if substeps == 0 {
        return Err(FfiError::invalid("substeps must be at least 1"));
    }
    Ok(StepSpec { dt_s, substeps })
}

/// Refuses a non-finite load state of DOF `i` before any joint is touched.
pub(crate) fn finite_load(i: usize, angle: f64, velocity: f64) -> Result<(), FfiError> {
    if angle.is_finite() && velocity.is_finite() {
        Ok(())
    } else {
        Err(FfiError::invalid(format!(
            "DOF {i}: load state is not finite: angle {angle} rad, velocity {velocity} rad/s"
        )))
    }
}

/// Steps one joint driving one degree of freedom whose inverse inertia is `inverse_inertia`
/// (1/(kg·m²), finite, >= 0): `dt_s` in s, `substeps` >= 1 the host's sub-steps per step,
/// `load_angle_rad` (rad) and `load_velocity_rad_s` (rad/s) at the start of the step,
/// `other_dv_rad_s` (rad/s) the change of velocity all other forces cause over the step. Writes
/// the torque to apply over the step and the rest of the exchange into `*out`.
///
/// A free hinge of inertia `I` then integrates `v += dt*out.torque_nm/I; q += dt*v` (substeps 1)
/// and, with a lossless passive joint, conserves link kinetic energy plus the joint's stored
/// energy (to ~1e-10 over 10 s at 1 ms). The joint is shown the shifted angle
/// `q - h*qd/2` (`h = dt_s/substeps`), so a joint reset at the start should be placed at that
/// angle for its stored energy at time 0 to match the first step.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call;
/// `out` must be NULL or writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn sea_joint_step_coupled(
    joint: *mut SeaJoint,
    dt_s: f64,
    substeps: usize,
    load_angle_rad: f64,
    load_velocity_rad_s: f64,
    inverse_inertia: f64,
    other_dv_rad_s: f64,
    out: *mut SeaCoupledOutput,
) -> SeaStatus {
    // SAFETY: `out` is NULL or writable, `joint` NULL or a live, unshared handle (contract).
    guard("sea_joint_step_coupled", || unsafe {
        ffi::write_out(out, "out", || {
            let spec = spec(dt_s, substeps)?;
            if !(inverse_inertia.is_finite() && inverse_inertia >= 0.0) {
                return Err(FfiError::invalid(format!(
                    "inverse_inertia = {inverse_inertia} 1/(kg·m²) must be finite and >= 0"
                )));
            }
            finite_load(0, load_angle_rad, load_velocity_rad_s)?;
            let j = ffi::borrow_mut(joint, "joint")?;
            let dof = DofInput {
                angle_rad: load_angle_rad,
                velocity_rad_s: load_velocity_rad_s,
                other_dv_rad_s,
            };
            Ok(coupling::step_one(&mut j.inner, spec, dof, inverse_inertia)?.into())
        })
    })
}

/// Steps the `n` joints `joints[0..n]` that drive the `n` degrees of freedom of one body,
/// coupled through the body's inverse mass matrix, and writes the torque for each degree of
/// freedom into `torque_out[0..n]` (N·m, to apply over the whole step).
///
/// `dt_s` in s; `substeps` >= 1 the host's sub-steps per step; `q[0..n]` (rad) and
/// `qd[0..n]` (rad/s) the angles and velocities at the start of the step;
/// `inverse_mass[0..n*n]` the row-major block of the inverse mass matrix on these degrees of
/// freedom (1/(kg·m²)); `other_dv[0..n]` (rad/s) the change of velocity every force except the
/// SEAs causes over the step. Returns `SEA_ERR_INVALID_ARGUMENT` for `n` = 0, a repeated joint
/// handle, bad numbers; `SEA_ERR_NULL` for a NULL array or joint.
///
/// This one-shot form builds a temporary `SeaCoupler` and so allocates on every call; a host
/// stepping every frame should make one with `sea_coupler_new` and call `sea_coupler_step`,
/// which gives the same results bit for bit without allocating.
///
/// # Safety
/// `joints` must be NULL or point to `n` handles, each NULL or a live `SeaJoint` not used by
/// another thread during the call; `q`, `qd`, `other_dv` and `torque_out` must be NULL or hold
/// `n` doubles, `inverse_mass` NULL or `n*n` doubles.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn sea_coupled_step(
    joints: *const *mut SeaJoint,
    n: usize,
    dt_s: f64,
    substeps: usize,
    q: *const f64,
    qd: *const f64,
    inverse_mass: *const f64,
    other_dv: *const f64,
    torque_out: *mut f64,
) -> SeaStatus {
    guard("sea_coupled_step", || {
        let inputs = (joints, n, dt_s, substeps, q, qd, inverse_mass, other_dv);
        // SAFETY: the function's contract covers `step_torques`'s.
        unsafe { SeaCoupler::default().step_torques(inputs, torque_out) }
    })
}

/// As `sea_coupled_step`, writing the whole exchange of each degree of freedom into
/// `out[0..n]`, and how the coupled solve went into `*report` when `report` is not NULL.
/// Allocates on every call, like `sea_coupled_step`; `sea_coupler_step_detailed` is the
/// per-step form.
///
/// # Safety
/// As `sea_coupled_step`; `out` must be NULL or hold `n` `SeaCoupledOutput`s, `report` NULL or
/// writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn sea_coupled_step_detailed(
    joints: *const *mut SeaJoint,
    n: usize,
    dt_s: f64,
    substeps: usize,
    q: *const f64,
    qd: *const f64,
    inverse_mass: *const f64,
    other_dv: *const f64,
    out: *mut SeaCoupledOutput,
    report: *mut SeaCoupledReport,
) -> SeaStatus {
    guard("sea_coupled_step_detailed", || {
        let inputs = (joints, n, dt_s, substeps, q, qd, inverse_mass, other_dv);
        // SAFETY: the function's contract covers `step_detailed`'s.
        unsafe { SeaCoupler::default().step_detailed(inputs, out, report) }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::last_error;
    use crate::joint::tests::preset_joint;
    use crate::joint::{sea_joint_free, sea_joint_reset, SeaJointReset};
    use crate::params::{sea_params_free, sea_params_preset, sea_params_without_losses};
    use crate::telemetry::{sea_joint_telemetry, SeaTelemetry};
    use sea_core::coupling::Coupler;
    use std::ptr;

    fn lossless_passive() -> *mut SeaJoint {
        let p = crate::params::SeaParams {
            inner: sea_core::williamson1995().without_losses().passive(),
        };
        let mut j = ptr::null_mut();
        // SAFETY: live params, writable out.
        let s = unsafe { crate::joint::sea_joint_new(&p, &mut j) };
        assert_eq!(s, SeaStatus::SEA_OK, "{}", last_error());
        j
    }

    fn stored(j: *const SeaJoint) -> f64 {
        let mut t = SeaTelemetry::default();
        // SAFETY: live handle, writable out.
        assert_eq!(unsafe { sea_joint_telemetry(j, &mut t) }, SeaStatus::SEA_OK);
        t.stored_energy_j
    }

    #[test]
    fn coupled_free_hinge_conserves_energy() {
        let j = lossless_passive();
        let inertia = 0.02;
        let dt = 1e-3;
        let r = SeaJointReset {
            deflection_rad: 0.05,
            ..SeaJointReset::default()
        };
        // SAFETY: live handle, readable state.
        let s = unsafe { sea_joint_reset(j, &r, false, 0) };
        assert_eq!(s, SeaStatus::SEA_OK);
        let (mut q, mut v) = (0.0, 0.0);
        let e0 = stored(j);
        let mut worst: f64 = 0.0;
        for _ in 0..10_000 {
            let mut o = SeaCoupledOutput::default();
            // SAFETY: live handle, writable out.
            let s = unsafe { sea_joint_step_coupled(j, dt, 1, q, v, 1.0 / inertia, 0.0, &mut o) };
            assert_eq!(s, SeaStatus::SEA_OK, "{}", last_error());
            v += dt * o.torque_nm / inertia;
            q += dt * v;
            let e = 0.5 * inertia * v * v + stored(j);
            worst = worst.max((e - e0).abs() / e0);
        }
        assert!(worst < 1e-6, "relative energy drift {worst:e}");
        // SAFETY: live handle, freed once.
        unsafe { sea_joint_free(j) };
    }

    #[test]
    fn n_joint_step_matches_the_rust_coupler() {
        let a = preset_joint(11);
        let b = preset_joint(12);
        let mut ra = sea_core::SeaJoint::with_seed(sea_core::williamson1995(), 11).expect("ok");
        let mut rb = sea_core::SeaJoint::with_seed(sea_core::williamson1995(), 12).expect("ok");
        let w = [2.0, 0.5, 0.5, 3.0];
        let mut coupler = Coupler::new();
        for i in 0..200 {
            let t = i as f64 * 1e-3;
            let q = [0.1 * t, -0.2 * t];
            let qd = [0.1, -0.2];
            let dv = [1e-4, -2e-4];
            let mut tau = [f64::NAN; 2];
            let handles = [a, b];
            // SAFETY: two live, distinct handles; arrays of the stated sizes.
            let s = unsafe {
                sea_coupled_step(
                    handles.as_ptr(),
                    2,
                    1e-3,
                    1,
                    q.as_ptr(),
                    qd.as_ptr(),
                    w.as_ptr(),
                    dv.as_ptr(),
                    tau.as_mut_ptr(),
                )
            };
            assert_eq!(s, SeaStatus::SEA_OK, "{}", last_error());
            let dofs: Vec<DofInput> = (0..2)
                .map(|k| DofInput {
                    angle_rad: q[k],
                    velocity_rad_s: qd[k],
                    other_dv_rad_s: dv[k],
                })
                .collect();
            let mut outs = [DofOutput::default(); 2];
            let mut refs = [&mut ra, &mut rb];
            coupler
                .step(
                    StepSpec {
                        dt_s: 1e-3,
                        substeps: 1,
                    },
                    &mut refs[..],
                    &dofs,
                    Some(&w),
                    &mut outs,
                )
                .expect("rust step");
            assert_eq!(tau[0].to_bits(), outs[0].torque_nm.to_bits(), "step {i}");
            assert_eq!(tau[1].to_bits(), outs[1].torque_nm.to_bits(), "step {i}");
        }
        // SAFETY: live handles, freed once.
        unsafe {
            sea_joint_free(a);
            sea_joint_free(b);
        }
    }

    #[test]
    fn bad_arguments_are_errors() {
        let a = preset_joint(1);
        let x = [0.0; 4];
        let mut tau = [0.0; 2];
        let mut o = SeaCoupledOutput::default();
        // SAFETY: NULL and bad values are part of the contract; arrays hold what they claim.
        unsafe {
            let same = [a, a];
            assert_eq!(
                sea_coupled_step(
                    same.as_ptr(),
                    2,
                    1e-3,
                    1,
                    x.as_ptr(),
                    x.as_ptr(),
                    x.as_ptr(),
                    x.as_ptr(),
                    tau.as_mut_ptr()
                ),
                SeaStatus::SEA_ERR_INVALID_ARGUMENT
            );
            assert!(last_error().contains("twice"));
            let with_null = [a, ptr::null_mut()];
            assert_eq!(
                sea_coupled_step(
                    with_null.as_ptr(),
                    2,
                    1e-3,
                    1,
                    x.as_ptr(),
                    x.as_ptr(),
                    x.as_ptr(),
                    x.as_ptr(),
                    tau.as_mut_ptr()
                ),
                SeaStatus::SEA_ERR_NULL
            );
            assert!(last_error().contains("joints[1]"));
            let one = [a];
            let q = x.as_ptr();
            for (n, dt, sub, w, out, want) in [
                (
                    0,
                    1e-3,
                    1,
                    q,
                    tau.as_mut_ptr(),
                    SeaStatus::SEA_ERR_INVALID_ARGUMENT,
                ),
                (
                    1,
                    0.0,
                    1,
                    q,
                    tau.as_mut_ptr(),
                    SeaStatus::SEA_ERR_INVALID_ARGUMENT,
                ),
                (
                    1,
                    1e-3,
                    0,
                    q,
                    tau.as_mut_ptr(),
                    SeaStatus::SEA_ERR_INVALID_ARGUMENT,
                ),
                (
                    1,
                    1e-3,
                    1,
                    ptr::null(),
                    tau.as_mut_ptr(),
                    SeaStatus::SEA_ERR_NULL,
                ),
                (1, 1e-3, 1, q, ptr::null_mut(), SeaStatus::SEA_ERR_NULL),
                (
                    usize::MAX,
                    1e-3,
                    1,
                    q,
                    ptr::null_mut(),
                    SeaStatus::SEA_ERR_NULL,
                ),
            ] {
                let s = sea_coupled_step(one.as_ptr(), n, dt, sub, q, q, w, q, out);
                assert_eq!(s, want, "n {n} dt {dt} substeps {sub}: {}", last_error());
            }
            assert_eq!(
                sea_joint_step_coupled(a, 1e-3, 0, 0.0, 0.0, 1.0, 0.0, &mut o),
                SeaStatus::SEA_ERR_INVALID_ARGUMENT
            );
            assert_eq!(
                sea_joint_step_coupled(a, 1e-3, 1, 0.0, 0.0, f64::NAN, 0.0, &mut o),
                SeaStatus::SEA_ERR_INVALID_ARGUMENT
            );
            assert_eq!(
                sea_joint_step_coupled(a, 1e-3, 1, 0.0, 0.0, 1.0, 0.0, ptr::null_mut()),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(
                sea_joint_step_coupled(ptr::null_mut(), 1e-3, 1, 0.0, 0.0, 1.0, 0.0, &mut o),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!((*a).inner.ticks(), 0, "a refused step advanced the joint");
            sea_joint_free(a);
        }
    }

    #[test]
    fn detailed_step_reports_the_solve() {
        let mut p = ptr::null_mut();
        let mut l = ptr::null_mut();
        let name = std::ffi::CString::new("williamson1995").expect("no NUL");
        // SAFETY: valid pointers; all handles freed once.
        unsafe {
            assert_eq!(sea_params_preset(name.as_ptr(), &mut p), SeaStatus::SEA_OK);
            assert_eq!(sea_params_without_losses(p, &mut l), SeaStatus::SEA_OK);
            let mut j = ptr::null_mut();
            assert_eq!(crate::joint::sea_joint_new(l, &mut j), SeaStatus::SEA_OK);
            let handles = [j];
            let (q, qd, w, dv) = ([0.1], [0.0], [10.0], [0.0]);
            let mut out = [SeaCoupledOutput::default()];
            let mut report = SeaCoupledReport::default();
            let s = sea_coupled_step_detailed(
                handles.as_ptr(),
                1,
                1e-3,
                1,
                q.as_ptr(),
                qd.as_ptr(),
                w.as_ptr(),
                dv.as_ptr(),
                out.as_mut_ptr(),
                &mut report,
            );
            assert_eq!(s, SeaStatus::SEA_OK, "{}", last_error());
            assert!(out[0].torque_nm.is_finite());
            assert!(report.predicted && report.iterations >= 1 && !report.unconverged);
            sea_joint_free(j);
            sea_params_free(l);
            sea_params_free(p);
        }
    }
}
