//! The nasty-finger metric (paper, 2.4 (5) and section 5): the largest λ with
//! `λ · conv Γ(∂B) ⊆ G`, where G = conv(±bisense ∪ unisense) is the χ_con feasible set and
//! `Γ(∂B)` the wrenches an adversarial frictionless finger can push with anywhere on the
//! body's boundary. G is convex, so the hull of those wrenches is inside λ⁻¹·G exactly when each
//! of them is: λ is the shortest of the rays from the origin along them to G's boundary, one
//! ray-shooting LP each ([`crate::ray`]).

use crate::error::{invalid, Result};
use crate::linalg::rows;
use crate::ray::ray_shoot;

/// `min_γ max{λ : λ·γ ∈ conv(points)}` over the non-zero rows γ of `boundary` (both row-major
/// with `dim` columns), for points whose hull holds the origin; 0 when a line misses the hull
/// or no row is non-zero.
pub fn nasty(points: &[f64], dim: usize, boundary: &[f64]) -> Result<f64> {
    if dim == 0 || !boundary.len().is_multiple_of(dim) {
        return Err(invalid(
            "boundary_wrenches",
            "must have the wrenches' dimension",
        ));
    }
    crate::tol::finite_scale(boundary, dim, "boundary_wrenches")?;
    let mut shortest = f64::INFINITY;
    for gamma in rows(boundary, dim).filter(|g| g.iter().any(|&x| x != 0.0)) {
        crate::interrupt::poll()?;
        match ray_shoot(points, dim, gamma)? {
            Some(hit) => shortest = shortest.min(hit.lambda),
            None => return Ok(0.0),
        }
    }
    if shortest.is_infinite() {
        // Γ(∂B) = {0}: every λ fits, the metric is unbounded (as a zero ray is).
        return Err(invalid(
            "boundary_wrenches",
            "every row is zero: no finger pushes, so every λ fits",
        ));
    }
    Ok(shortest)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cross_polytope_against_its_facets() {
        // G = conv{±e_i}: λ·γ ∈ G exactly when λ |γ|_1 <= 1.
        let d = 3;
        let g = crate::fixtures::cross_polytope(d);
        let boundary = [
            1.0, 1.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, -0.5, 0.25, 0.25,
        ];
        let lambda = nasty(&g, d, &boundary).unwrap();
        assert!((lambda - 1.0 / 3.0).abs() <= 1e-14, "{lambda}");
        assert!(nasty(&g, d, &[0.0; 3]).is_err()); // no finger: unbounded
        let with_zero = [1.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        assert!((nasty(&g, d, &with_zero).unwrap() - 0.5).abs() <= 1e-14);
        assert!(nasty(&g, d, &[1.0, 2.0]).is_err());
    }
}
