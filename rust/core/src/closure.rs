//! Force/torque closure (paper, sections 2.1 and 2.5) with a certificate either way.
//!
//! A mixed system is closure when the positive span of `±bisense ∪ unisense` is all of R^d.
//! Following 2.1, the bisense wrenches are projected out: with `L = span(bisense)`, the system
//! is closure iff the projections `p_i` of the unisense wrenches onto `L^⊥` positively span
//! `L^⊥`, i.e. iff they span `L^⊥` and the origin is interior to conv{p_i}. With full rank,
//! the origin is interior exactly when the ray from it along `-c = -Σ p_i` stays inside
//! conv{p_i} for a positive length λ* (if `-ε c ∈ conv{p_i}` then `Σ (ε + α_i) p_i = 0` with
//! every coefficient positive). One fixed-dimension LP, the dual of ray shooting
//! ([`crate::ray`]), decides it and gives both certificates:
//! * closure: `-λ* c = Σ α_i p_i` on the LP's tight points, so `f_i = λ* + α_i > 0` is an
//!   internal force (bisense entries by least squares);
//! * not closure: the dual optimum a* has `max_i a*·p_i = s* <= 0`, so `y = -a*` has
//!   `u·y >= 0` for every unisense and `b·y = 0` for every bisense wrench: an escape, returned
//!   as the twist `t` with `w ⊙ t = w·y` (see [`crate::screw`]).
//!
//! Most closure grasps are certified before the LP: alternating projections between the
//! internal forces null(Pᵀ) and `{f >= 1}`, from the uniform force, reach a strictly positive
//! internal force within a few O(n d) steps (the first is the least-norm correction of f = 1;
//! it succeeds on 36–74 % of random closure grasps of 3–10 Coulomb contacts, four steps on
//! 49–92 %), with the Gram factor the rank test already computed. They answer only when the
//! force proves the origin clearly inside (a margin of 1e-6 of the scale); the LP decides the
//! rest, so grasps near the boundary of closure are decided as before. Most open grasps are
//! decided before it too: when the projections fail, the nearest point x of conv{p_i} to the
//! origin (Wolfe's algorithm, [`crate::distance`]) has `x·p_i >= |x|² > 0` for every i, so
//! `y = x` is an escape whenever x is clearly away from the origin. When x is the origin
//! instead, Wolfe's last corral is often a simplex of d + 1 of the p_i around it, and solving
//! for `-Σ p_i` on its vertices gives a strictly positive internal force
//! (`corral_internal_force`), accepted under the projections' margin. On random Coulomb
//! grasps (μ = 0.5, 8-edge cones) that leaves 14 % of the closure grasps to the LP with 3
//! contacts, 5 % with 4, 0.8 % with 6 and 0.1 % with 10 (53 %, 47 %, 30 % and 9 % before).
//!
//! Should the LP's certificate fail numerically (a grasp on the boundary of closure), ε is
//! halved until `-ε c` lies in conv{p_i} by Wolfe's algorithm.
//!
//! An escape is accepted when every unisense wrench has `u·y >= -1e-10` of the scale
//! ([`tol::RADIUS`], below which [`crate::quality`] calls a radius zero). So a grasp whose `l1`
//! radius is above that tolerance is reported closed, and one whose origin is farther than
//! that outside is reported open, as `l1` reports them. Within the band between (a few times
//! wider on sets thinner than 1e-8 of their size, whose radius is that ill-conditioned), either
//! verdict can come, each with its certificate: the expansion's and this test's disagreed on
//! 0.6 % of random sets built to lie near that band, thin ones among them. So
//! [`crate::quality`] takes its `closed` verdict from this test within
//! [`tol::CLOSURE_BAND`] of the boundary, and the two always agree.

use crate::distance::nearest_point_of;
use crate::error::{Error, Result};
use crate::linalg::{dot, least_squares, lift, norm, project_rows, rows, span_split, translated};
use crate::ray::{dual_feasible, ray_dual, ray_dual_scaled, tight_weights, RayDual};
use crate::screw::twist_from_wrench_direction;
use crate::tol;
use crate::wrench::WrenchSystem;

/// The closure decision and its certificate.
#[derive(Debug, Clone, PartialEq)]
pub struct Closure {
    pub closed: bool,
    /// `(k + n,)` forces in grip-matrix order when closed.
    pub internal_force: Option<Vec<f64>>,
    /// A unit twist no wrench resists, when not closed.
    pub escape_twist: Option<Vec<f64>>,
    /// The escape as a unit wrench direction y, when not closed: `u·y >= 0` for every
    /// unisense and `b·y = 0` for every bisense wrench (to the tolerances above), so the
    /// support of every metric's set along -y is 0.
    pub escape_direction: Option<Vec<f64>>,
}

impl Closure {
    fn open(direction: Vec<f64>) -> Self {
        let n = norm(&direction);
        let y: Vec<f64> = direction.iter().map(|x| x / n).collect();
        let t = twist_from_wrench_direction(&y);
        let tn = norm(&t);
        Closure {
            closed: false,
            internal_force: None,
            escape_twist: Some(t.iter().map(|x| x / tn).collect()),
            escape_direction: Some(y),
        }
    }
}

/// Decides force/torque closure of `ws`. Its LPs poll [`crate::interrupt`]: `Err` only when the
/// computation was stopped.
pub fn closure(ws: &WrenchSystem) -> Result<Closure> {
    // Closure and its certificates (a normalised force, a unit twist) do not change when the
    // wrenches are scaled; the Gram matrix and the LP need scales whose squares are finite.
    if !(UNSCALED..=1.0 / UNSCALED).contains(&ws.scale()) {
        if let Some((unit, _)) = ws.at_unit_scale() {
            return closure_at_scale(&unit);
        }
    }
    closure_at_scale(ws)
}

/// Scales within which [`closure`] runs on the wrenches as given (2^±256, about 1e±77): their
/// squares, and sums of them, stay far from underflow and overflow. Rescaling there too would
/// cost a copy per call for nothing.
const UNSCALED: f64 = 8.636168555094445e-78; // 2^-256

fn closure_at_scale(ws: &WrenchSystem) -> Result<Closure> {
    let d = ws.dim();
    let scale = ws.scale();
    if ws.is_empty() || scale == 0.0 {
        let mut e = vec![0.0; d];
        e[0] = 1.0;
        return Ok(Closure::open(e));
    }
    let split = span_split(ws.bisense(), d, scale, tol::RANK);
    let free = split.complement; // rows: orthonormal basis of L^⊥
    let dp = d - split.rank;
    if dp == 0 {
        return Ok(closed_with(ws, vec![1.0; ws.n_unisense()]));
    }
    // Without bisense wrenches L^⊥ = R^d and `free` is the identity: skip the projection.
    let p = if ws.n_bisense() == 0 {
        ws.unisense().to_vec()
    } else {
        project_rows(ws.unisense(), d, &free)
    };
    // Each step below is a pass or a few over the wrenches (0.1 s each over 10⁶ of them).
    crate::interrupt::poll()?;
    let gram = clear_gram_factor(&p, dp);
    crate::interrupt::poll()?;
    if gram.is_none() {
        let own = span_split(&p, dp, scale, tol::RANK);
        if own.rank < dp {
            // Some direction of L^⊥ is orthogonal to every projected unisense wrench, to the
            // rank's tolerance, which grows with √n: it is an escape when no wrench resists it
            // beyond the radius tolerance, on one side or the other. A set only thin across it
            // (a few wrenches off a hyperplane that holds the rest) goes on to the LP.
            let y = lift(&own.complement[..dp], &free, d);
            let minus: Vec<f64> = y.iter().map(|x| -x).collect();
            if let Some(open) =
                certified_open(ws, y, scale).or_else(|| certified_open(ws, minus, scale))
            {
                return Ok(open);
            }
        }
    }
    let c = combine(&p, dp, &vec![1.0; p.len() / dp]);
    if let Some(f) = gram
        .as_ref()
        .and_then(|g| projected_internal_force(&p, dp, g, &c, scale))
    {
        return Ok(closed_with(ws, f));
    }
    let cn = norm(&c);
    if cn <= 1e-14 * rows(&p, dp).map(norm).sum::<f64>() {
        // Σ p_i = 0 with full rank: f = 1 is a strictly positive internal force.
        return Ok(closed_with(ws, vec![1.0; p.len() / dp]));
    }
    // An origin clearly outside conv{p_i} (as far as the projections' margin) is certified by
    // its nearest point x there (Wolfe's algorithm, 1–3 µs where the LP takes 10 or more):
    // x·p_i >= |x|² > 0 for every i. Grasps nearer the boundary go to the LP as before.
    crate::interrupt::poll()?;
    let nearest = crate::distance::nearest_point(&crate::support::PointHull::new(&p, dp));
    crate::interrupt::poll()?;
    if nearest.distance > CLEAR_MARGIN * scale {
        if let Some(open) = certified_open(ws, lift(&nearest.point, &free, d), scale) {
            return Ok(open);
        }
    }
    // An origin inside Wolfe's last corral, a simplex of d + 1 of the p_i, gives an internal
    // force directly; the LP decides what it cannot prove clearly.
    if let Some(f) = gram
        .as_ref()
        .and_then(|g| corral_internal_force(&p, dp, g, &c, &nearest, scale))
    {
        return Ok(closed_with(ws, f));
    }
    // Ray shooting from the origin along -Σ p_i: closure iff the ray gets a positive length.
    crate::interrupt::poll()?;
    let q: Vec<f64> = p.iter().map(|x| x / scale).collect();
    let b: Vec<f64> = c.iter().map(|x| -x / cn).collect();
    // The LP of a set thin across the ray can fail both certificates; its scaled form is the
    // second try ([`ray_dual_scaled`]).
    for lp in [ray_dual as DualLp, ray_dual_scaled] {
        let Some(dual) = lp(&q, dp, &b)? else {
            continue;
        };
        if dual.bounded && dual.s > tol::RADIUS && dual_feasible(&q, dp, &dual) {
            // Σ α_i q_i = s b = -(s/cn) Σ q_i, so f_i = s/cn + α_i > 0.
            if let Some(w) = tight_weights(&q, dp, &b, &dual) {
                let mut f = vec![dual.s / cn * scale; q.len() / dp];
                for (i, wi) in w {
                    f[i] += wi;
                }
                return Ok(closed_with(ws, f));
            }
        } else {
            // max_i a*·q_i = s* <= 0: every projected unisense wrench repels -a*.
            let t: Vec<f64> = dual.a.iter().map(|x| -x).collect();
            if let Some(open) = certified_open(ws, lift(&t, &free, d), scale) {
                return Ok(open);
            }
        }
    }
    Ok(match strictly_positive_combination(&p, dp, &c)? {
        Some(f) => closed_with(ws, f),
        None => {
            // Neither certificate could be built numerically: the grasp is on the boundary of
            // closure; report it open with the weakest direction of the projected set.
            let own_weak = nearest.point;
            let y = if norm(&own_weak) > 0.0 {
                lift(&own_weak.iter().map(|x| -x).collect::<Vec<_>>(), &free, d)
            } else {
                lift(&c.iter().map(|x| -x).collect::<Vec<_>>(), &free, d)
            };
            Closure::open(y)
        }
    })
}

/// [`ray_dual`] or [`ray_dual_scaled`].
type DualLp = fn(&[f64], usize, &[f64]) -> Result<Option<RayDual>>;

/// The open verdict with the escape along the wrench direction `y` (orthogonal to the bisense
/// span), when every unisense wrench has `u·y >= 0` to the radius tolerance of the scale
/// ([`tol::RADIUS`]). A grasp whose `l1` radius exceeds that tolerance has a wrench with
/// `u·y <= -r` for every unit y, so no escape passes: `closure` and `l1` draw the boundary of
/// closure at the same tolerance.
fn certified_open(ws: &WrenchSystem, y: Vec<f64>, scale: f64) -> Option<Closure> {
    if !y.iter().all(|x| x.is_finite()) {
        return None; // `f64::min` below would pass over NaN products
    }
    let length = norm(&y);
    let worst = rows(ws.unisense(), ws.dim())
        .map(|u| dot(u, &y) / length)
        .fold(f64::INFINITY, f64::min);
    (worst >= -tol::RADIUS * scale).then(|| Closure::open(y))
}

/// A fast sufficient test of full rank: the Gram matrix G = PᵀP is far from singular,
/// `1 / tr(G⁻¹) > 1e-12 tr(G)` (then λ_min >= 1/tr(G⁻¹) > 1e-12 tr(G) >= 1e-12 λ_max), from its
/// Cholesky factor (`tr(G⁻¹) = |L⁻¹|²_F`), O(n d² + d³). Returns the factor when the test
/// passes; borderline sets go to the SVD of [`span_split`].
fn clear_gram_factor(p: &[f64], dp: usize) -> Option<GramFactor> {
    let n = p.len() / dp;
    if n < dp {
        return None;
    }
    let mut g = vec![0.0; dp * dp];
    for r in rows(p, dp) {
        for i in 0..dp {
            for j in 0..=i {
                g[i * dp + j] += r[i] * r[j];
            }
        }
    }
    let trace: f64 = (0..dp).map(|i| g[i * dp + i]).sum();
    if !(trace > 0.0 && trace.is_finite()) {
        return None;
    }
    // In-place Cholesky G = L Lᵀ (lower triangle).
    for j in 0..dp {
        let mut d = g[j * dp + j];
        for k in 0..j {
            d -= g[j * dp + k] * g[j * dp + k];
        }
        if d.is_nan() || d <= 1e-300 {
            return None;
        }
        let d = d.sqrt();
        g[j * dp + j] = d;
        for i in j + 1..dp {
            let mut v = g[i * dp + j];
            for k in 0..j {
                v -= g[i * dp + k] * g[j * dp + k];
            }
            g[i * dp + j] = v / d;
        }
    }
    // |L⁻¹|²_F column by column of the inverse (forward substitution on e_c).
    let mut inv_trace = 0.0;
    let mut x = vec![0.0; dp];
    for c in 0..dp {
        for i in 0..dp {
            let mut v = if i == c { 1.0 } else { 0.0 };
            for k in c..i {
                v -= g[i * dp + k] * x[k];
            }
            x[i] = if i < c { 0.0 } else { v / g[i * dp + i] };
        }
        inv_trace += x[c..].iter().map(|v| v * v).sum::<f64>();
    }
    (inv_trace.is_finite() && 1.0 / inv_trace > 1e-12 * trace).then_some(GramFactor {
        l: g,
        lambda_min: 1.0 / inv_trace,
    })
}

/// The Cholesky factor of the Gram matrix `G = PᵀP` of a clearly full-rank set.
struct GramFactor {
    /// `G = L Lᵀ`, row-major, lower triangle.
    l: Vec<f64>,
    /// A lower bound of G's smallest eigenvalue, `1 / tr(G⁻¹)`.
    lambda_min: f64,
}

/// Solves `L Lᵀ z = z` in place for a Cholesky factor `L`.
fn cholesky_solve(l: &[f64], z: &mut [f64]) {
    let d = z.len();
    for i in 0..d {
        let s: f64 = (0..i).map(|k| l[i * d + k] * z[k]).sum();
        z[i] = (z[i] - s) / l[i * d + i];
    }
    for i in (0..d).rev() {
        let s: f64 = (i + 1..d).map(|k| l[k * d + i] * z[k]).sum();
        z[i] = (z[i] - s) / l[i * d + i];
    }
}

/// Alternating projections tried before the LP.
const PROJECTIONS: usize = 4;

/// The projections certify closure only when their force proves the origin at least this far
/// inside conv{p_i}, relative to the wrench scale; grasps closer to the boundary of closure are
/// decided by the LP as before (its resolution is ~1e-8), so both paths agree on them.
const CLEAR_MARGIN: f64 = 1e-6;

/// A strictly positive internal force `f` (`Σ f_i p_i = 0`) by alternating projections between
/// the internal forces, null(Pᵀ), and `{f >= 1}`, starting from the uniform force: the first
/// projection is the least-norm correction `f = 1 − P G⁻¹ Σ p_i`, with the Gram factor the rank
/// test already made. Most closure grasps have one after a few projections, each O(n d + d²).
///
/// Margin: let `f >= μ > 0`, `F = Σ f_i`, `r = Σ f_i p_i` (rounding), and `n·p <= δ` a facet of
/// conv{p_i} at distance δ. Then `F δ − n·r = Σ f_i (δ − n·p_i) >= μ (δ − min_i n·p_i)`, and
/// `max_i |n·p_i| >= s = (λ_min(G) / N)^½` for N points; so either `δ >= s` or
/// `δ >= (μ s − |r|) / F`. The force is returned only when that bound exceeds
/// `CLEAR_MARGIN · scale`; `None` sends the decision to the LP.
/// `c = Σ p_i` is the first `Pᵀ v` (v = 1).
fn projected_internal_force(
    p: &[f64],
    dp: usize,
    gram: &GramFactor,
    c: &[f64],
    scale: f64,
) -> Option<Vec<f64>> {
    let n = p.len() / dp;
    let mut v = vec![1.0; n];
    let mut f = vec![0.0; n];
    for step in 0..PROJECTIONS {
        let mut z = if step == 0 {
            c.to_vec()
        } else {
            combine(p, dp, &v)
        };
        cholesky_solve(&gram.l, &mut z);
        for ((fi, &vi), r) in f.iter_mut().zip(&v).zip(rows(p, dp)) {
            *fi = vi - dot(r, &z);
        }
        let (lo, hi) = f.iter().fold((f64::INFINITY, 0.0_f64), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
        if lo > 0.0 && hi.is_finite() {
            return clearly_inside(p, dp, gram, f, scale);
        }
        v.iter_mut().zip(&f).for_each(|(vi, &fi)| *vi = fi.max(1.0));
    }
    None
}

/// `f` when it is a strictly positive internal force that proves the origin at least
/// `CLEAR_MARGIN · scale` inside conv{p_i}, by the margin bound of
/// [`projected_internal_force`].
fn clearly_inside(
    p: &[f64],
    dp: usize,
    gram: &GramFactor,
    f: Vec<f64>,
    scale: f64,
) -> Option<Vec<f64>> {
    let lo = f.iter().copied().fold(f64::INFINITY, f64::min);
    let total: f64 = f.iter().sum();
    if !(lo > 0.0 && total.is_finite()) {
        return None;
    }
    let residual = combine(p, dp, &f);
    let s = (gram.lambda_min / (p.len() / dp) as f64).sqrt();
    let margin = (lo * s - norm(&residual)) / total;
    (margin > CLEAR_MARGIN * scale).then_some(f)
}

/// An internal force from Wolfe's last corral when it holds the origin: d + 1 of the p_i,
/// `q_j`, with weights `λ_j > 0` and `Σ λ_j q_j = x ≈ 0`. With `Σ_j g_j q_j = -c` (`c = Σ p_i`;
/// one `g_j` zero, the others by a d × d solve), `f = 1 + g + t λ` on the corral and 1 elsewhere
/// has `Σ f_i p_i = t x`, and `t = max_j(-g_j / λ_j)` makes every `f_i >= 1`. The margin bound
/// then decides, as for the projections' force.
fn corral_internal_force(
    p: &[f64],
    dp: usize,
    gram: &GramFactor,
    c: &[f64],
    nearest: &crate::distance::NearestPoint,
    scale: f64,
) -> Option<Vec<f64>> {
    let lambda = &nearest.weights;
    if lambda.len() != dp + 1 || !lambda.iter().all(|&l| l > 0.0) {
        return None;
    }
    let corral: Vec<&[f64]> = nearest.corral_points().collect();
    let index: Vec<usize> = corral
        .iter()
        .map(|q| rows(p, dp).position(|r| r == *q))
        .collect::<Option<_>>()?;
    let dropped = (0..=dp).max_by(|&a, &b| lambda[a].total_cmp(&lambda[b]))?;
    let kept: Vec<usize> = (0..=dp).filter(|&j| j != dropped).collect();
    // Columns q_j of the kept vertices, row-major d × d.
    let m: Vec<f64> = (0..dp)
        .flat_map(|i| kept.iter().map(move |&j| (i, j)))
        .map(|(i, j)| corral[j][i])
        .collect();
    let inv = crate::linalg::inverse(&m, dp)?;
    let mut g = vec![0.0; dp + 1];
    for (row, &j) in rows(&inv, dp).zip(&kept) {
        g[j] = -dot(row, c);
    }
    let t = (0..=dp).map(|j| -g[j] / lambda[j]).fold(0.0_f64, f64::max);
    let mut f = vec![1.0; p.len() / dp];
    for (j, &i) in index.iter().enumerate() {
        f[i] += g[j] + t * lambda[j];
    }
    clearly_inside(p, dp, gram, f, scale)
}

/// `Σ_i w_i p_i` over the rows `p_i` of `p`.
fn combine(p: &[f64], dp: usize, weights: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; dp];
    for (r, &w) in rows(p, dp).zip(weights) {
        out.iter_mut().zip(r).for_each(|(a, b)| *a += w * b);
    }
    out
}

/// The closure result with the internal force whose unisense entries are `f_uni` (> 0).
fn closed_with(ws: &WrenchSystem, f_uni: Vec<f64>) -> Closure {
    let k = ws.n_bisense();
    let d = ws.dim();
    // Bisense entries cancel what the unisense forces leave in span(bisense).
    let mut r = vec![0.0; d];
    for (u, f) in rows(ws.unisense(), d).zip(&f_uni) {
        r.iter_mut().zip(u).for_each(|(a, b)| *a -= f * b);
    }
    let mut bt = vec![0.0; d * k];
    for (j, b) in rows(ws.bisense(), d).enumerate() {
        for i in 0..d {
            bt[i * k + j] = b[i];
        }
    }
    let g = least_squares(&bt, d, k, &r);
    let mut f = g;
    f.extend(f_uni);
    let total: f64 = f.iter().map(|x| x.abs()).sum();
    if total > 0.0 {
        f.iter_mut().for_each(|x| *x /= total);
    }
    Closure {
        closed: true,
        internal_force: Some(f),
        escape_twist: None,
        escape_direction: None,
    }
}

/// Coefficients `f_i > 0` with `Σ f_i p_i = 0`. Ray shooting from the origin along `-c`
/// (`c = Σ p_i`) reaches `-λ* c = Σ α_i p_i` with λ* > 0 for a closure grasp, so
/// `f_i = λ* + α_i` works; if the ray's certificate fails numerically, ε is halved until
/// `-ε c` lies in conv{p_i} by Wolfe's algorithm.
fn strictly_positive_combination(p: &[f64], dp: usize, c: &[f64]) -> Result<Option<Vec<f64>>> {
    let n = p.len() / dp;
    let minus_c: Vec<f64> = c.iter().map(|x| -x).collect();
    match crate::ray::ray_shoot(p, dp, &minus_c) {
        Ok(Some(hit)) if hit.lambda > 0.0 => {
            let mut f = vec![hit.lambda; n];
            for (&i, &w) in hit.support.iter().zip(&hit.weights) {
                f[i] += w;
            }
            return Ok(Some(f));
        }
        Err(Error::Interrupted) => return Err(Error::Interrupted),
        _ => {} // a miss, or an error of input this test has checked: Wolfe's algorithm below
    }
    let scale = tol::scale(p, dp);
    let mut eps = 1.0 / n as f64;
    for _ in 0..80 {
        crate::interrupt::poll()?;
        // conv{p_i + ε c}: the origin is in it iff -ε c is in conv{p_i}.
        let shifted = translated(rows(p, dp), c, eps);
        let (np, weights) = nearest_point_of(&shifted, dp);
        if np.distance <= 1e-11 * scale.max(tol::scale(&shifted, dp)) {
            let mut f = vec![eps; n];
            for (i, w) in weights {
                f[i] += w;
            }
            return Ok(Some(f));
        }
        eps *= 0.5;
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_corral_proves_closure_where_the_projections_do_not() {
        let mut rng = crate::lp::SplitMix::new(17);
        let mut proved_by_the_corral_alone = 0;
        for trial in 0..400 {
            let d = 2 + trial % 5;
            let n = d + 2 + trial % 7;
            // Points around a centre off the origin: near the boundary of closure, where the
            // least-norm correction of the uniform force goes negative.
            let shift: Vec<f64> = (0..d).map(|_| 0.6 * (rng.unit() - 0.5)).collect();
            let p: Vec<f64> = (0..n * d)
                .map(|k| rng.unit() - 0.5 + shift[k % d])
                .collect();
            let Some(gram) = clear_gram_factor(&p, d) else {
                continue;
            };
            let c = combine(&p, d, &vec![1.0; n]);
            let nearest = crate::distance::nearest_point(&crate::support::PointHull::new(&p, d));
            let scale = crate::tol::scale(&p, d);
            let Some(f) = corral_internal_force(&p, d, &gram, &c, &nearest, scale) else {
                continue;
            };
            assert!(f.iter().all(|&x| x > 1.0 - 1e-9), "trial {trial}");
            let residual = norm(&combine(&p, d, &f));
            let total: f64 = f.iter().sum();
            assert!(
                residual <= 1e-12 * total * scale,
                "trial {trial}: {residual}"
            );
            if projected_internal_force(&p, d, &gram, &c, scale).is_none() {
                proved_by_the_corral_alone += 1;
            }
        }
        assert!(
            proved_by_the_corral_alone >= 20,
            "{proved_by_the_corral_alone}"
        );
    }

    #[test]
    fn the_fast_rank_test_is_sufficient() {
        let mut rng = crate::lp::SplitMix::new(9);
        for d in 1..=6usize {
            let full: Vec<f64> = (0..3 * d * d).map(|_| rng.unit() - 0.5).collect();
            assert!(clear_gram_factor(&full, d).is_some(), "d={d}");
            // the same rows squeezed into a hyperplane (exactly, and to 1e-9) are rejected
            let mut flat = full.clone();
            flat.chunks_exact_mut(d).for_each(|r| r[d - 1] = 0.0);
            assert!(clear_gram_factor(&flat, d).is_none());
            flat.chunks_exact_mut(d)
                .for_each(|r| r[d - 1] = 1e-9 * r[0]);
            assert!(clear_gram_factor(&flat, d).is_none());
            let eig = nalgebra::DMatrix::from_row_slice(3 * d, d, &full).singular_values();
            assert!(eig.min() > 1e-6 * eig.max()); // agrees with the SVD on the full set
        }
        assert!(clear_gram_factor(&[1.0, 0.0], 2).is_none()); // fewer rows than columns
    }

    #[test]
    fn closure_is_decided_alike_at_every_magnitude() {
        let mut rng = crate::lp::SplitMix::new(4);
        for d in 2..=6usize {
            let few: Vec<f64> = (0..d * d).map(|_| rng.unit() - 0.5).collect(); // d wrenches
            let cross = crate::fixtures::cross_polytope(d);
            for s in [1e-300, 1e-200, 1e-80, 1.0, 1e80, 1e200, 1e300] {
                let scaled = |v: &[f64]| v.iter().map(|x| x * s).collect::<Vec<_>>();
                let open = WrenchSystem::new(d, Vec::new(), scaled(&few)).unwrap();
                assert!(!closure(&open).unwrap().closed, "d={d} s={s:e}");
                let closed = WrenchSystem::new(d, Vec::new(), scaled(&cross)).unwrap();
                let c = closure(&closed).unwrap();
                let f = c.internal_force.expect("the cross-polytope is closure");
                assert!(
                    f.iter().all(|&x| (x - 0.5 / d as f64).abs() < 1e-12),
                    "d={d} s={s:e}"
                );
            }
        }
    }

    fn projected(p: &[f64], d: usize) -> Option<Vec<f64>> {
        let c = combine(p, d, &vec![1.0; p.len() / d]);
        projected_internal_force(p, d, &clear_gram_factor(p, d)?, &c, tol::scale(p, d))
    }

    #[test]
    fn projections_certify_easy_grasps_and_leave_hard_ones_to_the_lp() {
        // The cross-polytope: the uniform force is already internal.
        let cross = crate::fixtures::cross_polytope(4);
        assert_eq!(projected(&cross, 4), Some(vec![1.0; 8]));
        // Ten points right of the origin above the axis, one just below it, one to the left:
        // closure, but the single point below must carry most of the force, which the
        // projections do not find; the LP does.
        let mut pts = Vec::new();
        for k in 0..10 {
            pts.extend([1.0, 0.1 + 0.1 * k as f64]);
        }
        pts.extend([1.0, -0.01, -1.0, 0.0]);
        assert_eq!(projected(&pts, 2), None);
        // Closure by a margin of 1e-9: left to the LP (which then agrees with the same set
        // written with bisense pairs).
        assert_eq!(projected(&[1.0, -1e-9], 1), None);
        let w = ws(2, &[], &pts);
        let c = closure(&w).unwrap();
        assert!(c.closed);
        let f = c.internal_force.unwrap();
        assert!(f.iter().all(|&x| x > 0.0));
        assert!(residual(&w, &f) < 1e-12);
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(300))]
        /// Whenever the projections return a force, it is a strictly positive internal force
        /// and the ray-shooting LP agrees that the origin is interior.
        #[test]
        fn projected_forces_are_certificates(
            d in 2usize..=6,
            extra in 1usize..12,
            seed in 0u64..u64::MAX,
        ) {
            let mut rng = crate::lp::SplitMix::new(seed);
            let n = d + extra;
            let p: Vec<f64> = (0..n * d).map(|_| rng.unit() - 0.5).collect();
            if let Some(f) = projected(&p, d) {
                proptest::prop_assert!(f.iter().all(|&x| x > 0.0));
                let mut r = vec![0.0; d];
                for (row, fi) in p.chunks_exact(d).zip(&f) {
                    r.iter_mut().zip(row).for_each(|(a, b)| *a += fi * b);
                }
                proptest::prop_assert!(norm(&r) <= 1e-11 * f.iter().sum::<f64>());
                let c: Vec<f64> = (0..d).map(|j| p.chunks_exact(d).map(|r| r[j]).sum()).collect();
                let b: Vec<f64> = c.iter().map(|x| -x / norm(&c)).collect();
                let dual = ray_dual(&p, d, &b).unwrap().expect("feasible");
                proptest::prop_assert!(dual.bounded && dual.s > 0.0, "s = {}", dual.s);
            }
        }
    }

    fn ws(dim: usize, bi: &[f64], uni: &[f64]) -> WrenchSystem {
        WrenchSystem::new(dim, bi.to_vec(), uni.to_vec()).unwrap()
    }

    fn residual(ws: &WrenchSystem, f: &[f64]) -> f64 {
        let d = ws.dim();
        let mut r = vec![0.0; d];
        for (i, fi) in f.iter().enumerate() {
            r.iter_mut()
                .zip(ws.wrench(i))
                .for_each(|(a, b)| *a += fi * b);
        }
        norm(&r)
    }

    #[test]
    fn simplex_is_closure() {
        let w = ws(2, &[], &[1.0, 0.0, 0.0, 1.0, -1.0, -1.0]);
        let c = closure(&w).unwrap();
        assert!(c.closed);
        let f = c.internal_force.unwrap();
        assert!(f.iter().all(|&x| x > 0.0));
        assert!(residual(&w, &f) < 1e-12);
    }

    #[test]
    fn half_plane_is_not_closure() {
        let w = ws(2, &[], &[1.0, 0.0, 0.0, 1.0, -1.0, 0.5]);
        let c = closure(&w).unwrap();
        assert!(!c.closed);
        let t = c.escape_twist.unwrap();
        for u in w.unisense().chunks(2) {
            assert!(dot(u, &t) >= -1e-12);
        }
    }

    #[test]
    fn bisense_line_plus_two_unisense() {
        // bisense ±e1, unisense e2 and -e2 + e1: closure in R^2.
        let w = ws(2, &[1.0, 0.0], &[0.0, 1.0, 1.0, -1.0]);
        let c = closure(&w).unwrap();
        assert!(c.closed);
        let f = c.internal_force.unwrap();
        assert!(f[1] > 0.0 && f[2] > 0.0);
        assert!(residual(&w, &f) < 1e-12);
    }

    #[test]
    fn an_escape_of_wrenches_mixing_magnitudes_is_a_unit_twist() {
        // Forces in one orthant (open) at 1e-170 of the torques, or torques at 1e170 of the
        // forces: the rank decision's SVD reflected by NaN, and so did the certificate.
        let mut rng = crate::lp::SplitMix::new(3);
        let base: Vec<f64> = (0..72)
            .map(|i| match i % 6 < 3 {
                true => rng.unit() + 0.01,
                false => rng.unit() - 0.5,
            })
            .collect();
        for (force, torque) in [(1e-170, 1.0), (1e-300, 1.0), (1.0, 1e170), (1.0, 1e200)] {
            let w: Vec<f64> = base
                .iter()
                .enumerate()
                .map(|(i, x)| x * if i % 6 < 3 { force } else { torque })
                .collect();
            let c = closure(&ws(6, &[], &w)).unwrap();
            assert!(!c.closed);
            let t = c.escape_twist.unwrap();
            assert!(
                (norm(&t) - 1.0).abs() < 1e-12,
                "{force:e} {torque:e}: {t:?}"
            );
            let y = c.escape_direction.unwrap();
            let scale = tol::scale(&w, 6);
            assert!(rows(&w, 6).all(|u| dot(u, &y) >= -tol::RADIUS * scale));
        }
    }

    #[test]
    fn rank_deficient_is_not_closure() {
        let w = ws(
            3,
            &[],
            &[1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0],
        );
        let c = closure(&w).unwrap();
        assert!(!c.closed);
        let t = c.escape_twist.unwrap();
        assert!((t[0].abs() - 1.0).abs() < 1e-12); // planar twist (ωz, vx, vy) = rotation
    }
}
