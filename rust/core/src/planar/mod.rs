//! Optimal three-finger frictionless grasps of a simple polygon (paper, section 6; the sweep
//! of 6.1, Theorem 6.8; the variants of 6.2).
//!
//! Three contacts on the boundary of a simple n-gon P, with inner unit normals n_1, n_2, n_3,
//! form a frictionless force-closure grasp iff the normals positively span the plane and the
//! three normal lines are concurrent at a point c (torque equilibrium). The grasp's quality is
//! the residual radius of the three normals ([`residual`]): `cos(alpha_max / 2)` under
//! chi_con (`"l1"`) and `sin(alpha_max)` under chi_max (`"linf"`), where alpha_max is the
//! largest angular gap between consecutive normals. An edge triple admits concurrent normal
//! lines iff its three open slabs meet ([`concurrency`]).
//!
//! Modules, named after the paper's concepts:
//! - [`polygon`]: validation, the normals q(e) and slabs, feasible sub-segments (6.2 (1));
//! - [`residual`]: residual radius and the possible radii (6, 6.1);
//! - [`concurrency`]: torque equilibrium, the centre c and the contacts (6);
//! - [`brute`]: the O(n³) enumeration (6);
//! - [`active`], [`sweep`]: the arrangement sweep with active sets in a balanced tree (6.1);
//! - [`best_first`]: candidate triples in increasing `alpha_max`, tested until one passes,
//!   which settles most polygons before the sweep is needed (our addition);
//! - [`circular`]: circular convex polygons and a prescribed centre, O(n) (6.2 (2));
//! - [`all_optimal`]: every optimal grasp (6.2 (3)).

pub mod active;
pub mod all_optimal;
pub mod best_first;
pub mod brute;
pub mod circular;
pub mod concurrency;
pub mod polygon;
pub mod residual;
pub mod sweep;

pub use polygon::FeasibleSegment;
pub use residual::PlanarMetric;

use crate::error::invalid;
use crate::Result;
use polygon::{Polygon, Segment};

/// The algorithm that finds the best triple.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PlanarMethod {
    /// Theorem 6.8, O(n² log n), after a budgeted best-first search over candidate triples
    /// ([`best_first`]) that usually settles the problem first.
    #[default]
    Sweep,
    /// Theorem 6.8 alone (the reference for the sweep and its benchmarks).
    Arrangement,
    /// Every edge triple, O(n³).
    Brute,
    /// Circular convex polygons (all slabs share a point), O(n) (6.2 (2)).
    Circular,
}

impl PlanarMethod {
    /// Parses `"sweep"`, `"arrangement"`, `"brute"` or `"circular"`.
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "sweep" => Ok(Self::Sweep),
            "arrangement" => Ok(Self::Arrangement),
            "brute" => Ok(Self::Brute),
            "circular" => Ok(Self::Circular),
            other => Err(invalid(
                "method",
                format!(
                    "unknown method {other:?}; expected 'sweep', 'arrangement', 'brute' or \
                     'circular'"
                ),
            )),
        }
    }
}

/// Options of [`optimal_three_finger`].
#[derive(Clone, Debug, Default)]
pub struct PlanarOptions {
    pub metric: PlanarMetric,
    pub method: PlanarMethod,
    /// Fingers only on these sub-segments (6.2 (1)); `None`: the whole boundary.
    pub feasible: Option<Vec<FeasibleSegment>>,
    /// The normal lines must meet at this point (world coordinates) (6.2 (2)).
    pub center: Option<[f64; 2]>,
    /// Return every optimal grasp (6.2 (3)).
    pub all_optimal: bool,
}

/// A three-finger frictionless force-closure grasp (world coordinates).
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarGrasp {
    /// Residual radius under the chosen metric.
    pub rho: f64,
    /// Largest angular gap between the normals (radians).
    pub alpha_max: f64,
    /// Polygon edge indices, in counter-clockwise order of their normals.
    pub edges: [usize; 3],
    /// Contact points, one on each edge.
    pub contacts: [[f64; 2]; 3],
    /// Inner unit normals at the contacts.
    pub normals: [[f64; 2]; 3],
    /// The point where the three normal lines meet.
    pub center: [f64; 2],
}

/// The optimal three-finger grasp(s) of a simple polygon `polygon` (vertices, either
/// orientation). Returns no grasp when no frictionless three-finger force closure exists, one
/// grasp otherwise, or with `all_optimal` every optimal grasp (sorted by edges).
pub fn optimal_three_finger(
    polygon: &[[f64; 2]],
    opts: &PlanarOptions,
) -> Result<Vec<PlanarGrasp>> {
    let poly = Polygon::new(polygon)?;
    let segs = poly.segments(opts.feasible.as_deref())?;
    let metric = opts.metric;
    let frame = poly.frame;

    // A prescribed or computed common point of the slabs: the O(n) route of 6.2 (2).
    let common = match (opts.center, opts.method) {
        (Some(c), _) => {
            if !(c[0].is_finite() && c[1].is_finite()) {
                return Err(invalid("center", "must be two finite numbers"));
            }
            Some(frame.to_local(c))
        }
        (None, PlanarMethod::Circular) => Some(circular_center(&poly, &segs)?),
        (None, _) => None,
    };

    if let Some(c) = common {
        let tol = concurrency::FEAS_TOL;
        let finish = |t: [usize; 3]| grasp(&segs, t, metric, Some(c), &frame);
        let inside: Vec<bool> = segs.iter().map(|s| s.slab_contains(c, tol)).collect();
        let feas = |t: [usize; 3]| t.iter().all(|&i| inside[i]);
        let best = if opts.method == PlanarMethod::Brute {
            brute::best_triple(&segs, feas)?
        } else {
            circular::best_triangle(&circular::angular_order(circular::active_at(&segs, c, tol)))
        };
        let Some(best) = best.filter(|&t| is_closure_triple(&segs, t)) else {
            return Ok(Vec::new());
        };
        if !opts.all_optimal {
            return Ok(vec![finish(best)]);
        }
        let a = alpha_of(&segs, best);
        let all = if opts.method == PlanarMethod::Brute {
            brute::all_within(&segs, a, feas)?
        } else {
            all_optimal::enumerate(&segs, a, feas)
        };
        return Ok(all.into_iter().map(finish).collect());
    }

    let meet = |t: [usize; 3]| brute::slabs_meet(&segs, t);
    let best = match opts.method {
        PlanarMethod::Brute => brute::best_triple(&segs, meet)?,
        PlanarMethod::Arrangement => sweep::best_triple(&segs)?,
        _ => match best_first::best_triple(&segs, meet) {
            Some(found) => found,
            None => sweep::best_triple(&segs)?,
        },
    };
    let Some(best) = best.filter(|&t| is_closure_triple(&segs, t)) else {
        return Ok(Vec::new());
    };
    let finish = |t: [usize; 3]| grasp(&segs, t, metric, None, &frame);
    if !opts.all_optimal {
        return Ok(vec![finish(best)]);
    }
    let a = alpha_of(&segs, best);
    let all = if opts.method == PlanarMethod::Brute {
        brute::all_within(&segs, a, meet)?
    } else {
        all_optimal::enumerate(&segs, a, meet)
    };
    Ok(all.into_iter().map(finish).collect())
}

fn alpha_of(segs: &[Segment], t: [usize; 3]) -> f64 {
    residual::alpha_max([segs[t[0]].angle, segs[t[1]].angle, segs[t[2]].angle])
}

fn is_closure_triple(segs: &[Segment], t: [usize; 3]) -> bool {
    residual::is_closure(alpha_of(segs, t))
}

/// A point in every slab (local frame): the polygon's vertex centroid if it qualifies (O(n),
/// true for polygons inscribed in a circle), else the Chebyshev centre of all slabs by
/// Seidel's LP (expected O(n)); an error if the slabs share no point (not circular).
fn circular_center(poly: &Polygon, segs: &[Segment]) -> Result<[f64; 2]> {
    let k = poly.len() as f64;
    let g = poly
        .vertices
        .iter()
        .fold([0.0, 0.0], |a, v| [a[0] + v[0] / k, a[1] + v[1] / k]);
    if segs
        .iter()
        .all(|s| s.slab_contains(g, concurrency::FEAS_TOL))
    {
        return Ok(g);
    }
    // max s  s.t.  −u·x + s <= −lo,  u·x + s <= hi.
    let mut a = Vec::with_capacity(6 * segs.len());
    let mut b = Vec::with_capacity(2 * segs.len());
    for s in segs {
        a.extend([-s.u[0], -s.u[1], 1.0]);
        b.push(-s.lo);
        a.extend([s.u[0], s.u[1], 1.0]);
        b.push(s.hi);
    }
    match crate::lp::maximize(&[0.0, 0.0, 1.0], &a, &b, 2.0, 0x9a5c_0e11)? {
        crate::lp::LpOutcome::Optimal { x, .. } if x[2] > concurrency::FEAS_TOL => Ok([x[0], x[1]]),
        _ => Err(invalid(
            "polygon",
            "is not circular (no point within twice its size of its centre lies in every \
             edge's slab); use method='sweep'",
        )),
    }
}

/// The grasp of triple `t`: normals in counter-clockwise order, centre `c` (or the Chebyshev
/// centre of the three slabs), contacts the feet of the normals from the centre.
fn grasp(
    segs: &[Segment],
    t: [usize; 3],
    metric: PlanarMetric,
    c: Option<[f64; 2]>,
    frame: &polygon::Frame,
) -> PlanarGrasp {
    let mut t = t;
    t.sort_by(|&x, &y| segs[x].angle.total_cmp(&segs[y].angle));
    let s = [&segs[t[0]], &segs[t[1]], &segs[t[2]]];
    let c = c
        .or_else(|| concurrency::chebyshev(&s).map(|(x, _)| x))
        .unwrap_or([0.0, 0.0]);
    let alpha = residual::alpha_max([s[0].angle, s[1].angle, s[2].angle]);
    PlanarGrasp {
        rho: metric.rho(alpha),
        alpha_max: alpha,
        edges: [s[0].edge, s[1].edge, s[2].edge],
        contacts: [0, 1, 2].map(|i| frame.to_world(s[i].foot(c))),
        normals: [0, 1, 2].map(|i| s[i].normal),
        center: frame.to_world(c),
    }
}

#[cfg(test)]
mod tests;

/// An L-shaped hexagon (non-convex, axis-parallel edges), shared by the module's tests.
#[cfg(test)]
pub(crate) const L_SHAPE: [[f64; 2]; 6] = [
    [0.0, 0.0],
    [2.0, 0.0],
    [2.0, 1.0],
    [1.0, 1.0],
    [1.0, 2.0],
    [0.0, 2.0],
];
