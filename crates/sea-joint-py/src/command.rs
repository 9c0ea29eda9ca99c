//! The commands: `Off`, `MotorTorque`, `Torque`, `Impedance`, `Position`, all subclasses of
//! `Command`, immutable and picklable.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use sea_joint::Command;

use crate::errors::value_err;

/// What a joint is told to do; held until replaced, taking effect at the controller's next
/// tick. The base class of `Off`, `MotorTorque`, `Torque`, `Impedance` and `Position` (it is
/// not constructed itself). Commands are immutable values: equal when of the same kind with
/// equal fields, hashable, picklable.
#[pyclass(name = "Command", module = "sea_joint", subclass, frozen)]
#[derive(Debug, Clone)]
pub struct PyCommand {
    pub(crate) inner: Command,
}

fn mode(c: &Command) -> &'static str {
    match c {
        Command::Off => "off",
        Command::MotorTorque { .. } => "motor_torque",
        Command::Torque { .. } => "torque",
        Command::Impedance { .. } => "impedance",
        Command::Position { .. } => "position",
    }
}

/// The command's fields, in constructor order, with their names.
fn fields(c: &Command) -> Vec<(&'static str, f64)> {
    match *c {
        Command::Off => vec![],
        Command::MotorTorque { torque_nm } | Command::Torque { torque_nm } => {
            vec![("torque_nm", torque_nm)]
        }
        Command::Impedance {
            stiffness_nm_per_rad,
            damping_nm_s_per_rad,
            equilibrium_rad,
            bias_nm,
        } => vec![
            ("stiffness_nm_per_rad", stiffness_nm_per_rad),
            ("damping_nm_s_per_rad", damping_nm_s_per_rad),
            ("equilibrium_rad", equilibrium_rad),
            ("bias_nm", bias_nm),
        ],
        Command::Position {
            target_rad,
            velocity_rad_s,
            feedforward_nm,
        } => vec![
            ("target_rad", target_rad),
            ("velocity_rad_s", velocity_rad_s),
            ("feedforward_nm", feedforward_nm),
        ],
    }
}

fn class_name(c: &Command) -> &'static str {
    match c {
        Command::Off => "Off",
        Command::MotorTorque { .. } => "MotorTorque",
        Command::Torque { .. } => "Torque",
        Command::Impedance { .. } => "Impedance",
        Command::Position { .. } => "Position",
    }
}

/// `repr` of a command: `Torque(torque_nm=1.5)`.
pub(crate) fn command_repr(c: &Command) -> String {
    fields_repr(class_name(c), &fields(c))
}

/// `repr` of a value class from its keyword arguments: `Name(field=1.5, other=0.0)`.
pub(crate) fn fields_repr(class: &str, fields: &[(&str, f64)]) -> String {
    let args: Vec<String> = fields
        .iter()
        .map(|(name, v)| format!("{name}={}", float_repr(*v)))
        .collect();
    format!("{class}({})", args.join(", "))
}

/// A string as Python's `repr` writes it (single quotes).
pub(crate) fn py_str_repr(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('\'');
    for ch in s.chars() {
        match ch {
            '\\' => out.push_str("\\\\"),
            '\'' => out.push_str("\\'"),
            '\n' => out.push_str("\\n"),
            c if c.is_control() => out.push_str(&format!("\\x{:02x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('\'');
    out
}

/// A float as Python's `repr` writes it (shortest round-trip form, `1.0` not `1`).
pub(crate) fn float_repr(v: f64) -> String {
    if v.is_finite() && v == v.trunc() && v.abs() < 1e16 {
        format!("{v:.1}")
    } else {
        format!("{v:?}")
    }
}

fn checked(c: Command) -> PyResult<PyClassInitializer<PyCommand>> {
    if !c.is_finite() {
        return Err(value_err(format!(
            "{}: every value must be finite",
            command_repr(&c)
        )));
    }
    Ok(PyClassInitializer::from(PyCommand { inner: c }))
}

#[pymethods]
impl PyCommand {
    /// The kind: `"off"`, `"motor_torque"`, `"torque"`, `"impedance"` or `"position"`.
    #[getter]
    fn mode(&self) -> &'static str {
        mode(&self.inner)
    }

    /// The command as a dict: `{"mode": ..., field: value, ...}` (the Rust serde form).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("mode", mode(&self.inner))?;
        for (name, v) in fields(&self.inner) {
            d.set_item(name, v)?;
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        command_repr(&self.inner)
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyCommand>()
            .is_ok_and(|o| o.get().inner == self.inner)
    }

    fn __hash__(&self) -> u64 {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        mode(&self.inner).hash(&mut h);
        for (_, v) in fields(&self.inner) {
            // `+ 0.0` maps -0.0 to 0.0, which compare equal.
            (v + 0.0).to_bits().hash(&mut h);
        }
        h.finish()
    }

    /// Pickles as `type(self)(*fields)`.
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let values: Vec<f64> = fields(&slf.get().inner).iter().map(|f| f.1).collect();
        Ok((slf.get_type().into_any(), PyTuple::new(py, values)?))
    }

    fn __copy__(slf: Py<Self>) -> Py<Self> {
        slf
    }

    fn __deepcopy__(slf: Py<Self>, _memo: &Bound<'_, PyAny>) -> Py<Self> {
        slf
    }
}

/// Motor unpowered: zero current command (a voltage drive then holds zero current against the
/// back-EMF by its feedforward).
#[pyclass(name = "Off", module = "sea_joint", extends = PyCommand, frozen)]
#[derive(Debug)]
pub struct PyOff;

#[pymethods]
impl PyOff {
    #[new]
    fn new() -> PyResult<PyClassInitializer<Self>> {
        Ok(checked(Command::Off)?.add_subclass(PyOff))
    }
}

/// Open-loop motor torque at the joint, N·m: bypasses the torque servo (the current limit and
/// the drive still apply).
#[pyclass(name = "MotorTorque", module = "sea_joint", extends = PyCommand, frozen)]
#[derive(Debug)]
pub struct PyMotorTorque;

#[pymethods]
impl PyMotorTorque {
    #[new]
    fn new(torque_nm: f64) -> PyResult<PyClassInitializer<Self>> {
        Ok(checked(Command::MotorTorque { torque_nm })?.add_subclass(PyMotorTorque))
    }

    /// Motor torque at the joint, N·m.
    #[getter]
    fn torque_nm(slf: PyRef<'_, Self>) -> f64 {
        first(&slf.as_super().inner)
    }
}

/// Closed-loop output torque on the load, N·m (the torque servo).
#[pyclass(name = "Torque", module = "sea_joint", extends = PyCommand, frozen)]
#[derive(Debug)]
pub struct PyTorque;

#[pymethods]
impl PyTorque {
    #[new]
    fn new(torque_nm: f64) -> PyResult<PyClassInitializer<Self>> {
        Ok(checked(Command::Torque { torque_nm })?.add_subclass(PyTorque))
    }

    /// Desired torque on the load, N·m.
    #[getter]
    fn torque_nm(slf: PyRef<'_, Self>) -> f64 {
        first(&slf.as_super().inner)
    }
}

/// A virtual spring and damper about an angle, over the torque servo:
/// `T_d = −K·(θ_l − θ_0) − B·θ̇_l + T_bias`.
#[pyclass(name = "Impedance", module = "sea_joint", extends = PyCommand, frozen)]
#[derive(Debug)]
pub struct PyImpedance;

#[pymethods]
impl PyImpedance {
    #[new]
    #[pyo3(signature = (stiffness_nm_per_rad, damping_nm_s_per_rad, equilibrium_rad = 0.0, bias_nm = 0.0))]
    fn new(
        stiffness_nm_per_rad: f64,
        damping_nm_s_per_rad: f64,
        equilibrium_rad: f64,
        bias_nm: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(checked(Command::Impedance {
            stiffness_nm_per_rad,
            damping_nm_s_per_rad,
            equilibrium_rad,
            bias_nm,
        })?
        .add_subclass(PyImpedance))
    }

    /// Virtual stiffness `K`, N·m/rad.
    #[getter]
    fn stiffness_nm_per_rad(slf: PyRef<'_, Self>) -> f64 {
        nth(&slf.as_super().inner, 0)
    }

    /// Virtual damping `B`, N·m·s/rad.
    #[getter]
    fn damping_nm_s_per_rad(slf: PyRef<'_, Self>) -> f64 {
        nth(&slf.as_super().inner, 1)
    }

    /// Equilibrium angle `θ_0`, rad.
    #[getter]
    fn equilibrium_rad(slf: PyRef<'_, Self>) -> f64 {
        nth(&slf.as_super().inner, 2)
    }

    /// Torque offset `T_bias`, N·m.
    #[getter]
    fn bias_nm(slf: PyRef<'_, Self>) -> f64 {
        nth(&slf.as_super().inner, 3)
    }
}

/// Load angle by the outer position loop over the torque servo:
/// `T_d = K_p·(θ_t − θ_l) + K_d·(θ̇_t − θ̇_l) + T_ff`, limited to the loop's largest torque
/// (gains in the parameters' `controller.position`).
#[pyclass(name = "Position", module = "sea_joint", extends = PyCommand, frozen)]
#[derive(Debug)]
pub struct PyPosition;

#[pymethods]
impl PyPosition {
    #[new]
    #[pyo3(signature = (target_rad, velocity_rad_s = 0.0, feedforward_nm = 0.0))]
    fn new(
        target_rad: f64,
        velocity_rad_s: f64,
        feedforward_nm: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(checked(Command::Position {
            target_rad,
            velocity_rad_s,
            feedforward_nm,
        })?
        .add_subclass(PyPosition))
    }

    /// Target load angle, rad.
    #[getter]
    fn target_rad(slf: PyRef<'_, Self>) -> f64 {
        nth(&slf.as_super().inner, 0)
    }

    /// Target load velocity, rad/s.
    #[getter]
    fn velocity_rad_s(slf: PyRef<'_, Self>) -> f64 {
        nth(&slf.as_super().inner, 1)
    }

    /// Torque feed-forward, N·m (gravity compensation, for instance).
    #[getter]
    fn feedforward_nm(slf: PyRef<'_, Self>) -> f64 {
        nth(&slf.as_super().inner, 2)
    }
}

fn first(c: &Command) -> f64 {
    nth(c, 0)
}

fn nth(c: &Command, i: usize) -> f64 {
    fields(c).get(i).map_or(f64::NAN, |f| f.1)
}

/// A Rust command as a Python object of its class.
pub(crate) fn command_to_py(py: Python<'_>, c: Command) -> PyResult<Bound<'_, PyAny>> {
    let base = PyClassInitializer::from(PyCommand { inner: c });
    Ok(match c {
        Command::Off => Bound::new(py, base.add_subclass(PyOff))?.into_any(),
        Command::MotorTorque { .. } => Bound::new(py, base.add_subclass(PyMotorTorque))?.into_any(),
        Command::Torque { .. } => Bound::new(py, base.add_subclass(PyTorque))?.into_any(),
        Command::Impedance { .. } => Bound::new(py, base.add_subclass(PyImpedance))?.into_any(),
        Command::Position { .. } => Bound::new(py, base.add_subclass(PyPosition))?.into_any(),
    })
}

/// The Rust command of a Python command object (a `TypeError` for anything else).
pub(crate) fn command_from_py(obj: &Bound<'_, PyAny>) -> PyResult<Command> {
    match obj.cast::<PyCommand>() {
        Ok(c) => Ok(c.get().inner),
        Err(_) => Err(PyTypeError::new_err(format!(
            "expected a command (sea_joint.Off, MotorTorque, Torque, Impedance or Position), got {}",
            obj.get_type().name()?
        ))),
    }
}
