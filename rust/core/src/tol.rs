//! Numerical tolerances, in one place (DESIGN.md, "Numerics").
//!
//! Every tolerance is relative: it is multiplied by the scale of the input, the largest
//! Euclidean norm of a wrench (or point), before it is compared with a distance or offset.

use crate::error::{invalid, Result};

/// Relative tolerance for "this point lies on that hyperplane" and "on the same side".
pub const SIDE: f64 = 1e-10;

/// [`SIDE`] for the expansion of a strictly convex set (χ_2), whose support points are in
/// general position, so the bracket can close to the requested 1e-9.
pub const SMOOTH_SIDE: f64 = 1e-13;

/// [`SIDE`] for the expansion of χ_max and χ_hyb, and their radius tolerance. Their sets' scale
/// sums the wrenches' (or groups') norms, so it is up to n times the input's; a tenth of
/// [`SIDE`] keeps the tolerance nearer the input's scale (DESIGN.md, "Numerics"), while the
/// flatness of the expansion's facets (1e-3 of it, floored at 1e-14 of the points' size, the
/// rounding of a plane) stays a thousand times below it. At [`SIDE`], 1000 Gaussian wrenches of
/// norm about 4 had a tolerance of 2.4e-7: a slab that thin counted as flat, with radius 0.
pub const SUMMED_SIDE: f64 = 1e-11;

/// The width, relative to the scale, within which a smooth set's bracket counts as closed
/// whatever its relative width: its expansion ends within one to a few [`SMOOTH_SIDE`] (a
/// final facet, or an insertion that rounding defeats), so a radius below ~1e-4 of the scale
/// is bracketed to this absolute width rather than to its relative tolerance.
pub const SMOOTH_FLOOR: f64 = 1e-12;

/// Relative tolerance on singular values when deciding the rank of a set of vectors.
pub const RANK: f64 = 1e-10;

/// Relative tolerance below which a residual radius counts as zero (origin on the boundary).
pub const RADIUS: f64 = 1e-10;

/// Relative width of the band around the boundary of closure (`|signed|` and the lower bound
/// below it) in which [`crate::quality`] takes its `closed` verdict from [`crate::closure()`].
/// There the expansion's [`RADIUS`] and the closure test's certificates can disagree (by a few
/// RADIUS on sets thinner than 1e-8 of their size, whose radius is that ill-conditioned);
/// outside it they agree by construction. So `quality(...).closed == closure(...).closed`.
pub const CLOSURE_BAND: f64 = 1e-8;

/// Relative tolerance of the minimum-norm-point (Wolfe/GJK) iteration.
pub const DISTANCE: f64 = 1e-12;

/// Relative feasibility tolerance of the fixed-dimension LP.
pub const LP: f64 = 1e-11;

/// The scale of a set of row vectors: their largest Euclidean norm (0 for an empty set).
///
/// The squares of entries beyond about 1e±154 overflow or underflow: such sets are measured
/// after dividing by their largest entry (the result is then rounded twice, not once).
pub fn scale(rows: &[f64], dim: usize) -> f64 {
    if dim == 0 {
        return 0.0;
    }
    // The root of the largest square: the same number as the largest root (the square root is
    // correctly rounded and monotone), with one root instead of one a row.
    let largest_square = |unit: f64| {
        rows.chunks_exact(dim)
            .map(|r| r.iter().map(|x| (x / unit) * (x / unit)).sum::<f64>())
            .fold(0.0, f64::max)
    };
    let square = largest_square(1.0);
    if square.is_finite() && square >= 1e-290 {
        return square.sqrt();
    }
    let largest = rows.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
    if largest == 0.0 || !largest.is_finite() {
        return largest;
    }
    largest_square(largest).sqrt() * largest
}

/// [`scale`], or an error naming `name` when the largest norm exceeds the largest float
/// (about 1.8e308; finite entries, a norm that is not): every measure of such a set would
/// overflow.
pub fn finite_scale(rows: &[f64], dim: usize, name: &'static str) -> Result<f64> {
    let s = scale(rows, dim);
    if s.is_finite() {
        return Ok(s);
    }
    let largest = rows.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    Err(invalid(
        name,
        format!("a row's norm overflows (entries up to {largest:.3e}): divide the rows by a common factor"),
    ))
}

/// The power of two at or below a positive finite `x`: a factor that scales without rounding.
pub fn power_of_two_below(x: f64) -> f64 {
    let bits = x.to_bits();
    if bits >> 52 == 0 {
        // Subnormal: the highest bit of the significand.
        f64::from_bits(1 << (63 - bits.leading_zeros()))
    } else {
        f64::from_bits(bits & 0xfff0_0000_0000_0000)
    }
}

/// The power of two at or below the largest magnitude in `v` (1 when that is 0 or not finite):
/// the factor that brings `v` to unit scale exactly ([`divided_exactly`]).
pub fn unit_of(v: &[f64]) -> f64 {
    let largest = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if largest > 0.0 && largest.is_finite() {
        power_of_two_below(largest)
    } else {
        1.0
    }
}

/// `v / factor` for a power of two `factor`, without rounding: a product by the inverse, or
/// quotients where the inverse overflows (a subnormal factor).
pub fn divided_exactly(v: &[f64], factor: f64) -> Vec<f64> {
    let inverse = 1.0 / factor;
    if inverse.is_finite() {
        v.iter().map(|x| x * inverse).collect()
    } else {
        v.iter().map(|x| x / factor).collect()
    }
}

/// Whether every entry is finite. It reads them all, without an early exit, so that the test
/// vectorises: every scored grasp's wrenches pass it, and a NaN is the rare case.
pub fn all_finite(xs: &[f64]) -> bool {
    xs.iter().fold(true, |ok, x| ok & x.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The largest norm at any magnitude: the squares of 1e±200 overflow and underflow.
    #[test]
    fn scale_at_extreme_magnitudes() {
        let rows = [3.0, 4.0, 0.0, 1.0, 1.0, 1.0];
        assert_eq!(scale(&rows, 3), 5.0);
        for s in [1e-310, 1e-200, 1e-100, 1e100, 1e200, 1e300] {
            let big: Vec<f64> = rows.iter().map(|x| x * s).collect();
            let r = scale(&big, 3) / s;
            assert!((r - 5.0).abs() <= 1e-12 * 5.0, "{s}: {r}");
        }
        assert_eq!(scale(&[0.0; 6], 3), 0.0);
        assert_eq!(scale(&[], 3), 0.0);
    }

    /// The Euclidean norm is measured at any magnitude, NaN stays NaN, and a norm beyond the
    /// largest float is an error of the named argument.
    #[test]
    fn norms_at_extreme_magnitudes() {
        use crate::linalg::norm;
        for s in [5e-324, 1e-310, 1e-200, 1e-160, 1e160, 1e200, 1e300] {
            let v = [3.0 * s, 4.0 * s];
            assert!(
                (norm(&v) / s - 5.0).abs() <= 1e-12 * 5.0 || s < 1e-300,
                "{s}"
            );
            assert!(norm(&v) > 0.0 && norm(&v).is_finite());
        }
        assert!(norm(&[f64::NAN, 1.0]).is_nan());
        assert_eq!(norm(&[0.0, 0.0]), 0.0);
        let huge = [1.7e308, 1.7e308];
        assert_eq!(norm(&huge), f64::INFINITY);
        assert!(matches!(
            finite_scale(&huge, 2, "points"),
            Err(crate::Error::InvalidInput { name: "points", .. })
        ));
        assert_eq!(finite_scale(&[1e308, 0.0], 2, "points").unwrap(), 1e308);
    }

    #[test]
    fn powers_of_two_below() {
        for x in [1.0, 1.5, 3.0, 1e-300, 1e300, 5e-324, 3e-310, f64::MAX] {
            let p = power_of_two_below(x);
            assert!(p <= x && x < 2.0 * p, "{x}: {p}");
            let bits = p.to_bits();
            let significand = bits & ((1 << 52) - 1);
            let power = if bits >> 52 == 0 {
                significand.count_ones() == 1
            } else {
                significand == 0
            };
            assert!(power, "{x}: {p} is not a power of two");
        }
    }
}
