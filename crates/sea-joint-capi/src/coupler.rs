//! [`SeaCoupler`]: the n-joint coupled step with its buffers kept between calls, so that the
//! per-step path allocates nothing once the buffers have grown to the largest `n` used.
//!
//! `sea_coupler_step` and `sea_coupler_step_detailed` have the semantics, checks and error
//! codes of `sea_coupled_step` and `sea_coupled_step_detailed` (which run a temporary coupler,
//! allocating on every call).

use sea_core::coupling::{Coupler, DofInput, DofOutput, JointSlots, StepReport};

use crate::coupled::{finite_load, spec, SeaCoupledOutput, SeaCoupledReport};
use crate::error::{guard, FfiError, SeaStatus};
use crate::ffi;
use crate::joint::SeaJoint;

/// An n-joint coupled stepper (opaque) for `sea_coupler_step`: the coupled solver and every
/// buffer of one call, grown to the largest `n` given and never shrunk. It holds no joint
/// between calls: any joints may be stepped through it, a different set on each call. Made by
/// `sea_coupler_new`, released by `sea_coupler_free`.
#[derive(Debug, Default)]
pub struct SeaCoupler {
    /// The joint handles of the current call (stale between calls, never dereferenced then).
    handles: Vec<*mut SeaJoint>,
    /// A copy of `handles`, sorted to find a repeated handle.
    sorted: Vec<*mut SeaJoint>,
    dofs: Vec<DofInput>,
    outs: Vec<DofOutput>,
    inverse_mass: Vec<f64>,
    coupler: Coupler,
}

// SAFETY: the raw pointers in `handles` and `sorted` are scratch space of one call: they are
// dereferenced only inside a step, under that call's contract, never between calls. Moving the
// coupler to another thread moves no access to any joint.
unsafe impl Send for SeaCoupler {}

/// The joints of one step, seen through their handles.
struct HandleSlots<'a> {
    handles: &'a [*mut SeaJoint],
}

impl<'a> HandleSlots<'a> {
    /// # Safety
    /// Every handle is non-NULL, points to a live `SeaJoint` that nothing else reads or writes
    /// while the returned value lives, and no handle appears twice.
    unsafe fn new(handles: &'a [*mut SeaJoint]) -> Self {
        Self { handles }
    }
}

impl JointSlots for HandleSlots<'_> {
    fn count(&self) -> usize {
        self.handles.len()
    }

    fn slot(&mut self, i: usize) -> &mut sea_core::SeaJoint {
        // SAFETY: `HandleSlots::new`'s contract: the handles were checked non-NULL and distinct
        // and are live and unshared for the step (the C caller's contract). The borrow is tied
        // to `&mut self`, so at most one joint is borrowed through these slots at a time, and
        // distinct handles never alias.
        unsafe { &mut (*self.handles[i]).inner }
    }
}

/// The inputs of an n-joint coupled step as the C functions take them, in their order:
/// `(joints, n, dt_s, substeps, q, qd, inverse_mass, other_dv)` (see `sea_coupler_step`).
pub(crate) type StepInputs = (
    *const *mut SeaJoint,
    usize,
    f64,
    usize,
    *const f64,
    *const f64,
    *const f64,
    *const f64,
);

impl SeaCoupler {
    /// The body of `sea_coupler_step` and `sea_coupled_step`: checks `torque_out`, steps, and
    /// writes the torques into `torque_out[0..n]`.
    ///
    /// # Safety
    /// As for `sea_coupler_step`.
    pub(crate) unsafe fn step_torques(
        &mut self,
        inputs: StepInputs,
        torque_out: *mut f64,
    ) -> Result<(), FfiError> {
        // SAFETY: the caller's contract.
        unsafe { self.step_into(inputs, torque_out, "torque_out", |o| o.torque_nm) }?;
        Ok(())
    }

    /// The body of `sea_coupler_step_detailed` and `sea_coupled_step_detailed`: checks `out`,
    /// steps, writes the outputs into `out[0..n]`, and how the solve went into `*report` when
    /// `report` is not NULL.
    ///
    /// # Safety
    /// As for `sea_coupler_step_detailed`.
    pub(crate) unsafe fn step_detailed(
        &mut self,
        inputs: StepInputs,
        out: *mut SeaCoupledOutput,
        report: *mut SeaCoupledReport,
    ) -> Result<(), FfiError> {
        // SAFETY: the caller's contract.
        let r = unsafe { self.step_into(inputs, out, "out", |o| SeaCoupledOutput::from(*o)) }?;
        if !report.is_null() {
            // SAFETY: non-NULL and writable (contract).
            unsafe { ffi::write(report, r.into()) };
        }
        Ok(())
    }

    /// Checks that the output array `out` (called `what`) can take `n` values, steps, and
    /// writes `each` of every DOF's output into `out[0..n]`.
    ///
    /// # Safety
    /// As for `sea_coupler_step`, with `out` in place of `torque_out`.
    unsafe fn step_into<T>(
        &mut self,
        inputs: StepInputs,
        out: *mut T,
        what: &str,
        each: impl Fn(&DofOutput) -> T,
    ) -> Result<StepReport, FfiError> {
        let (_, n, ..) = inputs;
        ffi::check_out_array(out, n, what)?;
        // SAFETY: the caller's contract covers `step_inner`'s.
        let r = unsafe { self.step_inner(inputs) }?;
        for (i, o) in self.outs.iter().enumerate() {
            // SAFETY: `i < n`, within the caller's array (contract, non-NULL checked).
            unsafe { ffi::write(out.add(i), each(o)) };
        }
        Ok(r)
    }

    /// Reads every input into the buffers, checks it, and steps the joints; the outputs are
    /// left in `self.outs`. The same checks, in the same order, for every coupled-step function.
    ///
    /// # Safety
    /// As for `sea_coupler_step`, without the output arrays.
    unsafe fn step_inner(&mut self, inputs: StepInputs) -> Result<StepReport, FfiError> {
        let (joints, n, dt_s, substeps, q, qd, inverse_mass, other_dv) = inputs;
        if n == 0 {
            return Err(FfiError::invalid(
                "n (the number of joints) must be at least 1",
            ));
        }
        let spec = spec(dt_s, substeps)?;
        let nn = n
            .checked_mul(n)
            .ok_or_else(|| FfiError::invalid(format!("n = {n} is too large")))?;
        let Self {
            handles,
            sorted,
            dofs,
            outs,
            inverse_mass: w,
            coupler,
        } = self;
        // Inputs are copied before anything is written, so the arrays may overlap the outputs.
        // SAFETY: `joints` is NULL or holds `n` pointers (contract).
        unsafe { ffi::read_array_into(joints, n, "joints", handles)? };
        dofs.clear();
        dofs.resize(n, DofInput::default());
        // SAFETY: each array is NULL or holds the stated count (contract), as are those below.
        unsafe { ffi::read_each(q, n, "q", |i, x| dofs[i].angle_rad = x)? };
        // SAFETY: see above.
        unsafe { ffi::read_each(qd, n, "qd", |i, x| dofs[i].velocity_rad_s = x)? };
        // SAFETY: see above.
        unsafe { ffi::read_array_into(inverse_mass, nn, "inverse_mass", w)? };
        // SAFETY: see above.
        unsafe { ffi::read_each(other_dv, n, "other_dv", |i, x| dofs[i].other_dv_rad_s = x)? };
        for (i, d) in dofs.iter().enumerate() {
            finite_load(i, d.angle_rad, d.velocity_rad_s)?;
        }
        if let Some(i) = handles.iter().position(|h| h.is_null()) {
            return Err(FfiError::null(&format!("joints[{i}]")));
        }
        sorted.clear();
        sorted.extend_from_slice(handles);
        // In place: `sort_unstable` allocates nothing.
        sorted.sort_unstable();
        if sorted.windows(2).any(|p| p[0] == p[1]) {
            return Err(FfiError::invalid(
                "the same joint handle appears twice in `joints`",
            ));
        }
        outs.clear();
        outs.resize(n, DofOutput::default());
        // SAFETY: non-NULL and distinct (checked above), live and unshared for the call
        // (contract).
        let mut slots = unsafe { HandleSlots::new(handles) };
        Ok(coupler.step(spec, &mut slots, dofs, Some(&w[..]), outs)?)
    }
}

/// Makes an n-joint coupler and writes its handle into `*out` (NULL on failure). It holds no
/// joints: pass them to each `sea_coupler_step`. Its buffers grow to the largest `n` it is given
/// (O(n²) memory) and are kept until `sea_coupler_free`. Returns `SEA_ERR_NULL` when `out` is
/// NULL.
///
/// # Safety
/// `out` must be NULL or point to a writable `SeaCoupler*`.
#[no_mangle]
pub unsafe extern "C" fn sea_coupler_new(out: *mut *mut SeaCoupler) -> SeaStatus {
    guard("sea_coupler_new", || {
        // SAFETY: `out` is NULL or writable (contract).
        unsafe { ffi::new_handle(out, || Ok(SeaCoupler::default())) }
    })
}

/// Frees a coupler made by `sea_coupler_new`; NULL is ignored. The joints it stepped are not
/// touched.
///
/// # Safety
/// `coupler` must be NULL or a live handle from `sea_coupler_new`, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn sea_coupler_free(coupler: *mut SeaCoupler) {
    crate::error::guard_value((), || {
        // SAFETY: NULL or a live handle from `new_handle`, freed once (contract).
        unsafe { ffi::free_handle(coupler) }
    })
}

/// The per-step form of `sea_coupled_step`: steps the `n` joints `joints[0..n]` that drive the
/// `n` degrees of freedom of one body, coupled through the body's inverse mass matrix, and writes
/// the torque for each degree of freedom into `torque_out[0..n]` (N·m, to apply over the whole
/// step). Allocates nothing once `coupler` has been used with an `n` at least this large; the
/// results are bit for bit those of `sea_coupled_step`.
///
/// `dt_s` in s (finite, > 0); `substeps` >= 1 the host's sub-steps per step; `q[0..n]` (rad)
/// and `qd[0..n]` (rad/s) the angles and velocities at the start of the step;
/// `inverse_mass[0..n*n]` the row-major block of the inverse mass matrix on these degrees of
/// freedom (1/(kg·m²)); `other_dv[0..n]` (rad/s) the change of velocity every force except the
/// SEAs causes over the step. Every input is read before any output is written, so the arrays may
/// overlap. Returns `SEA_ERR_INVALID_ARGUMENT` for `n` = 0, an `n*n` that overflows, a repeated
/// joint handle, bad numbers; `SEA_ERR_NULL` for a NULL coupler, array or joint. Arguments are
/// checked before any joint is stepped, so a refused call leaves every joint as it was.
///
/// # Safety
/// `coupler` must be NULL or a live `SeaCoupler`; `joints` NULL or `n` handles, each NULL or a
/// live `SeaJoint`; none of them used by another thread during the call. `q`, `qd`, `other_dv`
/// and `torque_out` must be NULL or hold `n` doubles, `inverse_mass` NULL or `n*n` doubles.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn sea_coupler_step(
    coupler: *mut SeaCoupler,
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
    guard("sea_coupler_step", || {
        // SAFETY: `coupler` is NULL or a live, unshared handle (contract).
        let c = unsafe { ffi::borrow_mut(coupler, "coupler")? };
        let inputs = (joints, n, dt_s, substeps, q, qd, inverse_mass, other_dv);
        // SAFETY: the function's contract covers `step_torques`'s.
        unsafe { c.step_torques(inputs, torque_out) }
    })
}

/// As `sea_coupler_step`, writing the whole exchange of each degree of freedom into `out[0..n]`
/// (torque N·m, load angle rad, load velocity rad/s, own change of velocity rad/s), and how the
/// coupled solve went into `*report` when `report` is not NULL. The per-step form of
/// `sea_coupled_step_detailed`: allocates nothing once the coupler's buffers have grown to `n`.
///
/// # Safety
/// As `sea_coupler_step`; `out` must be NULL or hold `n` `SeaCoupledOutput`s, `report` NULL or
/// writable.
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn sea_coupler_step_detailed(
    coupler: *mut SeaCoupler,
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
    guard("sea_coupler_step_detailed", || {
        // SAFETY: `coupler` is NULL or a live, unshared handle (contract).
        let c = unsafe { ffi::borrow_mut(coupler, "coupler")? };
        let inputs = (joints, n, dt_s, substeps, q, qd, inverse_mass, other_dv);
        // SAFETY: the function's contract covers `step_detailed`'s.
        unsafe { c.step_detailed(inputs, out, report) }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coupled::{sea_coupled_step, sea_coupled_step_detailed};
    use crate::error::last_error;
    use crate::joint::sea_joint_free;
    use crate::joint::tests::preset_joint;
    use sea_core::Command as JointCommand;
    use std::ptr;

    fn new_coupler() -> *mut SeaCoupler {
        let mut c = ptr::null_mut();
        // SAFETY: writable out.
        assert_eq!(unsafe { sea_coupler_new(&mut c) }, SeaStatus::SEA_OK);
        assert!(!c.is_null());
        c
    }

    /// Three joints with seeds from `seed`, under different commands.
    fn three(seed: u64) -> [*mut SeaJoint; 3] {
        let js = [
            preset_joint(seed),
            preset_joint(seed + 1),
            preset_joint(seed + 2),
        ];
        let commands = [
            JointCommand::Torque { torque_nm: 0.3 },
            JointCommand::Impedance {
                stiffness_nm_per_rad: 5.0,
                damping_nm_s_per_rad: 0.1,
                equilibrium_rad: 0.05,
                bias_nm: 0.0,
            },
            JointCommand::Torque { torque_nm: -0.2 },
        ];
        for (j, c) in js.iter().zip(commands) {
            // SAFETY: live, unshared handle.
            unsafe { (**j).inner.set_command(c) }.expect("finite command");
        }
        js
    }

    fn free_all(js: &[*mut SeaJoint]) {
        for &j in js {
            // SAFETY: live handles, freed once.
            unsafe { sea_joint_free(j) };
        }
    }

    fn bits(x: &[f64]) -> Vec<u64> {
        x.iter().map(|v| v.to_bits()).collect()
    }

    fn out_bits(o: &[SeaCoupledOutput]) -> Vec<[u64; 4]> {
        o.iter()
            .map(|o| {
                [
                    o.torque_nm.to_bits(),
                    o.load_angle_rad.to_bits(),
                    o.load_velocity_rad_s.to_bits(),
                    o.own_dv_rad_s.to_bits(),
                ]
            })
            .collect()
    }

    #[test]
    fn coupler_matches_the_one_shot_step_bit_for_bit() {
        let old = three(21);
        let new = three(21);
        let c = new_coupler();
        // Symmetric positive definite, 3×3; the 2-joint steps use its upper-left block.
        let w3 = [2.0, 0.5, 0.1, 0.5, 3.0, 0.2, 0.1, 0.2, 1.5];
        let w2 = [2.0, 0.5, 0.5, 3.0];
        for i in 0..300 {
            let t = i as f64 * 1e-3;
            let q = [0.1 * t, -0.2 * t, 0.05 * t * t];
            let qd = [0.1, -0.2, 0.1 * t];
            let dv = [1e-4, -2e-4, 5e-5];
            // Alternate the body size, so that the buffers are reused at another `n`.
            let (n, w): (usize, &[f64]) = if i % 3 == 0 { (2, &w2) } else { (3, &w3) };
            let substeps = 1 + i % 2;
            if i % 5 == 0 {
                let mut a = [SeaCoupledOutput::default(); 3];
                let mut b = [SeaCoupledOutput::default(); 3];
                let (mut ra, mut rb) = (SeaCoupledReport::default(), SeaCoupledReport::default());
                // SAFETY: live, distinct handles; arrays of (at least) the stated sizes.
                let (sa, sb) = unsafe {
                    (
                        sea_coupled_step_detailed(
                            old.as_ptr(),
                            n,
                            1e-3,
                            substeps,
                            q.as_ptr(),
                            qd.as_ptr(),
                            w.as_ptr(),
                            dv.as_ptr(),
                            a.as_mut_ptr(),
                            &mut ra,
                        ),
                        sea_coupler_step_detailed(
                            c,
                            new.as_ptr(),
                            n,
                            1e-3,
                            substeps,
                            q.as_ptr(),
                            qd.as_ptr(),
                            w.as_ptr(),
                            dv.as_ptr(),
                            b.as_mut_ptr(),
                            &mut rb,
                        ),
                    )
                };
                assert_eq!((sa, sb), (SeaStatus::SEA_OK, SeaStatus::SEA_OK), "step {i}");
                assert_eq!(out_bits(&a[..n]), out_bits(&b[..n]), "step {i}");
                assert_eq!(ra.iterations, rb.iterations, "step {i}");
                assert_eq!(ra.residual.to_bits(), rb.residual.to_bits(), "step {i}");
                assert_eq!(
                    (ra.predicted, ra.converged, ra.unconverged),
                    (rb.predicted, rb.converged, rb.unconverged)
                );
            } else {
                let mut a = [f64::NAN; 3];
                let mut b = [f64::NAN; 3];
                // SAFETY: as above.
                let (sa, sb) = unsafe {
                    (
                        sea_coupled_step(
                            old.as_ptr(),
                            n,
                            1e-3,
                            substeps,
                            q.as_ptr(),
                            qd.as_ptr(),
                            w.as_ptr(),
                            dv.as_ptr(),
                            a.as_mut_ptr(),
                        ),
                        sea_coupler_step(
                            c,
                            new.as_ptr(),
                            n,
                            1e-3,
                            substeps,
                            q.as_ptr(),
                            qd.as_ptr(),
                            w.as_ptr(),
                            dv.as_ptr(),
                            b.as_mut_ptr(),
                        ),
                    )
                };
                assert_eq!((sa, sb), (SeaStatus::SEA_OK, SeaStatus::SEA_OK), "step {i}");
                assert!(a[..n].iter().all(|x| x.is_finite()), "step {i}");
                assert_eq!(bits(&a[..n]), bits(&b[..n]), "step {i}");
            }
        }
        // Joint 2 sat out the 2-joint steps (every third).
        for ((a, b), want) in old.iter().zip(&new).zip([300, 300, 200]) {
            // SAFETY: live handles.
            let (a, b) = unsafe { (&(**a).inner, &(**b).inner) };
            assert_eq!((a.ticks(), b.ticks()), (want, want));
        }
        // SAFETY: live coupler, freed once; NULL is ignored.
        unsafe {
            sea_coupler_free(c);
            sea_coupler_free(ptr::null_mut());
        }
        free_all(&old);
        free_all(&new);
    }

    #[test]
    fn outputs_may_overlap_the_inputs() {
        let a = three(31);
        let b = three(31);
        let c = new_coupler();
        let w = [2.0, 0.5, 0.1, 0.5, 3.0, 0.2, 0.1, 0.2, 1.5];
        for i in 0..50 {
            let t = i as f64 * 1e-3;
            let q = [0.1 * t, -0.2 * t, 0.0];
            let qd = [0.1, -0.2, 0.0];
            let dv = [0.0; 3];
            let mut apart = [0.0; 3];
            let mut q_in_place = q;
            // SAFETY: live, distinct handles; `q_in_place` is both `q` and `torque_out`, which
            // the contract allows (inputs are read first).
            let (sa, sb) = unsafe {
                (
                    sea_coupler_step(
                        c,
                        a.as_ptr(),
                        3,
                        1e-3,
                        1,
                        q.as_ptr(),
                        qd.as_ptr(),
                        w.as_ptr(),
                        dv.as_ptr(),
                        apart.as_mut_ptr(),
                    ),
                    sea_coupler_step(
                        c,
                        b.as_ptr(),
                        3,
                        1e-3,
                        1,
                        q_in_place.as_ptr(),
                        qd.as_ptr(),
                        w.as_ptr(),
                        dv.as_ptr(),
                        q_in_place.as_mut_ptr(),
                    ),
                )
            };
            assert_eq!((sa, sb), (SeaStatus::SEA_OK, SeaStatus::SEA_OK));
            assert_eq!(bits(&apart), bits(&q_in_place), "step {i}");
        }
        // SAFETY: live coupler, freed once.
        unsafe { sea_coupler_free(c) };
        free_all(&a);
        free_all(&b);
    }

    #[test]
    fn bad_arguments_are_errors_and_step_nothing() {
        let js = three(41);
        let c = new_coupler();
        let x = [0.0; 9];
        let w = [2.0, 0.5, 0.1, 0.5, 3.0, 0.2, 0.1, 0.2, 1.5];
        let mut tau = [0.0; 3];
        let mut out = [SeaCoupledOutput::default(); 3];
        let p = x.as_ptr();
        let bad = [0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let inf = [f64::INFINITY, 0.0, 0.0];
        let dup = [js[0], js[1], js[0]];
        let with_null = [js[0], ptr::null_mut(), js[2]];
        let big = 1usize << 33; // `n*n` overflows a 64-bit size_t.
        type Case<'a> = (
            *mut SeaCoupler,
            *const *mut SeaJoint,
            usize,
            f64,
            usize,
            [*const f64; 4],
            SeaStatus,
            &'a str,
        );
        use SeaStatus::{SEA_ERR_INVALID_ARGUMENT as INVALID, SEA_ERR_NULL as NULL};
        let ok = js.as_ptr();
        let cases: Vec<Case> = vec![
            (
                ptr::null_mut(),
                ok,
                3,
                1e-3,
                1,
                [p, p, &w[0], p],
                NULL,
                "coupler",
            ),
            (c, ok, 0, 1e-3, 1, [p, p, &w[0], p], INVALID, "at least 1"),
            (c, ok, 3, 0.0, 1, [p, p, &w[0], p], INVALID, "dt_s"),
            (c, ok, 3, f64::NAN, 1, [p, p, &w[0], p], INVALID, "dt_s"),
            (c, ok, 3, 1e-3, 0, [p, p, &w[0], p], INVALID, "substeps"),
            (c, ok, big, 1e-3, 1, [p, p, &w[0], p], INVALID, "too large"),
            (c, ptr::null(), 3, 1e-3, 1, [p, p, &w[0], p], NULL, "joints"),
            (c, ok, 3, 1e-3, 1, [ptr::null(), p, &w[0], p], NULL, "`q`"),
            (c, ok, 3, 1e-3, 1, [p, ptr::null(), &w[0], p], NULL, "`qd`"),
            (
                c,
                ok,
                3,
                1e-3,
                1,
                [p, p, ptr::null(), p],
                NULL,
                "inverse_mass",
            ),
            (
                c,
                ok,
                3,
                1e-3,
                1,
                [p, p, &w[0], ptr::null()],
                NULL,
                "other_dv",
            ),
            (c, ok, 3, 1e-3, 1, [&inf[0], p, &w[0], p], INVALID, "DOF 0"),
            (c, ok, 3, 1e-3, 1, [p, &inf[0], &w[0], p], INVALID, "DOF 0"),
            (c, ok, 3, 1e-3, 1, [p, p, &bad[0], p], INVALID, ""),
            (c, ok, 3, 1e-3, 1, [p, p, &w[0], &bad[0]], INVALID, ""),
            (
                c,
                dup.as_ptr(),
                3,
                1e-3,
                1,
                [p, p, &w[0], p],
                INVALID,
                "twice",
            ),
            (
                c,
                with_null.as_ptr(),
                3,
                1e-3,
                1,
                [p, p, &w[0], p],
                NULL,
                "joints[1]",
            ),
        ];
        for (k, (cp, jp, n, dt, sub, [q, qd, wp, dv], want, text)) in cases.into_iter().enumerate()
        {
            // SAFETY: NULL and bad values are part of the contract; the arrays hold at least
            // what a call that gets past the checks reads.
            let (s, sd) = unsafe {
                (
                    sea_coupler_step(cp, jp, n, dt, sub, q, qd, wp, dv, tau.as_mut_ptr()),
                    sea_coupler_step_detailed(
                        cp,
                        jp,
                        n,
                        dt,
                        sub,
                        q,
                        qd,
                        wp,
                        dv,
                        out.as_mut_ptr(),
                        ptr::null_mut(),
                    ),
                )
            };
            assert_eq!((s, sd), (want, want), "case {k}: {}", last_error());
            assert!(last_error().contains(text), "case {k}: {}", last_error());
            assert!(last_error().starts_with("sea_coupler_step_detailed: "));
        }
        // SAFETY: NULL outputs are refused.
        unsafe {
            let s = sea_coupler_step(c, ok, 3, 1e-3, 1, p, p, &w[0], p, ptr::null_mut());
            assert_eq!(s, NULL);
            assert!(last_error().contains("torque_out"));
            let s = sea_coupler_step_detailed(
                c,
                ok,
                3,
                1e-3,
                1,
                p,
                p,
                &w[0],
                p,
                ptr::null_mut(),
                ptr::null_mut(),
            );
            assert_eq!(s, NULL);
            assert!(last_error().contains("`out`"));
            assert_eq!(sea_coupler_new(ptr::null_mut()), NULL);
        }
        for &j in &js {
            // SAFETY: live handle.
            let ticks = unsafe { (*j).inner.ticks() };
            assert_eq!(ticks, 0, "a refused step advanced a joint");
        }
        // The coupler still works after the errors.
        // SAFETY: live, distinct handles; arrays of the stated sizes.
        let s = unsafe { sea_coupler_step(c, ok, 3, 1e-3, 1, p, p, &w[0], p, tau.as_mut_ptr()) };
        assert_eq!(s, SeaStatus::SEA_OK, "{}", last_error());
        assert!(tau.iter().all(|t| t.is_finite()));
        // SAFETY: live coupler, freed once.
        unsafe { sea_coupler_free(c) };
        free_all(&js);
    }
}
