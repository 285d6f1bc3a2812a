//! Screw theory (paper, Appendix A.2): screws, twists and wrenches, their pitch and magnitude,
//! the virtual coefficient and the reciprocal / repelling / contrary classification, and the
//! Plücker coordinates of a screw's axis.
//!
//! Coordinates follow the paper: a wrench is `(f, τ)` (force, then torque about the origin), a
//! twist is `(ω, v)` (angular velocity, then the velocity of the body point at the origin), and
//! the virtual coefficient of screws `s'`, `s''` is `S'1 S''4 + S'2 S''5 + S'3 S''6 + S'4 S''1 +
//! S'5 S''2 + S'6 S''3`, so that `w ⊙ t = f·v + τ·ω`, the rate of work of `w` on `t`.
//!
//! Planar objects (d = 3) use wrenches `(fx, fy, τz)` and twists `(ωz, vx, vy)`, with
//! `w ⊙ t = fx vx + fy vy + τz ωz`. In any other dimension wrenches and twists share
//! coordinates and the virtual coefficient is the dot product.

use crate::linalg::{dot, norm};

/// How a twist relates to a wrench (or two screws to each other), by the sign of their
/// virtual coefficient.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// `s' ⊙ s'' = 0`: the wrench does no work on the twist.
    Reciprocal,
    /// `s' ⊙ s'' > 0`: positive work; the twist breaks the contact.
    Repelling,
    /// `s' ⊙ s'' < 0`: negative work; the twist is impossible for rigid bodies.
    Contrary,
}

/// The virtual coefficient of two screws in R^6 (paper A.2); symmetric.
pub fn virtual_coefficient(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a[0] * b[3] + a[1] * b[4] + a[2] * b[5] + a[3] * b[0] + a[4] * b[1] + a[5] * b[2]
}

/// Pitch of a screw: `(S1 S4 + S2 S5 + S3 S6) / (S1² + S2² + S3²)`; infinite when the first
/// three coordinates vanish (a pure moment or translation), NaN for the zero screw. Its two
/// halves are each divided by the power of two below their largest coordinate (exactly), so
/// no square overflows or underflows even when they differ by hundreds of orders of magnitude
/// (the pitch of `(1e-100, 0, 0, 1e100, 0, 0)` is 1e200); the ratio of the two powers scales
/// the result back.
pub fn pitch(s: &[f64; 6]) -> f64 {
    let (a, f) = scaled_down(&s[..3]);
    let (b, m) = scaled_down(&s[3..]);
    let lin = dot3(&f, &f);
    if lin == 0.0 {
        return if m == [0.0; 3] {
            f64::NAN
        } else {
            f64::INFINITY
        };
    }
    let ratio = dot3(&f, &m) / lin;
    if ratio == 0.0 {
        0.0
    } else {
        // b / a itself can overflow (2^1993) where the pitch does not: a tiny ratio.
        times_power_of_two(ratio, (b.log2() - a.log2()) as i32)
    }
}

/// `x · 2^k`, in steps of at most 2^±1000 all one way: each step is exact while in range, so
/// the product overflows or underflows only when the result does.
fn times_power_of_two(mut x: f64, mut k: i32) -> f64 {
    while k != 0 && x != 0.0 && x.is_finite() {
        let step = k.clamp(-1000, 1000);
        x *= 2f64.powi(step);
        k -= step;
    }
    x
}

/// `v` (three entries) divided by the power of two at or below its largest entry, exactly,
/// and that power ([`crate::tol::unit_of`]).
fn scaled_down(v: &[f64]) -> (f64, [f64; 3]) {
    let factor = crate::tol::unit_of(v);
    let u = crate::tol::divided_exactly(v, factor);
    (factor, [u[0], u[1], u[2]])
}

fn dot3(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Magnitude of a screw: the norm of its first three coordinates for finite pitch, of the
/// last three for infinite pitch.
pub fn magnitude(s: &[f64; 6]) -> f64 {
    let lin = norm(&s[..3]);
    if lin > 0.0 {
        lin
    } else {
        norm(&s[3..])
    }
}

/// Plücker coordinates `(L, M, N, P, Q, R)` of a screw's axis: `(S1, S2, S3, S4 - p S1,
/// S5 - p S2, S6 - p S3)`, the moment part being `m - (u·m) u` with `u` the unit direction of
/// `(S1, S2, S3)` (so that a pitch beyond the float range, or an overflowing `p S1`, does not
/// lose the axis). For the zero direction (infinite pitch) the axis is the line at infinity
/// `(0, 0, 0, S4, S5, S6)`.
pub fn plucker(s: &[f64; 6]) -> [f64; 6] {
    let (_, f) = scaled_down(&s[..3]);
    let len = dot3(&f, &f).sqrt();
    if len == 0.0 || !len.is_finite() {
        return [0.0, 0.0, 0.0, s[3], s[4], s[5]];
    }
    let u = [f[0] / len, f[1] / len, f[2] / len];
    let m = [s[3], s[4], s[5]];
    let along = dot3(&u, &m);
    [
        s[0],
        s[1],
        s[2],
        m[0] - along * u[0],
        m[1] - along * u[1],
        m[2] - along * u[2],
    ]
}

/// Classifies the virtual coefficient `vc` with an absolute tolerance `tol`.
pub fn classify(vc: f64, tol: f64) -> Relation {
    if vc > tol {
        Relation::Repelling
    } else if vc < -tol {
        Relation::Contrary
    } else {
        Relation::Reciprocal
    }
}

/// The wrench `(n, p × n)` of a unit force along the line through `p` with direction `n`.
pub fn line_wrench(p: &[f64; 3], n: &[f64; 3]) -> [f64; 6] {
    let t = cross(p, n);
    [n[0], n[1], n[2], t[0], t[1], t[2]]
}

/// Cross product in R^3.
pub fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The twist `t` whose virtual coefficient with every wrench `w` of dimension `dim` equals the
/// dot product `w · y`: converts a direction `y` found in wrench coordinates into a twist.
pub fn twist_from_wrench_direction(y: &[f64]) -> Vec<f64> {
    match y.len() {
        6 => vec![y[3], y[4], y[5], y[0], y[1], y[2]],
        3 => vec![y[2], y[0], y[1]],
        _ => y.to_vec(),
    }
}

/// The virtual coefficient `w ⊙ t` of a wrench and a twist of the same dimension (6: spatial,
/// 3: planar, otherwise the dot product).
pub fn wrench_on_twist(w: &[f64], t: &[f64]) -> f64 {
    match w.len() {
        6 => w[0] * t[3] + w[1] * t[4] + w[2] * t[5] + w[3] * t[0] + w[4] * t[1] + w[5] * t[2],
        3 => w[0] * t[1] + w[1] * t[2] + w[2] * t[0],
        _ => dot(w, t),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pure_force_has_zero_pitch() {
        let w = line_wrench(&[1.0, 2.0, 3.0], &[0.0, 0.0, 1.0]);
        assert!(pitch(&w).abs() < 1e-15);
        assert_eq!(magnitude(&w), 1.0);
        let pl = plucker(&w);
        assert_eq!(pl, w);
    }

    #[test]
    fn pure_moment_has_infinite_pitch() {
        let w = [0.0, 0.0, 0.0, 0.0, 0.0, 2.0];
        assert!(pitch(&w).is_infinite());
        assert_eq!(magnitude(&w), 2.0);
    }

    #[test]
    fn force_does_no_work_on_rotation_about_its_line() {
        // A force along z through (1,0,0) and a rotation about the same line.
        let w = line_wrench(&[1.0, 0.0, 0.0], &[0.0, 0.0, 1.0]);
        let v = cross(&[0.0, 0.0, 1.0], &[-1.0, 0.0, 0.0]); // v = ω × (0 - p) at the origin
        let t = [0.0, 0.0, 1.0, v[0], v[1], v[2]];
        assert_eq!(
            classify(wrench_on_twist(&w, &t), 1e-12),
            Relation::Reciprocal
        );
        // Translation along the force repels it.
        let t2 = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        assert_eq!(
            classify(wrench_on_twist(&w, &t2), 1e-12),
            Relation::Repelling
        );
        assert_eq!(virtual_coefficient(&w, &t2), wrench_on_twist(&w, &t2));
    }

    #[test]
    fn twist_conversion_matches_dot_product() {
        for y in [vec![1.0, -2.0, 0.5, 3.0, 0.25, -1.0], vec![0.3, -0.7, 2.0]] {
            let w: Vec<f64> = (0..y.len()).map(|i| (i as f64 * 0.37).sin()).collect();
            let t = twist_from_wrench_direction(&y);
            assert!((wrench_on_twist(&w, &t) - dot(&w, &y)).abs() < 1e-14);
        }
    }
}
