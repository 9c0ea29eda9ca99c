//! `ActuatorParams`: an immutable, validated actuator description.

use pyo3::prelude::*;
use pyo3::types::PyType;
use sea_joint::ActuatorParams;

use crate::command::{float_repr, py_str_repr};
use crate::errors::sea_err;

/// Everything that describes one series elastic actuator (motor, gearbox, spring, friction,
/// sensors, controller, integrator), immutable and validated.
///
/// Build one with `ActuatorParams.preset(name)` (names in `PRESET_NAMES`) or
/// `ActuatorParams.from_toml(text)`; `to_toml()` gives the TOML text back (the format of the
/// Rust crate's `ActuatorParams::from_toml_file`), so to change a field, edit the text (or
/// `tomllib.loads` it, change the dict and write it back) and parse it again. Angles and
/// torques are at the joint (the gearbox output) unless a field says "at the rotor"; units are
/// in the field names. Equal (`==`) when every field is equal; picklable (as its TOML text).
#[pyclass(name = "ActuatorParams", module = "sea_joint", frozen, eq)]
#[derive(Debug, Clone, PartialEq)]
pub struct PyParams {
    pub(crate) inner: ActuatorParams,
}

impl PyParams {
    pub(crate) fn new(inner: ActuatorParams) -> Self {
        Self { inner }
    }
}

#[pymethods]
impl PyParams {
    /// The named preset (`PRESET_NAMES`; `"williamson1995"`: the actuator of M. Williamson,
    /// *Series Elastic Actuators*, MIT 1995). Raises `SeaError` (a `ValueError`) for an unknown
    /// name, listing the known ones.
    #[classmethod]
    fn preset(_cls: &Bound<'_, PyType>, name: &str) -> PyResult<Self> {
        sea_joint::preset(name).map(Self::new).map_err(sea_err)
    }

    /// Parses and validates an actuator description in TOML (what `to_toml` writes). Raises
    /// `SeaError` (a `ValueError`) naming the field and line of a parse error, or the
    /// parameter out of range.
    #[classmethod]
    fn from_toml(_cls: &Bound<'_, PyType>, text: &str) -> PyResult<Self> {
        ActuatorParams::from_toml_str(text)
            .map(Self::new)
            .map_err(sea_err)
    }

    /// The description as TOML text (`from_toml` reads it back exactly).
    fn to_toml(&self) -> String {
        self.inner.to_toml_string()
    }

    /// The same actuator with every loss switched off: no friction, unit gearbox efficiency in
    /// both directions, no spring damping or hysteresis (backlash, sensors, drive and
    /// controller are kept).
    fn without_losses(&self) -> Self {
        Self::new(self.inner.clone().without_losses())
    }

    /// The same actuator as a passive mechanism: controller and sensor models off, on an ideal
    /// current drive, so the winding carries no current and the joint is the motor-side inertia
    /// on its spring and backlash band. With `without_losses()` it conserves energy exactly
    /// (`preset(...).without_losses().passive()`: the case the energy tests use).
    fn passive(&self) -> Self {
        Self::new(self.inner.clone().passive())
    }

    /// A short name, for reports.
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    /// The sensor-noise seed a `SeaJoint` built without an explicit seed uses
    /// (`sensors.seed`).
    #[getter]
    fn seed(&self) -> u64 {
        self.inner.sensors.seed
    }

    /// Rated output torque of the whole actuator, N·m.
    #[getter]
    fn rated_output_torque_nm(&self) -> f64 {
        self.inner.rated_output_torque_nm
    }

    /// Gear ratio (motor turns per joint turn).
    #[getter]
    fn gear_ratio(&self) -> f64 {
        self.inner.gearbox.ratio
    }

    /// Motor-side inertia reflected to the joint, `N²·J_rotor + J_extra`, kg·m².
    #[getter]
    fn reflected_inertia_kg_m2(&self) -> f64 {
        self.inner.reflected_inertia_kg_m2()
    }

    /// Largest motor torque at the joint the current limit allows, before efficiency, N·m.
    #[getter]
    fn max_motor_torque_nm(&self) -> f64 {
        self.inner.max_motor_torque_nm()
    }

    /// Spring stiffness for positive twist, N·m/rad.
    #[getter]
    fn spring_stiffness_positive_nm_per_rad(&self) -> f64 {
        self.inner.spring.stiffness_positive_nm_per_rad
    }

    /// Spring stiffness for negative twist, N·m/rad.
    #[getter]
    fn spring_stiffness_negative_nm_per_rad(&self) -> f64 {
        self.inner.spring.stiffness_negative_nm_per_rad
    }

    /// Total backlash band of the gearbox, rad.
    #[getter]
    fn backlash_rad(&self) -> f64 {
        self.inner.gearbox.backlash_rad
    }

    /// Rate of the embedded controller, Hz.
    #[getter]
    fn controller_rate_hz(&self) -> f64 {
        self.inner.controller.rate_hz
    }

    fn __repr__(&self) -> String {
        let p = &self.inner;
        format!(
            "ActuatorParams(name={}, seed={}, gear_ratio={}, reflected_inertia_kg_m2={}, \
             spring_stiffness_nm_per_rad=({}, {}), backlash_rad={}, controller_rate_hz={})",
            py_str_repr(&p.name),
            p.sensors.seed,
            float_repr(p.gearbox.ratio),
            float_repr(p.reflected_inertia_kg_m2()),
            float_repr(p.spring.stiffness_positive_nm_per_rad),
            float_repr(p.spring.stiffness_negative_nm_per_rad),
            float_repr(p.gearbox.backlash_rad),
            float_repr(p.controller.rate_hz),
        )
    }

    /// Pickles as `ActuatorParams.from_toml(self.to_toml())`.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let from_toml = slf.get_type().getattr("from_toml")?;
        Ok((from_toml, (slf.get().inner.to_toml_string(),)))
    }

    fn __copy__(slf: Py<Self>) -> Py<Self> {
        slf
    }

    fn __deepcopy__(slf: Py<Self>, _memo: &Bound<'_, PyAny>) -> Py<Self> {
        slf
    }
}
