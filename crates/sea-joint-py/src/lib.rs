//! # sea-joint-py
//!
//! The Python extension module `sea_joint._sea_joint` over the `sea-joint` crate: actuator
//! parameters, the five commands, one [`SeaJoint`](sea_joint::SeaJoint), a bank of joints
//! stepped in parallel on NumPy arrays, and the energy-consistent coupled step
//! ([`sea_joint::coupling`]). The Python package `sea_joint` (python/sea_joint) re-exports
//! everything and adds the pure-Python MuJoCo wrapper `sea_joint.mujoco`.
//!
//! Units are SI throughout (rad, rad/s, N·m, s, J, A). Every bad input raises a Python
//! exception (`sea_joint.SeaError`, a `ValueError`, with the Rust error's message; `TypeError`
//! for an argument of the wrong type); nothing panics on user input.
//!
//! Build it with maturin (`pip install ./crates/sea-joint-py`); a plain `cargo build` also
//! links (PyO3 links libpython unless maturin sets `PYO3_BUILD_EXTENSION_MODULE`).

use pyo3::prelude::*;

mod arrays;
mod bank;
mod command;
mod coupled;
mod errors;
mod joint;
mod params;
mod view;

pub use errors::SeaError;

/// The extension module `sea_joint._sea_joint`.
#[pymodule]
fn _sea_joint(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("SeaError", py.get_type::<SeaError>())?;
    m.add(
        "PRESET_NAMES",
        pyo3::types::PyTuple::new(py, sea_joint::PRESET_NAMES)?,
    )?;
    m.add("STATE_LEN", sea_joint::SeaJoint::STATE_LEN)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<params::PyParams>()?;
    m.add_class::<command::PyCommand>()?;
    m.add_class::<command::PyOff>()?;
    m.add_class::<command::PyMotorTorque>()?;
    m.add_class::<command::PyTorque>()?;
    m.add_class::<command::PyImpedance>()?;
    m.add_class::<command::PyPosition>()?;
    m.add_class::<joint::PyEnergyLedger>()?;
    m.add_class::<joint::PyJoint>()?;
    m.add_class::<coupled::PyDofOutput>()?;
    m.add_class::<coupled::PyCoupler>()?;
    m.add_class::<bank::PyBank>()?;
    m.add_function(wrap_pyfunction!(coupled::coupled_step, m)?)?;
    Ok(())
}
