//! Distance from the origin to a convex set given by its support function: Wolfe's
//! minimum-norm-point algorithm, which is GJK's distance iteration with Wolfe's robust
//! corral update (Wolfe 1976; Gilbert–Johnson–Keerthi 1988), in any dimension d.
//!
//! For a polytope it ends after finitely many support queries with the exact nearest point and
//! its convex weights on at most d + 1 support points; for smooth sets it stops when the duality
//! gap `|x|² - min_{p in G} x·p` falls below `|x|` times the relative tolerance
//! [`crate::tol::DISTANCE`] of the scale, so that the distance is within that tolerance.

use crate::linalg::{dot, least_squares, norm};
use crate::support::SupportSet;
use crate::tol;

/// The nearest point of a convex set to the origin.
#[derive(Debug, Clone)]
pub struct NearestPoint {
    /// `|point|`.
    pub distance: f64,
    pub point: Vec<f64>,
    /// The support points whose convex combination is `point`, row-major (`point.len()`
    /// columns, one row per weight).
    pub corral: Vec<f64>,
    pub weights: Vec<f64>,
}

impl NearestPoint {
    /// The rows of [`Self::corral`].
    pub fn corral_points(&self) -> impl Iterator<Item = &[f64]> {
        self.corral.chunks_exact(self.point.len().max(1))
    }
}

const MAX_MAJOR: usize = 10_000;

/// `|x|`, relative to the scale, below which x is refined ([`Corral::refine`]): there the
/// rounding of `Σ w_i s_i` turns x's direction by more than ~1e-13 rad. Larger points skip
/// the O(m d) step (the outside probe runs once per scored grasp).
const REFINED_BELOW: f64 = 1e-3;

/// Major cycles without progress after which Wolfe's iteration stops.
const STALLED_CYCLES: usize = 4;

/// Wolfe's algorithm on a support oracle.
pub fn nearest_point(set: &dyn SupportSet) -> NearestPoint {
    // Monomorphised for the dimensions of wrench spaces and their subspaces, so that the
    // corral's short loops unroll; any other dimension runs the same code with `d` a variable.
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match set.dim() {
                $($n => wolfe::<$n>(set),)*
                _ => wolfe::<0>(set),
            }
        };
    }
    dispatch!(1 2 3 4 5 6 7 8 9 10 11 12)
}

/// Wolfe's algorithm in dimension `D` (`0`: the set's own dimension, not known at compile time).
fn wolfe<const D: usize>(set: &dyn SupportSet) -> NearestPoint {
    let d = if D == 0 { set.dim() } else { D };
    let scale = set.scale().max(f64::MIN_POSITIVE);
    // The gap bounds the distance from below, `dist >= |x| - gap / |x|`: it is measured
    // against `|x|`, so that a small distance is as accurate as a large one (against `scale²`
    // alone, a distance below 1e-6 of the scale would carry no digit).
    let touching = tol::DISTANCE * scale;
    let mut p = vec![0.0; d];
    // Start from a vertex: the support point of an arbitrary direction, then of its opposite.
    let mut neg = vec![0.0; d];
    neg[0] = 1.0;
    set.support(&neg, &mut p);
    neg.iter_mut().zip(&p).for_each(|(n, x)| *n = -x);
    set.support(&neg, &mut p);
    let mut corral = Corral::<D>::new(d);
    corral.push(&p);
    corral.weights[0] = 1.0;
    let mut x = p.clone();
    // |x|² decreases at every major cycle in exact arithmetic; a few cycles in a row without a
    // relative decrease of 1e-13 mean that rounding (of a thin corral, say) decides the rest.
    let (mut least_norm2, mut stalled) = (f64::INFINITY, 0);
    for _ in 0..MAX_MAJOR {
        let xx = dot(&x, &x);
        if xx <= touching * touching {
            break;
        }
        neg.iter_mut().zip(&x).for_each(|(n, v)| *n = -v);
        let hv = set.support(&neg, &mut p); // = max -x·p
        let gap = xx + hv; // |x|² - min x·p
        if gap <= (touching * xx.sqrt()).max(1e-14 * xx) {
            break;
        }
        if corral.points().any(|q| same(q, &p, scale)) {
            // In exact arithmetic the corral's points have x·q = |x|² > min x·p: a support
            // point already there means that rounding decides the gap.
            break;
        }
        if xx < least_norm2 * (1.0 - 1e-13) {
            (least_norm2, stalled) = (xx, 0);
        } else if stalled == STALLED_CYCLES {
            break;
        } else {
            stalled += 1;
        }
        corral.push(&p);
        corral.minor_cycle(&mut x);
        if dot(&x, &x) < (REFINED_BELOW * scale).powi(2) {
            corral.refine(&mut x);
        }
    }
    NearestPoint {
        distance: norm(&x),
        point: x,
        corral: corral.pts,
        weights: corral.weights,
    }
}

fn same(a: &[f64], b: &[f64], scale: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-14 * scale)
}

/// Wolfe's corral, its convex weights, and the least-squares system of its affine minimiser,
/// kept flat so that a major cycle allocates nothing (the outside probe runs it once per
/// scored grasp).
///
/// The system is factored as the corral grows: a new point adds one row to the Cholesky factor
/// of its normal equations (O(m d + m²)), where factoring anew costs O(m² d + m³). Only a minor
/// cycle that drops points factors anew. The rows and their sums are formed in the same order
/// either way, so the factor is the same, bit for bit.
struct Corral<const D: usize> {
    d: usize,
    /// `m` points, row-major.
    pts: Vec<f64>,
    weights: Vec<f64>,
    /// The affine minimiser's weights.
    affine: Vec<f64>,
    /// Rows `s_i - s_0` for i = 1..m: the columns of the least-squares system `D λ = -s_0`.
    diffs: Vec<f64>,
    /// `Dᵀ(-s_0)`, the right-hand side of its normal equations.
    rhs: Vec<f64>,
    /// The Cholesky factor of `DᵀD`, its lower triangle packed by rows.
    factor: Vec<f64>,
    /// Each row's diagonal before its root, and the largest diagonal entry of `DᵀD`: a pivot
    /// below 1e-6 of that is not safely positive definite.
    pivots: Vec<f64>,
    max_diag: f64,
}

impl<const D: usize> Corral<D> {
    fn new(d: usize) -> Self {
        let m = d + 2;
        Corral {
            d,
            pts: Vec::with_capacity(m * d),
            weights: Vec::with_capacity(m),
            affine: Vec::with_capacity(m),
            diffs: Vec::with_capacity(m * d),
            rhs: Vec::with_capacity(m),
            factor: Vec::with_capacity(m * (m + 1) / 2),
            pivots: Vec::with_capacity(m),
            max_diag: 0.0,
        }
    }

    /// The dimension: `D`, a constant the loops unroll on, unless it is 0.
    #[inline]
    fn dim(&self) -> usize {
        if D == 0 {
            self.d
        } else {
            D
        }
    }

    fn len(&self) -> usize {
        self.weights.len()
    }

    fn points(&self) -> impl Iterator<Item = &[f64]> {
        self.pts.chunks_exact(self.dim())
    }

    /// Adds `p` with weight 0.
    fn push(&mut self, p: &[f64]) {
        self.pts.extend_from_slice(p);
        self.weights.push(0.0);
        if self.len() > 1 {
            self.extend_factor(self.len() - 1);
        }
    }

    /// Appends point `i`'s row `s_i - s_0` to the system and to its factor.
    fn extend_factor(&mut self, i: usize) {
        let d = self.dim();
        let c = i - 1;
        let (s0, rest) = self.pts.split_at(d);
        let si = &rest[c * d..(c + 1) * d];
        self.diffs.extend(si.iter().zip(s0).map(|(a, b)| a - b));
        let (old, new) = self.diffs.split_at(c * d);
        self.rhs.push(new.iter().zip(s0).map(|(a, b)| a * -b).sum());
        let row = c * (c + 1) / 2;
        for (j, cj) in old.chunks_exact(d).enumerate() {
            let rj = j * (j + 1) / 2;
            let mut v = dot(new, cj);
            for k in 0..j {
                v -= self.factor[row + k] * self.factor[rj + k];
            }
            self.factor.push(v / self.factor[rj + j]);
        }
        let g = dot(new, new);
        self.max_diag = self.max_diag.max(g);
        let mut diag = g;
        for k in 0..c {
            diag -= self.factor[row + k] * self.factor[row + k];
        }
        self.pivots.push(diag);
        self.factor.push(diag.sqrt());
    }

    /// Factors the system anew, after points were dropped.
    fn refactor(&mut self) {
        self.diffs.clear();
        self.rhs.clear();
        self.factor.clear();
        self.pivots.clear();
        self.max_diag = 0.0;
        for i in 1..self.len() {
            self.extend_factor(i);
        }
    }

    /// Wolfe's minor cycle: move x to the affine minimiser of the corral, dropping points whose
    /// weight would turn negative, until the minimiser lies in the corral's relative interior.
    fn minor_cycle(&mut self, x: &mut [f64]) {
        let d = self.dim();
        loop {
            self.affine_minimizer();
            if self.affine.iter().all(|&vi| vi > 1e-13) {
                std::mem::swap(&mut self.weights, &mut self.affine);
                break;
            }
            // Step from the current weights towards v until a weight reaches zero.
            let mut theta = 1.0f64;
            for (w, vi) in self.weights.iter().zip(&self.affine) {
                if *vi <= 1e-13 && w - vi > 0.0 {
                    theta = theta.min(w / (w - vi));
                }
            }
            for (w, vi) in self.weights.iter_mut().zip(&self.affine) {
                *w = (1.0 - theta) * *w + theta * vi;
            }
            let mut kept = 0;
            for i in 0..self.len() {
                let w = self.weights[i];
                if w > 1e-13 {
                    self.weights[kept] = w;
                    self.pts.copy_within(i * d..(i + 1) * d, kept * d);
                    kept += 1;
                }
            }
            if kept == 0 {
                // Degenerate numerics, every weight vanished: the corral empties and x becomes
                // 0, which ends the major cycles at distance 0.
                self.weights.clear();
                self.pts.clear();
                self.refactor();
                break;
            }
            self.weights.truncate(kept);
            self.pts.truncate(kept * d);
            let total: f64 = self.weights.iter().sum();
            self.weights.iter_mut().for_each(|w| *w /= total);
            self.refactor();
            if kept == 1 {
                self.weights[0] = 1.0;
                break;
            }
        }
        x.iter_mut().for_each(|a| *a = 0.0);
        for (c, w) in self.pts.chunks_exact(d).zip(&self.weights) {
            x.iter_mut().zip(c).for_each(|(a, b)| *a += w * b);
        }
    }

    /// The affine minimiser `x = Σ w_i s_i` has rounding errors of about ε·scale. Across the
    /// corral's affine hull they only move the distance by as much; along it they turn x's
    /// direction by ε·scale/|x|, which for a small x is enough to pick the wrong support point
    /// (a polygon 1e-9 of its size thick, the origin 1e-9 from it: the direction is off by
    /// ~1e-7 rad, the distance by 6×). So a small x is made orthogonal to the corral's
    /// directions `s_i - s_0` again, to working precision: the residuals `(s_i - s_0)·x` are
    /// small products, accurate where the sum was not.
    fn refine(&self, x: &mut [f64]) {
        let d = self.dim();
        if self.len() < 2 {
            return;
        }
        let along = if self.factor_is_safe() {
            let mut y: Vec<f64> = self.diffs.chunks_exact(d).map(|c| dot(c, x)).collect();
            self.solve_normal(&mut y);
            y
        } else {
            self.least_squares(x)
        };
        for (col, m) in self.diffs.chunks_exact(d).zip(&along) {
            x.iter_mut().zip(col).for_each(|(xi, ci)| *xi -= m * ci);
        }
    }

    /// Whether the factor of `DᵀD` is safely positive definite (every pivot above 1e-6 of the
    /// largest diagonal entry).
    fn factor_is_safe(&self) -> bool {
        let tiny = 1e-6 * self.max_diag;
        self.pivots.iter().all(|&p| p > tiny)
    }

    /// Overwrites `y` with the solution z of `DᵀD z = y`, by the factor.
    fn solve_normal(&self, y: &mut [f64]) {
        let l = |i: usize, k: usize| self.factor[i * (i + 1) / 2 + k];
        let cols = y.len();
        for i in 0..cols {
            let s: f64 = (0..i).map(|k| l(i, k) * y[k]).sum();
            y[i] = (y[i] - s) / l(i, i);
        }
        for i in (0..cols).rev() {
            let s: f64 = ((i + 1)..cols).map(|k| l(k, i) * y[k]).sum();
            y[i] = (y[i] - s) / l(i, i);
        }
    }

    /// The least-squares λ of `D λ = b` by the SVD, for a factor that is not safe.
    fn least_squares(&self, b: &[f64]) -> Vec<f64> {
        let d = self.dim();
        let cols = self.len() - 1;
        let mut a = vec![0.0; d * cols];
        for (i, col) in self.diffs.chunks_exact(d).enumerate() {
            for (r, &v) in col.iter().enumerate() {
                a[r * cols + i] = v;
            }
        }
        least_squares(&a, d, cols, b)
    }

    /// `self.affine` (summing to 1): the weights of the point of the corral's affine hull
    /// nearest the origin, `s_0 + D λ` for the least-squares λ of `D λ = -s_0`: from the factor
    /// when it is safely positive definite, else by the SVD.
    fn affine_minimizer(&mut self) {
        let m = self.len();
        self.affine.clear();
        self.affine.push(1.0);
        if m == 1 {
            return;
        }
        if self.factor_is_safe() {
            let mut y = std::mem::take(&mut self.affine);
            y.extend_from_slice(&self.rhs);
            self.solve_normal(&mut y[1..]);
            self.affine = y;
        } else {
            let neg_s0: Vec<f64> = self.pts[..self.dim()].iter().map(|x| -x).collect();
            let lambda = self.least_squares(&neg_s0);
            self.affine.extend(lambda);
        }
        let total: f64 = self.affine[1..].iter().sum::<f64>();
        self.affine[0] = 1.0 - total;
    }
}

/// The nearest point of conv(points) (row-major, `dim` columns) to the origin, with the convex
/// weights as `(index, weight)` pairs over the input rows.
pub fn nearest_point_of(points: &[f64], dim: usize) -> (NearestPoint, Vec<(usize, f64)>) {
    let hull = crate::support::PointHull::new(points, dim);
    let np = nearest_point(&hull);
    let mut weights = Vec::with_capacity(np.corral.len());
    for (q, &w) in np.corral_points().zip(&np.weights) {
        // Every corral point is a copy of an input row; the support query that produced it
        // picks it again along its own direction unless it is a duplicate.
        let (i, _) = hull.argmax(q);
        let i = if &points[i * dim..(i + 1) * dim] == q {
            i
        } else {
            match crate::linalg::rows(points, dim).position(|r| r == q) {
                Some(j) => j,
                None => continue,
            }
        };
        weights.push((i, w));
    }
    (np, weights)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support::PointHull;

    #[test]
    fn distance_to_a_shifted_square() {
        let pts = [1.0, 1.0, 1.0, -1.0, 3.0, 1.0, 3.0, -1.0];
        let np = nearest_point(&PointHull::new(&pts, 2));
        assert!((np.distance - 1.0).abs() < 1e-12);
        assert!((np.point[0] - 1.0).abs() < 1e-12 && np.point[1].abs() < 1e-12);
    }

    /// The factor a growing corral extends row by row is the one factoring anew computes, bit
    /// for bit, and its affine minimiser is the SVD's least-squares one.
    #[test]
    fn extended_factor_is_the_fresh_one() {
        let mut s = 7u64;
        let mut u = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.3
        };
        for d in [2, 3, 6, 13] {
            let mut corral = Corral::<0>::new(d);
            for m in 1..=d {
                let p: Vec<f64> = (0..d).map(|_| u()).collect();
                corral.push(&p);
                let (factor, pivots) = (corral.factor.clone(), corral.pivots.clone());
                corral.refactor();
                assert_eq!(factor, corral.factor, "d {d}, m {m}");
                assert_eq!(pivots, corral.pivots);
                corral.affine_minimizer();
                let by_cholesky = corral.affine.clone();
                corral.pivots.iter_mut().for_each(|p| *p = 0.0); // forces the SVD
                corral.affine_minimizer();
                for (a, b) in by_cholesky.iter().zip(&corral.affine) {
                    assert!((a - b).abs() < 1e-9, "d {d}, m {m}: {a} vs {b}");
                }
                corral.refactor();
            }
        }
    }

    /// Four points 2.6e-8 of their size from collinear, the origin 1.66e-9 of it outside (the
    /// distance by exact rational arithmetic on the same doubles). Wolfe's iteration once
    /// stopped 9× too far, at a gap measured against the scale squared. A corral must not
    /// repeat a point either: it would start the expansion on a degenerate simplex.
    #[test]
    fn a_small_distance_to_a_thin_set_keeps_its_digits() {
        let pts = [
            -9.77093511189626e-05,
            -0.00020253666898143097,
            9.764476250002226e-05,
            0.00020240274279390643,
            0.00019341617824607666,
            0.000400922362978729,
            9.024083964512756e-05,
            0.00018705557389666773,
        ];
        let hull = PointHull::new(&pts, 2);
        let np = nearest_point(&hull);
        assert!(
            (np.distance - 7.378945892249478e-13).abs() <= 1e-12 * hull.scale(),
            "{}",
            np.distance
        );
        let corral: Vec<&[f64]> = np.corral_points().collect();
        for (i, a) in corral.iter().enumerate() {
            assert!(corral[..i].iter().all(|b| a != b), "{corral:?}");
        }
    }

    #[test]
    fn origin_inside_gives_zero() {
        let pts = [1.0, 0.0, 0.0, 1.0, -1.0, -1.0];
        let np = nearest_point(&PointHull::new(&pts, 2));
        assert!(np.distance < 1e-9);
    }
}
