//! Force distributions (paper, section 2.1 with the norms of 2.3): finger forces `f` with
//! `grip · f = w` and unisense entries `>= 0`, for a force-closure grasp.
//!
//! # Force targets, updated in O(1) ([`ForceTargets`], paper 2.1)
//!
//! A linear basis Ŵ = W ∪ W' of R^d made of columns of the grip matrix (bisense columns W
//! first, then unisense W'; chosen once by pivoted Gram–Schmidt, O(n d²)), factored once (its
//! d × d inverse), and a strictly positive internal force f_h (`grip · f_h = 0`, unisense
//! entries > 0) from the closure LP ([`crate::closure()`]). For a wrench w, `f_p` has the
//! coordinates of w in Ŵ at the basis positions and zeros elsewhere, and
//!
//! ```text
//! f = f_p + λ f_h,   λ = max(0, max_{j ∈ W'} -f_p[j] / f_h[j]),
//! ```
//!
//! the smallest λ >= 0 making every unisense entry non-negative (only the d basis entries of
//! `f_p` can be negative, so λ costs O(d)). [`ForceTargets::coefficients`] therefore costs a
//! fixed d × d product and a scan of the d basis entries, independent of n;
//! [`ForceTargets::solve`] adds O(n) to write f out.
//!
//! # Least total force ([`min_sum_forces`], paper 2.3 and 7.2)
//!
//! The distribution of least total magnitude `Σ|f_i|` (the χ_con norm) by one ray-shooting LP
//! ([`crate::ray`]): with G = conv(±bisense ∪ unisense), the largest λ with `λ w ∈ G` gives
//! `min Σ|f| = 1/λ`, and the convex weights of the at most d support points, divided by λ, are
//! the forces.
//!
//! # Least largest force ([`min_max_forces`], the χ_max norm `max_i |f_i|`)
//!
//! The program `min t : W f = w, |f_i| <= t (bisense), 0 <= f_i <= t (unisense)` has `n + 1`
//! variables; its optimum is `t* = 1/λ*` with λ* the largest λ such that `λ w` lies in the
//! χ_max zonotope (the dual is `max { y·w : h_Z(y) <= 1 }`). It is solved by the dual simplex of
//! [`crate::lp`], which works in any dimension, with the equalities as pairs of inequalities;
//! the result is checked (`|W f - w|` and signs) before it is returned.
//!
//! Sign convention: `w` is the wrench the fingers must *apply*; to balance an external wrench
//! `w_ext` (gravity, a task load), pass `w = -w_ext`.

use crate::closure::closure;
use crate::error::{invalid, Error, Result};
use crate::linalg::{dot, inverse, least_squares, norm, pivoted_rows, rows, span_split};
use crate::lp::{maximize_by_simplex, LpOutcome};
use crate::ray::ray_shoot;
use crate::wrench::WrenchSystem;

/// Residual (relative to the largest wrench) below which a grip-matrix column counts as
/// dependent on the basis columns already chosen.
const BASIS_RANK: f64 = 1e-9;

/// Force targets of a force-closure wrench system (paper 2.1): a factored basis of grip-matrix
/// columns and a strictly positive internal force, so that each new wrench costs O(d²)
/// independently of the number of wrenches (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct ForceTargets {
    dim: usize,
    /// Grip-matrix columns of the basis Ŵ, bisense first.
    basis: Vec<usize>,
    /// The inverse of the basis matrix `grip[:, basis]`, row-major `d x d`.
    inverse: Vec<f64>,
    /// f_h, normalised to max |entry| = 1.
    internal: Vec<f64>,
    /// `(position in the basis, f_h entry)` of each unisense basis column.
    unisense_at: Vec<(usize, f64)>,
}

impl ForceTargets {
    /// Chooses and factors the basis (O(n d²)) and takes f_h from the closure LP. Errors name
    /// `ws` when the system is not force closure or does not span R^d.
    pub fn new(ws: &WrenchSystem) -> Result<Self> {
        let c = closure(ws)?;
        let fh = match c.internal_force {
            Some(f) if c.closed => f,
            _ => {
                return Err(invalid(
                    "ws",
                    "not a force-closure grasp, so no internal force with positive unisense \
                     entries exists and some wrenches cannot be generated",
                ))
            }
        };
        let not_spanning = || invalid("ws", "the wrenches do not span the wrench space");
        let d = ws.dim();
        let k = ws.n_bisense();
        let basis = pivoted_rows(&ws.all_rows(), d, &[0..k, k..ws.len()], BASIS_RANK);
        if basis.len() < d {
            return Err(not_spanning());
        }
        // The unit-scale basis matrix grip[:, basis] / scale, inverted, then rescaled.
        let scale = ws.scale();
        let mut unit = vec![0.0; d * d];
        for (col, &j) in basis.iter().enumerate() {
            for (r, x) in ws.wrench(j).iter().enumerate() {
                unit[r * d + col] = x / scale;
            }
        }
        let mut inv = inverse(&unit, d).ok_or_else(not_spanning)?;
        inv.iter_mut().for_each(|x| *x /= scale);
        let top = fh.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let internal: Vec<f64> = if top > 0.0 {
            fh.iter().map(|x| x / top).collect()
        } else {
            fh // only bisense wrenches: f_h = 0 and λ is always 0
        };
        let unisense_at = basis
            .iter()
            .enumerate()
            .filter(|&(_, &j)| j >= k)
            .map(|(p, &j)| (p, internal[j]))
            .collect();
        Ok(Self {
            dim: d,
            basis,
            inverse: inv,
            internal,
            unisense_at,
        })
    }

    /// The wrench dimension d.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// The grip-matrix columns of the basis Ŵ (bisense first).
    pub fn basis(&self) -> &[usize] {
        &self.basis
    }

    /// The internal force f_h (`grip · f_h = 0`, unisense entries > 0, max |entry| = 1), in
    /// grip-matrix order.
    pub fn internal_force(&self) -> &[f64] {
        &self.internal
    }

    /// `(f_p at the basis, λ)` with `f = f_p + λ f_h`: one d × d product and a scan of the d
    /// basis entries, O(d²) independently of n. Errors name `w` unless it is a finite wrench
    /// of length d whose coefficients are finite.
    pub fn coefficients(&self, w: &[f64]) -> Result<(Vec<f64>, f64)> {
        check_wrench(w, self.dim)?;
        let cp: Vec<f64> = rows(&self.inverse, self.dim).map(|r| dot(r, w)).collect();
        let lambda = self
            .unisense_at
            .iter()
            .map(|&(p, h)| -cp[p] / h)
            .fold(0.0, f64::max);
        // Near the largest float, f_p or λ overflows (as f would).
        if !lambda.is_finite() {
            return Err(forces_overflow());
        }
        Ok((finite_forces(cp)?, lambda))
    }

    /// Forces `f` (grip-matrix order, bisense first) with `grip · f = w` and every unisense
    /// entry `>= 0`: [`Self::coefficients`] and O(n) to write f out.
    pub fn solve(&self, w: &[f64]) -> Result<Vec<f64>> {
        let (cp, lambda) = self.coefficients(w)?;
        let mut f: Vec<f64> = self.internal.iter().map(|h| lambda * h).collect();
        for (&j, c) in self.basis.iter().zip(&cp) {
            f[j] += c;
        }
        // Entries driven to zero by λ may carry rounding of either sign.
        for &(p, _) in &self.unisense_at {
            let j = self.basis[p];
            f[j] = f[j].max(0.0);
        }
        finite_forces(f)
    }
}

/// Forces `f` (grip-matrix order, bisense first) generating `w` with the least total magnitude
/// `Σ|f_i|` (at most d non-zero entries), by one ray-shooting LP on `±bisense ∪ unisense`. An
/// error naming `w` when the grasp cannot generate it.
pub fn min_sum_forces(ws: &WrenchSystem, w: &[f64]) -> Result<Vec<f64>> {
    check_wrench(w, ws.dim())?;
    let (unit, target) = unit_target(w);
    scaled_by(least_sum_forces(ws, &target)?, unit)
}

/// Forces are homogeneous of degree 1 in the target: one beyond 2^±500 (whose norm, or the
/// solvers' products, would overflow or underflow) is solved divided by the power of two
/// `unit` nearest its size, exactly, and its forces multiplied back. Other targets as given.
fn unit_target(w: &[f64]) -> (f64, Vec<f64>) {
    let unit = crate::tol::unit_of(w);
    if (2f64.powi(-500)..=2f64.powi(500)).contains(&unit) {
        return (1.0, w.to_vec());
    }
    (unit, crate::tol::divided_exactly(w, unit))
}

fn scaled_by(f: Vec<f64>, unit: f64) -> Result<Vec<f64>> {
    finite_forces(f.into_iter().map(|x| x * unit).collect())
}

/// `f`, or an error naming `w` when its forces overflow (a target near the largest float
/// that only forces beyond it generate).
fn finite_forces(f: Vec<f64>) -> Result<Vec<f64>> {
    match f.iter().all(|x| x.is_finite()) {
        true => Ok(f),
        false => Err(forces_overflow()),
    }
}

fn forces_overflow() -> Error {
    invalid(
        "w",
        "the forces that generate it exceed the floating-point range",
    )
}

/// [`min_sum_forces`] of a target of moderate size.
fn least_sum_forces(ws: &WrenchSystem, w: &[f64]) -> Result<Vec<f64>> {
    let d = ws.dim();
    let k = ws.n_bisense();
    let mut f = vec![0.0; ws.len()];
    if w.iter().all(|&x| x == 0.0) {
        return Ok(f);
    }
    // Points +b_0, -b_0, +b_1, -b_1, ..., then the unisense wrenches.
    let (points, origin) = ws.hull_points();
    let hit = ray_shoot(&points, d, w)?
        .filter(|h| h.lambda > 0.0 && h.lambda.is_finite())
        .ok_or_else(|| invalid("w", "cannot be generated by this grasp"))?;
    for (&i, &a) in hit.support.iter().zip(&hit.weights) {
        let sign = if i < 2 * k && i % 2 == 1 { -1.0 } else { 1.0 };
        f[origin[i]] += sign * a / hit.lambda;
    }
    check(ws, w, &f, k, "least-sum")?;
    Ok(f)
}

/// Forces `f` (grip-matrix order, bisense first) generating `w` with the least largest
/// magnitude, and that magnitude. An error when the grasp cannot generate `w`.
pub fn min_max_forces(ws: &WrenchSystem, w: &[f64]) -> Result<(Vec<f64>, f64)> {
    check_wrench(w, ws.dim())?;
    let (unit, target) = unit_target(w);
    let (f, largest) = least_max_forces(ws, &target)?;
    Ok((scaled_by(f, unit)?, largest * unit))
}

/// [`min_max_forces`] of a target of moderate size.
fn least_max_forces(ws: &WrenchSystem, w: &[f64]) -> Result<(Vec<f64>, f64)> {
    let d = ws.dim();
    let k = ws.n_bisense();
    let n = ws.n_unisense();
    let total = k + n;
    let wn = norm(w);
    if wn == 0.0 || total == 0 {
        return Ok((vec![0.0; total], 0.0));
    }
    // Unit-scale wrenches and target: forces scale by wn / scale.
    let scale = ws.scale();
    let target: Vec<f64> = w.iter().map(|x| x / wn).collect();
    // f = f_p + N z over the null space N of the grip matrix (f_p its least-squares solution),
    // so the LP in (z, t) has inequalities only: as pairs of opposite inequalities, the d
    // equations `grip · f = w` made the simplex degenerate, and it gave up.
    let grip: Vec<f64> = ws.grip_matrix().iter().map(|x| x / scale).collect();
    let fp = least_squares(&grip, d, total, &target);
    let miss: Vec<f64> = rows(&grip, total)
        .zip(&target)
        .map(|(g, t)| dot(g, &fp) - t)
        .collect();
    if norm(&miss) > 1e-9 {
        return Err(invalid("w", "is outside the span of the grasp's wrenches"));
    }
    let null = span_split(&grip, total, 1.0, crate::tol::RANK).complement;
    let m = null.len() / total;
    let nv = m + 1; // (z, t)
    let mut a = Vec::with_capacity(2 * total * nv);
    let mut b = Vec::with_capacity(2 * total);
    for i in 0..total {
        let column = || rows(&null, total).map(move |v| v[i]);
        a.extend(column().chain([-1.0]));
        b.push(-fp[i]); // f_i <= t
        let floor = if i < k { -1.0 } else { 0.0 }; // bisense -f_i <= t, unisense f_i >= 0
        a.extend(column().map(|x| -x).chain([floor]));
        b.push(fp[i]);
    }
    // Maximise -t, tilted by 1e-10 along z: with z free of cost the program is dual
    // degenerate (a face of optima), and the simplex stalled to its pivot cap on most grasps
    // of 7–8 soft fingers (14 s, then an error). Every vertex is still feasible; its t is
    // within 1e-10 of the unit-scale optimum.
    let mut c = vec![0.0; nv];
    c[m] = -1.0;
    let mut tilt = crate::lp::SplitMix::new(17);
    c[..m]
        .iter_mut()
        .for_each(|x| *x = 1e-10 * (tilt.unit() - 0.5));
    let mut bound = 1e3;
    loop {
        // n - d + 1 variables, too many for Seidel's algorithm (d!-like cost). The simplex's
        // ratio test survives the degenerate vertices these programs have (many forces at 0
        // or at t); should it still give up, the error says so.
        let Some(outcome) = maximize_by_simplex(&c, &a, &b, bound)? else {
            return Err(Error::Numerical(format!(
                "the least-max force LP ({nv} variables) did not finish"
            )));
        };
        match outcome {
            LpOutcome::Optimal { x, .. } if x.iter().all(|v| v.abs() < 0.5 * bound) => {
                let factor = wn / scale;
                let mut f = fp.clone();
                for (zj, v) in x[..m].iter().zip(rows(&null, total)) {
                    f.iter_mut().zip(v).for_each(|(fi, vi)| *fi += zj * vi);
                }
                f.iter_mut().for_each(|fi| *fi *= factor);
                let t = x[m] * factor;
                check(ws, w, &f, k, "least-max")?;
                // Within the checked tolerance; make the sign constraint exact.
                f[k..].iter_mut().for_each(|v| *v = v.max(0.0));
                return Ok((f, t));
            }
            // On the box, or infeasible within it: a grasp near the boundary of closure needs
            // forces far above |w| / scale, beyond the first box.
            _ if bound < 1e12 => bound *= 1e3,
            _ => {
                return Err(invalid(
                    "w",
                    "cannot be generated by this grasp with bounded forces",
                ))
            }
        }
    }
}

/// `w` is a finite wrench of length `d`.
fn check_wrench(w: &[f64], d: usize) -> Result<()> {
    if w.len() != d || w.iter().any(|x| !x.is_finite()) {
        return Err(invalid(
            "w",
            format!("must be a finite wrench of length {d}"),
        ));
    }
    Ok(())
}

/// `grip · f = w` within 1e-8 relative, unisense entries `>= 0` within 1e-8 of the largest
/// force; `what` names the distribution in the error.
fn check(ws: &WrenchSystem, w: &[f64], f: &[f64], k: usize, what: &str) -> Result<()> {
    let d = ws.dim();
    let mut r: Vec<f64> = w.iter().map(|x| -x).collect();
    for (i, fi) in f.iter().enumerate() {
        r.iter_mut()
            .zip(ws.wrench(i))
            .for_each(|(a, b)| *a += fi * b);
    }
    let fmax = f.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let tol = 1e-8 * (norm(w) + fmax * ws.scale() * (d as f64).sqrt());
    // Forces are measured against forces: `tol` is a wrench, which made every rounding below
    // zero fail for wrenches far below unit scale, and let any sign pass far above it.
    let force_tol = 1e-8 * fmax;
    if norm(&r) > tol || f[k..].iter().any(|&x| x < -force_tol) {
        return Err(Error::Numerical(format!(
            "the {what} force distribution did not verify"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{contact_wrenches, ContactModel};
    use crate::lp::SplitMix;
    use proptest::prelude::*;

    #[test]
    fn least_max_forces_of_a_well_conditioned_wide_grip_matrix() {
        // A fuzzed closure system (grip singular values 3.5, 3.5, 2.0) whose least-squares
        // particular solution missed w by 2e-9 (nalgebra's SVD factors of a wide matrix), which
        // read as "w is outside the span".
        let unisense = vec![
            0.7983029851739362,
            0.909654405546664,
            0.6019724472710553,
            0.6115020415729742,
            0.37591581512800015,
            0.33232388917947026,
            -0.39135683881797656,
            1.3005317703526005,
            0.09780742174931062,
            -0.6712260891526132,
            0.5135447458098688,
            -1.686135474791978,
            -0.5058503404197525,
            -0.8325726542883398,
            1.168720764816149,
            -0.706790954948954,
            0.5280142603449078,
            -0.18439237792881075,
            0.4646502624010955,
            0.5751941644986631,
            -0.656695851080052,
            -1.1425079595409509,
            -0.1879544030599805,
            -0.3746745384341556,
            0.20012767011342064,
            -2.6981806902525314,
            -1.0858216132776224,
            1.3431492236188205,
            -0.4841474140798532,
            1.7868953324966337,
        ];
        let bisense = vec![
            0.9428127029231397,
            -0.3636923698579547,
            -0.007818731191810445,
        ];
        let w = [
            -0.06042247692349912,
            -0.8893991564113508,
            1.0956363816430565,
        ];
        let ws = WrenchSystem::new(3, bisense, unisense).unwrap();
        let (f, t) = min_max_forces(&ws, &w).unwrap();
        let grip = ws.grip_matrix();
        for (row, wi) in rows(&grip, f.len()).zip(w) {
            assert!((dot(row, &f) - wi).abs() < 1e-12);
        }
        assert!((t - f.iter().fold(0.0f64, |m, x| m.max(x.abs()))).abs() < 1e-12);
    }

    fn gaussian(rng: &mut SplitMix) -> f64 {
        let u1 = rng.unit().max(f64::MIN_POSITIVE);
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * rng.unit()).cos()
    }

    /// A random closure system in R^d: `m >= d` Gaussian unisense wrenches, their negated sum
    /// (so `Σ u_i = 0` with full rank: closure), and `k` Gaussian bisense wrenches, all scaled
    /// by `scale`.
    fn random_closure(seed: u64, d: usize, m: usize, k: usize, scale: f64) -> WrenchSystem {
        let mut rng = SplitMix::new(seed);
        let mut uni: Vec<f64> = (0..m * d).map(|_| gaussian(&mut rng) * scale).collect();
        let sum: Vec<f64> = (0..d)
            .map(|j| -rows(&uni, d).map(|r| r[j]).sum::<f64>())
            .collect();
        uni.extend(sum);
        let bi: Vec<f64> = (0..k * d).map(|_| gaussian(&mut rng) * scale).collect();
        WrenchSystem::new(d, bi, uni).unwrap()
    }

    /// Friction contacts at random points of the unit sphere, inward normals.
    fn sphere_grasp(seed: u64, m: usize) -> WrenchSystem {
        let mut rng = SplitMix::new(seed);
        let mut pts = Vec::new();
        for _ in 0..m {
            let p: Vec<f64> = (0..3).map(|_| gaussian(&mut rng)).collect();
            let n = norm(&p);
            pts.extend(p.iter().map(|x| x / n));
        }
        let nrm: Vec<f64> = pts.iter().map(|x| -x).collect();
        let model = ContactModel::Friction { mu: 0.5, edges: 6 };
        contact_wrenches(&pts, &nrm, 3, model, &[0.0; 3], 1.0)
            .unwrap()
            .system
    }

    fn residual(ws: &WrenchSystem, f: &[f64], w: &[f64]) -> f64 {
        let mut r: Vec<f64> = w.iter().map(|x| -x).collect();
        for (i, fi) in f.iter().enumerate() {
            r.iter_mut()
                .zip(ws.wrench(i))
                .for_each(|(a, b)| *a += fi * b);
        }
        norm(&r)
    }

    fn random_wrench(rng: &mut SplitMix, d: usize) -> Vec<f64> {
        let mag = 10f64.powf(6.0 * rng.unit() - 3.0);
        (0..d).map(|_| gaussian(rng) * mag).collect()
    }

    /// grip · f = w, unisense f >= 0, and f = f_p + λ f_h from the coefficients.
    fn check_targets(ws: &WrenchSystem, seed: u64) {
        let ft = ForceTargets::new(ws).unwrap();
        let (d, k) = (ws.dim(), ws.n_bisense());
        assert_eq!(ft.basis().len(), d);
        let fh = ft.internal_force();
        assert!(residual(ws, fh, &vec![0.0; d]) < 1e-9 * ws.scale());
        assert!(fh[k..].iter().all(|&x| x > 0.0));
        assert!((fh.iter().fold(0.0f64, |m, x| m.max(x.abs())) - 1.0).abs() < 1e-15);
        let mut rng = SplitMix::new(seed);
        for _ in 0..20 {
            let w = random_wrench(&mut rng, d);
            let f = ft.solve(&w).unwrap();
            let fmax = f.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let tol = 1e-9 * (norm(&w) + fmax * ws.scale());
            assert!(
                residual(ws, &f, &w) <= tol,
                "residual {}",
                residual(ws, &f, &w)
            );
            assert!(f[k..].iter().all(|&x| x >= 0.0));
            let (cp, lambda) = ft.coefficients(&w).unwrap();
            assert!(lambda >= 0.0 && cp.len() == d);
            let mut g: Vec<f64> = fh.iter().map(|h| lambda * h).collect();
            ft.basis().iter().zip(&cp).for_each(|(&j, c)| g[j] += c);
            for (a, b) in g.iter().zip(&f) {
                assert!((a - b).abs() <= tol);
            }
        }
        assert!(ft.solve(&vec![0.0; d]).unwrap().iter().all(|&x| x == 0.0));
    }

    /// min Σ α over the basic solutions α = X_S⁻¹ w >= 0 of `Σ α x = w` on d-subsets S of the
    /// points: the vertex enumeration of the least-sum LP.
    fn least_sum_by_vertices(points: &[f64], d: usize, w: &[f64]) -> Option<f64> {
        let m = points.len() / d;
        let mut best: Option<f64> = None;
        let mut idx: Vec<usize> = (0..d).collect();
        loop {
            let mut a = vec![0.0; d * d];
            for (c, &i) in idx.iter().enumerate() {
                for r in 0..d {
                    a[r * d + c] = points[i * d + r];
                }
            }
            if let Some(inv) = inverse(&a, d) {
                let alpha: Vec<f64> = rows(&inv, d).map(|r| dot(r, w)).collect();
                if alpha.iter().all(|&x| x >= -1e-12) {
                    let s: f64 = alpha.iter().sum();
                    best = Some(best.map_or(s, |b: f64| b.min(s)));
                }
            }
            if !crate::brute::next_subset(&mut idx, m) {
                return best;
            }
        }
    }

    #[test]
    fn force_targets_on_sphere_grasps_and_mixed_systems() {
        let mut closed = 0;
        for seed in 0..12u64 {
            let ws = sphere_grasp(seed, 4 + (seed as usize % 3));
            if closure(&ws).unwrap().closed {
                check_targets(&ws, seed);
                closed += 1;
            } else {
                let err = ForceTargets::new(&ws).unwrap_err();
                assert!(matches!(err, Error::InvalidInput { name: "ws", .. }));
            }
        }
        assert!(closed >= 4, "only {closed} closure grasps");
        check_targets(&random_closure(1, 6, 6, 2, 1e3), 1);
        check_targets(&random_closure(2, 3, 4, 1, 1e-4), 2);
    }

    #[test]
    fn force_targets_errors() {
        let open = WrenchSystem::unisense_only(3, crate::linalg::identity(3)).unwrap();
        let err = ForceTargets::new(&open).unwrap_err();
        assert!(matches!(err, Error::InvalidInput { name: "ws", .. }));
        let ws = random_closure(3, 3, 3, 0, 1.0);
        let ft = ForceTargets::new(&ws).unwrap();
        for bad in [vec![0.0; 2], vec![f64::NAN, 0.0, 0.0]] {
            for err in [
                ft.solve(&bad).unwrap_err(),
                ft.coefficients(&bad).unwrap_err(),
                min_sum_forces(&ws, &bad).unwrap_err(),
            ] {
                assert!(matches!(err, Error::InvalidInput { name: "w", .. }));
            }
        }
        assert_eq!(min_sum_forces(&ws, &[0.0; 3]).unwrap(), vec![0.0; 4]);
        // A half-space system cannot generate -e_0.
        let half = WrenchSystem::unisense_only(2, vec![1.0, 0.0, 1.0, 1.0, 1.0, -1.0]).unwrap();
        let err = min_sum_forces(&half, &[-1.0, 0.0]).unwrap_err();
        assert!(matches!(err, Error::InvalidInput { name: "w", .. }));
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn targets_generate_w_with_nonnegative_unisense(
            seed in any::<u64>(),
            d in 2usize..=6,
            extra in 0usize..8,
            k in 0usize..3,
            log_scale in -3.0f64..3.0,
        ) {
            let ws = random_closure(seed, d, d + extra, k, 10f64.powf(log_scale));
            check_targets(&ws, seed ^ 1);
        }

        #[test]
        fn least_sum_matches_vertex_enumeration(
            seed in any::<u64>(),
            extra in 0usize..4,
            k in 0usize..2,
        ) {
            let d = 3;
            let ws = random_closure(seed, d, d + extra, k, 1.0);
            let mut rng = SplitMix::new(seed ^ 2);
            let w = random_wrench(&mut rng, d);
            let f = min_sum_forces(&ws, &w).unwrap();
            let total: f64 = f.iter().map(|x| x.abs()).sum();
            prop_assert!(residual(&ws, &f, &w) <= 1e-9 * (norm(&w) + total * ws.scale()));
            prop_assert!(f[k..].iter().all(|&x| x >= 0.0));
            // 1/λ of the ray through conv(±bisense ∪ unisense) and the vertex enumeration.
            let (points, _) = ws.hull_points();
            let hit = ray_shoot(&points, d, &w).unwrap().unwrap();
            prop_assert!((total - 1.0 / hit.lambda).abs() <= 1e-9 * total);
            let best = least_sum_by_vertices(&points, d, &w).unwrap();
            prop_assert!((total - best).abs() <= 1e-7 * best, "{} vs {}", total, best);
            // No more than the force targets' distribution.
            let g = ForceTargets::new(&ws).unwrap().solve(&w).unwrap();
            prop_assert!(total <= g.iter().map(|x| x.abs()).sum::<f64>() * (1.0 + 1e-9));
        }
    }
}
