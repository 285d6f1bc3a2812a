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
    let mut e = vec![0.0; d];
    e[0] = 1.0;
    set.support(&e, &mut p);
    let neg: Vec<f64> = p.iter().map(|x| -x).collect();
    set.support(&neg, &mut p);
    let mut corral = vec![p.clone()];
    let mut weights = vec![1.0];
    let mut x = p.clone();
    let mut last_norm2 = f64::INFINITY;
    for _ in 0..MAX_MAJOR {
        let xx = dot(&x, &x);
        if xx <= gap_tol {
            break;
        }
        let neg: Vec<f64> = x.iter().map(|v| -v).collect();
        let hv = set.support(&neg, &mut p); // = max -x·p
        let gap = xx + hv; // |x|² - min x·p
        if gap <= gap_tol.max(1e-14 * xx) {
            break;
        }
        if xx >= last_norm2 * (1.0 - 1e-15) && corral.iter().any(|q| same(q, &p, scale)) {
            break; // no progress possible in floating point
        }
        last_norm2 = xx;
        corral.push(p.clone());
        weights.push(0.0);
        minor_cycle(&mut corral, &mut weights, &mut x, scale);
    }
    NearestPoint {
        distance: norm(&x),
        point: x,
        corral,
        weights,
    }
}

fn same(a: &[f64], b: &[f64], scale: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-14 * scale)
}

/// Wolfe's minor cycle: move x to the affine minimiser of the corral, dropping points whose
/// weight would turn negative, until the minimiser lies in the corral's relative interior.
fn minor_cycle(corral: &mut Vec<Vec<f64>>, weights: &mut Vec<f64>, x: &mut Vec<f64>, scale: f64) {
    let d = x.len();
    loop {
        let v = affine_minimizer(corral, scale);
        if v.iter().all(|&vi| vi > 1e-13) {
            *weights = v;
            break;
        }
        // Step from the current weights towards v until a weight reaches zero.
        let mut theta = 1.0f64;
        for (w, vi) in weights.iter().zip(&v) {
            if *vi <= 1e-13 && w - vi > 0.0 {
                theta = theta.min(w / (w - vi));
            }
        }
        for (w, vi) in weights.iter_mut().zip(&v) {
            *w = (1.0 - theta) * *w + theta * vi;
        }
        let mut keep_c = Vec::with_capacity(corral.len());
        let mut keep_w = Vec::with_capacity(corral.len());
        for (c, w) in corral.drain(..).zip(weights.drain(..)) {
            if w > 1e-13 {
                keep_c.push(c);
                keep_w.push(w);
            }
        }
        if keep_c.is_empty() {
            // Degenerate numerics: keep the point of largest weight in v.
            break;
        }
        let total: f64 = keep_w.iter().sum();
        keep_w.iter_mut().for_each(|w| *w /= total);
        *corral = keep_c;
        *weights = keep_w;
        if corral.len() == 1 {
            weights[0] = 1.0;
            break;
        }
    }
    let mut nx = vec![0.0; d];
    for (c, w) in corral.iter().zip(weights.iter()) {
        nx.iter_mut().zip(c).for_each(|(a, b)| *a += w * b);
    }
    *x = nx;
}

/// Weights `v` (summing to 1) of the point of the corral's affine hull nearest the origin.
fn affine_minimizer(corral: &[Vec<f64>], _scale: f64) -> Vec<f64> {
    let m = corral.len();
    if m == 1 {
        return vec![1.0];
    }
    let d = corral[0].len();
    // x = s0 + D λ, minimise |x|²: least squares D λ = -s0 with D = [s_i - s0].
    let mut a = vec![0.0; d * (m - 1)];
    for r in 0..d {
        for i in 1..m {
            a[r * (m - 1) + (i - 1)] = corral[i][r] - corral[0][r];
        }
    }
    let rhs: Vec<f64> = corral[0].iter().map(|x| -x).collect();
    let lambda =
        normal_equations(&a, d, m - 1, &rhs).unwrap_or_else(|| least_squares(&a, d, m - 1, &rhs));
    let mut v = Vec::with_capacity(m);
    v.push(1.0 - lambda.iter().sum::<f64>());
    v.extend(lambda);
    v
}

/// Solves `min |A λ - r|` through the normal equations by Cholesky, for the small, well
/// conditioned systems of Wolfe's corral (affinely independent by construction); `None` when
/// the Gram matrix is not safely positive definite, so that the caller falls back to the SVD.
fn normal_equations(a: &[f64], rows_n: usize, cols: usize, r: &[f64]) -> Option<Vec<f64>> {
    let mut g = vec![0.0; cols * cols];
    let mut rhs = vec![0.0; cols];
    for i in 0..cols {
        for j in 0..=i {
            let v: f64 = (0..rows_n).map(|k| a[k * cols + i] * a[k * cols + j]).sum();
            g[i * cols + j] = v;
            g[j * cols + i] = v;
        }
        rhs[i] = (0..rows_n).map(|k| a[k * cols + i] * r[k]).sum();
    }
    let max_diag = (0..cols).map(|i| g[i * cols + i]).fold(0.0f64, f64::max);
    // Cholesky G = L Lᵀ in place (lower triangle).
    for j in 0..cols {
        let mut diag = g[j * cols + j];
        for k in 0..j {
            diag -= g[j * cols + k] * g[j * cols + k];
        }
        if diag <= 1e-6 * max_diag {
            return None;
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
    Some(rhs)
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
