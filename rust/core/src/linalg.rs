//! Small dense linear algebra shared by the algorithms: dot products, rank and orthonormal
//! bases of spans and their complements, hyperplanes through d points, pivoted choices of
//! independent rows and small inverses.

use crate::svd::right_svd;

/// Dot product of two equally long slices.
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Dot product of the first `D` entries of `a` with `b`, summed in order (the fixed length
/// lets the loop unroll; the hot loops of the expansion and of the hull's support use it).
#[inline]
pub fn dot_fixed<const D: usize>(a: &[f64], b: &[f64; D]) -> f64 {
    let a = &a[..D];
    let mut s = 0.0;
    for k in 0..D {
        s += a[k] * b[k];
    }
    s
}

/// Euclidean norm, at any magnitude: where the sum of squares overflows or may have lost
/// digits to underflow (entries beyond about 1e±154), the entries are measured relative to the
/// largest (an infinite norm only when the norm itself exceeds the largest float).
#[inline]
pub fn norm(a: &[f64]) -> f64 {
    let square = dot(a, a);
    if (square.is_finite() && square >= 1e-290) || square.is_nan() {
        square.sqrt()
    } else {
        crate::tol::scale(a, a.len())
    }
}

/// `v / |v|` at any magnitude, subnormal to the largest (scaled to unit size first, exactly);
/// `None` for the zero vector or one that is not finite.
pub fn unit_vector(v: &[f64]) -> Option<Vec<f64>> {
    if v.iter().all(|&x| x == 0.0) || v.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let scaled = crate::tol::divided_exactly(v, crate::tol::unit_of(v));
    let len = norm(&scaled);
    Some(scaled.iter().map(|x| x / len).collect())
}

/// Rows of a row-major `(len / dim, dim)` array.
pub fn rows(data: &[f64], dim: usize) -> impl Iterator<Item = &[f64]> {
    data.chunks_exact(dim.max(1))
}

/// The points, each moved by `t·by`, flattened: the sets `{x_i + t·by}` in which ray shooting
/// and the closure test look for the origin.
pub fn translated<'a>(points: impl Iterator<Item = &'a [f64]>, by: &[f64], t: f64) -> Vec<f64> {
    points
        .flat_map(|x| x.iter().zip(by).map(move |(xi, bi)| xi + t * bi))
        .collect()
}

/// An orthonormal basis of the span of some vectors in R^d, and of its orthogonal complement.
#[derive(Debug, Clone)]
pub struct SpanSplit {
    /// `rank` rows of length `dim` spanning the vectors.
    pub span: Vec<f64>,
    /// `dim - rank` rows of length `dim` spanning the orthogonal complement.
    pub complement: Vec<f64>,
    pub rank: usize,
    pub dim: usize,
}

/// Splits R^d into span(rows) and its orthogonal complement. Singular values below
/// `rel_tol * scale` count as zero, where `scale` is given by the caller (usually the input's).
pub fn span_split(data: &[f64], dim: usize, scale: f64, rel_tol: f64) -> SpanSplit {
    let n = data.len() / dim.max(1);
    if n == 0 || scale == 0.0 {
        return SpanSplit {
            span: Vec::new(),
            complement: identity(dim),
            rank: 0,
            dim,
        };
    }
    // The eigenvectors of the d x d Gram matrix would square the condition number; the SVD of
    // the n x d matrix itself does not.
    let svd = right_svd(data, n, dim);
    let cutoff = rel_tol * scale * (n.max(dim) as f64).sqrt();
    let rank = svd.values.iter().take_while(|&&s| s > cutoff).count();
    let (span, complement) = svd.vectors.split_at(rank * dim);
    SpanSplit {
        span: span.to_vec(),
        complement: complement.to_vec(),
        rank,
        dim,
    }
}

/// The d x d identity as `d` rows.
pub fn identity(dim: usize) -> Vec<f64> {
    let mut out = vec![0.0; dim * dim];
    for i in 0..dim {
        out[i * dim + i] = 1.0;
    }
    out
}

/// Coordinates of each row of `data` in the orthonormal basis `basis` (rows): `data @ basis^T`.
pub fn project_rows(data: &[f64], dim: usize, basis: &[f64]) -> Vec<f64> {
    let k = basis.len() / dim.max(1);
    let mut out = Vec::with_capacity(data.len() / dim.max(1) * k);
    for r in rows(data, dim) {
        for b in rows(basis, dim) {
            out.push(dot(r, b));
        }
    }
    out
}

/// `coords @ basis`: lifts coordinates in an orthonormal basis back to R^d.
pub fn lift(coords: &[f64], basis: &[f64], dim: usize) -> Vec<f64> {
    let mut out = vec![0.0; dim];
    for (c, b) in coords.iter().zip(rows(basis, dim)) {
        for (o, x) in out.iter_mut().zip(b) {
            *o += c * x;
        }
    }
    out
}

/// The unit normal of the hyperplane through `d` points of R^d (given as row slices), or
/// `None` when they are affinely dependent (relative to `scale`). Gaussian elimination with
/// full pivoting on the `(d-1) x d` matrix of differences; the normal spans its null space.
pub fn hyperplane_normal(points: &[&[f64]], dim: usize, scale: f64) -> Option<Vec<f64>> {
    let rows_n = dim - 1;
    let mut m = vec![0.0; rows_n * dim];
    for i in 0..rows_n {
        for j in 0..dim {
            m[i * dim + j] = points[i + 1][j] - points[0][j];
        }
    }
    null_vector(&mut m, rows_n, dim, scale)
}

/// The unit vector orthogonal to `dim - 1` given vectors, or `None` if they are dependent.
pub fn orthogonal_normal(vectors: &[&[f64]], dim: usize, scale: f64) -> Option<Vec<f64>> {
    let rows_n = dim - 1;
    let mut m = vec![0.0; rows_n * dim];
    for (i, v) in vectors.iter().enumerate().take(rows_n) {
        m[i * dim..(i + 1) * dim].copy_from_slice(v);
    }
    null_vector(&mut m, rows_n, dim, scale)
}

/// Null vector of a `(dim-1) x dim` row-major matrix of full row rank, by elimination with
/// full pivoting. Consumes `m` as scratch space.
fn null_vector(m: &mut [f64], rows_n: usize, dim: usize, scale: f64) -> Option<Vec<f64>> {
    let mut col_perm: Vec<usize> = (0..dim).collect();
    let tol = crate::tol::RANK * scale.max(f64::MIN_POSITIVE);
    for k in 0..rows_n {
        // Full pivot over the remaining submatrix.
        let (mut pr, mut pc, mut best) = (k, k, 0.0);
        for i in k..rows_n {
            for j in k..dim {
                let a = m[i * dim + col_perm[j]].abs();
                if a > best {
                    best = a;
                    pr = i;
                    pc = j;
                }
            }
        }
        if best <= tol {
            return None;
        }
        if pr != k {
            for j in 0..dim {
                m.swap(k * dim + j, pr * dim + j);
            }
        }
        col_perm.swap(k, pc);
        let piv = m[k * dim + col_perm[k]];
        for i in (k + 1)..rows_n {
            let f = m[i * dim + col_perm[k]] / piv;
            if f != 0.0 {
                for &c in &col_perm[k..dim] {
                    m[i * dim + c] -= f * m[k * dim + c];
                }
            }
        }
    }
    // Free variable: the last permuted column, set to 1; back-substitute the pivots.
    let mut x = vec![0.0; dim];
    let free = col_perm[dim - 1];
    x[free] = 1.0;
    for k in (0..rows_n).rev() {
        let mut s = 0.0;
        for &c in &col_perm[(k + 1)..dim] {
            s += m[k * dim + c] * x[c];
        }
        x[col_perm[k]] = -s / m[k * dim + col_perm[k]];
    }
    let n = norm(&x);
    if !n.is_finite() || n == 0.0 {
        return None;
    }
    x.iter_mut().for_each(|v| *v /= n);
    Some(x)
}

/// The least-squares solution of least norm of `a x = b` (a is `rows x cols`, row-major): the
/// SVD's pseudo-inverse ([`crate::svd`], singular values below 1e-12 of the largest dropped),
/// refined against the residual until a step no longer changes x.
pub fn least_squares(a: &[f64], rows_n: usize, cols: usize, b: &[f64]) -> Vec<f64> {
    if rows_n == 0 || cols == 0 {
        return vec![0.0; cols];
    }
    let svd = right_svd(a, rows_n, cols);
    let cutoff = svd.values[0] * 1e-12;
    let mut x = svd.solve(b, cutoff);
    for _ in 0..REFINEMENTS {
        let residual: Vec<f64> = rows(a, cols)
            .zip(b)
            .map(|(r, bi)| bi - dot(r, &x))
            .collect();
        let step = svd.solve(&residual, cutoff);
        x.iter_mut().zip(&step).for_each(|(xi, si)| *xi += si);
        if norm(&step) <= f64::EPSILON * norm(&x) {
            break;
        }
    }
    x
}

/// The most refinement steps of [`least_squares`] (two sufficed on every case seen).
const REFINEMENTS: usize = 8;

/// The inverse of a row-major `n x n` matrix, or `None` when it is singular or the inverse is
/// not finite ([`inverse_into`] on heap copies).
pub fn inverse(a: &[f64], n: usize) -> Option<Vec<f64>> {
    if n == 0 || a.len() != n * n {
        return None;
    }
    let mut work = a.to_vec();
    let mut out = vec![0.0; n * n];
    inverse_into::<0>(&mut work, &mut out, n).then_some(out)
}

/// Writes the inverse of the row-major `n x n` matrix `a` into `inv`, by Gauss–Jordan
/// elimination with partial pivoting (`a` is overwritten); false when a pivot vanishes or the
/// inverse is not finite. The caller owns the storage, so that the expansion's starting
/// simplex, which takes one inverse per expansion, can keep both matrices on the stack.
/// `N` is `n` known at compile time, so that the short loops unroll (`0`: not known).
#[inline]
pub fn inverse_into<const N: usize>(a: &mut [f64], inv: &mut [f64], n: usize) -> bool {
    let n = if N == 0 { n } else { N };
    if n == 0 || a.len() != n * n || inv.len() != n * n {
        return false;
    }
    inv.fill(0.0);
    (0..n).for_each(|i| inv[i * n + i] = 1.0);
    for k in 0..n {
        let pr = (k..n)
            .max_by(|&i, &j| a[i * n + k].abs().total_cmp(&a[j * n + k].abs()))
            .unwrap_or(k);
        if a[pr * n + k] == 0.0 {
            return false;
        }
        for m in [&mut *a, &mut *inv] {
            if pr != k {
                let (top, bottom) = m.split_at_mut(pr * n);
                top[k * n..(k + 1) * n].swap_with_slice(&mut bottom[..n]);
            }
        }
        // The pivot row, and the other rows of both matrices around it.
        let (a_above, a_rest) = a.split_at_mut(k * n);
        let (a_pivot, a_below) = a_rest.split_at_mut(n);
        let (inv_above, inv_rest) = inv.split_at_mut(k * n);
        let (inv_pivot, inv_below) = inv_rest.split_at_mut(n);
        let scale = 1.0 / a_pivot[k];
        a_pivot.iter_mut().for_each(|x| *x *= scale);
        inv_pivot.iter_mut().for_each(|x| *x *= scale);
        let rows = a_above
            .chunks_exact_mut(n)
            .chain(a_below.chunks_exact_mut(n));
        let inv_rows = inv_above
            .chunks_exact_mut(n)
            .chain(inv_below.chunks_exact_mut(n));
        for (row, inv_row) in rows.zip(inv_rows) {
            let f = row[k];
            if f != 0.0 {
                row.iter_mut().zip(&*a_pivot).for_each(|(x, p)| *x -= f * p);
                inv_row
                    .iter_mut()
                    .zip(&*inv_pivot)
                    .for_each(|(x, p)| *x -= f * p);
            }
        }
    }
    inv.iter().all(|x| x.is_finite())
}

/// At most `dim` indices of rows of `data` (row-major `(len / dim, dim)`) that are linearly
/// independent, chosen by Gram–Schmidt with pivoting: the groups (ranges of row indices) are
/// taken in order, and within a group each step takes the row with the largest residual after
/// projecting out the rows already chosen, until the residuals fall to `rel_tol` times the
/// largest row norm. O(len · dim) per step, so O(len · dim²) in all.
pub fn pivoted_rows(
    data: &[f64],
    dim: usize,
    groups: &[std::ops::Range<usize>],
    rel_tol: f64,
) -> Vec<usize> {
    let scale = crate::tol::scale(data, dim);
    let mut chosen = Vec::with_capacity(dim);
    if scale == 0.0 {
        return chosen;
    }
    // Unit-scale residuals, so that the cut-off is absolute.
    let mut res: Vec<f64> = data.iter().map(|x| x / scale).collect();
    for group in groups {
        while chosen.len() < dim {
            // The first of equally long residuals wins (symmetric friction cones tie).
            let (j, rn) = group
                .clone()
                .filter(|j| !chosen.contains(j))
                .map(|j| (j, norm(&res[j * dim..(j + 1) * dim])))
                .fold(
                    (usize::MAX, 0.0),
                    |best, c| if c.1 > best.1 { c } else { best },
                );
            if j == usize::MAX || rn <= rel_tol {
                break;
            }
            let q: Vec<f64> = res[j * dim..(j + 1) * dim].iter().map(|x| x / rn).collect();
            for r in res.chunks_exact_mut(dim) {
                let c = dot(&q, r);
                r.iter_mut().zip(&q).for_each(|(x, qi)| *x -= c * qi);
            }
            chosen.push(j);
        }
    }
    chosen
}

/// Singular values of a row-major `rows x cols` matrix, largest first (the `min(rows, cols)`
/// that can be non-zero).
pub fn singular_values(a: &[f64], rows_n: usize, cols: usize) -> Vec<f64> {
    if rows_n == 0 || cols == 0 {
        return Vec::new();
    }
    let mut values = right_svd(a, rows_n, cols).values;
    values.truncate(rows_n.min(cols));
    values
}

/// An orthonormal basis (`dim - 1` rows) of the orthogonal complement of the unit vector `b`,
/// from the Householder reflection that maps `b` to a multiple of `e_0`.
pub fn complement_of_unit(b: &[f64]) -> Vec<f64> {
    let d = b.len();
    let sign = if b[0] >= 0.0 { 1.0 } else { -1.0 };
    let mut v = b.to_vec();
    v[0] += sign;
    let vv = dot(&v, &v);
    let mut out = Vec::with_capacity(d.saturating_sub(1) * d);
    for i in 1..d {
        // Row i of H = I - 2 v vᵀ / vᵀv.
        for (j, vj) in v.iter().enumerate() {
            let e = if i == j { 1.0 } else { 0.0 };
            out.push(e - 2.0 * v[i] * vj / vv);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_of_axis_points() {
        let p: Vec<Vec<f64>> = vec![
            vec![1.0, 0.0, 0.0],
            vec![0.0, 1.0, 0.0],
            vec![0.0, 0.0, 1.0],
        ];
        let refs: Vec<&[f64]> = p.iter().map(|v| v.as_slice()).collect();
        let n = hyperplane_normal(&refs, 3, 1.0).unwrap();
        let s = 1.0 / 3f64.sqrt();
        for x in n {
            assert!((x.abs() - s).abs() < 1e-14);
        }
    }

    #[test]
    fn dependent_points_have_no_normal() {
        let p: Vec<Vec<f64>> = vec![
            vec![1.0, 0.0, 0.0],
            vec![2.0, 0.0, 0.0],
            vec![3.0, 0.0, 0.0],
        ];
        let refs: Vec<&[f64]> = p.iter().map(|v| v.as_slice()).collect();
        assert!(hyperplane_normal(&refs, 3, 3.0).is_none());
    }

    #[test]
    fn pivoted_rows_take_groups_in_order_and_skip_dependent_rows() {
        // Rows: e0, 2 e0 (dependent), e1 | 5 e2, e0 + e1 + e2.
        let data = [
            1.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 5.0, 1.0, 1.0, 1.0,
        ];
        let chosen = pivoted_rows(&data, 3, &[0..3, 3..5], 1e-9);
        assert_eq!(chosen, vec![1, 2, 3]);
        // An empty second group changes nothing.
        assert_eq!(pivoted_rows(&data, 3, &[0..2, 2..2], 1e-9), vec![1]);
    }

    #[test]
    fn inverse_of_a_small_matrix() {
        let a = [2.0, 1.0, 0.0, 1.0];
        let inv = inverse(&a, 2).unwrap();
        assert_eq!(inv, vec![0.5, -0.5, 0.0, 1.0]);
        assert!(inverse(&[1.0, 2.0, 2.0, 4.0], 2).is_none());
    }

    #[test]
    fn inverse_matches_the_lu_inverse() {
        let a = [0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0];
        let ours = inverse(&a, 3).unwrap();
        let lu = nalgebra::DMatrix::from_row_slice(3, 3, &a)
            .lu()
            .try_inverse()
            .unwrap();
        for (x, y) in ours.iter().zip(lu.transpose().iter()) {
            assert!((x - y).abs() < 1e-14, "{x} vs {y}");
        }
        assert!(!inverse_into::<0>(
            &mut [1.0, 2.0, 2.0, 4.0],
            &mut [0.0; 4],
            2
        ));
    }

    #[test]
    fn span_split_of_a_plane() {
        let data = [1.0, 0.0, 0.0, 0.0, 2.0, 0.0, 1.0, 1.0, 0.0];
        let s = span_split(&data, 3, 2.0, 1e-10);
        assert_eq!(s.rank, 2);
        assert_eq!(s.complement.len(), 3);
        assert!((s.complement[2].abs() - 1.0).abs() < 1e-12);
    }
}
