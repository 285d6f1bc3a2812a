//! The expansion engine: the residual radius `r = min_{|u|=1} h_G(u)` of any feasible wrench set
//! G given by its support function (paper 2.3–2.4; DESIGN.md, "The one seam").
//!
//! # Algorithm
//! An expanding polytope in d dimensions — EPA generalised from collision detection, as used for
//! grasp quality by Borst, Fischer and Hirzinger (ICRA 2004) and Zheng (IEEE T-RO 2013):
//!
//! 1. **Start.** An inner full-dimensional simplex of support points: the extreme points of G in
//!    ±v, where v is each time a direction orthogonal to the affine span of the points found so
//!    far. If G's width along such a v is below the geometric tolerance, G is flat (not
//!    full-dimensional) and `r = 0`. When the outside probe ran (below) and found the origin
//!    inside, its last corral of d + 1 support points is the simplex instead.
//! 2. **Expand.** The inner polytope P = conv(support points) ⊆ G keeps its (simplicial) facets
//!    in a priority queue by offset. Pop the nearest facet F, with outer unit normal n and offset
//!    o, and query the support point x of G along n. Then `o <= r_P <= r <= h(n)`, so
//!    `lower = o` and `upper = min h over queried normals` bracket r at every step. If
//!    `h(n) <= o + eps`, F lies on a facet of G and the bracket is closed: exact, stop (in a
//!    ball B other than the Euclidean one the bracket is of `o / h_B(n)`, closed within
//!    `eps / h_B(n)`).
//!    Otherwise x is inserted by beneath–beyond: the facets x is strictly beyond (by more than
//!    eps) are found by a search from F, removed, and the horizon's ridges are coned to x.
//!    On a thin polytope (a radius far below the scale) a bracket closed within eps can still
//!    be wide against the radius; [`ExpandOptions::refine`] runs it again 1000 times finer.
//! 3. **Outside.** If a queried `h(n)` is negative, the origin is outside G (the grasp is not
//!    closure): `r = 0` and the signed value is `-dist(0, G)` by Wolfe's algorithm
//!    ([`crate::distance`]), as the paper's metrics are only defined for closure grasps.
//!
//! For polytopes (χ_con, χ_max, χ_hyb of 2.3) every inserted point is a new vertex of G, so the
//! expansion ends after finitely many steps with the exact minimum facet — the quantity the
//! paper's O(n^7) enumeration of 7.1 computes. For smooth sets (χ_2 of 2.4 (1), exact Coulomb
//! cones) it stops when the relative gap `(upper - lower) / upper` reaches
//! [`ExpandOptions::tolerance`]; the gap cannot close below about `eps` (below), so a smooth set
//! whose radius is tiny against its scale ends with a bracket of width one to a few `eps`
//! (`exact` when it ends on a facet within `eps` of its support), relatively wider than the
//! tolerance. χ_2 is strictly convex (its support points are in general position) and
//! runs with `eps = 1e-13 · scale` ([`ExpandOptions::side`]), which lets its bracket reach 1e-9;
//! the exact cones' flat discs need the polytope tolerance.
//!
//! # Degenerate geometry
//! The friction cones of a grasp put all edges of one cone on a 2-plane, so the facets of G carry
//! many coplanar points. A point is *visible* from a facet only when it lies beyond the facet's
//! hyperplane by more than `eps = 1e-10 · scale` ([`crate::tol::SIDE`]; 1e-11 for χ_max and
//! χ_hyb, whose scale sums the wrenches' norms: [`crate::tol::SUMMED_SIDE`]); a point within eps of
//! the hyperplane of the nearest facet makes that facet final instead of being inserted. Points
//! coplanar with a non-visible facet extend it (the new facet is coplanar with it), which keeps the
//! complex a valid triangulation. Every insertion is checked before it is committed:
//! non-degenerate new facets, local convexity at the horizon, and adjacency (the walks that link
//! the new facets make every link both ways, and fail rather than link a ridge twice); a failed
//! check, the iteration cap or the facet cap ends the expansion with the current bracket and
//! `exact == false`, never a hang or a panic. On a set only a few eps thick rounding can still
//! dent the complex: once P holds the origin its nearest facet only moves out, so a facet
//! popped more than 4 eps below an earlier one whose support point was inserted before (the
//! expansion would cycle, re-inserting the points it removed) ends the run as a failed check,
//! as does a hull of n points about to insert an (n + 1)-th ([`SupportSet::support_points`];
//! a radius below 4 eps shows no regression), and [`residual_radius`] runs it again until a
//! run closes the bracket.

use std::any::Any;
use std::cell::RefCell;
use std::collections::BinaryHeap;

use crate::distance::{nearest_point, NearestPoint};
use crate::error::{invalid, Error, Result};
use crate::linalg::{dot, dot_fixed, inverse_into, norm};
use crate::support::PointHull;
use crate::support::SupportSet;
use crate::tol;

/// The ball whose largest multiple inside G is sought (paper 2.4 (3), other norms): facets are
/// ranked by `offset / h_B(normal)`, the largest r with `r·B` on the inner side of the facet.
/// The inner polytope P ⊆ G has `r_B(P) <= r_B(G) <= h_G(u) / h_B(u)` for every queried u,
/// so the expansion's bracket and its exactness argument hold for any such ball.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum BallNorm<'a> {
    /// The Euclidean unit ball (`h_B(u) = |u| = 1` on unit normals): the residual radius.
    #[default]
    Euclidean,
    /// The cube `[-1, 1]^d` (the L∞ ball): `h_B(u) = |u|_1`.
    Box,
    /// The cross-polytope `conv{±e_i}` (the L1 ball): `h_B(u) = |u|_∞`.
    Cross,
    /// The unit ball of the p-norm, `1 < p < ∞` (p = 1, 2, ∞ are `Cross`, `Euclidean`, `Box`):
    /// `h_B(u) = |u|_q` with `1/p + 1/q = 1`.
    Lp(f64),
    /// The image `A·B` of the Euclidean ball by a symmetric positive semi-definite `(d, d)`
    /// row-major A: `h_B(u) = |A u|`. A singular A is a flat ellipsoid: with a projector, the
    /// force-only or torque-only section radius (2.4 (3)); facets with `A n = 0` never limit.
    Shape(&'a [f64]),
    /// The body whose support is a pinch's widest orbit point ([`crate::pinch::OrbitNorm`]).
    Orbit(&'a crate::pinch::OrbitNorm),
}

impl BallNorm<'static> {
    /// The unit ball of the p-norm, `1 <= p <= ∞`; errors name `ball`.
    pub fn p_norm(p: f64) -> Result<Self> {
        if p == 1.0 {
            Ok(BallNorm::Cross)
        } else if p == 2.0 {
            Ok(BallNorm::Euclidean)
        } else if p == f64::INFINITY {
            Ok(BallNorm::Box)
        } else if p > 1.0 {
            Ok(BallNorm::Lp(p))
        } else {
            Err(invalid(
                "ball",
                format!("a p-norm ball needs p >= 1, got {p}"),
            ))
        }
    }
}

impl BallNorm<'_> {
    /// `h_B(u)` for a unit vector u.
    pub fn support(self, u: &[f64]) -> f64 {
        match self {
            BallNorm::Euclidean => 1.0,
            BallNorm::Box => u.iter().map(|x| x.abs()).sum(),
            BallNorm::Cross => u.iter().fold(0.0, |m, x| m.max(x.abs())),
            BallNorm::Lp(p) => {
                let q = p / (p - 1.0);
                let m = u.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
                if m == 0.0 {
                    return 0.0;
                }
                m * u
                    .iter()
                    .map(|x| (x.abs() / m).powf(q))
                    .sum::<f64>()
                    .powf(1.0 / q)
            }
            BallNorm::Shape(a) => a
                .chunks_exact(u.len())
                .map(|row| dot(row, u).powi(2))
                .sum::<f64>()
                .sqrt(),
            BallNorm::Orbit(orbit) => orbit.support(u),
        }
    }

    /// `min_{|u|=1} h_B(u)` in `d` dimensions, the largest Euclidean ball inside B: 1 for the
    /// cube and the Euclidean ball, `1/√d` for the cross-polytope, `d^(1/q - 1/2)` for a p-norm
    /// ball with `q > 2` (1 otherwise), `λ_min(A)` for `A·B`; 0 for an orbit body (unknown).
    pub fn inradius(self, d: usize) -> f64 {
        let d = d as f64;
        match self {
            BallNorm::Euclidean | BallNorm::Box => 1.0,
            BallNorm::Cross => 1.0 / d.sqrt(),
            BallNorm::Lp(p) => {
                let q = p / (p - 1.0);
                if q > 2.0 {
                    d.powf(1.0 / q - 0.5)
                } else {
                    1.0
                }
            }
            BallNorm::Shape(a) => {
                let n = d as usize;
                let eig = nalgebra::DMatrix::from_row_slice(n, n, a).symmetric_eigenvalues();
                eig.min().max(0.0)
            }
            BallNorm::Orbit(_) => 0.0,
        }
    }

    /// `offset / h_B(u)`: the largest r with `r·B` beneath the hyperplane; infinite when B is
    /// flat along u (`h_B(u)` below 1e-12).
    pub fn ratio(self, offset: f64, u: &[f64]) -> f64 {
        ratio_to(offset, self.support(u))
    }
}

/// `offset / hb`, infinite where the ball's support `hb` is below 1e-12 (a flat ball).
#[inline]
fn ratio_to(offset: f64, hb: f64) -> f64 {
    if hb > 1e-12 {
        offset / hb
    } else {
        f64::INFINITY
    }
}

/// An ellipsoid's non-zero rows at the polytope's fixed dimension, for the queue key of every
/// facet it makes: `|A u|`, as [`BallNorm::support`] sums it (a zero row adds an exact 0), in
/// a third of the time for a section, whose projector has d/2 zero rows.
struct ShapeRows<const D: usize> {
    rows: [[f64; D]; D],
    count: usize,
}

impl<const D: usize> ShapeRows<D> {
    fn of(ball: BallNorm<'_>) -> Option<Self> {
        let BallNorm::Shape(a) = ball else {
            return None;
        };
        let mut rows = [[0.0; D]; D];
        let mut count = 0;
        for row in a.chunks_exact(D).filter(|r| r.iter().any(|&x| x != 0.0)) {
            rows[count].copy_from_slice(row);
            count += 1;
        }
        Some(ShapeRows { rows, count })
    }

    #[inline]
    fn support(&self, u: &[f64; D]) -> f64 {
        self.rows[..self.count]
            .iter()
            .fold(0.0, |sum, row| sum + dot_fixed(row, u).powi(2))
            .sqrt()
    }
}

/// Stopping rules of the expansion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExpandOptions<'a> {
    /// Relative gap `(upper - lower) / upper` at which a smooth set's expansion stops. The
    /// polytope metrics ask for 1e-13, so that a polytope's runs end on their final facet (a
    /// bracket about an offset's centre can reach 1e-9 before it).
    pub tolerance: f64,
    /// The most support queries of the expansion.
    pub max_iterations: usize,
    /// The most facets the inner polytope may make, alive or dead (bounds its time and memory).
    pub max_facets: usize,
    /// The ball measured (the Euclidean one: the residual radius).
    pub ball: BallNorm<'a>,
    /// The geometric tolerance relative to the set's scale: a point counts as beyond a facet
    /// only by more than this ([`crate::tol::SIDE`] by default, which polytopes with coplanar
    /// points need). A smooth set's bracket cannot close below a few times it, so smooth sets
    /// may ask for less.
    pub side: f64,
    /// How far a facet's vertices may lie off its hyperplane, relative to the set's scale, at
    /// least: the flatness is otherwise 1e-3 of the geometric tolerance, and never below the
    /// rounding of a plane (1e-14 of the points' size). A set whose `side` is small against
    /// its points' size (χ_max and χ_hyb: [`crate::tol::SUMMED_SIDE`]) keeps its flatness
    /// above that floor, where the planes coned from their parents' can still be bounded.
    pub flatness: f64,
    /// Decide first whether the origin is outside G, by Wolfe's nearest point (a few µs): for
    /// sets that need not hold the origin (a hull of wrenches, any shifted set) an outside
    /// origin then costs no expansion at all. Sets that always hold it skip the probe.
    pub probe_outside: bool,
    /// Run a bracket that closed within the tolerance but stays wider than 1e-10 of the radius
    /// again, at a thousandth of the tolerance, and intersect the brackets: on a thin polytope
    /// (a radius far below the scale) the first run's final facet can be an eps-facet through
    /// points that are not on one facet of G. For polytopes: a smooth set's bracket does not
    /// narrow that way.
    pub refine: bool,
    /// Below this distance of its final facet (a fraction of the set's scale: the radius
    /// times `h_B` along the facet's normal; 0: never) a run that ends on a final
    /// facet goes on to the facets whose keys are within [`TIE`] of it, making each final (by
    /// insertion) or not, and reports the final ones' normals in [`Expansion::ties`]: their
    /// offsets are measured no better than that, so any of them may be the nearest
    /// (`crate::refine` measures each again for a hull's, a zonotope's or a sum of hulls'
    /// small radius).
    pub ties_below: f64,
}

/// How near the nearest facet's key another facet's may be, relative to the set's scale
/// (beyond both facets' plane errors), for [`ExpandOptions::ties_below`] to report it: the
/// rounding of an offset measured at the points' scale, with room.
pub const TIE: f64 = 64.0 * f64::EPSILON;

/// The most support queries [`ExpandOptions::ties_below`] spends past the final facet.
const MAX_TIE_QUERIES: usize = 256;

impl Default for ExpandOptions<'_> {
    fn default() -> Self {
        Self {
            tolerance: 1e-9,
            max_iterations: 100_000,
            max_facets: 2_000_000,
            ball: BallNorm::Euclidean,
            side: tol::SIDE,
            flatness: 0.0,
            probe_outside: false,
            refine: false,
            ties_below: 0.0,
        }
    }
}

/// The result of an expansion.
#[derive(Debug, Clone, PartialEq)]
pub struct Expansion {
    /// A lower bound of the residual radius r (0 when the origin is not interior).
    pub lower: f64,
    /// An upper bound of r: the smallest support value queried (0 when not interior).
    pub upper: f64,
    /// `min_{|u|=1} h(u)`: r when the origin is interior, else `-dist(0, G)` (0 on the boundary).
    pub signed: f64,
    /// Unit direction u of the smallest support value: the weakest wrench direction.
    pub direction: Vec<f64>,
    /// Support queries made by the expansion.
    pub iterations: usize,
    /// Whether the bracket closed within the geometric tolerance (always, for polytopes, unless a
    /// cap was hit or a numerical check failed).
    pub exact: bool,
    /// Whether the run ended on an insertion that failed its checks (a rounding accident on
    /// nearly coplanar support points), not on a final facet, its tolerance or a limit.
    pub stuck: bool,
    /// The outer unit normals of the final facet and of the others within [`TIE`] of it
    /// ([`ExpandOptions::ties_below`]; otherwise empty).
    pub ties: Vec<Vec<f64>>,
    /// The radius of a Euclidean ball about the origin inside the run's first inner polytope
    /// (0 when that does not hold the origin), whatever the ball measured: where it exceeds
    /// [`tol::CLOSURE_BAND`] of the scale, the origin is interior to G beyond the band, a
    /// closure verdict a section's radius does not give.
    pub interior: f64,
}

impl Expansion {
    /// The residual radius reported as the metric value: `upper`, which the engine attains.
    pub fn value(&self) -> f64 {
        self.upper
    }
    /// Whether the origin is interior to G (the grasp is closure under the metric).
    pub fn closed(&self) -> bool {
        self.lower > 0.0
    }
    /// Whether the expansion stopped (a failed insertion) with closure undecided: no positive
    /// lower bound, yet a positive support value.
    pub fn undecided(&self) -> bool {
        self.lower <= 0.0 && self.upper > 0.0
    }
}

/// The residual radius of `set` by the expanding polytope (module docs).
pub fn residual_radius(set: &dyn SupportSet, opts: &ExpandOptions<'_>) -> Result<Expansion> {
    let d = set.dim();
    if d == 0 {
        return Err(invalid("set", "dimension must be at least 1"));
    }
    if !(opts.tolerance >= 0.0 && opts.tolerance.is_finite()) {
        return Err(invalid("tolerance", "must be finite and >= 0"));
    }
    let scale = set.scale();
    if !scale.is_finite() || scale < 0.0 {
        return Err(invalid("set", "scale is not finite"));
    }
    if scale == 0.0 {
        // G = {0} or empty: nothing to expand.
        return Ok(Expansion {
            lower: 0.0,
            upper: 0.0,
            signed: 0.0,
            direction: unit_axis(d, 0),
            iterations: 0,
            exact: true,
            stuck: false,
            ties: Vec::new(),
            interior: 0.0,
        });
    }
    if !(opts.side > 0.0 && opts.side < 1e-3) {
        return Err(invalid("side", "must be in (0, 1e-3)"));
    }
    let eps = opts.side * scale;
    let mut start = None;
    let mut probe = None;
    if opts.probe_outside {
        // Wolfe's point x is only a candidate (it is rounded, and stops at a tolerance); the
        // certificate is the hyperplane: every point of G beyond x·u > 0 by more than eps,
        // u = x/|x|, i.e. h(-u) < -eps, the same test the expansion applies to its normals.
        let mut np = nearest_point(set);
        if np.distance > tol::RADIUS * scale {
            let u: Vec<f64> = np.point.iter().map(|x| -x / np.distance).collect();
            if set.support_value(&u) < -eps {
                return outside_at(set, np, 0);
            }
        }
        // Wolfe's last corral, d + 1 support points around the origin, saves the expansion
        // its own start (when it is a sound simplex); the retries need the probe only without.
        if np.weights.len() == d + 1 {
            start = Some(std::mem::take(&mut np.corral));
        }
        probe = Some(np);
    }
    let run = |start: Option<&[f64]>, eps: f64| {
        let oracle = Oracle { set, calls: 0 };
        macro_rules! dispatch {
            ($($n:literal)*) => {
                match d {
                    $($n => expand::<$n>(set, opts, start, eps, oracle),)*
                    _ => Err(invalid("set", format!("dimension {d} is above the engine's limit of {MAX_DIM}"))),
                }
            };
        }
        dispatch!(1 2 3 4 5 6 7 8 9 10 11 12)
    };
    // An insertion can fail its checks on a rounding accident (dense, nearly coplanar support
    // points, as exact cones and the smooth set of a thin simplex have), which stops the
    // expansion. Stopped before its inner polytope enclosed the origin, it would report an open
    // grasp whose upper bound is positive; after, a bracket wider than the set allows. More
    // runs round differently: the other start (the ±v simplex instead of Wolfe's corral, or the
    // corral instead of it), then coarser tolerances (4 and 16 eps: fewer slivers), then a
    // finer one (eps / 100: the exact cones' caps and dense cone points, which the coarser
    // runs stop on too, mostly close there). Their brackets are intersected; exactness is
    // judged at the requested eps.
    let unresolved = |e: &Expansion| {
        (e.undecided() || (e.stuck && !e.exact)) && e.iterations < opts.max_iterations
    };
    let mut best = run(start.as_deref(), eps)?;
    if !unresolved(&best) {
        return refined(best, eps, opts, |fine| run(start.as_deref(), fine));
    }
    let other = match start {
        Some(_) => None,
        None => {
            let np = probe.unwrap_or_else(|| nearest_point(set));
            (np.weights.len() == d + 1).then_some(np.corral)
        }
    };
    let coarse = |k: f64| (k * eps).min(1e-3 * scale);
    let retries = [
        other.as_deref().map(|o| (Some(o), eps)),
        Some((start.as_deref(), coarse(4.0))),
        Some((start.as_deref(), coarse(16.0))),
        Some((start.as_deref(), 1e-2 * eps)),
    ];
    // A retry that closed within its own (coarser) tolerance can leave the intersection wider
    // than eps: the next ones run until it is closed, or has converged for a smooth set. One
    // that reached a limit ends them.
    let converged = |e: &Expansion| e.lower > 0.0 && e.upper - e.lower <= opts.tolerance * e.upper;
    for (begin, tolerance) in retries.into_iter().flatten() {
        let next = run(begin, tolerance)?;
        let limited = !(next.stuck || next.undecided() || next.exact || converged(&next))
            || next.iterations >= opts.max_iterations;
        best = narrowed(best, next, eps, opts.ball);
        if limited || (!best.undecided() && (best.exact || converged(&best))) {
            break;
        }
    }
    refined(best, eps, opts, |fine| run(start.as_deref(), fine))
}

/// The relative gap above which [`ExpandOptions::refine`] runs a bracket closed within eps
/// again.
const REFINE_GAP: f64 = 1e-10;

/// [`ExpandOptions::refine`]: a bracket closed within eps can still be wide against a radius
/// far below the set's scale. On such a thin set the final facet is an eps-facet, through
/// points that are not all on one facet of G (a 26-point set 5e-8 of its scale thin scored
/// 1.3e-3 high). One run at a thousandth of the tolerance found the exact facet there; the
/// brackets are intersected, so a fine run that rounding stops costs time only.
fn refined(
    best: Expansion,
    eps: f64,
    opts: &ExpandOptions<'_>,
    run: impl FnOnce(f64) -> Result<Expansion>,
) -> Result<Expansion> {
    let wide = best.upper - best.lower > REFINE_GAP * best.upper;
    if !opts.refine || !best.exact || best.lower <= 0.0 || !wide {
        return Ok(best);
    }
    match run(1e-3 * eps) {
        Ok(fine) => Ok(narrowed(best, fine, eps, opts.ball)),
        // The first run's bracket stands; only a stop from outside ends the call.
        Err(Error::Interrupted) => Err(Error::Interrupted),
        Err(_) => Ok(best),
    }
}

/// The intersection of two runs' brackets of one radius, with the direction and iterations
/// of the one with the smaller upper bound; stuck only if both were (a stuck run whose bracket
/// had closed within eps is exact, and not run again). A run that found the origin outside (a
/// rounding accident when the other proved it inside) is ignored.
pub fn narrowed(best: Expansion, next: Expansion, eps: f64, ball: BallNorm<'_>) -> Expansion {
    if next.upper <= 0.0 {
        return best;
    }
    let lower = best.lower.max(next.lower);
    let interior = best.interior.max(next.interior);
    let stuck = best.stuck && next.stuck;
    let mut e = if next.upper < best.upper { next } else { best };
    e.lower = lower.min(e.upper);
    e.exact = e.upper - e.lower <= closed_within(ball, eps, &e.direction);
    e.stuck = stuck;
    e.interior = interior;
    e
}

/// The widest bracket that is closed within `eps`, in the units of the ball's radius along
/// the unit `normal`: a facet whose support is within eps of its offset brackets the ratio
/// `offset / h_B(normal)` within `eps / h_B(normal)`, which exceeds eps where `h_B < 1` (the
/// cross-polytope's `|u|_∞` is as small as `1/√d`). Never below eps, nor above `√d·eps` (a
/// flat ellipsoid's `h_B` can vanish).
fn closed_within(ball: BallNorm<'_>, eps: f64, normal: &[f64]) -> f64 {
    let reach = ball.support(normal);
    let most = (normal.len() as f64).sqrt();
    let stretch = if reach > 0.0 {
        (1.0 / reach).clamp(1.0, most)
    } else {
        1.0
    };
    eps * stretch
}

/// The largest dimension the engine is compiled for (wrench spaces have d = 3 or 6).
pub const MAX_DIM: usize = 12;

/// Steps 2–3 of the module docs, monomorphised for the dimension `D`.
fn expand<const D: usize>(
    set: &dyn SupportSet,
    opts: &ExpandOptions<'_>,
    start: Option<&[f64]>,
    eps: f64,
    mut oracle: Oracle,
) -> Result<Expansion> {
    let flatness = opts.flatness * set.scale();
    let given = start.and_then(|s| Polytope::<D>::new(s, eps, flatness, set.scale(), opts.ball));
    let mut poly = match given {
        Some(p) => p,
        None => {
            let simplex = match initial_simplex(&mut oracle, D, eps)? {
                Start::Flat(normal) => return flat(set, normal, oracle.calls),
                Start::Full(points) => points,
            };
            Polytope::<D>::new(&simplex, eps, flatness, set.scale(), opts.ball)
                .ok_or_else(|| Error::Numerical("degenerate initial simplex".into()))?
        }
    };
    let interior = poly
        .facets
        .iter()
        .fold(f64::INFINITY, |m, f| m.min(f.offset - f.residual))
        .max(0.0);
    // (h(u) / h_B(u), u) of the best queried normal; an array, not a vector: no allocation
    // per step.
    let mut axis = [0.0; D];
    axis[0] = 1.0;
    let mut best = (f64::INFINITY, axis);
    let mut point = [0.0; D];
    // The largest lower bound popped since P held the origin.
    let mut floor = f64::NEG_INFINITY;
    let support_points = set.support_points();
    loop {
        crate::interrupt::poll()?;
        let Some((lower, f)) = poly.pop() else {
            return Err(Error::Numerical("expansion lost its facets".into()));
        };
        let normal = *poly.normal(f);
        // Once P holds the origin its nearest facet only moves out: a facet popped well below
        // an earlier one shows that rounding has broken the complex's convexity (on a set a few
        // eps thick). Where its support point is one the expansion inserted before, it would
        // cycle, re-inserting the points it removed: the run ends there as stuck, for the
        // retries. (Smooth sets' clustered points can dent the complex too; it recovers.) A
        // hull of n points that would insert an (n + 1)-th is cycling whatever its radius
        // (one below 4 eps shows no such regression).
        // (The ball's support, an orbit norm's secular equation for a pinch, only when lower
        // has gone down at all.)
        let regressed = lower < floor && lower < floor - opts.ball.ratio(4.0 * eps, &normal);
        if lower > 0.0 {
            floor = floor.max(lower);
        }
        let h = oracle.support(&normal, &mut point)?;
        if h < -eps {
            return on_or_outside(set, oracle.calls, &normal);
        }
        let ratio = opts.ball.ratio(h, &normal);
        if ratio < best.0 {
            best = (ratio, normal);
        }
        let upper = best.0;
        let final_facet = h <= poly.offset(f) + eps;
        let converged = lower > 0.0 && upper - lower <= opts.tolerance * upper;
        let capped = oracle.calls >= opts.max_iterations || poly.n_facets() >= opts.max_facets;
        let cycling = (regressed && poly.pts.contains(&point))
            || support_points.is_some_and(|n| poly.pts.len() >= n);
        let stuck = cycling
            || !(final_facet || converged || capped) && {
                let pi = poly.add_point(&point);
                !poly.insert(pi, f, upper)
            };
        if final_facet || converged || capped || stuck {
            if upper <= eps {
                // The origin is on the boundary (or outside by less than eps).
                return on_or_outside(set, oracle.calls, &best.1);
            }
            let exact = upper - lower <= closed_within(opts.ball, eps, &normal);
            let mut ties = Vec::new();
            // The final facet's distance is `upper·h_B(normal)`, its rounding eps of the scale.
            let near = || upper * opts.ball.support(&normal) <= opts.ties_below * set.scale();
            if final_facet && exact && lower > 0.0 && near() {
                // The final facet's normal is not always the direction of the best support.
                let within = TIE * set.scale() + poly.facets[f as usize].residual;
                ties.push(normal.to_vec());
                ties.extend(poly.ties(&mut oracle, &mut best, lower, within, support_points)?);
            }
            let upper = best.0;
            return Ok(Expansion {
                lower: lower.max(0.0).min(upper),
                upper,
                signed: upper,
                direction: best.1.to_vec(),
                iterations: oracle.calls,
                exact,
                stuck,
                ties,
                interior,
            });
        }
    }
}

/// The facets of conv(points) (row-major `(n, dim)`), each as the indices of its `dim` vertices:
/// a triangulation of the boundary where facets are not simplices. The same beneath–beyond
/// complex as the expansion, but a final facet is kept instead of ending the run, so the loop
/// ends when every facet of the inner polytope is a facet of the hull (section 3.1's B.K.P.
/// construction needs them all). `None` when the hull is not full-dimensional; an error when
/// it has more than `max_facets` facets or an insertion fails its consistency checks.
pub fn hull_facets(
    points: &[f64],
    dim: usize,
    max_facets: usize,
) -> Result<Option<Vec<Vec<usize>>>> {
    if dim == 0 || !points.len().is_multiple_of(dim) || points.is_empty() {
        return Err(invalid("points", "must have shape (n, d) with n, d >= 1"));
    }
    if points.iter().any(|x| !x.is_finite()) {
        return Err(invalid("points", "contains NaN or inf"));
    }
    let set = PointHull::new(points, dim);
    let eps = tol::SIDE * set.scale();
    let mut oracle = Oracle {
        set: &set,
        calls: 0,
    };
    let simplex = match initial_simplex(&mut oracle, dim, eps)? {
        Start::Flat(_) => return Ok(None),
        Start::Full(points) => points,
    };
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match dim {
                $($n => full_hull::<$n>(&set, simplex, eps, max_facets),)*
                _ => Err(invalid("points", format!("dimension {dim} is above the engine's limit of {MAX_DIM}"))),
            }
        };
    }
    dispatch!(1 2 3 4 5 6 7 8 9 10 11 12).map(Some)
}

fn full_hull<const D: usize>(
    set: &PointHull,
    simplex: Vec<f64>,
    eps: f64,
    max_facets: usize,
) -> Result<Vec<Vec<usize>>> {
    let mut poly = Polytope::<D>::new(&simplex, eps, 0.0, set.scale(), BallNorm::Euclidean)
        .ok_or_else(|| Error::Numerical("degenerate initial simplex".into()))?;
    while let Some((offset, f)) = poly.pop() {
        crate::interrupt::poll()?;
        let normal = *poly.normal(f);
        let (i, h) = set.argmax(&normal);
        if h <= offset + eps {
            continue; // a facet of the hull: it stays, nothing can see it
        }
        if poly.n_facets() >= max_facets {
            return Err(invalid(
                "points",
                format!("the hull has more than {max_facets} facets"),
            ));
        }
        let pi = poly.add_point(&set.points[i * D..(i + 1) * D]);
        if !poly.insert(pi, f, f64::INFINITY) {
            return Err(Error::Numerical(
                "hull: an insertion failed its consistency checks".into(),
            ));
        }
    }
    // Map the complex's points back to input rows (the support points are copies of them).
    let index: std::collections::HashMap<[u64; D], usize> = set
        .points
        .chunks_exact(D)
        .enumerate()
        .rev()
        .map(|(i, p)| (std::array::from_fn(|k| p[k].to_bits()), i))
        .collect();
    let row_of = |v: u32| {
        let key: [u64; D] = std::array::from_fn(|k| poly.pts[v as usize][k].to_bits());
        index
            .get(&key)
            .copied()
            .ok_or_else(|| Error::Numerical("hull: a vertex is not an input point".into()))
    };
    (0..poly.facets.len())
        .filter(|&f| poly.facets[f].alive)
        .map(|f| poly.facets[f].verts.iter().map(|&v| row_of(v)).collect())
        .collect()
}

/// `e_i` in R^d.
fn unit_axis(d: usize, i: usize) -> Vec<f64> {
    let mut e = vec![0.0; d];
    e[i] = 1.0;
    e
}

/// Counts support queries and rejects non-finite support values.
struct Oracle<'a> {
    set: &'a dyn SupportSet,
    calls: usize,
}

impl Oracle<'_> {
    fn support(&mut self, u: &[f64], point: &mut [f64]) -> Result<f64> {
        self.calls += 1;
        let h = self.set.support(u, point);
        if h.is_finite() && point.iter().all(|x| x.is_finite()) {
            Ok(h)
        } else {
            Err(invalid(
                "set",
                "support function is not finite (NaN or inf in the input?)",
            ))
        }
    }
}

/// The result when the origin is not interior: `r = 0`, `signed = -dist(0, G)` (0 when the
/// distance is within the radius tolerance).
pub(crate) fn outside(set: &dyn SupportSet, calls: usize) -> Result<Expansion> {
    outside_at(set, nearest_point(set), calls)
}

/// [`outside`] where the expansion found the origin outside G or on its boundary, its
/// support along the queried `normal` at most eps: on the boundary, where Wolfe's nearest
/// point (0, or tiny) tells no direction, `normal` is the weakest.
fn on_or_outside(set: &dyn SupportSet, calls: usize, normal: &[f64]) -> Result<Expansion> {
    let mut e = outside(set, calls)?;
    if e.signed == 0.0 {
        e.direction = normal.to_vec();
    }
    Ok(e)
}

/// [`outside`] with the nearest point already computed.
fn outside_at(set: &dyn SupportSet, np: NearestPoint, calls: usize) -> Result<Expansion> {
    let d = set.dim();
    let scale = set.scale();
    let (signed, direction) = if np.distance > tol::RADIUS * scale {
        let u: Vec<f64> = np.point.iter().map(|x| -x / np.distance).collect();
        (-np.distance, u)
    } else {
        // On the boundary: the weakest direction is the outer normal there, which the
        // (possibly tiny) nearest point still indicates when it is non-zero.
        let n = norm(&np.point);
        let u = if n > 0.0 {
            np.point.iter().map(|x| -x / n).collect()
        } else {
            unit_axis(d, 0)
        };
        (0.0, u)
    };
    Ok(Expansion {
        lower: 0.0,
        upper: 0.0,
        signed,
        direction,
        iterations: calls,
        exact: true,
        stuck: false,
        ties: Vec::new(),
        interior: 0.0,
    })
}

/// The result for a flat G, lying within eps of a hyperplane with unit normal `normal`.
fn flat(set: &dyn SupportSet, normal: Vec<f64>, calls: usize) -> Result<Expansion> {
    let mut e = outside(set, calls)?;
    if e.signed == 0.0 {
        // The origin is in the flat set: the weakest direction is the side of smaller support.
        let neg: Vec<f64> = normal.iter().map(|x| -x).collect();
        e.direction = if set.support_value(&normal) <= set.support_value(&neg) {
            normal
        } else {
            neg
        };
    }
    Ok(e)
}

enum Start {
    /// d + 1 affinely independent support points, row-major.
    Full(Vec<f64>),
    /// G lies within eps of a hyperplane with this unit normal.
    Flat(Vec<f64>),
}

/// Extreme points of G along directions orthogonal to the affine span found so far.
fn initial_simplex(oracle: &mut Oracle, d: usize, eps: f64) -> Result<Start> {
    let mut pts: Vec<f64> = Vec::with_capacity((d + 1) * d);
    let mut basis: Vec<f64> = Vec::with_capacity(d * d);
    let mut a = vec![0.0; d];
    let mut b = vec![0.0; d];
    for k in 0..d {
        let v = complement_direction(&basis, d);
        let neg: Vec<f64> = v.iter().map(|x| -x).collect();
        let ha = oracle.support(&v, &mut a)?;
        let hb = oracle.support(&neg, &mut b)?;
        if ha + hb <= 2.0 * eps {
            return Ok(Start::Flat(v));
        }
        if k == 0 {
            pts.extend_from_slice(&a);
            pts.extend_from_slice(&b);
            let diff: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x - y).collect();
            push_orthonormal(&mut basis, diff, d);
        } else {
            let base = dot(&v, &pts[..d]);
            let chosen = if ha - base >= hb + base { &a } else { &b };
            let diff: Vec<f64> = chosen.iter().zip(&pts[..d]).map(|(x, y)| x - y).collect();
            pts.extend_from_slice(chosen);
            push_orthonormal(&mut basis, diff, d);
        }
    }
    Ok(Start::Full(pts))
}

/// A unit vector orthogonal to the orthonormal rows of `basis`: the coordinate axis farthest
/// from their span, projected.
fn complement_direction(basis: &[f64], d: usize) -> Vec<f64> {
    let mut best = (0, f64::NEG_INFINITY);
    for j in 0..d {
        let residual = 1.0 - basis.chunks_exact(d).map(|b| b[j] * b[j]).sum::<f64>();
        if residual > best.1 {
            best = (j, residual);
        }
    }
    let mut v = unit_axis(d, best.0);
    orthogonalise(&mut v, basis, d);
    let n = norm(&v);
    v.iter_mut().for_each(|x| *x /= n);
    v
}

fn orthogonalise(v: &mut [f64], basis: &[f64], d: usize) {
    for _ in 0..2 {
        for b in basis.chunks_exact(d) {
            let c = dot(v, b);
            v.iter_mut().zip(b).for_each(|(x, y)| *x -= c * y);
        }
    }
}

fn push_orthonormal(basis: &mut Vec<f64>, mut v: Vec<f64>, d: usize) {
    orthogonalise(&mut v, basis, d);
    let n = norm(&v);
    if n > 0.0 {
        basis.extend(v.iter().map(|x| x / n));
    }
}

/// A facet in the priority queue: smallest offset first, ties by id (deterministic), with the
/// generation of the facet's slot when it was queued (a slot is reused once its facet dies:
/// [`Polytope::push_facet`]). The key packs the three into one integer whose order is
/// `(f64::total_cmp(offset), id, generation)` reversed, so that the max-heap's sifts compare
/// integers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
struct Entry(u128);

impl Entry {
    fn new(offset: f64, id: u32, generation: u32) -> Self {
        // The total order of f64 as unsigned bits: negative values reversed below the positive.
        let bits = offset.to_bits();
        let ordered = if bits >> 63 == 1 {
            !bits
        } else {
            bits | 1 << 63
        };
        Entry(!((u128::from(ordered) << 64) | (u128::from(id) << 32) | u128::from(generation)))
    }

    fn offset(self) -> f64 {
        let ordered = (!self.0 >> 64) as u64;
        f64::from_bits(if ordered >> 63 == 1 {
            ordered & !(1 << 63)
        } else {
            !ordered
        })
    }

    fn id(self) -> u32 {
        (!self.0 >> 32) as u32
    }

    fn generation(self) -> u32 {
        !self.0 as u32
    }
}

const NONE: u32 = u32::MAX;

/// The rounding of a dot product of a unit normal with a point, less an offset, relative to the
/// points' scale, with what a pencil combination adds: about `(2d + 6)` unit roundoffs, here
/// with a margin for every d up to [`MAX_DIM`].
const ROUNDING: f64 = 32.0 * f64::EPSILON;

/// From this many facets the slots of dead ones are reused ([`Polytope::push_facet`]); a
/// smaller complex stays in the first caches anyway.
const REUSE_FROM: usize = 1024;

/// How often one insertion may grow its visible region to restore local convexity.
const MAX_REGROW: usize = 64;

/// `v / |v|` and `|v|`; `None` when the norm is zero or not finite.
#[inline]
fn unit<const D: usize>(mut v: [f64; D]) -> Option<([f64; D], f64)> {
    let len = dot_fixed(&v, &v).sqrt();
    if !(len.is_finite() && len > 0.0) {
        return None;
    }
    v.iter_mut().for_each(|x| *x /= len);
    Some((v, len))
}

/// One facet of the inner polytope. Its fields are kept together (rather than in parallel
/// vectors) because the visible-region search reads a neighbour's stamps and hyperplane at once,
/// and a new facet is one push.
#[derive(Debug, Clone, Copy)]
struct Facet<const D: usize> {
    /// Outer unit normal.
    normal: [f64; D],
    offset: f64,
    /// A bound on `|normal·x - offset|` over the facet's vertices x, the error of its
    /// hyperplane (at most `Polytope::flat` and the rounding).
    residual: f64,
    /// `distance(f, p)` of the point being inserted, valid while `seen` is the current epoch:
    /// the visible-region search computes it once and the cone facets reuse it.
    dist: f64,
    /// Epoch stamps of the current insertion's search.
    seen: u32,
    visible: u32,
    verts: [u32; D],
    /// `nbrs[s]` is the facet across the ridge opposite vertex slot `s`.
    nbrs: [u32; D],
    /// For a visible facet's horizon slot: the new facet coned over that ridge.
    cone_of: [u32; D],
    /// How many facets have held this slot before this one (queue entries of earlier ones
    /// are stale).
    generation: u32,
    alive: bool,
}

/// The inner polytope: a simplicial complex of facets over support points. Facet `f` has
/// vertices `facets[f].verts`; `facets[f].nbrs[s]` is the facet across the ridge opposite
/// vertex slot `s`.
struct Polytope<'b, const D: usize> {
    eps: f64,
    /// Facets are queued by `offset / h_B(normal)` (the offset itself for the Euclidean ball).
    ball: BallNorm<'b>,
    /// The ball's rows when it is an ellipsoid, for those keys.
    shape: Option<ShapeRows<D>>,
    /// How far a facet's vertices may lie off its hyperplane: 1e-3 eps, or the flatness the
    /// options ask for, but not below the rounding of the plane computation at the points' scale.
    flat: f64,
    /// A bound on the rounding of a dot product with a point of the set, and of a pencil
    /// combination, per unit weight: `ROUNDING · scale`.
    rounding: f64,
    /// An interior point (the initial simplex's centroid) that orients every facet.
    center: [f64; D],
    pts: Vec<[f64; D]>,
    facets: Vec<Facet<D>>,
    /// [`Self::n_facets`].
    made: usize,
    epoch: u32,
    heap: BinaryHeap<Entry>,
    /// Slots of dead facets, the latest last: new facets take them.
    free: Vec<u32>,
    /// The slots of `free` the current insertion attempt has taken, for its rollback.
    taken: Vec<u32>,
    // Scratch space, kept to avoid allocation per insertion.
    stack: Vec<u32>,
    visible_list: Vec<u32>,
    /// The new facets of the current insertion.
    created: Vec<Cone>,
}

/// The polytope's buffers, kept per thread between expansions: a batch scores millions of small
/// grasps, and allocating and growing them anew each time took a tenth of a 4 × 8 grasp's time.
struct Buffers<const D: usize> {
    pts: Vec<[f64; D]>,
    facets: Vec<Facet<D>>,
    heap: BinaryHeap<Entry>,
    free: Vec<u32>,
    taken: Vec<u32>,
    stack: Vec<u32>,
    visible_list: Vec<u32>,
    created: Vec<Cone>,
}

thread_local! {
    /// Spare [`Buffers`] of any dimension (at most [`Buffers::SPARE`]).
    static SPARE_BUFFERS: RefCell<Vec<Box<dyn Any>>> = const { RefCell::new(Vec::new()) };
}

impl<const D: usize> Buffers<D> {
    /// Buffers are kept only up to this many facets' capacity (about 1.4 MB in 6-d), so that
    /// one large expansion does not pin its memory to the thread.
    const KEEP_FACETS: usize = 1 << 13;
    const SPARE: usize = 4;

    /// Empty buffers: this thread's spare ones, or new ones.
    fn take() -> Self {
        let spare = SPARE_BUFFERS
            .try_with(|cell| {
                let mut list = cell.try_borrow_mut().ok()?;
                let i = list.iter().position(|b| b.is::<Self>())?;
                list.swap_remove(i).downcast::<Self>().ok()
            })
            .ok()
            .flatten();
        match spare {
            Some(b) => *b,
            None => Buffers {
                pts: Vec::with_capacity(64),
                facets: Vec::with_capacity(64 * D),
                heap: BinaryHeap::with_capacity(64 * D),
                free: Vec::with_capacity(64),
                taken: Vec::with_capacity(64),
                stack: Vec::with_capacity(64),
                visible_list: Vec::with_capacity(64),
                created: Vec::with_capacity(128),
            },
        }
    }

    /// Cleared, back to this thread's spares (unless they grew too large or there are enough).
    fn give_back(mut self) {
        if self.facets.capacity() > Self::KEEP_FACETS {
            return;
        }
        self.pts.clear();
        self.facets.clear();
        self.heap.clear();
        self.free.clear();
        self.taken.clear();
        self.stack.clear();
        self.visible_list.clear();
        self.created.clear();
        let _ = SPARE_BUFFERS.try_with(|cell| {
            if let Ok(mut list) = cell.try_borrow_mut() {
                if list.len() < Self::SPARE {
                    list.push(Box::new(self));
                }
            }
        });
    }
}

impl<const D: usize> Drop for Polytope<'_, D> {
    fn drop(&mut self) {
        Buffers {
            pts: std::mem::take(&mut self.pts),
            facets: std::mem::take(&mut self.facets),
            heap: std::mem::take(&mut self.heap),
            free: std::mem::take(&mut self.free),
            taken: std::mem::take(&mut self.taken),
            stack: std::mem::take(&mut self.stack),
            visible_list: std::mem::take(&mut self.visible_list),
            created: std::mem::take(&mut self.created),
        }
        .give_back();
    }
}

/// A new facet of an insertion: the cone from the new point over the horizon ridge opposite
/// slot `slot` of the visible facet `visible`, whose kept neighbour `kept` has `visible` in its
/// slot `back`. The new facet has the visible facet's vertices with the new point in `slot`.
#[derive(Debug, Clone, Copy)]
struct Cone {
    id: u32,
    visible: u32,
    slot: usize,
    kept: u32,
    back: usize,
    /// Bit `s` set when slot `s` of the visible facet is on the horizon.
    horizon: u16,
}

/// The slot of `x` in `ids`, without branching on the data: which slot it is is unpredictable
/// (the walks of [`Polytope::link_by_walks`] ask twice a step). `ids` holds `x` at most once in
/// a consistent complex; should it hold it twice, the slots' bits are or-ed, and the answer is
/// `None` or one of them, never an index out of bounds.
#[inline]
fn position<const D: usize>(ids: &[u32; D], x: u32) -> Option<usize> {
    let k = (0..D).fold(0, |acc, k| {
        acc | (k & ((ids[k] == x) as usize).wrapping_neg())
    });
    (ids.get(k) == Some(&x)).then_some(k)
}

impl<'b, const D: usize> Polytope<'b, D> {
    /// The simplex on D + 1 points (row-major), its facets flat to `(1e-3 eps).max(flat)` at
    /// least; `None` if a facet or the simplex is degenerate.
    fn new(simplex: &[f64], eps: f64, flat: f64, scale: f64, ball: BallNorm<'b>) -> Option<Self> {
        let Buffers {
            mut pts,
            facets,
            heap,
            free,
            taken,
            stack,
            visible_list,
            created,
        } = Buffers::take();
        let mut center = [0.0; D];
        for p in simplex.chunks_exact(D) {
            let mut q = [0.0; D];
            q.copy_from_slice(p);
            for k in 0..D {
                center[k] += q[k] / (D + 1) as f64;
            }
            pts.push(q);
        }
        let size = pts.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
        let mut poly = Polytope {
            eps,
            ball,
            shape: ShapeRows::of(ball),
            flat: (1e-3 * eps).max(flat).max(1e-14 * size),
            rounding: ROUNDING * size.max(scale),
            center,
            pts,
            facets,
            made: D + 1,
            epoch: 0,
            heap,
            free,
            taken,
            stack,
            visible_list,
            created,
        };
        // The barycentric coordinates of the simplex: with rows m_k = p_k − p_0, λ_k(x) is
        // column k of M⁻¹ dotted with x − p_0, so the facet opposite p_k (λ_k = 0) is normal to
        // that column and the facet opposite p_0 to their sum. One inverse for all the facets;
        // `append` checks each against its vertices, elimination takes over where it fails.
        let p0 = poly.pts[0];
        let mut rows: [[f64; D]; D] =
            std::array::from_fn(|k| std::array::from_fn(|j| poly.pts[k + 1][j] - p0[j]));
        let mut inv = [[0.0; D]; D];
        let barycentric =
            inverse_into::<D>(rows.as_flattened_mut(), inv.as_flattened_mut(), D).then_some(inv);
        // Facet k omits vertex k; across the ridge opposite vertex m lies facet m.
        for k in 0..=D as u32 {
            let mut vs = [0u32; D];
            let mut s = 0;
            for v in 0..=D as u32 {
                if v != k {
                    vs[s] = v;
                    s += 1;
                }
            }
            let normal = barycentric.as_ref().and_then(|inv| {
                unit(std::array::from_fn(|j| match k {
                    0 => inv[j].iter().sum(),
                    _ => inv[j][k as usize - 1],
                }))
            });
            let id = match normal.and_then(|(n, _)| poly.append(&vs, &n)) {
                Some(id) => id,
                None => poly.add_facet(&vs)?,
            };
            // A facet on repeated or collinear points fits any plane through them; its
            // vertex then fails to stand off the opposite facet's.
            let apex = poly.pts[k as usize];
            if poly.distance(id, &apex) >= -poly.flat {
                return None;
            }
            poly.facets[id as usize].nbrs = vs;
        }
        for k in 0..=D as u32 {
            poly.push(k);
        }
        Some(poly)
    }

    /// [`ExpandOptions::ties_below`]: past the final facet, whose key was `lower`, the facets
    /// whose keys are within `within` (a distance) of it, plus their own plane errors, in
    /// order. A final one's normal is a tie; another's support point is inserted, and the
    /// facets it makes are queued in turn. `best` is the smallest support ratio, as in the
    /// run. Ends on the first facet beyond, a failed insertion, a hull with all its points, or
    /// [`MAX_TIE_QUERIES`].
    fn ties(
        &mut self,
        oracle: &mut Oracle,
        best: &mut (f64, [f64; D]),
        lower: f64,
        within: f64,
        support_points: Option<usize>,
    ) -> Result<Vec<Vec<f64>>> {
        let mut ties = Vec::new();
        let mut point = [0.0; D];
        for _ in 0..MAX_TIE_QUERIES {
            let Some((key, g)) = self.pop() else {
                break;
            };
            let normal = *self.normal(g);
            let window = within + self.facets[g as usize].residual;
            if key > lower + self.ball.ratio(window, &normal) {
                break;
            }
            let h = oracle.support(&normal, &mut point)?;
            let ratio = self.ball.ratio(h, &normal);
            if ratio < best.0 {
                *best = (ratio, normal);
            }
            if h <= self.offset(g) + self.eps {
                ties.push(normal.to_vec());
                continue;
            }
            if support_points.is_some_and(|n| self.pts.len() >= n) {
                break;
            }
            let pi = self.add_point(&point);
            if !self.insert(pi, g, best.0) {
                break;
            }
        }
        Ok(ties)
    }

    /// The facets made so far (the initial simplex's and every committed insertion's), alive or
    /// dead: the work done, which [`ExpandOptions::max_facets`] bounds; the memory is less,
    /// dead facets' slots being reused.
    fn n_facets(&self) -> usize {
        self.made
    }

    fn normal(&self, f: u32) -> &[f64; D] {
        &self.facets[f as usize].normal
    }

    #[inline]
    fn distance(&self, f: u32, p: &[f64; D]) -> f64 {
        dot_fixed(&self.facets[f as usize].normal, p) - self.facets[f as usize].offset
    }

    fn push(&mut self, f: u32) {
        self.push_keyed(self.key(f), f);
    }

    fn push_keyed(&mut self, key: f64, f: u32) {
        self.heap
            .push(Entry::new(key, f, self.facets[f as usize].generation));
    }

    /// The facet's queue key: the largest r with `r·B` beneath it.
    #[inline]
    fn key(&self, f: u32) -> f64 {
        let Facet { offset, normal, .. } = &self.facets[f as usize];
        match (self.ball, &self.shape) {
            (BallNorm::Euclidean, _) => *offset,
            (_, Some(shape)) => ratio_to(*offset, shape.support(normal)),
            (ball, None) => ball.ratio(*offset, normal),
        }
    }

    fn offset(&self, f: u32) -> f64 {
        self.facets[f as usize].offset
    }

    /// The alive facet of smallest offset, removed from the queue.
    fn pop(&mut self) -> Option<(f64, u32)> {
        while let Some(e) = self.heap.pop() {
            let f = &self.facets[e.id() as usize];
            if f.alive && f.generation == e.generation() {
                return Some((e.offset(), e.id()));
            }
        }
        None
    }

    fn add_point(&mut self, p: &[f64]) -> u32 {
        let mut q = [0.0; D];
        q.copy_from_slice(p);
        self.pts.push(q);
        (self.pts.len() - 1) as u32
    }

    /// Appends a facet on `vs` with its oriented hyperplane by elimination; `None` when it is
    /// degenerate.
    fn add_facet(&mut self, vs: &[u32; D]) -> Option<u32> {
        let normal = self.plane(vs)?;
        self.append(vs, &normal)
    }

    /// Appends the facet `vs` coned from point `p` over the ridge shared by the visible facet `f`
    /// and the kept facet `g`. Its hyperplane contains the ridge, so it is in the pencil of f's
    /// and g's: with `a`, `b` the distances of p beyond f and g, `a·(n_g, o_g) − b·(n_f, o_f)`
    /// contains p as well. O(d) instead of an elimination.
    ///
    /// When p is not beyond g (`b <= 0`) the combination has non-negative weights, so it is
    /// outward, and its error on every vertex is bounded by the parents' residuals and the
    /// rounding: `(a·res_g + |b|·res_f + (a + |b|)·rounding) / len` (on the ridge the parents'
    /// errors combine; at p, the errors of a and b). A bound below `flat` is the check, with
    /// nothing recomputed; otherwise `append` measures the vertices' errors, and elimination
    /// takes over when cancellation spoilt the normal.
    ///
    /// `None` (g should join the visible region) for a sliver, p on the ridge's affine hull to
    /// within `flat` and not beneath g (p is then on both planes, and every plane of the pencil
    /// fits the vertices: the vertex checks cannot see that the normal is noise), or when no
    /// plane fits.
    fn add_cone_facet(&mut self, vs: &[u32; D], f: u32, g: u32) -> Option<u32> {
        // Both were seen by the visible-region search, which cached their distances.
        let (ff, fg) = (&self.facets[f as usize], &self.facets[g as usize]);
        let (a, b) = (ff.dist, fg.dist);
        let pencil: [f64; D] = std::array::from_fn(|k| a * fg.normal[k] - b * ff.normal[k]);
        // p's distance from the ridge's affine hull is len / sin(angle(n_f, n_g)) >= len.
        let unit_pencil = unit(pencil);
        let len = unit_pencil.map_or(0.0, |(_, len)| len);
        if len <= self.flat {
            let cos = dot_fixed(&ff.normal, &fg.normal);
            if len * len <= self.flat * self.flat * (1.0 - cos * cos) {
                // g joins the visible region unless p is beneath it: then only the vertices
                // can tell the plane, if anything can.
                return if b > -self.flat {
                    None
                } else {
                    self.add_facet(vs)
                };
            }
        }
        let Some((normal, len)) = unit_pencil else {
            return self.add_facet(vs);
        };
        if b <= 0.0 {
            let residual = (a * fg.residual - b * ff.residual + (a - b) * self.rounding) / len;
            let offset = (a * fg.offset - b * ff.offset) / len;
            if residual <= self.flat && offset - dot_fixed(&normal, &self.center) > 0.0 {
                return Some(self.push_facet(vs, normal, offset, residual));
            }
        }
        self.append(vs, &normal).or_else(|| self.add_facet(vs))
    }

    /// Appends a facet on `vs` with unit normal `normal` (either orientation) if the normal fits
    /// every vertex within a tight tolerance and the interior point lies strictly beneath.
    fn append(&mut self, vs: &[u32; D], normal: &[f64; D]) -> Option<u32> {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        let mut sum = 0.0;
        for &v in vs {
            let x = dot_fixed(normal, &self.pts[v as usize]);
            lo = lo.min(x);
            hi = hi.max(x);
            sum += x;
        }
        let spread = hi - lo;
        if spread.is_nan() || spread > self.flat {
            return None;
        }
        let mut offset = sum / D as f64;
        let residual = (hi - offset).max(offset - lo) + self.rounding;
        let mut inner = dot_fixed(normal, &self.center);
        let sign = if offset < inner { -1.0 } else { 1.0 };
        offset *= sign;
        inner *= sign;
        let depth = offset - inner;
        if depth.is_nan() || depth <= 0.0 {
            return None;
        }
        let mut oriented = *normal;
        for x in oriented.iter_mut() {
            *x *= sign;
        }
        Some(self.push_facet(vs, oriented, offset, residual))
    }

    /// Adds the facet on `vs` with outer unit normal `normal`, offset and plane error, in the
    /// slot of the facet that died last if there is one (from [`REUSE_FROM`] facets): the
    /// complex then takes about the memory of its alive facets (appended, the facets of
    /// 20 × 16 spread over three times the alive ones' 4.5 MB).
    #[inline(always)]
    fn push_facet(&mut self, vs: &[u32; D], normal: [f64; D], offset: f64, residual: f64) -> u32 {
        let facet = Facet {
            normal,
            offset,
            residual,
            dist: 0.0,
            seen: 0,
            visible: 0,
            verts: *vs,
            nbrs: [NONE; D],
            cone_of: [NONE; D],
            generation: 0,
            alive: true,
        };
        match self.free.pop() {
            Some(slot) => {
                let generation = self.facets[slot as usize].generation.wrapping_add(1);
                self.facets[slot as usize] = Facet {
                    generation,
                    ..facet
                };
                self.taken.push(slot);
                slot
            }
            None => {
                self.facets.push(facet);
                (self.facets.len() - 1) as u32
            }
        }
    }

    /// Unit normal of the hyperplane through the points `vs`, by elimination with full pivoting
    /// on their differences; `None` when they are affinely dependent.
    fn plane(&self, vs: &[u32; D]) -> Option<[f64; D]> {
        let rows = D - 1;
        let p0 = &self.pts[vs[0] as usize];
        let mut m = [[0.0; D]; D];
        for i in 0..rows {
            let pi = &self.pts[vs[i + 1] as usize];
            for j in 0..D {
                m[i][j] = pi[j] - p0[j];
            }
        }
        let mut perm = [0usize; D];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = i;
        }
        let tiny = 1e-4 * self.eps;
        for k in 0..rows {
            let (mut pr, mut pc, mut best) = (k, k, 0.0);
            for (i, row) in m.iter().enumerate().take(rows).skip(k) {
                for (j, &c) in perm.iter().enumerate().skip(k) {
                    let a = row[c].abs();
                    if a > best {
                        best = a;
                        pr = i;
                        pc = j;
                    }
                }
            }
            if best <= tiny {
                return None;
            }
            m.swap(k, pr);
            perm.swap(k, pc);
            let pivot_row = m[k];
            let piv = pivot_row[perm[k]];
            for row in m.iter_mut().take(rows).skip(k + 1) {
                let f = row[perm[k]] / piv;
                if f != 0.0 {
                    for &c in &perm[k..] {
                        row[c] -= f * pivot_row[c];
                    }
                }
            }
        }
        let mut out = [0.0; D];
        out[perm[D - 1]] = 1.0;
        for k in (0..rows).rev() {
            let mut s = 0.0;
            for &c in &perm[k + 1..] {
                s += m[k][c] * out[c];
            }
            out[perm[k]] = -s / m[k][perm[k]];
        }
        unit(out).map(|(n, _)| n)
    }

    #[inline]
    fn slot_of(&self, f: u32, v: u32) -> Option<usize> {
        position(&self.facets[f as usize].verts, v)
    }

    #[inline]
    fn slot_towards(&self, f: u32, g: u32) -> Option<usize> {
        position(&self.facets[f as usize].nbrs, g)
    }

    /// Beneath–beyond insertion of point `pi`, which lies beyond facet `start` by more than eps.
    /// Returns false (and leaves the polytope unchanged) when a consistency check fails.
    /// New facets with offsets above `upper` (an upper bound of r) are not queued: the popped
    /// offset never exceeds r, so they could never be popped.
    fn insert(&mut self, pi: u32, start: u32, upper: f64) -> bool {
        let base = self.facets.len();
        let ok = self.try_insert(pi, start, base, upper);
        if !ok {
            self.rollback(base);
        }
        ok
    }

    /// Undoes an insertion attempt: the facets appended from `base` go, the dead slots it took
    /// are dead again.
    fn rollback(&mut self, base: usize) {
        self.facets.truncate(base);
        while let Some(slot) = self.taken.pop() {
            self.facets[slot as usize].alive = false;
            self.free.push(slot);
        }
    }

    fn try_insert(&mut self, pi: u32, start: u32, base: usize, upper: f64) -> bool {
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            for f in self.facets.iter_mut() {
                f.seen = 0;
                f.visible = 0;
            }
            self.epoch = 1;
        }
        let ep = self.epoch;
        let p = self.pts[pi as usize];

        // The visible region: facets p is strictly beyond, connected to `start`.
        let mut stack = std::mem::take(&mut self.stack);
        let mut visible = std::mem::take(&mut self.visible_list);
        stack.clear();
        visible.clear();
        self.facets[start as usize].seen = ep;
        self.facets[start as usize].visible = ep;
        self.facets[start as usize].dist = self.distance(start, &p);
        stack.push(start);
        let mut created = std::mem::take(&mut self.created);
        let mut ok = false;
        // A kept facet that p lies within eps of can make the cone over their ridge reflex, or a
        // sliver (p on the ridge's affine hull, when p is on the plane of a facet that joined):
        // such facets join the visible region, all those of a pass at once, and the horizon is
        // rebuilt.
        for _attempt in 0..=MAX_REGROW {
            while let Some(f) = stack.pop() {
                visible.push(f);
                for g in self.facets[f as usize].nbrs {
                    let fg = &mut self.facets[g as usize];
                    if fg.seen != ep {
                        fg.seen = ep;
                        fg.dist = dot_fixed(&fg.normal, &p) - fg.offset;
                        if fg.dist > self.eps {
                            fg.visible = ep;
                            stack.push(g);
                        }
                    }
                }
            }
            self.rollback(base);
            created.clear();
            // Kept facets that must join the visible region: all those of one pass at once.
            let mut regrow = false;
            let mut fatal = false;
            'horizon: for &f in &visible {
                let nbrs = self.facets[f as usize].nbrs;
                let mut horizon = 0u16;
                for (i, &g) in nbrs.iter().enumerate() {
                    if self.facets[g as usize].visible != ep {
                        horizon |= 1 << i;
                    }
                }
                let mut rest = horizon;
                while rest != 0 {
                    let i = rest.trailing_zeros() as usize;
                    rest &= rest - 1;
                    let g = nbrs[i];
                    if self.facets[g as usize].visible == ep {
                        continue; // joined in this pass
                    }
                    let mut vs = self.facets[f as usize].verts;
                    vs[i] = pi;
                    if let Some(id) = self.add_cone_facet(&vs, f, g) {
                        // Local convexity: the far vertex of the kept neighbour is beneath the cone.
                        let Some(back) = self.slot_towards(g, f) else {
                            fatal = true;
                            break 'horizon;
                        };
                        let q = self.facets[g as usize].verts[back];
                        if self.distance(id, &self.pts[q as usize]) <= self.eps {
                            self.facets[id as usize].nbrs[i] = g;
                            self.facets[f as usize].cone_of[i] = id;
                            created.push(Cone {
                                id,
                                visible: f,
                                slot: i,
                                kept: g,
                                back,
                                horizon,
                            });
                            continue;
                        }
                    }
                    // A sliver or a reflex cone. g joins when p is not beneath it beyond the
                    // rounding (a facet p is beneath cannot be removed: its far vertex would
                    // end up beyond the new cones); otherwise the complex is not convex there.
                    if self.facets[g as usize].dist <= -self.flat {
                        fatal = true;
                        break 'horizon;
                    }
                    self.facets[g as usize].visible = ep;
                    stack.push(g);
                    regrow = true;
                }
            }
            ok = !(fatal || regrow);
            if !regrow || fatal {
                break;
            }
        }
        self.stack = stack;

        // Adjacency among the new facets, consistent by construction: every link is made both
        // ways at once, and every horizon ridge's back slot was found above.
        ok = ok && self.link_by_walks(&created, ep, visible.len() + 2);
        debug_assert!(!ok || self.consistent(&created));
        #[cfg(test)]
        if ok {
            for c in &created {
                let fc = &self.facets[c.id as usize];
                for (j, &m) in fc.nbrs.iter().enumerate() {
                    // The facet across each ridge holds the ridge's vertices, and is not this one.
                    let other = &self.facets[m as usize].verts;
                    assert!(m != c.id, "a facet is its own neighbour");
                    assert!(
                        (0..D)
                            .filter(|&k| k != j)
                            .all(|k| other.contains(&fc.verts[k])),
                        "the neighbour across a ridge does not hold it"
                    );
                }
                // The plane error a facet carries (bounded, not measured, for most cones)
                // bounds the measured one.
                for &v in &fc.verts {
                    let err = (dot_fixed(&fc.normal, &self.pts[v as usize]) - fc.offset).abs();
                    assert!(err <= fc.residual, "{err} > {}", fc.residual);
                }
            }
        }
        if ok {
            for c in &created {
                self.facets[c.kept as usize].nbrs[c.back] = c.id;
            }
            self.taken.clear();
            self.made += created.len();
            let reuse = self.facets.len() >= REUSE_FROM;
            for &f in &visible {
                self.facets[f as usize].alive = false;
                if reuse {
                    self.free.push(f);
                }
            }
            for c in &created {
                let key = self.key(c.id);
                if key <= upper + self.eps {
                    self.push_keyed(key, c.id);
                }
            }
        }
        self.visible_list = visible;
        self.created = created;
        ok
    }

    /// Adjacency among the new facets, each pair linked both ways at once. Each new facet's ridge
    /// through the new point holds a codimension-2 face of the visible region's boundary; the
    /// new facet across it is the cone at the other end of the visible facets around that face:
    /// the cone over another horizon slot of the same visible facet when there are none between
    /// (no walk), else the end of a walk through them ([`Self::walk`]). A pinched horizon (the
    /// visible facets around one face in several arcs) is paired arc by arc. False (with `nbrs`
    /// partly written; the insertion is undone) when a walk fails or would link a ridge a second
    /// time, which only an inconsistent complex can make.
    ///
    /// Two earlier versions paired the ridges through a hash table keyed by their vertex ids
    /// (all ridges, one session; the non-trivial ones, the next): the walk is shorter than
    /// hashing, once its two slot searches do not branch ([`position`]).
    fn link_by_walks(&mut self, created: &[Cone], ep: u32, limit: usize) -> bool {
        for &Cone {
            id,
            visible: f,
            slot: i,
            horizon,
            ..
        } in created
        {
            // Slot masks instead of branches per slot, which mispredict: the horizon slots
            // were all seen by this attempt's horizon loop; a walk links both of its ends, so
            // the slots still unlinked (a walk of this facet links other facets only) need one.
            let mut unlinked = 0u32;
            let cones = self.facets[f as usize].cone_of;
            let fc = &mut self.facets[id as usize];
            for (j, (nbr, cone)) in fc.nbrs.iter_mut().zip(cones).enumerate() {
                let across = horizon & (1 << j) != 0 && j != i;
                *nbr = std::hint::select_unpredictable(across, cone, *nbr);
                unlinked |= u32::from(*nbr == NONE) << j;
            }
            while unlinked != 0 {
                let j = unlinked.trailing_zeros() as usize;
                unlinked &= unlinked - 1;
                let Some((m, back)) = self.walk(f, i, j, ep, limit) else {
                    return false;
                };
                let theirs = &mut self.facets[m as usize].nbrs[back];
                if *theirs != NONE {
                    return false;
                }
                *theirs = id;
                self.facets[id as usize].nbrs[j] = m;
            }
        }
        true
    }

    /// The new facet across the ridge opposite slot `j` of the cone over slot `i` of the visible
    /// facet `f`, and its slot of that ridge: a walk around the codimension-2 face
    /// `verts(f) \ {v_i, v_j}` through visible facets until a horizon ridge, at most `limit`
    /// steps.
    fn walk(&self, f: u32, i: usize, j: usize, ep: u32, limit: usize) -> Option<(u32, usize)> {
        let mut cur = f;
        // `cur` holds the codimension-2 face and two more vertices: it is left across the
        // ridge opposite slot `exit`; the other one, `kept`, is in slot `kept_slot`.
        let mut exit = j;
        let mut kept_slot = i;
        for _ in 0..limit {
            let next = self.facets[cur as usize].nbrs[exit];
            if self.facets[next as usize].visible != ep {
                let m = self.facets[cur as usize].cone_of[exit];
                return (m != NONE).then_some((m, kept_slot));
            }
            let kept = self.facets[cur as usize].verts[kept_slot];
            let back = self.slot_towards(next, cur)?;
            exit = self.slot_of(next, kept)?;
            kept_slot = back;
            cur = next;
        }
        None
    }

    /// Whether every neighbour of every new facet has it as a neighbour in turn (the kept facet
    /// across the horizon ridge still has the visible facet there, to be replaced on commit).
    fn consistent(&self, created: &[Cone]) -> bool {
        created.iter().all(|c| {
            (0..D).all(|j| {
                let m = self.facets[c.id as usize].nbrs[j];
                let back = if j == c.slot { c.visible } else { c.id };
                self.slot_towards(m, back).is_some()
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support::PointHull;

    /// A slot search in ids that hold the value twice (only an inconsistent complex has them)
    /// answers one of its slots or `None`; it indexed out of bounds before (an exact-cone grasp
    /// hit it from Python as an internal error).
    #[test]
    fn position_of_a_repeated_id_stays_in_bounds() {
        assert_eq!(position(&[4, 7, 9, 1, 2, 3], 9), Some(2));
        assert_eq!(position(&[4, 7, 9, 1, 2, 3], 5), None);
        for (ids, x) in [
            ([0, 1, 2, 5, 5, 6], 5),
            ([9, 9, 1, 2, 3, 4], 9),
            ([1, 2, 3, 8, 0, 8], 8),
        ] {
            if let Some(k) = position(&ids, x) {
                assert_eq!(ids[k], x);
            }
        }
    }

    proptest::proptest! {
        /// An ellipsoid's queue key, from its non-zero rows at a fixed dimension, is
        /// [`BallNorm::support`]'s value to the bit, zero rows (a section's) or not.
        #[test]
        fn shape_rows_support_is_the_balls(
            raw in proptest::collection::vec(-2.0f64..2.0, 36),
            zero in proptest::collection::vec(proptest::bool::ANY, 6),
            u in proptest::collection::vec(-1.0f64..1.0, 6),
        ) {
            let a: Vec<f64> = raw
                .chunks_exact(6)
                .zip(&zero)
                .flat_map(|(row, &z)| row.iter().map(move |&x| if z { 0.0 } else { x }))
                .collect();
            let ball = BallNorm::Shape(&a);
            let rows = ShapeRows::<6>::of(ball).unwrap();
            let u: [f64; 6] = std::array::from_fn(|k| u[k]);
            proptest::prop_assert_eq!(rows.support(&u).to_bits(), ball.support(&u).to_bits());
        }
    }

    /// The packed queue key orders as the offsets' `total_cmp`, then the ids, then the
    /// generations, reversed (the max-heap pops the smallest), and gives all three back.
    #[test]
    fn queue_entries_order_by_offset_id_and_generation() {
        let offsets = [
            f64::NEG_INFINITY,
            -3.5,
            -1e-300,
            -0.0,
            0.0,
            5e-324,
            1e-12,
            0.25,
            2.0,
            1e300,
            f64::INFINITY,
        ];
        for (a, &x) in offsets.iter().enumerate() {
            for (b, &y) in offsets.iter().enumerate() {
                for (i, j, g, h) in [
                    (0, 0, 0, 5),
                    (1, 7, 3, 0),
                    (7, 1, 0, 0),
                    (NONE - 1, 3, NONE, 9),
                ] {
                    let (e, f) = (Entry::new(x, i, g), Entry::new(y, j, h));
                    let expected = (a, i, g).cmp(&(b, j, h)).reverse();
                    assert_eq!(e.cmp(&f), expected, "({x}, {i}, {g}) vs ({y}, {j}, {h})");
                    let back = (e.offset().to_bits(), e.id(), e.generation());
                    assert_eq!(back, (x.to_bits(), i, g));
                }
            }
        }
    }

    /// Seven generators in R³, one 1e-9 off the plane z = 0: the zonotope's nearest facet is
    /// z = h(e_z) = 1/8 + 1e-9 (exact enumeration). The run at the zonotope's tolerance (1e-11
    /// of its summed norms, 4.2e-10) closes its bracket on a facet 3.1e-10 wide and 2.3e-10
    /// high; the refining run finds the facet.
    #[test]
    fn a_thin_bracket_is_refined() {
        let w = [
            [4.0, 0.0, 0.125],
            [0.0, -4.0, 0.0],
            [-4.0, -4.0, -4.0],
            [-4.0, -4.0, -4.0],
            [-4.0, -4.0, 0.0],
            [-4.0, 1.0, 1e-9],
            [-4.0, -4.0, -4.0],
        ]
        .concat();
        let zonotope = crate::support::Zonotope::new(&w, &[], 3);
        let exact = 0.125 + 1e-9;
        let run = |refine: bool| {
            let opts = ExpandOptions {
                side: tol::SUMMED_SIDE,
                flatness: 1e-3 * tol::SIDE,
                refine,
                ..ExpandOptions::default()
            };
            residual_radius(&zonotope, &opts).unwrap()
        };
        let coarse = run(false);
        assert!(coarse.exact && coarse.upper - exact > 1e-10, "{coarse:?}");
        let fine = run(true);
        assert!(
            fine.exact && (fine.upper - exact).abs() <= 1e-15,
            "{fine:?}"
        );
        assert!(fine.lower <= exact && exact <= fine.upper + 1e-16);
    }

    #[test]
    fn cross_polytope() {
        for d in 1..=6 {
            let pts = crate::fixtures::cross_polytope(d);
            let e = residual_radius(&PointHull::new(&pts, d), &ExpandOptions::default()).unwrap();
            assert!(e.exact, "d={d}");
            assert!(
                (e.upper - 1.0 / (d as f64).sqrt()).abs() < 1e-12,
                "d={d}: {e:?}"
            );
        }
    }

    /// Friction-cone grasps, whose cone edges are coplanar, through the checks that the unit
    /// tests add to every insertion (neighbours hold their ridges, plane errors within their
    /// bounds), with and without the outside probe's start; the radius agrees with the brute
    /// force's hyperplanes.
    #[test]
    fn friction_grasps_pass_the_insertion_checks() {
        let mut seed = 7u64;
        let mut unit = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for (m, edges) in [(3, 4), (3, 8), (4, 6)] {
            for _ in 0..12 {
                let mut pts = Vec::new();
                for _ in 0..m {
                    let p = [unit(), unit(), unit()];
                    let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
                    pts.extend(p.iter().map(|x| x / n));
                }
                let nrm: Vec<f64> = pts.iter().map(|x| -x).collect();
                let model = crate::ContactModel::Friction { mu: 0.5, edges };
                let g = crate::contact_wrenches(&pts, &nrm, 3, model, &[0.0; 3], 1.0).unwrap();
                let (hull, _) = g.system.hull_points();
                let set = PointHull::new(&hull, 6);
                let reference = brute_hyperplanes(&hull, 6)
                    .iter()
                    .map(|h| h.1)
                    .fold(f64::INFINITY, f64::min);
                for probe_outside in [false, true] {
                    let opts = ExpandOptions {
                        probe_outside,
                        ..ExpandOptions::default()
                    };
                    let e = residual_radius(&set, &opts).unwrap();
                    assert!(e.exact);
                    assert!(
                        (e.upper - reference.max(0.0)).abs() < 1e-9,
                        "{e:?} {reference}"
                    );
                }
            }
        }
    }

    #[test]
    fn shifted_square_is_outside() {
        let pts = [1.0, 1.0, 1.0, -1.0, 3.0, 1.0, 3.0, -1.0];
        let e = residual_radius(&PointHull::new(&pts, 2), &ExpandOptions::default()).unwrap();
        assert_eq!(e.upper, 0.0);
        assert!((e.signed + 1.0).abs() < 1e-12);
    }

    /// Outward hyperplanes `(unit normal, offset)` of the facets of conv(pts), by trying every
    /// d-subset (the reference enumeration of 7.1).
    fn brute_hyperplanes(pts: &[f64], d: usize) -> Vec<(Vec<f64>, f64)> {
        let n = pts.len() / d;
        let mut out: Vec<(Vec<f64>, f64)> = Vec::new();
        let mut idx: Vec<usize> = (0..d).collect();
        loop {
            if let Some(h) = outward(pts, d, &idx) {
                if !out.iter().any(|g| same(g, &h)) {
                    out.push(h);
                }
            }
            if !crate::brute::next_subset(&mut idx, n) {
                break;
            }
        }
        out
    }

    /// The supporting hyperplane through the listed points with every point on its inner side.
    fn outward(pts: &[f64], d: usize, idx: &[usize]) -> Option<(Vec<f64>, f64)> {
        let rows: Vec<&[f64]> = idx.iter().map(|&i| &pts[i * d..(i + 1) * d]).collect();
        let mut u = crate::linalg::hyperplane_normal(&rows, d, 1.0)?;
        let mut c = dot(&u, rows[0]);
        let (lo, hi) = pts
            .chunks_exact(d)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                let v = dot(&u, p) - c;
                (l.min(v), h.max(v))
            });
        if hi <= 1e-9 {
        } else if lo >= -1e-9 {
            u.iter_mut().for_each(|x| *x = -*x);
            c = -c;
        } else {
            return None;
        }
        Some((u, c))
    }

    fn same(a: &(Vec<f64>, f64), b: &(Vec<f64>, f64)) -> bool {
        (a.1 - b.1).abs() < 1e-7 && a.0.iter().zip(&b.0).all(|(x, y)| (x - y).abs() < 1e-7)
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]
        /// Every facet of `hull_facets` supports the hull, every ridge is shared by exactly two
        /// facets (a closed triangulated boundary), and the facet hyperplanes are exactly those
        /// of the brute-force enumeration — on integer grids (coplanar, repeated points) and
        /// generic points alike.
        #[test]
        fn hull_facets_match_the_enumeration(
            d in 2usize..=4,
            grid in proptest::bool::ANY,
            raw in proptest::collection::vec(-1.0f64..1.0, 8 * 4..=14 * 4),
        ) {
            let n = raw.len() / 4;
            let pts: Vec<f64> = raw
                .chunks_exact(4)
                .take(n)
                .flat_map(|r| r[..d].to_vec())
                .map(|x| if grid { (2.0 * x).round() } else { x })
                .collect();
            let Some(facets) = hull_facets(&pts, d, 100_000).unwrap() else {
                // flat: the differences to the first point do not span R^d
                let diffs: Vec<f64> = pts.chunks_exact(d).flat_map(|p| (0..d).map(move |k| p[k])).zip(pts[..d].iter().cycle()).map(|(x, y)| x - y).collect();
                let sv = crate::linalg::singular_values(&diffs, pts.len() / d, d);
                proptest::prop_assert!(sv.iter().copied().fold(f64::INFINITY, f64::min) < 1e-9);
                return Ok(());
            };
            let mut planes: Vec<(Vec<f64>, f64)> = Vec::new();
            let mut ridges: std::collections::HashMap<Vec<usize>, usize> = Default::default();
            for f in &facets {
                let h = outward(&pts, d, f);
                proptest::prop_assert!(h.is_some(), "facet {f:?} does not support the hull");
                let h = h.unwrap();
                if !planes.iter().any(|g| same(g, &h)) {
                    planes.push(h);
                }
                for skip in 0..d {
                    let mut r: Vec<usize> = f.iter().enumerate().filter(|&(k, _)| k != skip).map(|(_, &v)| v).collect();
                    r.sort_unstable();
                    *ridges.entry(r).or_default() += 1;
                }
            }
            proptest::prop_assert!(ridges.values().all(|&c| c == 2));
            let brute = brute_hyperplanes(&pts, d);
            proptest::prop_assert_eq!(planes.len(), brute.len());
            proptest::prop_assert!(brute.iter().all(|h| planes.iter().any(|g| same(g, h))));
        }
    }

    /// A set a few eps thick (20 Gaussian points in R⁶ scaled by ~600, the last coordinate
    /// ~1e-6: 3e-9 of the scale): from Wolfe's corral the complex lost convexity to rounding,
    /// and the expansion re-inserted two points it had removed, one for the other, until its
    /// query cap (100 000, bracket (5.5e-7, 8.7e-7)). The cycle ends the run, and the retries
    /// (4 and 16 eps, then eps / 100) close it on the radius of exact rational arithmetic.
    #[test]
    fn a_run_that_would_cycle_is_retried() {
        #[rustfmt::skip]
        let w = [
            715.3229856848194, 843.7844343904208, -148.19343586594923, 3.8543912154683615, 396.5190522984064, -1.7410554979455473e-06,
            -109.50713805913566, 23.8637401625841, -105.00285476013462, -39.47548069353389, -971.4165152198601, 1.1457059236533234e-06,
            126.16669499937657, -724.0189292203468, 872.7572280069948, -88.37675129390418, -1020.5076549703006, 1.9275520685914405e-06,
            542.2924330443093, 17.001110179458934, -276.4987424581991, 346.02939005942295, 101.37748230913137, 8.177044370253189e-07,
            -213.64265570821266, -179.8065424116731, -257.50647956118684, -359.4127633178085, 1020.2489257969121, -1.138488260423234e-06,
            -254.49829871560132, -438.2409028905763, 1083.4875125983258, 693.8511649814643, 705.4547274481656, 1.7186566748037874e-06,
            -462.725260897138, 811.5389475032143, 842.3540814307632, -548.0175118527324, 77.50799667489038, 2.7811544547933044e-07,
            -415.48494265827355, 506.9719760924949, 884.1431204965859, 556.3271248969263, -1593.171675299555, -1.5516788301389375e-06,
            141.9445948347472, -143.03119544529693, 259.5033057263205, 972.1073665746261, -313.95603310352055, -1.73863627969305e-06,
            1128.657877082405, 1375.6712508998014, 1276.5009830630388, 55.51068458691109, -747.297376194521, -2.997563048422849e-07,
            -270.8195668276609, 892.0374633971011, -21.36386108552534, -436.47102564772, -318.1518691183912, -2.4592427998548194e-07,
            803.4954641793134, -29.979925004710402, -672.7207974263866, -111.54062142659284, -758.1624524278033, -2.919006773548184e-07,
            418.4559022408486, 1074.4258868759705, -900.8003318100222, -399.0715241185555, 589.9070172144307, -7.064489118151213e-08,
            -66.49769064107359, 955.0192510149694, 1201.7984163146389, -436.2568097428975, 362.25429394113746, 1.5162355719380428e-06,
            334.44691274120703, 1091.3465907930288, 74.14058376035888, 390.2133906406256, -907.9692913128735, -2.3902726473979033e-06,
            -293.5305113453065, -415.01051464258825, 97.96845178033787, -432.8290252615204, 20.84417095366999, -1.7767959989518412e-06,
            -58.82976606959441, 414.5026966462825, 498.93319484442907, -577.1424952669589, 359.02676685071015, -2.1726297032592187e-07,
            475.0107371332916, -320.64322570956693, 1020.4274252224135, -477.90222708615624, -909.6489989008473, 1.2565587549780012e-06,
            -217.71888004208466, 441.52556724891264, -981.0942053617783, 438.2432756861718, 457.6293390636584, -6.663098685114713e-07,
            -262.6097386069515, 523.6482877168803, -1267.2890376691278, -788.2324396728211, -1197.0850388288338, -6.435159770777343e-07
        ];
        let set = PointHull::new(&w, 6);
        let exact = 6.499604144439192e-7;
        for probe_outside in [true, false] {
            let opts = ExpandOptions {
                probe_outside,
                refine: true,
                ..ExpandOptions::default()
            };
            let e = residual_radius(&set, &opts).unwrap();
            assert!(e.exact && e.iterations < 100, "{e:?}");
            assert!((e.upper - exact).abs() <= 1e-12 * exact, "{e:?}");
            assert!(e.lower <= exact * (1.0 + 1e-12), "{e:?}");
        }
    }

    /// A 20-point set 3.4e-10 of its size thin, scaled by 8.8e-6, whose radius (8.2e-16 in
    /// rational arithmetic) is below 4 eps: from Wolfe's corral the expansion cycled without
    /// a visible regression, 133 000 support queries when let run (100 000 capped, 0.3 s). A
    /// hull of 20 points that would insert a 21st ends the run, and a retry closes it.
    #[test]
    fn a_hull_that_would_insert_more_points_than_it_has_is_retried() {
        #[rustfmt::skip]
        let w = [
            -3.090186131382527e-07, -1.9369420329634916e-06, 9.402501418539413e-07, 7.085676134964162e-06, -2.0676155963380016e-07, 4.687186596298562e-16,
            -1.12895951806803e-06, 7.223158961912066e-06, -2.8687904821179074e-06, -1.1312784284604786e-06, -3.8025583651755923e-06, 5.115409285741277e-16,
            3.9387193578634944e-07, 9.57835512947878e-07, 4.967259377855716e-08, 3.294562735076519e-06, 2.911878437561731e-06, 8.506115735667449e-16,
            -5.471635447027904e-06, -1.8012561284015786e-06, 3.000902258201729e-07, 1.905456064510334e-06, -5.588561542885391e-06, 1.1458211404824972e-15,
            7.757144730271858e-07, 3.3776991574224637e-06, -2.335188668500546e-06, -1.507560665243691e-06, -2.0822881022247134e-06, -4.151952353142979e-16,
            -1.5331736781881093e-06, -3.5344266082390987e-06, 2.7520480558734087e-06, 1.188287375397611e-06, -1.6333596568236534e-06, -1.4282700236814644e-15,
            2.460788707269062e-06, -4.657409300804013e-06, -2.2313498237162194e-06, -2.570086772358566e-06, -1.472579852193232e-06, 3.407641974215761e-16,
            1.824433110704441e-06, 6.93264347231684e-07, -2.3675235854348406e-06, 2.734240866451417e-06, 2.5065200492837203e-06, 5.668136239694466e-16,
            4.94849583451469e-06, -2.1696397367558804e-06, -1.5473220101237373e-06, -1.5815726359649928e-06, -1.2489887392031646e-06, 4.677053949607661e-16,
            4.619542515908953e-07, -8.04757440009295e-07, 2.4216259454710276e-06, -1.4178982007949265e-07, -1.1322874816361499e-06, -4.3606164103966403e-16,
            -2.678351590610978e-06, -4.5782294794910444e-07, -1.7794634747020429e-06, -2.1809329282634334e-07, 7.87271103086885e-07, 3.285331364465246e-16,
            -9.297006701287863e-07, 3.93299330068844e-06, -2.3791187623785525e-06, 1.4673760936202502e-06, 5.59891195677369e-08, 2.0106800115298e-16,
            -1.4036898664385757e-06, -1.6134945165083465e-06, 1.3182871240826012e-06, -3.5709422653480855e-06, 2.736728368636338e-07, -1.03477687060784e-15,
            -3.8010167891469246e-06, 1.4153704551604935e-07, -1.1836704452491548e-06, 3.998776409442152e-06, -3.6478239933431713e-06, 1.0092208713601829e-16,
            2.060692751237241e-07, 3.3872290249945356e-07, -9.835632889629117e-07, -3.35573085193458e-06, 1.5052019815137493e-06, 5.228688227988688e-16,
            7.911042569209638e-07, 5.567726635215795e-07, 2.4721148168623507e-06, 2.0180520783345935e-06, 1.427904493488704e-06, -4.457634052236821e-16,
            2.0882773772629724e-06, -1.8055386649843516e-06, 7.983134421805307e-07, -2.0713263924432625e-06, -3.3888047060210653e-07, 5.558412567058637e-16,
            -6.450662907319827e-07, 1.9593961898136114e-06, -9.859031151360044e-07, 3.4424704602155297e-06, -3.268414251824257e-07, 1.8351176921938756e-15,
            1.4809504658132387e-06, -8.126829828773082e-08, -2.3194062330975924e-06, -8.68291544869667e-07, 4.071252494055048e-06, -8.805556705792025e-16,
            -3.2365456286083854e-06, 6.160698332986714e-07, 2.5974115804978296e-06, -7.805521465716329e-07, -1.7791125879373905e-06, -1.5738317771545e-16
        ];
        let set = PointHull::new(&w, 6);
        let exact = 8.239048707564926e-16;
        let opts = ExpandOptions {
            probe_outside: true,
            refine: true,
            ..ExpandOptions::default()
        };
        let e = residual_radius(&set, &opts).unwrap();
        assert!(e.iterations < 100, "{e:?}");
        assert!(e.lower <= exact && exact <= e.upper, "{e:?}");
        assert!(e.upper - e.lower <= 1e-12 * exact, "{e:?}");
    }

    /// The smooth set of seven wrenches, a thin simplex's (found by a fuzz): the first run
    /// stops on a failed insertion with a bracket ~5e6 eps wide, the retries close it.
    #[test]
    fn a_stuck_run_is_run_again() {
        #[rustfmt::skip]
        let w = [
            0.02000140868356727, -0.23624409835336851, 0.2575421761201314, 0.12080479779694009, 0.02577119228687701, -0.23543767896783052,
            0.1942668338981063, 0.060985575564467445, 0.14320607748347328, 0.43526544254459326, -0.26976376234493227, -0.2896494293440211,
            -0.6915910982370336, 0.24291047581594466, -0.08534550276507892, -0.8785589176071237, 0.44075088562894393, 0.18747580313598597,
            -0.5832680650639668, 0.13430585145049465, -0.28860629678049077, 0.5479523694262673, -0.3175775635077016, -0.12788477586140964,
            1.0, -0.08819982337488211, -0.31274810959624205, 0.11341051459202446, -0.22797023564123417, 0.48301522080625475,
            0.06069732798878709, -0.11377161450365877, 0.2856050879028713, -0.3388795773289207, 0.34902801026764424, -0.017852384149795012,
            -0.08372066653293338, 0.010726686483410283, 0.27267754896952057, 0.004225540444803444, -0.18767151473953428, 0.2621948840679649,
        ];
        let set = crate::support_sets::Smooth2::new(&w, &[], 6);
        let opts = ExpandOptions {
            side: tol::SMOOTH_SIDE,
            ..ExpandOptions::default()
        };
        let e = residual_radius(&set, &opts).unwrap();
        assert!(e.closed() && !e.stuck);
        assert!(e.upper - e.lower <= 4.0 * tol::SMOOTH_SIDE * set.scale());
    }

    #[test]
    fn hull_facets_of_the_cube_and_cross_polytope() {
        let cube = crate::fixtures::cube(3);
        assert_eq!(hull_facets(&cube, 3, 1000).unwrap().unwrap().len(), 12); // 6 squares, 2 triangles each
        let cross = crate::fixtures::cross_polytope(6);
        assert_eq!(hull_facets(&cross, 6, 1000).unwrap().unwrap().len(), 64);
        assert!(hull_facets(&[0.0, 1.0, 2.0], 3, 10).unwrap().is_none());
    }

    /// A hull of more than [`REUSE_FROM`] facets, whose new facets take dead ones' slots: a
    /// closed complex (every ridge on two facets) with every point beneath every facet, the
    /// hull's boundary, whose nearest facet is the expansion's radius.
    #[test]
    fn a_hull_that_reuses_dead_slots_is_the_hull() {
        let mut next = crate::fixtures::uniform_stream(11);
        let n = 400;
        let pts: Vec<f64> = (0..n)
            .flat_map(|_| {
                let v: [f64; 4] = std::array::from_fn(|_| 2.0 * next() - 1.0);
                let len = dot(&v, &v).sqrt();
                v.map(|x| x / len)
            })
            .collect();
        let facets = hull_facets(&pts, 4, 1_000_000).unwrap().unwrap();
        assert!(facets.len() > 2 * REUSE_FROM, "{}", facets.len());
        let mut ridges = std::collections::HashMap::new();
        let mut nearest = f64::INFINITY;
        for f in &facets {
            for skip in 0..4 {
                let mut ridge: Vec<usize> = (0..4).filter(|&k| k != skip).map(|k| f[k]).collect();
                ridge.sort_unstable();
                *ridges.entry(ridge).or_insert(0) += 1;
            }
            let at = |i: usize| &pts[4 * i..4 * i + 4];
            let rows: Vec<f64> = (1..4)
                .flat_map(|k| (0..4).map(move |j| at(f[k])[j] - at(f[0])[j]))
                .collect();
            // The generalised cross product of the three edges: signed 3 × 3 minors.
            let m = nalgebra::DMatrix::from_row_slice(3, 4, &rows);
            let mut normal: Vec<f64> = (0..4)
                .map(|j| {
                    let minor = m.clone().remove_column(j).determinant();
                    if j % 2 == 0 {
                        minor
                    } else {
                        -minor
                    }
                })
                .collect();
            let len = dot(&normal, &normal).sqrt();
            normal.iter_mut().for_each(|x| *x /= len);
            let mut offset = dot(&normal, at(f[0]));
            if offset < 0.0 {
                normal.iter_mut().for_each(|x| *x = -*x);
                offset = -offset;
            }
            for i in 0..n {
                assert!(
                    dot(&normal, at(i)) <= offset + 1e-12,
                    "a point beyond a facet"
                );
            }
            nearest = nearest.min(offset);
        }
        assert!(
            ridges.values().all(|&c| c == 2),
            "a ridge not on two facets"
        );
        let e = residual_radius(&PointHull::new(&pts, 4), &ExpandOptions::default()).unwrap();
        assert!(
            e.exact && (e.upper - nearest).abs() <= 1e-12,
            "{} {nearest}",
            e.upper
        );
    }

    #[test]
    fn flat_and_empty() {
        let pts = [1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0];
        let e = residual_radius(&PointHull::new(&pts, 3), &ExpandOptions::default()).unwrap();
        assert_eq!((e.upper, e.signed), (0.0, 0.0));
        let e = residual_radius(&PointHull::new(&[], 3), &ExpandOptions::default()).unwrap();
        assert_eq!(e.upper, 0.0);
    }
}
