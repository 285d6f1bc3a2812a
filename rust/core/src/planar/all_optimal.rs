//! Every optimal grasp (section 6.2 (3)).
//!
//! The paper binary-searches the sorted possible radii and, for a radius rho_i, enumerates the
//! O(n) pairs of normals whose chord is tangent to C(rho_i) and, for each pair, the third
//! normals visible from both whose slabs meet theirs. Here the optimum alpha* comes from the
//! sweep (same O(n² log n)) and the enumeration is the paper's, at alpha*: every pair of
//! normals at separation alpha* (within `OPTIMAL_TIE`), then every third normal. Cost O(n²)
//! for the pairs plus O(n) per optimal pair; for nonconvex polygons it is correct too, but the
//! number of optimal pairs may reach O(n²) (the paper's O(n³) remark).

use super::polygon::Segment;
use super::residual::{alpha_max, is_closure, separation, OPTIMAL_TIE};

/// Every feasible triple (sorted indices, sorted list) with `alpha_max` within `OPTIMAL_TIE`
/// of `alpha_star`, the optimum.
pub fn enumerate(
    segs: &[Segment],
    alpha_star: f64,
    feasible: impl Fn([usize; 3]) -> bool,
) -> Vec<[usize; 3]> {
    let n = segs.len();
    let mut out = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            if (separation(segs[i].angle, segs[j].angle) - alpha_star).abs() > OPTIMAL_TIE {
                continue;
            }
            for k in 0..n {
                if k == i || k == j {
                    continue;
                }
                let a = alpha_max([segs[i].angle, segs[j].angle, segs[k].angle]);
                if is_closure(a) && a <= alpha_star + OPTIMAL_TIE {
                    let mut t = [i, j, k];
                    t.sort_unstable();
                    if feasible(t) {
                        out.push(t);
                    }
                }
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}
