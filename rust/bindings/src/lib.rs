//! PyO3 bindings of graspcore-core. No algorithm lives here: each function extracts read-only
//! numpy arrays, runs the core with the GIL released (`py.detach`) inside a panic guard and,
//! on the main thread, watched for Ctrl-C (`core::interrupt`), and converts the core's error
//! enum into Python exceptions. The O(d²) queries of a handle class
//! (`NativeForceTargets`) hold the GIL: releasing it would cost more than the work. Validation
//! with argument names happens in the Python package; the core re-checks what it relies on.

use std::cell::Cell;
use std::panic::{catch_unwind, AssertUnwindSafe};

use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyReadonlyArray3,
};
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};

use pyo3::prelude::*;

use graspcore_core as core;

mod control;
mod objects;
mod planar;
mod screw;

pyo3::create_exception!(
    graspcore,
    GraspError,
    PyValueError,
    "Invalid input to graspcore; the message names the offending argument."
);

/// Converts a core error into a Python exception.
pub(crate) fn to_py(err: core::Error) -> PyErr {
    match err {
        core::Error::InvalidInput { .. } | core::Error::TooLarge(_) => {
            GraspError::new_err(err.to_string())
        }
        core::Error::Numerical(_) => PyRuntimeError::new_err(err.to_string()),
        core::Error::Interrupted => PyKeyboardInterrupt::new_err(()),
    }
}

/// The hook of [`core::interrupt::watched`]: runs Python's pending signal handlers (on the main
/// thread; elsewhere Python runs none) and says stop when one raised, leaving its exception
/// (`KeyboardInterrupt` for Ctrl-C) set for [`detached`] to return.
fn python_signals() -> bool {
    Python::attach(|py| match py.check_signals() {
        Ok(()) => false,
        Err(raised) => {
            raised.restore(py);
            true
        }
    })
}

/// Whether this is Python's main thread, the only one that runs signal handlers. Cached per
/// thread and process: a thread that forks becomes the child's main thread.
fn on_main_thread(py: Python<'_>) -> bool {
    thread_local! {
        static MAIN: Cell<Option<(u32, bool)>> = const { Cell::new(None) };
    }
    let pid = std::process::id();
    if let Some((cached_pid, main)) = MAIN.get() {
        if cached_pid == pid {
            return main;
        }
    }
    let main = py.import("threading").is_ok_and(|threading| {
        match (
            threading.call_method0("main_thread"),
            threading.call_method0("current_thread"),
        ) {
            (Ok(main), Ok(current)) => main.is(&current),
            _ => false,
        }
    });
    MAIN.set(Some((pid, main)));
    main
}

/// Runs `work` without the GIL, watched for Ctrl-C on the main thread; a panic becomes a
/// `RuntimeError`, never an abort. Other threads are not watched: Python would run no signal
/// handler there, and taking the GIL back to look would only wait for it.
pub(crate) fn detached<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce() -> core::Result<T> + Send,
{
    let watch = on_main_thread(py);
    let outcome = py.detach(|| {
        catch_unwind(AssertUnwindSafe(|| {
            if watch {
                core::interrupt::watched(python_signals, work)
            } else {
                work()
            }
        }))
    });
    // A signal handler that raised during the call left its exception set: it is the call's
    // outcome, also when the work finished before it saw the stop (the workers of a pool can).
    let raised = if watch { PyErr::take(py) } else { None };
    match (outcome, raised) {
        (_, Some(raised)) => Err(raised),
        (Ok(result), None) => result.map_err(to_py),
        (Err(panic), None) => {
            let msg = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            Err(PyRuntimeError::new_err(format!(
                "graspcore internal error (please report): {msg}"
            )))
        }
    }
}

/// A C-contiguous copy of a 2-D array as (rows, cols, data).
pub(crate) fn rows_of(a: &PyReadonlyArray2<'_, f64>) -> (usize, usize, Vec<f64>) {
    let view = a.as_array();
    let (r, c) = view.dim();
    (r, c, view.iter().copied().collect())
}

pub(crate) fn matrix<'py>(
    py: Python<'py>,
    data: Vec<f64>,
    cols: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rows = data.len().checked_div(cols).unwrap_or(0);
    data.into_pyarray(py).reshape([rows, cols])
}

fn metric_and_method(metric: &str, method: &str) -> PyResult<(core::Metric, core::Method)> {
    Ok((
        core::Metric::parse(metric).map_err(to_py)?,
        core::Method::parse(method).map_err(to_py)?,
    ))
}

pub(crate) fn system(
    unisense: &PyReadonlyArray2<'_, f64>,
    bisense: &PyReadonlyArray2<'_, f64>,
) -> PyResult<core::WrenchSystem> {
    let (_, d, uni) = rows_of(unisense);
    let (kb, db, bi) = rows_of(bisense);
    if kb > 0 && db != d {
        return Err(GraspError::new_err(
            "bisense: must have as many columns as unisense",
        ));
    }
    core::WrenchSystem::new(d, bi, uni).map_err(to_py)
}

type ContactOut<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<i64>>,
);

/// Wrench system of contacts: returns (bisense, unisense, contact).
#[pyfunction]
#[pyo3(signature = (points, normals, model, mu, edges, torsion, center, torque_scale))]
#[allow(clippy::too_many_arguments)]
fn contact_wrenches<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    normals: PyReadonlyArray2<'py, f64>,
    model: &str,
    mu: f64,
    edges: usize,
    torsion: f64,
    center: Vec<f64>,
    torque_scale: f64,
) -> PyResult<ContactOut<'py>> {
    let model = match model {
        "frictionless" => core::ContactModel::Frictionless,
        "friction" => core::ContactModel::Friction { mu, edges },
        "soft" => core::ContactModel::Soft { mu, edges, torsion },
        other => {
            return Err(GraspError::new_err(format!(
            "model: unknown contact model {other:?}; expected 'frictionless', 'friction' or 'soft'"
        )))
        }
    };
    let (_, s, p) = rows_of(&points);
    let (_, _, n) = rows_of(&normals);
    let cw = detached(py, || {
        core::contact_wrenches(&p, &n, s, model, &center, torque_scale)
    })?;
    let d = cw.system.dim();
    let contact: Vec<i64> = cw.contact.iter().map(|&c| c as i64).collect();
    Ok((
        matrix(py, cw.system.bisense().to_vec(), d)?,
        matrix(py, cw.system.unisense().to_vec(), d)?,
        contact.into_pyarray(py),
    ))
}

type ClosureOut<'py> = (
    bool,
    Option<Bound<'py, PyArray1<f64>>>,
    Option<Bound<'py, PyArray1<f64>>>,
);

/// Force/torque closure: (closed, internal_force or None, escape_twist or None).
#[pyfunction]
fn closure<'py>(
    py: Python<'py>,
    unisense: PyReadonlyArray2<'py, f64>,
    bisense: PyReadonlyArray2<'py, f64>,
) -> PyResult<ClosureOut<'py>> {
    let ws = system(&unisense, &bisense)?;
    let c = detached(py, || core::closure(&ws))?;
    Ok((
        c.closed,
        c.internal_force.map(|f| f.into_pyarray(py)),
        c.escape_twist.map(|t| t.into_pyarray(py)),
    ))
}

type QualityOut<'py> = (
    f64,
    f64,
    bool,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<i64>>,
    (f64, f64),
    bool,
);

/// The tuple of a [`core::Quality`], with whether its engine stopped short of its promise.
fn quality_out(py: Python<'_>, q: core::Quality, stopped_short: bool) -> QualityOut<'_> {
    let support: Vec<i64> = q.support.iter().map(|&i| i as i64).collect();
    (
        q.value,
        q.signed,
        q.closed,
        q.direction.into_pyarray(py),
        support.into_pyarray(py),
        q.bounds,
        stopped_short,
    )
}

/// Quality of one wrench system: (value, signed, closed, direction, support, bounds,
/// stopped_short).
#[pyfunction]
#[pyo3(signature = (unisense, bisense, metric, method, groups=None, target=(None, None, 2.0)))]
fn quality<'py>(
    py: Python<'py>,
    unisense: PyReadonlyArray2<'py, f64>,
    bisense: PyReadonlyArray2<'py, f64>,
    metric: &str,
    method: &str,
    groups: Option<Vec<usize>>,
    target: TargetArgs<'py>,
) -> PyResult<QualityOut<'py>> {
    let ws = system(&unisense, &bisense)?;
    let (metric, method) = metric_and_method(metric, method)?;
    let target = Target::of(target)?;
    let q = detached(py, || {
        core::quality(&ws, &target.request(metric, method, groups.as_deref()))
    })?;
    let short = q.stopped_short();
    Ok(quality_out(py, q, short))
}

/// `(task, ball, p)`: what a quality call measures beside the wrenches, as the Python layer
/// passes it: the task rows, the ellipsoid `(d, d)` and the p of a p-norm ball (2 without one).
type TargetArgs<'py> = (
    Option<PyReadonlyArray2<'py, f64>>,
    Option<PyReadonlyArray2<'py, f64>>,
    f64,
);

/// [`TargetArgs`] read into the core's terms.
struct Target {
    task: Option<Vec<f64>>,
    shape: Option<Vec<f64>>,
    norm: core::expand::BallNorm<'static>,
}

impl Target {
    fn of((task, shape, p): TargetArgs<'_>) -> PyResult<Self> {
        Ok(Target {
            task: task.map(|t| rows_of(&t).2),
            shape: shape.map(|a| rows_of(&a).2),
            norm: core::expand::BallNorm::p_norm(p).map_err(to_py)?,
        })
    }

    /// The task and the ball, as the exact cones' batches take them.
    fn of_cones(&self) -> (Option<&[f64]>, core::expand::BallNorm<'_>) {
        (self.task.as_deref(), self.ball())
    }

    /// The ball measured: the ellipsoid when given, else the p-norm ball.
    fn ball(&self) -> core::expand::BallNorm<'_> {
        match self.shape.as_deref() {
            Some(a) => core::expand::BallNorm::Shape(a),
            None => self.norm,
        }
    }

    fn request<'a>(
        &'a self,
        metric: core::Metric,
        method: core::Method,
        groups: Option<&'a [usize]>,
    ) -> core::Request<'a> {
        let mut req = core::Request::new(metric).method(method).ball(self.norm);
        if let Some(t) = self.task.as_deref() {
            req = req.task(t);
        }
        if let Some(g) = groups {
            req = req.groups(g);
        }
        if let Some(a) = self.shape.as_deref() {
            req = req.shape(a);
        }
        req
    }
}

/// The residual radius of conv(points), as `quality`'s output.
#[pyfunction]
fn residual_radius<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    method: &str,
) -> PyResult<QualityOut<'py>> {
    let (_, d, pts) = rows_of(&points);
    let method = core::Method::parse(method).map_err(to_py)?;
    let q = detached(py, || core::metrics::residual_radius(&pts, d, method))?;
    let short = q.stopped_short();
    Ok(quality_out(py, q, short))
}

/// The exact-cone model as the Python layer passes it: `(mu, torsion, center, torque_scale,
/// cap)`.
type ConeModelArgs = (f64, f64, Vec<f64>, f64, bool);

fn cone_model((mu, torsion, center, torque_scale, cap): ConeModelArgs) -> core::ConeModel {
    let slice = if cap {
        core::support_sets::ConeSlice::Cap
    } else {
        core::support_sets::ConeSlice::Disc
    };
    core::ConeModel {
        mu,
        torsion,
        center,
        torque_scale,
        slice,
    }
}

/// χ_con radius of exact Coulomb cones (soft fingers when `torsion > 0`), about the `task`
/// wrenches when given: as `quality`.
#[pyfunction]
#[pyo3(signature = (points, normals, model, tolerance, target=(None, None, 2.0)))]
fn exact_cone_quality<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    normals: PyReadonlyArray2<'py, f64>,
    model: ConeModelArgs,
    tolerance: f64,
    target: TargetArgs<'py>,
) -> PyResult<QualityOut<'py>> {
    let target = Target::of(target)?;
    let (_, s, points) = rows_of(&points);
    let (_, _, n) = rows_of(&normals);
    let model = cone_model(model);
    let (q, short) = detached(py, || {
        let cones = model.cones(&points, &n, s)?;
        core::metrics::exact_cone_quality(&cones, tolerance, target.task.as_deref(), target.ball())
    })?;
    Ok(quality_out(py, q, short))
}

/// (values, positions stopped short) of the exact cones of `(B, m, s)` contacts, one model for
/// every grasp: as `exact_cone_quality`, grasp by grasp. `first` is the caller's number for
/// grasp 0 (a chunk of a larger batch): errors name their grasp counted from it.
#[pyfunction]
#[pyo3(signature = (
    points, normals, model, tolerance, workers=None, target=(None, None, 2.0), first=0
))]
#[allow(clippy::too_many_arguments)]
fn exact_cone_quality_batch<'py>(
    py: Python<'py>,
    points: PyReadonlyArray3<'py, f64>,
    normals: PyReadonlyArray3<'py, f64>,
    model: ConeModelArgs,
    tolerance: f64,
    workers: Option<usize>,
    target: TargetArgs<'py>,
    first: usize,
) -> PyResult<ScoresOut<'py>> {
    let target = Target::of(target)?;
    let (count, m, space_dim) = points.as_array().dim();
    let (points, normals) = (
        contiguous(&points, "points")?,
        contiguous(&normals, "normals")?,
    );
    let batch = core::batch::ContactBatch {
        points,
        normals,
        count,
        m,
        space_dim,
        first,
    };
    let model = cone_model(model);
    let scores = detached(py, || {
        core::batch::exact_cones_dense(&batch, &model, tolerance, target.of_cones(), workers)
    })?;
    Ok(scores_out(py, scores))
}

/// The same of grasps of any sizes: `(n, s)` points and normals, grasp i holding the rows up
/// to `ends[i]` from the previous grasp's end.
#[pyfunction]
#[pyo3(signature = (
    points, normals, ends, model, tolerance, workers=None, target=(None, None, 2.0), first=0
))]
#[allow(clippy::too_many_arguments)]
fn exact_cone_quality_ragged<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    normals: PyReadonlyArray2<'py, f64>,
    ends: Vec<usize>,
    model: ConeModelArgs,
    tolerance: f64,
    workers: Option<usize>,
    target: TargetArgs<'py>,
    first: usize,
) -> PyResult<ScoresOut<'py>> {
    let target = Target::of(target)?;
    let space_dim = points.as_array().ncols();
    let batch = core::batch::RaggedContacts {
        points: contiguous(&points, "points")?,
        normals: contiguous(&normals, "normals")?,
        ends: &ends,
        space_dim,
        first,
    };
    let model = cone_model(model);
    let scores = detached(py, || {
        core::batch::exact_cones_ragged(&batch, &model, tolerance, target.of_cones(), workers)
    })?;
    Ok(scores_out(py, scores))
}

/// (d(W*), the paper's lower bound d(W*) r_null / (1 + d r_null) on r_con).
#[pyfunction]
fn null_bound(
    py: Python<'_>,
    unisense: PyReadonlyArray2<'_, f64>,
    bisense: PyReadonlyArray2<'_, f64>,
) -> PyResult<(f64, f64)> {
    let ws = system(&unisense, &bisense)?;
    detached(py, || core::null::null_bound(&ws))
}

type ScoresOut<'py> = (Bound<'py, PyArray1<f64>>, Vec<usize>);

fn scores_out(py: Python<'_>, scores: core::batch::Scores) -> ScoresOut<'_> {
    (scores.values.into_pyarray(py), scores.stopped_short)
}

/// (values, positions of the grasps whose engine stopped short) of a dense batch `(B, n, d)`
/// with optional bisense `(B, k, d)`.
#[pyfunction]
#[pyo3(signature = (
    wrenches, bisense, metric, method, workers=None, groups=None, target=(None, None, 2.0),
    first=0
))]
#[allow(clippy::too_many_arguments)]
fn quality_batch_dense<'py>(
    py: Python<'py>,
    wrenches: PyReadonlyArray3<'py, f64>,
    bisense: PyReadonlyArray3<'py, f64>,
    metric: &str,
    method: &str,
    workers: Option<usize>,
    groups: Option<Vec<usize>>,
    target: TargetArgs<'py>,
    first: usize,
) -> PyResult<ScoresOut<'py>> {
    let (metric, method) = metric_and_method(metric, method)?;
    let batch = dense_batch(&wrenches, &bisense, first)?;
    let target = Target::of(target)?;
    let scores = detached(py, || {
        let req = target.request(metric, method, groups.as_deref());
        core::batch::quality_dense(&batch, &req, workers)
    })?;
    Ok(scores_out(py, scores))
}

/// Force closure of every grasp of a dense batch `(B, n, d)` with bisense `(B, k, d)`.
#[pyfunction]
#[pyo3(signature = (wrenches, bisense, workers=None, first=0))]
fn closure_batch_dense<'py>(
    py: Python<'py>,
    wrenches: PyReadonlyArray3<'py, f64>,
    bisense: PyReadonlyArray3<'py, f64>,
    workers: Option<usize>,
    first: usize,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    let batch = dense_batch(&wrenches, &bisense, first)?;
    let closed = detached(py, || core::batch::closure_dense(&batch, workers))?;
    Ok(closed.into_pyarray(py))
}

/// Force closure of wrench systems of any sizes, laid out as for [`quality_batch_ragged`]
/// (`groups` is not read).
#[pyfunction]
#[pyo3(signature = (systems, workers=None, first=0))]
fn closure_batch_ragged<'py>(
    py: Python<'py>,
    systems: RaggedArgs<'py>,
    workers: Option<usize>,
    first: usize,
) -> PyResult<Bound<'py, PyArray1<bool>>> {
    let batch = ragged_batch(&systems, first)?;
    let closed = detached(py, || core::batch::closure_ragged(&batch, workers))?;
    Ok(closed.into_pyarray(py))
}

/// Wrench systems of any sizes, flat: every system's unisense entries and where each ends,
/// its bisense ones likewise, their dimensions, and (the hybrid metric) every system's labels.
type RaggedArgs<'py> = (
    PyReadonlyArray1<'py, f64>,
    Vec<usize>,
    PyReadonlyArray1<'py, f64>,
    Vec<usize>,
    Vec<usize>,
    Option<Vec<usize>>,
);

/// The core's view of [`RaggedArgs`], its systems counted from `first`.
fn ragged_batch<'a>(
    args: &'a RaggedArgs<'_>,
    first: usize,
) -> PyResult<core::batch::RaggedBatch<'a>> {
    let (unisense, unisense_ends, bisense, bisense_ends, dims, groups) = args;
    Ok(core::batch::RaggedBatch {
        unisense: contiguous(unisense, "wrenches")?,
        unisense_ends,
        bisense: contiguous(bisense, "wrenches")?,
        bisense_ends,
        dims,
        groups: groups.as_deref(),
        first,
    })
}

/// The data of a C-contiguous array; an error naming it otherwise.
fn contiguous<'a, D: numpy::ndarray::Dimension>(
    array: &'a numpy::PyReadonlyArray<'_, f64, D>,
    name: &str,
) -> PyResult<&'a [f64]> {
    array
        .as_slice()
        .map_err(|_| GraspError::new_err(format!("{name}: must be C-contiguous")))
}

/// A view of C-contiguous `(B, n, d)` unisense and `(B, k, d)` bisense arrays, their grasps
/// counted from `first`.
fn dense_batch<'a>(
    wrenches: &'a PyReadonlyArray3<'_, f64>,
    bisense: &'a PyReadonlyArray3<'_, f64>,
    first: usize,
) -> PyResult<core::batch::DenseBatch<'a>> {
    let (count, n, dim) = wrenches.as_array().dim();
    let (_, k, _) = bisense.as_array().dim();
    Ok(core::batch::DenseBatch {
        unisense: contiguous(wrenches, "wrenches")?,
        bisense: contiguous(bisense, "bisense")?,
        count,
        n,
        k,
        dim,
        first,
    })
}

/// (values, positions stopped short) of wrench systems of any sizes ([`RaggedArgs`]).
#[pyfunction]
#[pyo3(signature = (
    systems, metric, method, workers=None, target=(None, None, 2.0), first=0
))]
fn quality_batch_ragged<'py>(
    py: Python<'py>,
    systems: RaggedArgs<'py>,
    metric: &str,
    method: &str,
    workers: Option<usize>,
    target: TargetArgs<'py>,
    first: usize,
) -> PyResult<ScoresOut<'py>> {
    let (metric, method) = metric_and_method(metric, method)?;
    let target = Target::of(target)?;
    let batch = ragged_batch(&systems, first)?;
    let scores = detached(py, || {
        let req = target.request(metric, method, None);
        core::batch::quality_ragged(&batch, &req, workers)
    })?;
    Ok(scores_out(py, scores))
}

type RayOut<'py> = (f64, Bound<'py, PyArray1<i64>>, Bound<'py, PyArray1<f64>>);

/// Ray shooting: (max λ with λ·direction in conv(points), support indices, weights); λ = -inf
/// with empty support when the line misses the hull.
#[pyfunction]
fn ray_shoot<'py>(
    py: Python<'py>,
    points: PyReadonlyArray2<'py, f64>,
    direction: Vec<f64>,
) -> PyResult<RayOut<'py>> {
    let (_, d, p) = rows_of(&points);
    let hit = detached(py, || core::ray::ray_shoot(&p, d, &direction))?;
    let (lam, support, weights) = match hit {
        Some(h) => (h.lambda, h.support, h.weights),
        None => (f64::NEG_INFINITY, Vec::new(), Vec::new()),
    };
    let support: Vec<i64> = support.iter().map(|&i| i as i64).collect();
    Ok((lam, support.into_pyarray(py), weights.into_pyarray(py)))
}

/// The nasty-finger metric: the shortest ray from the origin along the boundary wrenches to
/// the boundary of conv(points).
#[pyfunction]
fn nasty(
    py: Python<'_>,
    points: PyReadonlyArray2<'_, f64>,
    boundary: PyReadonlyArray2<'_, f64>,
) -> PyResult<f64> {
    let (_, d, p) = rows_of(&points);
    let (_, db, b) = rows_of(&boundary);
    if db != d {
        return Err(GraspError::new_err(format!(
            "boundary_wrenches: must have {d} columns, got {db}"
        )));
    }
    detached(py, || core::nasty::nasty(&p, d, &b))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("MAX_WRENCHES", core::contact::MAX_WRENCHES)?;
    m.add("MAX_WORKERS", core::parallel::MAX_WORKERS)?;
    m.add("GraspError", m.py().get_type::<GraspError>())?;
    m.add_function(wrap_pyfunction!(contact_wrenches, m)?)?;
    m.add_function(wrap_pyfunction!(closure, m)?)?;
    m.add_function(wrap_pyfunction!(quality, m)?)?;
    m.add_function(wrap_pyfunction!(residual_radius, m)?)?;
    m.add_function(wrap_pyfunction!(quality_batch_dense, m)?)?;
    m.add_function(wrap_pyfunction!(closure_batch_dense, m)?)?;
    m.add_function(wrap_pyfunction!(closure_batch_ragged, m)?)?;
    m.add_function(wrap_pyfunction!(quality_batch_ragged, m)?)?;
    m.add_function(wrap_pyfunction!(exact_cone_quality, m)?)?;
    m.add_function(wrap_pyfunction!(exact_cone_quality_batch, m)?)?;
    m.add_function(wrap_pyfunction!(exact_cone_quality_ragged, m)?)?;
    m.add_function(wrap_pyfunction!(null_bound, m)?)?;
    m.add_function(wrap_pyfunction!(ray_shoot, m)?)?;
    m.add_function(wrap_pyfunction!(nasty, m)?)?;
    screw::register(m)?;
    planar::register(m)?;
    objects::register(m)?;
    control::register(m)?;
    Ok(())
}
