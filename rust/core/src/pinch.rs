//! Pinches: exact cones of contacts on one line with their normals along it, the parallel-jaw
//! grasp of soft fingers ([`CoulombCones::axial_symmetry`]). The rotations about the line map
//! the feasible wrench set G to itself, so its weakest directions come in circles, which a
//! polytope cannot close in on: the expansion in R⁶ stopped at ~1e-4 after ~1 s. The residual
//! radius is measured instead in a hyperplane that every orbit crosses, where the circles
//! become points (each run takes about a millisecond). The metric is the paper's χ_con (2.3)
//! on exact cones; the paper names soft fingers (section 4) but no symmetry of a grasp.
//!
//! About a line through the torque origin the rotations `R_θ` turn forces and torques alike,
//! an orthogonal map, so `r` is the residual radius of G's projection onto the hyperplane.
//! About a line through `b` (in the arms' units) G is `T·G₀`, G₀ the same contacts with
//! torques about `b` (symmetric about the parallel line through the origin) and `T` the shear
//! `(f, τ) ↦ (f, τ + b × f)`. Then `h_G(u) = h_{G₀}(Tᵀu)`, so with `v = Tᵀu`,
//! `r = min_v h_{G₀}(v) / |M v|`, `M = T⁻ᵀ: (v_f, v_τ) ↦ (v_f + b × v_τ, v_τ)`. Both `h_{G₀}`
//! and the orbit's widest `N(v) = max_θ |M R_θ v|` are constant on the orbits, so the minimum
//! over the hyperplane of `h_{G₀}(v) / N(v)` is r: the largest multiple of the convex body
//! whose support function is N ([`OrbitNorm`], a norm) inside G₀'s projection, which the
//! expansion ranks facets by ([`BallNorm::Orbit`]).
//!
//! In an ellipsoid `A·B` (paper 2.4 (3); with a projector A the force or torque section) the
//! same holds with `N(v) = max_θ |A M R_θ v|`: the rotations carry the ball's turns, not the
//! ball, into G's. It serves flat ellipsoids, whose turns about a line the R⁶ expansion meets
//! as circles again; an invertible one's ratio varies along the orbits, and R⁶ closes in on
//! its minima.

use crate::error::Result;
use crate::expand::{self, BallNorm, ExpandOptions, Expansion};
use crate::linalg::dot;
use crate::screw::cross;
use crate::support::{lift_into, Subspace, SupportSet};
use crate::support_sets::{CoulombCones, Pinch};

/// The residual radius of a pinch's exact cones measured in a hyperplane every orbit crosses,
/// in the Euclidean ball or an ellipsoid (`opts.ball`), and how far the bracket's lower end was
/// lowered for the contacts' deviation from exact symmetry ([`Pinch::deviation`], δ): by 2δ in
/// the Euclidean ball; in an ellipsoid by `2δ/ρ` of it, ρ the Euclidean radius (below). The
/// direction is G's. `None` when the contacts are not a pinch, the ball is another norm's, no
/// hyperplane closes the bracket (in an ellipsoid: the first, within 64 queries), or when,
/// about a line off the torque origin or in an ellipsoid, the grasp is open: the slice's
/// distances are then not G's.
///
/// Each orbit crosses `(u_f + c·u_τ)·e2 = 0` (e2 ⊥ the axis); an orbit lies wholly in it when
/// `u_f + c·u_τ` is along the axis, so no two values of c fail that way (an orbit in two is
/// one point: no circle). A few more are tried because the cap's flat faces can stop a run on
/// rounding.
///
/// The ellipsoid's allowance: S, the exactly symmetric contacts' set, has `|h_G − h_S| <= δ` on
/// unit vectors and G holds `ρ·B`, so `h_S >= (1 − δ/ρ)·h_G` and `h_G >= (1 − δ/ρ_S)·h_S` with
/// `ρ_S >= ρ − δ`: the slice of G bounds S's radius, which is exact, and S's bounds G's, by the
/// factor `(1 − δ/ρ)(1 − δ/(ρ − δ)) = 1 − 2δ/ρ` in all. Multiplicative, so that it holds for a
/// flat A (a section) too, where no additive one does.
pub fn expansion(cones: &CoulombCones, opts: &ExpandOptions) -> Result<Option<(Expansion, f64)>> {
    let shape = match opts.ball {
        BallNorm::Euclidean => None,
        BallNorm::Shape(a) if a.len() == 36 => Some(a),
        _ => return Ok(None),
    };
    let Some(pinch) = cones.axial_symmetry() else {
        return Ok(None);
    };
    let centred = pinch.shift != [0.0; 3];
    // The slice's ratio is G's only along a widest orbit point, which the ball's own symmetry
    // makes every point of an orbit only for the Euclidean ball about the origin.
    let orbital = centred || shape.is_some();
    let recentred;
    let symmetric = if centred {
        recentred = cones.recentred(pinch.shift);
        &recentred
    } else {
        cones
    };
    let budget = match shape {
        Some(_) => opts.max_iterations.min(SECTION_BUDGET),
        None => opts.max_iterations,
    };
    let closed_in = |e: &Expansion| e.exact || e.upper - e.lower <= opts.tolerance * e.upper.abs();
    for c in [0.0, std::f64::consts::FRAC_1_SQRT_2, -0.37, 1.9, -2.6, 0.13] {
        let basis = hyperplane(pinch.axis, c);
        let slice = Subspace::new(symmetric, basis.clone());
        let orbit = OrbitNorm::new(&pinch, basis);
        let orbit = match shape {
            Some(a) => orbit.in_shape(a),
            None => orbit,
        };
        let ball = match orbital {
            true => BallNorm::Orbit(&orbit),
            false => BallNorm::Euclidean,
        };
        let slice_opts = ExpandOptions {
            ball,
            max_iterations: budget,
            ..*opts
        };
        let mut e = expand::residual_radius(&slice, &slice_opts)?;
        if shape.is_some() && !closed_in(&e) {
            return Ok(None);
        }
        if orbital && !e.closed() && !e.undecided() {
            return Ok(None);
        }
        if closed_in(&e) {
            let lifted = slice.lift(&e.direction);
            if orbital {
                // The ratio is G's support only for exactly symmetric contacts: the value is
                // the ratio along the direction it stands for, within the deviation of it.
                let (_, u) = orbit.widest(&lifted);
                e.upper = opts.ball.ratio(cones.support_value(&u), &u);
                if !e.upper.is_finite() {
                    return Ok(None);
                }
                e.signed = e.upper;
                e.direction = u.to_vec();
            } else {
                e.direction = lifted;
            }
            let allowance = match shape {
                None => 2.0 * pinch.deviation,
                Some(_) if pinch.deviation == 0.0 => 0.0,
                Some(_) => {
                    let euclidean = ExpandOptions {
                        ball: BallNorm::Euclidean,
                        ..*opts
                    };
                    let rho = expansion(cones, &euclidean)?.map_or(0.0, |(r, _)| r.lower);
                    if rho <= 2.0 * pinch.deviation {
                        return Ok(None);
                    }
                    e.lower.max(0.0) * (2.0 * pinch.deviation / rho)
                }
            };
            e.lower = (e.lower - allowance).min(e.upper);
            return Ok(Some((e, allowance)));
        }
    }
    Ok(None)
}

/// The support queries a pinch's slice may take in an ellipsoid, in one hyperplane (the others
/// serve rounding stops on the cap in the Euclidean ball). Its runs close in 15–30; in a torque
/// section about half the box's parallel-jaw pairs took ~2000 queries (~1 s) to stop at 1e-5:
/// there the ratio is nearly flat across the normals' force part (the section's ball ignores
/// it), a valley of near-minima that the slice does not remove, and R⁶ measures them.
const SECTION_BUDGET: usize = 64;

/// Orthonormal rows of R⁶ spanning the hyperplane `(u_f + c·u_τ)·e2 = 0`.
fn hyperplane(axis: [f64; 3], c: f64) -> Vec<f64> {
    let complement = crate::linalg::complement_of_unit(&axis);
    let e1 = [complement[0], complement[1], complement[2]];
    let e2 = [complement[3], complement[4], complement[5]];
    let l = (1.0 + c * c).sqrt();
    let lifted = |f: [f64; 3], t: [f64; 3]| [f[0], f[1], f[2], t[0], t[1], t[2]];
    let z = [0.0; 3];
    [
        lifted(e1, z),
        lifted(axis, z),
        lifted(z, e1),
        lifted(z, axis),
        lifted(e2.map(|x| -c * x / l), e2.map(|x| x / l)),
    ]
    .concat()
}

/// `N(v) = max_θ |M R_θ v|` of the module docs, on the coordinates of a hyperplane of R⁶: the
/// support function of the body whose largest multiple inside the symmetric contacts'
/// projection is the pinch's residual radius. Through the torque origin (`shift` zero) it is
/// `|v|`. In an ellipsoid `A·B` (paper 2.4 (3), a force or torque section when A is a
/// projector) it is `max_θ |A M R_θ v|`: `r·A·B ⊆ G` holds exactly when every turn of
/// `r·T⁻¹A·B` lies in G₀, the body of this support.
#[derive(Debug, Clone, PartialEq)]
pub struct OrbitNorm {
    /// The hyperplane's orthonormal rows.
    basis: Vec<f64>,
    axis: [f64; 3],
    shift: [f64; 3],
    /// The ellipsoid's symmetric `(6, 6)` A, row-major; `None` for the Euclidean ball.
    shape: Option<[f64; 36]>,
}

impl OrbitNorm {
    pub fn new(pinch: &Pinch, basis: Vec<f64>) -> Self {
        OrbitNorm {
            basis,
            axis: pinch.axis,
            shift: pinch.shift,
            shape: None,
        }
    }

    /// The same in the ellipsoid `A·B` (`a`: a symmetric `(6, 6)` matrix, row-major).
    pub fn in_shape(self, a: &[f64]) -> Self {
        OrbitNorm {
            shape: a.try_into().ok(),
            ..self
        }
    }

    /// `N` of `v` in the hyperplane's coordinates: on the expansion's hot path (every facet's
    /// key), so the widest point itself is not formed.
    pub fn support(&self, v: &[f64]) -> f64 {
        let mut lifted = [0.0; 6];
        lift_into(&self.basis, v, &mut lifted);
        self.widest_turn(&lifted).0
    }

    /// `N(v)` for v of R⁶ (the symmetric contacts' space), and the unit direction of G's
    /// space it stands for, `M R_θ v / |M R_θ v|` at the widest θ (`/ N(v)` in the Euclidean
    /// ball).
    pub fn widest(&self, v: &[f64]) -> (f64, [f64; 6]) {
        let (n, [cos, sin]) = self.widest_turn(v);
        let turn = |y: [f64; 3]| {
            let (along, across, turned) = self.split(y);
            std::array::from_fn::<f64, 3, _>(|i| along[i] + cos * across[i] + sin * turned[i])
        };
        let torque = turn([v[3], v[4], v[5]]);
        let force = self.sheared(turn([v[0], v[1], v[2]]), torque);
        let u = [
            force[0], force[1], force[2], torque[0], torque[1], torque[2],
        ];
        let length = match self.shape {
            None => n,
            Some(_) => crate::linalg::norm(&u),
        };
        (
            n,
            if length > 0.0 {
                u.map(|x| x / length)
            } else {
                u
            },
        )
    }

    /// `N(v)` and the `(cos θ, sin θ)` of the widest θ. `R_θ y = y_along + cos θ y_across +
    /// sin θ (axis × y_across)`, so the force part of `M R_θ v` is `x0 + cos θ x1 + sin θ x2`;
    /// the torque part keeps the length of `v_τ`.
    fn widest_turn(&self, v: &[f64]) -> (f64, [f64; 2]) {
        let (f_along, f_across, f_turned) = self.split([v[0], v[1], v[2]]);
        let (t_along, t_across, t_turned) = self.split([v[3], v[4], v[5]]);
        let x0 = self.sheared(f_along, t_along);
        let x1 = self.sheared(f_across, t_across);
        let x2 = self.sheared(f_turned, t_turned);
        if let Some(a) = &self.shape {
            // `A M R_θ v = y0 + cos θ y1 + sin θ y2`, torques turning too.
            let image = |f: [f64; 3], t: [f64; 3]| -> [f64; 6] {
                let x = [f[0], f[1], f[2], t[0], t[1], t[2]];
                std::array::from_fn(|i| dot(&a[6 * i..6 * i + 6], &x))
            };
            let (y0, y1, y2) = (image(x0, t_along), image(x1, t_across), image(x2, t_turned));
            let turn = circle_argmax(
                [dot(&y1, &y1), dot(&y1, &y2), dot(&y2, &y2)],
                [dot(&y0, &y1), dot(&y0, &y2)],
            );
            let y: [f64; 6] = std::array::from_fn(|i| y0[i] + turn[0] * y1[i] + turn[1] * y2[i]);
            return (dot(&y, &y).sqrt(), turn);
        }
        let turn = circle_argmax(
            [dot(&x1, &x1), dot(&x1, &x2), dot(&x2, &x2)],
            [dot(&x0, &x1), dot(&x0, &x2)],
        );
        let force: [f64; 3] = std::array::from_fn(|i| x0[i] + turn[0] * x1[i] + turn[1] * x2[i]);
        let torque = &v[3..6];
        ((dot(&force, &force) + dot(torque, torque)).sqrt(), turn)
    }

    /// `y`'s part along the axis, its part across, and that part turned a right angle.
    fn split(&self, y: [f64; 3]) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let a = self.axis;
        let along = dot(&y, &a);
        let across: [f64; 3] = std::array::from_fn(|i| y[i] - along * a[i]);
        (a.map(|x| along * x), across, cross(&a, &across))
    }

    /// The force part of `M (f, t)`: `f + shift × t`.
    fn sheared(&self, f: [f64; 3], t: [f64; 3]) -> [f64; 3] {
        let bt = cross(&self.shift, &t);
        std::array::from_fn(|i| f[i] + bt[i])
    }
}

/// The unit `x` maximising `xᵀHx + 2g·x`, `H = [[h11, h12], [h12, h22]]` given as
/// `[h11, h12, h22]`: on H's eigenbasis (λ1 >= λ2), `x_i = g_i / (t + λ1 − λ_i)` with the
/// `t >= 0` that makes x unit (the trust-region boundary's secular equation, one root in
/// `[max(|g1|, |g2| − δ), |g|]`), found by Newton on `1/|x(t)| − 1`, which is concave and
/// increasing, from the left, so the steps never overshoot. When `g1 = 0` and `|g2| <= δ`
/// (`δ = λ1 − λ2`) the root is `t = 0` and x takes the rest of its length along the first
/// eigenvector.
fn circle_argmax(h: [f64; 3], g: [f64; 2]) -> [f64; 2] {
    let [h11, h12, h22] = h;
    let half = 0.5 * (h11 - h22);
    let delta = 2.0 * half.hypot(h12);
    let angle = 0.5 * h12.atan2(half);
    let e1 = [angle.cos(), angle.sin()];
    let e2 = [-e1[1], e1[0]];
    let (g1, g2) = (e1[0] * g[0] + e1[1] * g[1], e2[0] * g[0] + e2[1] * g[1]);
    let length = g1.hypot(g2);
    if !(length > 0.0 && length.is_finite()) {
        return e1;
    }
    let start = g1.abs().max(g2.abs() - delta);
    let (x1, x2) = if start <= 0.0 {
        let x2 = g2 / delta;
        ((1.0 - x2 * x2).max(0.0).sqrt(), x2)
    } else {
        let mut t = start;
        for _ in 0..100 {
            let (p1, p2) = (g1 / t, g2 / (t + delta));
            let phi = p1 * p1 + p2 * p2;
            let slope = -2.0 * (p1 * p1 / t + p2 * p2 / (t + delta));
            // The Newton step −ψ/ψ' of ψ = φ^(-1/2) − 1, ψ' = −φ^(-3/2) φ' / 2.
            let step = (1.0 - phi.powf(-0.5)) / (-0.5 * phi.powf(-1.5) * slope);
            let next = (t + step).min(length);
            // Rounding has stopped the climb (or made a NaN of it).
            if next.partial_cmp(&t) != Some(std::cmp::Ordering::Greater) {
                break;
            }
            t = next;
        }
        let (x1, x2) = (g1 / t, g2 / (t + delta));
        let l = x1.hypot(x2);
        (x1 / l, x2 / l)
    };
    [x1 * e1[0] + x2 * e2[0], x1 * e1[1] + x2 * e2[1]]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pinches along lines that miss the torque origin, against the expansion in R⁶ alone (its
    /// own bracket, which the circles keep wide): the slice's is inside it and closed, and its
    /// direction is G's weakest, whose support is the value.
    #[test]
    fn a_pinch_off_the_torque_origin_is_exact() {
        use crate::metrics::exact_cone_quality;
        use crate::support::SupportSet;
        use crate::support_sets::ConeSlice;
        let mut uniform = crate::fixtures::uniform_stream(0x9E37_79B9_7F4A_7C15u64);
        let mut wide = 0;
        for case in 0..6 {
            let axis = {
                let a = [uniform(), uniform(), uniform()];
                let l = dot(&a, &a).sqrt();
                a.map(|x| x / l)
            };
            let side = {
                let s = cross(&axis, &[uniform(), uniform(), uniform()]);
                let l = dot(&s, &s).sqrt();
                s.map(|x| x / l)
            };
            let spots: &[f64] = if case % 2 == 0 {
                &[0.9, -0.4]
            } else {
                &[0.7, -0.6, 0.2]
            };
            let (mut points, mut normals) = (Vec::new(), Vec::new());
            for &t in spots {
                points.extend((0..3).map(|i| t * axis[i] + 0.6 * side[i]));
                normals.extend(axis.map(|x| -t.signum() * x));
            }
            let slice = if case < 3 {
                ConeSlice::Disc
            } else {
                ConeSlice::Cap
            };
            let center = [0.1 * uniform(), 0.1 * uniform(), 0.1 * uniform()];
            let cones = CoulombCones::new(&points, &normals, 3, 0.6, &center, 1.3, slice)
                .and_then(|c| c.with_torsion(0.3))
                .unwrap();
            let pinch = cones.axial_symmetry().expect("a pinch");
            assert!(
                dot(&pinch.shift, &pinch.shift) > 0.1 && pinch.deviation < 1e-13,
                "{pinch:?}"
            );
            let (q, short) = exact_cone_quality(&cones, 1e-9, None, BallNorm::Euclidean).unwrap();
            let (lo, hi) = q.bounds;
            let scale = cones.scale();
            assert!(q.closed && !short && hi - lo <= 1e-9 * scale, "{q:?}");
            assert!((cones.support_value(&q.direction) - hi).abs() <= 1e-12 * scale);
            let opts = ExpandOptions {
                tolerance: 1e-5,
                ..ExpandOptions::default()
            };
            let full = expand::residual_radius(&cones, &opts).unwrap();
            let slack = 1e-10 * scale;
            assert!(
                full.lower - slack <= lo && hi <= full.upper + slack,
                "{case}: {full:?} {q:?}"
            );
            // Where the weakest direction is the axis's own (fixed by the rotations), R⁶ is
            // exact too; elsewhere the circles keep its bracket open.
            wide += usize::from(full.upper - full.lower > 100.0 * (hi - lo));
        }
        assert!(wide >= 2, "{wide}");
    }

    /// The maximiser on the circle against a fine sweep of θ, on random quadratics and on the
    /// hard case (g along the second eigenvector, short of the eigenvalue gap).
    #[test]
    fn the_circle_argmax_beats_every_sampled_angle() {
        let mut uniform = crate::fixtures::uniform_stream(0x2545_F491_4F6C_DD1Du64);
        let value = |h: [f64; 3], g: [f64; 2], x: [f64; 2]| {
            h[0] * x[0] * x[0]
                + 2.0 * h[1] * x[0] * x[1]
                + h[2] * x[1] * x[1]
                + 2.0 * (g[0] * x[0] + g[1] * x[1])
        };
        let mut cases: Vec<([f64; 3], [f64; 2])> = (0..300)
            .map(|k| {
                let (p, q) = ([uniform(), uniform()], [uniform(), uniform()]);
                let scale = 10f64.powi(k % 7 - 3);
                // H = ppᵀ + qqᵀ: positive semi-definite, like the Gram matrix it stands for.
                let h = [
                    p[0] * p[0] + q[0] * q[0],
                    p[0] * p[1] + q[0] * q[1],
                    p[1] * p[1] + q[1] * q[1],
                ];
                (h, [scale * uniform(), scale * uniform()])
            })
            .collect();
        cases.push(([2.0, 0.0, 1.0], [0.0, 0.3])); // hard case: the root is t = 0
        cases.push(([1.0, 0.0, 1.0], [0.0, 0.0])); // nothing to choose
        cases.push(([1.0, 0.0, 1.0], [1e-300, 0.0]));
        for (h, g) in cases {
            let x = circle_argmax(h, g);
            assert!((x[0].hypot(x[1]) - 1.0).abs() < 1e-14, "{h:?} {g:?} {x:?}");
            let best = value(h, g, x);
            let size = h[0].abs() + h[1].abs() + h[2].abs() + g[0].abs() + g[1].abs();
            for k in 0..20_000 {
                let a = std::f64::consts::TAU * k as f64 / 20_000.0;
                let sampled = value(h, g, [a.cos(), a.sin()]);
                assert!(
                    sampled <= best + 1e-13 * size,
                    "{h:?} {g:?}: {sampled} > {best}"
                );
            }
        }
    }

    /// `N(v)` against the norms of `M R_θ v` over a fine sweep of θ, and its direction's: a
    /// unit vector of that length's orbit point, through the origin `|v|`. In an ellipsoid
    /// (a random one, and the force and torque projectors) the norms of `A M R_θ v`.
    #[test]
    fn the_orbit_norm_is_the_widest_point_of_the_orbit() {
        let mut uniform = crate::fixtures::uniform_stream(0x5851_F42D_4C95_7F2Du64);
        let m: Vec<f64> = (0..36).map(|_| uniform()).collect();
        let random: Vec<f64> = (0..36)
            .map(|k| {
                (0..6)
                    .map(|j| m[6 * (k / 6) + j] * m[6 * (k % 6) + j])
                    .sum::<f64>()
            })
            .collect();
        let projector = |block: usize| -> Vec<f64> {
            (0..36)
                .map(|k| f64::from(u8::from(k / 6 == k % 6 && k / 18 == block)))
                .collect()
        };
        let shapes = [None, Some(random), Some(projector(0)), Some(projector(1))];
        let axis = {
            let a = [0.3, -0.5, 0.8];
            let l = dot(&a, &a).sqrt();
            a.map(|x| x / l)
        };
        let basis = hyperplane(axis, 0.7);
        for shift in [[0.0; 3], [0.4, 0.1, -0.0875], [2.0, 1.0, -0.5625]] {
            let pinch = Pinch {
                axis,
                shift,
                deviation: 0.0,
            };
            for shape in &shapes {
                let orbit = OrbitNorm::new(&pinch, basis.clone());
                let orbit = match shape {
                    Some(a) => orbit.in_shape(a),
                    None => orbit,
                };
                let measured = |m: &[f64]| -> f64 {
                    match shape {
                        Some(a) => {
                            let am: Vec<f64> =
                                (0..6).map(|i| dot(&a[6 * i..6 * i + 6], m)).collect();
                            dot(&am, &am).sqrt()
                        }
                        None => dot(m, m).sqrt(),
                    }
                };
                for v in [
                    [1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                    [0.2, -0.7, 0.1, 0.5, 0.3, -0.2],
                    [0.0, 0.0, 0.0, 0.3, -0.1, 0.9],
                    axis.map(|x| x * 0.5)
                        .into_iter()
                        .chain([0.1, 0.2, 0.3])
                        .collect::<Vec<_>>()[..]
                        .try_into()
                        .unwrap(),
                ] {
                    let (n, u) = orbit.widest(&v);
                    assert!((dot(&u, &u) - 1.0).abs() < 1e-14);
                    let mut widest: f64 = 0.0;
                    let mut lengths = (f64::INFINITY, 0.0_f64);
                    for k in 0..20_000 {
                        let a = std::f64::consts::TAU * k as f64 / 20_000.0;
                        let (c, s) = (a.cos(), a.sin());
                        let turn = |y: [f64; 3]| {
                            let along = dot(&y, &axis);
                            let across: [f64; 3] = std::array::from_fn(|i| y[i] - along * axis[i]);
                            let turned = cross(&axis, &across);
                            std::array::from_fn::<f64, 3, _>(|i| {
                                along * axis[i] + c * across[i] + s * turned[i]
                            })
                        };
                        let (f, t) = (turn([v[0], v[1], v[2]]), turn([v[3], v[4], v[5]]));
                        let bt = cross(&shift, &t);
                        let m: Vec<f64> = (0..3).map(|i| f[i] + bt[i]).chain(t).collect();
                        widest = widest.max(measured(&m));
                        let length = dot(&m, &m).sqrt();
                        lengths = (lengths.0.min(length), lengths.1.max(length));
                    }
                    // The sweep's step of 3e-4 rad misses the top by up to ~1e-7 of it.
                    assert!(
                        n >= widest * (1.0 - 1e-15) && n <= widest * (1.0 + 1e-7),
                        "{n} {widest}"
                    );
                    if shift == [0.0; 3] && shape.is_none() {
                        assert!((n - dot(&v, &v).sqrt()).abs() < 1e-15);
                    }
                    // The direction is an orbit point's, at unit length: `n / |A u|` is the length
                    // of `M R_θ v` at some θ.
                    if n > 1e-12 {
                        let length = n / measured(&u);
                        assert!(
                            length >= lengths.0 * (1.0 - 1e-9)
                                && length <= lengths.1 * (1.0 + 1e-9),
                            "{length} {lengths:?}"
                        );
                    }
                }
                // On the hyperplane's coordinates, the lifted vector's.
                let v = [0.3, -0.2, 0.5, 0.1, 0.7];
                let mut lifted = [0.0; 6];
                lift_into(&basis, &v, &mut lifted);
                assert_eq!(orbit.support(&v), orbit.widest(&lifted).0);
            }
        }
    }
}
