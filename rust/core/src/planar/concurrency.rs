//! Torque equilibrium (section 6): the three normal lines must be concurrent at a point c lying
//! in the three slabs, `slab(e_i) ∩ slab(e_j) ∩ slab(e_k) ≠ ∅`; the contacts are the feet of the
//! normals from c.
//!
//! The returned c is the Chebyshev centre of the (bounded, convex) intersection of the slabs:
//! the point farthest from every slab boundary, found as the best vertex of the 3-variable LP
//! `max s : u·x − s >= lo, −u·x − s >= −hi` (6 constraints, 20 candidate vertices). Its margin
//! `s` is the distance from each contact to the ends of its segment; the triple counts as
//! feasible iff `s > FEAS_TOL` (the slabs are open).

use super::polygon::Segment;

/// A triple of slabs meets iff their Chebyshev radius (local frame) exceeds this.
pub const FEAS_TOL: f64 = 1e-10;

/// The Chebyshev centre and radius of the intersection of the slabs of `segs`, or `None` if
/// the intersection is unbounded (all segments parallel).
pub fn chebyshev(segs: &[&Segment]) -> Option<([f64; 2], f64)> {
    // Constraint rows: a·x − s >= b.
    let mut rows: Vec<([f64; 2], f64)> = Vec::with_capacity(2 * segs.len());
    for s in segs {
        rows.push((s.u, s.lo));
        rows.push(([-s.u[0], -s.u[1]], -s.hi));
    }
    let m = rows.len();
    let mut best: Option<([f64; 2], f64)> = None;
    for i in 0..m {
        for j in i + 1..m {
            for k in j + 1..m {
                let Some((x, s)) = vertex(rows[i], rows[j], rows[k]) else {
                    continue;
                };
                let tol = 1e-12 * (1.0 + x[0].abs() + x[1].abs());
                if rows
                    .iter()
                    .all(|&(a, b)| a[0] * x[0] + a[1] * x[1] - s >= b - tol)
                    && best.is_none_or(|(_, bs)| s > bs)
                {
                    best = Some((x, s));
                }
            }
        }
    }
    best
}

/// The point where three constraints `a·x − s = b` are tight (Cramer's rule).
fn vertex(
    r0: ([f64; 2], f64),
    r1: ([f64; 2], f64),
    r2: ([f64; 2], f64),
) -> Option<([f64; 2], f64)> {
    let m = [
        [r0.0[0], r0.0[1], -1.0],
        [r1.0[0], r1.0[1], -1.0],
        [r2.0[0], r2.0[1], -1.0],
    ];
    let rhs = [r0.1, r1.1, r2.1];
    let det3 = |c: [[f64; 3]; 3]| {
        c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1])
            - c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0])
            + c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0])
    };
    let d = det3(m);
    if d.abs() < 1e-14 {
        return None;
    }
    let mut sol = [0.0; 3];
    for (col, out) in sol.iter_mut().enumerate() {
        let mut c = m;
        for r in 0..3 {
            c[r][col] = rhs[r];
        }
        *out = det3(c) / d;
    }
    Some(([sol[0], sol[1]], sol[2]))
}

/// Whether the slabs of a triple meet (torque equilibrium is possible).
pub fn feasible(segs: [&Segment; 3]) -> bool {
    chebyshev(&segs).is_some_and(|(_, s)| s > FEAS_TOL)
}
