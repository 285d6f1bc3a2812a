//! Circular convex polygons and a prescribed centre (section 6.2 (2)).
//!
//! A polygon is circular when one point c lies in every slab; then every normal is active near
//! c and the problem is the best triangle of the n normals, solved in O(n) by
//! [`best_triangle`]. With a prescribed centre c, the active set is the normals whose slab
//! contains c, and the same search applies.
//!
//! [`best_triangle`] uses three monotone pointers (i, j, k) over the normals in angular order,
//! our realisation of the paper's advancing points (whose text is incomplete): for each first
//! point i, the second point j advances while the first arc g(i, j) is shorter than
//! h(i, j) = min over k of the larger of the two remaining arcs, and k tracks the point nearest
//! the middle of the arc from j back to i. Both pointers only move forward: when i advances,
//! g(i, j) shrinks and h(i, j) grows, so the stopping j cannot decrease, and the middle of
//! the arc only moves forward. Correctness: rotate an optimal triple so that its first arc is
//! its largest; for that i the stopping j is at most the optimal j and its value is the first
//! arc g(i, j) <= alpha*. Total O(n) after the angular order, which a convex polygon gives
//! for free (its normals are already cyclically sorted; otherwise they are sorted, O(n log n)).

use std::f64::consts::TAU;

use super::polygon::Segment;

/// Points `(angle, id)` in cyclic angular order: O(n) when already cyclically sorted.
pub fn angular_order(mut pts: Vec<(f64, usize)>) -> Vec<(f64, usize)> {
    let m = pts.len();
    if m == 0 {
        return pts;
    }
    let start = (0..m)
        .min_by(|&a, &b| pts[a].0.total_cmp(&pts[b].0))
        .unwrap_or(0);
    pts.rotate_left(start);
    if pts.windows(2).any(|w| w[1].0 < w[0].0) {
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    pts
}

/// The triple of ids minimising the largest arc among points in angular order, or `None` if
/// there are fewer than three points.
pub fn best_triangle(pts: &[(f64, usize)]) -> Option<[usize; 3]> {
    let m = pts.len();
    if m < 3 {
        return None;
    }
    let th = |idx: usize| pts[idx % m].0 + TAU * (idx / m) as f64;
    let mut best: Option<(f64, [usize; 3])> = None;
    let (mut j, mut k) = (1usize, 2usize);
    for i in 0..m {
        j = j.max(i + 1);
        while j + 2 <= i + m {
            let end = th(i + m);
            let mid = (th(j) + end) / 2.0;
            k = k.max(j + 1);
            while k + 2 <= i + m && th(k + 1) <= mid {
                k += 1;
            }
            let arcs = |kk: usize| (th(kk) - th(j)).max(end - th(kk));
            let (mut h, mut kb) = (arcs(k), k);
            if k + 2 <= i + m && arcs(k + 1) < h {
                h = arcs(k + 1);
                kb = k + 1;
            }
            let g = th(j) - th(i);
            let f = g.max(h);
            if best.is_none_or(|(b, _)| f < b) {
                best = Some((f, [pts[i].1, pts[j % m].1, pts[kb % m].1]));
            }
            if g >= h {
                break;
            }
            j += 1;
        }
    }
    best.map(|(_, t)| t)
}

/// The segments whose open slab contains `c` (margin `tol`), as `(angle, index)`.
pub fn active_at(segs: &[Segment], c: [f64; 2], tol: f64) -> Vec<(f64, usize)> {
    segs.iter()
        .enumerate()
        .filter(|(_, s)| s.slab_contains(c, tol))
        .map(|(i, s)| (s.angle, i))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::residual::alpha_max;
    use super::*;
    use proptest::prelude::*;

    fn brute(pts: &[(f64, usize)]) -> f64 {
        let mut b = f64::INFINITY;
        for i in 0..pts.len() {
            for j in i + 1..pts.len() {
                for k in j + 1..pts.len() {
                    b = b.min(alpha_max([pts[i].0, pts[j].0, pts[k].0]));
                }
            }
        }
        b
    }

    proptest! {
        #[test]
        fn three_pointers_match_brute(raw in proptest::collection::vec(0.0..TAU, 3..40),
                                      dup in 0usize..4) {
            let mut a = raw.clone();
            for t in 0..dup.min(a.len()) { let x = a[t]; a.push(x); }
            let pts: Vec<(f64, usize)> = a.iter().enumerate().map(|(i, &x)| (x, i)).collect();
            let pts = angular_order(pts);
            let t = best_triangle(&pts).unwrap();
            let got = alpha_max([a[t[0]], a[t[1]], a[t[2]]]);
            let want = brute(&pts);
            prop_assert!((got - want).abs() < 1e-12, "got {got} want {want}");
        }
    }
}
