//! The paper's reference enumerations (section 7.1 (1)), generic in d and parallel with rayon.
//!
//! * χ_con: every d-subset of the points `±bisense ∪ unisense` spans a hyperplane; it bounds a
//!   facet when all other points lie on one side. The residual radius is the smallest facet
//!   offset, O(N^(d+1)) for N points. "On one side" allows 1e-10 of the scale; each such plane
//!   counts with the set's support along its normal (which a true facet's offset equals), so a
//!   plane that misses a point cannot bring the minimum below the radius.
//! * χ_max: a facet of the zonotope `Σ [0, w_i] + Σ [-b_j, b_j]` is orthogonal to d − 1
//!   independent generators, so the minimum of the support function over the normals of all
//!   (d − 1)-subsets of generators is the residual radius, O(N^d).
//!
//! Both are the references the fast engine is tested against, and are limited to inputs whose
//! enumeration stays below [`MAX_WORK`] elementary steps.

use crate::error::{Error, Result};
use crate::expand::BallNorm;
use crate::linalg::{dot, hyperplane_normal, orthogonal_normal, rows};
use crate::parallel::map_indexed;
use crate::support::{SupportSet, Zonotope};
use crate::tol;

/// The most elementary steps (subsets × points) a reference enumeration may take: about 40 s
/// on two cores where a step is dearest (8 ns for the hull in R¹³, whose subsets' eliminations
/// dominate; 3–4 ns in R⁶), so that no input the engines accept runs for minutes (4e10 let
/// 30 points in R¹³ run 281 s).
pub const MAX_WORK: f64 = 5e9;

/// A supporting hyperplane `{x : normal·x = offset}` with the set on the side `normal·x <= offset`,
/// and its margin `offset - max_{t in T} normal·t` over a task set T (the offset itself when
/// there is no task: T = {0}).
#[derive(Debug, Clone, PartialEq)]
pub struct Facet {
    pub normal: Vec<f64>,
    pub offset: f64,
    pub margin: f64,
}

/// What a facet's margin is measured against: a task set T (default {0}) and the shape A of
/// the ball (default the unit ball): the facet `{n·x <= c}` admits `T ⊕ r·A·B` exactly when
/// `r <= (c - max_T n·t) / |A n|` (A symmetric; `|A n| = 0` puts no limit on r, unless T is
/// beyond the facet: then no r does, and the margin is -inf).
#[derive(Debug, Clone, Copy, Default)]
pub struct Target<'a> {
    pub task: Option<&'a [f64]>,
    /// `(d, d)` row-major, symmetric positive semi-definite.
    pub shape: Option<&'a [f64]>,
    /// The ball B when there is no `shape`: the margin is divided by `h_B(normal)`.
    pub ball: BallNorm<'a>,
}

impl Target<'_> {
    /// The ball the margins are measured in: `A·B` for a shape A, else `ball`.
    pub fn measured_in(&self) -> BallNorm<'_> {
        self.shape.map_or(self.ball, BallNorm::Shape)
    }

    /// The facet's margin `(offset - h_T(normal)) / |A normal|`.
    pub fn margin(&self, offset: f64, normal: &[f64]) -> f64 {
        let reach = task_support(self.task, normal);
        let m = offset - reach;
        match self.shape {
            None => m / self.ball.support(normal),
            Some(a) => {
                let an = crate::linalg::norm(
                    &rows(a, normal.len())
                        .map(|r| dot(r, normal))
                        .collect::<Vec<f64>>(),
                );
                if an <= 1e-12 {
                    // The section is parallel to the facet: T beyond it (by more than the
                    // rounding of m) leaves G whatever r is.
                    match m < -1e-12 * (offset.abs() + reach.abs()) {
                        true => f64::NEG_INFINITY,
                        false => f64::INFINITY,
                    }
                } else {
                    m / an
                }
            }
        }
    }
}

/// `max_{t in task} u·t`, or 0 without a task (the origin).
pub fn task_support(task: Option<&[f64]>, u: &[f64]) -> f64 {
    match task {
        None => 0.0,
        Some(t) => rows(t, u.len())
            .map(|r| dot(r, u))
            .fold(f64::NEG_INFINITY, f64::max),
    }
}

/// Number of k-subsets of n, as a float (no overflow).
pub fn binomial(n: usize, k: usize) -> f64 {
    if k > n {
        return 0.0;
    }
    let k = k.min(n - k);
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

/// The elementary steps of the zonotope's enumeration ([`min_zonotope_support_for`]) over
/// `generators` generators in R^`dim`.
pub fn zonotope_work(generators: usize, dim: usize) -> f64 {
    binomial(generators, dim.saturating_sub(1)) * (2 * generators + dim * dim) as f64
}

fn check_work(work: f64, what: &str, dim: usize) -> Result<()> {
    if work > MAX_WORK {
        let advice = if dim <= crate::expand::MAX_DIM {
            "use method='auto'".to_string()
        } else {
            format!(
                "above dimension {} it is the only exact engine",
                crate::expand::MAX_DIM
            )
        };
        return Err(Error::TooLarge(format!(
            "the {what} enumeration (method='brute') needs about {work:.1e} steps (limit {MAX_WORK:.0e}); {advice}"
        )));
    }
    Ok(())
}

/// Calls `visit` with every k-subset of `0..n` (increasing indices), in parallel over the first
/// two indices. Returns the minimum of `visit`'s keyed results; an error only when no worker
/// thread can be started.
fn min_over_subsets<K, T, F>(n: usize, k: usize, visit: F) -> Result<Option<(K, T)>>
where
    K: PartialOrd + Send,
    T: Send,
    F: Fn(&[usize]) -> Option<(K, T)> + Sync,
{
    if k == 0 || k > n {
        return Ok(None);
    }
    let better = |a: Option<(K, T)>, b: Option<(K, T)>| match (a, b) {
        (None, x) | (x, None) => x,
        (Some(x), Some(y)) => Some(if y.0 < x.0 { y } else { x }),
    };
    let prefixes: Vec<Vec<usize>> = if k == 1 {
        (0..n).map(|i| vec![i]).collect()
    } else {
        (0..n)
            .flat_map(|i| ((i + 1)..n).map(move |j| vec![i, j]))
            .filter(|p| n - p[1] > k - 2)
            .collect()
    };
    // Keep the reduction order fixed so that ties resolve the same whatever the worker count.
    let results = map_indexed(prefixes.len(), None, |i| {
        let mut best = None;
        let mut idx = prefixes[i].clone();
        let rest = k - idx.len();
        extend(&mut idx, rest, n, &mut |s| {
            crate::interrupt::poll()?;
            if let Some(r) = visit(s) {
                best = better(best.take(), Some(r));
            }
            Ok(())
        })?;
        Ok(best)
    })?;
    Ok(results.into_iter().fold(None, better))
}

/// Advances the sorted index set `idx` (a k-subset of `0..n`) to the next one in
/// lexicographic order; false after the last.
pub fn next_subset(idx: &mut [usize], n: usize) -> bool {
    let k = idx.len();
    let Some(i) = (0..k).rev().find(|&i| idx[i] + k < n + i) else {
        return false;
    };
    idx[i] += 1;
    for j in i + 1..k {
        idx[j] = idx[j - 1] + 1;
    }
    true
}

/// Extends `idx` by `rest` more increasing indices below `n` in every way, calling `f` on each;
/// the first error of `f` ends the enumeration.
fn extend(
    idx: &mut Vec<usize>,
    rest: usize,
    n: usize,
    f: &mut dyn FnMut(&[usize]) -> Result<()>,
) -> Result<()> {
    if rest == 0 {
        return f(idx);
    }
    let start = idx.last().map_or(0, |&l| l + 1);
    for i in start..=(n - rest) {
        idx.push(i);
        extend(idx, rest - 1, n, f)?;
        idx.pop();
    }
    Ok(())
}

/// The facet of conv(points) with the smallest margin over `task` (smallest offset without a
/// task), by the enumeration of 7.1 (1); `None` when the points are not full-dimensional.
/// Since G is the intersection of its facet half-spaces, `T ⊕ r·Ball ⊆ G` exactly when `r` is
/// at most every facet's margin.
pub fn min_offset_facet(points: &[f64], dim: usize, task: Option<&[f64]>) -> Result<Option<Facet>> {
    min_offset_facet_for(
        points,
        dim,
        &Target {
            task,
            ..Default::default()
        },
    )
}

/// [`min_offset_facet`] with margins measured against a [`Target`].
pub fn min_offset_facet_for(
    points: &[f64],
    dim: usize,
    target: &Target<'_>,
) -> Result<Option<Facet>> {
    let n = points.len() / dim;
    let scale = tol::scale(points, dim);
    if n < dim || scale == 0.0 {
        return Ok(None);
    }
    let side = tol::SIDE * scale;
    if thinner_than(points, dim, side) {
        return Ok(None); // flat: every hyperplane through d of the points holds them all
    }
    check_work(binomial(n, dim) * (n + dim * dim) as f64, "hull", dim)?;
    // A plane that misses a point by less than `side` passes for a facet. Its own offset would
    // then be below the set's support in its direction, which on a set thin against its scale
    // made the minimum low (by 1e-4 at a radius of 5e-8 of it, and by 35 eps of the scale at
    // 6e-10): each candidate counts with that support instead, `offset + miss`, an upper
    // bound of the radius (any direction's is) that a true facet attains.
    let all: Vec<&[f64]> = rows(points, dim).collect();
    let best = min_over_subsets(n, dim, |s| candidate_plane(&all, s, dim, scale, target))?;
    Ok(best.map(|(margin, (offset, normal))| Facet {
        normal,
        offset,
        margin,
    }))
}

/// The plane through the points `s` of `all` when every point lies on one side of it (to the
/// geometric tolerance): its margin against `target`, the set's support along its outer
/// normal (`offset + miss`, an upper bound of the radius, which a true facet attains) and that
/// normal; `None` for a degenerate subset or a plane with points on both sides.
fn candidate_plane(
    all: &[&[f64]],
    s: &[usize],
    dim: usize,
    scale: f64,
    target: &Target<'_>,
) -> Option<(f64, (f64, Vec<f64>))> {
    let side = tol::SIDE * scale;
    let pts: Vec<&[f64]> = s.iter().map(|&i| all[i]).collect();
    let normal = hyperplane_normal(&pts, dim, scale)?;
    let offset = dot(&normal, pts[0]);
    let (mut lo, mut hi) = (0.0f64, 0.0f64);
    for p in all {
        let v = dot(&normal, p) - offset;
        lo = lo.min(v);
        hi = hi.max(v);
        if lo < -side && hi > side {
            return None;
        }
    }
    let (support, normal) = if hi <= side {
        (offset + hi, normal)
    } else {
        (-offset - lo, normal.iter().map(|x| -x).collect())
    };
    Some((target.margin(support, &normal), (support, normal)))
}

/// The outer normals of the candidate planes of [`min_offset_facet_for`] whose margins are at
/// most `limit`: the facets that may be the nearest where margins are measured no better than
/// their rounding (for [`crate::refine`]), in the enumeration's order.
pub fn facets_within(
    points: &[f64],
    dim: usize,
    target: &Target<'_>,
    limit: f64,
) -> Result<Vec<Vec<f64>>> {
    let n = points.len() / dim;
    let scale = tol::scale(points, dim);
    let all: Vec<&[f64]> = rows(points, dim).collect();
    normals_within(n, dim, limit, |s| {
        candidate_plane(&all, s, dim, scale, target).map(|(margin, (_, normal))| (margin, normal))
    })
}

/// The normals of the `k`-subsets of `0..n` whose `candidate` (margin, normal) has a margin
/// of at most `limit`, in lexicographic order of the subsets.
fn normals_within(
    n: usize,
    k: usize,
    limit: f64,
    candidate: impl Fn(&[usize]) -> Option<(f64, Vec<f64>)>,
) -> Result<Vec<Vec<f64>>> {
    let mut found = Vec::new();
    if k == 0 || k > n {
        return Ok(found);
    }
    let mut s: Vec<usize> = (0..k).collect();
    loop {
        crate::interrupt::poll()?;
        match candidate(&s) {
            Some((margin, normal)) if margin <= limit => found.push(normal),
            _ => {}
        }
        if !next_subset(&mut s, n) {
            return Ok(found);
        }
    }
}

/// Whether the points lie within `width` of a hyperplane across the direction in which they
/// are thinnest (the last right singular vector of their differences): the expansion's test
/// of a flat set ([`crate::expand`], step 1), so both call the same sets flat. (The rank of
/// the differences called sets up to ~10 times thicker flat.)
fn thinner_than(points: &[f64], dim: usize, width: f64) -> bool {
    let d = differences(points, dim);
    let svd = crate::svd::right_svd(&d, d.len() / dim, dim);
    let thin = &svd.vectors[(dim - 1) * dim..];
    let (lo, hi) = rows(points, dim).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
        let x = dot(thin, p);
        (lo.min(x), hi.max(x))
    });
    hi - lo <= width
}

/// Whether the zonotope of `gens` (its first `n_bisense` bisense) is at most `width` wide
/// across the direction in which its generators are thinnest (their last right singular
/// vector v: `Σ|v·w| + 2 Σ|v·b|`), the expansion's test of a flat set as [`thinner_than`] is
/// for a hull, so both call the same zonotopes flat. (The generators' rank, relative to the
/// largest, called zonotopes up to ~10 times thicker flat.)
fn zonotope_thinner_than(gens: &[f64], n_bisense: usize, dim: usize, width: f64) -> bool {
    let svd = crate::svd::right_svd(gens, gens.len() / dim, dim);
    let thin = &svd.vectors[(dim - 1) * dim..];
    let across: f64 = rows(gens, dim)
        .enumerate()
        .map(|(i, g)| dot(thin, g).abs() * if i < n_bisense { 2.0 } else { 1.0 })
        .sum();
    across <= width
}

/// The points less the first, row-major: their span is the affine hull's direction.
pub fn differences(points: &[f64], dim: usize) -> Vec<f64> {
    let first = &points[..dim.min(points.len())];
    rows(points, dim)
        .flat_map(|p| p.iter().zip(first).map(|(a, b)| a - b).collect::<Vec<_>>())
        .collect()
}

/// The minimum of the zonotope's support function (less the task's) over the normals of all
/// (d − 1)-subsets of generators, with the minimising normal. The candidates include every
/// facet normal, and no candidate goes below the true minimum, so the minimum is exact. `None`
/// when the generators do not span R^d.
pub fn min_zonotope_support(
    unisense: &[f64],
    bisense: &[f64],
    dim: usize,
    task: Option<&[f64]>,
) -> Result<Option<Facet>> {
    min_zonotope_support_for(
        unisense,
        bisense,
        dim,
        &Target {
            task,
            ..Default::default()
        },
    )
}

/// [`min_zonotope_support`] with margins measured against a [`Target`].
pub fn min_zonotope_support_for(
    unisense: &[f64],
    bisense: &[f64],
    dim: usize,
    target: &Target<'_>,
) -> Result<Option<Facet>> {
    let mut gens = bisense.to_vec();
    gens.extend_from_slice(unisense);
    let n = gens.len() / dim;
    let scale = tol::scale(&gens, dim);
    if n < dim || scale == 0.0 {
        return Ok(None);
    }
    let zono = Zonotope::new(unisense, bisense, dim);
    if zonotope_thinner_than(
        &gens,
        bisense.len() / dim,
        dim,
        tol::SUMMED_SIDE * zono.scale(),
    ) {
        return Ok(None); // flat: it holds no ball
    }
    if dim == 1 {
        let (a, b) = (vec![1.0], vec![-1.0]);
        return Ok(Some(better_side(&zono, target, a, b).1));
    }
    check_work(zonotope_work(n, dim), "zonotope", dim)?;
    let all: Vec<&[f64]> = rows(&gens, dim).collect();
    let best = min_over_subsets(n, dim - 1, |s| {
        zonotope_candidate(&all, s, dim, scale, &zono, target)
    })?;
    Ok(best.map(|(_, f)| f))
}

/// The better side of the two normals to the generators `s` of `all`; `None` when they are
/// dependent.
fn zonotope_candidate(
    all: &[&[f64]],
    s: &[usize],
    dim: usize,
    scale: f64,
    zono: &Zonotope<'_>,
    target: &Target<'_>,
) -> Option<(f64, Facet)> {
    let vs: Vec<&[f64]> = s.iter().map(|&i| all[i]).collect();
    let normal = orthogonal_normal(&vs, dim, scale)?;
    let neg: Vec<f64> = normal.iter().map(|x| -x).collect();
    Some(better_side(zono, target, normal, neg))
}

/// Of the zonotope's facets along two normals, the one of smaller margin against `target`
/// (the first on a tie), with its margin.
fn better_side(zono: &Zonotope<'_>, target: &Target<'_>, a: Vec<f64>, b: Vec<f64>) -> (f64, Facet) {
    let facet = |normal: Vec<f64>| {
        let offset = zono.support_value(&normal);
        let margin = target.margin(offset, &normal);
        Facet {
            normal,
            offset,
            margin,
        }
    };
    let (a, b) = (facet(a), facet(b));
    if b.margin < a.margin {
        (b.margin, b)
    } else {
        (a.margin, a)
    }
}

/// The normals of the zonotope's candidate facets of [`min_zonotope_support_for`] whose
/// margins are at most `limit` (each subset's better side), in the enumeration's order: the
/// facets that may be the nearest where margins are measured no better than their rounding
/// (for [`crate::refine`]).
pub fn zonotope_normals_within(
    unisense: &[f64],
    bisense: &[f64],
    dim: usize,
    target: &Target<'_>,
    limit: f64,
) -> Result<Vec<Vec<f64>>> {
    let mut gens = bisense.to_vec();
    gens.extend_from_slice(unisense);
    let n = gens.len() / dim;
    let scale = tol::scale(&gens, dim);
    let zono = Zonotope::new(unisense, bisense, dim);
    let all: Vec<&[f64]> = rows(&gens, dim).collect();
    normals_within(n, dim.saturating_sub(1), limit, |s| {
        zonotope_candidate(&all, s, dim, scale, &zono, target).map(|(margin, f)| (margin, f.normal))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::cross_polytope;
    use crate::linalg::span_split;

    #[test]
    fn cross_polytope_radius() {
        for d in 2..=5 {
            let f = min_offset_facet(&cross_polytope(d), d, None)
                .unwrap()
                .unwrap();
            assert!((f.offset - 1.0 / (d as f64).sqrt()).abs() < 1e-12, "d={d}");
        }
    }

    /// The cross-polytope with its last pair of vertices pulled in to ±t·e_d: its facets'
    /// offset is `1 / sqrt(d - 1 + 1/t²)`. At t = 2e-10 (twice the geometric tolerance) the
    /// rank test of the differences called it flat; the width test the expansion applies does
    /// not, and the radius is found; at t = 5e-11 both tests call it flat.
    #[test]
    fn a_set_thinner_than_the_rank_cutoff_but_not_the_tolerance() {
        let d = 6;
        for (t, flat) in [(2e-10, false), (5e-11, true)] {
            let mut points = cross_polytope(d);
            points[(2 * d - 2) * d + d - 1] *= t;
            points[(2 * d - 1) * d + d - 1] *= t;
            let scale = tol::scale(&points, d);
            assert!(span_split(&differences(&points, d), d, scale, tol::RANK).rank < d);
            let f = min_offset_facet(&points, d, None).unwrap();
            assert_eq!(f.is_none(), flat, "t = {t}");
            if let Some(f) = f {
                let exact = 1.0 / ((d - 1) as f64 + 1.0 / (t * t)).sqrt();
                assert!(
                    (f.offset - exact).abs() <= 1e-12 * exact,
                    "{} {exact}",
                    f.offset
                );
            }
        }
    }

    #[test]
    fn cube_zonotope_radius() {
        // Bisense unit axes: the zonotope is the cube [-1, 1]^d, radius 1.
        for d in 1..=4 {
            let f = min_zonotope_support(&[], &crate::linalg::identity(d), d, None)
                .unwrap()
                .unwrap();
            assert!((f.offset - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn binomials() {
        assert_eq!(binomial(5, 2), 10.0);
        assert_eq!(binomial(32, 6), 906192.0);
        assert_eq!(binomial(3, 5), 0.0);
    }

    #[test]
    fn next_subset_visits_every_subset_once() {
        for (n, k) in [(6, 3), (5, 5), (4, 1), (7, 0)] {
            let mut idx: Vec<usize> = (0..k).collect();
            let mut seen = vec![idx.clone()];
            while next_subset(&mut idx, n) {
                assert!(idx.windows(2).all(|w| w[0] < w[1]) && idx.iter().all(|&i| i < n));
                seen.push(idx.clone());
            }
            assert_eq!(seen.len() as f64, binomial(n, k), "n={n} k={k}");
            seen.dedup();
            assert_eq!(seen.len() as f64, binomial(n, k));
        }
    }
}
