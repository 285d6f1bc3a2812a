//! A small χ_con, χ_max or χ_hyb radius (section 2.3) to the precision of its input.
//!
//! The expansion and the reference enumeration measure a facet's offset `n·p` in floating
//! point, with terms of the points' scale S, so the radius r carries an error of a few eps·S:
//! a relative error of eps·S/r, 1e-7 for a set whose radius is 1e-9 of its size (a thin set).
//! Here the facet's plane `{x : a·x = 1}` through d of its points (`a = n / r`; relative to the
//! ball's centre, for an offset) is solved again, by iterative refinement whose residuals
//! `1 - P a` are compensated dot products (Ogita, Rump and Oishi's Dot2: the products split
//! exactly by a fused multiply-add, the sums by TwoSum), its steps added in double-double, so
//! that every point's side of it is known to about eps²·S.
//!
//! Which d points: more than d can lie on a facet to rounding (a friction cone's edges lie on
//! one 2-plane, so a facet can carry two cones' worth), and then the hull of the points as
//! given has several facets there, their distances a few eps·S apart, which the measured
//! normal cannot tell apart. So every plane through d of the points near the facet is solved,
//! and those beneath which every point lies are facets; any such plane is at least r from the
//! centre, and the nearest facet is among them. The facets whose measured offsets tie with the
//! nearest's within their rounding (a slab's two sides, a neighbour) are measured the same way
//! ([`crate::expand::ExpandOptions::ties_below`], [`crate::brute::facets_within`]), and the
//! nearest of all is the radius. Only where no plane is a facet (too many points near it, or
//! none exact) is the plane through the d that span them best kept, if every point is beneath
//! it to the rounding of `a`. A result is kept only within the rounding of the measured radius.
//! (The support along the refined normal is no better than the measured one: a direction
//! rounded to eps moves the support by eps·S.)
//!
//! χ_max's zonotope and χ_hyb's sum of per-group hulls ([`small_sum_radius`]) need no
//! beneath-check: the support along any direction bounds the radius from above, and the radius
//! is the least over the facet normals, each normal to d − 1 edges of the summands. Those
//! normals near the measured one are solved in double-double, each edge's difference taken
//! exactly, and the support summed from double-double products (its terms are not negative,
//! so nothing cancels).

use rustc_hash::FxHashSet;

use crate::brute::{binomial, next_subset};
use crate::expand::BallNorm;
use crate::linalg::{dot, inverse_into, norm, rows};
use crate::tol;

/// Radii above this fraction of the scale are exact to better than 1e-9 relative as measured,
/// and are not refined.
pub const REFINED_BELOW: f64 = 1e-6;

/// How near the nearest facet's measured distance another's may be, relative to the scale, to
/// be measured again too: the rounding of a measured offset, with room (the expansion's
/// [`crate::expand::TIE`]).
pub const TIE: f64 = crate::expand::TIE;

/// How near the measured support a point is taken to be on the facet, relative to the scale:
/// well above the error of a measured facet normal (the expansion's facets are flat to 1e-13
/// of it).
const NEAR: f64 = 1e-12;

/// How far from orthogonal to a measured zonotope normal a facet's generators may be,
/// relative to their largest norm: the expansion's facets of a thin zonotope can be tilted
/// from the zonotope's by 1e-9 (a sliver through nearby vertices), and any normal tried only
/// bounds the radius from above, so more candidates cost time alone.
const ACROSS: f64 = 1e-6;

/// The rounding of a measured offset or support value, relative to the scale: a refined
/// radius differs from the measured one by less, and no point is beyond the refined plane by
/// more, unless the points chosen do not span the facet.
const MEASURED: f64 = 16.0 * f64::EPSILON;

/// Whether a radius `value` in a ball whose support along the facet's normal is `reach` is
/// measured again: its facet's distance `value·reach` (whose rounding is eps of the scale,
/// whatever the ball) at most [`REFINED_BELOW`] of `scale`, and the radius above `floor` of
/// it (below, the radius is 0).
pub fn measured_again(value: f64, reach: f64, floor: f64, scale: f64) -> bool {
    value > floor * scale && value * reach <= REFINED_BELOW * scale
}

/// The χ_con radius `value` of `points` (row-major, `dim` columns, largest norm `scale`) in the
/// ball `ball` about `centre` (the origin when empty, minus the offset for an `offset`), with the
/// normals of its nearest facet and of those tied with it within the rounding of their offsets
/// (`normals`), all as an engine measured them, measured again (module docs) when its facet's
/// distance is below [`REFINED_BELOW`] of the scale (and the radius above [`tol::RADIUS`] of it:
/// the radius 0 stands; [`measured_again`]): `Some((r, n))` to report instead, the nearest of the
/// facets measured again, `None` to keep the measured one. In a ball B the radius is the facet's
/// distance over `h_B(n)`, which the refinement does not change beyond its rounding.
pub fn small_radius<'n>(
    points: &[f64],
    dim: usize,
    scale: f64,
    centre: &[f64],
    ball: BallNorm<'_>,
    value: f64,
    normals: impl IntoIterator<Item = &'n [f64]>,
) -> Option<(f64, Vec<f64>)> {
    let zero = tol::RADIUS * scale;
    let mut normals = normals.into_iter().peekable();
    let reach = normals.peek().map_or(1.0, |n| ball.support(n));
    if !measured_again(value, reach, tol::RADIUS, scale) {
        return None;
    }
    let normals: Vec<&[f64]> = normals.collect();
    let size = tol::scale(points, dim);
    let accepted = |a: Vec<f64>| {
        let length = norm(&a);
        let n: Vec<f64> = a.iter().map(|x| x / length).collect();
        let r = ball.ratio(1.0 / length, &n);
        let consistent = (r - value).abs() * ball.support(&n) <= MEASURED * scale;
        (r.is_finite() && r > zero && consistent).then_some((r, n))
    };
    let near = |i: &usize| &points[i * dim..(i + 1) * dim];
    let all = Band {
        points,
        candidates: &[],
        dim,
        centre,
        scale: size,
    };
    // Tied normals often pick the same points: each set is measured once.
    let mut tried: Vec<Vec<usize>> = Vec::new();
    let mut nearest: Option<(f64, Vec<f64>)> = None;
    let mut work = 0;
    for normal in &normals {
        for band in bands(points, dim, centre, normal, NEAR * scale) {
            if work > WORK || tried.contains(&band) {
                continue;
            }
            let candidates: Vec<&[f64]> = band.iter().map(near).collect();
            tried.push(band);
            let found = nearest_exact_facet(
                &Band {
                    candidates: &candidates,
                    ..all
                },
                &mut work,
            );
            if let Some((r, n)) = found.and_then(accepted) {
                if nearest.as_ref().is_none_or(|b| r < b.0) {
                    nearest = Some((r, n));
                }
            }
        }
    }
    // Without an exact facet, the plane through the points that span the first normal's facet
    // best, to the rounding of its normal. (Only there: such a plane can be nearer than the
    // radius, and the least of several would be.)
    nearest.or_else(|| {
        let first = normals.first()?;
        bands(points, dim, centre, first, NEAR * scale)
            .into_iter()
            .find_map(|band| {
                let candidates: Vec<&[f64]> = band.iter().map(near).collect();
                tolerant_facet(&Band {
                    candidates: &candidates,
                    ..all
                })
                .and_then(accepted)
            })
    })
}

/// A Minkowski sum of polytopes `P_c = conv(V_c)` that hold the origin, by the vertices `V_c`
/// that may span its faces: χ_max's zonotope (a segment `[0, w]` or `[−b, b]` per wrench) or
/// χ_hyb's per-group hulls `conv({0} ∪ W_c ∪ ±B_c)` (2.3). A face of the sum is the sum of the
/// summands' faces, so a facet's normal is normal to d − 1 edges `v − v'` of the summands.
pub struct Summands {
    dim: usize,
    /// The vertices, row-major, a group's rows together (a bisense wrench's `b` and `−b`).
    vertices: Vec<f64>,
    /// Each group's rows of `vertices`, and whether the origin is one of its vertices too (it
    /// is not when the group has a bisense wrench: the origin halves `[−b, b]`).
    groups: Vec<(std::ops::Range<usize>, bool)>,
}

impl Summands {
    /// The summands of the groups given as (unisense rows, bisense rows), row-major, `dim`
    /// columns.
    pub fn new<'g>(dim: usize, groups: impl IntoIterator<Item = (&'g [f64], &'g [f64])>) -> Self {
        let mut vertices = Vec::new();
        let mut ranges = Vec::new();
        for (unisense, bisense) in groups {
            let first = vertices.len() / dim;
            vertices.extend_from_slice(unisense);
            for b in rows(bisense, dim) {
                vertices.extend_from_slice(b);
                vertices.extend(b.iter().map(|x| -x));
            }
            ranges.push((first..vertices.len() / dim, bisense.is_empty()));
        }
        Self {
            dim,
            vertices,
            groups: ranges,
        }
    }

    /// χ_max's zonotope: one segment per wrench, the bisense first.
    pub fn zonotope(unisense: &[f64], bisense: &[f64], dim: usize) -> Self {
        let segments = rows(bisense, dim).map(|b| (&[][..], b));
        Self::new(
            dim,
            segments.chain(rows(unisense, dim).map(|w| (w, &[][..]))),
        )
    }

    /// The edges between the vertices of each group within `band` of the group's support
    /// (`heights`: each vertex's product with the normal; the origin's is 0), as pairs of
    /// vertex indices, the second `None` for the origin, as `spanning` says; `None` when there
    /// are more than `most`.
    fn edges_near(
        &self,
        heights: &[f64],
        band: f64,
        spanning: Spanning,
        most: usize,
    ) -> Option<Vec<Edge>> {
        let mut edges = Vec::new();
        for (range, origin) in &self.groups {
            let top = heights[range.clone()].iter().copied().fold(0.0, f64::max);
            let near: Vec<usize> = range
                .clone()
                .filter(|&i| top - heights[i] <= band)
                .collect();
            let origin_near = *origin && top <= band;
            match spanning {
                Spanning::Pairs => {
                    if origin_near {
                        edges.extend(near.iter().map(|&i| (i, None)));
                    }
                    for (k, &to) in near.iter().enumerate() {
                        edges.extend(near[..k].iter().map(|&from| (to, Some(from))));
                        if edges.len() > most {
                            return None;
                        }
                    }
                }
                Spanning::FromOrigin if origin_near => {
                    edges.extend(near.iter().map(|&i| (i, None)));
                }
                Spanning::FromOrigin | Spanning::FromTop => {
                    let highest = |&i: &usize, &j: &usize| heights[i].total_cmp(&heights[j]);
                    let base = match spanning {
                        Spanning::FromTop => near.iter().copied().max_by(highest),
                        _ => near.first().copied(),
                    };
                    let Some(base) = base else { continue };
                    let others = near.iter().filter(|&&i| i != base);
                    edges.extend(others.map(|&i| (i, Some(base))));
                    if origin_near {
                        edges.push((base, None));
                    }
                }
            }
            if edges.len() > most {
                return None;
            }
        }
        Some(edges)
    }

    /// The lists of edges near their groups' supports ([`Summands::edges_near`]) whose
    /// subsets of `dim − 1` are few enough to solve: every pair, or the edges from the origin
    /// and those from the highest vertex.
    fn edge_lists(&self, heights: &[f64], band: f64, dim: usize) -> Vec<Vec<Edge>> {
        // At most MAX_SUBSETS subsets, so at most as many edges.
        let fits = |spanning| {
            let edges = self.edges_near(heights, band, spanning, MAX_SUBSETS as usize);
            edges.filter(|e| binomial(e.len(), dim - 1) <= MAX_SUBSETS)
        };
        match fits(Spanning::Pairs) {
            Some(all) => vec![all],
            None => [Spanning::FromOrigin, Spanning::FromTop]
                .into_iter()
                .filter_map(fits)
                .collect(),
        }
    }
}

/// Which edges of a group's near vertices [`Summands::edges_near`] lists: every pair, or,
/// where those are too many (a friction cone's edges lie on one 2-plane, so a face can hold
/// them all), only those from one vertex, which span the same directions: the origin (or the
/// first vertex), or the highest. Either base may be off the facet by rounding, so both are
/// tried.
#[derive(Clone, Copy)]
enum Spanning {
    Pairs,
    FromOrigin,
    FromTop,
}

/// An edge of a summand: vertex `.0` less vertex `.1` (`None`: the origin).
type Edge = (usize, Option<usize>);

/// The χ_max or χ_hyb radius `value` of the Minkowski sum `sum` builds (`scale` its summands'
/// summed sizes) in the ball `ball` about the task set `task` (row-major: an offset's ball centre,
/// or several wrenches; empty: the origin), with the normals of its nearest facet and of those tied
/// with it (`normals`), as an engine measured them, measured again when its facet's distance is
/// below [`REFINED_BELOW`] of the scale (and the radius above [`tol::SUMMED_SIDE`] of it, where the
/// radius 0 stands; [`measured_again`]). A facet of the sum is normal to d − 1 of its summands'
/// edges, and `h(u) − h_T(u)`, `h(u) = Σ_c max(0, max_{V_c} u·v)`, along any u bounds the radius
/// from above: every normal to d − 1 edges between vertices near their summand's support along a
/// measured normal (in bands, as a hull's facet points) is solved in double-double, each edge's
/// difference taken exactly, `h − h_T` is summed there in double-double (about a task, `h` and
/// `h_T` are of the scale and their difference of the radius), and the least ratio is the radius.
/// Kept unless above the measured value by more than the rounding of `h` (a band without the
/// facet's edges).
pub fn small_sum_radius<'n>(
    sum: impl FnOnce() -> Summands,
    task: &[f64],
    scale: f64,
    ball: BallNorm<'_>,
    value: f64,
    normals: impl IntoIterator<Item = &'n [f64]>,
) -> Option<(f64, Vec<f64>)> {
    let mut normals = normals.into_iter().peekable();
    let reach = normals.peek().map_or(1.0, |n| ball.support(n));
    if !measured_again(value, reach, tol::SUMMED_SIDE, scale) {
        return None;
    }
    // Built only here: most radii are not measured again.
    let sum = &sum();
    let dim = sum.dim;
    if dim < 2 {
        return None;
    }
    let vertices: Vec<&[f64]> = rows(&sum.vertices, dim).collect();
    let largest = vertices.iter().map(|v| norm(v)).fold(0.0, f64::max);
    let reach = tol::scale(task, dim);
    let mut measure = SumMeasure {
        sum,
        vertices,
        task,
        ball,
        value,
        largest,
        size: scale + reach,
        rounding: (sum.vertices.len() / dim + 16) as f64 * f64::EPSILON * (scale + reach),
        solved: FxHashSet::default(),
        scratch: Scratch::new(dim),
        nearest: None,
        work: 0,
    };
    let mut tried: Vec<Vec<Edge>> = Vec::new();
    for normal in normals {
        let heights: Vec<f64> = (measure.vertices.iter())
            .map(|v| dot2(0.0, v, &[], normal))
            .collect();
        let mut band = MEASURED * largest;
        // Bands up to [`ACROSS`], but no more than two past the first that gave a radius.
        let mut after_found = None;
        loop {
            let near = band.min(ACROSS * largest);
            for edges in sum.edge_lists(&heights, near, dim) {
                if edges.len() + 1 >= dim && !tried.contains(&edges) {
                    if measure.along(&edges, normal) {
                        after_found = after_found.or(Some(0));
                    }
                    if measure.work > WORK {
                        return measure.nearest;
                    }
                    tried.push(edges);
                }
            }
            after_found = after_found.map(|k| k + 1);
            if band >= ACROSS * largest || after_found.is_some_and(|k| k > 2) {
                break;
            }
            band *= 8.0;
        }
    }
    measure.nearest
}

/// What [`small_sum_radius`] measures with and has measured: the sum's vertices, the task,
/// the ball, the measured `value`, the vertices' largest norm, the sizes `h` and `h_T` are
/// of (`size`) and the rounding of a margin; the subsets solved, the nearest facet found and
/// the work spent; and the buffers one subset's solve reuses.
struct SumMeasure<'s> {
    sum: &'s Summands,
    vertices: Vec<&'s [f64]>,
    task: &'s [f64],
    ball: BallNorm<'s>,
    value: f64,
    largest: f64,
    size: f64,
    rounding: f64,
    solved: FxHashSet<Vec<Edge>>,
    nearest: Option<(f64, Vec<f64>)>,
    work: usize,
    scratch: Scratch,
}

/// One subset's edges, its plain solve, the unit normal and the row sums of the condition
/// number: thousands of subsets are solved per radius, most of them only to be screened out.
struct Scratch {
    chosen: Vec<Edge>,
    plain: PlainSolve,
    unit: Vec<f64>,
    sums: Vec<f64>,
}

impl Scratch {
    fn new(dim: usize) -> Self {
        Self {
            chosen: Vec::with_capacity(dim),
            plain: PlainSolve::new(dim),
            unit: vec![0.0; dim],
            sums: vec![0.0; dim],
        }
    }

    /// The condition number `‖DA‖∞ ‖(DA)⁻¹‖∞` of the plain solve's matrix A, each row scaled
    /// by `D` to a unit sum of magnitudes (the solutions here do not depend on a row's scale:
    /// a short edge is not ill-conditioned), from its inverse.
    fn condition(&mut self, dim: usize) -> f64 {
        for (sum, row) in self.sums.iter_mut().zip(rows(&self.plain.matrix, dim)) {
            *sum = row.iter().map(|x| x.abs()).sum();
        }
        rows(&self.plain.inverse, dim)
            .map(|row| {
                row.iter()
                    .zip(&self.sums)
                    .map(|(x, s)| x.abs() * s)
                    .sum::<f64>()
            })
            .fold(0.0, f64::max)
    }
}

/// A linear system's matrix, a copy for the elimination, the inverse and the plain solution.
struct PlainSolve {
    matrix: Vec<f64>,
    work: Vec<f64>,
    inverse: Vec<f64>,
    x: Vec<f64>,
}

impl PlainSolve {
    fn new(dim: usize) -> Self {
        Self {
            matrix: vec![0.0; dim * dim],
            work: vec![0.0; dim * dim],
            inverse: vec![0.0; dim * dim],
            x: vec![0.0; dim],
        }
    }

    /// The matrix of the `dim` rows `p_i − m_i` (an empty `m_i` is the origin), its inverse
    /// and the solution `x` of `x·(p_i − m_i) = rhs_i` it gives (unrefined); false when
    /// singular.
    fn solve<'r>(
        &mut self,
        rows_pm: impl Iterator<Item = (&'r [f64], &'r [f64])>,
        rhs: &[f64],
        dim: usize,
    ) -> bool {
        for ((p, minus), row) in rows_pm.zip(self.matrix.chunks_exact_mut(dim)) {
            for (k, entry) in row.iter_mut().enumerate() {
                *entry = p[k] - minus.get(k).unwrap_or(&0.0);
            }
        }
        self.work.copy_from_slice(&self.matrix);
        let (work, inverse) = (&mut self.work, &mut self.inverse);
        // Unrolled at the wrenches' dimensions (the same operations in the same order).
        let invertible = match dim {
            6 => inverse_into::<6>(work, inverse, dim),
            3 => inverse_into::<3>(work, inverse, dim),
            _ => inverse_into::<0>(work, inverse, dim),
        };
        for (x, row) in self.x.iter_mut().zip(rows(&self.inverse, dim)) {
            *x = dot(row, rhs);
        }
        invertible
    }
}

impl SumMeasure<'_> {
    /// Every normal to `dim − 1` of `edges` near the measured `normal`, each subset once:
    /// whether one gave the nearest facet so far.
    fn along(&mut self, edges: &[Edge], normal: &[f64]) -> bool {
        let dim = self.sum.dim;
        // The facet's normal n solves `e·n = 0` for its edges and `L u·n = L` (L the largest
        // norm, so that every row has the vertices' scale) for the measured u.
        let across: Vec<f64> = normal.iter().map(|x| x * self.largest).collect();
        let mut rhs = vec![0.0; dim];
        rhs[dim - 1] = self.largest;
        let mut found = false;
        let mut subset: Vec<usize> = (0..dim - 1).collect();
        loop {
            let mut chosen = std::mem::take(&mut self.scratch.chosen);
            chosen.clear();
            chosen.extend(subset.iter().map(|&k| edges[k]));
            // A wider band holds the narrower one's subsets again; each is solved once.
            if !self.solved.contains(&chosen) {
                self.solved.insert(chosen.clone());
                if let Some((hi, lo)) = self.solve(&chosen, &across, &rhs) {
                    let opposite: (Vec<f64>, Vec<f64>) = (negated(&hi), negated(&lo));
                    // Both sides: the edges fix a line of normals, and another measured normal
                    // (a slab's other side) would solve the same subset for the opposite one.
                    for (hi, lo) in [(hi, lo), opposite] {
                        found |= self.measure(hi, &lo);
                    }
                }
            }
            self.scratch.chosen = chosen;
            if self.work > WORK || !next_subset(&mut subset, edges.len()) {
                return found;
            }
        }
    }

    /// The edge's vertex `to` and the one it is taken from (empty: the origin).
    fn ends(&self, (to, from): Edge) -> (&[f64], &[f64]) {
        (
            self.vertices[to],
            from.map_or(&[][..], |i| self.vertices[i]),
        )
    }

    /// The normal to the `chosen` edges with `across·n = rhs_last`, in double-double, or
    /// `None` where neither side of its plain solution's normal can beat the nearest facet, its
    /// margin's error (8·d·eps of the row-scaled condition number, of the size) allowed for;
    /// past an error of 1 the refinement does not converge either.
    fn solve(
        &mut self,
        chosen: &[Edge],
        across: &[f64],
        rhs: &[f64],
    ) -> Option<(Vec<f64>, Vec<f64>)> {
        let dim = self.sum.dim;
        let mut scratch = std::mem::replace(&mut self.scratch, Scratch::new(0));
        let edge_rows = chosen.iter().map(|&e| self.ends(e));
        let across_row = [(across, &[][..])];
        let plain = (scratch.plain).solve(edge_rows.chain(across_row), rhs, dim);
        let refined = plain.then(|| {
            self.work += 2 * self.vertices.len();
            let error = SOLVED * dim as f64 * scratch.condition(dim);
            let spread = self.rounding + error * self.size;
            let bar = self.bar();
            let x = &scratch.plain.x;
            let length = norm(x);
            let unit = &mut scratch.unit;
            unit.iter_mut().zip(x).for_each(|(u, v)| *u = v / length);
            let (ahead, behind) = self.plain_margins(unit);
            let mut promising = self.ball.ratio(ahead - spread, unit) <= bar;
            if !promising {
                unit.iter_mut().for_each(|x| *x = -*x);
                promising = self.ball.ratio(behind - spread, unit) <= bar;
            }
            if !(error < 1.0 && promising) {
                return None;
            }
            self.work += DOUBLE_DOUBLE * dim * dim;
            let mut rows: Vec<(&[f64], &[f64])> = chosen.iter().map(|&e| self.ends(e)).collect();
            rows.push((across, &[]));
            refined_solution(
                &rows,
                rhs,
                dim,
                self.largest,
                &scratch.plain.inverse,
                x.clone(),
            )
        });
        self.scratch = scratch;
        refined.flatten()
    }

    /// The ratio along the normal `hi + lo`, kept if it is the nearest so far (screened in
    /// plain arithmetic first, within its rounding of the best or not).
    fn measure(&mut self, hi: Vec<f64>, lo: &[f64]) -> bool {
        self.work += self.vertices.len();
        let length = norm(&hi);
        let unit: Vec<f64> = hi.iter().map(|x| x / length).collect();
        let slack = self.ball.ratio(self.rounding, &unit);
        let bar = self.bar();
        let rough = self.ball.ratio(self.plain_margin(&hi) / length, &unit);
        if rough - slack > bar {
            return false;
        }
        self.work += DOUBLE_DOUBLE * self.vertices.len();
        let r = (self.ball).ratio(self.double_double_margin(&hi, lo) / length, &unit);
        let kept = r.is_finite() && r > 0.0 && r <= bar.min(self.value + self.rounding);
        if kept {
            self.nearest = Some((r, unit));
        }
        kept
    }

    /// The nearest facet's ratio so far, or the measured value within its rounding.
    fn bar(&self) -> f64 {
        let measured = self.value + self.rounding;
        self.nearest.as_ref().map_or(measured, |b| b.0)
    }

    /// `h(u) − h_T(u)` and `h(−u) − h_T(−u)` in plain arithmetic, in one pass (`h_T` is the
    /// origin's 0 without a task).
    fn plain_margins(&self, u: &[f64]) -> (f64, f64) {
        let dim = self.sum.dim;
        // Both signs' maxima of the products (`v·(−u)` is `−(v·u)` exactly), from `start`.
        let extremes = |products: &mut dyn Iterator<Item = f64>, start: f64| {
            products.fold((start, start), |(ahead, behind), p| {
                (ahead.max(p), behind.max(-p))
            })
        };
        let (mut ahead, mut behind) = (0.0, 0.0);
        for (range, _) in &self.sum.groups {
            let mut products = self.vertices[range.clone()].iter().map(|v| dot(v, u));
            let (a, b) = extremes(&mut products, 0.0);
            ahead += a;
            behind += b;
        }
        if !self.task.is_empty() {
            let mut products = rows(self.task, dim).map(|t| dot(t, u));
            let (a, b) = extremes(&mut products, f64::NEG_INFINITY);
            ahead -= a;
            behind -= b;
        }
        (ahead, behind)
    }

    /// `h(u) − h_T(u)` in plain arithmetic (`h_T` is the origin's 0 without a task).
    fn plain_margin(&self, u: &[f64]) -> f64 {
        self.plain_margins(u).0
    }

    /// `h(u) − h_T(u)` along `u = hi + lo` from double-double products and sums: about a
    /// task, `h` and `h_T` are of the size and their difference of the radius.
    fn double_double_margin(&self, hi: &[f64], lo: &[f64]) -> f64 {
        let dim = self.sum.dim;
        let group = |range: &std::ops::Range<usize>| {
            let products = self.vertices[range.clone()]
                .iter()
                .map(|v| dot_dd(v, hi, lo));
            products.fold((0.0, 0.0), dd_max)
        };
        let groups = self.sum.groups.iter().map(|(range, _)| group(range));
        let h = groups.fold((0.0, 0.0), dd_add);
        let products = rows(self.task, dim).map(|t| dot_dd(t, hi, lo));
        let reach = products.reduce(dd_max).unwrap_or((0.0, 0.0));
        let (m, e) = dd_add(h, (-reach.0, -reach.1));
        m + e
    }
}

fn negated(v: &[f64]) -> Vec<f64> {
    v.iter().map(|x| -x).collect()
}

/// A number as an unevaluated sum `hi + lo`, `|lo|` at most half an ulp of `hi`.
type DoubleDouble = (f64, f64);

/// `x·(hi + lo)` in double-double ([`products_dd`]; the products of `lo` are below eps of
/// those of `hi` and need no more than plain arithmetic).
fn dot_dd(x: &[f64], hi: &[f64], lo: &[f64]) -> DoubleDouble {
    products_dd(
        0.0,
        x.iter().zip(hi).zip(lo).map(|((&a, &b), &c)| (a, b, c)),
    )
}

/// `c + Σ a·(b + b')` over the `terms` `(a, b, b')`, as a double-double: each `a·b` split
/// exactly by a fused multiply-add and summed by TwoSum (Ogita, Rump and Oishi's Dot2), each
/// `a·b'` added to the error term in plain arithmetic.
fn products_dd(c: f64, terms: impl Iterator<Item = (f64, f64, f64)>) -> DoubleDouble {
    let (mut sum, mut err) = (c, 0.0);
    for (a, b, b_low) in terms {
        let p = a * b;
        let (s, e) = two_sum(sum, p);
        sum = s;
        err += e + a.mul_add(b, -p) + a * b_low;
    }
    two_sum(sum, err)
}

fn dd_add(a: DoubleDouble, b: DoubleDouble) -> DoubleDouble {
    let (s, e) = two_sum(a.0, b.0);
    two_sum(s, e + a.1 + b.1)
}

fn dd_max(a: DoubleDouble, b: DoubleDouble) -> DoubleDouble {
    if (a.0 - b.0) + (a.1 - b.1) >= 0.0 {
        a
    } else {
        b
    }
}

/// `a + b` and its rounding error (Knuth's TwoSum).
#[inline]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let z = s - a;
    (s, (a - (s - z)) + (b - z))
}

/// `c + y·(x − centre)`, as if computed in twice the working precision (the difference too:
/// its terms are summed apart; an empty `centre` is the origin), rounded once.
fn dot2(c: f64, x: &[f64], centre: &[f64], y: &[f64]) -> f64 {
    let terms = x.iter().zip(y).map(|(&a, &b)| (a, b, 0.0));
    let less = centre.iter().zip(y).map(|(&a, &b)| (-a, b, 0.0));
    products_dd(c, terms.chain(less)).0
}

/// The points taken to be on the facet with outer unit normal `normal` (the centre inside),
/// as index lists: those within a band beneath the support along `normal`, 16 eps of the
/// points' scale first, then eight times wider up to `near` (a point 3e-13 of the scale
/// beneath the facet of a fuzzed thin set is not one of its points, but is within `near`),
/// each set once; none when the support is not positive.
fn bands(points: &[f64], dim: usize, centre: &[f64], normal: &[f64], near: f64) -> Vec<Vec<usize>> {
    let heights: Vec<f64> = rows(points, dim)
        .map(|p| dot2(0.0, p, centre, normal))
        .collect();
    let top = heights.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut bands: Vec<Vec<usize>> = Vec::new();
    if top.is_nan() || top <= 0.0 {
        return bands;
    }
    let mut band = MEASURED * tol::scale(points, dim);
    loop {
        let indices: Vec<usize> = (0..heights.len())
            .filter(|&i| heights[i] >= top - band.min(near))
            .collect();
        if bands.last() != Some(&indices) {
            bands.push(indices);
        }
        if band >= near {
            return bands;
        }
        band *= 8.0;
    }
}

/// The plane of the facet nearest the centre among those spanned by `dim` of the
/// `candidates`, as `a` of `a·(x − centre) = 1`: every d-subset's plane is solved to twice
/// the working precision ([`double_double_solve`]), and those beneath which every point lies,
/// to [`ON_PLANE`] of the scale, are facets. Where the candidates are coplanar to rounding
/// (a friction cone's edges lie on one 2-plane, so a facet can hold two cones' worth), the
/// hull of the points as given has several facets there, their distances apart by a few eps
/// of the scale, and one plane through d of them is not always one of its facets. Any plane
/// beneath which every point lies is at least the radius from the centre, and the facet
/// itself is among the subsets: the largest `|a|` is the radius. `None` when no subset's plane
/// is a facet, or there are more than [`MAX_SUBSETS`] subsets.
fn nearest_exact_facet(band: &Band<'_, '_>, work: &mut usize) -> Option<Vec<f64>> {
    let Band {
        points,
        candidates,
        dim,
        centre,
        scale,
    } = *band;
    if candidates.len() < dim || binomial(candidates.len(), dim) > MAX_SUBSETS {
        return None;
    }
    let mut best: Option<(f64, Vec<f64>)> = None;
    let ones = vec![1.0; dim];
    let mut subset: Vec<usize> = (0..dim).collect();
    loop {
        let chosen: Vec<(&[f64], &[f64])> =
            subset.iter().map(|&i| (candidates[i], centre)).collect();
        if let Some((hi, lo)) = double_double_solve(&chosen, &ones, dim, scale) {
            *work += points.len() / dim;
            let length = norm(&hi);
            let on = ON_PLANE * scale * length;
            // A plain product rounds by less than 2d eps of |a|·|p − c| ≤ 2 S |a|: a point
            // that far beneath is beneath.
            let clearly = 4.0 * dim as f64 * f64::EPSILON * scale * length;
            let facet = rows(points, dim).all(|p| {
                let plain = dot(p, &hi) - dot(centre, &hi) - 1.0;
                plain < -clearly || side(p, centre, &hi, &lo) <= on
            });
            if facet && best.as_ref().is_none_or(|b| length > b.0) {
                best = Some((length, hi));
            }
        }
        if *work > WORK || !next_subset(&mut subset, candidates.len()) {
            return best.map(|b| b.1);
        }
    }
}

/// The most work one radius is measured again with, in products of a point with a normal
/// (about 0.1 s): on thousands of nearly coplanar wrenches the candidates' subsets would take
/// seconds. The nearest found by then stands (it bounds the radius as every candidate does).
const WORK: usize = 30_000_000;

/// The relative error of a plain solution of a linear system per row and unit of its
/// condition number ([`Scratch::condition`]), with room (Gaussian elimination's is a small
/// multiple of eps).
const SOLVED: f64 = 8.0 * f64::EPSILON;

/// What a double-double product costs against a plain one, for [`WORK`].
const DOUBLE_DOUBLE: usize = 8;

/// The subsets [`nearest_exact_facet`] tries at most: C(14, 6) = 3003 in 6-d (about 10 ms).
const MAX_SUBSETS: f64 = 3003.0;

/// How near a facet's plane a point may lie beyond it, relative to the scale (in distance):
/// well above the error of a plane solved to twice the working precision (~eps² of the
/// scale), far below the gaps of a few eps of it between the planes of points coplanar to
/// rounding. A point that near beyond moves the radius by no more.
const ON_PLANE: f64 = 1e-10 * f64::EPSILON;

/// `a·(p − centre) − 1` for `a = hi + lo`, to about eps² of `|a|·|p − centre|`.
fn side(p: &[f64], centre: &[f64], hi: &[f64], lo: &[f64]) -> f64 {
    dot2(-1.0, p, centre, hi) + dot2(0.0, p, centre, lo)
}

/// `x = hi + lo` with `x·(p_i − m_i) = rhs_i` for the `dim` rows `(p_i, m_i)` (an empty `m_i`
/// is the origin; the differences are summed apart), to twice the working precision
/// ([`refined_solution`]).
fn double_double_solve(
    chosen: &[(&[f64], &[f64])],
    rhs: &[f64],
    dim: usize,
    scale: f64,
) -> Option<(Vec<f64>, Vec<f64>)> {
    let (inv, x) = first_solution(chosen, rhs, dim)?;
    refined_solution(chosen, rhs, dim, scale, &inv, x)
}

/// The plain solution `x` of [`first_solution`] (with the inverse `inv`) refined to twice the
/// working precision: iterative refinement whose residuals are compensated (Dot2 of `hi` and
/// of `lo`), its steps added in double-double, until a step is below eps² of `x` or stops
/// shrinking; `None` unless every residual is then below a sixteenth of [`ON_PLANE`] of
/// `scale·|x|` (a singular or too ill-conditioned matrix is not).
fn refined_solution(
    chosen: &[(&[f64], &[f64])],
    rhs: &[f64],
    dim: usize,
    scale: f64,
    inv: &[f64],
    x: Vec<f64>,
) -> Option<(Vec<f64>, Vec<f64>)> {
    let mut hi = x;
    let mut lo = vec![0.0; dim];
    let residuals = |hi: &[f64], lo: &[f64]| -> Vec<f64> {
        chosen
            .iter()
            .zip(rhs)
            .map(|(&(p, minus), &b)| -(dot2(-b, p, minus, hi) + dot2(0.0, p, minus, lo)))
            .collect()
    };
    let mut previous = f64::INFINITY;
    for _ in 0..12 {
        let residual = residuals(&hi, &lo);
        let step: Vec<f64> = rows(inv, dim).map(|row| dot(row, &residual)).collect();
        let size = hi.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let change = step.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        for k in 0..dim {
            let (s, e) = two_sum(hi[k], step[k]);
            let t = lo[k] + e;
            hi[k] = s + t;
            lo[k] = t - (hi[k] - s);
        }
        if !change.is_finite() || change <= f64::EPSILON * f64::EPSILON * size {
            break;
        }
        if change >= 0.5 * previous {
            break;
        }
        previous = change;
    }
    let length = norm(&hi);
    let on = ON_PLANE * scale * length / 16.0;
    let settled =
        length.is_finite() && length > 0.0 && residuals(&hi, &lo).iter().all(|r| r.abs() <= on);
    settled.then_some((hi, lo))
}

/// The plane through `dim` of the candidates that span them best ([`spanning`],
/// [`refined_plane`]), when no point lies beyond it by more than the rounding of `a` (to eps
/// of each component) can put it there (16 eps of the scale): a point chosen off the facet
/// tilts it. For bands with too many subsets for [`nearest_exact_facet`], or no exact facet.
fn tolerant_facet(band: &Band<'_, '_>) -> Option<Vec<f64>> {
    let (dim, centre) = (band.dim, band.centre);
    let a =
        spanning(band.candidates, dim).and_then(|chosen| refined_plane(&chosen, dim, centre))?;
    let beyond = rows(band.points, dim)
        .map(|p| dot2(-1.0, p, centre, &a))
        .fold(f64::NEG_INFINITY, f64::max);
    (beyond <= MEASURED * band.scale * norm(&a)).then_some(a)
}

/// The points near a facet (`candidates`) among all `points` (row-major, `dim` columns,
/// largest norm `scale`), and the ball's centre (empty: the origin): what measuring the
/// facet's plane again needs.
#[derive(Clone, Copy)]
struct Band<'p, 'c> {
    points: &'p [f64],
    candidates: &'c [&'p [f64]],
    dim: usize,
    centre: &'p [f64],
    scale: f64,
}

/// The inverse of the matrix of the `dim` rows `p_i − m_i` and the solution `x` of
/// `x·(p_i − m_i) = rhs_i` it gives ([`PlainSolve::solve`]); `None` when singular.
fn first_solution(
    chosen: &[(&[f64], &[f64])],
    rhs: &[f64],
    dim: usize,
) -> Option<(Vec<f64>, Vec<f64>)> {
    let mut plain = PlainSolve::new(dim);
    let solved = plain.solve(chosen.iter().copied(), rhs, dim);
    solved.then_some((plain.inverse, plain.x))
}

/// `a` with `a·(p − centre) = 1` for the `dim` points (non-singular), by iterative
/// refinement with compensated residuals until a step changes no entry by more than 4 eps of
/// the largest; `None` when the matrix is singular, the steps do not settle in four, or `a` is
/// not finite.
fn refined_plane(chosen: &[&[f64]], dim: usize, centre: &[f64]) -> Option<Vec<f64>> {
    let less_centre: Vec<(&[f64], &[f64])> = chosen.iter().map(|&p| (p, centre)).collect();
    let (inv, mut a) = first_solution(&less_centre, &vec![1.0; dim], dim)?;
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

    /// The refined distance and unit normal of the facet along `normal` (the origin inside),
    /// as [`small_radius`] measures one normal's bands: an exact facet, or the tolerant plane.
    fn facet_distance(
        points: &[f64],
        dim: usize,
        normal: &[f64],
        near: f64,
    ) -> Option<(f64, Vec<f64>)> {
        let size = tol::scale(points, dim);
        let a = bands(points, dim, &[], normal, near)
            .into_iter()
            .find_map(|band| {
                let c: Vec<&[f64]> = band
                    .iter()
                    .map(|&i| &points[i * dim..(i + 1) * dim])
                    .collect();
                let band = Band {
                    points,
                    candidates: &c,
                    dim,
                    centre: &[],
                    scale: size,
                };
                nearest_exact_facet(&band, &mut 0).or_else(|| tolerant_facet(&band))
            })?;
        let length = norm(&a);
        Some((1.0 / length, a.iter().map(|x| x / length).collect()))
    }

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
        let (h, normal) = facet_distance(&points, d, &n, NEAR).expect("refined");
        assert!(
            (h - exact).abs() <= 4.0 * f64::EPSILON * exact,
            "{h} vs {exact}"
        );
        assert!((normal[d - 1] - exact / t).abs() <= 1e-12);
    }

    #[test]
    fn too_few_or_dependent_points_are_not_refined() {
        let square = [1.0, 1.0, 1.0, -1.0, -1.0, 1.0, -1.0, -1.0];
        let (h, n) = facet_distance(&square, 2, &[1.0, 0.0], 1e-12).expect("an edge");
        assert_eq!((h, n), (1.0, vec![1.0, 0.0]));
        // One point near the support along a tilted normal: no plane.
        assert!(facet_distance(&square, 2, &[0.995, 0.0995], 1e-12).is_none());
        // Points on a line through the origin span no plane away from it.
        assert!(facet_distance(&[1.0, 0.0, 2.0, 0.0], 2, &[1.0, 0.0], 3.0).is_none());
    }
}
