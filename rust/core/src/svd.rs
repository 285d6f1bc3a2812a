//! The singular value decomposition by one-sided Jacobi rotations (Hestenes' method), for the
//! rank decisions, null spaces and least-squares solutions of [`crate::linalg`].
//!
//! nalgebra's SVD can return wrong factors with no sign of failure (its open issue #1172): a
//! well-conditioned 6 × 23 grip matrix recomposed with an error of 2.5e-3, and requesting the
//! singular vectors can corrupt the singular values. One-sided Jacobi needs no such trust.
//! It rotates pairs of columns of A until they are orthogonal, so that A V = [a_1 … a_m] with
//! V a product of plane rotations: V is orthogonal to rounding by construction, the singular
//! values are the norms |a_j| = |A v_j| measured at the end, and a vector called null has been
//! checked to be one. Its singular values also carry high relative accuracy.
//!
//! The cost is O(sweeps · m² · n) for an n × m matrix, and a tall one (n > m) is first reduced
//! to its m × m triangular factor, so O(n m² + sweeps · m³) there. Every caller factors
//! matrices of at most a few dozen columns, and the sweeps converge quadratically once the
//! columns are nearly orthogonal (6–10 sweeps).

use crate::linalg::dot;

/// The right singular vectors of a matrix with their images: `A v_j = image_j`, where
/// `|image_j|` is the singular value `σ_j`, so `image_j / σ_j` is the left singular vector.
#[derive(Debug, Clone)]
pub struct RightSvd {
    /// The singular values, largest first (`cols` of them, zeros included).
    pub values: Vec<f64>,
    /// `cols` rows of length `cols`: the orthonormal right singular vectors, in the order of
    /// `values`.
    pub vectors: Vec<f64>,
    /// `cols` rows of length `rows`: `A v_j`, in the same order.
    pub images: Vec<f64>,
    pub rows: usize,
    pub cols: usize,
}

impl RightSvd {
    /// The right singular vector `j` (of the `j`-th largest singular value).
    pub fn vector(&self, j: usize) -> &[f64] {
        &self.vectors[j * self.cols..(j + 1) * self.cols]
    }

    /// `A v_j`.
    pub fn image(&self, j: usize) -> &[f64] {
        &self.images[j * self.rows..(j + 1) * self.rows]
    }

    /// The least-norm least-squares solution of `A x = b`, singular values at or below
    /// `cutoff` taken as zero: `x = Σ (A v_j · b / σ_j²) v_j`.
    pub fn solve(&self, b: &[f64], cutoff: f64) -> Vec<f64> {
        let mut x = vec![0.0; self.cols];
        for (j, &sigma) in self.values.iter().enumerate() {
            if sigma <= cutoff {
                break;
            }
            let weight = dot(self.image(j), b) / (sigma * sigma);
            x.iter_mut()
                .zip(self.vector(j))
                .for_each(|(xi, vi)| *xi += weight * vi);
        }
        x
    }
}

/// The most sweeps over all column pairs; convergence takes 6–10, and a matrix that has not
/// converged by then still gets an orthogonal V and measured singular values.
const MAX_SWEEPS: usize = 64;

/// Decomposes the row-major `rows × cols` matrix `a`.
pub fn right_svd(a: &[f64], rows: usize, cols: usize) -> RightSvd {
    debug_assert_eq!(a.len(), rows * cols);
    // The rotations square the entries, which underflow or overflow beyond about 1e±154: the
    // matrix is factored at unit scale, divided by a power of two (exactly).
    let unit = crate::tol::unit_of(a);
    let a = crate::tol::divided_exactly(a, unit);
    // A tall matrix has the right singular vectors of its triangular factor R (A = QR), which
    // the rotations orthogonalise at a cost of `cols` instead of `rows` per column pair; the
    // images A v_j are then formed once, from A itself.
    let (vectors, mut images) = if rows > cols {
        let r = triangular_factor(&a, rows, cols);
        let (_, vectors) = rotate_until_orthogonal(&r, cols, cols);
        let mut images = vec![0.0; cols * rows];
        for (j, v) in vectors.chunks_exact(cols).enumerate() {
            for (i, row) in a.chunks_exact(cols).enumerate() {
                images[j * rows + i] = dot(row, v);
            }
        }
        (vectors, images)
    } else {
        let (images, vectors) = rotate_until_orthogonal(&a, rows, cols);
        (vectors, images)
    };
    let norms: Vec<f64> = images
        .chunks_exact(rows.max(1))
        .map(crate::linalg::norm)
        .collect();
    let mut order: Vec<usize> = (0..cols).collect();
    order.sort_by(|&i, &j| norms[j].total_cmp(&norms[i]));
    let gather = |data: &[f64], len: usize| -> Vec<f64> {
        order
            .iter()
            .flat_map(|&j| data[j * len..(j + 1) * len].iter().copied())
            .collect()
    };
    images.iter_mut().for_each(|x| *x *= unit);
    RightSvd {
        values: order.iter().map(|&j| norms[j] * unit).collect(),
        vectors: gather(&vectors, cols),
        images: gather(&images, rows),
        rows,
        cols,
    }
}

/// One-sided Jacobi on the row-major `rows × cols` matrix `a`: `(A V, V)` with the columns of
/// A V (rows of the first) mutually orthogonal, and V's columns as the rows of the second.
fn rotate_until_orthogonal(a: &[f64], rows: usize, cols: usize) -> (Vec<f64>, Vec<f64>) {
    let mut images = columns_of(a, rows, cols);
    let mut vectors = crate::linalg::identity(cols);
    for _ in 0..MAX_SWEEPS {
        let mut rotated = false;
        for p in 0..cols {
            for q in p + 1..cols {
                rotated |= orthogonalise(&mut images, &mut vectors, rows, cols, p, q);
            }
        }
        if !rotated {
            break;
        }
    }
    (images, vectors)
}

/// The columns of a row-major `rows × cols` matrix, each contiguous (the transpose).
fn columns_of(a: &[f64], rows: usize, cols: usize) -> Vec<f64> {
    let mut columns = vec![0.0; cols * rows];
    for (i, row) in a.chunks_exact(cols.max(1)).enumerate() {
        for (j, &x) in row.iter().enumerate() {
            columns[j * rows + i] = x;
        }
    }
    columns
}

/// Below this a sum of squares may have lost digits to underflow (as [`crate::linalg::norm`]
/// has it).
const TINY_SQUARE: f64 = 1e-290;

/// The `cols × cols` upper triangular R of A = QR (row-major) by Householder reflections, for
/// `rows >= cols`; Q is not kept.
fn triangular_factor(a: &[f64], rows: usize, cols: usize) -> Vec<f64> {
    let mut columns = columns_of(a, rows, cols); // reflected in place
    let mut reflector = vec![0.0; rows];
    for k in 0..cols {
        let x = &columns[k * rows + k..(k + 1) * rows];
        let length = crate::linalg::norm(x);
        if length == 0.0 {
            continue;
        }
        // v = x − α e_1 with α = −sign(x_0)|x| (no cancellation), and H = I − 2vvᵀ/vᵀv.
        let alpha = if x[0] > 0.0 { -length } else { length };
        let v = &mut reflector[k..];
        v.copy_from_slice(x);
        v[0] -= alpha;
        let mut vv = dot(v, v);
        if vv < TINY_SQUARE {
            // H does not depend on |v|: a column far below the matrix's unit scale (1e-170 of
            // it) would square to 0 and reflect by NaN, so v is scaled up by a power of two.
            let up = 1.0 / crate::tol::power_of_two_below(length);
            v.iter_mut().for_each(|x| *x *= up);
            vv = dot(v, v);
        }
        for j in k..cols {
            let column = &mut columns[j * rows + k..(j + 1) * rows];
            let f = 2.0 * dot(v, column) / vv;
            column
                .iter_mut()
                .zip(v.iter())
                .for_each(|(c, vi)| *c -= f * vi);
        }
    }
    let mut r = vec![0.0; cols * cols];
    for j in 0..cols {
        for i in 0..=j {
            r[i * cols + j] = columns[j * rows + i];
        }
    }
    r
}

/// Rotates columns p and q of A V (and of V) in their plane so that they become orthogonal;
/// false when they already are, to rounding.
fn orthogonalise(
    images: &mut [f64],
    vectors: &mut [f64],
    rows: usize,
    cols: usize,
    p: usize,
    q: usize,
) -> bool {
    let (ap, aq) = pair(images, rows, p, q);
    let alpha = dot(ap, ap);
    let beta = dot(aq, aq);
    let gamma = dot(ap, aq);
    if gamma.abs() <= f64::EPSILON * (alpha * beta).sqrt() {
        return false;
    }
    // The smaller root t of t² + 2ζt − 1 = 0 (a rotation by at most 45°), ζ = (β − α) / 2γ.
    let zeta = (beta - alpha) / (2.0 * gamma);
    let t = zeta.signum() / (zeta.abs() + zeta.hypot(1.0));
    let c = 1.0 / t.hypot(1.0);
    let s = c * t;
    rotate(ap, aq, c, s);
    let (vp, vq) = pair(vectors, cols, p, q);
    rotate(vp, vq, c, s);
    true
}

/// Rows p < q of a matrix with rows of length `len`, both mutable.
fn pair(data: &mut [f64], len: usize, p: usize, q: usize) -> (&mut [f64], &mut [f64]) {
    let (head, tail) = data.split_at_mut(q * len);
    (&mut head[p * len..(p + 1) * len], &mut tail[..len])
}

fn rotate(x: &mut [f64], y: &mut [f64], c: f64, s: f64) {
    for (a, b) in x.iter_mut().zip(y.iter_mut()) {
        let (u, v) = (*a, *b);
        *a = c * u - s * v;
        *b = s * u + c * v;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// max |A - Σ σ_j u_j v_jᵀ| and max |VᵀV - I|.
    fn errors(a: &[f64], rows: usize, cols: usize, svd: &RightSvd) -> (f64, f64) {
        let mut recomposed = vec![0.0; rows * cols];
        for j in 0..cols {
            for i in 0..rows {
                for k in 0..cols {
                    recomposed[i * cols + k] += svd.image(j)[i] * svd.vector(j)[k];
                }
            }
        }
        let recompose = a
            .iter()
            .zip(&recomposed)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        let mut orthogonality: f64 = 0.0;
        for i in 0..cols {
            for j in 0..cols {
                let expected = if i == j { 1.0 } else { 0.0 };
                let e = (dot(svd.vector(i), svd.vector(j)) - expected).abs();
                orthogonality = orthogonality.max(e);
            }
        }
        (recompose, orthogonality)
    }

    #[test]
    fn all_ones_matrices_have_one_singular_value() {
        // nalgebra's issue #1172: svd(true, true) of the 3 × 5 all-ones matrix returned
        // σ_1 = 4.54 for the exact √15, and fails on 231 of the 841 all-ones shapes up to 30.
        for (rows, cols) in [(3, 5), (5, 3), (6, 21), (21, 6), (30, 30), (1, 7)] {
            let a = vec![1.0; rows * cols];
            let svd = right_svd(&a, rows, cols);
            let exact = ((rows * cols) as f64).sqrt();
            assert!(
                (svd.values[0] - exact).abs() <= 1e-14 * exact,
                "{rows}x{cols}"
            );
            assert!(svd.values[1..].iter().all(|&s| s <= 1e-14 * exact));
            let (recompose, orthogonality) = errors(&a, rows, cols, &svd);
            assert!(recompose < 1e-14 && orthogonality < 1e-14);
        }
    }

    #[test]
    fn a_column_far_below_the_others_is_factored() {
        // 12 × 6 with columns 0-2 at 1e-170 of the others: their reflectors' squares
        // underflowed, and every vector came out NaN.
        let mut rng = crate::lp::SplitMix::new(9);
        for tiny in [1e-150, 1e-170, 1e-250, 1e-300] {
            let a: Vec<f64> = (0..72)
                .map(|i| (rng.unit() - 0.5) * if i % 6 < 3 { tiny } else { 1.0 })
                .collect();
            let svd = right_svd(&a, 12, 6);
            assert!(svd.vectors.iter().chain(&svd.values).all(|x| x.is_finite()));
            let (recompose, orthogonality) = errors(&a, 12, 6, &svd);
            assert!(recompose < 1e-14 && orthogonality < 1e-14, "{tiny:e}");
            assert!(
                svd.values[2] > 0.1 && svd.values[3] < 1e-100,
                "{:?}",
                svd.values
            );
        }
    }

    #[test]
    fn a_small_integer_matrix() {
        // Also from #1172, where nalgebra returned Σσ² = 21.0437 for ‖A‖²_F = 21. AᵀA has the
        // eigenvalues 10, 10 and 1.
        let a = [1.0, 2.0, 2.0, 2.0, -1.0, -1.0, 2.0, 1.0, -1.0];
        let svd = right_svd(&a, 3, 3);
        let exact = [10f64.sqrt(), 10f64.sqrt(), 1.0];
        for (s, e) in svd.values.iter().zip(exact) {
            assert!((s - e).abs() < 1e-14, "{:?}", svd.values);
        }
    }

    #[test]
    fn the_least_squares_solution_of_a_rank_deficient_system() {
        // Rows (1, 1), (2, 2): rank one. (s - 1)² + (2s - 4)² is least at s = x + y = 1.8,
        // and the least-norm solution splits s evenly.
        let a = [1.0, 1.0, 2.0, 2.0];
        let svd = right_svd(&a, 2, 2);
        let x = svd.solve(&[1.0, 4.0], 1e-12);
        assert!(
            (x[0] - 0.9).abs() < 1e-15 && (x[1] - 0.9).abs() < 1e-15,
            "{x:?}"
        );
    }

    #[test]
    fn extreme_scales_factor_as_the_unit_matrix_does() {
        // Scaled by powers of two, bit for bit; the squares of these entries would underflow
        // or overflow.
        let a = [3.0, 1.0, -2.0, 0.5, 4.0, 1.0];
        let unit = right_svd(&a, 2, 3);
        for e in [-1010, -700, 700, 1000] {
            let s = 2f64.powi(e);
            let scaled: Vec<f64> = a.iter().map(|x| x * s).collect();
            let svd = right_svd(&scaled, 2, 3);
            let expected: Vec<f64> = unit.values.iter().map(|v| v * s).collect();
            assert_eq!(svd.values, expected, "2^{e}");
            assert_eq!(svd.vectors, unit.vectors, "2^{e}");
        }
    }

    proptest! {
        #[test]
        fn factors_recompose_the_matrix(
            rows in 1usize..9,
            cols in 1usize..9,
            rank in 0usize..9,
            seed in proptest::collection::vec(-1.0f64..1.0, 2 * 81),
        ) {
            // A product of (rows × rank) and (rank × cols) factors, so rank deficiency is
            // common; the exact rank is min(rank, rows, cols) with probability one.
            let rank = rank.min(rows).min(cols);
            let mut a = vec![0.0; rows * cols];
            for i in 0..rows {
                for k in 0..cols {
                    a[i * cols + k] = (0..rank).map(|r| seed[i * 9 + r] * seed[81 + r * 9 + k]).sum();
                }
            }
            let svd = right_svd(&a, rows, cols);
            let (recompose, orthogonality) = errors(&a, rows, cols, &svd);
            prop_assert!(recompose < 1e-13, "recomposition error {recompose}");
            prop_assert!(orthogonality < 1e-14, "V not orthogonal: {orthogonality}");
            prop_assert!(svd.values.windows(2).all(|w| w[0] >= w[1]));
            let top = svd.values[0].max(1e-300);
            let numeric_rank = svd.values.iter().filter(|&&s| s > 1e-12 * top).count();
            prop_assert_eq!(numeric_rank, if svd.values[0] > 0.0 { rank } else { 0 });
            // Images are mutually orthogonal.
            for i in 0..cols {
                for j in 0..i {
                    prop_assert!(dot(svd.image(i), svd.image(j)).abs() < 1e-13);
                }
            }
        }
    }
}
