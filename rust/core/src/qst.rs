//! Steinitz selection (paper, section 2.7, Theorem 2.2; used by section 3's Q.S.T.): from a
//! set X ⊆ R^d with 0 ∈ int conv X, choose at most 2d points of X keeping 0 interior.
//!
//! Algorithm (two ray shootings, [`crate::ray`]): pick a random unit direction u and shoot
//! from 0 along u and along -u. The far ends `p+ = λ+ u` and `p- = -λ- u` lie on the boundary
//! of conv X; ray shooting returns for each the at most d points (the Wolfe corral of the LP's
//! tight set) whose convex hull holds it with positive weights. For a generic u, the ray meets
//! the relative interior of a facet, so each corral S± is a (d-1)-simplex spanning a supporting
//! hyperplane H± (not through 0, which is interior) with p± in its relative interior.
//!
//! Claim: 0 ∈ int conv(S+ ∪ S-). The map `(s+, s-, t) -> t s+ + (1-t) s-` on
//! relint S+ × relint S- × (0, 1) is a submersion at `(p+, p-, t0)` with `0 = t0 p+ + (1-t0) p-`:
//! its differential spans `T(H+) + T(H-) + span(p+ - p-)`, which is R^d both when H+ and H-
//! are not parallel (`T(H+) + T(H-) = R^d`) and when they are (then `p+ - p-` is transversal to
//! the common tangent space, because 0 lies strictly between the parallel hyperplanes). Its
//! image, inside conv(S+ ∪ S-), is therefore a neighbourhood of 0. □
//!
//! Non-generic directions (the ray through a lower-dimensional face) have probability zero;
//! the result is verified by the exact closure LP ([`crate::closure()`]) and another direction
//! is drawn if it fails. Cost: one closure LP on X and two ray-shooting LPs per attempt, each a
//! fixed-dimension LP over |X| constraints: expected linear time in |X| for fixed d.

use crate::closure::closure;
use crate::error::{invalid, Error, Result};
use crate::linalg::norm;
use crate::lp::SplitMix;
use crate::ray::ray_shoot;
use crate::wrench::WrenchSystem;

/// Directions tried before giving up (each fails only on numerically degenerate input).
const ATTEMPTS: usize = 64;

/// Whether 0 is interior to conv of the listed rows of `points`.
pub(crate) fn interior(points: &[f64], dim: usize, idx: &[usize]) -> Result<bool> {
    let sub: Vec<f64> = idx
        .iter()
        .flat_map(|&i| points[i * dim..(i + 1) * dim].iter().copied())
        .collect();
    Ok(closure(&WrenchSystem::unisense_only(dim, sub)?)?.closed)
}

/// A standard normal deviate (Box–Muller).
pub(crate) fn gaussian(rng: &mut SplitMix) -> f64 {
    let u1 = rng.unit().max(f64::MIN_POSITIVE);
    let u2 = rng.unit();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// `points` (row-major `(n, dim)`) divided by their largest absolute coordinate (every selection
/// here is invariant under positive scaling), after checking that they are finite and that the
/// origin is interior to their hull; errors name `points`.
pub(crate) fn unit_scaled_interior(points: &[f64], dim: usize) -> Result<Vec<f64>> {
    if dim == 0 || !points.len().is_multiple_of(dim) {
        return Err(invalid("points", "must have shape (n, d) with d >= 1"));
    }
    if points.iter().any(|x| !x.is_finite()) {
        return Err(invalid("points", "contains NaN or inf"));
    }
    let scale = points.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let scaled: Vec<f64> = if scale > 0.0 && scale.is_finite() {
        points.iter().map(|x| x / scale).collect()
    } else {
        points.to_vec()
    };
    let all: Vec<usize> = (0..scaled.len() / dim).collect();
    if all.is_empty() || !interior(&scaled, dim, &all)? {
        return Err(invalid(
            "points",
            "the origin is not in the interior of their convex hull",
        ));
    }
    Ok(scaled)
}

/// At most `2 * dim` sorted indices of rows of `points` (row-major `(n, dim)`) whose convex hull
/// has the origin in its interior. Errors name `points` when the origin is not interior to
/// conv(points).
pub fn steinitz(points: &[f64], dim: usize, seed: u64) -> Result<Vec<usize>> {
    steinitz_of_interior(&unit_scaled_interior(points, dim)?, dim, seed)
}

/// [`steinitz`] on points already checked and scaled by [`unit_scaled_interior`].
pub(crate) fn steinitz_of_interior(points: &[f64], dim: usize, seed: u64) -> Result<Vec<usize>> {
    let n = points.len() / dim;
    let all: Vec<usize> = (0..n).collect();
    if n <= 2 * dim {
        return Ok(all);
    }
    let mut rng = SplitMix::new(seed ^ 0x5374_6569_6E69_747A);
    for _ in 0..ATTEMPTS {
        let mut u: Vec<f64> = (0..dim).map(|_| gaussian(&mut rng)).collect();
        let un = norm(&u);
        if un == 0.0 {
            continue;
        }
        u.iter_mut().for_each(|x| *x /= un);
        let minus: Vec<f64> = u.iter().map(|x| -x).collect();
        let (Some(up), Some(down)) = (ray_shoot(points, dim, &u)?, ray_shoot(points, dim, &minus)?)
        else {
            continue;
        };
        let mut idx: Vec<usize> = up.support.iter().chain(&down.support).copied().collect();
        idx.sort_unstable();
        idx.dedup();
        if idx.len() <= 2 * dim && interior(points, dim, &idx)? {
            return Ok(idx);
        }
    }
    Err(Error::Numerical(format!(
        "steinitz: no direction of {ATTEMPTS} gave an interior selection (degenerate input)"
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn random_sets_in_3_and_6_dimensions() {
        let mut rng = SplitMix::new(3);
        for &d in &[3usize, 6] {
            for trial in 0..20 {
                let n = 50 + 30 * trial;
                let pts: Vec<f64> = (0..n * d).map(|_| gaussian(&mut rng) + 0.3).collect();
                let Ok(idx) = steinitz(&pts, d, trial as u64) else {
                    continue; // origin not interior for this draw
                };
                assert!(idx.len() <= 2 * d);
                assert!(interior(&pts, d, &idx).unwrap());
            }
        }
    }

    #[test]
    fn extreme_scales() {
        for s in [1e-200, 1e200] {
            let mut pts = Vec::new();
            for k in 0..4 {
                for sign in [1.0, -1.0] {
                    let mut e = [0.0; 4];
                    e[k] = sign * s;
                    pts.extend(e);
                }
            }
            assert_eq!(steinitz(&pts, 4, 0).unwrap().len(), 8);
        }
    }

    #[test]
    fn origin_outside_is_an_error() {
        let pts = [1.0, 0.0, 2.0, 1.0, 1.0, 2.0];
        assert!(matches!(
            steinitz(&pts, 2, 0),
            Err(Error::InvalidInput { name: "points", .. })
        ));
    }
}
