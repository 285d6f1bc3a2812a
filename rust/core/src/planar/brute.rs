//! The O(n³) reference of section 6: every triple of contact segments, feasible when its
//! normals positively span the plane and its slabs meet (torque equilibrium), valued by
//! `alpha_max` (smaller is better). Also the enumeration of every optimal triple.

use super::concurrency;
use super::polygon::Segment;
use super::residual::{alpha_max, is_closure, OPTIMAL_TIE};
use crate::error::Result;

/// Whether slabs `a` and `b` meet (always, unless parallel with disjoint intervals): a cheap
/// necessary condition that skips most infeasible triples of nonconvex polygons.
fn pair_meets(a: &Segment, b: &Segment) -> bool {
    let c = a.u[0] * b.u[1] - a.u[1] * b.u[0];
    if c.abs() > 1e-9 {
        return true;
    }
    let (lo, hi) = if a.u[0] * b.u[0] + a.u[1] * b.u[1] > 0.0 {
        (b.lo, b.hi)
    } else {
        (-b.hi, -b.lo)
    };
    lo.max(a.lo) < hi.min(a.hi) + 1e-9
}

/// The default feasibility test of a triple: its three slabs meet.
pub fn slabs_meet(segs: &[Segment], t: [usize; 3]) -> bool {
    concurrency::feasible([&segs[t[0]], &segs[t[1]], &segs[t[2]]])
}

/// The best feasible triple (first found among ties), or `None`; an error only when
/// interrupted ([`crate::interrupt`]).
pub fn best_triple(
    segs: &[Segment],
    feasible: impl Fn([usize; 3]) -> bool,
) -> Result<Option<[usize; 3]>> {
    let n = segs.len();
    let mut best: Option<(f64, [usize; 3])> = None;
    for i in 0..n {
        for j in i + 1..n {
            crate::interrupt::poll()?;
            if !pair_meets(&segs[i], &segs[j]) {
                continue;
            }
            for k in j + 1..n {
                let a = alpha_max([segs[i].angle, segs[j].angle, segs[k].angle]);
                if !is_closure(a) || best.is_some_and(|(b, _)| a >= b) {
                    continue;
                }
                if pair_meets(&segs[i], &segs[k])
                    && pair_meets(&segs[j], &segs[k])
                    && feasible([i, j, k])
                {
                    best = Some((a, [i, j, k]));
                }
            }
        }
    }
    Ok(best.map(|(_, t)| t))
}

/// Every feasible triple (sorted indices) with `alpha_max <= alpha_star + OPTIMAL_TIE`; an
/// error only when interrupted.
pub fn all_within(
    segs: &[Segment],
    alpha_star: f64,
    feasible: impl Fn([usize; 3]) -> bool,
) -> Result<Vec<[usize; 3]>> {
    let n = segs.len();
    let mut out = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            crate::interrupt::poll()?;
            for k in j + 1..n {
                let a = alpha_max([segs[i].angle, segs[j].angle, segs[k].angle]);
                if is_closure(a) && a <= alpha_star + OPTIMAL_TIE && feasible([i, j, k]) {
                    out.push([i, j, k]);
                }
            }
        }
    }
    Ok(out)
}
