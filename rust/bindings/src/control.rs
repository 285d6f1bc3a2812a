//! Bindings of the core's `control` module (paper, section 2.1): conversion only. The force
//! targets cross the boundary as a handle class holding the factored core struct.

use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

use graspcore_core::control::{self, ForceTargets};

use crate::{detached, system, to_py};

/// A contiguous `w` as a slice.
fn wrench<'a>(w: &'a PyReadonlyArray1<'_, f64>) -> PyResult<&'a [f64]> {
    w.as_slice()
        .map_err(|_| crate::GraspError::new_err("w: must be C-contiguous"))
}

/// Force targets of a force-closure system (core `control::ForceTargets`). The set-up runs
/// without the GIL; a query is an O(d²) product, cheaper than releasing and retaking the GIL,
/// so it holds it.
#[pyclass(name = "NativeForceTargets", module = "graspcore._native", frozen)]
struct NativeForceTargets {
    targets: ForceTargets,
}

type CoefficientsOut<'py> = (Bound<'py, PyArray1<f64>>, f64);

#[pymethods]
impl NativeForceTargets {
    #[new]
    fn new(
        py: Python<'_>,
        unisense: PyReadonlyArray2<'_, f64>,
        bisense: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Self> {
        let ws = system(&unisense, &bisense)?;
        let targets = detached(py, || ForceTargets::new(&ws))?;
        Ok(Self { targets })
    }

    /// The grip-matrix columns of the basis (bisense first).
    fn basis<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<i64>> {
        let b: Vec<i64> = self.targets.basis().iter().map(|&i| i as i64).collect();
        b.into_pyarray(py)
    }

    /// The internal force f_h (max |entry| = 1).
    fn internal_force<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.targets.internal_force().to_vec().into_pyarray(py)
    }

    /// (f_p at the basis, λ).
    fn coefficients<'py>(
        &self,
        py: Python<'py>,
        w: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<CoefficientsOut<'py>> {
        let (cp, lambda) = self.targets.coefficients(wrench(&w)?).map_err(to_py)?;
        Ok((cp.into_pyarray(py), lambda))
    }

    /// Forces f with grip · f = w and unisense entries >= 0.
    fn solve<'py>(
        &self,
        py: Python<'py>,
        w: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let f = self.targets.solve(wrench(&w)?).map_err(to_py)?;
        Ok(f.into_pyarray(py))
    }
}

/// The least-sum (Σ|f_i|) force distribution.
#[pyfunction]
fn min_sum_forces<'py>(
    py: Python<'py>,
    unisense: PyReadonlyArray2<'py, f64>,
    bisense: PyReadonlyArray2<'py, f64>,
    w: Vec<f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let ws = system(&unisense, &bisense)?;
    let f = detached(py, || control::min_sum_forces(&ws, &w))?;
    Ok(f.into_pyarray(py))
}

/// The least-max force distribution: (f, max |f_i|).
#[pyfunction]
fn min_max_forces<'py>(
    py: Python<'py>,
    unisense: PyReadonlyArray2<'py, f64>,
    bisense: PyReadonlyArray2<'py, f64>,
    w: Vec<f64>,
) -> PyResult<(Bound<'py, PyArray1<f64>>, f64)> {
    let ws = system(&unisense, &bisense)?;
    let (f, t) = detached(py, || control::min_max_forces(&ws, &w))?;
    Ok((f.into_pyarray(py), t))
}

/// Registers the force-target class and functions on the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativeForceTargets>()?;
    m.add_function(wrap_pyfunction!(min_sum_forces, m)?)?;
    m.add_function(wrap_pyfunction!(min_max_forces, m)?)?;
    Ok(())
}
