//! Distance from the origin to a convex set given by its support function: Wolfe's
//! minimum-norm-point algorithm, which is GJK's distance iteration with Wolfe's robust
//! corral update (Wolfe 1976; Gilbert–Johnson–Keerthi 1988), in any dimension d.
//!
//! For a polytope it ends after finitely many support queries with the exact nearest point and
//! its convex weights on at most d + 1 support points; for smooth sets it stops when the duality
//! gap `|x|² - min_{p in G} x·p` falls below the relative tolerance [`crate::tol::DISTANCE`].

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
    let gap_tol = tol::DISTANCE * scale * scale;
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
    let mut last_norm2 = f64::INFINITY;
    for _ in 0..MAX_MAJOR {
        let xx = dot(&x, &x);
        if xx <= gap_tol {
            break;
        }
        neg.iter_mut().zip(&x).for_each(|(n, v)| *n = -v);
        let hv = set.support(&neg, &mut p); // = max -x·p
        let gap = xx + hv; // |x|² - min x·p
        if gap <= gap_tol.max(1e-14 * xx) {
            break;
        }
        if xx >= last_norm2 * (1.0 - 1e-15) && corral.points().any(|q| same(q, &p, scale)) {
            break; // no progress possible in floating point
        }
        last_norm2 = xx;
        corral.push(&p);
        corral.minor_cycle(&mut x);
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
        let cols = m - 1;
        let tiny = 1e-6 * self.max_diag;
        if self.pivots.iter().all(|&p| p > tiny) {
            let l = |i: usize, k: usize| self.factor[i * (i + 1) / 2 + k];
            let y = &mut self.affine;
            y.extend_from_slice(&self.rhs);
            for i in 0..cols {
                let s: f64 = (0..i).map(|k| l(i, k) * y[1 + k]).sum();
                y[1 + i] = (y[1 + i] - s) / l(i, i);
            }
            for i in (0..cols).rev() {
                let s: f64 = ((i + 1)..cols).map(|k| l(k, i) * y[1 + k]).sum();
                y[1 + i] = (y[1 + i] - s) / l(i, i);
            }
        } else {
            let d = self.dim();
            let mut a = vec![0.0; d * cols];
            for (i, col) in self.diffs.chunks_exact(d).enumerate() {
                for (r, &v) in col.iter().enumerate() {
                    a[r * cols + i] = v;
                }
            }
            let neg_s0: Vec<f64> = self.pts[..d].iter().map(|x| -x).collect();
            self.affine.extend(least_squares(&a, d, cols, &neg_s0));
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

    #[test]
    fn origin_inside_gives_zero() {
        let pts = [1.0, 0.0, 0.0, 1.0, -1.0, -1.0];
        let np = nearest_point(&PointHull::new(&pts, 2));
        assert!(np.distance < 1e-9);
    }
}
