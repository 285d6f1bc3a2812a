//! Best-first search over candidate triples, in front of the sweep (our addition to 6.1).
//!
//! A triple's value depends on its three normals alone, so triples can be taken in increasing
//! `alpha_max` and tested for torque equilibrium (the brute force's test, [`super::brute`])
//! until one passes: that one is optimal, since every better triple was tested and failed.
//!
//! **Enumeration.** With the normals sorted by angle θ and a triple at positions i < j < k,
//! `alpha_max <= τ` iff `θj − θi <= τ`, `θk − θj <= τ` and `θk − θi >= 2π − τ`; so j lies in
//! `[θi + 2π − 2τ, θi + τ]` and k in `[max(θj, θi + 2π − τ), θj + τ]`, found by binary search:
//! O(n log n) plus the pairs and triples in the windows. τ starts at 2π/3 + 2π/n (no triple
//! has `alpha_max < 2π/3`) and its excess over 2π/3 doubles each round, up to the closure
//! limit; a round tests only its new triples (above the last round's τ), in increasing
//! `alpha_max`. The windows are padded by `PAD` so that rounding can only add triples, which
//! the exact `alpha_max` then sorts into their round.
//!
//! **Budget.** The search is output-sensitive: on polygons whose optimum is beaten by few
//! infeasible triples (star-shaped and convex parts with many edges: about 100 triples at
//! n = 1000) it settles the problem in microseconds. Polygons with many infeasible triples
//! better than the optimum exhaust a budget of `BUDGET_PER_EDGE · n` enumerated pairs, triples
//! and tests and return `None`; the caller then runs the sweep, so the worst case stays
//! O(n² log n) (the search adds O(n log n)).

use std::f64::consts::TAU;

use super::polygon::Segment;
use super::residual::{alpha_max, is_closure, CLOSURE_ANGLE};

/// Enumerated pairs, triples and feasibility tests allowed per contact segment.
pub const BUDGET_PER_EDGE: usize = 64;

/// Slack of the angular windows (radians): they may only hold more triples than needed.
const PAD: f64 = 1e-9;

/// The best triple whose slabs pass `feasible` (`Some(None)`: no closure triple passes), or
/// `None` when the budget ran out first.
pub fn best_triple(
    segs: &[Segment],
    feasible: impl Fn([usize; 3]) -> bool,
) -> Option<Option<[usize; 3]>> {
    let n = segs.len();
    if n < 3 {
        return Some(None);
    }
    let budget = BUDGET_PER_EDGE * n;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| segs[a].angle.total_cmp(&segs[b].angle).then(a.cmp(&b)));
    let th: Vec<f64> = order.iter().map(|&s| segs[s].angle).collect();
    let first_at_least = |x: f64| th.partition_point(|&t| t < x);
    let first_above = |x: f64| th.partition_point(|&t| t <= x);
    let limit = std::f64::consts::PI - CLOSURE_ANGLE;

    let mut spent = 0usize;
    let mut tested_up_to = f64::NEG_INFINITY;
    let mut excess = TAU / n as f64;
    let mut round: Vec<(f64, [usize; 3])> = Vec::new();
    loop {
        let tau = (TAU / 3.0 + excess).min(limit);
        round.clear();
        for i in 0..n {
            let j_start = first_at_least(th[i] + TAU - 2.0 * tau - PAD).max(i + 1);
            let j_end = first_above(th[i] + tau + PAD);
            let k_floor = first_at_least(th[i] + TAU - tau - PAD);
            for j in j_start..j_end {
                let k_end = first_above(th[j] + tau + PAD);
                for k in k_floor.max(j + 1)..k_end {
                    let a = alpha_max([th[i], th[j], th[k]]);
                    if a > tested_up_to && a <= tau && is_closure(a) {
                        round.push((a, [order[i], order[j], order[k]]));
                    }
                }
                spent += 1 + k_end.saturating_sub(k_floor.max(j + 1));
                if spent > budget {
                    return None;
                }
            }
        }
        round.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        for &(_, t) in &round {
            spent += 1;
            if spent > budget {
                return None;
            }
            if feasible(t) {
                return Some(Some(t));
            }
        }
        if tau >= limit {
            return Some(None);
        }
        tested_up_to = tau;
        excess *= 2.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planar::brute;
    use crate::planar::polygon::{FeasibleSegment, Polygon};

    fn star(n: usize, seed: u64) -> Vec<[f64; 2]> {
        let mut rng = crate::lp::SplitMix::new(seed);
        (0..n)
            .map(|i| {
                let t = TAU * i as f64 / n as f64;
                let r = 0.5 + 0.5 * rng.unit();
                [r * t.cos(), r * t.sin()]
            })
            .collect()
    }

    fn alpha(segs: &[Segment], t: Option<[usize; 3]>) -> f64 {
        t.map_or(f64::INFINITY, |t| {
            alpha_max([segs[t[0]].angle, segs[t[1]].angle, segs[t[2]].angle])
        })
    }

    #[test]
    fn settles_star_polygons_as_the_brute_force_does() {
        for (n, seed) in [(12, 1), (40, 2), (150, 3), (400, 4)] {
            let segs = Polygon::new(&star(n, seed))
                .unwrap()
                .segments(None)
                .unwrap();
            let meet = |t: [usize; 3]| brute::slabs_meet(&segs, t);
            let found = best_triple(&segs, meet).expect("settled within the budget");
            let reference = brute::best_triple(&segs, meet).unwrap();
            assert_eq!(alpha(&segs, found), alpha(&segs, reference), "n = {n}");
        }
    }

    #[test]
    fn proves_that_a_rectangle_has_no_closure() {
        let rect = [[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [0.0, 1.0]];
        let segs = Polygon::new(&rect).unwrap().segments(None).unwrap();
        assert_eq!(
            best_triple(&segs, |t| brute::slabs_meet(&segs, t)),
            Some(None)
        );
    }

    #[test]
    fn narrow_slabs_exhaust_the_budget() {
        // Contacts only on a sliver of each edge: almost no triple of slabs meets, so the
        // search runs out of budget and leaves the problem to the sweep.
        let poly = Polygon::new(&star(300, 5)).unwrap();
        let sliver: Vec<FeasibleSegment> = (0..300)
            .map(|edge| FeasibleSegment {
                edge,
                t0: 0.5,
                t1: 0.5 + 1e-6,
            })
            .collect();
        let segs = poly.segments(Some(&sliver)).unwrap();
        assert_eq!(best_triple(&segs, |t| brute::slabs_meet(&segs, t)), None);
    }
}
