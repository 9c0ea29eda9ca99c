//! The coupled step of several joints on one articulated body (`sea_joint::coupling::Coupler`).

use numpy::{PyArray1, PyArrayLike1, PyArrayLike2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sea_joint::coupling::{Coupler, Coupling, DofInput, DofOutput, StepReport, StepSpec};
use sea_joint::SeaJoint;

use crate::arrays::shape_str;
use crate::errors::{sea_err, value_err};
use crate::joint::{array_like_vec, PyJoint};

/// What a coupled step did to one DOF (immutable).
#[pyclass(name = "DofOutput", module = "sea_joint", frozen, eq)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PyDofOutput {
    pub(crate) inner: DofOutput,
}

impl From<DofOutput> for PyDofOutput {
    fn from(inner: DofOutput) -> Self {
        Self { inner }
    }
}

crate::view::field_view! {
    PyDofOutput as "DofOutput" {
        /// The joint's mean torque over the step, N·m: apply it, held, over the whole step.
        torque_nm,
        /// The load angle the joint was stepped with, `q − h·q̇/2` (h = dt/substeps), rad.
        load_angle_rad,
        /// The load velocity the joint was stepped with (the predicted mean over the step), rad/s.
        load_velocity_rad_s,
        /// `dt·(W·τ)` on this DOF: the velocity change the SEAs' torques cause over the step, rad/s.
        own_dv_rad_s,
    }
}

fn report_dict<'py>(py: Python<'py>, r: &StepReport) -> PyResult<Bound<'py, PyDict>> {
    crate::view::fields_dict!(py, r => {
        predicted, converged, iterations, residual, unconverged = r.unconverged(),
    })
}

/// The energy-consistent coupled step for several SEA joints on one articulated body, with
/// its work buffers (reuse one per body; `coupled_step` makes a fresh one each call).
///
/// `Coupler(coupling="implicit")`; `coupling="explicit"` makes the joints see the DOFs' angle
/// and velocity at the start of the step as they are (it loses energy; kept for comparison).
#[pyclass(name = "Coupler", module = "sea_joint")]
#[derive(Debug, Clone, Default)]
pub struct PyCoupler {
    inner: Coupler,
    last: StepReport,
    last_outputs: Vec<DofOutput>,
    steps: u64,
    unconverged: u64,
}

#[pymethods]
impl PyCoupler {
    #[new]
    #[pyo3(signature = (coupling = "implicit"))]
    fn new(coupling: &str) -> PyResult<Self> {
        let c = match coupling {
            "implicit" => Coupling::Implicit,
            "explicit" => Coupling::Explicit,
            other => {
                return Err(value_err(format!(
                    "coupling must be \"implicit\" or \"explicit\", got {other:?}"
                )))
            }
        };
        Ok(Self {
            inner: Coupler::with_coupling(c),
            ..Self::default()
        })
    }

    /// `"implicit"` or `"explicit"`.
    #[getter]
    fn coupling(&self) -> &'static str {
        match self.inner.coupling() {
            Coupling::Implicit => "implicit",
            Coupling::Explicit => "explicit",
        }
    }

    /// Advances `joints` (a sequence of n distinct `SeaJoint`s, DOF i driven by joint i) by one
    /// host step of `dt` s taken as `substeps` sub-steps of symplectic Euler with the torques
    /// held, and returns the n torques to apply over the step (N·m, float64 array; written into
    /// `out` if given).
    ///
    /// - `q`, `qd`: the DOFs' angles (rad) and velocities (rad/s) at the start of the step
    ///   (n floats each);
    /// - `inverse_mass`: the n×n block of the body's inverse mass matrix M⁻¹ on those DOFs
    ///   (1/(kg·m²)), or None when the host has none this step;
    /// - `dv_other`: the change of each DOF's velocity over the step that every force other
    ///   than these SEAs will cause (rad/s; None: zeros).
    ///
    /// On error no joint has been advanced, except when a joint itself refuses its step.
    #[pyo3(signature = (joints, dt, substeps, q, qd, inverse_mass, dv_other = None, out = None))]
    #[allow(clippy::too_many_arguments)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        joints: &Bound<'py, PyAny>,
        dt: f64,
        substeps: usize,
        q: PyArrayLike1<'py, f64>,
        qd: PyArrayLike1<'py, f64>,
        inverse_mass: Option<PyArrayLike2<'py, f64>>,
        dv_other: Option<PyArrayLike1<'py, f64>>,
        out: Option<Bound<'py, PyArray1<f64>>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let mut guards = Vec::new();
        for (i, obj) in joints.try_iter()?.enumerate() {
            let obj = obj?;
            let j = obj.cast::<PyJoint>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "joints[{i}] is not a sea_joint.SeaJoint ({})",
                    obj.get_type()
                        .name()
                        .map_or_else(|_| "?".to_string(), |n| n.to_string())
                ))
            })?;
            let g = j.try_borrow_mut().map_err(|_| {
                value_err(format!(
                    "joints[{i}] is given twice or is in use (each DOF needs its own joint)"
                ))
            })?;
            guards.push(g);
        }
        let n = guards.len();
        let q = array_like_vec(&q);
        let qd = array_like_vec(&qd);
        let dv = match &dv_other {
            Some(a) => array_like_vec(a),
            None => vec![0.0; n],
        };
        for (what, v) in [("q", &q), ("qd", &qd), ("dv_other", &dv)] {
            if v.len() != n {
                return Err(value_err(format!(
                    "{what} has {} values, expected {n} (one per joint)",
                    v.len()
                )));
            }
        }
        let w: Option<Vec<f64>> = match &inverse_mass {
            Some(a) => {
                if a.shape() != [n, n] {
                    return Err(value_err(format!(
                        "inverse_mass has shape {}, expected {}",
                        shape_str(a.shape()),
                        shape_str(&[n, n])
                    )));
                }
                // Logical row-major order whatever the strides.
                Some(match a.as_slice() {
                    Ok(s) if a.is_c_contiguous() => s.to_vec(),
                    _ => a.as_array().iter().copied().collect(),
                })
            }
            None => None,
        };
        let dofs: Vec<DofInput> = (0..n)
            .map(|i| DofInput {
                angle_rad: q[i],
                velocity_rad_s: qd[i],
                other_dv_rad_s: dv[i],
            })
            .collect();
        // The output array is checked (and borrowed) before any joint moves.
        let mut rw = match &out {
            Some(o) => {
                let rw = o
                    .try_readwrite()
                    .map_err(|e| value_err(format!("out: {e}")))?;
                if rw.len() != n {
                    return Err(value_err(format!(
                        "out has {} values, expected {n}",
                        rw.len()
                    )));
                }
                Some(rw)
            }
            None => None,
        };
        let mut outs = vec![DofOutput::default(); n];
        let mut refs: Vec<&mut SeaJoint> = guards.iter_mut().map(|g| &mut g.inner).collect();
        let spec = StepSpec { dt_s: dt, substeps };
        let report = self
            .inner
            .step(spec, &mut refs[..], &dofs, w.as_deref(), &mut outs)
            .map_err(sea_err)?;
        drop(refs);
        drop(guards);
        self.last = report;
        self.last_outputs.clone_from(&outs);
        self.steps += 1;
        if report.unconverged() {
            self.unconverged += 1;
        }
        match (out, rw.as_mut()) {
            (Some(o), Some(rw)) => {
                let mut a = rw.as_array_mut();
                for (dst, src) in a.iter_mut().zip(&outs) {
                    *dst = src.torque_nm;
                }
                Ok(o)
            }
            _ => Ok(PyArray1::from_vec(
                py,
                outs.iter().map(|o| o.torque_nm).collect(),
            )),
        }
    }

    /// How the last step went: a dict with `predicted` (an inverse mass was given and the
    /// coupling is implicit), `converged`, `iterations`, `residual` (the velocity prediction's
    /// smallest relative residual) and `unconverged` (stopped short by more than round-off).
    #[getter]
    fn last_report<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        report_dict(py, &self.last)
    }

    /// What the last step did to each DOF: a list of `DofOutput` (torque, the shifted angle and
    /// predicted mean velocity each joint was stepped with, `dt·W·τ`).
    #[getter]
    fn last_outputs(&self) -> Vec<PyDofOutput> {
        self.last_outputs
            .iter()
            .copied()
            .map(PyDofOutput::from)
            .collect()
    }

    /// Steps taken by this coupler.
    #[getter]
    fn steps(&self) -> u64 {
        self.steps
    }

    /// Steps whose velocity prediction stopped short of convergence by more than round-off
    /// (expected 0: a growing count means the joints' model and the engine disagree).
    #[getter]
    fn unconverged_steps(&self) -> u64 {
        self.unconverged
    }

    fn __repr__(&self) -> String {
        format!(
            "Coupler(coupling={:?}, steps={}, unconverged_steps={})",
            self.coupling(),
            self.steps,
            self.unconverged
        )
    }
}

/// One coupled step of `joints` on one articulated body with a fresh implicit `Coupler`
/// (`Coupler().step(...)`; see there): returns the torques to apply over the step, N·m.
#[pyfunction]
#[pyo3(signature = (joints, dt, substeps, q, qd, inverse_mass, dv_other = None, out = None))]
#[allow(clippy::too_many_arguments)]
pub fn coupled_step<'py>(
    py: Python<'py>,
    joints: &Bound<'py, PyAny>,
    dt: f64,
    substeps: usize,
    q: PyArrayLike1<'py, f64>,
    qd: PyArrayLike1<'py, f64>,
    inverse_mass: Option<PyArrayLike2<'py, f64>>,
    dv_other: Option<PyArrayLike1<'py, f64>>,
    out: Option<Bound<'py, PyArray1<f64>>>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    PyCoupler::default().step(py, joints, dt, substeps, q, qd, inverse_mass, dv_other, out)
}
