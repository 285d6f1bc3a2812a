//! Bindings of the core's `object` and `qst` modules (paper, sections 2.7 and 3): conversion
//! only. A mesh crosses the boundary as a handle class holding the validated core mesh.

use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray2};
use pyo3::prelude::*;

use graspcore_core::object::{Body, Mesh};
use graspcore_core::{qst, selection};

use crate::{detached, matrix, rows_of};

/// A validated solid (core `object::Body`): one closed mesh or a union of convex pieces.
#[pyclass(name = "NativeBody", module = "graspcore._native", frozen)]
struct NativeBody {
    body: Body,
}

type SampleOut<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<i64>>,
);

type PairOut<'py> = (Bound<'py, PyArray3<f64>>, Bound<'py, PyArray3<f64>>);

type MeshOut<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<i64>>);

/// `(n, 3)` vertices and `(m, 3)` triangle indices as flat vectors.
fn mesh_arrays(
    vertices: &PyReadonlyArray2<'_, f64>,
    faces: &PyReadonlyArray2<'_, i64>,
) -> PyResult<(Vec<f64>, Vec<i64>)> {
    let (_, vc, v) = rows_of(vertices);
    if vc != 3 {
        return Err(crate::GraspError::new_err(
            "vertices: must have shape (n, 3)",
        ));
    }
    let fv = faces.as_array();
    if fv.dim().1 != 3 {
        return Err(crate::GraspError::new_err("faces: must have shape (m, 3)"));
    }
    Ok((v, fv.iter().copied().collect()))
}

#[pymethods]
impl NativeBody {
    #[new]
    fn new(
        py: Python<'_>,
        vertices: PyReadonlyArray2<'_, f64>,
        faces: PyReadonlyArray2<'_, i64>,
    ) -> PyResult<Self> {
        let (v, f) = mesh_arrays(&vertices, &faces)?;
        let body = detached(py, || Mesh::new(&v, &f).map(Body::single))?;
        Ok(Self { body })
    }

    /// The union of the mesh's connected pieces (each closed and convex).
    #[staticmethod]
    fn union(
        py: Python<'_>,
        vertices: PyReadonlyArray2<'_, f64>,
        faces: PyReadonlyArray2<'_, i64>,
    ) -> PyResult<Self> {
        let (v, f) = mesh_arrays(&vertices, &faces)?;
        let body = detached(py, || Body::union_of_components(&v, &f))?;
        Ok(Self { body })
    }

    /// The convex hull of `points` `(n, 3)` as a mesh.
    #[staticmethod]
    fn convex_hull(py: Python<'_>, points: PyReadonlyArray2<'_, f64>) -> PyResult<Self> {
        let (_, c, p) = rows_of(&points);
        if c != 3 {
            return Err(crate::GraspError::new_err(
                "vertices: must have shape (n, 3)",
            ));
        }
        let body = detached(py, || Mesh::convex_hull(&p).map(Body::single))?;
        Ok(Self { body })
    }

    /// Per piece: (vertices, outward faces).
    fn pieces<'py>(&self, py: Python<'py>) -> PyResult<Vec<MeshOut<'py>>> {
        self.body
            .pieces()
            .iter()
            .map(|m| {
                let v: Vec<f64> = m.vertices().iter().flatten().copied().collect();
                let f: Vec<i64> = m.faces().iter().flatten().map(|&i| i64::from(i)).collect();
                let rows = f.len() / 3;
                Ok((matrix(py, v, 3)?, f.into_pyarray(py).reshape([rows, 3])?))
            })
            .collect()
    }

    /// (volume, area, center_of_mass, inertia (9 floats, row-major), characteristic_length,
    /// flipped (any piece), exact mass properties)
    fn properties(&self) -> (f64, f64, Vec<f64>, Vec<f64>, f64, bool, bool) {
        let b = &self.body;
        (
            b.volume(),
            b.pieces().iter().map(|m| m.area()).sum(),
            b.center_of_mass().to_vec(),
            b.inertia().iter().flatten().copied().collect(),
            b.characteristic_length(),
            b.pieces().iter().any(|m| m.flipped()),
            b.exact(),
        )
    }

    /// Antipodal pairs by ray casting: (points (k, 2, 3), inward normals (k, 2, 3)).
    fn antipodal_pairs<'py>(&self, py: Python<'py>, n: usize, seed: u64) -> PyResult<PairOut<'py>> {
        let (p, nr) = detached(py, || self.body.antipodal_pairs(n, seed))?;
        let k = p.len() / 6;
        Ok((
            p.into_pyarray(py).reshape([k, 2, 3])?,
            nr.into_pyarray(py).reshape([k, 2, 3])?,
        ))
    }

    /// Γ at the corners of every face, `(k, 6)`, or `None` for a union (core docs).
    fn face_corner_wrenches<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        self.body
            .face_corner_wrenches()
            .map(|w| matrix(py, w, 6))
            .transpose()
    }

    /// (points, inward normals, piece index) of `n` seeded area-weighted samples.
    fn sample_surface<'py>(
        &self,
        py: Python<'py>,
        n: usize,
        seed: u64,
    ) -> PyResult<SampleOut<'py>> {
        let (p, nr, f) = detached(py, || self.body.sample_surface(n, seed))?;
        let f: Vec<i64> = f.iter().map(|&i| i as i64).collect();
        Ok((matrix(py, p, 3)?, matrix(py, nr, 3)?, f.into_pyarray(py)))
    }
}

/// At most 2d indices of rows of `points` keeping the origin interior (Theorem 2.2).
#[pyfunction]
#[pyo3(signature = (points, seed=0))]
fn qst_steinitz<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    seed: u64,
) -> PyResult<Bound<'py, PyArray1<i64>>> {
    let (_, d, p) = rows_of(&points);
    let idx = detached(py, || qst::steinitz(&p, d, seed))?;
    let idx: Vec<i64> = idx.iter().map(|&i| i as i64).collect();
    Ok(idx.into_pyarray(py))
}

/// A quantitative Steinitz selection (core `selection`): sorted indices and, for `"bkp"`, the
/// angular radius α of its cap (`None` for the other methods).
#[pyfunction]
#[pyo3(signature = (points, m, method, seed=0))]
fn qst_select<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    m: usize,
    method: &str,
    seed: u64,
) -> PyResult<(Bound<'py, PyArray1<i64>>, Option<f64>)> {
    let (_, d, p) = rows_of(&points);
    let (idx, alpha) = detached(py, || match method {
        "bkp" => selection::bkp(&p, d).map(|s| (s.indices, Some(s.alpha))),
        "kmy" => selection::kmy(&p, d, m).map(|i| (i, None)),
        "greedy" => selection::greedy(&p, d, m, seed).map(|i| (i, None)),
        "exhaustive" => selection::exhaustive(&p, d, m).map(|i| (i, None)),
        _ => Err(graspcore_core::error::invalid(
            "method",
            "must be 'kmy', 'bkp', 'greedy' or 'exhaustive'",
        )),
    })?;
    let idx: Vec<i64> = idx.iter().map(|&i| i as i64).collect();
    Ok((idx.into_pyarray(py), alpha))
}

/// Registers the object and selection functions on the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<NativeBody>()?;
    m.add_function(wrap_pyfunction!(qst_steinitz, m)?)?;
    m.add_function(wrap_pyfunction!(qst_select, m)?)?;
    Ok(())
}
