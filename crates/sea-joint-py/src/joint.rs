//! `SeaJoint`: one steppable joint, with its telemetry, flat state and pickling.

use numpy::{PyArray1, PyArrayLike1};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyTuple, PyType};
use sea_joint::coupling::{self, DofInput, StepSpec};
use sea_joint::{
    ActuatorParams, EnergyLedger, JointEvents, JointReset, JointStats, LimitMonitor, SeaJoint,
};

use crate::command::{command_from_py, command_repr, command_to_py, float_repr};
use crate::coupled::PyDofOutput;
use crate::errors::{sea_err, value_err};
use crate::params::PyParams;

/// One series elastic actuator joint with its embedded controller.
///
/// `SeaJoint(params, seed=None)`: at rest, zero spring twist, load at angle 0, command
/// `Off()`. `seed` (an int in [0, 2**64)) seeds the sensor noise; `None` takes the parameters'
/// own `params.seed`. Two joints with the same parameters, seed and inputs give the same
/// torques bit for bit.
///
/// Each call advances the joint by the host's step `dt` (s) while the load (the link the
/// actuator drives) is at angle `q` (rad) moving at `qd` (rad/s); the joint returns the mean
/// torque it applied to the load over the step, N·m, positive along the joint axis. Its
/// controller ticks at its own rate whatever `dt` is.
///
/// - `step(dt, q, qd)`: the joint sees the load moving linearly from `q` at `qd`: an engine that
///   applies the torque over its next step with `q`, `qd` from the step's start loses energy
///   (see `step_coupled`).
/// - `step_coupled(dt, q, qd, inv_inertia, dv_other=0.0, substeps=1)`: the energy-consistent
///   step for a host that integrates the DOF with `substeps` sub-steps of symplectic Euler and
///   holds the torque over the step (MuJoCo's Euler integrator: `substeps=1`).
///
/// The flat state (`get_state`/`set_state`, `STATE_LEN` float64 values) holds everything that
/// changes as the joint runs (seed, noise generator, command, clock, ledger, events, coupling
/// memory) and a digest of the parameters, not the parameters themselves: restored into a joint
/// with the same parameters it continues bit for bit. `copy()` and pickling do the same
/// (pickling stores the parameters' TOML, the seed, the state and the command).
#[pyclass(name = "SeaJoint", module = "sea_joint")]
#[derive(Debug, Clone)]
pub struct PyJoint {
    pub(crate) inner: SeaJoint,
}

pub(crate) fn write_state_vec(j: &SeaJoint) -> PyResult<Vec<f64>> {
    let mut buf = vec![0.0; SeaJoint::STATE_LEN];
    j.write_state(&mut buf).map_err(sea_err)?;
    Ok(buf)
}

pub(crate) fn state_to_bytes(state: &[f64]) -> Vec<u8> {
    state.iter().flat_map(|x| x.to_le_bytes()).collect()
}

pub(crate) fn state_from_bytes(bytes: &[u8]) -> PyResult<Vec<f64>> {
    if bytes.len() % 8 != 0 {
        return Err(value_err(format!(
            "pickled state has {} bytes, not a whole number of float64 values",
            bytes.len()
        )));
    }
    Ok(bytes
        .chunks_exact(8)
        .map(|c| {
            let mut b = [0u8; 8];
            b.copy_from_slice(c);
            f64::from_le_bytes(b)
        })
        .collect())
}

/// What `__reduce__` returns: the class, the arguments to call it with, and the argument of
/// `__setstate__`.
pub(crate) type Reduced<'py> = (Bound<'py, PyType>, Bound<'py, PyTuple>, Bound<'py, PyTuple>);

/// `__reduce__` of an object that is remade as `cls(params, *args)` followed by
/// `__setstate__(state)`.
pub(crate) fn reduce_with_params<'py, T: pyo3::PyClass>(
    slf: &Bound<'py, T>,
    params: &ActuatorParams,
    args: Vec<Bound<'py, PyAny>>,
    state: Vec<Bound<'py, PyAny>>,
) -> PyResult<Reduced<'py>> {
    let py = slf.py();
    let mut all = vec![Bound::new(py, PyParams::new(params.clone()))?.into_any()];
    all.extend(args);
    Ok((
        slf.as_any().get_type(),
        PyTuple::new(py, all)?,
        PyTuple::new(py, state)?,
    ))
}

/// A 1-D float64 array-like as a contiguous vector.
pub(crate) fn array_like_vec(a: &PyArrayLike1<'_, f64>) -> Vec<f64> {
    match a.as_slice() {
        Ok(s) => s.to_vec(),
        Err(_) => a.as_array().iter().copied().collect(),
    }
}

#[pymethods]
impl PyJoint {
    /// `STATE_LEN`: length of the flat state, the same for every joint.
    #[classattr]
    const STATE_LEN: usize = SeaJoint::STATE_LEN;

    #[new]
    #[pyo3(signature = (params, seed = None))]
    fn new(params: &Bound<'_, PyParams>, seed: Option<u64>) -> PyResult<Self> {
        let p = params.get().inner.clone();
        let inner = match seed {
            Some(s) => SeaJoint::with_seed(p, s),
            None => SeaJoint::new(p),
        }
        .map_err(sea_err)?;
        Ok(Self { inner })
    }

    /// The joint's parameters.
    #[getter]
    fn params(&self) -> PyParams {
        PyParams::new(self.inner.params().clone())
    }

    /// The sensor-noise seed (applied at construction and at every reset).
    #[getter]
    fn seed(&self) -> u64 {
        self.inner.seed()
    }

    /// Replaces the command (`Off()`, `MotorTorque(τ)`, `Torque(τ)`, `Impedance(K, B, θ0, τ_bias)`
    /// or `Position(θ, θ̇, τ_ff)`); it takes effect at the controller's next tick.
    fn set_command(&mut self, command: &Bound<'_, PyAny>) -> PyResult<()> {
        let c = command_from_py(command)?;
        self.inner.set_command(c).map_err(sea_err)
    }

    /// The command in force (settable: `joint.command = Torque(1.0)`).
    #[getter(command)]
    fn command_get<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        command_to_py(py, self.inner.command())
    }

    #[setter(command)]
    fn command_set(&mut self, command: &Bound<'_, PyAny>) -> PyResult<()> {
        self.set_command(command)
    }

    /// Advances the joint by `dt` (s, finite and > 0) while the load moves linearly from angle
    /// `q` (rad) at velocity `qd` (rad/s). Returns the mean torque on the load over the step,
    /// N·m. (Explicit coupling: see `step_coupled` for the energy-consistent one.)
    fn step(&mut self, dt: f64, q: f64, qd: f64) -> PyResult<f64> {
        self.inner.step(dt, q, qd).map_err(sea_err)
    }

    /// The energy-consistent coupled step (`sea_joint::coupling::step_one`) for a host that
    /// integrates this DOF with `substeps` sub-steps of symplectic Euler over `dt` (s) holding
    /// the returned torque: `q` (rad) and `qd` (rad/s) are the DOF's angle and velocity at the
    /// start of the step, `inv_inertia` the inverse of its effective inertia (1/(kg·m²), >= 0:
    /// the diagonal entry of M⁻¹), `dv_other` the change of `qd` (rad/s) every other force will
    /// cause over the step. Returns the torque to apply over the step, N·m.
    #[pyo3(signature = (dt, q, qd, inv_inertia, dv_other = 0.0, substeps = 1))]
    fn step_coupled(
        &mut self,
        dt: f64,
        q: f64,
        qd: f64,
        inv_inertia: f64,
        dv_other: f64,
        substeps: usize,
    ) -> PyResult<f64> {
        let full = self.step_coupled_full(dt, q, qd, inv_inertia, dv_other, substeps)?;
        Ok(full.inner.torque_nm)
    }

    /// `step_coupled` returning the whole `DofOutput` (torque, the shifted angle and mean
    /// velocity the joint was stepped with, and `dt·W·τ`).
    #[pyo3(signature = (dt, q, qd, inv_inertia, dv_other = 0.0, substeps = 1))]
    fn step_coupled_full(
        &mut self,
        dt: f64,
        q: f64,
        qd: f64,
        inv_inertia: f64,
        dv_other: f64,
        substeps: usize,
    ) -> PyResult<PyDofOutput> {
        let dof = DofInput {
            angle_rad: q,
            velocity_rad_s: qd,
            other_dv_rad_s: dv_other,
        };
        let spec = StepSpec { dt_s: dt, substeps };
        coupling::step_one(&mut self.inner, spec, dof, inv_inertia)
            .map(PyDofOutput::from)
            .map_err(sea_err)
    }

    /// Places the load at `load_angle_rad` (rad) moving at `load_velocity_rad_s` (rad/s) and
    /// the motor side at `load_angle_rad + deflection_rad` moving at `motor_velocity_rad_s`;
    /// resets the sensors (re-seeding their noise), the controller, the clock, the ledger and
    /// the events. `seed`, if given, becomes the joint's seed. The command is kept.
    #[pyo3(signature = (load_angle_rad = 0.0, load_velocity_rad_s = 0.0, deflection_rad = 0.0, motor_velocity_rad_s = 0.0, seed = None))]
    fn reset(
        &mut self,
        load_angle_rad: f64,
        load_velocity_rad_s: f64,
        deflection_rad: f64,
        motor_velocity_rad_s: f64,
        seed: Option<u64>,
    ) -> PyResult<()> {
        let to = JointReset {
            load_angle_rad,
            load_velocity_rad_s,
            deflection_rad,
            motor_velocity_rad_s,
        };
        self.inner.reset_to(&to, seed).map_err(sea_err)
    }

    /// Resets the joint at rest with the load at `load_angle_rad` (rad) and the spring twisted
    /// to hold `torque_nm` (N·m) on it (backlash taken up on that side).
    fn reset_holding(&mut self, load_angle_rad: f64, torque_nm: f64) -> PyResult<()> {
        self.inner
            .reset_holding(load_angle_rad, torque_nm)
            .map_err(sea_err)
    }

    /// The flat state: a new float64 array of `STATE_LEN` values.
    fn get_state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(PyArray1::from_vec(py, write_state_vec(&self.inner)?))
    }

    /// Restores a flat state written by `get_state` of a joint with the same parameters (any
    /// 1-D float64 array or sequence of `STATE_LEN` floats). Raises `SeaError` (and leaves the
    /// joint as it was) for a wrong length, a state of other parameters or a bad value.
    fn set_state(&mut self, state: PyArrayLike1<'_, f64>) -> PyResult<()> {
        let v = array_like_vec(&state);
        self.inner.read_state(&v).map_err(sea_err)
    }

    /// An independent copy that continues bit for bit as this joint would.
    fn copy(&self) -> Self {
        self.clone()
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }

    /// Pickles as `SeaJoint(params, seed)` followed by `__setstate__((state, command))`.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        let py = slf.py();
        let this = slf.borrow();
        let j = &this.inner;
        let seed = j.seed().into_pyobject(py)?.into_any();
        let state = PyBytes::new(py, &state_to_bytes(&write_state_vec(j)?)).into_any();
        let cmd = command_to_py(py, j.command())?;
        reduce_with_params(slf, j.params(), vec![seed], vec![state, cmd])
    }

    fn __setstate__(&mut self, state: &Bound<'_, PyTuple>) -> PyResult<()> {
        let (bytes, cmd): (Vec<u8>, Bound<'_, PyAny>) = state.extract()?;
        let v = state_from_bytes(&bytes)?;
        let mut next = self.inner.clone();
        next.set_command(command_from_py(&cmd)?).map_err(sea_err)?;
        next.read_state(&v).map_err(sea_err)?;
        self.inner = next;
        Ok(())
    }

    fn __repr__(&self) -> String {
        let j = &self.inner;
        format!(
            "SeaJoint(params={}, seed={}, command={}, time_s={}, load_torque_nm={})",
            crate::command::py_str_repr(&j.params().name),
            j.seed(),
            command_repr(&j.command()),
            float_repr(j.time_s()),
            float_repr(j.load_torque_nm()),
        )
    }

    // --- telemetry -----------------------------------------------------------------------

    /// Simulated time since the last reset, s.
    #[getter]
    fn time_s(&self) -> f64 {
        self.inner.time_s()
    }

    /// Controller ticks run since the last reset.
    #[getter]
    fn ticks(&self) -> u64 {
        self.inner.ticks()
    }

    /// Motor-side angle at the joint (after the gearbox), rad.
    #[getter]
    fn motor_angle_rad(&self) -> f64 {
        self.inner.motor_angle_rad()
    }

    /// Motor-side velocity at the joint, rad/s.
    #[getter]
    fn motor_velocity_rad_s(&self) -> f64 {
        self.inner.motor_velocity_rad_s()
    }

    /// Deflection `θ_m − θ_l` (backlash band included), rad.
    #[getter]
    fn deflection_rad(&self) -> f64 {
        self.inner.deflection_rad()
    }

    /// Twist of the spring itself (the deflection less the backlash band), rad.
    #[getter]
    fn spring_twist_rad(&self) -> f64 {
        self.inner.spring_twist_rad()
    }

    /// Torque the spring transmits to the load now, N·m.
    #[getter]
    fn load_torque_nm(&self) -> f64 {
        self.inner.load_torque_nm()
    }

    /// Winding current, A.
    #[getter]
    fn current_a(&self) -> f64 {
        self.inner.current_a()
    }

    /// The current the controller last asked for, A.
    #[getter]
    fn desired_current_a(&self) -> f64 {
        self.inner.desired_current_a()
    }

    /// Motor-side kinetic energy, J.
    #[getter]
    fn kinetic_energy_j(&self) -> f64 {
        self.inner.kinetic_energy_j()
    }

    /// Elastic energy in the spring, J.
    #[getter]
    fn spring_energy_j(&self) -> f64 {
        self.inner.spring_energy_j()
    }

    /// Magnetic energy in the winding, J.
    #[getter]
    fn magnetic_energy_j(&self) -> f64 {
        self.inner.magnetic_energy_j()
    }

    /// Kinetic plus spring energy, J.
    #[getter]
    fn stored_energy_j(&self) -> f64 {
        self.inner.stored_energy_j()
    }

    /// Mechanical energy balance `motor_work − Δstored − losses − load_work`, J (zero up to
    /// round-off).
    #[getter]
    fn mechanical_residual_j(&self) -> f64 {
        self.inner.mechanical_residual_j()
    }

    /// Cumulative energy flows since the last reset (an `EnergyLedger`, J).
    #[getter]
    fn energy(&self) -> PyEnergyLedger {
        PyEnergyLedger {
            inner: *self.inner.energy(),
        }
    }

    /// Limit monitors as a dict: `spring_yield`, `gearbox_overload`, `gearbox_continuous`,
    /// `current_saturation`, `voltage_saturation`, each a dict with `count`, `first_time_s`
    /// (s or None), `last_time_s` (s or None), `time_over_s` (s), `peak_ratio` (|quantity| /
    /// limit; physical for the saturations too), `peak_time_s` (s) and `active`.
    #[getter]
    fn events<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        events_dict(py, self.inner.events())
    }

    /// Running statistics as a dict: `peak_spring_twist_rad`, `peak_gearbox_torque_nm`,
    /// `peak_current_a`, `gearbox_torque_sq_integral` (N²·m²·s), `gearbox_rms_torque_nm`,
    /// `time_s`, `unresolved_events`.
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        stats_dict(py, self.inner.stats())
    }

    /// What the controller computed at its last tick, as a dict (`tick`, `time_s`,
    /// `desired_torque_nm`, `sensed_torque_nm`, `sensed_torque_rate_nm_per_s`,
    /// `motor_torque_command_nm`, `current_command_a`, `motor_velocity_estimate_rad_s`,
    /// `load_angle_estimate_rad`, `load_velocity_estimate_rad_s`,
    /// `load_acceleration_estimate_rad_s2`, `integral_nm`, `current_limited`, `pwm_duty`).
    #[getter]
    fn telemetry<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        crate::view::fields_dict!(py, self.inner.telemetry() => {
            tick, time_s, desired_torque_nm, sensed_torque_nm, sensed_torque_rate_nm_per_s,
            motor_torque_command_nm, current_command_a, motor_velocity_estimate_rad_s,
            load_angle_estimate_rad, load_velocity_estimate_rad_s,
            load_acceleration_estimate_rad_s2, integral_nm, current_limited, pwm_duty,
        })
    }
}

fn monitor_dict<'py>(py: Python<'py>, m: &LimitMonitor) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("count", m.count)?;
    d.set_item("first_time_s", m.first_time_s)?;
    d.set_item("last_time_s", m.last_time_s)?;
    d.set_item("time_over_s", m.time_over_s)?;
    d.set_item("peak_ratio", m.peak_ratio)?;
    d.set_item("peak_time_s", m.peak_time_s)?;
    d.set_item("active", m.active)?;
    Ok(d)
}

pub(crate) fn events_dict<'py>(py: Python<'py>, e: &JointEvents) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, m) in e.named() {
        d.set_item(name, monitor_dict(py, m)?)?;
    }
    Ok(d)
}

pub(crate) fn stats_dict<'py>(py: Python<'py>, s: &JointStats) -> PyResult<Bound<'py, PyDict>> {
    crate::view::fields_dict!(py, s => {
        peak_spring_twist_rad, peak_gearbox_torque_nm, peak_current_a,
        gearbox_torque_sq_integral, gearbox_rms_torque_nm = s.gearbox_rms_torque_nm(),
        time_s, unresolved_events,
    })
}

/// Cumulative energy flows of a joint since its last reset, J (immutable). With `motor_work`
/// the electromagnetic work on the rotor and `load_work` the work the actuator did on the load,
/// `motor_work = Δ(kinetic + spring) + gearbox_loss + friction_loss + spring_loss + load_work`.
#[pyclass(name = "EnergyLedger", module = "sea_joint", frozen, eq)]
#[derive(Debug, Clone, PartialEq)]
pub struct PyEnergyLedger {
    inner: EnergyLedger,
}

crate::view::field_view! {
    PyEnergyLedger as "EnergyLedger" {
        /// Energy drawn from the supply (negative when regenerating), J.
        electrical_input_j,
        /// Electromagnetic work done on the rotor, J.
        motor_work_j,
        /// Resistive loss in the winding, J.
        winding_loss_j,
        /// Loss in the gear mesh, J.
        gearbox_loss_j,
        /// Motor-side friction loss, J.
        friction_loss_j,
        /// Loss in spring damping and hysteresis, J.
        spring_loss_j,
        /// Work done by the actuator on the load (positive: energy into the world), J.
        load_work_j,
    }

    /// Sum of all dissipation (winding, gearbox, friction, spring), J.
    #[getter]
    fn dissipated_j(&self) -> f64 {
        self.inner.dissipated_j()
    }

    /// The flows as a dict (field name → J).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, value) in self.fields() {
            d.set_item(name, value)?;
        }
        Ok(d)
    }
}
