//! Force/torque closure (paper, sections 2.1 and 2.5) with a certificate either way.
//!
//! A mixed system is closure when the positive span of `±bisense ∪ unisense` is all of R^d.
//! Following 2.1, the bisense wrenches are projected out: with `L = span(bisense)`, the system
//! is closure iff the projections `p_i` of the unisense wrenches onto `L^⊥` positively span
//! `L^⊥`. That holds iff the `p_i` span `L^⊥` and the fixed-dimension LP
//!
//! ```text
//! maximize (Σ p_i)·t  subject to  p_i·t >= 0 for all i,  |t_j| <= 1
//! ```
//!
//! has optimum 0 (Farkas: a positive optimum is a twist every unisense wrench repels and none
//! resists, a strict escape). The certificates:
//! * not closure: an escape direction `y` with `b·y = 0` for every bisense and `u·y >= 0` for
//!   every unisense wrench, returned as the twist `t` with `w ⊙ t = w·y` (see [`crate::screw`]);
//! * closure: an internal force `f`, grip matrix `· f = 0`, every unisense entry `> 0`, built as
//!   `f_i = ε + α_i` from the convex weights α of `-ε Σ p_i` in conv{p_i} (found by Wolfe's
//!   algorithm, halving ε until it lies inside), and the bisense entries by least squares.

use crate::distance::nearest_point;
use crate::linalg::{dot, least_squares, lift, norm, project_rows, rows, span_split};
use crate::lp::{maximize, LpOutcome};
use crate::screw::twist_from_wrench_direction;
use crate::support::PointHull;
use crate::tol;
use crate::wrench::WrenchSystem;

/// The closure decision and its certificate.
#[derive(Debug, Clone, PartialEq)]
pub struct Closure {
    pub closed: bool,
    /// `(k + n,)` forces in grip-matrix order when closed.
    pub internal_force: Option<Vec<f64>>,
    /// A unit twist no wrench resists, when not closed.
    pub escape_twist: Option<Vec<f64>>,
}

impl Closure {
    fn open(direction: Vec<f64>) -> Self {
        let n = norm(&direction);
        let y: Vec<f64> = direction.iter().map(|x| x / n).collect();
        let t = twist_from_wrench_direction(&y);
        let tn = norm(&t);
        Closure {
            closed: false,
            internal_force: None,
            escape_twist: Some(t.iter().map(|x| x / tn).collect()),
        }
    }
}

/// Decides force/torque closure of `ws`.
pub fn closure(ws: &WrenchSystem) -> Closure {
    let d = ws.dim();
    let scale = ws.scale();
    if ws.is_empty() || scale == 0.0 {
        let mut e = vec![0.0; d];
        e[0] = 1.0;
        return Closure::open(e);
    }
    let split = span_split(ws.bisense(), d, scale, tol::RANK);
    let free = split.complement; // rows: orthonormal basis of L^⊥
    let dp = d - split.rank;
    if dp == 0 {
        return closed_with(ws, &[], 0, &[]);
    }
    let p = project_rows(ws.unisense(), d, &free);
    let own = span_split(&p, dp, scale, tol::RANK);
    if own.rank < dp {
        // Some direction of L^⊥ is orthogonal to every projected unisense wrench.
        let t = &own.complement[..dp];
        return Closure::open(lift(t, &free, d));
    }
    let c: Vec<f64> = (0..dp).map(|j| rows(&p, dp).map(|r| r[j]).sum()).collect();
    let a: Vec<f64> = p.iter().map(|x| -x).collect();
    let b = vec![0.0; p.len() / dp];
    let total: f64 = rows(&p, dp).map(norm).sum();
    if let LpOutcome::Optimal { x, value } = maximize(&c, &a, &b, 1.0, 0x6772_6173_70) {
        if value > 1e3 * tol::LP * total {
            let y = lift(&x, &free, d);
            // Accept the escape only if it is a certificate: no unisense wrench resists it.
            let worst = rows(ws.unisense(), d)
                .map(|u| dot(u, &y) / norm(&y))
                .fold(f64::INFINITY, f64::min);
            if worst >= -1e-9 * scale {
                return Closure::open(y);
            }
        }
    }
    closed_with(ws, &p, dp, &c)
}

/// The closure result with an internal force. `p` are the projected unisense wrenches (rows of
/// length `dp`) and `c` their sum.
fn closed_with(ws: &WrenchSystem, p: &[f64], dp: usize, c: &[f64]) -> Closure {
    let n = ws.n_unisense();
    let k = ws.n_bisense();
    let d = ws.dim();
    let mut f_uni = vec![1.0; n];
    if n > 0 && dp > 0 && norm(c) > 0.0 {
        if let Some(f) = strictly_positive_combination(p, dp, c) {
            f_uni = f;
        }
    }
    // Bisense entries cancel what the unisense forces leave in span(bisense).
    let mut r = vec![0.0; d];
    for (u, f) in rows(ws.unisense(), d).zip(&f_uni) {
        r.iter_mut().zip(u).for_each(|(a, b)| *a -= f * b);
    }
    let mut bt = vec![0.0; d * k];
    for (j, b) in rows(ws.bisense(), d).enumerate() {
        for i in 0..d {
            bt[i * k + j] = b[i];
        }
    }
    let g = least_squares(&bt, d, k, &r);
    let mut f = g;
    f.extend(f_uni);
    let total: f64 = f.iter().map(|x| x.abs()).sum();
    if total > 0.0 {
        f.iter_mut().for_each(|x| *x /= total);
    }
    Closure {
        closed: true,
        internal_force: Some(f),
        escape_twist: None,
    }
}

/// Coefficients `ε + α_i > 0` with `Σ (ε + α_i) p_i = 0`, where α are convex weights of the
/// point `-ε Σ p_i` of conv{p_i}; ε is halved until that point lies inside.
fn strictly_positive_combination(p: &[f64], dp: usize, c: &[f64]) -> Option<Vec<f64>> {
    let n = p.len() / dp;
    let scale = tol::scale(p, dp);
    let mut eps = 1.0 / n as f64;
    for _ in 0..80 {
        // conv{p_i + ε c}: the origin is in it iff -ε c is in conv{p_i}.
        let shifted: Vec<f64> = rows(p, dp)
            .flat_map(|r| {
                r.iter()
                    .zip(c)
                    .map(|(a, b)| a + eps * b)
                    .collect::<Vec<_>>()
            })
            .collect();
        let hull = PointHull::new(&shifted, dp);
        let np = nearest_point(&hull);
        if np.distance <= 1e-11 * scale.max(hull_scale(&shifted, dp)) {
            let mut f = vec![eps; n];
            for (q, w) in np.corral.iter().zip(&np.weights) {
                // Each corral point is one of the shifted rows: find which.
                let (i, _) = hull.argmax(q);
                let exact = &shifted[i * dp..(i + 1) * dp];
                let i = if exact == q.as_slice() {
                    i
                } else {
                    rows(&shifted, dp).position(|r| r == q.as_slice())?
                };
                f[i] += w;
            }
            return Some(f);
        }
        eps *= 0.5;
    }
    None
}

fn hull_scale(p: &[f64], dp: usize) -> f64 {
    tol::scale(p, dp)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ws(dim: usize, bi: &[f64], uni: &[f64]) -> WrenchSystem {
        WrenchSystem::new(dim, bi.to_vec(), uni.to_vec()).unwrap()
    }

    fn residual(ws: &WrenchSystem, f: &[f64]) -> f64 {
        let d = ws.dim();
        let mut r = vec![0.0; d];
        for (i, fi) in f.iter().enumerate() {
            r.iter_mut()
                .zip(ws.wrench(i))
                .for_each(|(a, b)| *a += fi * b);
        }
        norm(&r)
    }

    #[test]
    fn simplex_is_closure() {
        let w = ws(2, &[], &[1.0, 0.0, 0.0, 1.0, -1.0, -1.0]);
        let c = closure(&w);
        assert!(c.closed);
        let f = c.internal_force.unwrap();
        assert!(f.iter().all(|&x| x > 0.0));
        assert!(residual(&w, &f) < 1e-12);
    }

    #[test]
    fn half_plane_is_not_closure() {
        let w = ws(2, &[], &[1.0, 0.0, 0.0, 1.0, -1.0, 0.5]);
        let c = closure(&w);
        assert!(!c.closed);
        let t = c.escape_twist.unwrap();
        for u in w.unisense().chunks(2) {
            assert!(dot(u, &t) >= -1e-12);
        }
    }

    #[test]
    fn bisense_line_plus_two_unisense() {
        // bisense ±e1, unisense e2 and -e2 + e1: closure in R^2.
        let w = ws(2, &[1.0, 0.0], &[0.0, 1.0, 1.0, -1.0]);
        let c = closure(&w);
        assert!(c.closed);
        let f = c.internal_force.unwrap();
        assert!(f[1] > 0.0 && f[2] > 0.0);
        assert!(residual(&w, &f) < 1e-12);
    }

    #[test]
    fn rank_deficient_is_not_closure() {
        let w = ws(
            3,
            &[],
            &[1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0],
        );
        let c = closure(&w);
        assert!(!c.closed);
        let t = c.escape_twist.unwrap();
        assert!((t[0].abs() - 1.0).abs() < 1e-12); // planar twist (ωz, vx, vy) = rotation
    }
}
