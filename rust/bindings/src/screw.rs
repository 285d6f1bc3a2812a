//! Bindings of the core's screw module, vectorised over rows of `(N, 6)` arrays.

use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray2};
use pyo3::prelude::*;

use graspcore_core::screw;

use crate::{matrix, rows_of};

fn screws(a: &PyReadonlyArray2<'_, f64>, name: &str) -> PyResult<Vec<[f64; 6]>> {
    let (_, c, data) = rows_of(a);
    if c != 6 {
        return Err(crate::GraspError::new_err(format!(
            "{name}: must have 6 columns"
        )));
    }
    Ok(data
        .chunks_exact(6)
        .map(|r| [r[0], r[1], r[2], r[3], r[4], r[5]])
        .collect())
}

#[pyfunction]
fn screw_pitch<'py>(
    py: Python<'py>,
    s: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let v: Vec<f64> = screws(&s, "s")?.iter().map(screw::pitch).collect();
    Ok(v.into_pyarray(py))
}

#[pyfunction]
fn screw_magnitude<'py>(
    py: Python<'py>,
    s: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let v: Vec<f64> = screws(&s, "s")?.iter().map(screw::magnitude).collect();
    Ok(v.into_pyarray(py))
}

#[pyfunction]
fn screw_plucker<'py>(
    py: Python<'py>,
    s: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let v: Vec<f64> = screws(&s, "s")?.iter().flat_map(screw::plucker).collect();
    matrix(py, v, 6)
}

#[pyfunction]
fn screw_virtual_coefficient<'py>(
    py: Python<'py>,
    a: PyReadonlyArray2<'py, f64>,
    b: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let a = screws(&a, "a")?;
    let b = screws(&b, "b")?;
    if a.len() != b.len() && b.len() != 1 && a.len() != 1 {
        return Err(crate::GraspError::new_err(
            "b: must have as many rows as a, or one",
        ));
    }
    // Broadcast as numpy does: no rows against one are no rows.
    let n = if a.is_empty() || b.is_empty() {
        0
    } else {
        a.len().max(b.len())
    };
    let v: Vec<f64> = (0..n)
        .map(|i| screw::virtual_coefficient(&a[i.min(a.len() - 1)], &b[i.min(b.len() - 1)]))
        .collect();
    Ok(v.into_pyarray(py))
}

#[pyfunction]
fn wrench_on_twist<'py>(
    py: Python<'py>,
    w: PyReadonlyArray2<'py, f64>,
    t: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (nw, dw, wd) = rows_of(&w);
    let (nt, dt, td) = rows_of(&t);
    if dw != dt {
        return Err(crate::GraspError::new_err(
            "twists: must have as many columns as wrenches",
        ));
    }
    if nw != nt && nt != 1 && nw != 1 {
        return Err(crate::GraspError::new_err(
            "twists: must have as many rows as wrenches, or one",
        ));
    }
    let n = if nw == 0 || nt == 0 { 0 } else { nw.max(nt) };
    let v: Vec<f64> = (0..n)
        .map(|i| {
            let wi = i.min(nw - 1);
            let ti = i.min(nt - 1);
            screw::wrench_on_twist(&wd[wi * dw..(wi + 1) * dw], &td[ti * dt..(ti + 1) * dt])
        })
        .collect();
    Ok(v.into_pyarray(py))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(screw_pitch, m)?)?;
    m.add_function(wrap_pyfunction!(screw_magnitude, m)?)?;
    m.add_function(wrap_pyfunction!(screw_plucker, m)?)?;
    m.add_function(wrap_pyfunction!(screw_virtual_coefficient, m)?)?;
    m.add_function(wrap_pyfunction!(wrench_on_twist, m)?)?;
    Ok(())
}
