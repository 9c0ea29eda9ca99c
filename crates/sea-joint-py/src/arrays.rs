//! Checked views of NumPy arguments.

use numpy::{PyArray2, PyArrayMethods, PyReadonlyArray2, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

use crate::errors::value_err;

/// `(a, b)` as Python writes a shape.
pub(crate) fn shape_str(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Checks that a float64 array has `shape` and is C-contiguous.
pub(crate) fn check_layout(
    name: &str,
    a: &Bound<'_, PyUntypedArray>,
    shape: &[usize],
) -> PyResult<()> {
    if a.shape() != shape {
        return Err(value_err(format!(
            "{name} has shape {}, expected {}",
            shape_str(a.shape()),
            shape_str(shape)
        )));
    }
    if !a.is_c_contiguous() {
        return Err(value_err(format!(
            "{name} must be C-contiguous (pass np.ascontiguousarray({name}))"
        )));
    }
    Ok(())
}

/// The data of a float64 array of `shape`, C-contiguous, as a slice in row-major order.
pub(crate) fn slice2<'a>(
    name: &str,
    a: &'a PyReadonlyArray2<'_, f64>,
    shape: [usize; 2],
) -> PyResult<&'a [f64]> {
    check_layout(name, a.as_untyped(), &shape)?;
    a.as_slice().map_err(|e| value_err(format!("{name}: {e}")))
}

/// The index of the first non-finite value, if any.
pub(crate) fn first_non_finite(xs: &[f64]) -> Option<usize> {
    xs.iter().position(|x| !x.is_finite())
}

/// `(e, j)` of a flat index into an `(envs, joints)` array.
pub(crate) fn env_joint(i: usize, joints: usize) -> (usize, usize) {
    (i / joints, i % joints)
}

/// A per-joint argument: one number for every joint, or an `(envs, joints)` float64 array.
#[derive(Debug)]
pub(crate) enum PerJoint<'py> {
    /// The same value for every joint.
    Scalar(f64),
    /// One value per joint, checked to have the bank's shape and be C-contiguous.
    Array(PyReadonlyArray2<'py, f64>),
}

/// A borrowed [`PerJoint`] that can cross into `Python::detach`.
#[derive(Debug, Clone, Copy)]
pub(crate) enum PerJointView<'a> {
    /// The same value for every joint.
    Scalar(f64),
    /// One value per joint, row-major.
    Slice(&'a [f64]),
}

impl PerJointView<'_> {
    #[inline]
    pub(crate) fn at(&self, i: usize) -> f64 {
        match self {
            Self::Scalar(x) => *x,
            Self::Slice(s) => s[i],
        }
    }

    /// The flat index of the first non-finite value, if any (0 for a bad scalar).
    pub(crate) fn first_non_finite(&self) -> Option<usize> {
        match self {
            Self::Scalar(x) => (!x.is_finite()).then_some(0),
            Self::Slice(s) => first_non_finite(s),
        }
    }

    /// The flat index of the first value that breaks `ok`.
    pub(crate) fn first_failing(&self, ok: impl Fn(f64) -> bool) -> Option<usize> {
        match self {
            Self::Scalar(x) => (!ok(*x)).then_some(0),
            Self::Slice(s) => s.iter().position(|x| !ok(*x)),
        }
    }
}

impl<'py> PerJoint<'py> {
    /// Reads `obj` (a number or an ndarray) for a bank of `shape`.
    pub(crate) fn extract(
        name: &str,
        obj: &Bound<'py, PyAny>,
        shape: [usize; 2],
    ) -> PyResult<Self> {
        if let Ok(a) = obj.cast::<PyArray2<f64>>() {
            check_layout(name, a.as_untyped(), &shape)?;
            let r = a
                .try_readonly()
                .map_err(|e| value_err(format!("{name}: {e}")))?;
            return Ok(Self::Array(r));
        }
        if let Ok(a) = obj.cast::<PyUntypedArray>() {
            if a.ndim() == 0 {
                if let Ok(x) = obj.extract::<f64>() {
                    return Ok(Self::Scalar(x));
                }
            }
            return Err(PyTypeError::new_err(format!(
                "{name} must be a number or a float64 array of shape {}, got an array of dtype \
                 {} and shape {}",
                shape_str(&shape),
                a.dtype(),
                shape_str(a.shape())
            )));
        }
        match obj.extract::<f64>() {
            Ok(x) => Ok(Self::Scalar(x)),
            Err(_) => Err(PyTypeError::new_err(format!(
                "{name} must be a number or a float64 array of shape {}, got {}",
                shape_str(&shape),
                obj.get_type().name()?
            ))),
        }
    }

    /// Like [`PerJoint::extract`] for an optional argument (`None` gives `default`).
    pub(crate) fn extract_or(
        name: &str,
        obj: Option<&Bound<'py, PyAny>>,
        shape: [usize; 2],
        default: f64,
    ) -> PyResult<Self> {
        match obj {
            Some(o) if !o.is_none() => Self::extract(name, o, shape),
            _ => Ok(Self::Scalar(default)),
        }
    }

    pub(crate) fn view(&self) -> PyResult<PerJointView<'_>> {
        Ok(match self {
            Self::Scalar(x) => PerJointView::Scalar(*x),
            Self::Array(a) => PerJointView::Slice(
                a.as_slice()
                    .map_err(|e| value_err(format!("array argument: {e}")))?,
            ),
        })
    }
}

/// Reads an optional boolean mask of `shape` (`None`: every joint).
pub(crate) fn mask_vec(
    obj: Option<&Bound<'_, PyAny>>,
    shape: [usize; 2],
) -> PyResult<Option<Vec<bool>>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(None);
    };
    let Ok(a) = obj.cast::<PyArray2<bool>>() else {
        return Err(PyTypeError::new_err(format!(
            "mask must be a bool array of shape {} (or None for every joint), got {}",
            shape_str(&shape),
            describe(obj)?
        )));
    };
    if a.shape() != shape {
        return Err(value_err(format!(
            "mask has shape {}, expected {}",
            shape_str(a.shape()),
            shape_str(&shape)
        )));
    }
    let r = a
        .try_readonly()
        .map_err(|e| value_err(format!("mask: {e}")))?;
    // Logical (row-major) order whatever the strides.
    Ok(Some(r.as_array().iter().copied().collect()))
}

/// `ndarray of dtype d and shape s`, or the type's name.
pub(crate) fn describe(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(a) = obj.cast::<PyUntypedArray>() {
        return Ok(format!(
            "an array of dtype {} and shape {}",
            a.dtype(),
            shape_str(a.shape())
        ));
    }
    Ok(obj.get_type().name()?.to_string())
}
