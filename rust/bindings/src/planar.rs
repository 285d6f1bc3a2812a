//! Bindings of the core's `planar` module (paper, section 6): conversion only.

use numpy::PyReadonlyArray2;
use pyo3::prelude::*;

use graspcore_core::planar::{self, FeasibleSegment, PlanarMethod, PlanarMetric, PlanarOptions};

use crate::{detached, rows_of, to_py};

/// One grasp: (rho, alpha_max, edges, contacts (6 floats), normals (6 floats), center).
type GraspOut = (
    f64,
    f64,
    (usize, usize, usize),
    Vec<f64>,
    Vec<f64>,
    (f64, f64),
);

/// Optimal three-finger grasps of a polygon; an empty list when there is no closure.
#[pyfunction]
#[pyo3(signature = (polygon, metric, method, feasible, center, all_optimal))]
fn planar_optimal(
    py: Python<'_>,
    polygon: PyReadonlyArray2<'_, f64>,
    metric: &str,
    method: &str,
    feasible: Option<Vec<(usize, f64, f64)>>,
    center: Option<(f64, f64)>,
    all_optimal: bool,
) -> PyResult<Vec<GraspOut>> {
    let (_, cols, data) = rows_of(&polygon);
    if cols != 2 {
        return Err(crate::GraspError::new_err(
            "polygon: must have shape (n, 2)",
        ));
    }
    let vertices: Vec<[f64; 2]> = data.chunks_exact(2).map(|r| [r[0], r[1]]).collect();
    let opts = PlanarOptions {
        metric: PlanarMetric::parse(metric).map_err(to_py)?,
        method: PlanarMethod::parse(method).map_err(to_py)?,
        feasible: feasible.map(|v| {
            v.into_iter()
                .map(|(edge, t0, t1)| FeasibleSegment { edge, t0, t1 })
                .collect()
        }),
        center: center.map(|(x, y)| [x, y]),
        all_optimal,
    };
    let grasps = detached(py, || planar::optimal_three_finger(&vertices, &opts))?;
    Ok(grasps
        .into_iter()
        .map(|g| {
            (
                g.rho,
                g.alpha_max,
                (g.edges[0], g.edges[1], g.edges[2]),
                g.contacts.iter().flatten().copied().collect(),
                g.normals.iter().flatten().copied().collect(),
                (g.center[0], g.center[1]),
            )
        })
        .collect())
}

/// Registers the planar functions on the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(planar_optimal, m)?)?;
    Ok(())
}
