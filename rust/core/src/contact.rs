//! Contact models (paper, section 2): the wrench system a finger contact generates.
//!
//! * frictionless point contact: one unisense wrench `(n, p × n)`;
//! * Coulomb point contact: the friction cone of half-angle `atan(mu)` about the inward normal,
//!   linearised by `edges` unit edge forces on the cone surface, one unisense wrench each
//!   (planar objects: the cone's two edges);
//! * soft finger: Coulomb friction plus torsional friction about the normal, `|τ_n| <= torsion ·
//!   f_n`, linearised as the `2 · edges` unisense wrenches `(f_j, p × f_j ± torsion cos(atan mu) n)`
//!   — each edge force carries the torsional moment its normal component allows, so torsion never
//!   appears without a normal force (3-D only).
//!
//! Torques are taken about `center` and divided by `torque_scale` (paper 2.6: the choice of
//! torque origin and of the force/torque scale changes the metric, so both are explicit).

use crate::error::{invalid, non_negative, Result};
use crate::linalg::norm;
use crate::screw::cross;
use crate::wrench::WrenchSystem;

/// A contact model with its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactModel {
    Frictionless,
    Friction { mu: f64, edges: usize },
    Soft { mu: f64, edges: usize, torsion: f64 },
}

/// The most wrenches one call builds (2.4 GB of 6-D wrenches): more edges than that are a
/// mistake, and their allocation would abort the process instead of failing.
pub const MAX_WRENCHES: usize = 50_000_000;

impl ContactModel {
    /// Wrenches per contact: 1 frictionless, `edges` (planar: 2) with friction, `2 · edges`
    /// soft (saturating: the caller compares it with [`MAX_WRENCHES`]).
    fn wrenches_per_contact(&self, planar: bool) -> usize {
        match *self {
            ContactModel::Frictionless => 1,
            ContactModel::Friction { .. } if planar => 2,
            ContactModel::Friction { edges, .. } => edges,
            ContactModel::Soft { edges, .. } => edges.saturating_mul(2),
        }
    }

    fn validate(&self, planar: bool) -> Result<()> {
        match *self {
            ContactModel::Frictionless => Ok(()),
            ContactModel::Friction { mu, edges } | ContactModel::Soft { mu, edges, .. } => {
                non_negative("mu", mu)?;
                if !planar && edges < 3 {
                    return Err(invalid("edges", format!("must be at least 3, got {edges}")));
                }
                if let ContactModel::Soft { torsion, .. } = *self {
                    if planar {
                        return Err(invalid(
                            "model",
                            "'soft' (torsion about the normal) needs 3-D contacts",
                        ));
                    }
                    non_negative("torsion", torsion)?;
                }
                Ok(())
            }
        }
    }
}

/// The wrench system of `m` contacts and the contact index of each wrench (grip-matrix order).
#[derive(Debug, Clone)]
pub struct ContactWrenches {
    pub system: WrenchSystem,
    pub contact: Vec<usize>,
}

/// Checks the arrays shared by every contact model: `(m, s)` points and normals (s = 2 or 3,
/// m >= 1), a torque origin of length s, a positive torque scale, all finite, no zero normal.
/// Returns the unit normals, row-major (normals of any magnitude, subnormal ones too:
/// [`crate::linalg::unit_vector`]).
pub fn validate_contacts(
    points: &[f64],
    normals: &[f64],
    space_dim: usize,
    center: &[f64],
    torque_scale: f64,
) -> Result<Vec<f64>> {
    if space_dim != 2 && space_dim != 3 {
        return Err(invalid("points", "must have 2 or 3 columns"));
    }
    if points.is_empty() || !points.len().is_multiple_of(space_dim) || points.len() != normals.len()
    {
        return Err(invalid(
            "normals",
            "must have the same non-empty shape as points",
        ));
    }
    if center.len() != space_dim {
        return Err(invalid("center", format!("must have length {space_dim}")));
    }
    if !torque_scale.is_finite() || torque_scale <= 0.0 {
        return Err(invalid("torque_scale", "must be finite and > 0"));
    }
    if points
        .iter()
        .chain(normals)
        .chain(center)
        .any(|x| !x.is_finite())
    {
        return Err(invalid(
            "points",
            "points, normals and center must be finite",
        ));
    }
    let mut units = Vec::with_capacity(normals.len());
    for (i, n) in normals.chunks_exact(space_dim).enumerate() {
        let Some(unit) = crate::linalg::unit_vector(n) else {
            return Err(invalid("normals", format!("normal {i} is zero")));
        };
        units.extend(unit);
    }
    Ok(units)
}

/// Wrenches of contacts at `points` with inward `normals` (row-major `(m, s)`, `s` = 2 or 3).
/// Normals are normalised; a zero normal is an error. `center` has length `s`.
pub fn contact_wrenches(
    points: &[f64],
    normals: &[f64],
    space_dim: usize,
    model: ContactModel,
    center: &[f64],
    torque_scale: f64,
) -> Result<ContactWrenches> {
    let units = validate_contacts(points, normals, space_dim, center, torque_scale)?;
    let planar = space_dim == 2;
    model.validate(planar)?;
    let m = points.len() / space_dim;
    let total = m.saturating_mul(model.wrenches_per_contact(planar));
    if total > MAX_WRENCHES {
        return Err(invalid(
            "edges",
            format!("{m} contacts would make {total} wrenches, above the limit of {MAX_WRENCHES}"),
        ));
    }
    let mut unisense = Vec::new();
    let mut contact = Vec::new();
    for i in 0..m {
        let p = &points[i * space_dim..(i + 1) * space_dim];
        let unit = &units[i * space_dim..(i + 1) * space_dim];
        let r: Vec<f64> = p.iter().zip(center).map(|(a, c)| a - c).collect();
        let before = unisense.len();
        if planar {
            planar_contact(&r, unit, model, torque_scale, &mut unisense);
        } else {
            spatial_contact(&r, unit, model, torque_scale, &mut unisense);
        }
        let d = if planar { 3 } else { 6 };
        contact.extend(std::iter::repeat_n(i, (unisense.len() - before) / d));
    }
    let dim = if planar { 3 } else { 6 };
    Ok(ContactWrenches {
        system: WrenchSystem::unisense_only(dim, unisense).map_err(|e| match e {
            // The points, normals and centre are finite: a wrench that is not (or too large
            // to measure) is a torque that overflowed.
            crate::Error::InvalidInput {
                name: "unisense", ..
            } => invalid(
                "torque_scale",
                "the torques (point - center) x force / torque_scale overflow the float range: \
                 a point is too far from the center for this torque_scale",
            ),
            e => e,
        })?,
        contact,
    })
}

fn planar_wrench(r: &[f64], f: [f64; 2], scale: f64) -> [f64; 3] {
    [f[0], f[1], (r[0] * f[1] - r[1] * f[0]) / scale]
}

fn planar_contact(r: &[f64], n: &[f64], model: ContactModel, scale: f64, out: &mut Vec<f64>) {
    match model {
        ContactModel::Frictionless => out.extend(planar_wrench(r, [n[0], n[1]], scale)),
        ContactModel::Friction { mu, .. } | ContactModel::Soft { mu, .. } => {
            let theta = mu.atan();
            let (s, c) = theta.sin_cos();
            for sign in [1.0, -1.0] {
                // Rotate the normal by ±θ.
                let f = [c * n[0] - sign * s * n[1], sign * s * n[0] + c * n[1]];
                out.extend(planar_wrench(r, f, scale));
            }
        }
    }
}

/// An orthonormal tangent pair of the unit normal `n`.
fn tangents(n: &[f64; 3]) -> ([f64; 3], [f64; 3]) {
    let axis = if n[0].abs() <= n[1].abs() && n[0].abs() <= n[2].abs() {
        [1.0, 0.0, 0.0]
    } else if n[1].abs() <= n[2].abs() {
        [0.0, 1.0, 0.0]
    } else {
        [0.0, 0.0, 1.0]
    };
    let t1 = cross(n, &axis);
    let l = norm(&t1);
    let t1 = [t1[0] / l, t1[1] / l, t1[2] / l];
    let t2 = cross(n, &t1);
    (t1, t2)
}

fn spatial_contact(r: &[f64], n: &[f64], model: ContactModel, scale: f64, out: &mut Vec<f64>) {
    let r = [r[0], r[1], r[2]];
    let n = [n[0], n[1], n[2]];
    let push = |f: [f64; 3], extra: [f64; 3], out: &mut Vec<f64>| {
        let t = cross(&r, &f);
        out.extend([
            f[0],
            f[1],
            f[2],
            (t[0] + extra[0]) / scale,
            (t[1] + extra[1]) / scale,
            (t[2] + extra[2]) / scale,
        ]);
    };
    let (mu, edges, torsion) = match model {
        ContactModel::Frictionless => {
            push(n, [0.0; 3], out);
            return;
        }
        ContactModel::Friction { mu, edges } => (mu, edges, None),
        ContactModel::Soft { mu, edges, torsion } => (mu, edges, Some(torsion)),
    };
    let (s, c) = mu.atan().sin_cos();
    let (t1, t2) = tangents(&n);
    for j in 0..edges {
        let phi = 2.0 * std::f64::consts::PI * j as f64 / edges as f64;
        let (sp, cp) = phi.sin_cos();
        let f = [
            c * n[0] + s * (cp * t1[0] + sp * t2[0]),
            c * n[1] + s * (cp * t1[1] + sp * t2[1]),
            c * n[2] + s * (cp * t1[2] + sp * t2[2]),
        ];
        match torsion {
            None => push(f, [0.0; 3], out),
            Some(g) => {
                let m = g * c;
                push(f, [m * n[0], m * n[1], m * n[2]], out);
                push(f, [-m * n[0], -m * n[1], -m * n[2]], out);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;
    use crate::linalg::dot;

    #[test]
    fn cone_edges_make_angle_atan_mu() {
        let cw = contact_wrenches(
            &[0.0, 0.0, 1.0],
            &[0.0, 0.0, -2.0],
            3,
            ContactModel::Friction { mu: 0.5, edges: 8 },
            &[0.0; 3],
            1.0,
        )
        .unwrap();
        assert_eq!(cw.system.n_unisense(), 8);
        assert_eq!(cw.contact, vec![0; 8]);
        for w in cw.system.unisense().chunks(6) {
            let f = &w[..3];
            assert!((norm(f) - 1.0).abs() < 1e-14);
            let cos = dot(f, &[0.0, 0.0, -1.0]);
            assert!((cos - (0.5f64).atan().cos()).abs() < 1e-14);
            // torque = p x f with p = (0,0,1)
            assert!((w[3] - (-f[1])).abs() < 1e-14 && (w[4] - f[0]).abs() < 1e-14);
        }
    }

    #[test]
    fn zero_normal_is_rejected() {
        let e = contact_wrenches(
            &[0.0, 0.0, 1.0],
            &[0.0, 0.0, 0.0],
            3,
            ContactModel::Frictionless,
            &[0.0; 3],
            1.0,
        )
        .unwrap_err();
        assert!(e.to_string().starts_with("normals"));
    }

    #[test]
    fn more_wrenches_than_the_limit_are_an_error_not_an_abort() {
        let (p, n) = (
            [1.0, 0.0, 0.0, -1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0, 1.0, 0.0, 0.0],
        );
        for model in [
            ContactModel::Friction {
                mu: 0.5,
                edges: MAX_WRENCHES / 2 + 1,
            },
            ContactModel::Soft {
                mu: 0.5,
                edges: usize::MAX,
                torsion: 0.1,
            },
        ] {
            let e = contact_wrenches(&p, &n, 3, model, &[0.0; 3], 1.0).unwrap_err();
            assert!(
                matches!(e, Error::InvalidInput { name: "edges", .. }),
                "{e}"
            );
        }
    }

    #[test]
    fn planar_friction_has_two_edges() {
        let cw = contact_wrenches(
            &[1.0, 0.0],
            &[-1.0, 0.0],
            2,
            ContactModel::Friction { mu: 1.0, edges: 8 },
            &[0.0; 2],
            1.0,
        )
        .unwrap();
        assert_eq!(cw.system.dim(), 3);
        assert_eq!(cw.system.n_unisense(), 2);
    }
}
