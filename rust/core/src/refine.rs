//! A small χ_con radius (section 2.3) to the precision of its input.
//!
//! The expansion and the reference enumeration measure a facet's offset `n·p` in floating
//! point, with terms of the points' scale S, so the radius r carries an error of a few eps·S:
//! a relative error of eps·S/r, 1e-7 for a set whose radius is 1e-9 of its size (a thin set).
//! Here the facet's plane `{x : a·x = 1}` through d of its points (`a = n / r`; relative to the
//! ball's centre, for an offset) is solved again, by iterative refinement whose residuals
//! `1 - P a` are compensated dot products (Ogita, Rump and Oishi's Dot2: the products split
//! exactly by a fused multiply-add, the sums by TwoSum). `1 / |a|` is then the plane's distance
//! to a few eps of r; every point is checked beneath the plane to within the rounding of `a`,
//! and the result kept only where it is within the rounding of the measured radius (a plane
//! through points that do not span the facet fails one or the other). (The support along the
//! refined normal is no better than the measured one: a direction rounded to eps moves the
//! support by eps·S.)

use crate::expand::BallNorm;
use crate::linalg::{dot, inverse, norm, rows};
use crate::tol;

/// Radii above this fraction of the scale are exact to better than 1e-9 relative as measured,
/// and are not refined.
pub const REFINED_BELOW: f64 = 1e-6;

/// How near the measured support a point is taken to be on the facet, relative to the scale:
/// well above the error of a measured facet normal (the expansion's facets are flat to 1e-13
/// of it).
const NEAR: f64 = 1e-12;

/// The rounding of a measured offset or support value, relative to the scale: a refined
/// radius differs from the measured one by less, and no point is beyond the refined plane by
/// more, unless the points chosen do not span the facet.
const MEASURED: f64 = 16.0 * f64::EPSILON;

/// The χ_con radius `value` of `points` (row-major, `dim` columns, largest norm `scale`) in the
/// ball `ball` about `centre` (the origin when empty, minus the offset for an `offset`), with
/// its facet normal `normal`, both as an engine measured them, measured again (module docs)
/// when it is below [`REFINED_BELOW`] of the scale (and above [`tol::RADIUS`] of it: the
/// radius 0 stands): `Some((r, n))` to report instead, `None` to keep the measured one. In a
/// ball B the radius is the facet's distance over `h_B(n)`, which the refinement does not
/// change beyond its rounding.
pub fn small_radius(
    points: &[f64],
    dim: usize,
    scale: f64,
    centre: &[f64],
    ball: BallNorm<'_>,
    value: f64,
    normal: &[f64],
) -> Option<(f64, Vec<f64>)> {
    let zero = tol::RADIUS * scale;
    if !(value > zero && value <= REFINED_BELOW * scale) {
        return None;
    }
    let (distance, n) = facet_distance(points, dim, centre, normal, NEAR * scale)?;
    let r = ball.ratio(distance, &n);
    let consistent = (r - value).abs() * ball.support(&n) <= MEASURED * scale;
    (r.is_finite() && r > zero && consistent).then_some((r, n))
}

/// `a + b` and its rounding error (Knuth's TwoSum).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let z = s - a;
    (s, (a - (s - z)) + (b - z))
}

/// `c + y·(x − centre)`, as if computed in twice the working precision (the difference too:
/// its terms are summed apart; an empty `centre` is the origin).
fn dot2(c: f64, x: &[f64], centre: &[f64], y: &[f64]) -> f64 {
    let (mut sum, mut err) = (c, 0.0);
    let terms = x.iter().zip(y).map(|(&a, &b)| (a, b));
    for (a, b) in terms.chain(centre.iter().zip(y).map(|(&a, &b)| (-a, b))) {
        let p = a * b;
        let (s, e) = two_sum(sum, p);
        sum = s;
        err += e + a.mul_add(b, -p);
    }
    sum + err
}

/// The distance `r` from `centre` to the facet with outer unit normal `normal` (the centre
/// inside), refined, and the refined unit normal: `r = 1 / |a|` for the plane
/// `a·(x − centre) = 1` through d of the facet's points, to a few eps of r. The facet's points
/// are taken to be those within a band beneath the support along `normal`, 16 eps of the
/// points' scale first, then eight times wider up to `near` while the plane fails (a point
/// 3e-13 of the scale beneath the facet of a fuzzed thin set is not one of its points, but is
/// within `near`); d of them that span their plane are chosen by pivoted Gram–Schmidt
/// ([`spanning`]). `None` when no band holds d points that span a plane away from the centre,
/// whose refinement converges, and beyond whose plane no point lies by more than the rounding
/// of `a` (16 eps of the points' scale).
fn facet_distance(
    points: &[f64],
    dim: usize,
    centre: &[f64],
    normal: &[f64],
    near: f64,
) -> Option<(f64, Vec<f64>)> {
    let heights: Vec<f64> = rows(points, dim)
        .map(|p| dot2(0.0, p, centre, normal))
        .collect();
    let top = heights.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if top.is_nan() || top <= 0.0 {
        return None;
    }
    let scale = tol::scale(points, dim);
    let mut band = MEASURED * scale;
    let mut tried = 0;
    loop {
        let candidates: Vec<&[f64]> = rows(points, dim)
            .zip(&heights)
            .filter(|(_, &h)| h >= top - band.min(near))
            .map(|(p, _)| p)
            .collect();
        if candidates.len() > tried {
            tried = candidates.len();
            let plane =
                spanning(&candidates, dim).and_then(|chosen| refined_plane(&chosen, dim, centre));
            if let Some(a) = plane {
                let length = norm(&a);
                // No point may lie beyond the plane by more than the rounding of `a` (to eps of
                // each component) can put it there: a point chosen off the facet tilts it.
                let beyond = rows(points, dim)
                    .map(|p| dot2(-1.0, p, centre, &a))
                    .fold(f64::NEG_INFINITY, f64::max);
                if beyond <= MEASURED * scale * length {
                    return Some((1.0 / length, a.iter().map(|x| x / length).collect()));
                }
            }
        }
        if band >= near {
            return None;
        }
        band *= 8.0;
    }
}

/// `a` with `a·(p − centre) = 1` for the `dim` points (non-singular), by iterative
/// refinement with compensated residuals until a step changes no entry by more than 4 eps of
/// the largest; `None` when the matrix is singular, the steps do not settle in four, or `a` is
/// not finite.
fn refined_plane(chosen: &[&[f64]], dim: usize, centre: &[f64]) -> Option<Vec<f64>> {
    let matrix: Vec<f64> = chosen
        .iter()
        .flat_map(|p| (0..dim).map(|k| p[k] - centre.get(k).unwrap_or(&0.0)))
        .collect();
    let inv = inverse(&matrix, dim)?;
    let mut a: Vec<f64> = rows(&inv, dim).map(|row| row.iter().sum()).collect();
    for _ in 0..4 {
        // 1 − a·(p − centre), negated exactly.
        let residual: Vec<f64> = chosen.iter().map(|p| -dot2(-1.0, p, centre, &a)).collect();
        let step: Vec<f64> = rows(&inv, dim).map(|row| dot(row, &residual)).collect();
        let size = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        a.iter_mut().zip(&step).for_each(|(x, s)| *x += s);
        if step.iter().all(|s| s.abs() <= 4.0 * f64::EPSILON * size) {
            let length = norm(&a);
            return (length.is_finite() && length > 0.0).then_some(a);
        }
    }
    None
}

/// `dim` of the points that span their affine hull best: the first, then each with the
/// largest part of its difference from the first orthogonal to those chosen before it (pivoted
/// Gram–Schmidt); `None` when they do not span a hyperplane to 1e-8 of their size. (Less a
/// centre off that hyperplane they are then linearly independent, if ill-conditioned for a
/// plane near the centre: the refinement is for that.)
fn spanning<'p>(points: &[&'p [f64]], dim: usize) -> Option<Vec<&'p [f64]>> {
    let (&first, others) = points.split_first()?;
    if others.len() + 1 < dim {
        return None;
    }
    let mut rest: Vec<Vec<f64>> = others
        .iter()
        .map(|p| p.iter().zip(first).map(|(x, y)| x - y).collect())
        .collect();
    let size = rest.iter().map(|v| norm(v)).fold(0.0, f64::max);
    let mut taken = vec![false; rest.len()];
    let mut chosen = vec![first];
    for _ in 1..dim {
        let (k, length) = rest
            .iter()
            .enumerate()
            .filter(|(i, _)| !taken[*i])
            .map(|(i, v)| (i, norm(v)))
            .fold(
                (usize::MAX, 0.0),
                |best, c| if c.1 > best.1 { c } else { best },
            );
        if k == usize::MAX || length <= 1e-8 * size {
            return None;
        }
        taken[k] = true;
        chosen.push(others[k]);
        let q: Vec<f64> = rest[k].iter().map(|x| x / length).collect();
        for v in rest.iter_mut() {
            let c = dot(v, &q);
            v.iter_mut().zip(&q).for_each(|(x, y)| *x -= c * y);
        }
    }
    Some(chosen)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The regular simplex's facets are at 1/d of its circumradius; a slab of the cross
    /// polytope pulled in to ±t has radius 1/√(d − 1 + 1/t²).
    #[test]
    fn analytic_facets_are_measured_to_a_few_eps() {
        let t = 3e-10_f64;
        let d = 6;
        let mut points = Vec::new();
        for i in 0..d {
            for s in [1.0, -1.0] {
                let mut p = vec![0.0; d];
                p[i] = if i == d - 1 { s * t } else { s };
                points.extend(p);
            }
        }
        let exact = 1.0 / ((d - 1) as f64 + 1.0 / (t * t)).sqrt();
        let mut n: Vec<f64> = vec![1.0; d];
        n[d - 1] = 1.0 / t;
        let len = norm(&n);
        n.iter_mut().for_each(|x| *x /= len);
        // A normal off by 1e-14, as a measured one is, still finds the facet's points (every
        // other point is 2r or more beneath it).
        n[0] += 1e-14;
        let (h, normal) = facet_distance(&points, d, &[], &n, NEAR).expect("refined");
        assert!(
            (h - exact).abs() <= 4.0 * f64::EPSILON * exact,
            "{h} vs {exact}"
        );
        assert!((normal[d - 1] - exact / t).abs() <= 1e-12);
    }

    #[test]
    fn too_few_or_dependent_points_are_not_refined() {
        let square = [1.0, 1.0, 1.0, -1.0, -1.0, 1.0, -1.0, -1.0];
        let (h, n) = facet_distance(&square, 2, &[], &[1.0, 0.0], 1e-12).expect("an edge");
        assert_eq!((h, n), (1.0, vec![1.0, 0.0]));
        // One point near the support along a tilted normal: no plane.
        assert!(facet_distance(&square, 2, &[], &[0.995, 0.0995], 1e-12).is_none());
        // Points on a line through the origin span no plane away from it.
        assert!(facet_distance(&[1.0, 0.0, 2.0, 0.0], 2, &[], &[1.0, 0.0], 3.0).is_none());
    }
}
