//! Ray shooting (paper, section 7.2): the largest λ with `λ·b ∈ conv X`, and the at most d
//! points of X whose hull holds `λ·b`.
//!
//! The LP `max λ : Σ α_i x_i = λ b, α >= 0, Σ α_i = 1` has n variables; its dual
//! `min_{a·b = 1} max_i a·x_i` has d. Writing `a = b/|b|² + Z z` with Z an orthonormal basis of
//! `b^⊥` turns the dual into a fixed-dimension LP in `(z, s)`:
//! `min s subject to (Z x_i)·z - s <= -x_i·b/|b|²`, solved by Seidel's algorithm
//! ([`crate::lp`]). By complementary slackness the points with `a*·x_i = s*` carry the primal
//! weights, which Wolfe's algorithm recovers on that small set.

use crate::distance::nearest_point_of;
use crate::error::{invalid, Result};
use crate::linalg::{dot, norm, rows};
use crate::lp::{maximize, maximize_with_duals, LpOutcome};
use crate::tol;

/// The far end of a ray inside a convex hull.
#[derive(Debug, Clone, PartialEq)]
pub struct RayHit {
    /// The largest λ with `λ·direction ∈ conv(points)`.
    pub lambda: f64,
    /// Indices of the points whose convex combination is `λ·direction`.
    pub support: Vec<usize>,
    /// Their convex weights (summing to 1).
    pub weights: Vec<f64>,
}

const RAY_SEED: u64 = 0x7261_7973;

/// The dual LP of ray shooting for points `q` of norm <= 1 and a unit direction `b`: its value
/// `s* = min_{a·b = 1} max_i a·q_i` (the primal λ when the line meets the hull) and the optimal
/// `a*`. `bounded` is false when the line misses the hull: the dual is unbounded below, and its
/// optimum on the LP's box falls as the box grows.
pub(crate) struct RayDual {
    pub s: f64,
    pub a: Vec<f64>,
    pub bounded: bool,
    /// The primal convex weights `(index, α_i)` when the LP's own multipliers give them: by
    /// complementary slackness they are the dual simplex's multipliers of the point rows.
    pub weights: Option<Vec<(usize, f64)>>,
}

pub(crate) fn ray_dual(q: &[f64], dim: usize, b: &[f64]) -> Option<RayDual> {
    let z_basis = crate::linalg::complement_of_unit(b);
    let m = dim - 1;
    let n = q.len() / dim;
    let mut a = Vec::with_capacity(n * dim);
    let mut rhs = Vec::with_capacity(n);
    for x in rows(q, dim) {
        a.extend(rows(&z_basis, dim).map(|zr| dot(zr, x)));
        a.push(-1.0);
        rhs.push(-dot(x, b));
    }
    let mut c = vec![0.0; m + 1];
    c[m] = -1.0; // maximise -s
    let mut bound = 1e3;
    let mut previous: Option<Solved> = None;
    loop {
        let (x, duals) = match maximize_with_duals(&c, &a, &rhs, bound) {
            Some(v) => (v.x, Some(v.duals)),
            None => match maximize(&c, &a, &rhs, bound, RAY_SEED) {
                LpOutcome::Optimal { x, .. } => (x, None),
                LpOutcome::Infeasible => return None,
            },
        };
        let inside = x.iter().all(|v| v.abs() < 0.5 * bound);
        // On the box, either the dual is unbounded below (the line misses the hull, and s falls
        // as the box grows), or its optimal face reaches the box (a flat hull, or a line that
        // touches the hull at one face: λ* is unique, s stays). The smaller box's solution is
        // kept then. "Stays" allows for rounding: a point on the line has a Z-coordinate of
        // ~ε, not 0, and at |z| = bound that moves s by ~ε·bound.
        let face_on_box = !inside
            && previous.as_ref().is_some_and(|(p, _)| {
                x[m] >= p[m] - 1e-9 * (1.0 + p[m].abs()) - 16.0 * f64::EPSILON * bound
            });
        let bounded = inside || face_on_box;
        if bounded || bound >= 1e12 {
            let (x, duals) = match previous {
                Some(p) if face_on_box => p,
                _ => (x, duals),
            };
            // a* = b + Zᵀ z*
            let mut astar = b.to_vec();
            for (zj, zr) in x[..m].iter().zip(rows(&z_basis, dim)) {
                astar.iter_mut().zip(zr).for_each(|(ai, zi)| *ai += zj * zi);
            }
            // Σ y_i = 1 and Σ y_i q_i = s* b at the optimum (stationarity in s and z).
            let weights = duals.filter(|w| {
                let total: f64 = w.iter().map(|(_, y)| y).sum();
                let mut sum = vec![0.0; dim];
                for &(i, y) in w {
                    sum.iter_mut()
                        .zip(&q[i * dim..(i + 1) * dim])
                        .for_each(|(acc, qi)| *acc += y * qi);
                }
                let resid: f64 = sum
                    .iter()
                    .zip(b)
                    .map(|(v, bj)| (v - x[m] * bj).powi(2))
                    .sum::<f64>()
                    .sqrt();
                bounded && (total - 1.0).abs() <= 1e-9 && resid <= 1e-9
            });
            return Some(RayDual {
                s: x[m],
                a: astar,
                bounded,
                weights,
            });
        }
        previous = Some((x, duals));
        bound *= 1e3;
    }
}

/// An LP solution and, when the solver gave them, its multipliers of the point rows.
type Solved = (Vec<f64>, Option<Vec<(usize, f64)>>);

/// The convex weights of `s·b` over the points of `q` tight for `a`: `(index, weight)` pairs —
/// the LP's multipliers when it returned them, else by Wolfe's algorithm on the tight points
/// (`None` when it cannot place `s·b` in their hull).
pub(crate) fn tight_weights(
    q: &[f64],
    dim: usize,
    b: &[f64],
    dual: &RayDual,
) -> Option<Vec<(usize, f64)>> {
    if let Some(w) = &dual.weights {
        // Multipliers at rounding level (a degenerate basis' zero, computed as 1e-16) are
        // not support.
        return Some(w.iter().copied().filter(|&(_, y)| y > 1e-14).collect());
    }
    let slack = 1e-9 * (1.0 + norm(&dual.a));
    let tight: Vec<usize> = rows(q, dim)
        .enumerate()
        .filter(|(_, x)| dot(x, &dual.a) >= dual.s - slack)
        .map(|(i, _)| i)
        .collect();
    // Σ α_i q_i = s b  <=>  the origin is in conv{q_i - s b : i tight}.
    let shifted: Vec<f64> = tight
        .iter()
        .flat_map(|&i| {
            q[i * dim..(i + 1) * dim]
                .iter()
                .zip(b)
                .map(|(x, bj)| x - dual.s * bj)
                .collect::<Vec<_>>()
        })
        .collect();
    let (np, w) = nearest_point_of(&shifted, dim);
    if np.distance > 1e-9 {
        return None;
    }
    Some(w.into_iter().map(|(j, wj)| (tight[j], wj)).collect())
}

/// Shoots the ray `{λ·direction : λ real}` through conv(points): `None` when the line misses
/// the hull (or the hull is empty).
pub fn ray_shoot(points: &[f64], dim: usize, direction: &[f64]) -> Result<Option<RayHit>> {
    if dim == 0 || direction.len() != dim {
        return Err(invalid("direction", "must have the points' dimension"));
    }
    if !points.len().is_multiple_of(dim) {
        return Err(invalid(
            "points",
            "length is not a multiple of the dimension",
        ));
    }
    if points.iter().chain(direction).any(|x| !x.is_finite()) {
        return Err(invalid("points", "points and direction must be finite"));
    }
    let bn = norm(direction);
    if bn == 0.0 {
        return Err(invalid("direction", "must not be zero"));
    }
    let scale = tol::scale(points, dim);
    if points.is_empty() {
        return Ok(None);
    }
    if scale == 0.0 {
        return Ok(Some(RayHit {
            lambda: 0.0,
            support: vec![0],
            weights: vec![1.0],
        }));
    }
    // Unit direction and points of norm <= 1: the LP's tolerances are then absolute.
    let b: Vec<f64> = direction.iter().map(|x| x / bn).collect();
    let q: Vec<f64> = points.iter().map(|x| x / scale).collect();
    let hit = shoot(&q, dim, &b);
    Ok(hit.map(|(lambda, support, weights)| RayHit {
        lambda: lambda * scale / bn,
        support,
        weights,
    }))
}

/// `(λ, support, weights)` for points `q` of norm <= 1 and a unit `b`.
fn shoot(q: &[f64], dim: usize, b: &[f64]) -> Option<(f64, Vec<usize>, Vec<f64>)> {
    let dual = ray_dual(q, dim, b)?;
    if !dual.bounded {
        return None;
    }
    let (support, weights) = tight_weights(q, dim, b, &dual)?.into_iter().unzip();
    Some((dual.s, support, weights))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_point_sets() {
        // Collinear points along the ray, a single point, a flat triangle in R^3.
        let hit = ray_shoot(&[2.0, 0.0, 3.0, 0.0], 2, &[1.0, 0.0])
            .unwrap()
            .unwrap();
        assert_eq!((hit.lambda, hit.support), (3.0, vec![1]));
        let hit = ray_shoot(&[2.0, 0.0], 2, &[0.5, 0.0]).unwrap().unwrap();
        assert_eq!(hit.lambda, 4.0);
        let tri = [1.0, 0.0, 0.0, -1.0, 1.0, 0.0, -1.0, -1.0, 0.0];
        let hit = ray_shoot(&tri, 3, &[1.0, 0.0, 0.0]).unwrap().unwrap();
        assert!((hit.lambda - 1.0).abs() < 1e-12 && hit.support == vec![0]);
        let hit = ray_shoot(&tri, 3, &[0.0, 0.0, 1.0]).unwrap().unwrap(); // across the plane
        assert_eq!(hit.lambda, 0.0);
        let shifted: Vec<f64> = tri.iter().map(|x| x + 2.0).collect();
        assert!(ray_shoot(&shifted, 3, &[0.0, 0.0, 1.0]).unwrap().is_none());
    }

    #[test]
    fn square_along_a_diagonal() {
        let pts = [1.0, 1.0, 1.0, -1.0, -1.0, 1.0, -1.0, -1.0];
        let hit = ray_shoot(&pts, 2, &[1.0, 0.0]).unwrap().unwrap();
        assert!((hit.lambda - 1.0).abs() < 1e-12);
        let hit = ray_shoot(&pts, 2, &[2.0, 2.0]).unwrap().unwrap();
        assert!((hit.lambda - 0.5).abs() < 1e-12);
        assert_eq!(hit.support, vec![0]);
    }

    #[test]
    fn missing_line() {
        let pts = [1.0, 1.0, 2.0, 1.0, 1.0, 2.0];
        assert!(ray_shoot(&pts, 2, &[1.0, -1.0]).unwrap().is_none());
    }

    #[test]
    fn line_tangent_at_a_vertex() {
        // A fuzzed triangle with all points on one side of the line through vertex 1, and
        // vertex 0 nearly on it: the dual's optimum runs to infinity along a face whose s
        // drifts by rounding (vertex 1's coordinate across the line is 1e-17, not 0), which
        // once read as "the line misses the hull".
        let pts = [
            -0.008464939962258874,
            -0.01632682220434973,
            -0.005027407555576067,
            -0.009699080589062742,
            -0.005389190460981253,
            -2.7596690145119626e-05,
        ];
        let hit = ray_shoot(&pts, 2, &pts[2..4]).unwrap().unwrap();
        assert!((hit.lambda - 1.0).abs() < 1e-9, "{hit:?}");
        assert_eq!(hit.support, vec![1]);
    }
}
