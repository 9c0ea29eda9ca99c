//! `SeaBank`: an `(envs, joints)` grid of independent joints stepped on NumPy arrays.

use numpy::PyUntypedArrayMethods;
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList, PyTuple};
use rayon::prelude::*;
use sea_joint::coupling::{self, DofInput, StepSpec};
use sea_joint::{ActuatorParams, Command, JointReset, SeaJoint};

use crate::arrays::{check_layout, env_joint, mask_vec, slice2, PerJoint, PerJointView};
use crate::command::{command_from_py, command_to_py};
use crate::errors::{index_err, sea_err, value_err};
use crate::joint::{
    reduce_with_params, state_from_bytes, state_to_bytes, write_state_vec, PyJoint, Reduced,
};
use crate::params::PyParams;

/// Banks with fewer joints than this step on the calling thread: below it rayon's hand-off
/// costs more than it saves (a joint step is ~0.7 µs).
const PARALLEL_MIN_JOINTS: usize = 256;
/// Joints per rayon task, at least.
const PARALLEL_CHUNK: usize = 64;

/// A grid of `envs × joints` independent SEA joints with the same parameters, stepped together
/// on float64 NumPy arrays of shape `(envs, joints)` (C-contiguous; a wrong shape, a
/// non-contiguous array or a non-finite value raises `SeaError`, a wrong dtype `TypeError`).
///
/// `SeaBank(params, shape=(envs, joints), seed=0, parallel=True)`. Joint `(e, j)` gets the
/// sensor-noise seed `seed + e*joints + j` (wrapping at 2**64), so it gives bit for bit the
/// torques of `SeaJoint(params, seed=seed + e*joints + j)` fed the same inputs.
///
/// Steps release the GIL and, with `parallel` and at least 256 joints, run on rayon's thread
/// pool (`RAYON_NUM_THREADS` sets its size); every joint is independent, so the results are
/// identical to a sequential run. All inputs are checked before any joint moves.
///
/// Commands are set by arrays (`set_torque`, `set_motor_torque`, `set_position`,
/// `set_impedance`, `set_off`, or one command object with `set_command`), each value either one
/// number for every joint or an `(envs, joints)` array; an optional `mask` (a bool array of
/// that shape) limits any of them, and `reset`, to the joints where it is True.
#[pyclass(name = "SeaBank", module = "sea_joint")]
#[derive(Debug, Clone)]
pub struct PyBank {
    params: ActuatorParams,
    /// Number of environments (rows).
    #[pyo3(get, name = "num_envs")]
    envs: usize,
    /// Joints per environment (columns).
    #[pyo3(get, name = "num_joints")]
    per_env: usize,
    /// The base seed given at construction (or to the last `reset(seed=...)` of every joint).
    #[pyo3(get)]
    seed: u64,
    /// Whether steps may run on rayon's thread pool (settable).
    #[pyo3(get, set)]
    parallel: bool,
    joints: Vec<SeaJoint>,
}

/// Runs `f` on every joint (in parallel if asked and worth it), writing its result to `out`.
fn for_each_joint<F>(
    joints: &mut [SeaJoint],
    out: &mut [f64],
    parallel: bool,
    f: F,
) -> Result<(), String>
where
    F: Fn(usize, &mut SeaJoint) -> Result<f64, String> + Sync + Send,
{
    if parallel && joints.len() >= PARALLEL_MIN_JOINTS {
        joints
            .par_iter_mut()
            .zip(out.par_iter_mut())
            .enumerate()
            .with_min_len(PARALLEL_CHUNK)
            .try_for_each(|(i, (j, o))| {
                *o = f(i, j)?;
                Ok(())
            })
    } else {
        for (i, (j, o)) in joints.iter_mut().zip(out.iter_mut()).enumerate() {
            *o = f(i, j)?;
        }
        Ok(())
    }
}

/// Refuses a step length that is not finite and > 0.
fn check_dt(dt: f64) -> PyResult<()> {
    if dt.is_finite() && dt > 0.0 {
        Ok(())
    } else {
        Err(value_err(format!(
            "step length dt = {dt} s must be finite and > 0"
        )))
    }
}

impl PyBank {
    fn shape(&self) -> [usize; 2] {
        [self.envs, self.per_env]
    }

    fn n(&self) -> usize {
        self.joints.len()
    }

    fn seed_of(&self, base: u64, i: usize) -> u64 {
        base.wrapping_add(i as u64)
    }

    fn flat_index(&self, e: i64, j: i64) -> PyResult<usize> {
        let norm = |i: i64, n: usize, what: &str| -> PyResult<usize> {
            let k = if i < 0 { i + n as i64 } else { i };
            if k < 0 || k >= n as i64 {
                Err(index_err(format!(
                    "{what} index {i} out of range for size {n}"
                )))
            } else {
                Ok(k as usize)
            }
        };
        Ok(norm(e, self.envs, "env")? * self.per_env + norm(j, self.per_env, "joint")?)
    }

    fn where_(&self, i: usize) -> String {
        let (e, j) = env_joint(i, self.per_env);
        format!("joint ({e}, {j})")
    }

    /// The `out` array (checked) or a new zeroed one.
    fn out_array<'py>(
        &self,
        py: Python<'py>,
        out: Option<Bound<'py, PyArray2<f64>>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        match out {
            Some(o) => {
                check_layout("out", o.as_untyped(), &self.shape())?;
                Ok(o)
            }
            None => Ok(PyArray2::zeros(py, self.shape(), false)),
        }
    }

    /// Steps every joint `i` by `step(i, joint)` with the GIL released (in parallel if asked
    /// and worth it), its torque written into `out` (checked) or a new array, which is
    /// returned. The inputs are checked before: this is where joints move.
    fn step_each<'py, F>(
        &mut self,
        py: Python<'py>,
        out: Option<Bound<'py, PyArray2<f64>>>,
        step: F,
    ) -> PyResult<Bound<'py, PyArray2<f64>>>
    where
        F: Fn(usize, &mut SeaJoint) -> Result<f64, String> + Sync + Send,
    {
        let out = self.out_array(py, out)?;
        let mut rw = out
            .try_readwrite()
            .map_err(|e| value_err(format!("out: {e} (out must not be an input array)")))?;
        let os = rw
            .as_slice_mut()
            .map_err(|e| value_err(format!("out: {e}")))?;
        let parallel = self.parallel;
        let joints = &mut self.joints;
        let res = py.detach(|| for_each_joint(joints, os, parallel, step));
        drop(rw);
        res.map_err(value_err)?;
        Ok(out)
    }

    /// Sets `make(i)` as the command of every joint the mask selects, after checking them all.
    fn set_commands(
        &mut self,
        mask: Option<&Bound<'_, PyAny>>,
        make: impl Fn(usize) -> Command,
    ) -> PyResult<()> {
        let mask = mask_vec(mask, self.shape())?;
        let selected = |i: usize| mask.as_ref().is_none_or(|m| m[i]);
        let mut cmds = Vec::with_capacity(self.n());
        for i in 0..self.n() {
            let c = make(i);
            if selected(i) && !c.is_finite() {
                return Err(value_err(format!(
                    "{}: command {} has a non-finite value",
                    self.where_(i),
                    crate::command::command_repr(&c)
                )));
            }
            cmds.push(c);
        }
        for (i, (j, c)) in self.joints.iter_mut().zip(cmds).enumerate() {
            if selected(i) {
                j.set_command(c).map_err(sea_err)?;
            }
        }
        Ok(())
    }

    fn telemetry<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&SeaJoint) -> f64,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let v: Vec<f64> = self.joints.iter().map(f).collect();
        PyArray1::from_vec(py, v).reshape(self.shape())
    }

    fn build(
        params: ActuatorParams,
        envs: usize,
        per_env: usize,
        seed: u64,
        parallel: bool,
    ) -> PyResult<Self> {
        let n = envs
            .checked_mul(per_env)
            .ok_or_else(|| value_err("shape is too large"))?;
        params.validate().map_err(sea_err)?;
        let joints = (0..n)
            .map(|i| SeaJoint::with_seed(params.clone(), seed.wrapping_add(i as u64)))
            .collect::<Result<Vec<_>, _>>()
            .map_err(sea_err)?;
        Ok(Self {
            params,
            envs,
            per_env,
            seed,
            parallel,
            joints,
        })
    }
}

#[pymethods]
impl PyBank {
    #[new]
    #[pyo3(signature = (params, shape, seed = 0, parallel = true))]
    fn new(
        params: &Bound<'_, PyParams>,
        shape: (usize, usize),
        seed: u64,
        parallel: bool,
    ) -> PyResult<Self> {
        Self::build(params.get().inner.clone(), shape.0, shape.1, seed, parallel)
    }

    /// `(envs, joints)`.
    #[getter(shape)]
    fn shape_py(&self) -> (usize, usize) {
        (self.envs, self.per_env)
    }

    /// Total number of joints, `envs * joints`.
    #[getter]
    fn size(&self) -> usize {
        self.n()
    }

    fn __len__(&self) -> usize {
        self.n()
    }

    /// The joints' parameters.
    #[getter]
    fn params(&self) -> PyParams {
        PyParams::new(self.params.clone())
    }

    /// Every joint's current sensor-noise seed, a uint64 array `(envs, joints)`.
    fn seeds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u64>>> {
        let v: Vec<u64> = self.joints.iter().map(SeaJoint::seed).collect();
        PyArray1::from_vec(py, v).reshape(self.shape())
    }

    /// Advances every joint by `dt` (s) with the loads at angles `q` (rad) moving at `qd`
    /// (rad/s), both `(envs, joints)` float64 arrays; returns the mean torques on the loads,
    /// N·m, `(envs, joints)` (written into `out` if given). Explicit coupling, as
    /// `SeaJoint.step`.
    #[pyo3(signature = (dt, q, qd, out = None))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        dt: f64,
        q: PyReadonlyArray2<'py, f64>,
        qd: PyReadonlyArray2<'py, f64>,
        out: Option<Bound<'py, PyArray2<f64>>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let shape = self.shape();
        check_dt(dt)?;
        let qs = slice2("q", &q, shape)?;
        let qds = slice2("qd", &qd, shape)?;
        for (name, s) in [("q", qs), ("qd", qds)] {
            if let Some(i) = crate::arrays::first_non_finite(s) {
                return Err(value_err(format!(
                    "{name}[{}, {}] = {} is not finite",
                    i / self.per_env,
                    i % self.per_env,
                    s[i]
                )));
            }
        }
        self.step_each(py, out, |i, j| {
            j.step(dt, qs[i], qds[i]).map_err(|e| e.to_string())
        })
    }

    /// The energy-consistent coupled step (`SeaJoint.step_coupled`) of every joint, each on
    /// its own 1-DOF body: `q` (rad), `qd` (rad/s) at the start of the step, `(envs, joints)`
    /// arrays; `inv_inertia` (1/(kg·m²), >= 0) and `dv_other` (rad/s) each a number or an
    /// `(envs, joints)` array; `substeps` symplectic-Euler sub-steps of the host per step.
    /// Returns the torques to apply over the step, N·m (written into `out` if given).
    #[pyo3(signature = (dt, q, qd, inv_inertia, dv_other = None, substeps = 1, out = None))]
    #[allow(clippy::too_many_arguments)]
    fn step_coupled<'py>(
        &mut self,
        py: Python<'py>,
        dt: f64,
        q: PyReadonlyArray2<'py, f64>,
        qd: PyReadonlyArray2<'py, f64>,
        inv_inertia: &Bound<'py, PyAny>,
        dv_other: Option<&Bound<'py, PyAny>>,
        substeps: usize,
        out: Option<Bound<'py, PyArray2<f64>>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let shape = self.shape();
        check_dt(dt)?;
        if substeps == 0 {
            return Err(value_err(
                "substeps = 0: the host takes at least one sub-step per step",
            ));
        }
        let qs = slice2("q", &q, shape)?;
        let qds = slice2("qd", &qd, shape)?;
        let w = PerJoint::extract("inv_inertia", inv_inertia, shape)?;
        let dv = PerJoint::extract_or("dv_other", dv_other, shape, 0.0)?;
        let wv = w.view()?;
        let dvv = dv.view()?;
        for (name, s) in [
            ("q", PerJointView::Slice(qs)),
            ("qd", PerJointView::Slice(qds)),
            ("dv_other", dvv),
        ] {
            if let Some(i) = s.first_non_finite() {
                return Err(value_err(format!(
                    "{name}: value at {} = {} is not finite",
                    self.where_(i),
                    s.at(i)
                )));
            }
        }
        if let Some(i) = wv.first_failing(|x| x.is_finite() && x >= 0.0) {
            return Err(value_err(format!(
                "inv_inertia: value at {} = {} must be finite and >= 0",
                self.where_(i),
                wv.at(i)
            )));
        }
        let spec = StepSpec { dt_s: dt, substeps };
        self.step_each(py, out, |i, j| {
            let dof = DofInput {
                angle_rad: qs[i],
                velocity_rad_s: qds[i],
                other_dv_rad_s: dvv.at(i),
            };
            coupling::step_one(j, spec, dof, wv.at(i))
                .map(|o| o.torque_nm)
                .map_err(|e| e.to_string())
        })
    }

    /// Closed-loop output torque `torque_nm` (N·m; a number or an array) for the joints the
    /// mask selects (all if None).
    #[pyo3(signature = (torque_nm, mask = None))]
    fn set_torque(
        &mut self,
        torque_nm: &Bound<'_, PyAny>,
        mask: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let t = PerJoint::extract("torque_nm", torque_nm, self.shape())?;
        let t = t.view()?;
        self.set_commands(mask, |i| Command::Torque { torque_nm: t.at(i) })
    }

    /// Open-loop motor torque at the joint `torque_nm` (N·m; a number or an array).
    #[pyo3(signature = (torque_nm, mask = None))]
    fn set_motor_torque(
        &mut self,
        torque_nm: &Bound<'_, PyAny>,
        mask: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let t = PerJoint::extract("torque_nm", torque_nm, self.shape())?;
        let t = t.view()?;
        self.set_commands(mask, |i| Command::MotorTorque { torque_nm: t.at(i) })
    }

    /// Position commands: `target_rad` (rad), `velocity_rad_s` (rad/s, default 0) and
    /// `feedforward_nm` (N·m, default 0), each a number or an array.
    #[pyo3(signature = (target_rad, velocity_rad_s = None, feedforward_nm = None, mask = None))]
    fn set_position(
        &mut self,
        target_rad: &Bound<'_, PyAny>,
        velocity_rad_s: Option<&Bound<'_, PyAny>>,
        feedforward_nm: Option<&Bound<'_, PyAny>>,
        mask: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let s = self.shape();
        let t = PerJoint::extract("target_rad", target_rad, s)?;
        let v = PerJoint::extract_or("velocity_rad_s", velocity_rad_s, s, 0.0)?;
        let f = PerJoint::extract_or("feedforward_nm", feedforward_nm, s, 0.0)?;
        let (t, v, f) = (t.view()?, v.view()?, f.view()?);
        self.set_commands(mask, |i| Command::Position {
            target_rad: t.at(i),
            velocity_rad_s: v.at(i),
            feedforward_nm: f.at(i),
        })
    }

    /// Impedance commands: `stiffness_nm_per_rad` (N·m/rad), `damping_nm_s_per_rad`
    /// (N·m·s/rad), `equilibrium_rad` (rad, default 0), `bias_nm` (N·m, default 0), each a
    /// number or an array.
    #[pyo3(signature = (stiffness_nm_per_rad, damping_nm_s_per_rad, equilibrium_rad = None, bias_nm = None, mask = None))]
    fn set_impedance(
        &mut self,
        stiffness_nm_per_rad: &Bound<'_, PyAny>,
        damping_nm_s_per_rad: &Bound<'_, PyAny>,
        equilibrium_rad: Option<&Bound<'_, PyAny>>,
        bias_nm: Option<&Bound<'_, PyAny>>,
        mask: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let s = self.shape();
        let k = PerJoint::extract("stiffness_nm_per_rad", stiffness_nm_per_rad, s)?;
        let b = PerJoint::extract("damping_nm_s_per_rad", damping_nm_s_per_rad, s)?;
        let e = PerJoint::extract_or("equilibrium_rad", equilibrium_rad, s, 0.0)?;
        let t = PerJoint::extract_or("bias_nm", bias_nm, s, 0.0)?;
        let (k, b, e, t) = (k.view()?, b.view()?, e.view()?, t.view()?);
        self.set_commands(mask, |i| Command::Impedance {
            stiffness_nm_per_rad: k.at(i),
            damping_nm_s_per_rad: b.at(i),
            equilibrium_rad: e.at(i),
            bias_nm: t.at(i),
        })
    }

    /// Motor unpowered for the joints the mask selects (all if None).
    #[pyo3(signature = (mask = None))]
    fn set_off(&mut self, mask: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        self.set_commands(mask, |_| Command::Off)
    }

    /// One command object (`Torque(1.0)`, ...) for the joints the mask selects (all if None).
    #[pyo3(signature = (command, mask = None))]
    fn set_command(
        &mut self,
        command: &Bound<'_, PyAny>,
        mask: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let c = command_from_py(command)?;
        self.set_commands(mask, |_| c)
    }

    /// The command of joint `(env, joint)` (negative indices count from the end).
    fn command<'py>(&self, py: Python<'py>, env: i64, joint: i64) -> PyResult<Bound<'py, PyAny>> {
        let i = self.flat_index(env, joint)?;
        command_to_py(py, self.joints[i].command())
    }

    /// Resets the joints the mask selects (all if None), as `SeaJoint.reset`: each value a
    /// number or an `(envs, joints)` array (load angle rad, load velocity rad/s, deflection
    /// rad, motor velocity rad/s). `seed=None` re-seeds each joint's noise from its own seed;
    /// an int gives joint `(e, j)` the seed `seed + e*joints + j` (and becomes the bank's base
    /// seed when no mask is given). Commands are kept. All values are checked first.
    #[pyo3(signature = (mask = None, load_angle_rad = None, load_velocity_rad_s = None, deflection_rad = None, motor_velocity_rad_s = None, seed = None))]
    #[allow(clippy::too_many_arguments)]
    fn reset(
        &mut self,
        mask: Option<&Bound<'_, PyAny>>,
        load_angle_rad: Option<&Bound<'_, PyAny>>,
        load_velocity_rad_s: Option<&Bound<'_, PyAny>>,
        deflection_rad: Option<&Bound<'_, PyAny>>,
        motor_velocity_rad_s: Option<&Bound<'_, PyAny>>,
        seed: Option<u64>,
    ) -> PyResult<()> {
        let s = self.shape();
        let m = mask_vec(mask, s)?;
        let a = PerJoint::extract_or("load_angle_rad", load_angle_rad, s, 0.0)?;
        let v = PerJoint::extract_or("load_velocity_rad_s", load_velocity_rad_s, s, 0.0)?;
        let d = PerJoint::extract_or("deflection_rad", deflection_rad, s, 0.0)?;
        let w = PerJoint::extract_or("motor_velocity_rad_s", motor_velocity_rad_s, s, 0.0)?;
        let (a, v, d, w) = (a.view()?, v.view()?, d.view()?, w.view()?);
        let selected = |i: usize| m.as_ref().is_none_or(|m| m[i]);
        for (name, x) in [
            ("load_angle_rad", a),
            ("load_velocity_rad_s", v),
            ("deflection_rad", d),
            ("motor_velocity_rad_s", w),
        ] {
            if let Some(i) = (0..self.n()).find(|&i| selected(i) && !x.at(i).is_finite()) {
                return Err(value_err(format!(
                    "{name}: value at {} = {} is not finite",
                    self.where_(i),
                    x.at(i)
                )));
            }
        }
        let mut next = self.joints.clone();
        for (i, j) in next.iter_mut().enumerate() {
            if !selected(i) {
                continue;
            }
            let to = JointReset {
                load_angle_rad: a.at(i),
                load_velocity_rad_s: v.at(i),
                deflection_rad: d.at(i),
                motor_velocity_rad_s: w.at(i),
            };
            let sd = seed.map(|b| self.seed_of(b, i));
            j.reset_to(&to, sd)
                .map_err(|e| value_err(format!("{}: {e}", self.where_(i))))?;
        }
        self.joints = next;
        if let (Some(b), None) = (seed, &m) {
            self.seed = b;
        }
        Ok(())
    }

    /// Resets the joints the mask selects at rest, with the loads at `load_angle_rad` (rad)
    /// and the springs twisted to hold `torque_nm` (N·m), as `SeaJoint.reset_holding`; each
    /// value a number or an array.
    #[pyo3(signature = (load_angle_rad, torque_nm, mask = None))]
    fn reset_holding(
        &mut self,
        load_angle_rad: &Bound<'_, PyAny>,
        torque_nm: &Bound<'_, PyAny>,
        mask: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let s = self.shape();
        let m = mask_vec(mask, s)?;
        let a = PerJoint::extract("load_angle_rad", load_angle_rad, s)?;
        let t = PerJoint::extract("torque_nm", torque_nm, s)?;
        let (a, t) = (a.view()?, t.view()?);
        let mut next = self.joints.clone();
        for (i, j) in next.iter_mut().enumerate() {
            if m.as_ref().is_none_or(|m| m[i]) {
                j.reset_holding(a.at(i), t.at(i))
                    .map_err(|e| value_err(format!("{}: {e}", self.where_(i))))?;
            }
        }
        self.joints = next;
        Ok(())
    }

    /// Every joint's flat state, a new float64 array `(envs, joints, STATE_LEN)`.
    fn get_state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let len = SeaJoint::STATE_LEN;
        let mut v = vec![0.0; self.n() * len];
        for (j, chunk) in self.joints.iter().zip(v.chunks_exact_mut(len)) {
            j.write_state(chunk).map_err(sea_err)?;
        }
        PyArray1::from_vec(py, v).reshape([self.envs, self.per_env, len])
    }

    /// Restores every joint from a float64 array `(envs, joints, STATE_LEN)` written by
    /// `get_state` of a bank with the same parameters (any joint's state may come from any
    /// joint or `SeaJoint` of these parameters; its seed and command come along). All or
    /// nothing: a bad state of any joint raises `SeaError` naming it and changes no joint.
    fn set_state(&mut self, state: PyReadonlyArray3<'_, f64>) -> PyResult<()> {
        let len = SeaJoint::STATE_LEN;
        let shape = [self.envs, self.per_env, len];
        if state.shape() != shape {
            return Err(value_err(format!(
                "state has shape {}, expected {}",
                crate::arrays::shape_str(state.shape()),
                crate::arrays::shape_str(&shape)
            )));
        }
        let owned: Vec<f64>;
        let flat: &[f64] = match state.as_slice() {
            Ok(s) if state.is_c_contiguous() => s,
            _ => {
                owned = state.as_array().iter().copied().collect();
                &owned
            }
        };
        let mut next = self.joints.clone();
        for (i, (j, chunk)) in next.iter_mut().zip(flat.chunks_exact(len)).enumerate() {
            j.read_state(chunk)
                .map_err(|e| value_err(format!("{}: {e}", self.where_(i))))?;
        }
        self.joints = next;
        Ok(())
    }

    /// A copy of joint `(env, joint)` as a `SeaJoint` (negative indices count from the end).
    fn get_joint(&self, env: i64, joint: i64) -> PyResult<PyJoint> {
        let i = self.flat_index(env, joint)?;
        Ok(PyJoint {
            inner: self.joints[i].clone(),
        })
    }

    /// Replaces joint `(env, joint)` by a copy of `joint` (a `SeaJoint` with the bank's
    /// parameters; its seed, state and command come along).
    fn set_joint(&mut self, env: i64, joint: i64, value: PyRef<'_, PyJoint>) -> PyResult<()> {
        let i = self.flat_index(env, joint)?;
        if value.inner.params() != &self.params {
            return Err(value_err(format!(
                "the joint has other actuator parameters ({:?}) than the bank's ({:?})",
                value.inner.params().name,
                self.params.name
            )));
        }
        self.joints[i] = value.inner.clone();
        Ok(())
    }

    // --- telemetry, each an (envs, joints) array -------------------------------------------

    /// Simulated time of each joint since its last reset, s.
    fn time_s<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::time_s)
    }

    /// Controller ticks since the last reset (uint64).
    fn ticks<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u64>>> {
        let v: Vec<u64> = self.joints.iter().map(SeaJoint::ticks).collect();
        PyArray1::from_vec(py, v).reshape(self.shape())
    }

    /// Motor-side angles at the joint, rad.
    fn motor_angle_rad<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::motor_angle_rad)
    }

    /// Motor-side velocities at the joint, rad/s.
    fn motor_velocity_rad_s<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::motor_velocity_rad_s)
    }

    /// Deflections `θ_m − θ_l`, rad.
    fn deflection_rad<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::deflection_rad)
    }

    /// Spring twists (deflection less the backlash band), rad.
    fn spring_twist_rad<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::spring_twist_rad)
    }

    /// Torques the springs transmit to the loads now, N·m.
    fn load_torque_nm<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::load_torque_nm)
    }

    /// Winding currents, A.
    fn current_a<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::current_a)
    }

    /// Currents the controllers last asked for, A.
    fn desired_current_a<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::desired_current_a)
    }

    /// Motor-side kinetic energies, J.
    fn kinetic_energy_j<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::kinetic_energy_j)
    }

    /// Spring energies, J.
    fn spring_energy_j<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::spring_energy_j)
    }

    /// Magnetic energies in the windings, J.
    fn magnetic_energy_j<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::magnetic_energy_j)
    }

    /// Kinetic plus spring energies, J.
    fn stored_energy_j<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::stored_energy_j)
    }

    /// Mechanical energy balances (zero up to round-off), J.
    fn mechanical_residual_j<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.telemetry(py, SeaJoint::mechanical_residual_j)
    }

    /// The energy ledgers as a dict of `(envs, joints)` arrays (J): `electrical_input_j`,
    /// `motor_work_j`, `winding_loss_j`, `gearbox_loss_j`, `friction_loss_j`, `spring_loss_j`,
    /// `load_work_j`.
    fn energy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, (name, _)) in sea_joint::EnergyLedger::default()
            .named()
            .iter()
            .enumerate()
        {
            d.set_item(*name, self.telemetry(py, |j| j.energy().named()[k].1)?)?;
        }
        Ok(d)
    }

    /// Peak ratios and episode counts of the limit monitors as a dict of `(envs, joints)`
    /// arrays: `<monitor>_count` (uint32 as int64) and `<monitor>_peak_ratio` (|quantity| /
    /// limit; physical for the saturations too), for `spring_yield`, `gearbox_overload`,
    /// `gearbox_continuous`, `current_saturation`, `voltage_saturation`.
    fn events<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, (name, _)) in sea_joint::JointEvents::default().named().iter().enumerate() {
            let counts: Vec<i64> = self
                .joints
                .iter()
                .map(|j| i64::from(j.events().named()[k].1.count))
                .collect();
            d.set_item(
                format!("{name}_count"),
                PyArray1::from_vec(py, counts).reshape(self.shape())?,
            )?;
            d.set_item(
                format!("{name}_peak_ratio"),
                self.telemetry(py, |j| j.events().named()[k].1.peak_ratio)?,
            )?;
        }
        Ok(d)
    }

    /// An independent copy of the bank (every joint continues bit for bit).
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }

    /// Pickles as `SeaBank(params, shape, seed, parallel)` and `__setstate__` of every joint's
    /// seed, state and command.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        let py = slf.py();
        let this = slf.borrow();
        let args = vec![
            (this.envs, this.per_env).into_pyobject(py)?.into_any(),
            this.seed.into_pyobject(py)?.into_any(),
            pyo3::types::PyBool::new(py, this.parallel)
                .to_owned()
                .into_any(),
        ];
        let seeds: Vec<u64> = this.joints.iter().map(SeaJoint::seed).collect();
        let mut states = Vec::with_capacity(this.n() * SeaJoint::STATE_LEN);
        let cmds = PyList::empty(py);
        for j in &this.joints {
            states.extend(write_state_vec(j)?);
            cmds.append(command_to_py(py, j.command())?)?;
        }
        let state = vec![
            PyList::new(py, seeds)?.into_any(),
            PyBytes::new(py, &state_to_bytes(&states)).into_any(),
            cmds.into_any(),
        ];
        reduce_with_params(slf, &this.params, args, state)
    }

    fn __setstate__(&mut self, state: &Bound<'_, PyTuple>) -> PyResult<()> {
        let (seeds, bytes, cmds): (Vec<u64>, Vec<u8>, Vec<Bound<'_, PyAny>>) = state.extract()?;
        let flat = state_from_bytes(&bytes)?;
        let n = self.n();
        if seeds.len() != n || cmds.len() != n || flat.len() != n * SeaJoint::STATE_LEN {
            return Err(value_err(format!(
                "pickled bank state does not fit a bank of {n} joints"
            )));
        }
        let mut next = Vec::with_capacity(n);
        for (i, ((seed, cmd), chunk)) in seeds
            .iter()
            .zip(&cmds)
            .zip(flat.chunks_exact(SeaJoint::STATE_LEN))
            .enumerate()
        {
            let mut j = SeaJoint::with_seed(self.params.clone(), *seed).map_err(sea_err)?;
            j.set_command(command_from_py(cmd)?).map_err(sea_err)?;
            j.read_state(chunk)
                .map_err(|e| value_err(format!("{}: {e}", self.where_(i))))?;
            next.push(j);
        }
        self.joints = next;
        Ok(())
    }

    fn __repr__(&self) -> String {
        format!(
            "SeaBank(params={}, shape=({}, {}), seed={}, parallel={})",
            crate::command::py_str_repr(&self.params.name),
            self.envs,
            self.per_env,
            self.seed,
            if self.parallel { "True" } else { "False" }
        )
    }
}
