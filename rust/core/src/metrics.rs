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

use crate::brute::{differences, min_offset_facet_for, min_zonotope_support_for, Target};
use crate::closure::closure;
use crate::error::{invalid, Result};
use crate::expand::{self, BallNorm, ExpandOptions};
use crate::linalg::{dot, rows, span_split};
pub use crate::null::null_metric;
use crate::refine;
use crate::support::{PointHull, SupportSet, Zonotope};
use crate::support_sets::{ConeSlice, Hybrid, Smooth2};
use crate::tol;
use crate::wrench::WrenchSystem;

/// The finger-force constraint that defines the metric.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    /// χ_con: conv(±bisense ∪ unisense).
    L1,
    /// χ_max: the zonotope.
    Linf,
    /// χ_hyb: the Minkowski sum of per-group hulls (per-finger limits).
    Hybrid,
    /// χ_2: Σ f_i² <= 1 with unisense f_i >= 0 (a smooth set: reported with a bracket).
    L2,
    /// χ̃_2: σ_min of the grip matrix.
    SigmaMin,
    /// Trinkle's r_null (2.4 (2)).
    Null,
}

const METRIC_NAMES: &str = "'l1', 'linf', 'hybrid', 'l2', 'sigma_min', 'null'";

impl Metric {
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "l1" => Ok(Metric::L1),
            "linf" => Ok(Metric::Linf),
            "hybrid" => Ok(Metric::Hybrid),
            "l2" => Ok(Metric::L2),
            "sigma_min" => Ok(Metric::SigmaMin),
            "null" => Ok(Metric::Null),
            other => Err(invalid(
                "metric",
                format!("unknown metric {other:?}; expected one of {METRIC_NAMES}"),
            )),
        }
    }
    pub fn name(&self) -> &'static str {
        match self {
            Metric::L1 => "l1",
            Metric::Linf => "linf",
            Metric::Hybrid => "hybrid",
            Metric::L2 => "l2",
            Metric::SigmaMin => "sigma_min",
            Metric::Null => "null",
        }
    }
}

/// How the metric is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The fastest exact engine available for the metric: the expansion for l1, linf, hybrid
    /// and l2 up to [`expand::MAX_DIM`]; above it the reference enumeration for l1 and linf
    /// (the only exact engine there; an error for hybrid and l2).
    Auto,
    /// The paper's enumeration (the reference; l1 and linf, small inputs only).
    Brute,
    /// The support-function expansion ([`crate::expand`]).
    Expand,
}

/// The zonotope enumeration's steps that `auto` prefers to the expansion, by dimension: from
/// d = 8 a zonotope of few generators (n near d) has facets that are (d − 1)-parallelotopes of
/// 2^(d−1) vertices, which the expansion triangulates into ~(d − 1)! simplices each (12
/// generators in R¹¹ reached the facet limit after 3 s, its value 2.7× the radius), while
/// the enumeration's `C(n, d − 1)` hyperplanes are few. Measured (BENCHMARKS, "Zonotopes of
/// few generators"): the enumeration is the faster below about 2e6 steps in d = 8–9 and 5e7
/// from d = 10; with more generators the expansion is.
fn enumerates_the_zonotope(d: usize, generators: usize) -> bool {
    let budget = match d {
        0..=7 => return false,
        8 | 9 => 2e6,
        _ => 5e7,
    };
    crate::brute::zonotope_work(generators, d) <= budget
}

impl Method {
    /// The engine this method stands for with `metric` in dimension `d`.
    fn resolved(self, metric: Metric, d: usize) -> Self {
        match self {
            Method::Auto if d > expand::MAX_DIM && matches!(metric, Metric::L1 | Metric::Linf) => {
                Method::Brute
            }
            method => method,
        }
    }

    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "auto" => Ok(Method::Auto),
            "brute" => Ok(Method::Brute),
            "expand" => Ok(Method::Expand),
            other => Err(invalid(
                "method",
                format!("unknown method {other:?}; expected 'auto', 'brute' or 'expand'"),
            )),
        }
    }
}

/// What to compute: the metric, the method, and the optional task set and groups.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Request<'a> {
    pub metric: Metric,
    pub method: Method,
    /// `(t, d)` task wrenches, row-major: the largest r with `task ⊕ r·Ball ⊆ G`.
    pub task: Option<&'a [f64]>,
    /// The group of every wrench (grip-matrix order) for [`Metric::Hybrid`]; default: one
    /// group per wrench.
    pub groups: Option<&'a [usize]>,
    /// `(d, d)` symmetric positive semi-definite A: measure the largest `r·A·Ball` instead of
    /// `r·Ball` (paper 2.4 (3): ellipsoids, weighted norms, and with a projector A the
    /// force-only or torque-only subspace radius).
    pub shape: Option<&'a [f64]>,
    /// The ball measured when there is no `shape` (paper 2.4 (3), other norms): the Euclidean
    /// ball (the residual radius), the cube `[-1, 1]^d` or the cross-polytope `conv{±e_i}`.
    pub ball: BallNorm<'a>,
    /// Compute the value, `signed`, `closed` and the bounds only: `direction` and `support`
    /// come back empty for the support-function metrics, and with a task the closure test
    /// is skipped, so `closed` is the engine's own flag, not force closure: a batch reads the
    /// value alone.
    pub value_only: bool,
    /// The least and largest eigenvalues of `shape`, found by [`Request::checked`] for a batch
    /// (once, not per grasp); `None`: found at each call. Set with the shape it belongs to
    /// only: [`Request::shape`] clears it.
    pub(crate) spectrum: Option<(f64, f64)>,
}

impl Request<'static> {
    /// The metric by the automatic method, without task or groups.
    pub fn new(metric: Metric) -> Self {
        Request {
            metric,
            method: Method::Auto,
            task: None,
            groups: None,
            shape: None,
            ball: BallNorm::Euclidean,
            value_only: false,
            spectrum: None,
        }
    }
}

impl<'a> Request<'a> {
    pub fn method(self, method: Method) -> Self {
        Request { method, ..self }
    }
    pub fn task(self, task: &'a [f64]) -> Request<'a> {
        Request {
            task: Some(task),
            ..self
        }
    }
    pub fn groups(self, groups: &'a [usize]) -> Request<'a> {
        Request {
            groups: Some(groups),
            ..self
        }
    }
    pub fn ball(self, ball: BallNorm<'a>) -> Request<'a> {
        Request { ball, ..self }
    }
    pub fn value_only(self) -> Self {
        Request {
            value_only: true,
            ..self
        }
    }
    pub fn shape(self, shape: &'a [f64]) -> Request<'a> {
        Request {
            shape: Some(shape),
            spectrum: None,
            ..self
        }
    }

    /// [`Request::check`]ed for wrench dimension `d`, with the ellipsoid's eigenvalues kept for
    /// the calls that follow (a batch's grasps).
    pub fn checked(self, d: usize) -> Result<Request<'a>> {
        self.check_task(d)?;
        if !is_support_function(self.metric) && self.ball != BallNorm::Euclidean {
            return Err(not_defined_for("ball", self.metric));
        }
        let spectrum = match self.shape {
            Some(a) => Some(shape_spectrum(a, d, self.metric)?),
            None => None,
        };
        Ok(Request { spectrum, ..self })
    }

    /// Checks what the request holds beside the wrenches, for wrench dimension `d`: the task
    /// rows, the ellipsoid, and whether the metric takes them. [`quality`] checks them for
    /// every system; a batch checks them once, so that even an empty batch reports them.
    pub fn check(&self, d: usize) -> Result<()> {
        self.checked(d).map(drop)
    }

    fn check_task(&self, d: usize) -> Result<()> {
        let Some(t) = self.task else { return Ok(()) };
        check_task_rows(t, d)?;
        if !is_support_function(self.metric) {
            return Err(not_defined_for("task", self.metric));
        }
        Ok(())
    }
}

/// Whether a metric is a support function's radius: positively homogeneous, and measured
/// about a task set or an offset, in another norm's ball or an ellipsoid (σ_min and r_null are
/// not).
fn is_support_function(metric: Metric) -> bool {
    matches!(
        metric,
        Metric::L1 | Metric::Linf | Metric::Hybrid | Metric::L2
    )
}

fn not_defined_for(name: &'static str, metric: Metric) -> crate::Error {
    invalid(
        name,
        format!("is not defined for metric '{}'", metric.name()),
    )
}

/// The least and largest eigenvalues of a validated ellipsoid `A` (`(d, d)`, row-major):
/// finite, symmetric, positive semi-definite and not zero, for a metric that takes it.
fn shape_spectrum(a: &[f64], d: usize, metric: Metric) -> Result<(f64, f64)> {
    if a.len() != d * d || a.iter().any(|x| !x.is_finite()) {
        return Err(invalid(
            "ball",
            format!("must be a finite ({d}, {d}) matrix"),
        ));
    }
    let sym = (0..d).all(|i| {
        (0..d).all(|j| (a[i * d + j] - a[j * d + i]).abs() <= 1e-12 * (1.0 + a[i * d + j].abs()))
    });
    if !sym {
        return Err(invalid("ball", "must be symmetric"));
    }
    let eig = nalgebra::DMatrix::from_row_slice(d, d, a).symmetric_eigenvalues();
    let (lo, hi) = (eig.min(), eig.max());
    if !(lo.is_finite() && hi.is_finite()) {
        // 1e308 in every entry: the error said the ball was "so small".
        return Err(invalid(
            "ball",
            "its eigenvalues overflow: divide it by a common factor",
        ));
    }
    if hi <= 0.0 || lo < -1e-12 * hi {
        return Err(invalid(
            "ball",
            "must be positive semi-definite and not zero",
        ));
    }
    if !is_support_function(metric) {
        return Err(not_defined_for("ball", metric));
    }
    Ok((lo, hi))
}

/// The quality of a grasp under one metric.
#[derive(Debug, Clone, PartialEq)]
pub struct Quality {
    /// The residual radius; 0 when the grasp is not closure.
    pub value: f64,
    /// `min_{|u|=1} h_G(u)`: the radius when closed, otherwise minus the distance from the
    /// origin to G (see the module docs).
    pub signed: f64,
    /// Force closure, as [`closure()`] decides it: the expansion agrees with that test except
    /// within [`tol::CLOSURE_BAND`] of the boundary of closure, where the test decides.
    pub closed: bool,
    /// Unit wrench direction in which the grasp is weakest: the limiting facet's outer normal.
    pub direction: Vec<f64>,
    /// Grip-matrix indices (bisense first) of the wrenches spanning the limiting facet.
    pub support: Vec<usize>,
    /// Lower and upper bounds of `value`; equal for exact results.
    pub bounds: (f64, f64),
    /// Whether the engine closed `bounds` as far as rounding lets it, short of its relative
    /// promise: `l2`'s expansion, whose bracket cannot close much below its geometric
    /// tolerance, so a radius far below the set's scale is bracketed to
    /// [`tol::SMOOTH_FLOOR`] of the scale instead of 1e-9 relative. Such bounds are finished,
    /// not [`Quality::stopped_short`].
    pub resolved: bool,
}

/// The relative gap at which a polytope's expansion stops short of its final facet: far below
/// the 1e-9 of a smooth set's default, which a bracket about an offset's centre could reach
/// first (8e-10 off on a planar `linf` grasp), so that the runs end on a facet.
const POLYTOPE_GAP: f64 = 1e-13;

/// The widest relative bracket `(upper - lower) / upper` of a finished [`quality`]: the
/// polytope metrics end with equal bounds, `l2` within its 1e-9 tolerance (a task's minima of
/// brackets can be slightly wider, hence the slack).
const FINISHED_GAP: f64 = 1e-8;

impl Quality {
    /// Whether the engine stopped before its bracket closed: at the expansion's limits (2 000 000
    /// facets, 100 000 support queries) or on insertions that kept failing their checks.
    /// `value` is then not exact: it is the upper bound of `bounds`, or 0 for a grasp whose
    /// radius went unproven positive, with bounds `(0, upper)` (`closed` is then the closure
    /// test's verdict). (The exact cones promise a wider
    /// bracket where linearisations complete it: [`exact_cone_quality`] returns its own
    /// verdict.)
    pub fn stopped_short(&self) -> bool {
        let (lower, upper) = self.bounds;
        !self.resolved && upper - lower > FINISHED_GAP * upper.abs()
    }

    /// Takes the closure test's verdict, which decides near the boundary of closure (see
    /// [`tol::CLOSURE_BAND`]): an open grasp's radius is 0 and its `signed` at most 0; a
    /// closure grasp keeps its bounds and a `signed` of at least 0, so its radius can be 0,
    /// below the radius tolerance.
    fn with_closure(mut self, closed: bool) -> Self {
        self.closed = closed;
        if closed {
            self.signed = self.signed.max(0.0);
        } else {
            self.value = 0.0;
            self.bounds = (0.0, 0.0);
            self.signed = self.signed.min(0.0);
        }
        self
    }

    /// The quality measured in `A / unit` as it is in A (see [`unit_shape`]): the radius and
    /// its bounds divided by `unit`; a negative `signed` is a Euclidean distance, which A does
    /// not scale. An error naming `ball` when the radius overflows (A below ~1e-300).
    fn in_a_shape_larger_by(mut self, unit: f64) -> Result<Self> {
        self.value /= unit;
        self.bounds = (self.bounds.0 / unit, self.bounds.1 / unit);
        if self.signed > 0.0 {
            self.signed /= unit;
        }
        if !(self.value.is_finite() && self.bounds.1.is_finite()) {
            return Err(invalid(
                "ball",
                "is so small that the radius in it exceeds the floating-point range",
            ));
        }
        Ok(self)
    }

    fn exact(value: f64, signed: f64, direction: Vec<f64>, support: Vec<usize>) -> Self {
        Quality {
            value,
            signed,
            closed: value > 0.0,
            direction,
            support,
            bounds: (value, value),
            resolved: false,
        }
    }
}

/// Computes the quality of `ws` as `req` asks. With a `task` (rows of length d), the value is
/// the largest r with `task ⊕ r·Ball ⊆ G` (paper 2.4 (4); an offset wrench w is the task
/// `{-w}`), and `signed` is `min_{|u|=1} (h_G(u) - h_T(u))`: that r when the task set fits in
/// G, otherwise minus the largest Euclidean distance from a task wrench to G, whatever the
/// ball (an open grasp's `signed` too); `closed` still reports force closure of the grasp.
pub fn quality(ws: &WrenchSystem, req: &Request<'_>) -> Result<Quality> {
    let d = ws.dim();
    req.check_task(d)?;
    if let Some(g) = req.groups {
        if g.len() != ws.len() {
            return Err(invalid(
                "groups",
                format!("needs one group per wrench ({}), got {}", ws.len(), g.len()),
            ));
        }
    }
    // A zonotope of few generators in a high dimension, `linf`'s set and that of `hybrid` with
    // a group per wrench (Σ conv{0, w_i} = Σ [0, w_i]), is enumerated where the expansion would
    // triangulate it; an open grasp without a task is 0 at once by the expansion's probe.
    let zonotope = || match req.metric {
        Metric::Linf => true,
        Metric::Hybrid => req.groups.is_none_or(one_wrench_each),
        _ => false,
    };
    let enumerated = Request {
        metric: Metric::Linf,
        method: Method::Brute,
        ..*req
    };
    let auto = req.method == Method::Auto;
    if auto
        && enumerates_the_zonotope(d, ws.len())
        && zonotope()
        && (req.task.is_some() || closure(ws)?.closed)
    {
        return quality_of_resolved(ws, &enumerated);
    }
    let resolved = Request {
        method: req.method.resolved(req.metric, d),
        ..*req
    };
    let q = quality_of_resolved(ws, &resolved)?;
    // An expansion of a zonotope that stopped short (its facet limit: a zonotope of few
    // generators beyond the budget, as the 12-cube's 24) is enumerated where that is affordable.
    let expanded = resolved.method == Method::Auto;
    if expanded
        && q.stopped_short()
        && zonotope()
        && crate::brute::zonotope_work(ws.len(), d) <= ENUMERATION_AFTER_A_STOP
    {
        return quality_of_resolved(ws, &enumerated);
    }
    Ok(q)
}

/// The zonotope enumeration's steps `auto` spends where the expansion stopped short (about 2
/// s on two cores for the 12-cube's 4.9e8).
const ENUMERATION_AFTER_A_STOP: f64 = 1e9;

/// [`quality`] of a request whose engine is chosen and whose groups are checked.
fn quality_of_resolved(ws: &WrenchSystem, req: &Request<'_>) -> Result<Quality> {
    // The support-function metrics are positively homogeneous (r(λW) = λ r(W), 2.2), for any
    // fixed ball: compute at unit scale, so that neither 1e-300 nor 1e300 wrenches underflow
    // or overflow when squared (exactly: the factor is a power of two).
    let homogeneous = is_support_function(req.metric);
    if let Some((unit, scale)) = homogeneous.then(|| ws.at_unit_scale()).flatten() {
        let task = req.task.map(|t| tol::divided_exactly(t, scale));
        let inner = Request {
            task: task.as_deref(),
            ..*req
        };
        let mut q = quality_at_unit_scale(&unit, &inner)?;
        q.value *= scale;
        q.signed *= scale;
        q.bounds = (q.bounds.0 * scale, q.bounds.1 * scale);
        return Ok(q);
    }
    quality_at_unit_scale(ws, req)
}

/// Whether no two wrenches share a group.
fn one_wrench_each(groups: &[usize]) -> bool {
    let mut sorted = groups.to_vec();
    sorted.sort_unstable();
    sorted.windows(2).all(|w| w[0] != w[1])
}

/// The residual radius of conv(points) (row-major `(n, dim)`): [`quality`]'s `l1` of the
/// points as unisense wrenches, its errors naming `points`.
pub fn residual_radius(points: &[f64], dim: usize, method: Method) -> Result<Quality> {
    let in_terms_of_points = |e: crate::Error| match e {
        crate::Error::InvalidInput {
            name: "ws" | "unisense",
            reason,
        } => invalid(
            "points",
            reason.replacen("wrench dimension", "dimension", 1),
        ),
        e => e,
    };
    let ws = WrenchSystem::unisense_only(dim, points.to_vec()).map_err(in_terms_of_points)?;
    quality(&ws, &Request::new(Metric::L1).method(method)).map_err(in_terms_of_points)
}

/// [`quality`] of a validated request, at unit scale for the homogeneous metrics.
fn quality_at_unit_scale(ws: &WrenchSystem, req: &Request<'_>) -> Result<Quality> {
    match req.shape {
        Some(a) => quality_in_shape(ws, req, a),
        None => quality_in_ball(ws, req),
    }
}

/// The largest `r` with `task ⊕ r·A·Ball ⊆ G`. An invertible A maps the problem to the unit
/// ball (`r·A·B ⊆ G - t  <=>  r·B ⊆ A⁻¹(G - t)`, a linear image of the same kind of set, so
/// every engine applies); a singular A (a subspace) is `r = min_f (c_f - h_T(n_f)) / |A n_f|`,
/// by the expansion with facets ranked by that ratio ([`BallNorm::Shape`]) or, with
/// `method="brute"`, facet by facet in the reference enumeration. An invertible A's small
/// radius is measured that way too, where its refinement reaches it.
fn quality_in_shape(ws: &WrenchSystem, req: &Request<'_>, a: &[f64]) -> Result<Quality> {
    let (lo, hi) = match req.spectrum {
        Some(spectrum) => spectrum,
        None => shape_spectrum(a, ws.dim(), req.metric)?,
    };
    let (unit, scaled) = unit_shape(a, hi);
    quality_in_unit_shape(ws, req, &scaled, (lo / unit, hi / unit))?.in_a_shape_larger_by(unit)
}

/// `r(c·A) = r(A) / c`: the engines' tolerances are relative to the wrenches' scale, so they
/// measure the ratio `c_f / |A n_f|` in the units of a facet's distance only when λ_max(A) is
/// near one. The power of two `c` with λ_max(A / c) in [1, 2) (`hi`: λ_max(A)), and `A / c`;
/// a power of two scales every figure exactly ([`Quality::in_a_shape_larger_by`]).
fn unit_shape(a: &[f64], hi: f64) -> (f64, Vec<f64>) {
    let unit = 2f64.powi(hi.log2().floor() as i32);
    (unit, a.iter().map(|x| x / unit).collect())
}

/// [`quality_in_shape`] for a validated A whose largest eigenvalue is in [1, 2) (`lo`, `hi`: its
/// least and largest eigenvalues).
fn quality_in_unit_shape(
    ws: &WrenchSystem,
    req: &Request<'_>,
    a: &[f64],
    (lo, hi): (f64, f64),
) -> Result<Quality> {
    let d = ws.dim();
    let inner = Request {
        shape: None,
        ..*req
    };
    // Mapped by A⁻¹, the wrenches are rounded by eps of their mapped scale, up to S/λ_min: the
    // radius r moves by eps·S/λ_min, 1e-8 of it where r·λ_min is 1e-8 of S (a thin set, or an
    // ill-conditioned A). Such a radius is measured again in wrench coordinates, by the
    // expansion in the ball `Shape(a)` (which refines radii whose facets lie within 1e-6 of
    // the scale) or the enumeration, as a flat A is.
    if lo > 1e-9 * hi {
        let q = quality_in_mapped_shape(ws, req, a, lo)?;
        let summed = Zonotope::new(ws.unisense(), ws.bisense(), d).scale();
        let small = q.closed && q.value * lo <= refine::REFINED_BELOW * summed;
        if req.metric == Metric::L2 || !small {
            return Ok(q);
        }
    }
    if req.method != Method::Brute {
        // A flat ellipsoid, or an invertible one's small radius: the expansion ranks facets by
        // `c_f / |A n_f|` (BallNorm::Shape) and refines the nearest.
        let mut q = quality(
            ws,
            &Request {
                ball: BallNorm::Shape(a),
                ..inner
            },
        )?;
        // The expansion of a set that holds the origin has taken the closure test's verdict,
        // and that of `l1`'s hull decided closure too ([`closure_beyond_the_band`]), unless
        // the enumeration took over above the expansion's dimensions.
        let expanded_hull =
            req.metric == Metric::L1 && req.method.resolved(req.metric, d) != Method::Brute;
        if req.task.is_some() || !(holds_origin(req.metric) || expanded_hull) {
            q = with_closure_of(q, ws, req)?;
        }
        return Ok(q);
    }
    let target = Target {
        task: req.task,
        shape: Some(a),
        ..Default::default()
    };
    // A task set beyond a facet parallel to the section (margin −∞), or a flat G (which holds
    // no ball): value 0, and `signed` minus the task's distance (the origin's without a task).
    let q = match req.metric {
        Metric::L1 => l1_brute(ws, &target)?,
        Metric::Linf => linf_brute(ws, &target)?,
        _ => {
            return Err(invalid(
                "method",
                "'brute' (the reference enumeration) exists for 'l1' and 'linf' only",
            ))
        }
    };
    zonotope_below_its_tolerance(with_closure_of(q, ws, req)?, ws, req, BallNorm::Shape(a))
}

/// [`quality_in_shape`] for an invertible A (`lo`: its least eigenvalue): the quality of
/// `A⁻¹G` in the unit ball.
fn quality_in_mapped_shape(
    ws: &WrenchSystem,
    req: &Request<'_>,
    a: &[f64],
    lo: f64,
) -> Result<Quality> {
    let d = ws.dim();
    // By LU: `try_inverse` itself takes cofactors in d <= 4, whose error grows as the square
    // of A's condition (a radius 3e-6 off in d = 3 with condition 3e4).
    let inv = nalgebra::DMatrix::from_row_slice(d, d, a)
        .lu()
        .try_inverse()
        .ok_or_else(|| invalid("ball", "is singular"))?;
    // Rows of length d, each multiplied by A⁻¹.
    let map = |v: &[f64]| -> Vec<f64> {
        rows(v, d)
            .flat_map(|x| {
                (0..d)
                    .map(|i| (0..d).map(|j| inv[(i, j)] * x[j]).sum::<f64>())
                    .collect::<Vec<_>>()
            })
            .collect()
    };
    let mapped = WrenchSystem::new(d, map(ws.bisense()), map(ws.unisense()))?;
    let task = req.task.map(map);
    let inner = Request {
        task: task.as_deref(),
        shape: None,
        ..*req
    };
    let mut q = quality(&mapped, &inner)?;
    if q.direction.len() == d {
        // A facet u·y <= c of A⁻¹G is (A⁻¹u)·x <= c in wrench coordinates (A symmetric).
        let back = map(&q.direction);
        let n = crate::linalg::norm(&back);
        if n > 0.0 {
            q.direction = back.iter().map(|x| x / n).collect();
        }
    }
    // A negative `signed` is a distance in the mapped coordinates; the contract's is the
    // Euclidean distance in wrench space, whatever the ball, as the other balls report it.
    if q.signed < 0.0 {
        q.signed = quality(
            ws,
            &Request {
                shape: None,
                ..*req
            },
        )?
        .signed
        .min(0.0);
    }
    // Closure is invariant under A⁻¹, but near its boundary the test on the mapped
    // wrenches can decide otherwise than on the given ones, which decide there. Away from it
    // the verdict stands: `r·A·B ⊆ G` holds the Euclidean ball of radius `r·λ_min`, and a
    // negative `signed` is the Euclidean distance.
    let band = tol::CLOSURE_BAND * ws.scale();
    let decided = req.task.is_none()
        && match q.closed {
            true => q.bounds.0 * lo > band,
            false => q.signed < -band,
        };
    Ok(match decided {
        true => q,
        false => with_closure_of(q, ws, req)?,
    })
}

/// [`quality`] of a validated request without an ellipsoid (the Euclidean or a p-norm ball).
fn quality_in_ball(ws: &WrenchSystem, req: &Request<'_>) -> Result<Quality> {
    let d = ws.dim();
    let single_task = req.task.filter(|t| t.len() == d);
    let many_task = req.task.is_some() && single_task.is_none();
    let target = Target {
        task: req.task,
        ball: req.ball,
        ..Default::default()
    };
    let engine = Engine {
        metric: req.metric,
        groups: req.groups,
        ball: req.ball,
        value_only: req.value_only,
    };
    let mut q = match (req.metric, req.method) {
        (Metric::SigmaMin | Metric::Null, _) if req.ball != BallNorm::Euclidean => {
            return Err(not_defined_for("ball", req.metric))
        }
        (Metric::SigmaMin, _) => sigma_min(ws)?,
        (Metric::Null, _) => null_metric(ws)?,
        (Metric::L1, Method::Brute) => l1_brute(ws, &target)?,
        (Metric::Linf, Method::Brute) => linf_brute(ws, &target)?,
        (Metric::Hybrid | Metric::L2, Method::Brute) => {
            return Err(invalid(
                "method",
                "'brute' (the reference enumeration) exists for 'l1' and 'linf' only",
            ))
        }
        _ if many_task => by_expansion_of_task(ws, &engine, req.task)?,
        _ => by_expansion(ws, &engine, single_task)?,
    };
    if req.task.is_some() {
        q = with_closure_of(q, ws, req)?;
    } else if req.method == Method::Brute {
        q = decided_near_the_boundary_of_closure(q, ws, ws.scale())?;
        q = zonotope_below_its_tolerance(q, ws, req, req.ball)?;
    }
    Ok(q)
}

/// The reference enumeration's result `q` for `req` in `ball`: a χ_max radius of 0 of a closure
/// grasp without a task (below the zonotope's tolerance, or a zonotope flat to it) is
/// bracketed by the paper's chain, as the expansion's is ([`bracketed_by_the_chain`]).
fn zonotope_below_its_tolerance(
    q: Quality,
    ws: &WrenchSystem,
    req: &Request<'_>,
    ball: BallNorm<'_>,
) -> Result<Quality> {
    if !(req.metric == Metric::Linf && req.task.is_none() && q.closed && q.value == 0.0) {
        return Ok(q);
    }
    let summed = Zonotope::new(ws.unisense(), ws.bisense(), ws.dim()).scale();
    let eps = radius_tolerance(Metric::Linf) * summed;
    bracketed_by_the_chain(q, ws, ws.len() as f64, eps, ball)
}

/// What the expansion measures: the metric's set, the hybrid groups, the ball; and whether
/// the caller reads the value alone.
struct Engine<'a> {
    metric: Metric,
    groups: Option<&'a [usize]>,
    ball: BallNorm<'a>,
    value_only: bool,
}

/// l1, linf, hybrid or l2 by the expanding polytope on the metric's support function, shifted
/// by `-task` when a single task wrench (an offset) is given.
fn by_expansion(ws: &WrenchSystem, engine: &Engine<'_>, task: Option<&[f64]>) -> Result<Quality> {
    let (metric, groups) = (engine.metric, engine.groups);
    let d = ws.dim();
    if d > expand::MAX_DIM {
        let elsewhere = match metric {
            Metric::L1 | Metric::Linf => "method=\"auto\" or \"brute\" enumerates".to_string(),
            _ => format!("no other engine computes '{}'", metric.name()),
        };
        return Err(invalid(
            "ws",
            format!(
                "wrench dimension {d} is above the expansion's limit of {}; {elsewhere}",
                expand::MAX_DIM
            ),
        ));
    }
    let singletons: Vec<usize>;
    let points;
    let hybrid;
    let hull;
    let zonotope;
    let smooth;
    // `k` of the paper's chain `r <= k·r_con` (2.3): the wrenches, the groups, or √n for χ_2.
    let mut chain = ws.len() as f64;
    let mut hull_points = None;
    let mut groups_hull = None;
    let mut hybrid_groups: Option<&[usize]> = None;
    let set: &dyn SupportSet = match metric {
        Metric::L1 => {
            // With no bisense wrenches the hull's points are the unisense rows themselves.
            hull = match ws.n_bisense() {
                0 => PointHull::with_scale(ws.unisense(), d, ws.scale()),
                _ => {
                    points = ws.hull_points().0;
                    PointHull::with_scale(&points, d, ws.scale())
                }
            };
            hull_points = Some(hull.points);
            &hull
        }
        Metric::Linf => {
            zonotope = Zonotope::new(ws.unisense(), ws.bisense(), d);
            &zonotope
        }
        Metric::Hybrid => {
            let g = match groups {
                Some(g) => g,
                None => {
                    singletons = (0..ws.len()).collect();
                    &singletons
                }
            };
            hybrid = Hybrid::from_system(ws, g)?;
            hybrid_groups = Some(g);
            chain = hybrid.n_groups() as f64;
            groups_hull = Some(&hybrid);
            &hybrid
        }
        Metric::L2 => {
            smooth = Smooth2::from_system(ws);
            chain = (ws.len() as f64).sqrt();
            &smooth
        }
        Metric::SigmaMin | Metric::Null => {
            return Err(invalid("metric", "has no support-function expansion"))
        }
    };
    let shift: Option<Vec<f64>> = task.map(|t| t.iter().map(|x| -x).collect());
    let shifted;
    let set: &dyn SupportSet = match &shift {
        Some(w) => {
            shifted = Shifted {
                inner: set,
                shift: w,
            };
            &shifted
        }
        None => set,
    };
    let opts = ExpandOptions {
        ball: engine.ball,
        tolerance: match metric {
            Metric::L2 => ExpandOptions::default().tolerance,
            _ => POLYTOPE_GAP,
        },
        side: match metric {
            Metric::L2 => tol::SMOOTH_SIDE,
            Metric::Linf | Metric::Hybrid => tol::SUMMED_SIDE,
            _ => tol::SIDE,
        },
        flatness: match metric {
            Metric::Linf | Metric::Hybrid => 1e-3 * tol::SIDE,
            _ => 0.0,
        },
        // The other sets hold the origin (f = 0) unless shifted.
        probe_outside: metric == Metric::L1 || shift.is_some(),
        refine: metric != Metric::L2,
        // The hull's small radii are measured again, its tied facets too ([`refine_radius`]).
        ties_below: match metric {
            Metric::L1 | Metric::Linf | Metric::Hybrid => refine::REFINED_BELOW,
            _ => 0.0,
        },
        ..ExpandOptions::default()
    };
    // The closure test decides first whether the origin is on the boundary of a set that holds
    // it ([`on_the_boundary`]).
    let verdict = match shift.is_none() && holds_origin(metric) {
        true => Some(closure(ws)?),
        false => None,
    };
    let mut e = match verdict.as_ref().and_then(|c| c.escape_direction.as_deref()) {
        Some(y) => on_the_boundary(y),
        None => expand::residual_radius(set, &opts)?,
    };
    let scale = set.scale().max(f64::MIN_POSITIVE);
    let side = tol::SIDE * scale;
    if let Some(points) = hull_points {
        refine_radius(&mut e, points, d, scale, task.unwrap_or(&[]), engine.ball);
    }
    if opts.ties_below > 0.0 && metric != Metric::L1 {
        let sum = || match groups_hull {
            Some(hybrid) => hybrid.summands(),
            None => refine::Summands::zonotope(ws.unisense(), ws.bisense(), d),
        };
        refine_sum_radius(&mut e, sum, task.unwrap_or(&[]), scale, engine.ball);
    }
    let direction = match engine.value_only {
        true => Vec::new(),
        false => std::mem::take(&mut e.direction),
    };
    let support = match metric {
        _ if engine.value_only => Vec::new(),
        Metric::L1 => {
            let (pts, origin) = ws.hull_points();
            let h = direction_support(&pts, d, &direction, shift.as_deref());
            dedup_sorted(
                rows(&pts, d)
                    .zip(&origin)
                    .filter(|(p, _)| dot(p, &direction) >= h - side)
                    .map(|(_, &o)| o)
                    .collect(),
            )
        }
        Metric::Hybrid => match hybrid_groups {
            Some(groups) => face_of_the_groups(ws, groups, &direction, side),
            None => Vec::new(),
        },
        _ => {
            let all = ws.all_rows();
            rows(&all, d)
                .enumerate()
                .filter(|(_, w)| dot(w, &direction).abs() <= side)
                .map(|(i, _)| i)
                .collect()
        }
    };
    let interior = e.interior;
    let q = expansion_quality(e, metric, scale, direction, support);
    Ok(match verdict {
        Some(c) if c.closed && q.value == 0.0 => {
            bracketed_by_the_chain(q, ws, chain, opts.side * scale, engine.ball)?
        }
        Some(c) => q.with_closure(c.closed),
        None if shift.is_none() => match engine.ball {
            BallNorm::Shape(_) => closure_beyond_the_band(q, ws, scale, interior)?,
            _ => decided_near_the_boundary_of_closure(q, ws, scale)?,
        },
        None => q,
    })
}

/// The wrenches (grip-matrix order) on the face along `u` of χ_hyb's set, the sum of the
/// groups' `conv({0} ∪ group)`: that face is the sum of theirs, so in each group those within
/// `side` of its support `max(0, max u·w)` (bisense wrenches in either sense); a group whose
/// support is the origin's 0 adds those orthogonal to u, which lie on the face with it.
fn face_of_the_groups(ws: &WrenchSystem, groups: &[usize], u: &[f64], side: f64) -> Vec<usize> {
    let k = ws.n_bisense();
    let all = ws.all_rows();
    let reach: Vec<f64> = rows(&all, ws.dim())
        .enumerate()
        .map(|(i, w)| match i < k {
            true => dot(w, u).abs(),
            false => dot(w, u),
        })
        .collect();
    let mut top = rustc_hash::FxHashMap::<usize, f64>::default();
    for (&g, &x) in groups.iter().zip(&reach) {
        let best = top.entry(g).or_insert(0.0);
        *best = best.max(x);
    }
    (0..reach.len())
        .filter(|&i| reach[i] >= top[&groups[i]] - side)
        .collect()
}

/// An unshifted `l1` quality in an ellipsoid with the closure verdict: an ellipsoid's radius
/// does not tell it (a flat one, a section, fits a grasp that is not closure but holds a force
/// disc), so closure is proven by the Euclidean ball about the origin in the expansion's first
/// inner polytope (`interior`, beyond [`tol::CLOSURE_BAND`] of the scale), an open grasp by
/// its `signed`, the Euclidean distance to G, below minus the band, and only a grasp within
/// the band goes to the closure test.
fn closure_beyond_the_band(
    q: Quality,
    ws: &WrenchSystem,
    scale: f64,
    interior: f64,
) -> Result<Quality> {
    let band = tol::CLOSURE_BAND * scale;
    let closed = match (interior > band, q.signed < -band) {
        (true, _) => true,
        (false, true) => false,
        (false, false) => closure(ws)?.closed,
    };
    Ok(q.with_closure(closed))
}

/// A closure grasp whose χ_max, χ_hyb or χ_2 radius r in `ball` the expansion could not tell
/// from 0: a set thinner than the expansion's tolerance `eps`, which is relative to the set's
/// scale, up to n times the input's. The paper's chain brackets r instead (2.3: `G_con ⊆ G`,
/// and `G ⊆ k·G_con` with `k` the wrenches, the groups, or √n for χ_2; inclusions, so in any
/// ball), measured on the hull in the same ball, whose tolerance is the input's scale; and
/// `r <= eps / min h_B`, the support that ended the expansion (or the upper bound of an
/// expansion stopped undecided). The bracket is not exact: `value` is its upper end, as for
/// any result short of exact. Should the hull not prove a radius either, `q` stands: a radius
/// of 0, or its own open bracket, whose upper end is then the value.
fn bracketed_by_the_chain(
    q: Quality,
    ws: &WrenchSystem,
    chain: f64,
    eps: f64,
    ball: BallNorm<'_>,
) -> Result<Quality> {
    let points = ws.hull_points().0;
    let hull = PointHull::with_scale(&points, ws.dim(), ws.scale());
    let opts = ExpandOptions {
        ball,
        probe_outside: true,
        refine: true,
        ties_below: refine::REFINED_BELOW,
        ..ExpandOptions::default()
    };
    let mut con = expand::residual_radius(&hull, &opts)?;
    refine_radius(&mut con, &points, ws.dim(), hull.scale(), &[], ball);
    if !con.closed() {
        let value = q.bounds.1;
        return Ok(Quality {
            value,
            signed: value,
            ..q.with_closure(true)
        });
    }
    // A support of at most eps bounds `r·h_B(u)`, whose u the result does not keep.
    let known = match q.bounds.1 > 0.0 {
        true => q.bounds.1,
        false => eps / ball.inradius(ws.dim()),
    };
    let upper = known.min(chain * con.upper).max(con.lower);
    Ok(Quality {
        value: upper,
        signed: upper,
        closed: true,
        bounds: (con.lower, upper),
        resolved: false,
        ..q
    })
}

/// An exact χ_con expansion of `points` (the hull's, largest norm `scale`) in `ball` about
/// `centre` (an offset's ball centre, or the origin when empty) with its radius measured again
/// where it is small ([`refine::small_radius`]).
fn refine_radius(
    e: &mut expand::Expansion,
    points: &[f64],
    d: usize,
    scale: f64,
    centre: &[f64],
    ball: BallNorm<'_>,
) {
    refined_by(e, |value, normals| {
        refine::small_radius(points, d, scale, centre, ball, value, normals)
    });
}

/// An exact χ_max or χ_hyb expansion of the Minkowski sum `sum` (its summands' summed sizes
/// `scale`, built by `sum` only when needed) in `ball` about `centre` (an offset's ball
/// centre, or the origin when empty) with its radius measured again where it is small
/// ([`refine::small_sum_radius`]).
fn refine_sum_radius(
    e: &mut expand::Expansion,
    sum: impl FnOnce() -> refine::Summands,
    centre: &[f64],
    scale: f64,
    ball: BallNorm<'_>,
) {
    refined_by(e, |value, normals| {
        refine::small_sum_radius(sum, centre, scale, ball, value, normals)
    });
}

/// An exact, closed expansion with the radius `measure` gives for its value and its normals
/// (the best support's direction, then [`expand::Expansion::ties`]), where it gives one.
fn refined_by(
    e: &mut expand::Expansion,
    measure: impl FnOnce(f64, &mut dyn Iterator<Item = &[f64]>) -> Option<(f64, Vec<f64>)>,
) {
    if !(e.exact && e.closed()) {
        return;
    }
    let mut normals = std::iter::once(&e.direction[..]).chain(e.ties.iter().map(|t| &t[..]));
    if let Some((r, n)) = measure(e.upper, &mut normals) {
        (e.lower, e.upper, e.signed, e.direction) = (e.lower.min(r), r, r, n);
    }
}

/// The quality an expansion reports.
fn expansion_quality(
    e: expand::Expansion,
    metric: Metric,
    scale: f64,
    direction: Vec<f64>,
    support: Vec<usize>,
) -> Quality {
    let polytope = !matches!(metric, Metric::L2);
    // χ_con's radius within tol::RADIUS of the scale is 0, as the reference enumeration has it
    // (the expansion tells such a radius from 0 only when its run ends above its tolerance,
    // which depends on where it starts).
    let negligible = metric == Metric::L1 && e.value() <= tol::RADIUS * scale;
    if e.closed() && !negligible {
        let value = e.value();
        let bounds = if polytope && e.exact {
            (value, value)
        } else {
            (e.lower.min(value), value)
        };
        Quality {
            value,
            signed: value,
            closed: true,
            direction,
            support,
            bounds,
            resolved: !polytope && value - e.lower <= tol::SMOOTH_FLOOR * scale,
        }
    } else {
        let zero = radius_tolerance(metric) * scale;
        let signed = if e.signed.abs() <= zero {
            0.0
        } else {
            e.signed.min(0.0)
        };
        let mut q = Quality::exact(0.0, signed, direction, support);
        // No inner polytope around the origin: a radius unproven, unless the smallest support
        // is itself below the radius tolerance (a radius of 0, whatever closure decides).
        if e.undecided() && e.upper > zero {
            q.bounds = (0.0, e.upper);
        }
        q
    }
}

/// The radius below which the metric's value is 0, relative to its set's scale: the
/// expansion's own tolerance for the summed sets of χ_max and χ_hyb ([`tol::SUMMED_SIDE`]).
fn radius_tolerance(metric: Metric) -> f64 {
    match metric {
        Metric::Linf | Metric::Hybrid => tol::SUMMED_SIDE,
        _ => tol::RADIUS,
    }
}

/// `q` with the closure test's verdict on `ws`: for a task, `closed` alone (the value and
/// `signed` measure the task set, closure or not), and not at all for a request of the value
/// alone; otherwise by [`Quality::with_closure`].
fn with_closure_of(q: Quality, ws: &WrenchSystem, req: &Request<'_>) -> Result<Quality> {
    Ok(match (req.task.is_some(), req.value_only) {
        (true, true) => q,
        (true, false) => Quality {
            closed: closure(ws)?.closed,
            ..q
        },
        (false, _) => q.with_closure(closure(ws)?.closed),
    })
}

/// Whether the metric's set holds the origin (all forces zero): `linf`, `hybrid` and `l2`.
fn holds_origin(metric: Metric) -> bool {
    matches!(metric, Metric::Linf | Metric::Hybrid | Metric::L2)
}

/// An unshifted quality with the closure test's verdict when it lies within
/// [`tol::CLOSURE_BAND`] of the set's `scale` of the boundary of closure, where that test has
/// the last word. (An expansion stopped with closure unproven is there too: its lower bound
/// and its `signed` are 0.)
fn decided_near_the_boundary_of_closure(
    q: Quality,
    ws: &WrenchSystem,
    scale: f64,
) -> Result<Quality> {
    let band = tol::CLOSURE_BAND * scale;
    Ok(if q.bounds.0 <= band && q.signed >= -band {
        q.with_closure(closure(ws)?.closed)
    } else {
        q
    })
}

/// The sets of `linf`, `hybrid` and `l2` hold the origin (all forces zero), so for a grasp
/// that is not closure the origin is on their boundary: r = 0, and the support along minus
/// the escape direction y is 0 (every wrench has `w·y >= 0`), which makes -y a weakest
/// direction. The closure test (microseconds) says so where an expansion would have to
/// close its bracket on 0 (0.1–2 ms on 4 × 8 grasps).
fn on_the_boundary(y: &[f64]) -> expand::Expansion {
    expand::Expansion {
        lower: 0.0,
        upper: 0.0,
        signed: 0.0,
        direction: y.iter().map(|v| -v).collect(),
        iterations: 0,
        exact: true,
        stuck: false,
        ties: Vec::new(),
        interior: 0.0,
    }
}

/// A task T of several wrenches (2.4 (4)): `r = min_u (h_G(u) - max_t u·t)`, and the two
/// minima commute, so r is the smallest of the offset radii `min_u (h_G(u) - u·t)` over the
/// task wrenches t — one expansion each, for every support-function metric. The weakest task
/// wrench gives the direction and support; the bounds are the minima of the bounds.
fn by_expansion_of_task(
    ws: &WrenchSystem,
    engine: &Engine<'_>,
    task: Option<&[f64]>,
) -> Result<Quality> {
    let each = rows(task.unwrap_or_default(), ws.dim()).map(|t| {
        let q = by_expansion(ws, engine, Some(t))?;
        let short = q.stopped_short();
        Ok((q, short))
    });
    let (mut q, short) = weakest_of_task(each)?;
    q.resolved = !short;
    Ok(q)
}

/// The result about a task set from each task wrench's (its offset radius and whether it
/// stopped short of its promise): the weakest by `signed` gives the value, the direction and
/// the support, the bounds are the minima of the bounds (whose gap is at most the widest of one
/// wrench's, so they are finished when every wrench's are), and whether any stopped short.
fn weakest_of_task(each: impl Iterator<Item = Result<(Quality, bool)>>) -> Result<(Quality, bool)> {
    let mut weakest: Option<Quality> = None;
    let (mut lower, mut upper, mut short) = (f64::INFINITY, f64::INFINITY, false);
    for result in each {
        let (q, stopped) = result?;
        (lower, upper, short) = (
            lower.min(q.bounds.0),
            upper.min(q.bounds.1),
            short | stopped,
        );
        if weakest.as_ref().is_none_or(|w| q.signed < w.signed) {
            weakest = Some(q);
        }
    }
    let mut q = weakest.ok_or_else(|| invalid("task", "must be a non-empty (t, d) array"))?;
    q.bounds = (lower, upper);
    Ok((q, short))
}

/// `max_i p_i·u` over the hull points, shifted by `shift·u` when given.
fn direction_support(pts: &[f64], d: usize, u: &[f64], shift: Option<&[f64]>) -> f64 {
    let h = rows(pts, d)
        .map(|p| dot(p, u))
        .fold(f64::NEG_INFINITY, f64::max);
    h + shift.map_or(0.0, |w| dot(w, u))
}

/// A support set translated by `shift`: `h(u) + u·shift`.
struct Shifted<'a> {
    inner: &'a dyn SupportSet,
    shift: &'a [f64],
}

impl SupportSet for Shifted<'_> {
    fn dim(&self) -> usize {
        self.inner.dim()
    }
    fn support(&self, u: &[f64], point: &mut [f64]) -> f64 {
        let h = self.inner.support(u, point);
        point.iter_mut().zip(self.shift).for_each(|(p, w)| *p += w);
        h + dot(u, self.shift)
    }
    /// The set's scale, or the shift's where that is larger: a centre inside G is within the
    /// set's scale, so a radius about it is measured to the tolerance of the set's own, as the
    /// enumeration measures it (their sum zeroed radii up to twice that tolerance).
    fn scale(&self) -> f64 {
        self.inner.scale().max(crate::linalg::norm(self.shift))
    }
    fn support_value(&self, u: &[f64]) -> f64 {
        self.inner.support_value(u) + dot(u, self.shift)
    }
    fn support_points(&self) -> Option<usize> {
        self.inner.support_points()
    }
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
pub fn l1_brute(ws: &WrenchSystem, target: &Target<'_>) -> Result<Quality> {
    let (pts, origin) = ws.hull_points();
    residual_radius_brute(&pts, &origin, ws.dim(), target)
}

/// The residual radius of conv(points) by enumeration; `origin[i]` names the wrench behind
/// point i in the reported support.
pub fn residual_radius_brute(
    pts: &[f64],
    origin: &[usize],
    d: usize,
    target: &Target<'_>,
) -> Result<Quality> {
    let task = target.task;
    let scale = tol::scale(pts, d);
    if pts.is_empty() || scale == 0.0 {
        // G = {0} (no wrenches: [`PointHull`]'s convention): `signed` is minus the distance
        // of the farthest task wrench, as the expansion has it.
        let mut e = vec![0.0; d];
        e[0] = 1.0;
        let signed = task_outside(&PointHull::new(pts, d), task)?;
        return Ok(Quality::exact(0.0, signed, e, Vec::new()));
    }
    let side = tol::SIDE * scale;
    let first = &pts[..d];
    let diffs = differences(pts, d);
    let facet = min_offset_facet_for(pts, d, target)?; // None for a flat G
    let hull = PointHull::new(pts, d);
    let Some(facet) = facet else {
        // Flat: the hull lies in a hyperplane u·x = c (c >= 0); -u is the weakest direction.
        let mut u = orthogonal_direction(&diffs, d, scale);
        if dot(&u, first) < 0.0 {
            u.iter_mut().for_each(|x| *x = -*x);
        }
        let direction: Vec<f64> = u.iter().map(|x| -x).collect();
        return Ok(Quality::exact(
            0.0,
            task_outside(&hull, task)?, // a flat G holds no ball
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
    // A ball centred at the origin, or at the task wrench nearest the facet (an offset is a
    // task of one wrench).
    let centre = match task {
        None => Some(&[][..]),
        Some(t) => {
            rows(t, d).max_by(|a, b| dot(a, &facet.normal).total_cmp(&dot(b, &facet.normal)))
        }
    };
    // Where the radius is refined, the planes whose margins are within the rounding of the
    // nearest's are measured again too: any of them may be the nearest.
    let ball = target.measured_in();
    let reach = ball.support(&facet.normal);
    let ties = match refine::measured_again(facet.margin, reach, tol::RADIUS, scale) {
        true => crate::brute::facets_within(pts, d, target, facet.margin + refine::TIE * scale)?,
        false => Vec::new(),
    };
    let refined = centre.and_then(|c| {
        let normals = std::iter::once(&facet.normal[..]).chain(ties.iter().map(|t| &t[..]));
        refine::small_radius(pts, d, scale, c, ball, facet.margin, normals)
    });
    let (r, normal) = refined.unwrap_or((facet.margin, facet.normal));
    if r > tol::RADIUS * scale {
        Ok(Quality::exact(r, r, normal, support))
    } else {
        let signed = if task.is_some() || r < -tol::RADIUS * scale {
            task_outside(&hull, task)?
        } else {
            0.0
        };
        Ok(Quality::exact(0.0, signed, normal, support))
    }
}

/// χ_max by the zonotope enumeration.
pub fn linf_brute(ws: &WrenchSystem, target: &Target<'_>) -> Result<Quality> {
    let task = target.task;
    let d = ws.dim();
    let scale = ws.scale();
    let facet = min_zonotope_support_for(ws.unisense(), ws.bisense(), d, target)?;
    let all = ws.all_rows();
    let zonotope = Zonotope::new(ws.unisense(), ws.bisense(), d);
    // Without a task the zonotope holds the origin: min h = 0 exactly.
    let signed = || match task {
        Some(_) => task_outside(&zonotope, task),
        None => Ok(0.0),
    };
    let Some(facet) = facet else {
        // A flat zonotope holds no ball.
        return Ok(Quality::exact(
            0.0,
            signed()?,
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
    let zonotope_scale = zonotope.scale();
    // A small radius (about the origin or the task set) is measured again, with the facets
    // tied with the nearest within the rounding of their margins ([`refine::small_sum_radius`]).
    let ball = target.measured_in();
    let reach = ball.support(&facet.normal);
    let floor = radius_tolerance(Metric::Linf);
    let small = refine::measured_again(facet.margin, reach, floor, zonotope_scale);
    let refined = match small {
        true => {
            let (uni, bi) = (ws.unisense(), ws.bisense());
            let limit = facet.margin + refine::TIE * zonotope_scale;
            let ties = crate::brute::zonotope_normals_within(uni, bi, d, target, limit)?;
            let normals = std::iter::once(&facet.normal[..]).chain(ties.iter().map(|t| &t[..]));
            refine::small_sum_radius(
                || refine::Summands::zonotope(uni, bi, d),
                task.unwrap_or(&[]),
                zonotope_scale,
                ball,
                facet.margin,
                normals,
            )
        }
        false => None,
    };
    let (r, normal) = refined.unwrap_or((facet.margin, facet.normal));
    if r > radius_tolerance(Metric::Linf) * zonotope_scale {
        Ok(Quality::exact(r, r, normal, support))
    } else {
        Ok(Quality::exact(0.0, signed()?, normal, support))
    }
}

/// `min_{|u|=1} (h_G(u) - h_T(u))` for a task set T (the origin without one) not inside G with
/// a positive radius: minus the largest distance from a task wrench to G, each as the
/// expansion reports an outside origin ([`expand::outside`] of `G - t`; the minima over u and
/// over the task wrenches commute, as in [`by_expansion_of_task`]).
fn task_outside(set: &dyn SupportSet, task: Option<&[f64]>) -> Result<f64> {
    let Some(task) = task else {
        return Ok(expand::outside(set, 0)?.signed);
    };
    rows(task, set.dim()).try_fold(0.0, |least: f64, t| {
        let minus: Vec<f64> = t.iter().map(|x| -x).collect();
        let shifted = Shifted {
            inner: set,
            shift: &minus,
        };
        Ok(least.min(expand::outside(&shifted, 0)?.signed))
    })
}

/// χ̃_2: the smallest singular value of the grip matrix (paper 2.4 (1)), reported as 0 when the
/// grasp is not force closure (the positivity axiom of 2.2).
pub fn sigma_min(ws: &WrenchSystem) -> Result<Quality> {
    let d = ws.dim();
    let all = ws.all_rows();
    let n = ws.len();
    let scale = ws.scale();
    let closed = closure(ws)?.closed;
    let (sigma, direction) = if n >= d && scale > 0.0 {
        // The right singular vector of the `(n, d)` row matrix for its smallest singular
        // value: the unit wrench u minimising |Wᵀu| (the grip matrix's left singular vector).
        let svd = crate::svd::right_svd(&all, n, d);
        (svd.values[d - 1], svd.vector(d - 1).to_vec())
    } else {
        (0.0, orthogonal_direction(&all, d, scale))
    };
    let value = if closed { sigma } else { 0.0 };
    let mut q = Quality::exact(value, value, direction, (0..n).collect());
    q.closed = closed;
    Ok(q)
}

/// The χ_con radius of exact (non-linearised) Coulomb cones, or soft fingers'
/// ([`crate::support_sets::CoulombCones::with_torsion`]), with a bracket `(lower, upper)`
/// closed to the relative `tolerance`; `value` is `upper`, a support value the set attains.
/// `support` is empty: the set has no finite list of wrenches. When the expansion stops short
/// (a rounding failure on the cones' dense, nearly coplanar support points), the bracket comes
/// from inscribed linearisations of up to 1024 edges instead (about 5e-6 of the scale), and a
/// circumscribed one decides an open grasp. The flag says whether the bracket is wider than
/// the tolerance or, where linearisations completed it, than their finest gap (which the test
/// of [`Quality::stopped_short`] does not know).
///
/// With a `task` (rows of length d, paper 2.4 (4); an offset w, a wrench the grasp must also
/// hold such as gravity, is the task `{-w}`) the value is the largest r with `task ⊕ r·B ⊆ G`,
/// the least of the radii of the balls about the task wrenches in G (G is convex), `signed`
/// minus the largest distance from a task wrench to G when G does not hold them all, and
/// `closed` still force closure (the closure tests of inscribed and circumscribed
/// linearisations decide it, the expansion about the origin between them). `ball` is the ball
/// B (paper 2.4 (3)): the Euclidean one, another norm's, or an ellipsoid `A·B` (a flat one, a
/// force or torque section, holds a ball in a grasp that is not closure: without a task its
/// radius is then 0, as [`quality`]'s). A pinch is measured in its slice in the Euclidean
/// ball and in a flat ellipsoid (a section); the other balls break its symmetry.
pub fn exact_cone_quality(
    cones: &crate::support_sets::CoulombCones,
    tolerance: f64,
    task: Option<&[f64]>,
    ball: BallNorm<'_>,
) -> Result<(Quality, bool)> {
    let (mut q, short) = exact_cone_bracket(cones, tolerance, task, ball)?;
    if task.is_some() {
        q.closed = exact_cone_closure(cones, tolerance)?;
    }
    Ok((q, short))
}

/// [`exact_cone_quality`] without the closure test a `task` needs for `closed`, which is then
/// whether G holds the task (a batch reads the value alone).
pub(crate) fn exact_cone_bracket(
    cones: &crate::support_sets::CoulombCones,
    tolerance: f64,
    task: Option<&[f64]>,
    ball: BallNorm<'_>,
) -> Result<(Quality, bool)> {
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(invalid("tolerance", "must be finite and > 0"));
    }
    if let Some(t) = task {
        check_task_rows(t, cones.dim())?;
    }
    let spectrum = match ball {
        BallNorm::Shape(a) => Some(shape_spectrum(a, cones.dim(), Metric::L1)?),
        _ => None,
    };
    if let Some(balanced) = exact_cone_balanced(cones, tolerance, task, ball)? {
        return Ok(balanced);
    }
    let (BallNorm::Shape(a), Some((lo, hi))) = (ball, spectrum) else {
        return exact_cone_bracket_in(cones, tolerance, task, ball, false);
    };
    let (unit, scaled) = unit_shape(a, hi);
    let flat = lo <= 1e-12 * hi;
    let (q, short) = exact_cone_bracket_in(cones, tolerance, task, BallNorm::Shape(&scaled), flat)?;
    Ok((q.in_a_shape_larger_by(unit)?, short))
}

/// Torques more than this factor larger or smaller than the forces are balanced first
/// ([`exact_cone_balanced`]).
const UNBALANCED: f64 = 8.0;

/// [`exact_cone_bracket`] of cones whose torques are far larger or smaller than their forces
/// (a torque scale far from the contacts' distances): their bracket closes to a few 1e-10 of
/// the larger, which is 1e-4 of the radius at a factor of 1e6. Scaled by a power of two D to
/// the forces' size (exactly: the torque scale over it), the set DG holds `r·D·B` exactly when
/// G holds `r·B`, so the radius is measured in the ellipsoid D·B (or D·A·B, for an ellipsoid A
/// whose force and torque blocks D keeps apart), the task by D too. `None`: balanced already,
/// a ball D would not keep an ellipsoid (the box, the cross, p-norm balls, an ellipsoid that
/// mixes the blocks), a pinch in the Euclidean ball (its slice closes without balancing),
/// or a result outside G, whose `signed` (a Euclidean distance in G's coordinates) is
/// measured on G itself.
fn exact_cone_balanced(
    cones: &crate::support_sets::CoulombCones,
    tolerance: f64,
    task: Option<&[f64]>,
    ball: BallNorm<'_>,
) -> Result<Option<(Quality, bool)>> {
    let Some(factor) = balancing_factor(cones) else {
        return Ok(None);
    };
    if !(factor.is_finite() && factor > 0.0) {
        // Arms below 2^-1023 against unit forces (subnormal contact points): the ball scaled
        // by 2^1030 was inf, and the error blamed `ball`.
        return Err(invalid(
            "points",
            format!(
                "the torque arms ({:.3e}) are too small against the unit forces to measure: \
                 rescale the contact points (or torque_scale)",
                cones.torque_reach()
            ),
        ));
    }
    if task.is_none() && ball == BallNorm::Euclidean && cones.axial_symmetry().is_some() {
        return Ok(None);
    }
    let d = cones.dim();
    let forces = if d == 6 { 3 } else { 2 };
    // D's entry for coordinate i, and `v` (rows of d) with each row multiplied by D.
    let entry = |i: usize| if i >= forces { factor } else { 1.0 };
    let by_d = |v: &[f64]| -> Vec<f64> {
        v.iter()
            .enumerate()
            .map(|(k, x)| x * entry(k % d))
            .collect()
    };
    let shape: Vec<f64> = match ball {
        BallNorm::Euclidean => (0..d * d)
            .map(|k| if k % (d + 1) == 0 { entry(k / d) } else { 0.0 })
            .collect(),
        // A's rows scaled by D: D·A, symmetric when A keeps the blocks apart.
        BallNorm::Shape(a)
            if (0..d * d).all(|k| (k / d < forces) == (k % d < forces) || a[k] == 0.0) =>
        {
            (0..d * d).map(|k| a[k] * entry(k / d)).collect()
        }
        _ => return Ok(None),
    };
    let task = task.map(by_d);
    let balanced = cones.with_torques_scaled(factor);
    let ball = BallNorm::Shape(&shape);
    let (mut q, short) = exact_cone_bracket(&balanced, tolerance, task.as_deref(), ball)?;
    if q.signed < 0.0 {
        return Ok(None);
    }
    // A facet u·y <= c of DG is (D u)·x <= c in G's coordinates.
    let back = by_d(&q.direction);
    let length = crate::linalg::norm(&back);
    if length > 0.0 {
        q.direction = back.iter().map(|x| x / length).collect();
    }
    Ok(Some((q, short)))
}

/// The power of two that brings the cones' torques to their forces' size, when they are more
/// than [`UNBALANCED`] times larger or smaller.
fn balancing_factor(cones: &crate::support_sets::CoulombCones) -> Option<f64> {
    let reach = cones.torque_reach();
    let balanced = reach == 0.0 || (1.0 / UNBALANCED..=UNBALANCED).contains(&reach);
    (!balanced).then(|| 2f64.powi(-(reach.log2().round() as i32)))
}

/// [`exact_cone_bracket`] of a checked request in a ball whose scale suits the tolerances;
/// `flat`: the ball is flat, so that without a task the closure test decides.
fn exact_cone_bracket_in(
    cones: &crate::support_sets::CoulombCones,
    tolerance: f64,
    task: Option<&[f64]>,
    ball: BallNorm<'_>,
    flat: bool,
) -> Result<(Quality, bool)> {
    let opts = ExpandOptions {
        tolerance,
        ball,
        ..ExpandOptions::default()
    };
    let Some(task) = task else {
        // A pinch's slice in the Euclidean ball or a section (in an invertible ellipsoid the
        // ratio varies along the orbits, and R⁶ closes in on their minima).
        let e = match ball == BallNorm::Euclidean || flat {
            true => exact_cone_expansion(cones, &opts)?,
            false => expansion_in_full(cones, None, &opts)?,
        };
        let mut q = exact_cone_result(e);
        if flat {
            q = q.with_closure(exact_cone_closure(cones, tolerance)?);
        }
        let short = exact_cone_stopped_short(cones, tolerance, &q);
        return Ok((q, short));
    };
    // A task breaks a pinch's symmetry: each wrench's expansion in full, of G shifted to put the
    // wrench at the origin, which it needs to probe (the origin can be outside that set).
    let opts = ExpandOptions {
        probe_outside: true,
        ..opts
    };
    let each = rows(task, cones.dim()).map(|t| {
        let shift: Vec<f64> = t.iter().map(|x| -x).collect();
        let q = exact_cone_result(expansion_in_full(cones, Some(&shift), &opts)?);
        let short = exact_cone_stopped_short(cones, tolerance, &q);
        Ok((q, short))
    });
    weakest_of_task(each)
}

/// Checks an exact-cone target for wrenches of dimension `d` (6, or 3 for planar contacts):
/// the task rows and the ellipsoid, once for a batch.
pub(crate) fn check_cone_target(task: Option<&[f64]>, ball: BallNorm<'_>, d: usize) -> Result<()> {
    if let Some(t) = task {
        check_task_rows(t, d)?;
    }
    if let BallNorm::Shape(a) = ball {
        shape_spectrum(a, d, Metric::L1)?;
    }
    Ok(())
}

/// Checks task wrenches: a non-empty, finite `(t, d)` array, row-major.
fn check_task_rows(task: &[f64], d: usize) -> Result<()> {
    if task.is_empty() || !task.len().is_multiple_of(d) {
        return Err(invalid(
            "task",
            format!("must be a non-empty (t, {d}) array"),
        ));
    }
    if task.iter().any(|x| !x.is_finite()) {
        return Err(invalid("task", "contains NaN or inf"));
    }
    tol::finite_scale(task, d, "task").map(|_| ())
}

/// The exact cones' expansion about the origin: a pinch's in its slice when that is within the
/// tolerance, else in full (a near pinch's bracket narrowing it).
fn exact_cone_expansion(
    cones: &crate::support_sets::CoulombCones,
    opts: &ExpandOptions,
) -> Result<expand::Expansion> {
    // A pinch's bracket is its slice's widened for the contacts' deviation from one: it is the
    // answer when that is within the tolerance, else it tightens the bracket in R⁶.
    Ok(match crate::pinch::expansion(cones, opts)? {
        Some((p, allowance)) if allowance <= opts.tolerance * p.upper.max(-p.signed) => p,
        pinch => {
            let e = expansion_in_full(cones, None, opts)?;
            match pinch.filter(|(p, _)| p.closed() && e.closed()) {
                Some((p, _)) => expand::narrowed(e, p, opts.side * cones.scale(), opts.ball),
                None => e,
            }
        }
    })
}

/// Force closure of exact cones: an inscribed linearisation that is closure proves it, a
/// circumscribed one that is not disproves it (closure tests of a few hundred wrenches); a grasp
/// between the two, within their gap of the boundary of closure, is decided by the expansion.
fn exact_cone_closure(cones: &crate::support_sets::CoulombCones, tolerance: f64) -> Result<bool> {
    // Closure is invariant under the balancing, whose units its tests' band suits better.
    let balanced = balancing_factor(cones).map(|f| cones.with_torques_scaled(f));
    let cones = balanced.as_ref().unwrap_or(cones);
    let (edges, _, _) = linearisation_steps(cones.slice);
    let closed = |outer: bool| -> Result<bool> {
        let points = cones.linearisation(edges, outer);
        Ok(closure(&WrenchSystem::unisense_only(cones.dim(), points)?)?.closed)
    };
    if closed(false)? {
        return Ok(true);
    }
    if !closed(true)? {
        return Ok(false);
    }
    Ok(
        exact_cone_bracket(cones, tolerance, None, BallNorm::Euclidean)?
            .0
            .closed,
    )
}

/// The exact cones' expansion in R^d, shifted by `shift` when given, completed by
/// linearisations where it stopped short.
fn expansion_in_full(
    cones: &crate::support_sets::CoulombCones,
    shift: Option<&[f64]>,
    opts: &ExpandOptions,
) -> Result<expand::Expansion> {
    let shifted;
    let set: &dyn SupportSet = match shift {
        Some(w) => {
            shifted = Shifted {
                inner: cones,
                shift: w,
            };
            &shifted
        }
        None => cones,
    };
    let mut e = expand::residual_radius(set, opts)?;
    // Wider than the first linearisation's gap, or stopped by a rounding failure short of what
    // the finest can reach (a nearly axisymmetric pinch of soft fingers stopped at 1e-2).
    let gap = e.upper - e.lower;
    let wide = gap > LINEARISATION_GAP * cones.scale() || (e.stuck && gap > finest_gap(cones));
    if (e.undecided() || wide) && e.iterations < opts.max_iterations {
        e = bracket_by_linearisations(cones, set, shift, e, opts)?;
    }
    Ok(e)
}

/// The quality of an exact-cone expansion `e` (its direction in G's space).
fn exact_cone_result(e: expand::Expansion) -> Quality {
    if e.closed() {
        let value = e.value();
        Quality {
            value,
            signed: value,
            closed: true,
            support: Vec::new(),
            bounds: (e.lower.min(value), value),
            resolved: false,
            direction: e.direction,
        }
    } else {
        Quality::exact(0.0, e.signed.min(0.0), e.direction, Vec::new())
    }
}

/// Whether the bracket of an [`exact_cone_quality`] is wider than it promises: the relative
/// `tolerance`, or, where linearisations had to complete it, about their finest gap
/// (`1 − cos(π / edges)` of the scale, with a factor 2 of slack). It is wider when the
/// expansion, or a linearisation's, reached its limits: as on contacts in one plane with wide
/// cones, whose linearisations' facets hold whole cone polygons and are triangulated into
/// millions of simplices.
fn exact_cone_stopped_short(
    cones: &crate::support_sets::CoulombCones,
    tolerance: f64,
    q: &Quality,
) -> bool {
    let (lower, upper) = q.bounds;
    upper - lower > (tolerance * upper).max(finest_gap(cones))
}

/// About the gap of the finest linearisation ([`linearisation_steps`]), `1 − cos(π / edges)` of
/// the scale, with a factor 2 of slack: what completing a stopped expansion can reach.
fn finest_gap(cones: &crate::support_sets::CoulombCones) -> f64 {
    let (_, finest, _) = linearisation_steps(cones.slice);
    2.0 * (1.0 - (std::f64::consts::PI / finest as f64).cos()) * cones.scale()
}

/// Edges per cone of the linearisations that complete a stopped expansion: the first, the last,
/// and the factor between. The cap's linearisation has as many rings of as many forces, so its
/// steps are fewer and coarser (64 × 65 forces per contact at the last).
fn linearisation_steps(slice: ConeSlice) -> (usize, usize, usize) {
    match slice {
        ConeSlice::Disc => (64, 1024, 4),
        ConeSlice::Cap => (16, 64, 2),
    }
}

/// The gap of the first inscribed linearisation relative to the scale, about `1 − cos(π / 64)`:
/// a stopped bracket wider than this is worth completing.
const LINEARISATION_GAP: f64 = 2e-3;

/// Completes a stopped expansion `e` of the exact cones from polytopes that sandwich them,
/// `inner ⊆ G ⊆ outer` ([`crate::support_sets::CoulombCones::linearisation`]), which the
/// polytope engine scores robustly: `r_inner` raises the lower bound, the exact support along
/// the inner polytope's weakest direction lowers the upper one, and an open outer polytope
/// proves the grasp open. The linearisations are refined ([`linearisation_steps`]) until the
/// bracket meets the relative `tolerance` or the finest is reached: that one's gap is about
/// 5e-6 of the scale for the disc, 1e-3 for the cap. Closure still undecided then
/// (`r_inner <= 0 < r_outer`) is an error, not a guess.
fn bracket_by_linearisations(
    cones: &crate::support_sets::CoulombCones,
    set: &dyn SupportSet,
    shift: Option<&[f64]>,
    mut e: expand::Expansion,
    run: &ExpandOptions,
) -> Result<expand::Expansion> {
    let d = cones.dim();
    let (tolerance, ball) = (run.tolerance, run.ball);
    let opts = ExpandOptions {
        probe_outside: true,
        ball,
        ..ExpandOptions::default()
    };
    // conv(P) + w = conv(P + w): a linearisation of the shifted set is the shifted points'.
    let radius = |mut points: Vec<f64>| {
        if let Some(w) = shift {
            points
                .chunks_exact_mut(d)
                .for_each(|p| p.iter_mut().zip(w).for_each(|(x, s)| *x += s));
        }
        expand::residual_radius(&PointHull::new(&points, d), &opts)
    };
    let (mut edges, finest, factor) = linearisation_steps(cones.slice);
    loop {
        let inner = radius(cones.linearisation(edges, false))?;
        if inner.closed() {
            let h = ball.ratio(set.support_value(&inner.direction), &inner.direction);
            if h < e.upper {
                e.upper = h;
                e.signed = h;
                e.direction = inner.direction;
            }
            e.lower = e.lower.max(inner.lower).min(e.upper);
            e.exact = false;
        } else if e.lower <= 0.0 && !radius(cones.linearisation(edges, true))?.closed() {
            return expand::outside(set, e.iterations);
        }
        let met = e.lower > 0.0 && e.upper - e.lower <= tolerance * e.upper;
        if met || edges >= finest {
            break;
        }
        edges *= factor;
    }
    if e.lower <= 0.0 {
        return Err(crate::error::Error::Numerical(format!(
            "exact cones: the expansion stopped, and {edges}-edge linearisations leave closure \
             (or whether an offset is held) undecided (the radius is below their gap, ~{:.0e} of \
             the scale)",
            cones.scale() * (std::f64::consts::PI / edges as f64).powi(2)
        )));
    }
    Ok(e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support_sets::CoulombCones;

    fn cones(points: &[f64], mu: f64) -> CoulombCones {
        cones_of(points, mu, ConeSlice::Disc)
    }

    /// Nine Gaussian points in R⁴, 1e-9 thin across a direction off the axes (so that the
    /// facets' offsets cancel in every coordinate): the radius, 3.9e-10 of the scale, is
    /// 1.006968490361183e-9 in rational arithmetic (the tests' oracle). As measured, offsets
    /// carry a few eps of the scale, 1e-7 of this radius; measured again both methods give it
    /// to 4 eps.
    #[test]
    fn a_thin_sets_radius_is_measured_to_its_last_digits() {
        let pts = [
            0.7717341794876778,
            0.8414049084940053,
            1.1367451880876935,
            2.0462986255700626,
            -0.15814803617580983,
            -0.0313554447168114,
            0.77820346319695,
            -0.7874409945266331,
            -0.06043838575738483,
            -0.22750410813787586,
            -0.9498980135265709,
            0.21548644446725504,
            0.46214310182790375,
            1.343596881202013,
            -0.022012935481307266,
            0.07254075339248368,
            0.15152383355301438,
            0.46017195084706913,
            -1.0543847103358968,
            0.1560318398066874,
            -0.6368411461549681,
            -1.0838410321577279,
            0.46733589879982196,
            -1.3206109686980367,
            0.08147273047349797,
            0.4944108185584779,
            0.15347440443649019,
            -0.39838966759002353,
            0.11278739883871264,
            -0.1904044198042739,
            -1.7907045260005032,
            1.0720730434210723,
            0.38359311628022347,
            0.8512838758166321,
            1.7747913049666288,
            0.17972081553078728,
        ];
        let exact = 1.006968490361183e-9;
        let measured = expand::residual_radius(&PointHull::new(&pts, 4), &ExpandOptions::default())
            .unwrap()
            .value();
        assert!((measured - exact).abs() > 1e-9 * exact, "{measured}");
        assert_radius_by_both_methods(&pts, &[], 4, Metric::L1, exact);
    }

    /// `metric` of the unisense points `pts` and the bisense `bi`, by the expansion and by the
    /// enumeration: exact to 4 eps of the radius `exact`, with equal bounds.
    fn assert_radius_by_both_methods(
        pts: &[f64],
        bi: &[f64],
        dim: usize,
        metric: Metric,
        exact: f64,
    ) {
        let ws = WrenchSystem::new(dim, bi.to_vec(), pts.to_vec()).unwrap();
        let brute = Request::new(metric).method(Method::Brute);
        assert_radius(&ws, &[Request::new(metric), brute], exact);
    }

    /// Every request's radius is `exact` to 4 eps, its bracket closed.
    fn assert_radius(ws: &WrenchSystem, requests: &[Request<'_>], exact: f64) {
        for request in requests {
            let q = quality(ws, request).unwrap();
            assert!(
                (q.value - exact).abs() <= 4.0 * f64::EPSILON * exact,
                "{:?}: {} vs {exact}",
                request.method,
                q.value
            );
            assert_eq!(q.bounds, (q.value, q.value));
        }
    }

    /// A friction grasp near the boundary of closure (3 contacts, 4-edge cones, μ bisected
    /// until the radius is 8e-10 of the scale): seven of its twelve wrenches lie within half an
    /// eps of the scale of one hyperplane, and the hull of the rounded wrenches has two facets
    /// there, 2.3e-8 apart in distance. A plane through six of the seven, chosen as spanning
    /// them best, was the farther one; every subset's plane in twice the working precision
    /// finds the nearer, 9.984588446844182e-10 in rational arithmetic (the tests' oracle).
    #[test]
    fn a_friction_facet_coplanar_to_rounding_is_resolved() {
        let pts = [
            -0.9911797857465278,
            0.10643806403120738,
            0.0789529660795325,
            0.006250941341132967,
            0.09140770342747713,
            -0.04475388913928516,
            -0.8739285424639145,
            -0.2478117710108524,
            0.41813661501399596,
            -0.11261230783363328,
            -0.3015607052821044,
            -0.4140881144455365,
            -0.6833880794445019,
            0.10643806403120734,
            0.7222545752007692,
            -0.09854281786390488,
            -0.6692396907499487,
            0.005385344927893235,
            -0.8006393227271151,
            0.4606878990732671,
            0.3830709262663058,
            0.020320431310861364,
            -0.2762712820403674,
            0.37471957023414454,
            0.17664089002608077,
            0.033410171434497336,
            -0.9837081662848549,
            0.04222098676354686,
            0.5974096056897087,
            0.027871589320995385,
            -0.17607750862731336,
            -0.3229331722599692,
            -0.9298983155214938,
            0.47636938797696216,
            0.1423813659646059,
            -0.1396470980056935,
            -0.5240512714906551,
            0.033410171434497295,
            -0.8510311541264194,
            0.030978732893876607,
            -0.31648352348401215,
            -0.03150085987806,
            -0.17133287283726098,
            0.38975351512896383,
            -0.9048410048897805,
            -0.4031696683195387,
            0.13854471624109063,
            0.1360178274486289,
            0.8195237878482748,
            -0.5041175189506681,
            -0.272481720924246,
            0.2802064738350546,
            0.5590345278411355,
            -0.19151093214295542,
            0.4361373596305516,
            -0.8043259749549985,
            -0.40353925403507185,
            0.462384463852779,
            0.18952799900596207,
            0.12197288398843356,
            0.3351973053053153,
            -0.5041175189506681,
            -0.795932342352714,
            0.023395152814570053,
            -0.05723853774121651,
            0.04610560453749485,
            0.7185837335230385,
            -0.20390906294633787,
            -0.6648748092418884,
            -0.15878283720315436,
            0.31226799109395686,
            -0.2673782115938941,
        ];
        assert_radius_by_both_methods(&pts, &[], 6, Metric::L1, 9.984588446844182e-10);
    }

    /// Planar friction grasps near the boundary of closure (5 and 6 contacts, 2-edge cones):
    /// their sets are slabs whose two sides are within 1e-7 of the radius of each other, below
    /// the rounding of the measured offsets. The expansion ended on one side's facet with the
    /// other's as its best support; the enumeration's nearest plane by its measured margin was
    /// 1.5e-8 below the radius, a plane within rounding of every point (not beneath all). Each
    /// tied facet measured exactly, the nearest is rational arithmetic's radius.
    #[test]
    fn a_slabs_tied_sides_are_both_measured() {
        let sets: [(&[f64], f64); 2] = [
            (
                &[
                    0.12690692805490755,
                    -0.9919146291953087,
                    0.15299406650970246,
                    0.12690692620732258,
                    -0.9919146294316912,
                    0.15299406867692747,
                    -0.8066647795746965,
                    -0.5910092498376879,
                    0.21713150801967274,
                    -0.806664780675537,
                    -0.5910092483351576,
                    0.21713150978029827,
                    0.9902194300095039,
                    0.1395187458073409,
                    -0.16545367655015647,
                    0.9902194302693778,
                    0.13951874396291344,
                    -0.1654536744064365,
                    0.46271406113300356,
                    0.8865075846431338,
                    -0.2189976463244262,
                    0.4627140627842526,
                    0.8865075837812617,
                    -0.21899764454886905,
                    0.8154874132593707,
                    0.5787748083802027,
                    -0.2162806728141718,
                    0.8154874143374228,
                    0.578774806861239,
                    -0.21628067084341834,
                ],
                9.088145805925938e-10,
            ),
            (
                &[
                    -0.7750692581588997,
                    -0.6318762893613059,
                    -0.3698412785683594,
                    -0.7750692958216602,
                    -0.6318762431635769,
                    -0.3698412105579231,
                    -0.16995342026465687,
                    -0.985452096725328,
                    -0.37158166717883134,
                    -0.16995347900217872,
                    -0.9854520865953129,
                    -0.3715816157027175,
                    0.34735874613722395,
                    0.9377323186720055,
                    0.3902587452290939,
                    0.34735880203042513,
                    0.9377322979678091,
                    0.3902588087734676,
                    -0.2938183454587494,
                    -0.9558612764789057,
                    -0.38590054888624215,
                    -0.2938184024325208,
                    -0.955861258965966,
                    -0.3859004945293807,
                    0.7687966714789382,
                    0.6394932977935778,
                    0.3712147448959304,
                    0.7687967095957077,
                    0.6394932519697242,
                    0.37121479631270826,
                    0.353162171651236,
                    0.935562120072517,
                    0.39066078882231325,
                    0.3531622274150832,
                    0.9355620990224096,
                    0.39066085222248714,
                ],
                2.771055472561586e-08,
            ),
        ];
        for (pts, exact) in sets {
            assert_radius_by_both_methods(pts, &[], 3, Metric::L1, exact);
        }
    }

    /// Nine Gaussian points in R⁶ thin across a direction off the axes: χ_max's radius,
    /// 2.2e-11 of the summed norms, is 3.0947209283717824e-11 in rational arithmetic (the tests'
    /// oracle). Support values measured in floating point carry a few eps of those norms, and
    /// the two methods were 3.1e-7 and 2.5e-7 off; the facet normals near the measured one,
    /// solved in double-double, give it to 4 eps.
    #[test]
    fn a_thin_zonotopes_radius_is_measured_to_its_last_digits() {
        let pts = [
            0.004100476245386912,
            0.034018127371048555,
            -0.05565151395349692,
            0.09138055837074516,
            -0.009638723583045865,
            0.07955347373455084,
            0.06071660990747898,
            -0.02264264347805333,
            -0.041478744978469526,
            0.06454206905151638,
            -0.04176446268868018,
            -0.05444128902926165,
            -0.05696450095765371,
            -0.02750799754930043,
            0.033402946971661865,
            0.051733807025275386,
            -0.09826195530049757,
            0.07599800172943619,
            -0.058435351431676864,
            0.061236874548115515,
            0.035316012684614054,
            0.0780053934693124,
            0.11937283928010094,
            0.1066868688766716,
            0.011460366101590572,
            0.00012052609494963793,
            -0.08462480574818679,
            -0.07837972487061236,
            0.05869708259432118,
            -0.03640624162002,
            0.04726590975096747,
            0.08606532709582819,
            0.0457651308278408,
            -0.041376649617271506,
            -0.12257856976999569,
            0.08394056867515663,
            0.05277619816547431,
            -0.06416697197729244,
            0.03951729631078651,
            -0.0033761599363329718,
            0.013011252723733229,
            -0.1580449007500796,
            -0.028965445144047797,
            0.013471747673734748,
            -0.07255668272246507,
            0.062310807233103886,
            -0.0006337394697798184,
            0.08440656170807434,
            -0.024529045584911206,
            -0.012719068022515512,
            0.13356645949890678,
            0.02716566990342908,
            0.03681975117862347,
            -0.029241276734061995,
        ];
        assert_radius_by_both_methods(&pts, &[], 6, Metric::Linf, 3.0947209283717824e-11);
        // A planar friction grasp (4 contacts, 2-edge cones) near the boundary of closure: the
        // expansion's facet normal is 1e-9 from the zonotope's, so one of the facet's two
        // generators is 1.4e-9 of its norm from orthogonal to it.
        let planar = [
            -0.6569180959596902,
            0.7539619454592489,
            -1.4451988001283373,
            0.7103234024283923,
            0.7038754605486345,
            0.35300324743248435,
            0.2530281319689871,
            0.9674589213151559,
            -1.3465057702886345,
            0.9816828929746992,
            -0.19052217099546503,
            1.110269510405337,
            -0.9195870492111051,
            0.3928863180656873,
            -1.2462007772363892,
            0.33316019572885275,
            0.9428702370856302,
            0.06330681274005306,
            0.4509979575644764,
            0.8925249813157449,
            -1.2328203991848454,
            0.91958704419198,
            -0.3928863298134174,
            1.2462007847220415,
        ];
        assert_radius_by_both_methods(&planar, &[], 3, Metric::Linf, 4.502427341513998e-9);
    }

    /// χ_hyb's radius by the expansion against rational arithmetic (the tests' oracle: every
    /// normal to d − 1 edges of the summands, `exact_hybrid_radius`), to 4 eps.
    fn assert_hybrid_radius(pts: &[f64], groups: &[usize], dim: usize, exact: f64) {
        let ws = WrenchSystem::new(dim, Vec::new(), pts.to_vec()).unwrap();
        assert_radius(&ws, &[Request::new(Metric::Hybrid).groups(groups)], exact);
    }

    /// Three sums of per-contact hulls whose χ_hyb radius is 1e-10 to 1e-8 of their size,
    /// measured again by [`refine::small_sum_radius`] (before: 2.2e-9, 1.1e-9 and 5.2e-8
    /// high):
    /// - a planar friction grasp (4 contacts, 2-edge cones) near the boundary of closure: a
    ///   slab, whose two sides tie to 2e-17. The expansion's final facet is on the farther
    ///   side, its tie on the nearer; both solve the same pair of edges, for opposite normals,
    ///   so both sides of a solved subset are measured;
    /// - a friction grasp (3 contacts, 4-edge cones): two contacts' faces hold the origin and
    ///   all four of their cone's edges, so every pair of them is too many subsets, and only
    ///   the edges from one vertex are tried;
    /// - another (radius 9e-11 of the scale), whose two such faces miss the origin by
    ///   rounding: the edges from the origin do not span the facet, those from each face's
    ///   highest vertex do (5.3e-10 high from the origin alone).
    #[test]
    fn a_thin_sum_of_hulls_radius_is_measured_to_its_last_digits() {
        let planar = [
            0.996764342299471,
            -0.08037938740935485,
            0.151761738973356,
            0.9967643417005978,
            -0.08037939483582793,
            0.15176174643302373,
            0.5700474187740138,
            0.821611794188158,
            0.07515429678155588,
            0.5700474248954986,
            0.8216117899409738,
            0.07515430521451022,
            -0.8544090406836186,
            -0.5196009922989937,
            -0.12219324672375165,
            -0.8544090445549476,
            -0.5196009859331503,
            -0.12219323994380299,
            -0.9840868586344298,
            -0.1776880825013874,
            -0.14638348306563642,
            -0.9840868599583092,
            -0.17768807516936896,
            -0.14638347591354353,
        ];
        assert_hybrid_radius(&planar, &[0, 0, 1, 1, 2, 2, 3, 3], 3, 1.2962953767094813e-8);
        let friction = [
            0.96875018650352,
            -0.23024479181030053,
            -0.09225189425494992,
            0.031064567692920608,
            0.06417041950577534,
            0.1660551362159071,
            0.8437364608658042,
            -0.45157830461055437,
            -0.290147926773059,
            0.04622921826326154,
            -0.21421541257784432,
            0.4678313967259899,
            0.8205962053089713,
            -0.23024479181030055,
            -0.5230766709352921,
            -0.02691388812499297,
            -0.5184657988632811,
            0.18599303096542255,
            0.945609930946687,
            -0.008911279010046652,
            -0.32518063841718303,
            -0.04207853869533392,
            -0.24007996677966156,
            -0.11578322954466039,
            -0.623874609408285,
            0.008047531471220736,
            -0.7814830189920186,
            0.08212415052854882,
            0.0190411789685484,
            -0.06536538428291655,
            -0.7663205310594414,
            -0.21973823000621617,
            -0.6037118136582312,
            0.17454119915841054,
            -0.12510785650988493,
            -0.17601697213370782,
            -0.9058087012464597,
            0.008047531471220708,
            -0.42361047435518123,
            0.04270419609595309,
            -0.268774015788648,
            -0.09642065583087571,
            -0.7633627795953033,
            0.23583329294865762,
            -0.6013816796889684,
            -0.04971285253390863,
            -0.12462498031021468,
            0.014230932019915585,
            -0.6540443440661492,
            -0.37574065122668443,
            0.6565401427261152,
            -0.15948775857660263,
            0.5353037797692007,
            0.14747510177783885,
            -0.4132703394424061,
            -0.585890798731267,
            0.6970936798588812,
            -0.3414561431932299,
            0.30949193581256385,
            0.05768920653546751,
            -0.2621504763035455,
            -0.37574065122668443,
            0.8888734953802883,
            -0.09350513363517365,
            0.15082072875526736,
            0.03617732296983615,
            -0.5029244809272886,
            -0.1655905037221018,
            0.8483199582475223,
            0.08846325098145366,
            0.37663257271190426,
            0.1259632182122075,
        ];
        let contacts: Vec<usize> = (0..12).map(|i| i / 4).collect();
        assert_hybrid_radius(&friction, &contacts, 6, 8.654402462944051e-8);
        let origin_off_the_facet = [
            0.4504733526009536,
            0.8709518042872839,
            0.19625675327280268,
            0.10630963470308957,
            -0.2739422117800181,
            0.9716904151404808,
            -0.4107283249654533,
            0.7040191704700098,
            -0.5793610710789882,
            0.677248467391497,
            0.530566589404356,
            0.16460188009667875,
            -0.9798737095168202,
            0.036480134218014715,
            0.1962567532728026,
            -0.14620906995432542,
            0.15889379726812286,
            -0.7595299947956364,
            -0.11867203195041343,
            0.20341276803528868,
            0.9718745776245935,
            -0.717147902642733,
            -0.6456150039162512,
            0.04755854024816543,
            -0.07213527270900945,
            -0.12665928658247838,
            -0.9893199318489516,
            0.8193055650362407,
            0.30350101471910323,
            -0.0985950542661975,
            -0.8932406353177781,
            0.3383638830465926,
            -0.2960254213183794,
            -0.0183660237713017,
            -0.5196592219915497,
            -0.5385639948159229,
            -0.07213527270900955,
            0.9637147406576817,
            0.2570027258032377,
            -0.86474002520682,
            -0.142487403264288,
            0.29158816549095135,
            0.7489700898997592,
            0.49869157102861084,
            -0.43629178472733443,
            -0.027068436399277696,
            0.680672833446365,
            0.7315571060406769,
            0.9753628028773418,
            -0.03762724657683686,
            0.21737431559018533,
            -0.17684606916905604,
            -0.2691215956581326,
            0.7469271271666341,
            0.4707770891064458,
            0.6931068217000393,
            -0.5458679932779826,
            0.6477846778688217,
            -0.3178021152028214,
            0.15514991181015114,
            -0.3944944199149642,
            0.8928172038987905,
            0.21737431559018525,
            0.13975491051247835,
            0.19699772886271424,
            -0.5554953848935074,
            0.1100912938559318,
            0.16208313562191434,
            0.9806166244583532,
            -0.6848758365253993,
            0.24567824840740307,
            0.036281830462975576,
        ];
        assert_hybrid_radius(&origin_off_the_facet, &contacts, 6, 3.7493623523240273e-10);
    }

    /// χ_max about a ball centre c inside a zonotope of six generators in R³, 2e-10 of their
    /// summed norms thin: h(u) and u·c are of the generators' size and their difference of
    /// the radius, so the expansion was 1.1e-7 above rational arithmetic's
    /// 2.4212040308899395e-9 and the enumeration 1.8e-8 below it. Summed in double-double
    /// ([`refine::small_sum_radius`] about the task), both give it.
    #[test]
    fn a_thin_zonotopes_radius_about_an_offset_is_measured_to_its_last_digits() {
        let pts = [
            -0.03581062604954138,
            -1.0643321581152523,
            -1.6472438367331486,
            0.3844864771012092,
            0.20329996317282661,
            1.1162788638135877,
            -0.1288105634861598,
            1.4026905668974463,
            1.7973037567860208,
            0.24749030871267183,
            -0.5540867619047455,
            -0.2926228107563757,
            -0.12715779918415357,
            1.2999282395775542,
            1.6491084753212573,
            0.1751562919547253,
            0.2605657610288174,
            0.7564692459010487,
        ];
        let centre = [
            0.009709559578058542,
            0.1642207159056563,
            0.26304265939916627,
        ];
        let ws = WrenchSystem::new(3, Vec::new(), pts.to_vec()).unwrap();
        let about = Request::new(Metric::Linf).task(&centre);
        let exact = 2.4212040308899395e-9;
        assert_radius(&ws, &[about, about.method(Method::Brute)], exact);
    }

    /// Four unisense and two bisense generators in R³, 4.2e-11 of their summed norms thin:
    /// the enumeration called the zonotope flat by its generators' rank (1e-10 of the largest)
    /// and scored 0, where the expansion, whose flatness test is the width across the thinnest
    /// direction within 1e-11 of the summed norms, measured it. Both now use the width, and
    /// both give rational arithmetic's 1.989525881461096e-12.
    #[test]
    fn a_thin_zonotope_is_flat_by_the_same_test_for_both_methods() {
        let uni = [
            0.001992233183533194,
            0.009358296426371551,
            0.0013522231293483515,
            -0.00839635773981236,
            -0.0016351714888712342,
            0.0012327049211426529,
            -0.0022200270079021605,
            -0.0030764559298801595,
            -0.0001588673977327081,
            0.0034000981760418346,
            0.0035688037413781253,
            3.3751443707657e-05,
        ];
        let bi = [
            -0.00431786644141524,
            0.0014508758054180256,
            0.0010541215211852769,
            0.004465699491668617,
            0.014410153953848016,
            0.001827023285158336,
        ];
        assert_radius_by_both_methods(&uni, &bi, 3, Metric::Linf, 1.989525881461096e-12);
    }

    #[test]
    fn auto_enumerates_above_the_expansions_dimensions() {
        // e_1..e_13 and -Σe_i: the facets through -Σe_i and all but one e_j have normal
        // (1, .., -13, .., 1), at distance 1/√181, nearer than Σx = 1's 1/√13.
        let d = 13;
        let mut pts = vec![0.0; (d + 1) * d];
        for i in 0..d {
            pts[i * d + i] = 1.0;
            pts[d * d + i] = -1.0;
        }
        let ws = WrenchSystem::new(d, Vec::new(), pts).unwrap();
        let q = quality(&ws, &Request::new(Metric::L1)).unwrap();
        assert!((q.value - 1.0 / 181f64.sqrt()).abs() < 1e-15, "{q:?}");
        assert!(q.closed);
        let expand = Request::new(Metric::L1).method(Method::Expand);
        assert!(matches!(
            quality(&ws, &expand),
            Err(crate::error::Error::InvalidInput { name: "ws", .. })
        ));
        // No enumeration for hybrid: still an error under "auto", but with a group per wrench
        // (linf's zonotope, of few generators here).
        let pairs: Vec<usize> = (0..=d).map(|i| i / 2).collect();
        assert!(quality(&ws, &Request::new(Metric::Hybrid).groups(&pairs)).is_err());
        let zonotope = quality(&ws, &Request::new(Metric::Hybrid)).unwrap();
        assert_eq!(zonotope, quality(&ws, &Request::new(Metric::Linf)).unwrap());
        // residual_radius: the same engines, its errors naming the points.
        let r = residual_radius(ws.unisense(), d, Method::Auto).unwrap();
        assert_eq!(r.value, q.value);
        match residual_radius(ws.unisense(), d, Method::Expand) {
            Err(crate::error::Error::InvalidInput { name, reason }) => {
                assert_eq!(name, "points");
                assert!(reason.starts_with("dimension 13 is above"), "{reason}");
            }
            other => panic!("{other:?}"),
        }
        assert!(matches!(
            residual_radius(&[1.0, 2.0, 3.0], 2, Method::Auto),
            Err(crate::error::Error::InvalidInput { name: "points", .. })
        ));
    }

    #[test]
    fn a_bracket_wider_than_the_engines_promise_stopped_short() {
        let with_bounds = |lower: f64, upper: f64| Quality {
            bounds: (lower, upper),
            ..Quality::exact(upper, upper, Vec::new(), Vec::new())
        };
        assert!(!with_bounds(2.0, 2.0).stopped_short());
        assert!(!with_bounds(0.0, 0.0).stopped_short());
        assert!(!with_bounds(2.0 - 1e-9, 2.0).stopped_short()); // l2's bracket
        assert!(with_bounds(1.9, 2.0).stopped_short());
        assert!(with_bounds(0.0, 0.5).stopped_short()); // closure unproven

        // l2's bracket of a tiny radius, closed to its geometric tolerance.
        let resolved = Quality {
            resolved: true,
            ..with_bounds(1e-11, 1.1e-11)
        };
        assert!(!resolved.stopped_short());
    }

    fn cones_of(points: &[f64], mu: f64, slice: ConeSlice) -> CoulombCones {
        let normals: Vec<f64> = points.iter().map(|x| -x).collect();
        CoulombCones::new(points, &normals, 3, mu, &[0.0; 3], 1.0, slice).unwrap()
    }

    /// A stopped expansion along `u` completed by the linearisations.
    fn linearised(set: &CoulombCones, u: &[f64]) -> expand::Expansion {
        bracket_by_linearisations(set, set, None, stopped(set, u), &ExpandOptions::default())
            .unwrap()
    }

    /// What a stopped expansion reports: an upper bound from one support query, no lower one.
    fn stopped(set: &dyn SupportSet, u: &[f64]) -> expand::Expansion {
        let h = set.support_value(u);
        expand::Expansion {
            lower: 0.0,
            upper: h,
            signed: h,
            direction: u.to_vec(),
            iterations: 1,
            exact: false,
            stuck: true,
            ties: Vec::new(),
            interior: 0.0,
        }
    }

    /// 4 contacts whose expansion stops before it encloses the origin (it was reported open).
    const STOPS: [f64; 12] = [
        0.4693044775545031,
        0.5887956412519737,
        0.6580828216797425,
        -0.8891728321125395,
        0.09949683403365851,
        -0.44662294460791474,
        -0.49423437732808634,
        0.638676881121299,
        0.5897662433441649,
        -0.6074773936869052,
        0.6147256339274212,
        0.5030741606879596,
    ];
    const STOPS_MU: f64 = 0.4888250154711652;

    /// Soft fingers pinching along one axis through the torque origin: exact through the
    /// hyperplane every orbit of the rotations about the axis crosses, and within the bracket
    /// of the same pinch with a normal 1e-10 off the axis, which is measured in R^6.
    #[test]
    fn an_axisymmetric_pinch_is_measured_in_a_hyperplane() {
        let s = 3f64.sqrt().recip();
        let points = [
            s,
            s,
            s,
            -0.5 * s,
            -0.5 * s,
            -0.5 * s,
            0.2 * s,
            0.2 * s,
            0.2 * s,
        ];
        let normals = [-s, -s, -s, s, s, s, -s, -s, -s];
        let pinch = |normals: &[f64], slice| {
            CoulombCones::new(&points, normals, 3, 0.5, &[0.0; 3], 1.0, slice)
                .and_then(|c| c.with_torsion(0.5))
                .unwrap()
        };
        let mut tilted = normals;
        tilted[0] += 1e-10;
        for slice in [ConeSlice::Disc, ConeSlice::Cap] {
            let cones = pinch(&normals, slice);
            let symmetry = cones.axial_symmetry().expect("a pinch");
            let (axis, deviation) = (symmetry.axis, symmetry.deviation);
            assert!(
                deviation <= 1e-15 && (axis[0] + s).abs() < 1e-15,
                "{axis:?} {deviation}"
            );
            let (q, short) = exact_cone_quality(&cones, 1e-9, None, BallNorm::Euclidean).unwrap();
            let (lo, hi) = q.bounds;
            assert!(
                q.closed && !short && hi - lo <= 1e-9 * cones.scale(),
                "{q:?}"
            );
            let near = pinch(&tilted, slice);
            let deviation = near.axial_symmetry().expect("near a pinch").deviation;
            assert!(deviation > 1e-10 && deviation < 1e-9, "{deviation}");
            // The pinch tilted, measured in R^6 alone.
            let full = expand::residual_radius(&near, &ExpandOptions::default()).unwrap();
            assert!(
                full.lower - 1e-8 <= hi && lo <= full.upper + 1e-8,
                "{full:?} {q:?}"
            );
            assert!(full.upper - full.lower > 100.0 * (hi - lo));
            // The weakest direction is G's own: its support is the value.
            assert!((cones.support_value(&q.direction) - hi).abs() <= 1e-12);
        }
        // An arm off the axis, or planar contacts, are not a pinch.
        let mut off = points;
        off[3] += 1e-5;
        let cones = CoulombCones::new(&off, &normals, 3, 0.5, &[0.0; 3], 1.0, ConeSlice::Disc);
        assert!(cones.unwrap().axial_symmetry().is_none());
        // Near a pinch, the slice's bracket widened by the deviation tightens R^6's.
        let (q, _) = exact_cone_quality(
            &pinch(&tilted, ConeSlice::Disc),
            1e-9,
            None,
            BallNorm::Euclidean,
        )
        .unwrap();
        let exact = exact_cone_quality(
            &pinch(&normals, ConeSlice::Disc),
            1e-9,
            None,
            BallNorm::Euclidean,
        )
        .unwrap()
        .0;
        let (lo, hi) = q.bounds;
        assert!(
            hi - lo < 1e-8 && lo <= exact.value + 1e-9 && exact.value <= hi + 1e-9,
            "{q:?}"
        );
        let planar = CoulombCones::new(
            &[0.0, 1.0, 0.0, -1.0],
            &[0.0, -1.0, 0.0, 1.0],
            2,
            0.5,
            &[0.0; 2],
            1.0,
            ConeSlice::Disc,
        );
        assert!(planar.unwrap().axial_symmetry().is_none());
    }

    #[test]
    fn a_stopped_expansion_is_closed_by_a_finer_run() {
        // It stops on a rounding failure at the default tolerance and at 4 and 16 times it, and
        // was completed by the linearisations to ~5e-6 of the scale; the expansion's last
        // retry, at a hundredth of the tolerance, closes it.
        let set = cones(&STOPS, STOPS_MU);
        let retried = expand::residual_radius(&set, &ExpandOptions::default()).unwrap();
        let gap = retried.upper - retried.lower;
        assert!(
            retried.exact && !retried.stuck && gap <= 1e-9 * retried.upper,
            "{retried:?}"
        );
        let (q, short) = exact_cone_quality(&set, 1e-9, None, BallNorm::Euclidean).unwrap();
        assert!(!short, "{q:?}");
        assert!(q.bounds.1 - q.bounds.0 <= 1e-9 * q.value, "{q:?}");
        let inner = expand::residual_radius(
            &PointHull::new(&set.linearisation(256, false), 6),
            &ExpandOptions::default(),
        )
        .unwrap();
        let outer = expand::residual_radius(
            &PointHull::new(&set.linearisation(256, true), 6),
            &ExpandOptions::default(),
        )
        .unwrap();
        assert!(q.closed && inner.closed());
        let (lo, hi) = q.bounds;
        assert!(0.0 < lo && lo <= hi && hi == q.value, "{q:?}");
        assert!(hi - lo <= 5e-6 * set.scale(), "{q:?}");
        assert!(inner.upper <= hi * (1.0 + 1e-9) && lo <= outer.upper * (1.0 + 1e-9));
    }

    #[test]
    fn linearisations_lower_a_stopped_upper_bound() {
        let set = cones(&STOPS, STOPS_MU);
        let u = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let e = linearised(&set, &u);
        assert!(e.closed() && !e.exact);
        assert!(e.upper < set.support_value(&u));
        assert_eq!(e.upper, set.support_value(&e.direction));
        // The finest linearisation's gap, (π / 1024)² / 2 of the scale.
        assert!(e.upper - e.lower <= 5e-6 * set.scale(), "{e:?}");
    }

    /// About an offset the linearisations are shifted with the set: they complete a stopped
    /// bracket to the finest gap about the shifted set's radius, which the full expansion
    /// measures to 1e-9, and a set that misses the offset is proved to miss it.
    #[test]
    fn linearisations_complete_a_stopped_bracket_about_an_offset() {
        let set = cones(&STOPS, STOPS_MU);
        let u = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let shifted = |w: &[f64]| -> (expand::Expansion, f64, f64) {
            let shifted = Shifted {
                inner: &set,
                shift: w,
            };
            let e = bracket_by_linearisations(
                &set,
                &shifted,
                Some(w),
                stopped(&shifted, &u),
                &ExpandOptions::default(),
            )
            .unwrap();
            let h = shifted.support_value(&e.direction);
            (e, h, expand::outside(&shifted, 0).unwrap().signed)
        };
        let w = [0.0, 0.0, 0.05, 0.01, 0.0, 0.0];
        let (e, h, _) = shifted(&w);
        assert!(e.closed() && !e.exact, "{e:?}");
        assert_eq!(e.upper, h);
        assert!(e.upper - e.lower <= 5e-6 * set.scale(), "{e:?}");
        let task: Vec<f64> = w.iter().map(|x| -x).collect(); // the offset w is the task {-w}
        let (q, short) = exact_cone_quality(&set, 1e-9, Some(&task), BallNorm::Euclidean).unwrap();
        assert!(!short && q.closed, "{q:?}");
        assert!(e.lower <= q.value * (1.0 + 1e-9) && q.bounds.0 <= e.upper * (1.0 + 1e-9));
        // An offset beyond what the fingers can push against: -w outside G.
        let far = [0.0, 0.0, 5.0, 0.0, 0.0, 0.0];
        let (e, _, outside) = shifted(&far);
        assert!(!e.closed() && e.signed < 0.0, "{e:?}");
        assert_eq!(e.signed, outside);
        let task: Vec<f64> = far.iter().map(|x| -x).collect();
        let (q, _) = exact_cone_quality(&set, 1e-9, Some(&task), BallNorm::Euclidean).unwrap();
        assert!(q.value == 0.0 && q.signed == e.signed && q.closed, "{q:?}");
    }

    /// The cap's linearisations have as many rings as edges: they stop at 64 (a few ms), and
    /// bracket the cap, which holds the disc.
    #[test]
    fn a_stopped_cap_is_completed_by_coarser_linearisations() {
        let set = cones_of(&STOPS, STOPS_MU, ConeSlice::Cap);
        let u = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let e = linearised(&set, &u);
        let (disc, _) =
            exact_cone_quality(&cones(&STOPS, STOPS_MU), 1e-9, None, BallNorm::Euclidean).unwrap();
        assert!(e.closed() && disc.value <= e.upper * (1.0 + 1e-9));
        assert!(e.upper - e.lower <= 2e-3 * set.scale(), "{e:?}");
    }

    #[test]
    fn an_open_outer_linearisation_proves_a_stopped_grasp_open() {
        // Two contacts on one hemisphere: nothing pushes back along +z.
        let s = 0.5f64.sqrt();
        let set = cones(&[s, 0.0, s, -s, 0.0, s], 0.3);
        let u = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
        let e = linearised(&set, &u);
        let outside = expand::outside(&set, 0).unwrap();
        assert!(!e.closed() && e.signed < 0.0);
        assert_eq!(e.signed, outside.signed);
    }

    /// Triangles with the origin within ~1e-13 of the scale of an edge (from a fuzz near the
    /// boundary of closure): the closure test calls them closed, and the expansion alone
    /// called them open (`l1`, `linf`, `hybrid`: value 0, closed false).
    #[test]
    fn quality_and_closure_agree_on_the_boundary_of_closure() {
        let triangles: [[f64; 6]; 2] = [
            [
                0.00047634992048497957,
                0.009624948296731712,
                -0.00011092328449049457,
                -0.002241274377408573,
                0.0002284807251144018,
                0.0035605545035450096,
            ],
            [
                0.0031268622665455415,
                0.004263327635391003,
                0.0031336778702050153,
                0.004272620384222308,
                -0.0012249408714856559,
                -0.0016701484845207102,
            ],
        ];
        for t in &triangles {
            let ws = WrenchSystem::new(2, Vec::new(), t.to_vec()).unwrap();
            let closed = closure(&ws).unwrap().closed;
            for metric in [Metric::L1, Metric::Linf, Metric::Hybrid, Metric::L2] {
                let q = quality(&ws, &Request::new(metric)).unwrap();
                assert_eq!(q.closed, closed, "{metric:?} on {t:?}");
                assert!(q.value >= 0.0 && (q.closed || q.value == 0.0), "{q:?}");
                assert!(q.signed >= 0.0 || !q.closed, "{q:?}");
                let v = quality(&ws, &Request::new(metric).value_only()).unwrap();
                assert_eq!(v.value, q.value, "{metric:?}");
            }
        }
    }
}
