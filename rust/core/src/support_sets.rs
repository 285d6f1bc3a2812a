//! Feasible wrench sets beyond the hull and the zonotope of [`crate::support`] (paper 2.3–2.4),
//! each given by its support function for the expansion engine [`crate::expand`].
//!
//! * [`Hybrid`] — χ_hyb of 2.3: `Σ_{i in P_j} |f_i| <= 1` for each group P_j, so
//!   G = ⊕_j conv({0} ∪ {±b_i : i in P'_j} ∪ {w_i : i in P''_j}) and
//!   `h(u) = Σ_j max(0, max_{P''_j} u·w_i, max_{P'_j} |u·b_i|)`. With one group per contact it is
//!   the per-finger L∞ metric. (The paper's formula omits the origin from each hull; the constraint
//!   it states, which allows f = 0, includes it, and so do we.)
//! * [`Smooth2`] — χ_2 of 2.4 (1): unisense `f_i >= 0` and `Σ f_i² <= 1`, so
//!   `h(u) = ‖((u·w_i)_+ over unisense, u·b_j over bisense)‖_2`.
//! * [`CoulombCones`] — Coulomb friction cones without linearisation: the χ_con feasible set of
//!   unit contact forces, `conv ∪_k {(f, (p_k − c) × f / s) : f in F_k}` over the contacts k, with a
//!   closed-form support per contact (see [`ConeSlice`]). Soft fingers
//!   ([`CoulombCones::with_torsion`]) add a torsional moment `τ n_k / s` about each normal with
//!   `|τ| <= γ f·n_k`: since `f·n_k >= 0` on the cone, the best moment adds `γ |u_τ·n_k| / s` times
//!   `f·n_k` to the objective, so the support is the Coulomb one at `a + (γ |u_τ·n_k| / s) n_k`.

use crate::error::{invalid, non_negative, Result};
use crate::linalg::{dot, norm, rows};
use crate::screw::cross;
use crate::support::SupportSet;
use crate::wrench::WrenchSystem;

/// One group of χ_hyb: its unisense and bisense wrenches, row-major.
#[derive(Debug, Clone, PartialEq)]
struct Group {
    unisense: Vec<f64>,
    bisense: Vec<f64>,
}

/// χ_hyb: the Minkowski sum of per-group hulls (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Hybrid {
    dim: usize,
    groups: Vec<Group>,
    scale: f64,
}

impl Hybrid {
    /// Groups the wrenches of `ws` by `groups[i]`, the group of wrench i in grip-matrix order
    /// (bisense first), e.g. `ContactWrenches::contact`.
    pub fn from_system(ws: &WrenchSystem, groups: &[usize]) -> Result<Self> {
        if groups.len() != ws.len() {
            return Err(invalid(
                "groups",
                format!(
                    "needs one group per wrench ({}), got {}",
                    ws.len(),
                    groups.len()
                ),
            ));
        }
        let k = ws.n_bisense();
        Self::new(
            ws.unisense(),
            &groups[k..],
            ws.bisense(),
            &groups[..k],
            ws.dim(),
        )
    }

    /// Unisense rows with their groups and bisense rows with theirs.
    pub fn new(
        unisense: &[f64],
        unisense_groups: &[usize],
        bisense: &[f64],
        bisense_groups: &[usize],
        dim: usize,
    ) -> Result<Self> {
        if dim == 0 || !unisense.len().is_multiple_of(dim) || !bisense.len().is_multiple_of(dim) {
            return Err(invalid("unisense", "rows must have the wrench dimension"));
        }
        if unisense.len() / dim != unisense_groups.len()
            || bisense.len() / dim != bisense_groups.len()
        {
            return Err(invalid("groups", "needs one group per wrench"));
        }
        if unisense.iter().chain(bisense).any(|x| !x.is_finite()) {
            return Err(invalid("unisense", "contains NaN or inf"));
        }
        // Labels may be any integers (contact ids): number them densely, in increasing order.
        let mut labels: Vec<usize> = unisense_groups
            .iter()
            .chain(bisense_groups)
            .copied()
            .collect();
        labels.sort_unstable();
        labels.dedup();
        let slot = |g: usize| labels.binary_search(&g).unwrap_or(0);
        let mut groups = vec![
            Group {
                unisense: Vec::new(),
                bisense: Vec::new(),
            };
            labels.len()
        ];
        for (w, &g) in rows(unisense, dim).zip(unisense_groups) {
            groups[slot(g)].unisense.extend_from_slice(w);
        }
        for (b, &g) in rows(bisense, dim).zip(bisense_groups) {
            groups[slot(g)].bisense.extend_from_slice(b);
        }
        groups.retain(|g| !(g.unisense.is_empty() && g.bisense.is_empty()));
        let scale = groups
            .iter()
            .map(|g| crate::tol::scale(&g.unisense, dim).max(crate::tol::scale(&g.bisense, dim)))
            .sum();
        Ok(Self { dim, groups, scale })
    }

    /// Number of non-empty groups l: `G_hyb ⊆ l · conv({0} ∪ G_con)`, so `r_hyb <= l · r_con`.
    pub fn n_groups(&self) -> usize {
        self.groups.len()
    }

    /// The per-group hulls whose Minkowski sum this is, for measuring a small radius again.
    pub fn summands(&self) -> crate::refine::Summands {
        let groups = self.groups.iter();
        crate::refine::Summands::new(self.dim, groups.map(|g| (&g.unisense[..], &g.bisense[..])))
    }
}

impl SupportSet for Hybrid {
    fn dim(&self) -> usize {
        self.dim
    }
    fn support(&self, u: &[f64], point: &mut [f64]) -> f64 {
        point.iter_mut().for_each(|x| *x = 0.0);
        let d = self.dim;
        let mut h = 0.0;
        for g in &self.groups {
            let mut best = (0.0, None, 1.0);
            for w in rows(&g.unisense, d) {
                let v = dot(w, u);
                if v > best.0 {
                    best = (v, Some(w), 1.0);
                }
            }
            for b in rows(&g.bisense, d) {
                let v = dot(b, u);
                if v.abs() > best.0 {
                    best = (v.abs(), Some(b), v.signum());
                }
            }
            h += best.0;
            if let (_, Some(w), s) = best {
                point.iter_mut().zip(w).for_each(|(p, x)| *p += s * x);
            }
        }
        h
    }
    fn scale(&self) -> f64 {
        self.scale
    }
}

/// χ_2: unisense forces non-negative, the force vector in the unit Euclidean ball (2.4 (1)).
#[derive(Debug, Clone, PartialEq)]
pub struct Smooth2<'a> {
    pub unisense: &'a [f64],
    pub bisense: &'a [f64],
    pub dim: usize,
    scale: f64,
}

impl<'a> Smooth2<'a> {
    pub fn new(unisense: &'a [f64], bisense: &'a [f64], dim: usize) -> Self {
        // |W f| <= ‖W‖_F |f|: the Frobenius norm bounds every point.
        let frob = unisense
            .iter()
            .chain(bisense)
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        Self {
            unisense,
            bisense,
            dim,
            scale: frob,
        }
    }
    pub fn from_system(ws: &'a WrenchSystem) -> Self {
        Self::new(ws.unisense(), ws.bisense(), ws.dim())
    }
}

impl SupportSet for Smooth2<'_> {
    fn dim(&self) -> usize {
        self.dim
    }
    /// `max_{f in S} (Wᵀu)·f` over `S = {f : f_uni >= 0, |f| <= 1}` is `|a|` for `a` the
    /// projection of `Wᵀu` onto the cone (positive parts of the unisense entries), attained at
    /// `f = a / |a|`.
    fn support(&self, u: &[f64], point: &mut [f64]) -> f64 {
        let d = self.dim;
        point.iter_mut().for_each(|x| *x = 0.0);
        let mut h2 = 0.0;
        for w in rows(self.unisense, d) {
            let v = dot(w, u).max(0.0);
            h2 += v * v;
            point.iter_mut().zip(w).for_each(|(p, x)| *p += v * x);
        }
        for b in rows(self.bisense, d) {
            let v = dot(b, u);
            h2 += v * v;
            point.iter_mut().zip(b).for_each(|(p, x)| *p += v * x);
        }
        let h = h2.sqrt();
        if h > 0.0 {
            point.iter_mut().for_each(|x| *x /= h);
        }
        h
    }
    fn scale(&self) -> f64 {
        self.scale
    }
}

/// Which contact forces of a Coulomb cone `{f : angle(f, n) <= atan(mu)}` are feasible.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConeSlice {
    /// The cone's disc at height cos θ bounded by its unit-length surface forces: the limit of
    /// the edge linearisation of [`crate::contact`] as the number of edges grows, so
    /// `r_edges <= r_disc`. Support `cos θ a_n + sin θ |a_t|`.
    Disc,
    /// Every force of the cone of magnitude at most 1 (the χ_con constraint `Σ |f_k| <= 1` on
    /// force magnitudes), the zero force included. Support `|a|` when `a` is inside the cone,
    /// else the disc's, but at least 0.
    Cap,
}

/// How every contact of a grasp is modelled by [`CoulombCones`]: friction, soft fingers'
/// torsion (0 for point contacts), the torque origin and scale, and which forces.
#[derive(Debug, Clone, PartialEq)]
pub struct ConeModel {
    pub mu: f64,
    pub torsion: f64,
    pub center: Vec<f64>,
    pub torque_scale: f64,
    pub slice: ConeSlice,
}

impl ConeModel {
    /// The exact cones of contacts `points` with inward `normals` (row-major `(m, s)`).
    pub fn cones(&self, points: &[f64], normals: &[f64], space_dim: usize) -> Result<CoulombCones> {
        let (mu, center, scale) = (self.mu, &self.center, self.torque_scale);
        CoulombCones::new(points, normals, space_dim, mu, center, scale, self.slice)?
            .with_torsion(self.torsion)
    }
}

/// The largest wrench norm [`CoulombCones`] measures: its engine squares wrench entries.
const MAX_SCALE: f64 = 1e150;

/// A pinch of [`CoulombCones::axial_symmetry`]: contacts on (or within `deviation` of) the line
/// `{shift + t·axis}` of arm space, their normals along `axis`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pinch {
    /// The line's unit direction (the first contact's normal).
    pub axis: [f64; 3],
    /// The line's point nearest the torque origin, in the arms' units (`(p − c) / s`); zero
    /// when the line passes through the origin.
    pub shift: [f64; 3],
    /// A bound on `|h_G(u) − h_S(u)|` over unit u, S the exactly symmetric contacts' set.
    pub deviation: f64,
}

/// Exact Coulomb friction cones at contacts `points` with inward `normals` (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct CoulombCones {
    /// `(p_k − c) / s` per contact, row-major (length = space dimension).
    arms: Vec<f64>,
    /// Unit inward normals, row-major.
    normals: Vec<f64>,
    space_dim: usize,
    cos: f64,
    sin: f64,
    mu: f64,
    pub slice: ConeSlice,
    /// Soft fingers' torsional friction γ divided by the torque scale (0: point contacts).
    torsion: f64,
    torque_scale: f64,
    scale: f64,
}

impl CoulombCones {
    /// Contacts `points`/`normals` (row-major `(m, s)`, s = 2 or 3), friction `mu`, torques
    /// about `center` divided by `torque_scale`. Wrenches have d = 3 (planar) or 6.
    pub fn new(
        points: &[f64],
        normals: &[f64],
        space_dim: usize,
        mu: f64,
        center: &[f64],
        torque_scale: f64,
        slice: ConeSlice,
    ) -> Result<Self> {
        let units =
            crate::contact::validate_contacts(points, normals, space_dim, center, torque_scale)?;
        non_negative("mu", mu)?;
        let mut arms = Vec::with_capacity(points.len());
        let mut scale = 0.0f64;
        for p in rows(points, space_dim) {
            let arm: Vec<f64> = p
                .iter()
                .zip(center)
                .map(|(a, c)| (a - c) / torque_scale)
                .collect();
            scale = scale.max((1.0 + dot(&arm, &arm)).sqrt());
            arms.extend(arm);
        }
        if scale > MAX_SCALE {
            let reach = rows(&arms, space_dim).map(norm).fold(0.0, f64::max);
            return Err(invalid(
                "points",
                format!(
                    "torque arms |p - center| / torque_scale reach {reach:.1e}, above \
                     {MAX_SCALE:.0e} (the engine squares wrench entries): pass a larger \
                     torque_scale"
                ),
            ));
        }
        let theta = mu.atan();
        Ok(Self {
            arms,
            normals: units,
            space_dim,
            cos: theta.cos(),
            sin: theta.sin(),
            mu,
            slice,
            torsion: 0.0,
            torque_scale,
            scale,
        })
    }

    /// The same contacts with every torque multiplied by `factor` (a power of two, so exactly:
    /// the torque scale divided by it).
    pub fn with_torques_scaled(&self, factor: f64) -> Self {
        let arms: Vec<f64> = self.arms.iter().map(|a| a * factor).collect();
        let reach = rows(&arms, self.space_dim)
            .map(|arm| (1.0 + dot(arm, arm)).sqrt())
            .fold(0.0, f64::max);
        let torsion = self.torsion * factor;
        Self {
            arms,
            torsion,
            torque_scale: self.torque_scale / factor,
            scale: reach + torsion,
            ..self.clone()
        }
    }

    /// How large the cones' torques are against their forces (at most 1): the longest arm
    /// plus the torsion.
    pub fn torque_reach(&self) -> f64 {
        rows(&self.arms, self.space_dim)
            .map(norm)
            .fold(0.0, f64::max)
            + self.torsion
    }

    /// Soft fingers: each contact also resists torsion about its normal up to `torsion` times
    /// its normal force (the soft model of [`crate::contact`], there linearised), in the same
    /// units as the contact points (divided by the torque scale like every torque). 3-D only.
    pub fn with_torsion(mut self, torsion: f64) -> Result<Self> {
        non_negative("torsion", torsion)?;
        if torsion > 0.0 && self.space_dim != 3 {
            return Err(invalid(
                "torsion",
                "soft fingers (torsion about the normal) need 3-D contacts",
            ));
        }
        self.torsion = torsion / self.torque_scale;
        // |(f, arm × f + τ n)| <= sqrt(1 + |arm|²) + γ for a unit force.
        self.scale += self.torsion;
        if self.scale > MAX_SCALE {
            return Err(invalid(
                "torsion",
                format!(
                    "torsion / torque_scale = {:.1e} is above {MAX_SCALE:.0e} (the engine \
                     squares wrench entries): pass a larger torque_scale",
                    self.torsion
                ),
            ));
        }
        Ok(self)
    }

    pub fn n_contacts(&self) -> usize {
        self.arms.len() / self.space_dim
    }

    /// The line of a pinch: when every contact lies on one line with its normal along it, every
    /// rotation about that line maps the contacts' wrenches to themselves. About a line through
    /// the torque origin the rotation turns forces and torques alike, an orthogonal map of
    /// wrench space; about a line through `shift` (in the arms' units) it is that rotation
    /// conjugated by the shear that moves the torque origin there ([`crate::pinch`]). Also how
    /// far the contacts are from exactly so, as a bound on how much any support value can
    /// differ from the exactly symmetric contacts': a normal `t` off the axis (its sine) moves
    /// a unit force, its torque and its torsional moment by at most `2t·(1 + |arm| + γ)`, an
    /// arm `o` off the line its torque by `o`, each arm measured from `shift`, and the shear
    /// multiplies what moves by at most `1 + |shift|`. The line through the torque origin is
    /// preferred to the parallel line through the arms' mean unless that one's bound is the
    /// smaller, by more than 1e-12 of the scale. `None` for planar contacts, or when the bound
    /// is above 1e-6 of the scale.
    pub fn axial_symmetry(&self) -> Option<Pinch> {
        if self.space_dim != 3 {
            return None;
        }
        let as3 = |x: &[f64]| [x[0], x[1], x[2]];
        let axis = as3(self.normal(0));
        let deviation = |shift: [f64; 3]| {
            let spread = (0..self.n_contacts())
                .map(|k| {
                    let arm = as3(&self.arms[3 * k..3 * k + 3]);
                    let arm = std::array::from_fn::<f64, 3, _>(|i| arm[i] - shift[i]);
                    let tilt = norm(&cross(&axis, &as3(self.normal(k))));
                    let off = norm(&cross(&axis, &arm));
                    2.0 * tilt * (1.0 + norm(&arm) + self.torsion) + off
                })
                .fold(0.0, f64::max);
            spread * (1.0 + norm(&shift))
        };
        let m = self.n_contacts() as f64;
        let mut shift = [0.0; 3];
        for arm in self.arms.chunks_exact(3) {
            let along = dot(arm, &axis);
            for i in 0..3 {
                shift[i] += (arm[i] - along * axis[i]) / m;
            }
        }
        let (through_origin, through_mean) = (deviation([0.0; 3]), deviation(shift));
        // The line through the origin, an orthogonal symmetry, unless the other is closer
        // than rounding and than it.
        let pinch = if through_origin <= through_mean.max(1e-12 * self.scale) {
            Pinch {
                axis,
                shift: [0.0; 3],
                deviation: through_origin,
            }
        } else {
            Pinch {
                axis,
                shift,
                deviation: through_mean,
            }
        };
        (pinch.deviation <= 1e-6 * self.scale).then_some(pinch)
    }

    /// The same contacts with their torques taken about the torque origin moved by `shift`
    /// (in the arms' units, so by `shift · torque_scale` in the points'): each arm less
    /// `shift`. 3-D only.
    pub fn recentred(&self, shift: [f64; 3]) -> Self {
        let mut moved = self.clone();
        for arm in moved.arms.chunks_exact_mut(3) {
            arm.iter_mut().zip(shift).for_each(|(a, b)| *a -= b);
        }
        let reach = rows(&moved.arms, 3).map(|a| (1.0 + dot(a, a)).sqrt());
        moved.scale = reach.fold(0.0, f64::max) + moved.torsion;
        moved
    }

    fn normal(&self, k: usize) -> &[f64] {
        &self.normals[k * self.space_dim..(k + 1) * self.space_dim]
    }

    /// The best unit-cone force of contact k against the force-space vector `a`, and its value.
    /// When `a` is (nearly) along the axis — which happens exactly on the facets of G that
    /// contain the whole rim of a cone — the tangential direction is rounding noise, so it is
    /// computed in an orthonormal frame and replaced by a fixed tangent when negligible.
    fn best_force(&self, k: usize, a: &[f64], f: &mut [f64; 3]) -> f64 {
        let s = self.space_dim;
        let n = self.normal(k);
        let an = dot(a, n);
        let (t1, t2) = self.tangents(k);
        let c1 = dot(a, &t1[..s]);
        let c2 = if s == 3 { dot(a, &t2) } else { 0.0 };
        let tn = c1.hypot(c2);
        if self.slice == ConeSlice::Cap && an > 0.0 && tn <= self.mu * an {
            // a points into the cone: the unit force along a.
            let l = an.hypot(tn);
            for i in 0..s {
                f[i] = (an * n[i] + c1 * t1[i] + c2 * t2[i]) / l;
            }
            return l;
        }
        let (e1, e2) = if tn > 1e-14 * an.abs() && tn > 0.0 {
            (c1 / tn, c2 / tn)
        } else {
            (1.0, 0.0)
        };
        for i in 0..s {
            f[i] = self.cos * n[i] + self.sin * (e1 * t1[i] + e2 * t2[i]);
        }
        self.cos * an + self.sin * tn
    }

    /// An orthonormal tangent frame of contact k's normal (the second is 0 in the plane).
    fn tangents(&self, k: usize) -> ([f64; 3], [f64; 3]) {
        let s = self.space_dim;
        let n = self.normal(k);
        if s == 2 {
            return ([-n[1], n[0], 0.0], [0.0; 3]);
        }
        let nn = [n[0], n[1], n[2]];
        let axis = if n[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let t1 = cross(&nn, &axis);
        let l = norm(&t1);
        let t1 = [t1[0] / l, t1[1] / l, t1[2] / l];
        (t1, cross(&nn, &t1))
    }

    /// Edge linearisations that bracket the exact set: `outer == false` gives points of the
    /// exact set (an inscribed polytope, r_inner <= r_exact); `outer == true` a polytope
    /// containing it (r_exact <= r_outer), from circumscribed polygons. `edges` >= 3 per ring;
    /// the cap also uses `edges` rings in polar angle. Row-major hull points of dimension 3 or 6.
    pub fn linearisation(&self, edges: usize, outer: bool) -> Vec<f64> {
        let s = self.space_dim;
        let m = edges.max(3);
        let theta = self.mu.atan();
        let mut out = Vec::new();
        for k in 0..self.n_contacts() {
            let n = self.normal(k);
            let mut forces: Vec<Vec<f64>> = Vec::new();
            let (t1, t2) = self.tangents(k);
            // Forces as (polar angle, azimuth, length) on the cone's rotational profile.
            let add = |polar: f64, radial_stretch: f64, length: f64, forces: &mut Vec<Vec<f64>>| {
                if s == 2 {
                    let t = [-n[1], n[0]];
                    for sign in [1.0, -1.0] {
                        let (sp, cp) = polar.sin_cos();
                        forces.push(vec![
                            length * (cp * n[0] + sign * radial_stretch * sp * t[0]),
                            length * (cp * n[1] + sign * radial_stretch * sp * t[1]),
                        ]);
                    }
                } else {
                    let nn = [n[0], n[1], n[2]];
                    let (sp, cp) = polar.sin_cos();
                    for j in 0..m {
                        let phi = 2.0 * std::f64::consts::PI * j as f64 / m as f64;
                        let (sa, ca) = phi.sin_cos();
                        forces.push(
                            (0..3)
                                .map(|i| {
                                    length
                                        * (cp * nn[i]
                                            + radial_stretch * sp * (ca * t1[i] + sa * t2[i]))
                                })
                                .collect(),
                        );
                    }
                }
            };
            // Planar cones are 2 rays: their "rings" are exact, only the cap's profile needs a
            // circumscribing stretch.
            let ring = if s == 2 {
                1.0
            } else {
                1.0 / (std::f64::consts::PI / m as f64).cos()
            };
            match (self.slice, outer) {
                (ConeSlice::Disc, false) => add(theta, 1.0, 1.0, &mut forces),
                (ConeSlice::Disc, true) => {
                    // The disc's circumscribed polygon at the same height.
                    let stretch = (theta.tan() * ring).atan();
                    add(stretch, 1.0, theta.cos() / stretch.cos(), &mut forces);
                }
                (ConeSlice::Cap, false) => {
                    for l in 0..=m {
                        add(theta * l as f64 / m as f64, 1.0, 1.0, &mut forces);
                    }
                    forces.push(vec![0.0; s]);
                }
                (ConeSlice::Cap, true) => {
                    // Profile polygon circumscribing the arc, each ring circumscribed, and the apex.
                    let half = theta / (2 * m) as f64;
                    let r = 1.0 / half.cos();
                    for l in 0..=m {
                        let polar = theta * l as f64 / m as f64;
                        let stretched = (polar.tan() * ring).atan();
                        let length = r * polar.cos() / stretched.cos();
                        add(stretched, 1.0, length, &mut forces);
                    }
                    forces.push(vec![0.0; s]);
                }
            }
            for f in forces {
                if self.torsion > 0.0 {
                    // The torsion interval's two ends: the exact set's extreme moments.
                    let moment = self.torsion * dot(&f, n);
                    out.extend(self.wrench(k, &f, moment));
                    out.extend(self.wrench(k, &f, -moment));
                } else {
                    out.extend(self.wrench(k, &f, 0.0));
                }
            }
        }
        out
    }

    /// Contact k's wrench of force `f` and torsional moment `moment` about its normal (already
    /// divided by the torque scale; 0 for point contacts).
    fn wrench(&self, k: usize, f: &[f64], moment: f64) -> Vec<f64> {
        let s = self.space_dim;
        let arm = &self.arms[k * s..(k + 1) * s];
        if s == 2 {
            vec![f[0], f[1], arm[0] * f[1] - arm[1] * f[0]]
        } else {
            let t = cross(&[arm[0], arm[1], arm[2]], &[f[0], f[1], f[2]]);
            let n = self.normal(k);
            vec![
                f[0],
                f[1],
                f[2],
                t[0] + moment * n[0],
                t[1] + moment * n[1],
                t[2] + moment * n[2],
            ]
        }
    }
}

impl SupportSet for CoulombCones {
    fn dim(&self) -> usize {
        if self.space_dim == 2 {
            3
        } else {
            6
        }
    }
    /// `max_k max_{f in F_k} u·(f, arm_k × f)`, and `u·(f, arm × f) = f·(u_f + u_τ × arm)`, so
    /// each contact maximises `f·a` over its cone slice in closed form ([`ConeSlice`]); soft
    /// fingers shift `a` along the normal (module docs).
    fn support(&self, u: &[f64], point: &mut [f64]) -> f64 {
        let s = self.space_dim;
        let mut best = f64::NEG_INFINITY;
        let mut f = [0.0; 3];
        let mut a = [0.0; 3];
        for k in 0..self.n_contacts() {
            let arm = &self.arms[k * s..(k + 1) * s];
            let mut twist = 0.0;
            if s == 2 {
                a[0] = u[0] - u[2] * arm[1];
                a[1] = u[1] + u[2] * arm[0];
            } else {
                let t = cross(&[u[3], u[4], u[5]], &[arm[0], arm[1], arm[2]]);
                for i in 0..3 {
                    a[i] = u[i] + t[i];
                }
                if self.torsion > 0.0 {
                    let n = self.normal(k);
                    let along = dot(&u[3..6], n);
                    twist = self.torsion * along.signum();
                    let shift = twist * along;
                    for i in 0..3 {
                        a[i] += shift * n[i];
                    }
                }
            }
            let v = self.best_force(k, &a[..s], &mut f);
            if v > best {
                best = v;
                let moment = twist * dot(&f[..s], self.normal(k));
                point.copy_from_slice(&self.wrench(k, &f[..s], moment));
            }
        }
        if self.slice == ConeSlice::Cap && best < 0.0 {
            // The cap holds the zero force, the origin of G: where every cone points away.
            point.fill(0.0);
            return 0.0;
        }
        best
    }
    fn scale(&self) -> f64 {
        self.scale
    }
}
