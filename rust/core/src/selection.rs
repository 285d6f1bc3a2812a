//! Quantitative Steinitz selection (paper, sections 3 and 7.2): from X ⊆ R^d with
//! 0 ∈ int conv X, choose a few points Y ⊆ X whose residual radius r(Y) stays a large fraction of
//! r(X). Every method works at unit scale (selection is invariant under positive scaling) and
//! only through ray-shooting LPs ([`crate::ray`]) and hulls of small sets.
//!
//! * [`bkp`] — Theorem 3.3 (Bárány, Katchalski and Pach), at most 2d points. Shoot rays from 0
//!   through the d + 1 vertices of a regular simplex; the at most d points holding each far end
//!   form Y' (at most d(d + 1) points, conv Y' ⊇ the simplex inscribed in the residual ball).
//!   Among the facets P_i of conv Y' (triangulated), take P_1 whose cone pos P_1 holds the
//!   largest spherical cap, of angular radius α around the unit vector c; add the at most d
//!   points holding the far end of the ray along −c. Then 0 ∈ int conv Y: −(−c) = c lies in the
//!   interior of pos P_1. The extraction of the proof loses the sentence choosing the second
//!   ray; the rest of it (α is the angle to the facets of pos P_1, the bound is in terms of α)
//!   fixes it as the centre of that cap. The paper picks P_1 by the largest spherical area and
//!   bounds α from below through it; the facet of largest α is at least as good for that bound,
//!   and α is exact: for the cone on the rows y_j of V, with g_j the columns of V^(-1)
//!   (g_j·y_i = δ_ij), the point equidistant from the d facet hyperplanes is
//!   c ∝ s = Σ |g_j| y_j with sin α = 1/|s|. Guarantee: r(Y) > d^(-2d) r(X).
//! * [`kmy`] — Lemma 3.4 (Kirkpatrick, Mishra and Yap): a k × … × k grid (coordinates multiples
//!   of 2/(k − 1)) on each of the 2d faces of the cube [−1, 1]^d with 2 d² k^(d−1) <= m, one ray
//!   per grid point (grid points on shared edges once), the at most d points holding each far
//!   end: |Y| <= m. Beyond Lemma 3.4's bound (for m >= 13^d d^((d+3)/2) only) the grid always
//!   contains the 2^d cube vertices, whose far ends lie at distance >= r(X) along the directions
//!   (±1, …, ±1)/√d; their hull holds the cube of half-width r(X)/√d, so r(Y) >= r(X)/√d for
//!   every admissible m.
//! * [`greedy`] — no guarantee beyond closure: the Steinitz set ([`crate::qst::steinitz`]), then
//!   repeatedly the point of X farthest along the normal of the facet of conv Y nearest the
//!   origin, while that point lies beyond it.
//! * [`exhaustive`] — every m-subset, scored in parallel: the exact optimum r_d(m, X).

use nalgebra::DMatrix;

use crate::error::{invalid, Error, Result};
use crate::expand::{hull_facets, residual_radius, ExpandOptions};
use crate::linalg::{dot, norm};
use crate::parallel::map_indexed;
use crate::qst::{interior, steinitz_of_interior, unit_scaled_interior};
use crate::ray::ray_shoot;
use crate::support::PointHull;

/// The most rays the K.M.Y. grid may shoot and the most subsets an exhaustive search may score.
pub const WORK_LIMIT: usize = 200_000;

/// The most facets conv Y' may have in the B.K.P. construction (at most C(d(d+1), d); in
/// practice far fewer).
const BKP_MAX_FACETS: usize = 1_000_000;

/// A B.K.P. selection: the sorted indices and the angular radius α of the cap in pos P_1.
#[derive(Debug, Clone, PartialEq)]
pub struct Bkp {
    pub indices: Vec<usize>,
    pub alpha: f64,
}

/// The d + 1 unit vertices of a regular simplex centred at 0 in R^d (the Helmert basis of the
/// hyperplane Σ x = 0 in R^(d+1), applied to its standard simplex).
fn regular_simplex(d: usize) -> Vec<Vec<f64>> {
    (0..=d)
        .map(|i| {
            let v: Vec<f64> = (1..=d)
                .map(|j| {
                    let h = 1.0 / ((j * (j + 1)) as f64).sqrt();
                    match i.cmp(&j) {
                        std::cmp::Ordering::Less => h,
                        std::cmp::Ordering::Equal => -(j as f64) * h,
                        std::cmp::Ordering::Greater => 0.0,
                    }
                })
                .collect();
            let n = norm(&v);
            v.into_iter().map(|x| x / n).collect()
        })
        .collect()
}

/// The support of the ray from 0 along `u` (0 is interior, so every ray meets the boundary).
fn hit(points: &[f64], dim: usize, u: &[f64]) -> Result<Vec<usize>> {
    ray_shoot(points, dim, u)?
        .map(|h| h.support)
        .ok_or_else(|| Error::Numerical("a ray from an interior origin missed the hull".into()))
}

fn rows_of(points: &[f64], dim: usize, idx: &[usize]) -> Vec<f64> {
    idx.iter()
        .flat_map(|&i| points[i * dim..(i + 1) * dim].iter().copied())
        .collect()
}

/// `(sin α, c)` of the largest equidistant cap in the cone on the rows of `v` (module docs);
/// `None` when the rows are linearly dependent.
fn cone_cap(v: &[f64], d: usize) -> Option<(f64, Vec<f64>)> {
    // LU, not `try_inverse`: that takes cofactors in d <= 4, inaccurate for a thin cone.
    let inv = DMatrix::from_row_slice(d, d, v).lu().try_inverse()?;
    let mut s = vec![0.0; d];
    for (j, y) in v.chunks_exact(d).enumerate() {
        let gj = inv.column(j).norm();
        s.iter_mut().zip(y).for_each(|(a, b)| *a += gj * b);
    }
    let sn = norm(&s);
    if !(sn.is_finite() && sn > 0.0) {
        return None;
    }
    Some((1.0 / sn, s.into_iter().map(|x| x / sn).collect()))
}

/// Theorem 3.3's construction (module docs): at most `2 * dim` sorted row indices of `points`
/// (row-major `(n, dim)`) keeping 0 interior, and the cap's α.
pub fn bkp(points: &[f64], dim: usize) -> Result<Bkp> {
    let p = unit_scaled_interior(points, dim)?;
    let n = p.len() / dim;
    let mut y1: Vec<usize> = Vec::new();
    for u in regular_simplex(dim) {
        y1.extend(hit(&p, dim, &u)?);
    }
    y1.sort_unstable();
    y1.dedup();
    let coords = rows_of(&p, dim, &y1);
    let facets = hull_facets(&coords, dim, BKP_MAX_FACETS)?
        .ok_or_else(|| Error::Numerical("bkp: conv Y' is flat".into()))?;
    let mut caps: Vec<(f64, Vec<f64>, Vec<usize>)> = facets
        .into_iter()
        .filter_map(|f| {
            let verts: Vec<usize> = f.iter().map(|&k| y1[k]).collect();
            cone_cap(&rows_of(&p, dim, &verts), dim).map(|(sa, c)| (sa, c, verts))
        })
        .collect();
    // Largest cap first; ties by vertex list, so the choice does not depend on facet order.
    caps.sort_by(|a, b| b.0.total_cmp(&a.0).then_with(|| a.2.cmp(&b.2)));
    for (sin_alpha, c, verts) in caps {
        let minus: Vec<f64> = c.iter().map(|x| -x).collect();
        let mut idx = verts;
        idx.extend(hit(&p, dim, &minus)?);
        idx.sort_unstable();
        idx.dedup();
        if idx.len() <= 2 * dim && interior(&p, dim, &idx)? {
            return Ok(Bkp {
                indices: idx,
                alpha: sin_alpha.clamp(0.0, 1.0).asin(),
            });
        }
    }
    if n <= 2 * dim {
        return Ok(Bkp {
            indices: (0..n).collect(),
            alpha: 0.0,
        });
    }
    Err(Error::Numerical(
        "bkp: no facet of conv Y' gave an interior selection (degenerate input)".into(),
    ))
}

/// The K.M.Y. grid size: the largest k with 2 d² k^(d−1) <= m (d >= 2).
fn kmy_grid_size(d: usize, m: usize) -> usize {
    let fits = |k: usize| {
        (0..d - 1)
            .try_fold(2 * d * d, |acc: usize, _| acc.checked_mul(k))
            .is_some_and(|c| c <= m)
    };
    // The float estimate, then exact steps around it (no loop over k itself: m may be huge).
    let mut k = ((m as f64 / (2 * d * d) as f64).powf(1.0 / (d - 1) as f64)) as usize;
    while k > 0 && !fits(k) {
        k -= 1;
    }
    while fits(k + 1) {
        k += 1;
    }
    k
}

/// The smallest m the K.M.Y. grid accepts in dimension `d`: 2 d² 2^(d−1) (2 for d = 1).
pub fn kmy_minimum(d: usize) -> usize {
    if d <= 1 {
        2
    } else {
        (2 * d * d) << (d - 1)
    }
}

/// Lemma 3.4's construction (module docs): sorted row indices of `points`, at most `m`.
pub fn kmy(points: &[f64], dim: usize, m: usize) -> Result<Vec<usize>> {
    let p = unit_scaled_interior(points, dim)?;
    let need = kmy_minimum(dim);
    if m < need {
        return Err(invalid(
            "m",
            format!("the K.M.Y. grid needs m >= 2 d^2 2^(d-1) = {need} for d = {dim}"),
        ));
    }
    let rays: Vec<Vec<f64>> = if dim == 1 {
        vec![vec![1.0], vec![-1.0]]
    } else {
        let k = kmy_grid_size(dim, m);
        let per_face = k.checked_pow(dim as u32 - 1).unwrap_or(usize::MAX);
        if per_face.saturating_mul(2 * dim) > WORK_LIMIT {
            return Err(invalid(
                "m",
                format!("the K.M.Y. grid would shoot more than {WORK_LIMIT} rays"),
            ));
        }
        let tick = |i: usize| -1.0 + 2.0 * i as f64 / (k - 1) as f64;
        let mut rays = Vec::with_capacity(2 * dim * per_face);
        for axis in 0..dim {
            for sign in [-1.0, 1.0] {
                for mut code in 0..per_face {
                    let mut b = vec![0.0; dim];
                    for (_, x) in b.iter_mut().enumerate().filter(|&(j, _)| j != axis) {
                        *x = tick(code % k);
                        code /= k;
                    }
                    b[axis] = sign;
                    // A point on a shared edge belongs to the face of the smallest such axis.
                    if b[..axis].iter().any(|x| x.abs() == 1.0) {
                        continue;
                    }
                    rays.push(b);
                }
            }
        }
        rays
    };
    let hits = map_indexed(rays.len(), None, |i| hit(&p, dim, &rays[i]))?;
    let mut idx: Vec<usize> = hits.into_iter().flatten().collect();
    idx.sort_unstable();
    idx.dedup();
    Ok(idx)
}

/// The residual radius of the listed rows and the outer normal of the facet attaining it.
fn radius_and_normal(p: &[f64], dim: usize, idx: &[usize]) -> Result<(f64, Vec<f64>)> {
    let sub = rows_of(p, dim, idx);
    let e = residual_radius(&PointHull::new(&sub, dim), &ExpandOptions::default())?;
    Ok((e.upper, e.direction))
}

/// The greedy selection (module docs): at most `m` sorted row indices.
pub fn greedy(points: &[f64], dim: usize, m: usize, seed: u64) -> Result<Vec<usize>> {
    let p = unit_scaled_interior(points, dim)?;
    let n = p.len() / dim;
    let mut chosen = steinitz_of_interior(&p, dim, seed)?;
    if chosen.len() > m {
        return exhaustive_among(&p, dim, &chosen, m);
    }
    let mut taken = vec![false; n];
    chosen.iter().for_each(|&i| taken[i] = true);
    while chosen.len() < m.min(n) {
        let (r, u) = radius_and_normal(&p, dim, &chosen)?;
        let best = (0..n)
            .filter(|&i| !taken[i])
            .map(|i| (i, dot(&p[i * dim..(i + 1) * dim], &u)))
            .max_by(|a, b| a.1.total_cmp(&b.1).then_with(|| b.0.cmp(&a.0)));
        match best {
            Some((j, s)) if s > r * (1.0 + 1e-12) => {
                taken[j] = true;
                chosen.push(j);
            }
            _ => break, // nothing beyond the weakest facet: r(Y) = r(X) already
        }
    }
    chosen.sort_unstable();
    Ok(chosen)
}

/// The exhaustive selection: the m-subset of largest residual radius (`m >= n` gives all).
pub fn exhaustive(points: &[f64], dim: usize, m: usize) -> Result<Vec<usize>> {
    let p = unit_scaled_interior(points, dim)?;
    let all: Vec<usize> = (0..p.len() / dim).collect();
    exhaustive_among(&p, dim, &all, m)
}

fn exhaustive_among(p: &[f64], dim: usize, pool: &[usize], m: usize) -> Result<Vec<usize>> {
    let m = m.min(pool.len());
    let count = crate::brute::binomial(pool.len(), m);
    if count > WORK_LIMIT as f64 {
        return Err(invalid(
            "m",
            format!("{count} subsets of size {m} exceed the exhaustive limit {WORK_LIMIT}"),
        ));
    }
    let mut subsets: Vec<Vec<usize>> = Vec::with_capacity(count as usize);
    let mut idx: Vec<usize> = (0..m).collect();
    loop {
        subsets.push(idx.iter().map(|&i| pool[i]).collect());
        if !crate::brute::next_subset(&mut idx, pool.len()) {
            break;
        }
    }
    let radii = map_indexed(subsets.len(), None, |i| {
        radius_and_normal(p, dim, &subsets[i]).map(|(r, _)| r)
    })?;
    // The first subset of largest radius (lexicographic order), whatever the thread count.
    let best = (0..subsets.len())
        .max_by(|&a, &b| radii[a].total_cmp(&radii[b]).then_with(|| b.cmp(&a)))
        .unwrap_or(0);
    let mut out = subsets.swap_remove(best);
    out.sort_unstable();
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lp::SplitMix;
    use crate::qst::gaussian;

    fn radius(p: &[f64], d: usize, idx: &[usize]) -> f64 {
        radius_and_normal(p, d, idx).unwrap().0
    }

    /// Gaussian points shifted off-centre (so the hull is lopsided), origin interior.
    fn cloud(rng: &mut SplitMix, n: usize, d: usize) -> Vec<f64> {
        loop {
            let p: Vec<f64> = (0..n * d).map(|_| gaussian(rng) + 0.4).collect();
            if unit_scaled_interior(&p, d).is_ok() {
                return p;
            }
        }
    }

    #[test]
    fn regular_simplex_is_regular() {
        for d in 1..=6 {
            let v = regular_simplex(d);
            assert_eq!(v.len(), d + 1);
            for (i, a) in v.iter().enumerate() {
                assert!((norm(a) - 1.0).abs() < 1e-12);
                for b in &v[i + 1..] {
                    assert!((dot(a, b) + 1.0 / d as f64).abs() < 1e-12, "d={d}");
                }
            }
        }
    }

    #[test]
    fn cone_cap_is_equidistant_from_the_cone_facets() {
        let mut rng = SplitMix::new(5);
        let (s, c) = cone_cap(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], 3).unwrap();
        assert!((s - 1.0 / 3f64.sqrt()).abs() < 1e-12 && c.iter().all(|x| *x > 0.0));
        for d in 2..=6 {
            let v: Vec<f64> = (0..d * d).map(|_| gaussian(&mut rng)).collect();
            let (s, c) = cone_cap(&v, d).unwrap();
            let inv = DMatrix::from_row_slice(d, d, &v)
                .lu()
                .try_inverse()
                .unwrap();
            for j in 0..d {
                let g = inv.column(j);
                let dist = (0..d).map(|k| g[k] * c[k]).sum::<f64>() / g.norm();
                assert!((dist - s).abs() < 1e-9, "d={d} j={j}: {dist} vs {s}");
            }
        }
    }

    #[test]
    fn bkp_keeps_the_origin_interior_with_at_most_2d_points() {
        let mut rng = SplitMix::new(11);
        for d in [2usize, 3, 4, 6] {
            for trial in 0..8 {
                let p = cloud(&mut rng, 30 + 20 * trial, d);
                let sel = bkp(&p, d).unwrap();
                assert!(sel.indices.len() <= 2 * d, "d={d}: {:?}", sel.indices);
                assert!(sel.alpha > 0.0 && sel.alpha <= std::f64::consts::FRAC_PI_2);
                let all: Vec<usize> = (0..p.len() / d).collect();
                let ratio = radius(&p, d, &sel.indices) / radius(&p, d, &all);
                assert!(ratio > (d as f64).powi(-2 * d as i32), "d={d}: {ratio}");
                assert_eq!(bkp(&p, d).unwrap(), sel, "deterministic");
            }
        }
    }

    #[test]
    fn bkp_on_the_cross_polytope_and_a_cube() {
        let cross = crate::fixtures::cross_polytope(6);
        assert_eq!(bkp(&cross, 6).unwrap().indices, (0..12).collect::<Vec<_>>());
        let cube = crate::fixtures::cube(4);
        let sel = bkp(&cube, 4).unwrap();
        assert!(sel.indices.len() <= 8 && interior(&cube, 4, &sel.indices).unwrap());
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(40))]
        /// K.M.Y.: at most m points and r(Y) >= r(X)/√d (the cube-vertex rays, module docs).
        #[test]
        fn kmy_holds_the_cube_vertex_bound(d in 2usize..=4, extra in 0usize..3, seed in 0u64..1000) {
            let mut rng = SplitMix::new(seed);
            let p = cloud(&mut rng, 200, d);
            let m = kmy_minimum(d) * (1 + extra) + extra;
            let idx = kmy(&p, d, m).unwrap();
            proptest::prop_assert!(idx.len() <= m);
            let all: Vec<usize> = (0..200).collect();
            let (ry, rx) = (radius(&p, d, &idx), radius(&p, d, &all));
            proptest::prop_assert!(ry >= rx / (d as f64).sqrt() * (1.0 - 1e-9), "{ry} vs {rx}");
        }

        /// Greedy: at most m points, 0 interior, never worse than its Steinitz start.
        #[test]
        fn greedy_improves_on_steinitz(d in 2usize..=4, m in 4usize..16, seed in 0u64..1000) {
            let mut rng = SplitMix::new(seed);
            let p = cloud(&mut rng, 60, d);
            let idx = greedy(&p, d, m, seed).unwrap();
            proptest::prop_assert!(idx.len() <= m);
            proptest::prop_assert!(m < 2 * d || interior(&p, d, &idx).unwrap());
            if m >= 2 * d {
                let start = crate::qst::steinitz(&p, d, seed).unwrap();
                proptest::prop_assert!(radius(&p, d, &idx) >= radius(&p, d, &start) * (1.0 - 1e-12));
            }
        }
    }

    #[test]
    fn grid_size_and_errors() {
        assert_eq!(kmy_minimum(6), 2304);
        assert_eq!(kmy_grid_size(3, 72), 2);
        assert_eq!(kmy_grid_size(3, 161), 2);
        assert_eq!(kmy_grid_size(3, 162), 3);
        assert_eq!(kmy_grid_size(2, 8_000_000_000_000), 1_000_000_000_000);
        assert_eq!(kmy_grid_size(6, usize::MAX), 3_031);
        assert_eq!(kmy_grid_size(6, 2303), 1);
        let mut rng = SplitMix::new(1);
        let p = cloud(&mut rng, 50, 3);
        assert!(matches!(
            kmy(&p, 3, 71),
            Err(Error::InvalidInput { name: "m", .. })
        ));
        assert!(matches!(
            kmy(&p, 3, 1 << 40),
            Err(Error::InvalidInput { name: "m", .. })
        ));
        assert!(matches!(
            exhaustive(&p, 3, 25),
            Err(Error::InvalidInput { name: "m", .. })
        ));
        let outside: Vec<f64> = p.iter().map(|x| x.abs() + 1.0).collect();
        assert!(matches!(
            bkp(&outside, 3),
            Err(Error::InvalidInput { name: "points", .. })
        ));
    }

    #[test]
    fn exhaustive_beats_every_other_method() {
        let mut rng = SplitMix::new(2);
        let p = cloud(&mut rng, 12, 3);
        let best = radius(&p, 3, &exhaustive(&p, 3, 6).unwrap());
        for idx in [bkp(&p, 3).unwrap().indices, greedy(&p, 3, 6, 0).unwrap()] {
            assert!(radius(&p, 3, &idx) <= best * (1.0 + 1e-12));
        }
    }
}
