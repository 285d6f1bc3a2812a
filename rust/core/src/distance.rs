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
    /// The support points whose convex combination is `point`.
    pub corral: Vec<Vec<f64>>,
    pub weights: Vec<f64>,
}

const MAX_MAJOR: usize = 10_000;

/// Wolfe's algorithm on a support oracle.
pub fn nearest_point(set: &dyn SupportSet) -> NearestPoint {
    let d = set.dim();
    let scale = set.scale().max(f64::MIN_POSITIVE);
    let gap_tol = tol::DISTANCE * scale * scale;
    let mut p = vec![0.0; d];
    // Start from a vertex: the support point of an arbitrary direction, then of its opposite.
    let mut neg = vec![0.0; d];
    neg[0] = 1.0;
    set.support(&neg, &mut p);
    neg.iter_mut().zip(&p).for_each(|(n, x)| *n = -x);
    set.support(&neg, &mut p);
    let mut corral = Corral::new(d);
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
        corral: corral.points().map(|q| q.to_vec()).collect(),
        weights: corral.weights,
    }
}

fn same(a: &[f64], b: &[f64], scale: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-14 * scale)
}

/// Wolfe's corral, its convex weights and the scratch space of its minor cycles, kept flat so
/// that a major cycle allocates nothing (the outside probe runs it once per scored grasp).
struct Corral {
    d: usize,
    /// `m` points, row-major.
    pts: Vec<f64>,
    weights: Vec<f64>,
    /// The affine minimiser's weights, and its least-squares system.
    affine: Vec<f64>,
    diffs: Vec<f64>,
    rhs: Vec<f64>,
    gram: Vec<f64>,
}

impl Corral {
    fn new(d: usize) -> Self {
        let m = d + 2;
        Corral {
            d,
            pts: Vec::with_capacity(m * d),
            weights: Vec::with_capacity(m),
            affine: Vec::with_capacity(m),
            diffs: Vec::with_capacity(m * d),
            rhs: Vec::with_capacity(d),
            gram: Vec::with_capacity(m * m),
        }
    }

    fn len(&self) -> usize {
        self.weights.len()
    }

    fn points(&self) -> impl Iterator<Item = &[f64]> {
        self.pts.chunks_exact(self.d)
    }

    /// Adds `p` with weight 0.
    fn push(&mut self, p: &[f64]) {
        self.pts.extend_from_slice(p);
        self.weights.push(0.0);
    }

    /// Wolfe's minor cycle: move x to the affine minimiser of the corral, dropping points whose
    /// weight would turn negative, until the minimiser lies in the corral's relative interior.
    fn minor_cycle(&mut self, x: &mut [f64]) {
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
            let d = self.d;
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
                break;
            }
            self.weights.truncate(kept);
            self.pts.truncate(kept * d);
            let total: f64 = self.weights.iter().sum();
            self.weights.iter_mut().for_each(|w| *w /= total);
            if kept == 1 {
                self.weights[0] = 1.0;
                break;
            }
        }
        x.iter_mut().for_each(|a| *a = 0.0);
        for (c, w) in self.pts.chunks_exact(self.d).zip(&self.weights) {
            x.iter_mut().zip(c).for_each(|(a, b)| *a += w * b);
        }
    }

    /// `self.affine` (summing to 1): the weights of the point of the corral's affine hull
    /// nearest the origin.
    fn affine_minimizer(&mut self) {
        let m = self.len();
        self.affine.clear();
        if m == 1 {
            self.affine.push(1.0);
            return;
        }
        let d = self.d;
        let cols = m - 1;
        // x = s0 + D λ, minimise |x|²: least squares D λ = -s0 with D = [s_i - s0], whose
        // columns are kept here as rows (contiguous for the normal equations' dot products).
        let (s0, rest) = self.pts.split_at(d);
        self.diffs.clear();
        for p in rest.chunks_exact(d) {
            self.diffs.extend(p.iter().zip(s0).map(|(a, b)| a - b));
        }
        self.rhs.clear();
        self.rhs.extend(s0.iter().map(|x| -x));
        let solved = normal_equations(&self.diffs, d, &self.rhs, &mut self.gram, &mut self.affine);
        if !solved {
            let mut a = vec![0.0; d * cols];
            for (i, col) in self.diffs.chunks_exact(d).enumerate() {
                for (r, &v) in col.iter().enumerate() {
                    a[r * cols + i] = v;
                }
            }
            self.affine.clear();
            self.affine.extend(least_squares(&a, d, cols, &self.rhs));
        }
        let total: f64 = self.affine.iter().sum::<f64>();
        self.affine.insert(0, 1.0 - total);
    }
}

/// Solves `min |A λ - r|` through the normal equations by Cholesky into `out`, for the small,
/// well conditioned systems of Wolfe's corral (affinely independent by construction); false
/// when the Gram matrix is not safely positive definite, so that the caller falls back to the
/// SVD. `columns` holds A's columns as rows of length `r.len()`; `g` is scratch space.
fn normal_equations(
    columns: &[f64],
    rows_n: usize,
    r: &[f64],
    g: &mut Vec<f64>,
    out: &mut Vec<f64>,
) -> bool {
    let cols = columns.len() / rows_n;
    g.clear();
    g.resize(cols * cols, 0.0);
    out.clear();
    out.resize(cols, 0.0);
    let rhs = out;
    for (i, ci) in columns.chunks_exact(rows_n).enumerate() {
        for (j, cj) in columns.chunks_exact(rows_n).enumerate().take(i + 1) {
            let v = dot(ci, cj);
            g[i * cols + j] = v;
            g[j * cols + i] = v;
        }
        rhs[i] = dot(ci, r);
    }
    let max_diag = (0..cols).map(|i| g[i * cols + i]).fold(0.0f64, f64::max);
    // Cholesky G = L Lᵀ in place (lower triangle).
    for j in 0..cols {
        let mut diag = g[j * cols + j];
        for k in 0..j {
            diag -= g[j * cols + k] * g[j * cols + k];
        }
        if diag <= 1e-6 * max_diag {
            return false;
        }
        let l = diag.sqrt();
        g[j * cols + j] = l;
        for i in (j + 1)..cols {
            let mut v = g[i * cols + j];
            for k in 0..j {
                v -= g[i * cols + k] * g[j * cols + k];
            }
            g[i * cols + j] = v / l;
        }
    }
    for i in 0..cols {
        let s: f64 = (0..i).map(|k| g[i * cols + k] * rhs[k]).sum();
        rhs[i] = (rhs[i] - s) / g[i * cols + i];
    }
    for i in (0..cols).rev() {
        let s: f64 = ((i + 1)..cols).map(|k| g[k * cols + i] * rhs[k]).sum();
        rhs[i] = (rhs[i] - s) / g[i * cols + i];
    }
    true
}

/// The nearest point of conv(points) (row-major, `dim` columns) to the origin, with the convex
/// weights as `(index, weight)` pairs over the input rows.
pub fn nearest_point_of(points: &[f64], dim: usize) -> (NearestPoint, Vec<(usize, f64)>) {
    let hull = crate::support::PointHull::new(points, dim);
    let np = nearest_point(&hull);
    let mut weights = Vec::with_capacity(np.corral.len());
    for (q, &w) in np.corral.iter().zip(&np.weights) {
        // Every corral point is a copy of an input row; the support query that produced it
        // picks it again along its own direction unless it is a duplicate.
        let (i, _) = hull.argmax(q);
        let i = if &points[i * dim..(i + 1) * dim] == q.as_slice() {
            i
        } else {
            match crate::linalg::rows(points, dim).position(|r| r == q.as_slice()) {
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

    #[test]
    fn origin_inside_gives_zero() {
        let pts = [1.0, 0.0, 0.0, 1.0, -1.0, -1.0];
        let np = nearest_point(&PointHull::new(&pts, 2));
        assert!(np.distance < 1e-9);
    }
}
