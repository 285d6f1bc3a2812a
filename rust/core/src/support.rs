//! Support functions of feasible wrench sets (DESIGN.md, "The one seam"; paper 2.3).
//!
//! Every feasible wrench set G_χ is a compact convex set known through its support function
//! `h(u) = max_{x in G} u·x` and a point attaining it. The residual radius is
//! `r = min_{|u| = 1} h(u)` when the origin is interior, and `min_{|u|=1} h(u) = -dist(0, G)`
//! when it is not, so one quantity serves both signs.

use crate::linalg::{dot, rows};

/// A compact convex set in R^d given by its support function.
pub trait SupportSet: Sync {
    /// The dimension d.
    fn dim(&self) -> usize;
    /// `h(u)`; writes a point of the set attaining it into `point` (length d).
    fn support(&self, u: &[f64], point: &mut [f64]) -> f64;
    /// The largest norm of a point of the set, or an upper bound of it: the scale of tolerances.
    fn scale(&self) -> f64;
    /// The support value alone; implementations may skip building the point.
    fn support_value(&self, u: &[f64]) -> f64 {
        let mut p = vec![0.0; self.dim()];
        self.support(u, &mut p)
    }
    /// How many distinct support points the set has at most, when it is a hull of that many
    /// given points (an expansion that inserts more is re-inserting one).
    fn support_points(&self) -> Option<usize> {
        None
    }
}

/// conv(points): the feasible set of χ_con when the points are `±bisense ∪ unisense`.
pub struct PointHull<'a> {
    pub points: &'a [f64],
    pub dim: usize,
    scale: f64,
}

impl<'a> PointHull<'a> {
    pub fn new(points: &'a [f64], dim: usize) -> Self {
        Self::with_scale(points, dim, crate::tol::scale(points, dim))
    }
    /// With the scale known: the largest norm of the points, as [`crate::tol::scale`] has it
    /// (a wrench system's [`crate::WrenchSystem::scale`] for its hull points).
    pub fn with_scale(points: &'a [f64], dim: usize, scale: f64) -> Self {
        Self { points, dim, scale }
    }
    /// Index of a point attaining `h(u)`.
    pub fn argmax(&self, u: &[f64]) -> (usize, f64) {
        // Wrench spaces are 6- or 3-dimensional: a fixed-length inner loop is unrolled.
        match self.dim {
            6 => argmax_rows::<6>(self.points, u),
            3 => argmax_rows::<3>(self.points, u),
            _ => argmax_by(rows(self.points, self.dim), |p| dot(p, u)),
        }
    }
}

/// The first row of largest value (the values summed in the order of [`dot`]).
fn argmax_rows<const D: usize>(points: &[f64], u: &[f64]) -> (usize, f64) {
    let Ok(u) = <&[f64; D]>::try_from(u) else {
        return argmax_by(rows(points, D), |p| dot(p, u));
    };
    argmax_by(points.chunks_exact(D), |p| crate::linalg::dot_fixed(p, u))
}

fn argmax_by<'p>(
    rows: impl Iterator<Item = &'p [f64]>,
    value: impl Fn(&[f64]) -> f64,
) -> (usize, f64) {
    let mut best = (0, f64::NEG_INFINITY);
    for (i, p) in rows.enumerate() {
        let v = value(p);
        if v > best.1 {
            best = (i, v);
        }
    }
    best
}

/// The hull of no points is taken as `{0}`, as the zonotope of no generators is: a grasp
/// without wrenches applies the zero wrench alone (and a shifted empty hull is a point, not
/// an empty set the expansion could not query).
impl SupportSet for PointHull<'_> {
    fn dim(&self) -> usize {
        self.dim
    }
    fn support(&self, u: &[f64], point: &mut [f64]) -> f64 {
        if self.points.is_empty() {
            point.fill(0.0);
            return 0.0;
        }
        let (i, v) = self.argmax(u);
        point.copy_from_slice(&self.points[i * self.dim..(i + 1) * self.dim]);
        v
    }
    fn scale(&self) -> f64 {
        self.scale
    }
    fn support_value(&self, u: &[f64]) -> f64 {
        match self.points.is_empty() {
            true => 0.0,
            false => self.argmax(u).1,
        }
    }
    fn support_points(&self) -> Option<usize> {
        Some((self.points.len() / self.dim.max(1)).max(1))
    }
}

/// The zonotope of χ_max: `Σ_unisense [0, w_i] + Σ_bisense [-b_j, b_j]`, with
/// `h(u) = Σ max(0, u·w_i) + Σ |u·b_j|`.
pub struct Zonotope<'a> {
    pub unisense: &'a [f64],
    pub bisense: &'a [f64],
    pub dim: usize,
    scale: f64,
}

impl<'a> Zonotope<'a> {
    pub fn new(unisense: &'a [f64], bisense: &'a [f64], dim: usize) -> Self {
        let sum = |data: &[f64]| -> f64 { rows(data, dim).map(crate::linalg::norm).sum() };
        Self {
            unisense,
            bisense,
            dim,
            scale: sum(unisense) + sum(bisense),
        }
    }
}

impl SupportSet for Zonotope<'_> {
    fn dim(&self) -> usize {
        self.dim
    }
    fn support(&self, u: &[f64], point: &mut [f64]) -> f64 {
        point.iter_mut().for_each(|x| *x = 0.0);
        let mut h = 0.0;
        for w in rows(self.unisense, self.dim) {
            let v = dot(w, u);
            if v > 0.0 {
                h += v;
                point.iter_mut().zip(w).for_each(|(p, x)| *p += x);
            }
        }
        for b in rows(self.bisense, self.dim) {
            let v = dot(b, u);
            let s = if v >= 0.0 { 1.0 } else { -1.0 };
            h += v.abs();
            point.iter_mut().zip(b).for_each(|(p, x)| *p += s * x);
        }
        h
    }
    fn scale(&self) -> f64 {
        self.scale
    }
    fn support_value(&self, u: &[f64]) -> f64 {
        let uni: f64 = rows(self.unisense, self.dim)
            .map(|w| dot(w, u).max(0.0))
            .sum();
        let bi: f64 = rows(self.bisense, self.dim).map(|b| dot(b, u).abs()).sum();
        uni + bi
    }
}

/// A set seen within a subspace: the orthogonal projection of G onto the span of orthonormal
/// `basis` rows, in the coordinates of that basis. Its support along `v` is G's along the
/// lifted direction `Σ v_k b_k`, so its residual radius is the least support of G over the
/// subspace's unit vectors: G's own when every orbit of a symmetry of G crosses the subspace
/// (the axisymmetric exact cones of [`crate::metrics::exact_cone_quality`]).
pub struct Subspace<'a> {
    set: &'a dyn SupportSet,
    basis: Vec<f64>,
}

impl<'a> Subspace<'a> {
    /// `basis`: row-major orthonormal rows of `set`'s dimension.
    pub fn new(set: &'a dyn SupportSet, basis: Vec<f64>) -> Self {
        debug_assert!(basis.len().is_multiple_of(set.dim()));
        Subspace { set, basis }
    }

    /// The direction of G's space that `v`, in the subspace's coordinates, stands for.
    pub fn lift(&self, v: &[f64]) -> Vec<f64> {
        let mut u = vec![0.0; self.set.dim()];
        lift_into(&self.basis, v, &mut u);
        u
    }
}

/// `Σ v_k b_k` over the rows `b_k` of `basis` (each as long as `out`), into `out`.
pub fn lift_into(basis: &[f64], v: &[f64], out: &mut [f64]) {
    out.iter_mut().for_each(|x| *x = 0.0);
    for (b, x) in rows(basis, out.len()).zip(v) {
        out.iter_mut().zip(b).for_each(|(ui, bi)| *ui += x * bi);
    }
}

impl SupportSet for Subspace<'_> {
    fn dim(&self) -> usize {
        self.basis.len() / self.set.dim()
    }
    fn support(&self, v: &[f64], point: &mut [f64]) -> f64 {
        let mut p = vec![0.0; self.set.dim()];
        let h = self.set.support(&self.lift(v), &mut p);
        for (x, b) in point.iter_mut().zip(rows(&self.basis, self.set.dim())) {
            *x = dot(b, &p);
        }
        h
    }
    fn scale(&self) -> f64 {
        self.set.scale()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A subspace's support is the set's along the lifted direction, its point the projection
    /// of the set's: the square's hull seen along the diagonal line and in a rotated plane.
    #[test]
    fn a_subspace_sees_the_projection() {
        let square = [1.0, 1.0, -1.0, 1.0, -1.0, -1.0, 1.0, -1.0];
        let hull = PointHull::new(&square, 2);
        let r = std::f64::consts::FRAC_1_SQRT_2;
        let diagonal = Subspace::new(&hull, vec![r, r]);
        assert_eq!(diagonal.dim(), 1);
        let mut p = [0.0];
        assert!((diagonal.support(&[1.0], &mut p) - 2.0 * r).abs() < 1e-15);
        assert!((p[0] - 2.0 * r).abs() < 1e-15);
        assert!((diagonal.support(&[-1.0], &mut p) - 2.0 * r).abs() < 1e-15);
        let rotated = Subspace::new(&hull, vec![r, r, -r, r]);
        let mut q = [0.0; 2];
        let h = rotated.support(&[0.6, 0.8], &mut q);
        let u = rotated.lift(&[0.6, 0.8]);
        assert!((h - hull.support_value(&u)).abs() < 1e-15);
        assert!((q[0] * 0.6 + q[1] * 0.8 - h).abs() < 1e-15);
        assert_eq!(rotated.scale(), hull.scale());
    }
}
