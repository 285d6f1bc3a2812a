//! Numerical tolerances, in one place (DESIGN.md, "Numerics").
//!
//! Every tolerance is relative: it is multiplied by the scale of the input, the largest
//! Euclidean norm of a wrench (or point), before it is compared with a distance or offset.

/// Relative tolerance for "this point lies on that hyperplane" and "on the same side".
pub const SIDE: f64 = 1e-10;

/// [`SIDE`] for the expansion of a strictly convex set (χ_2), whose support points are in
/// general position, so the bracket can close to the requested 1e-9.
pub const SMOOTH_SIDE: f64 = 1e-13;

/// Relative tolerance on singular values when deciding the rank of a set of vectors.
pub const RANK: f64 = 1e-10;

/// Relative tolerance below which a residual radius counts as zero (origin on the boundary).
pub const RADIUS: f64 = 1e-10;

/// Relative tolerance of the minimum-norm-point (Wolfe/GJK) iteration.
pub const DISTANCE: f64 = 1e-12;

/// Relative feasibility tolerance of the fixed-dimension LP.
pub const LP: f64 = 1e-11;

/// The scale of a set of row vectors: their largest Euclidean norm (0 for an empty set).
pub fn scale(rows: &[f64], dim: usize) -> f64 {
    if dim == 0 {
        return 0.0;
    }
    // The root of the largest square: the same number as the largest root (the square root is
    // correctly rounded and monotone), with one root instead of one a row.
    rows.chunks_exact(dim)
        .map(|r| r.iter().map(|x| x * x).sum::<f64>())
        .fold(0.0, f64::max)
        .sqrt()
}

/// Whether every entry is finite. It reads them all, without an early exit, so that the test
/// vectorises: every scored grasp's wrenches pass it, and a NaN is the rare case.
pub fn all_finite(xs: &[f64]) -> bool {
    xs.iter().fold(true, |ok, x| ok & x.is_finite())
}
