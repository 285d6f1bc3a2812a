//! Trinkle's internal-force metric r_null and the d(W*) bound (paper 2.4 (2)).
//!
//! `r_null = max λ` subject to `W f = 0`, `f_i >= λ` for every unisense wrench and
//! `Σ |f_i| <= 1` (χ_con). With `g = f / λ` this is `1 / min { Σ |g_i| : W g = 0, g_u >= 1 }`,
//! whose LP dual has only d variables:
//!
//! ```text
//! min Σ|g| = n + max { y·Σ_u u_i : u_i·y >= -1 (unisense), |b_j·y| <= 1 (bisense) }
//! ```
//!
//! so r_null is one fixed-dimension LP ([`crate::lp`]). r_null does not depend on the scale of
//! the wrenches (the null space of W does not), so the wrenches are divided by their largest
//! norm first to keep the LP well conditioned.
//!
//! The paper also bounds χ_con by r_null: with `d(Ŵ) = |det Ŵ| · min_{w in Ŵ} |w| / Π_{w in Ŵ} |w|`
//! maximised over the bases Ŵ drawn from the wrenches, `r_con >= d(Ŵ*) · r_null / (1 + 6 r_null)`
//! in R^6; [`null_bound`] evaluates it with 6 replaced by the dimension d (the number of basis
//! coefficients the proof sums).

use crate::brute::{binomial, MAX_WORK};
use crate::closure::closure;
use crate::error::{invalid, Error, Result};
use crate::linalg::{dot, norm, rows};
use crate::lp::{maximize, LpOutcome};
use crate::metrics::Quality;
use crate::wrench::WrenchSystem;

/// r_null of `ws` (0 when the grasp is not closure).
pub fn null_metric(ws: &WrenchSystem) -> Result<Quality> {
    let d = ws.dim();
    let n = ws.n_unisense();
    if n == 0 {
        return Err(invalid(
            "ws",
            "metric 'null' needs at least one unisense wrench (it bounds their forces from below)",
        ));
    }
    let zero = || Quality {
        value: 0.0,
        signed: 0.0,
        closed: false,
        direction: {
            let mut e = vec![0.0; d];
            e[0] = 1.0;
            e
        },
        support: Vec::new(),
        bounds: (0.0, 0.0),
        resolved: false,
    };
    if !closure(ws)?.closed {
        return Ok(zero());
    }
    let scale = ws.scale();
    let uni: Vec<f64> = ws.unisense().iter().map(|x| x / scale).collect();
    let bi: Vec<f64> = ws.bisense().iter().map(|x| x / scale).collect();
    let c: Vec<f64> = (0..d).map(|j| rows(&uni, d).map(|r| r[j]).sum()).collect();
    let mut a = Vec::with_capacity((n + 2 * ws.n_bisense()) * d);
    let mut b = Vec::new();
    for u in rows(&uni, d) {
        a.extend(u.iter().map(|x| -x));
        b.push(1.0);
    }
    for w in rows(&bi, d) {
        a.extend_from_slice(w);
        b.push(1.0);
        a.extend(w.iter().map(|x| -x));
        b.push(1.0);
    }
    // The feasible y are bounded for a closure grasp (by 1/r_con of the scaled wrenches); grow
    // the LP's box until the optimum is well inside it.
    let mut bound = 1e3;
    loop {
        match maximize(&c, &a, &b, bound, 0x6e75_6c6c)? {
            LpOutcome::Optimal { x, value } => {
                let inside = x.iter().all(|v| v.abs() < 0.5 * bound);
                if inside || bound >= 1e12 {
                    let total = n as f64 + value;
                    let r = 1.0 / total;
                    let yn = norm(&x);
                    let direction = if yn > 0.0 {
                        x.iter().map(|v| v / yn).collect()
                    } else {
                        zero().direction
                    };
                    let k = ws.n_bisense();
                    let support = rows(&uni, d)
                        .enumerate()
                        .filter(|(_, u)| (dot(u, &x) + 1.0).abs() <= 1e-9 * (1.0 + yn))
                        .map(|(i, _)| k + i)
                        .collect();
                    let bounds = if inside { (r, r) } else { (0.0, r) };
                    return Ok(Quality {
                        value: r,
                        signed: r,
                        closed: true,
                        direction,
                        support,
                        bounds,
                        resolved: false,
                    });
                }
                bound *= 1e3;
            }
            LpOutcome::Infeasible => {
                return Err(Error::Numerical(
                    "the r_null dual LP is infeasible for a closure grasp".into(),
                ))
            }
        }
    }
}

/// `d(Ŵ*)`, the best basis measure of 2.4 (2), over every d-subset of the wrenches.
pub fn best_basis_measure(ws: &WrenchSystem) -> Result<f64> {
    // Of degree 1 in the wrenches, through products of d norms, which underflow or overflow
    // beyond 1e±(308 / d): measured at unit scale.
    if let Some((unit, factor)) = ws.at_unit_scale() {
        return Ok(factor * best_basis_measure(&unit)?);
    }
    let d = ws.dim();
    let all = ws.all_rows();
    let n = ws.len();
    if n < d {
        return Ok(0.0);
    }
    let work = binomial(n, d) * (d * d * d) as f64;
    if work > MAX_WORK {
        return Err(Error::TooLarge(format!(
            "ws: d(W*) enumerates every basis, C({n}, {d}) of them: about {work:.1e} steps \
             (limit {MAX_WORK:.0e}); it is for small systems"
        )));
    }
    let norms: Vec<f64> = rows(&all, d).map(norm).collect();
    let mut best = 0.0f64;
    let mut idx: Vec<usize> = (0..d).collect();
    loop {
        crate::interrupt::poll()?;
        let prod: f64 = idx.iter().map(|&i| norms[i]).product();
        if prod > 0.0 {
            let m = nalgebra::DMatrix::from_fn(d, d, |r, c| all[idx[c] * d + r]);
            let det = m.determinant().abs();
            let min = idx.iter().map(|&i| norms[i]).fold(f64::INFINITY, f64::min);
            best = best.max(det * min / prod);
        }
        if !crate::brute::next_subset(&mut idx, n) {
            return Ok(best);
        }
    }
}

/// `(d(Ŵ*), d(Ŵ*) · r_null / (1 + d · r_null))`: the paper's lower bound on r_con.
pub fn null_bound(ws: &WrenchSystem) -> Result<(f64, f64)> {
    let dstar = best_basis_measure(ws)?;
    let r = if ws.n_unisense() == 0 {
        0.0
    } else {
        null_metric(ws)?.value
    };
    let d = ws.dim() as f64;
    Ok((dstar, dstar * r / (1.0 + d * r)))
}
