//! Ray shooting (paper, section 7.2): the largest λ with `λ·b ∈ conv X`, and the at most d
//! points of X whose hull holds `λ·b`.
//!
//! The LP `max λ : Σ α_i x_i = λ b, α >= 0, Σ α_i = 1` has n variables; its dual
//! `min_{a·b = 1} max_i a·x_i` has d. Writing `a = b/|b|² + Z z` with Z an orthonormal basis of
//! `b^⊥` turns the dual into a fixed-dimension LP in `(z, s)`:
//! `min s subject to (Z x_i)·z - s <= -x_i·b/|b|²`, solved by Seidel's algorithm
//! ([`crate::lp`]). By complementary slackness the points with `a*·x_i = s*` carry the primal
//! weights, which Wolfe's algorithm recovers on that small set.
//!
//! λ is linear in the points' coordinate along b, and the LP's tolerances are absolute (of
//! points of norm <= 1): a hull thin along the line, whose λ is as small as it is thin, is
//! stretched along b to its extent before the LP ([`ray_shoot`]), and λ shrunk back after.

use crate::distance::nearest_point_of;
use crate::error::{invalid, Result};
use crate::linalg::{dot, norm, rows, translated};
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

/// `Err` only when the computation was stopped ([`crate::interrupt`]), as for every LP here.
pub(crate) fn ray_dual(q: &[f64], dim: usize, b: &[f64]) -> Result<Option<RayDual>> {
    ray_dual_along(q, dim, b, false)
}

/// [`ray_dual`] along the principal axes of the points' projections onto `b^⊥`, each scaled
/// by the points' spread: for a hull thin across the line (1e-7 of its size, in any direction
/// of `b^⊥`), whose LP in the `Z` coordinates has coefficients of that size and an optimum
/// `|z*|` of their inverse, which the simplex takes for zeros. It is the second try, after a
/// certificate of [`ray_dual`]'s fails: its rounding, ~ε / w_j, is coarser where the line
/// touches the hull at a face.
pub(crate) fn ray_dual_scaled(q: &[f64], dim: usize, b: &[f64]) -> Result<Option<RayDual>> {
    if dim < 2 {
        return Ok(None);
    }
    ray_dual_along(q, dim, b, true)
}

/// [`ray_dual`] with z in the coordinates of `Z` (`scaled == false`), or along the principal
/// axes v_j of the points' projections onto b^⊥, each scaled by the points' spread w_j
/// along it: `z = Σ_j (z'_j / w_j) v_j`.
fn ray_dual_along(q: &[f64], dim: usize, b: &[f64], scaled: bool) -> Result<Option<RayDual>> {
    let m = dim - 1;
    let n = q.len() / dim;
    let (z_basis, projected) = across(q, dim, b);
    // Unscaled, the coordinates are the projections themselves (axes e_j, spreads 1).
    let (axes, coordinates, spread) = if scaled && m > 0 && n > 0 {
        principal_axes(&projected, n, m)
    } else {
        (crate::linalg::identity(m), projected, vec![1.0; m])
    };
    // A coordinate's rounding (~ε) is divided by its spread: the drift allowance below grows
    // by the same factor.
    let thinnest = spread.iter().copied().fold(1.0, f64::min);
    let mut a = Vec::with_capacity(n * dim);
    let mut rhs = Vec::with_capacity(n);
    for (i, x) in rows(q, dim).enumerate() {
        let y = &coordinates[i * m..(i + 1) * m];
        a.extend(y.iter().zip(&spread).map(|(yj, wj)| yj / wj));
        a.push(-1.0);
        rhs.push(-dot(x, b));
    }
    let mut c = vec![0.0; m + 1];
    c[m] = -1.0; // maximise -s
    let mut bound = 1e3;
    let mut previous: Option<Solved> = None;
    loop {
        let (x, duals) = match maximize_with_duals(&c, &a, &rhs, bound)? {
            Some(v) => (v.x, Some(v.duals)),
            None => match maximize(&c, &a, &rhs, bound, RAY_SEED)? {
                LpOutcome::Optimal { x, .. } => (x, None),
                LpOutcome::Infeasible => return Ok(None),
            },
        };
        let inside = x.iter().all(|v| v.abs() < 0.5 * bound);
        // On the box, either the dual is unbounded below (the line misses the hull, and s falls
        // as the box grows), or its optimal face reaches the box (a flat hull, or a line that
        // touches the hull at one face: λ* is unique, s stays). The smaller box's solution is
        // kept then. "Stays" allows for rounding: a point on the line has a Z-coordinate of
        // ~ε, not 0 (~ε / w_j once scaled), and at |z'| = bound that moves s by ~ε·bound / w_j.
        let face_on_box = !inside
            && previous.as_ref().is_some_and(|(p, _)| {
                x[m] >= p[m] - 1e-9 * (1.0 + p[m].abs()) - 16.0 * f64::EPSILON * bound / thinnest
            });
        let bounded = inside || face_on_box;
        if bounded || bound >= 1e12 {
            let (x, duals) = match previous {
                Some(p) if face_on_box => p,
                _ => (x, duals),
            };
            // a* = b + Zᵀ z*, z* = Σ_j (z'_j / w_j) v_j
            let mut z = vec![0.0; m];
            for ((zj, wj), v) in x[..m].iter().zip(&spread).zip(rows(&axes, m.max(1))) {
                z.iter_mut().zip(v).for_each(|(zk, vk)| *zk += zj / wj * vk);
            }
            let mut astar = b.to_vec();
            for (zk, zr) in z.iter().zip(rows(&z_basis, dim)) {
                astar.iter_mut().zip(zr).for_each(|(ai, zi)| *ai += zk * zi);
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
            return Ok(Some(RayDual {
                s: x[m],
                a: astar,
                bounded,
                weights,
            }));
        }
        previous = Some((x, duals));
        bound *= 1e3;
    }
}

/// An orthonormal basis Z of `b^⊥` (rows) and the points' coordinates in it, `(n, d - 1)`.
fn across(q: &[f64], dim: usize, b: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let z_basis = crate::linalg::complement_of_unit(b);
    let projected = rows(q, dim)
        .flat_map(|x| rows(&z_basis, dim).map(move |zr| dot(zr, x)))
        .collect();
    (z_basis, projected)
}

/// The principal axes v_j of `(n, m)` coordinates (rows), the coordinates along them, and the
/// points' spread `w_j = max_i |y_i·v_j|` along each (1 where it is rounding, [`THINNEST`]).
fn principal_axes(projected: &[f64], n: usize, m: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let axes = crate::svd::right_svd(projected, n, m).vectors;
    let coordinates: Vec<f64> = (0..n)
        .flat_map(|i| {
            let y = &projected[i * m..(i + 1) * m];
            rows(&axes, m).map(move |v| dot(y, v))
        })
        .collect();
    let spread: Vec<f64> = (0..m)
        .map(|j| {
            let width = (0..n).fold(0.0, |w: f64, i| w.max(coordinates[i * m + j].abs()));
            if width > THINNEST {
                width
            } else {
                1.0
            }
        })
        .collect();
    (axes, coordinates, spread)
}

/// Spreads below this (of points of norm <= 1) are rounding, and such an axis of `b^⊥` is left
/// unscaled: the hull is flat there.
const THINNEST: f64 = 1e-12;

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
    let shifted = translated(
        tight.iter().map(|&i| &q[i * dim..(i + 1) * dim]),
        b,
        -dual.s,
    );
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
    let bn = tol::finite_scale(direction, dim, "direction")?;
    if bn == 0.0 {
        return Err(invalid("direction", "must not be zero"));
    }
    let scale = tol::finite_scale(points, dim, "points")?;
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
    let mut q: Vec<f64> = points.iter().map(|x| x / scale).collect();
    // A hull thin along the line itself has a λ* as small as it is thin, below the LP's
    // absolute tolerances. λ is linear in the points' coordinate along b, so that coordinate
    // is stretched to the points' extent first (the same support and weights), and λ shrunk
    // back after.
    let along = rows(&q, dim)
        .map(|x| dot(x, &b).abs())
        .fold(0.0_f64, f64::max);
    let stretch = if along > 0.0 && along < THIN_ALONG {
        for x in q.chunks_exact_mut(dim) {
            let t = dot(x, &b) * (1.0 / along - 1.0);
            x.iter_mut().zip(&b).for_each(|(xi, bi)| *xi += t * bi);
        }
        along
    } else {
        1.0
    };
    let hit = shoot(&q, dim, &b)?;
    Ok(hit.map(|(lambda, support, weights)| RayHit {
        lambda: lambda * stretch * scale / bn,
        support,
        weights,
    }))
}

/// The points' extent along the line, relative to their scale, below which [`ray_shoot`]
/// stretches it to 1.
const THIN_ALONG: f64 = 1e-3;

/// Whether `s >= max_i a·q_i` (to 1e-9, and the rounding of products with a large `a`): the
/// LP's optimum is feasible for the dual, so s bounds λ* from above. The LP's own rows hold
/// that to its tolerance while `|a|` stays moderate; only a large `a` (a hull thin across the
/// line, |z*| up to the inverse of its thickness) is measured.
pub(crate) fn dual_feasible(q: &[f64], dim: usize, dual: &RayDual) -> bool {
    let length = norm(&dual.a);
    if length <= WELL_SCALED {
        return true;
    }
    let slack = 1e-9 + 64.0 * f64::EPSILON * length;
    rows(q, dim).all(|x| dot(x, &dual.a) <= dual.s + slack)
}

/// Whether a large dual `a* = b + Zᵀz*` (a hull thin across the line: `|z*|` up to the inverse of
/// its thickness) still meets the LP's normalisation `a*·b = 1` to 1e-7. Z is orthogonal to b only
/// to rounding, so `a*·b` drifts by ~ε|z*|, and the LP's rows (of points of norm <= 1) are rounded
/// as much: a drift beyond what a thin hull's λ is determined to anyway leaves s the optimum of
/// another problem. It was 1.8e-5 below λ* on a tetrahedron 1.4e-8 thin (the line through a vertex,
/// `a*·b - 1 = -1.5e-5`) while passing [`dual_feasible`] and the weights' check, which cannot tell
/// a point of a line along such a hull from a point of the hull. The next try (the scaled LP, then
/// distances) answers those. Asked only of an `a*` longer than [`WELL_SCALED`].
fn normalised(b: &[f64], dual: &RayDual) -> bool {
    (dot(&dual.a, b) - 1.0).abs() <= 1e-7
}

/// `|a*|` up to which the LP's rows vouch for its dual feasibility ([`dual_feasible`]).
const WELL_SCALED: f64 = 1e3;

/// A ray's far end as [`shoot`] finds it: `(λ, support, weights)`.
type Shot = (f64, Vec<usize>, Vec<f64>);

/// `(λ, support, weights)` for points `q` of norm <= 1 and a unit `b`.
/// The dual's s is λ* once weights on its tight points place s·b in their hull (checked to
/// 1e-9) and its a* has every `a*·q_i <= s` ([`dual_feasible`]) with `a*·b = 1` to 1e-7
/// ([`normalised`]): a miss, or a certificate that fails, gets the scaled LP's second try.
fn shoot(q: &[f64], dim: usize, b: &[f64]) -> Result<Option<Shot>> {
    // Built once, and only for a hull thin across the line (an SVD of the projections).
    let frame = std::cell::OnceCell::new();
    let frame = || frame.get_or_init(|| ScaledFrame::of(q, dim, b));
    let hit = |dual: RayDual| -> Option<Shot> {
        let large = norm(&dual.a) > WELL_SCALED;
        if !dual.bounded || !dual_feasible(q, dim, &dual) || (large && !normalised(b, &dual)) {
            return None;
        }
        let weights = tight_weights(q, dim, b, &dual)?;
        if large && !frame().places(&weights) {
            return None;
        }
        let (support, weights) = weights.into_iter().unzip();
        Some((dual.s, support, weights))
    };
    if let Some(found) = ray_dual(q, dim, b)?.and_then(hit) {
        return Ok(Some(found));
    }
    if let Some(found) = ray_dual_scaled(q, dim, b)?.and_then(hit) {
        return Ok(Some(found));
    }
    shoot_by_distances(q, dim, b, frame())
}

/// Distances below this (of points of norm <= 1) put a point in the hull.
const MEMBERSHIP: f64 = 1e-11;

/// The points' projections onto `b^⊥` (`(n, d - 1)`), and their coordinates in the frame where
/// a hull thin across the line is not (along the principal axes of the projections, each
/// divided by the spread there, as [`ray_dual_scaled`]), the spreads, and the distance that
/// counts as membership there: [`MEMBERSHIP`] and the inputs' rounding divided by the
/// thinnest spread.
struct ScaledFrame {
    projected: Vec<f64>,
    coordinates: Vec<f64>,
    spread: Vec<f64>,
    allowance: f64,
}

impl ScaledFrame {
    fn of(q: &[f64], dim: usize, b: &[f64]) -> Self {
        let (m, n) = (dim - 1, q.len() / dim);
        let (_, projected) = across(q, dim, b);
        let (coordinates, spread) = if m > 0 {
            let (_, coordinates, spread) = principal_axes(&projected, n, m);
            (coordinates, spread)
        } else {
            (Vec::new(), Vec::new())
        };
        let thinnest = spread.iter().copied().fold(1.0, f64::min);
        ScaledFrame {
            projected,
            coordinates,
            spread,
            allowance: MEMBERSHIP + 8.0 * f64::EPSILON / thinnest,
        }
    }

    /// Whether `weights` place `s·b` among the points here too, where only the part across b
    /// can miss (`s·b` has none): `|Σ w_i y_i / spread| <= allowance`. The check on the points
    /// as given (to 1e-9) cannot tell a point of a line along a hull thin across it from a
    /// point of the hull; a triangle 2e-9 thin, the line along it, got λ 2.4× too long.
    fn places(&self, weights: &[(usize, f64)]) -> bool {
        let m = self.spread.len();
        let mut across_b = vec![0.0; m];
        for &(i, wi) in weights {
            let y = &self.coordinates[i * m..(i + 1) * m];
            for ((r, yj), wj) in across_b.iter_mut().zip(y).zip(&self.spread) {
                *r += wi * yj / wj;
            }
        }
        norm(&across_b) <= self.allowance
    }
}

/// The last word when neither LP certifies its answer (a line through a vertex or along a
/// face of a hull thin across it): whether the line meets conv(q), then λ* by bisection on
/// whether `λ·b` is in the hull, from a point of the hull on the line up to `max_i b·q_i`.
///
/// A point is in the hull when Wolfe's distance is within [`MEMBERSHIP`] twice: as given, and
/// in a frame where the hull is not thin (across b, the coordinates along the principal axes
/// of the projections onto `b^⊥`, each divided by the points' spread there, as
/// [`ray_dual_scaled`]; that map fixes every `λ·b`, so λ* is the same). There the allowance
/// grows by the inputs' rounding divided by the thinnest spread: where the line touches a
/// vertex, only rounding separates them. The given frame alone would take points beyond a
/// thin hull's face for points in it (λ 3 % too long, where the line leaves the hull along
/// its thin direction); the scaled frame alone would take a line through a vertex for a miss.
/// About 45 pairs of nearest-point runs: slow beside the LP, but only where the LP's
/// certificates failed. A miss is certified by a nearest point, which separates the line
/// from the hull.
fn shoot_by_distances(
    q: &[f64],
    dim: usize,
    b: &[f64],
    frame: &ScaledFrame,
) -> Result<Option<Shot>> {
    let (m, n) = (dim - 1, q.len() / dim);
    let (projected, coordinates, spread) = (&frame.projected, &frame.coordinates, &frame.spread);
    let allowance = frame.allowance;
    let along_b: Vec<f64> = rows(q, dim).map(|x| dot(x, b)).collect();
    // The points as given (λ·b moved to the origin), and in the scaled frame (λ·b there is
    // λ·e_0).
    let given = |lambda: f64| translated(rows(q, dim), b, -lambda);
    let scaled = |lambda: Option<f64>| -> Vec<f64> {
        (0..n)
            .flat_map(|i| {
                let y = &coordinates[i * m..(i + 1) * m];
                let first = lambda.map(|l| along_b[i] - l);
                first
                    .into_iter()
                    .chain(y.iter().zip(spread).map(|(c, w)| c / w))
            })
            .collect()
    };
    let near = |points: &[f64], d: usize, within: f64| {
        let (np, w) = nearest_point_of(points, d);
        (np.distance <= within).then_some(w)
    };
    let on_line = if m == 0 {
        vec![(0, 1.0)]
    } else {
        let Some(w) = near(&scaled(None), m, allowance).and(near(projected, m, MEMBERSHIP)) else {
            return Ok(None);
        };
        w
    };
    let member = |lambda: f64| {
        near(&scaled(Some(lambda)), dim, allowance)?;
        near(&given(lambda), dim, MEMBERSHIP)
    };
    let mut lo: f64 = on_line.iter().map(|&(i, wi)| wi * along_b[i]).sum();
    let mut best = on_line;
    let mut hi = along_b.iter().copied().fold(lo, f64::max);
    for _ in 0..64 {
        if hi - lo <= 1e-13 * (1.0 + hi.abs()) {
            break;
        }
        crate::interrupt::poll()?;
        let mid = 0.5 * (lo + hi);
        match member(mid) {
            Some(w) => (lo, best) = (mid, w),
            None => hi = mid,
        }
    }
    let (support, weights) = best.into_iter().unzip();
    Ok(Some((lo, support, weights)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrench::WrenchSystem;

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

    /// A tetrahedron 1.4e-8 of its size thin and the ray through (the rounding of) its last
    /// vertex: λ* = 1 + 4.7e-11 on these numbers, in exact arithmetic. The first LP's a* is
    /// 1e9 long and fails its weights; the scaled LP's is 1.8e11 long, with `a*·b = 1 - 1.5e-5`,
    /// and its s (λ = 1 - 1.8e-5) passed both of its checks.
    #[test]
    fn a_dual_that_lost_its_normalisation_is_not_taken() {
        #[rustfmt::skip]
        let pts = [
            0.06982351554688329, 0.9481642892879913, 0.055421418349077434,
            1.8186301587720588, 0.33206247136891925, 1.2251771705942052,
            -1.140898158504302, -1.8194106250747608, -0.7830394490507976,
            0.35072047054121747, 0.3003490555534206, 0.2383915133885794,
        ];
        let b = [0.35072047054121747, 0.3003490555534207, 0.2383915133885794];
        let lambda = lambda_of(&pts, 3, &b);
        assert!((lambda - 1.0).abs() < 5e-6, "{lambda}");
    }

    /// λ of a ray that meets the hull.
    fn lambda_of(pts: &[f64], dim: usize, b: &[f64]) -> f64 {
        ray_shoot(pts, dim, b)
            .unwrap()
            .expect("the line meets the hull")
            .lambda
    }

    /// Points in the plane z = 0 but for two at z = t and two at -t, shot along z: the hull is
    /// the t = 1 hull under diag(1, 1, t), so λ* = t λ*(1) exactly. λ of such a hull thin along
    /// the line fell below the LP's absolute tolerances (0 at t = 1e-8 in R^6).
    #[test]
    fn a_hull_thin_along_the_line_scales_exactly() {
        let mut rng = crate::lp::SplitMix::new(23);
        let mut pts: Vec<f64> = (0..40 * 3).map(|_| rng.unit() - 0.5).collect();
        pts.chunks_exact_mut(3).for_each(|p| p[2] = 0.0);
        let mut at = |t: f64| {
            for (k, p) in pts.chunks_exact_mut(3).take(4).enumerate() {
                p[2] = if k < 2 { t } else { -t };
            }
            lambda_of(&pts, 3, &[0.0, 0.0, 1.0])
        };
        let unit = at(1.0);
        assert!(unit > 0.0);
        for t in [1e-4, 1e-8, 1e-10, 1e-13] {
            let lambda = at(t);
            assert!(
                (lambda / t - unit).abs() <= 1e-12 * unit,
                "t = {t}: {lambda}"
            );
        }
    }

    /// A triangle 2e-9 of its size thin, the line along it: λ* = 4.0083285 on these numbers, in
    /// exact arithmetic. The first LP's s (λ = 9.70) passed its checks, the weights' among them:
    /// the point they weigh is within 1e-9 of the line there.
    #[test]
    fn weights_are_checked_across_a_thin_hull() {
        #[rustfmt::skip]
        let pts = [
            -1.6367225433803663, -2.3562069175039237,
            0.11340453768614167, 0.16325586659898456,
            -0.6060258205696106, -0.8724277922141729,
        ];
        let lambda = lambda_of(&pts, 2, &[-0.12288556379234776, -0.17690464182342683]);
        assert!((lambda - 4.0083285).abs() < 1e-5, "{lambda}");
    }

    /// A triangle 1e-8 of its size thin, nearly on a line through the origin, and the ray
    /// through its first vertex (which the unflattened triangle has λ* = 1 at). Both LPs fail
    /// their certificates here, and the line was reported as missing the hull.
    #[test]
    fn a_line_through_a_vertex_of_a_thin_hull() {
        let pts = [
            -0.427447283768711,
            -0.309496604743549,
            -0.7852227075172952,
            -0.5685467791095435,
            -1.4040693130666697,
            -1.0166276205053437,
        ];
        let hit = ray_shoot(&pts, 2, &pts[..2])
            .unwrap()
            .expect("the ray hits its vertex");
        assert!((hit.lambda - 1.0).abs() < 1e-6, "{}", hit.lambda);
        let mut at = [0.0; 2];
        for (&i, &w) in hit.support.iter().zip(&hit.weights) {
            at.iter_mut()
                .zip(&pts[2 * i..2 * i + 2])
                .for_each(|(a, p)| *a += w * p);
        }
        for (a, p) in at.iter().zip(&pts[..2]) {
            assert!((a - hit.lambda * p).abs() < 1e-9, "{at:?}");
        }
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

    #[test]
    fn a_hull_thin_across_the_line() {
        // A fuzzed closure set 1e-7 of its size thick across the ray, which meets the far side
        // at λ = 0.48160481727 (scipy's linprog): the dual's coefficients across the line are
        // ~1e-9 and its optimum |z*| ~ 1e8, and the LP had returned a box corner, so the line
        // read as a miss (and the closed set as open).
        let pts = [
            -1.0,
            1.9039176042948083e-08,
            -0.44226780738064514,
            -2.1548139204614877e-08,
            -0.2738067703564078,
            6.82555991709822e-08,
            -0.690476865346416,
            -3.6659497018620696e-08,
            0.5000770210897358,
            -1.733572221644023e-08,
            0.2740533023534273,
            4.802504660447548e-08,
        ];
        let b = [0.9999999999999993, -3.661828596771726e-08];
        let hit = ray_shoot(&pts, 2, &b).unwrap().unwrap();
        assert!(
            (hit.lambda - 0.481_604_817_273_317_9).abs() < 1e-9,
            "{hit:?}"
        );
        let ws = WrenchSystem::unisense_only(2, pts.to_vec()).unwrap();
        assert!(crate::closure(&ws).unwrap().closed);
    }
}
