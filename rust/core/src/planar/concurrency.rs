//! Torque equilibrium (section 6): the three normal lines must be concurrent at a point c lying
//! in the three slabs, `slab(e_i) ∩ slab(e_j) ∩ slab(e_k) ≠ ∅`; the contacts are the feet of the
//! normals from c.
//!
//! The returned c is the Chebyshev centre of the (bounded, convex) intersection of the slabs:
//! the point farthest from every slab boundary, found as the best vertex of the 3-variable LP
//! `max s : u·x − s >= lo, −u·x − s >= −hi` (6 constraints, 20 candidate vertices). Its margin
//! `s` is the distance from each contact to the ends of its segment; the triple counts as
//! feasible iff `s > FEAS_TOL` (the slabs are open).
//!
//! Point contacts (`feasible=` entries with `t0 == t1`) turn their slab into the normal line
//! through the point: with one, c maximises the margin along that line (a 1-D LP over the other
//! slabs' margins); with two or more, c is where two of the lines cross and every other line
//! must pass within [`LINE_TOL`] of it.

use super::polygon::{dot, Segment, LINE_TOL};

/// A triple of slabs meets iff their Chebyshev radius (local frame) exceeds this.
pub const FEAS_TOL: f64 = 1e-10;

/// The Chebyshev centre and radius of the intersection of the slabs of `segs`, or `None` if
/// the intersection is unbounded (all segments parallel) or the point contacts' lines miss
/// each other. With point contacts the radius is the margin in the open slabs only (∞ when
/// every segment is a point contact), negative when c misses a point contact's line.
pub fn chebyshev(segs: &[&Segment]) -> Option<([f64; 2], f64)> {
    if !segs.iter().any(|s| s.is_point()) {
        return open_chebyshev(segs);
    }
    let (points, open): (Vec<&Segment>, Vec<&Segment>) = segs.iter().partition(|s| s.is_point());
    match points.len() {
        1 => Some(on_line(points[0], &open)),
        _ => through_points(&points, &open),
    }
}

/// The margin of `x` in the open slabs (∞ without any).
fn margin(x: [f64; 2], open: &[&Segment]) -> f64 {
    open.iter()
        .map(|s| {
            let v = dot(s.u, x);
            (v - s.lo).min(s.hi - v)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The point of the point contact's normal line with the largest margin in the open slabs.
/// Along `x(t) = a + t n` each margin is the minimum of linear functions of t; the maximum of
/// their minimum is where two of them cross (or anywhere, if none has a slope: then t = 0).
fn on_line(point: &Segment, open: &[&Segment]) -> ([f64; 2], f64) {
    let (a, n) = (point.a, point.normal);
    let at = |t: f64| [a[0] + t * n[0], a[1] + t * n[1]];
    // f(t) = slope·t + value for each slab side: u·x(t) − lo and hi − u·x(t).
    let mut lines: Vec<(f64, f64)> = Vec::with_capacity(2 * open.len());
    for s in open {
        let (slope, value) = (dot(s.u, n), dot(s.u, a));
        lines.push((slope, value - s.lo));
        lines.push((-slope, s.hi - value));
    }
    let mut best = (at(0.0), margin(at(0.0), open));
    for (i, &(p, q)) in lines.iter().enumerate() {
        for &(r, w) in &lines[i + 1..] {
            if (p - r).abs() > 1e-14 {
                let x = at((w - q) / (p - r));
                let m = margin(x, open);
                if m > best.1 {
                    best = (x, m);
                }
            }
        }
    }
    best
}

/// The crossing of two non-parallel point-contact lines that every other point-contact line
/// passes within [`LINE_TOL`] of, with its margin in the open slabs (the best such crossing),
/// or minus the least distance of a crossing to its farthest other line when none does. Every
/// pair's crossing is tried, as the arrangement sweep meets each as an event: with the first
/// pair's alone, three lines 9e-10 of the size from concurrent were feasible there and not
/// here (the third line's distance from one crossing is the first's from another over the
/// sine of their angle). Coincident lines only: as [`on_line`]; parallel distinct ones:
/// `None`.
fn through_points(points: &[&Segment], open: &[&Segment]) -> Option<([f64; 2], f64)> {
    let cross = |p: &Segment, q: &Segment| p.u[0] * q.u[1] - p.u[1] * q.u[0];
    let mut concurrent: Option<([f64; 2], f64)> = None;
    let mut nearest: Option<([f64; 2], f64)> = None;
    for (i, p) in points.iter().enumerate() {
        for q in &points[i + 1..] {
            let det = cross(p, q);
            if det.abs() <= 1e-12 {
                continue;
            }
            let x = [
                (p.lo * q.u[1] - q.lo * p.u[1]) / det,
                (p.u[0] * q.lo - q.u[0] * p.lo) / det,
            ];
            let miss = points
                .iter()
                .map(|r| (dot(r.u, x) - r.lo).abs())
                .fold(0.0, f64::max);
            if miss <= LINE_TOL {
                let m = margin(x, open);
                if concurrent.is_none_or(|(_, best)| m > best) {
                    concurrent = Some((x, m));
                }
            } else if nearest.is_none_or(|(_, least)| miss < least) {
                nearest = Some((x, miss));
            }
        }
    }
    if concurrent.is_some() {
        return concurrent;
    }
    if let Some((x, miss)) = nearest {
        return Some((x, -miss));
    }
    let first = points[0];
    let same = points[1..]
        .iter()
        .all(|q| (dot(q.u, first.a) - q.lo).abs() <= LINE_TOL);
    same.then(|| on_line(first, open))
}

/// [`chebyshev`] when every segment is open: the best vertex of the 3-variable LP.
fn open_chebyshev(segs: &[&Segment]) -> Option<([f64; 2], f64)> {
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
