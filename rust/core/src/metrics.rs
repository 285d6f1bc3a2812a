//! Grasp metrics by finger-force constraint (paper, sections 2.3–2.5) and their dispatch.
//!
//! | metric      | paper  | feasible wrench set G                                   |
//! |-------------|--------|----------------------------------------------------------|
//! | `L1`        | χ_con  | conv(±bisense ∪ unisense)                                |
//! | `Linf`      | χ_max  | the zonotope Σ [0, w_i] + Σ [−b_j, b_j]                  |
//! | `SigmaMin`  | χ̃_2    | the ellipsoid W·Bⁿ; radius σ_min(W) (2.4 (1))            |
//!
//! The virtual-coefficient metrics μ_con and μ_max of 2.5 equal the `L1` and `Linf` radii: the
//! virtual coefficient is the dot product after the orthogonal swap of force and torque
//! coordinates, which preserves every distance.
//!
//! Signed value: `min_{|u|=1} h_G(u)`, which is the residual radius when the origin is interior
//! and minus the distance from the origin to G when it is outside. For χ_con, G is the convex
//! hull of the wrench points as the paper writes it, so a grasp that fails closure gets a useful
//! negative number; the zonotope always holds the origin (zero forces are feasible), so its
//! signed value of a non-closure grasp is 0.

use crate::brute::{min_offset_facet, min_zonotope_support, task_support};
use crate::closure::closure;
use crate::distance::nearest_point;
use crate::error::{invalid, Result};
use crate::linalg::{dot, rows, span_split};
use crate::support::PointHull;
use crate::tol;
use crate::wrench::WrenchSystem;

/// The finger-force constraint that defines the metric.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    L1,
    Linf,
    SigmaMin,
}

impl Metric {
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "l1" => Ok(Metric::L1),
            "linf" => Ok(Metric::Linf),
            "sigma_min" => Ok(Metric::SigmaMin),
            other => Err(invalid(
                "metric",
                format!("unknown metric {other:?}; expected one of 'l1', 'linf', 'sigma_min'"),
            )),
        }
    }
    pub fn name(&self) -> &'static str {
        match self {
            Metric::L1 => "l1",
            Metric::Linf => "linf",
            Metric::SigmaMin => "sigma_min",
        }
    }
}

/// How the metric is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The fastest exact engine available for the metric.
    Auto,
    /// The paper's enumeration (the reference; small inputs only).
    Brute,
}

impl Method {
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "auto" => Ok(Method::Auto),
            "brute" => Ok(Method::Brute),
            other => Err(invalid(
                "method",
                format!("unknown method {other:?}; expected 'auto' or 'brute'"),
            )),
        }
    }
}

/// The quality of a grasp under one metric.
#[derive(Debug, Clone, PartialEq)]
pub struct Quality {
    /// The residual radius; 0 when the grasp is not closure.
    pub value: f64,
    /// `min_{|u|=1} h_G(u)`: the radius when closed, otherwise minus the distance from the
    /// origin to G (see the module docs).
    pub signed: f64,
    pub closed: bool,
    /// Unit wrench direction in which the grasp is weakest: the limiting facet's outer normal.
    pub direction: Vec<f64>,
    /// Grip-matrix indices (bisense first) of the wrenches spanning the limiting facet.
    pub support: Vec<usize>,
    /// Lower and upper bounds of `value`; equal for exact results.
    pub bounds: (f64, f64),
}

impl Quality {
    fn exact(value: f64, signed: f64, direction: Vec<f64>, support: Vec<usize>) -> Self {
        Quality {
            value,
            signed,
            closed: value > 0.0,
            direction,
            support,
            bounds: (value, value),
        }
    }
}

/// Computes the quality of `ws` under `metric`. With a `task` (rows of length d), the value is
/// the largest r with `task ⊕ r·Ball ⊆ G` (paper 2.4 (4); an offset wrench w is the task
/// `{-w}`), and `signed` is the smallest facet margin `offset_f - max_t n_f·t`, negative when
/// the task set leaves G; `closed` still reports force closure of the grasp.
pub fn quality(
    ws: &WrenchSystem,
    metric: Metric,
    method: Method,
    task: Option<&[f64]>,
) -> Result<Quality> {
    if let Some(t) = task {
        if t.is_empty() || t.len() % ws.dim() != 0 {
            return Err(invalid("task", "must be a non-empty (t, d) array"));
        }
        if t.iter().any(|x| !x.is_finite()) {
            return Err(invalid("task", "contains NaN or inf"));
        }
    }
    let mut q = match (metric, method) {
        (Metric::L1, Method::Auto | Method::Brute) => l1_brute(ws, task)?,
        (Metric::Linf, Method::Auto | Method::Brute) => linf_brute(ws, task)?,
        (Metric::SigmaMin, _) => {
            if task.is_some() {
                return Err(invalid("task", "is not defined for metric 'sigma_min'"));
            }
            sigma_min(ws)
        }
    };
    if task.is_some() {
        q.closed = closure(ws).closed;
    }
    Ok(q)
}

/// A unit vector orthogonal to every row (rows spanning less than R^d), else `e_1`.
fn orthogonal_direction(data: &[f64], dim: usize, scale: f64) -> Vec<f64> {
    let split = span_split(data, dim, scale, tol::RANK);
    if split.rank < dim {
        split.complement[..dim].to_vec()
    } else {
        let mut e = vec![0.0; dim];
        e[0] = 1.0;
        e
    }
}

fn dedup_sorted(mut v: Vec<usize>) -> Vec<usize> {
    v.sort_unstable();
    v.dedup();
    v
}

/// χ_con by the hyperplane enumeration of 7.1 (1).
pub fn l1_brute(ws: &WrenchSystem, task: Option<&[f64]>) -> Result<Quality> {
    let (pts, origin) = ws.hull_points();
    residual_radius_brute(&pts, &origin, ws.dim(), task)
}

/// The residual radius of conv(points) by enumeration; `origin[i]` names the wrench behind
/// point i in the reported support.
pub fn residual_radius_brute(
    pts: &[f64],
    origin: &[usize],
    d: usize,
    task: Option<&[f64]>,
) -> Result<Quality> {
    let scale = tol::scale(pts, d);
    if pts.is_empty() || scale == 0.0 {
        let mut e = vec![0.0; d];
        e[0] = 1.0;
        return Ok(Quality::exact(0.0, 0.0, e, Vec::new()));
    }
    let side = tol::SIDE * scale;
    let first = &pts[..d];
    let diffs: Vec<f64> = rows(pts, d)
        .flat_map(|p| p.iter().zip(first).map(|(a, b)| a - b).collect::<Vec<_>>())
        .collect();
    let flat = span_split(&diffs, d, scale, tol::RANK).rank < d;
    let facet = if flat {
        None
    } else {
        min_offset_facet(pts, d, task)?
    };
    let signed_outside = || -> f64 {
        let np = nearest_point(&PointHull::new(pts, d));
        if np.distance <= tol::RADIUS * scale {
            0.0
        } else {
            -np.distance
        }
    };
    let Some(facet) = facet else {
        // Flat: the hull lies in a hyperplane u·x = c (c >= 0); -u is the weakest direction.
        let mut u = orthogonal_direction(&diffs, d, scale);
        if dot(&u, first) < 0.0 {
            u.iter_mut().for_each(|x| *x = -*x);
        }
        let direction: Vec<f64> = u.iter().map(|x| -x).collect();
        let signed = match task {
            None => signed_outside(),
            Some(_) => {
                // A flat G holds no ball; report the margin across its hyperplane.
                let up = dot(&u, first) - task_support(task, &u);
                let down = -dot(&u, first) - task_support(task, &direction);
                up.min(down).min(0.0)
            }
        };
        return Ok(Quality::exact(
            0.0,
            signed,
            direction,
            dedup_sorted(origin.to_vec()),
        ));
    };
    let support = dedup_sorted(
        rows(pts, d)
            .zip(origin)
            .filter(|(p, _)| (dot(p, &facet.normal) - facet.offset).abs() <= side)
            .map(|(_, &o)| o)
            .collect(),
    );
    let r = facet.margin;
    if r > tol::RADIUS * scale {
        Ok(Quality::exact(r, r, facet.normal, support))
    } else {
        let signed = if task.is_some() {
            r.min(0.0)
        } else if r < -tol::RADIUS * scale {
            signed_outside()
        } else {
            0.0
        };
        Ok(Quality::exact(0.0, signed, facet.normal, support))
    }
}

/// χ_max by the zonotope enumeration.
pub fn linf_brute(ws: &WrenchSystem, task: Option<&[f64]>) -> Result<Quality> {
    let d = ws.dim();
    let scale = ws.scale();
    let facet = min_zonotope_support(ws.unisense(), ws.bisense(), d, task)?;
    let all = ws.all_rows();
    let Some(facet) = facet else {
        return Ok(Quality::exact(
            0.0,
            0.0,
            orthogonal_direction(&all, d, scale),
            Vec::new(),
        ));
    };
    let side = tol::SIDE * scale;
    let support = rows(&all, d)
        .enumerate()
        .filter(|(_, w)| dot(w, &facet.normal).abs() <= side)
        .map(|(i, _)| i)
        .collect();
    let r = facet.margin;
    let zonotope_scale = rows(&all, d).map(crate::linalg::norm).sum::<f64>();
    if r > tol::RADIUS * zonotope_scale {
        Ok(Quality::exact(r, r, facet.normal, support))
    } else {
        // Without a task the zonotope holds the origin: min h = 0 exactly.
        let signed = if task.is_some() { r.min(0.0) } else { 0.0 };
        Ok(Quality::exact(0.0, signed, facet.normal, support))
    }
}

/// χ̃_2: the smallest singular value of the grip matrix (paper 2.4 (1)), reported as 0 when the
/// grasp is not force closure (the positivity axiom of 2.2).
pub fn sigma_min(ws: &WrenchSystem) -> Quality {
    let d = ws.dim();
    let all = ws.all_rows();
    let n = ws.len();
    let scale = ws.scale();
    let sv = crate::linalg::singular_values(&all, n, d);
    let sigma = if n >= d { sv[d - 1] } else { 0.0 };
    let closed = closure(ws).closed;
    let value = if closed { sigma } else { 0.0 };
    let direction = weakest_left_singular_vector(&all, n, d, scale);
    let mut q = Quality::exact(value, value, direction, (0..n).collect());
    q.closed = closed;
    q
}

/// The unit wrench u minimising |Wᵀu|: the right singular vector of the `(n, d)` row matrix
/// for its smallest singular value (the left singular vector of the grip matrix).
fn weakest_left_singular_vector(all: &[f64], n: usize, d: usize, scale: f64) -> Vec<f64> {
    if n < d || scale == 0.0 {
        return orthogonal_direction(all, d, scale);
    }
    let m = nalgebra::DMatrix::from_row_slice(n, d, all);
    let svd = m.svd(false, true);
    let v_t = svd.v_t.expect("requested V^T");
    let (i, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("d >= 1");
    v_t.row(i).iter().copied().collect()
}
