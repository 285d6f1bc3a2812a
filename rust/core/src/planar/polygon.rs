//! The simple polygon P of section 6 and its contact segments.
//!
//! Validation: at least three finite vertices, no zero-length edge, no self-intersection (an
//! O(n) test when the polygon is convex, else a test of the pairs of edges whose bounding boxes
//! overlap, found by sweeping the boxes in x). Either
//! orientation is accepted; each edge gets its inner unit normal q(e) and its slab, the open
//! strip of normal lines through interior points of the edge (section 6). With forbidden
//! regions (6.2 (1)) a contact segment is a sub-segment of an edge, with the edge's normal and
//! the narrower slab of the sub-segment. A sub-segment with `t0 == t1` is a point contact: its
//! "slab" is the normal line through the point (`lo == hi`), which the concurrency point must
//! lie on (within [`LINE_TOL`]).
//!
//! Everything downstream works in a normalised frame: the bounding box centred at the origin,
//! its larger side scaled to 1, so that tolerances are absolute.

use super::residual::angle_of;
use crate::error::invalid;
use crate::Result;

/// Relative length below which an edge counts as zero-length, and the distance below which
/// two polygon edges count as touching.
pub const LENGTH_TOL: f64 = 1e-12;

/// A point contact's normal line passes through x when their distance (local frame) is at most
/// this: concurrency with a point contact is an equality, decided up to the input's rounding.
pub const LINE_TOL: f64 = 1e-9;

/// A sub-segment `[t0, t1]` of edge `edge` (from vertex `edge` to vertex `edge + 1`) on which
/// fingers may be placed (section 6.2 (1)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FeasibleSegment {
    pub edge: usize,
    pub t0: f64,
    pub t1: f64,
}

/// The normalising similarity: `local = (world - origin) / scale`.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    pub origin: [f64; 2],
    pub scale: f64,
}

impl Frame {
    pub fn to_local(&self, p: [f64; 2]) -> [f64; 2] {
        [
            (p[0] - self.origin[0]) / self.scale,
            (p[1] - self.origin[1]) / self.scale,
        ]
    }
    pub fn to_world(&self, p: [f64; 2]) -> [f64; 2] {
        [
            p[0] * self.scale + self.origin[0],
            p[1] * self.scale + self.origin[1],
        ]
    }
}

/// A contact segment in the local frame: the open segment `(a, b)` of polygon edge `edge`.
/// `u` is the unit direction from `a` to `b`; the slab is `lo < u·x < hi`. A point contact has
/// `a == b` and `lo == hi`; its slab is the line `u·x = lo`.
#[derive(Clone, Copy, Debug)]
pub struct Segment {
    pub edge: usize,
    pub a: [f64; 2],
    pub b: [f64; 2],
    pub u: [f64; 2],
    pub normal: [f64; 2],
    pub angle: f64,
    pub lo: f64,
    pub hi: f64,
}

impl Segment {
    /// Whether `x` lies in the open slab with margin `tol` (on the normal line within
    /// [`LINE_TOL`] for a point contact).
    pub fn slab_contains(&self, x: [f64; 2], tol: f64) -> bool {
        let s = dot(self.u, x);
        if self.is_point() {
            return (s - self.lo).abs() <= LINE_TOL;
        }
        s > self.lo + tol && s < self.hi - tol
    }

    /// Whether this is a point contact (`t0 == t1`).
    pub fn is_point(&self) -> bool {
        self.hi == self.lo
    }

    /// The foot of the normal from `x` onto the segment's line.
    pub fn foot(&self, x: [f64; 2]) -> [f64; 2] {
        let s = dot(self.u, [x[0] - self.a[0], x[1] - self.a[1]]);
        [self.a[0] + s * self.u[0], self.a[1] + s * self.u[1]]
    }
}

/// A validated polygon in its local frame.
#[derive(Clone, Debug)]
pub struct Polygon {
    pub frame: Frame,
    /// Local vertices, as given (either orientation).
    pub vertices: Vec<[f64; 2]>,
    /// +1 counter-clockwise, -1 clockwise.
    pub orientation: f64,
    pub convex: bool,
}

#[inline]
pub fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

#[inline]
fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

#[inline]
fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

impl Polygon {
    /// Validates `vertices` (world coordinates) as a simple polygon.
    pub fn new(vertices: &[[f64; 2]]) -> Result<Self> {
        let n = vertices.len();
        if n < 3 {
            return Err(invalid(
                "polygon",
                format!("needs at least 3 vertices, got {n}"),
            ));
        }
        if vertices
            .iter()
            .any(|p| !p[0].is_finite() || !p[1].is_finite())
        {
            return Err(invalid("polygon", "contains NaN or inf"));
        }
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in vertices {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let scale = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        if scale.is_infinite() {
            return Err(invalid(
                "polygon",
                "its extent overflows the float range (coordinates of both signs near 1e308): \
                 scale it down",
            ));
        }
        if scale.is_nan() || scale <= 0.0 {
            return Err(invalid("polygon", "all vertices coincide"));
        }
        let frame = Frame {
            origin: [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0],
            scale,
        };
        let v: Vec<[f64; 2]> = vertices.iter().map(|&p| frame.to_local(p)).collect();
        for i in 0..n {
            let e = sub(v[(i + 1) % n], v[i]);
            if dot(e, e).sqrt() <= LENGTH_TOL {
                return Err(invalid(
                    "polygon",
                    format!(
                        "edge {i} has zero length (vertices {i} and {} coincide)",
                        (i + 1) % n
                    ),
                ));
            }
        }
        let area2: f64 = (0..n).map(|i| cross(v[i], v[(i + 1) % n])).sum();
        if area2.abs() <= LENGTH_TOL {
            // A symmetric bow-tie's lobes cancel: that it is not simple says why.
            let why = match check_simple(&v) {
                Err(crate::Error::InvalidInput { reason, .. }) => format!(" and {reason}"),
                _ => String::new(),
            };
            return Err(invalid("polygon", format!("has zero area{why}")));
        }
        let orientation = area2.signum();
        let convex = is_convex(&v, orientation);
        if !convex {
            check_simple(&v)?;
        }
        Ok(Self {
            frame,
            vertices: v,
            orientation,
            convex,
        })
    }

    /// The number of edges.
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Whether the polygon has no edges (never true for a validated polygon).
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// The contact segment of `[t0, t1]` on edge `edge`.
    pub fn segment(&self, edge: usize, t0: f64, t1: f64) -> Segment {
        let n = self.len();
        let p = self.vertices[edge];
        let q = self.vertices[(edge + 1) % n];
        let e = sub(q, p);
        let len = dot(e, e).sqrt();
        let u = [e[0] / len, e[1] / len];
        let normal = if self.orientation > 0.0 {
            [-u[1], u[0]]
        } else {
            [u[1], -u[0]]
        };
        let a = [p[0] + t0 * e[0], p[1] + t0 * e[1]];
        let b = [p[0] + t1 * e[0], p[1] + t1 * e[1]];
        Segment {
            edge,
            a,
            b,
            u,
            normal,
            angle: angle_of(normal),
            lo: dot(u, a),
            hi: dot(u, b),
        }
    }

    /// The contact segments: every edge, or the feasible sub-segments (validated).
    pub fn segments(&self, feasible: Option<&[FeasibleSegment]>) -> Result<Vec<Segment>> {
        let n = self.len();
        match feasible {
            None => Ok((0..n).map(|e| self.segment(e, 0.0, 1.0)).collect()),
            Some(list) => {
                let mut out = Vec::with_capacity(list.len());
                for (k, f) in list.iter().enumerate() {
                    if f.edge >= n {
                        return Err(invalid(
                            "feasible",
                            format!("entry {k}: edge {} out of range 0..{n}", f.edge),
                        ));
                    }
                    if !(f.t0.is_finite()
                        && f.t1.is_finite()
                        && 0.0 <= f.t0
                        && f.t0 <= f.t1
                        && f.t1 <= 1.0)
                    {
                        return Err(invalid(
                            "feasible",
                            format!(
                                "entry {k}: need 0 <= t0 <= t1 <= 1, got ({}, {})",
                                f.t0, f.t1
                            ),
                        ));
                    }
                    let mut s = self.segment(f.edge, f.t0, f.t1);
                    if s.hi - s.lo <= LENGTH_TOL {
                        // A point contact (or a sub-segment shorter than rounding): exactly one.
                        s.b = s.a;
                        s.hi = s.lo;
                    }
                    out.push(s);
                }
                Ok(out)
            }
        }
    }
}

/// O(n): every turn has the orientation's sign (collinear splits allowed, reversals not) and the
/// boundary turns exactly once.
fn is_convex(v: &[[f64; 2]], orientation: f64) -> bool {
    let n = v.len();
    let mut turning = 0.0;
    for i in 0..n {
        let e0 = sub(v[(i + 1) % n], v[i]);
        let e1 = sub(v[(i + 2) % n], v[(i + 1) % n]);
        let c = cross(e0, e1) * orientation;
        let d = dot(e0, e1);
        let scale = dot(e0, e0).sqrt() * dot(e1, e1).sqrt();
        if c < -LENGTH_TOL * scale || (c <= LENGTH_TOL * scale && d <= 0.0) {
            return false;
        }
        turning += c.atan2(d);
    }
    (turning - std::f64::consts::TAU).abs() < 1e-6
}

/// Whether closed segments `p0p1` and `q0q1` intersect (touching within `LENGTH_TOL` counts).
fn segments_meet(p0: [f64; 2], p1: [f64; 2], q0: [f64; 2], q1: [f64; 2]) -> bool {
    let d1 = cross(sub(p1, p0), sub(q0, p0));
    let d2 = cross(sub(p1, p0), sub(q1, p0));
    let d3 = cross(sub(q1, q0), sub(p0, q0));
    let d4 = cross(sub(q1, q0), sub(p1, q0));
    let lp = dot(sub(p1, p0), sub(p1, p0)).sqrt();
    let lq = dot(sub(q1, q0), sub(q1, q0)).sqrt();
    let (tp, tq) = (LENGTH_TOL * lp, LENGTH_TOL * lq);
    if ((d1 > tp && d2 < -tp) || (d1 < -tp && d2 > tp))
        && ((d3 > tq && d4 < -tq) || (d3 < -tq && d4 > tq))
    {
        return true;
    }
    let on = |a: [f64; 2], b: [f64; 2], x: [f64; 2], d: f64, t: f64| {
        if d.abs() > t {
            return false;
        }
        let ab = sub(b, a);
        let s = dot(sub(x, a), ab) / dot(ab, ab);
        (-LENGTH_TOL..=1.0 + LENGTH_TOL).contains(&s)
    };
    on(p0, p1, q0, d1, tp)
        || on(p0, p1, q1, d2, tp)
        || on(q0, q1, p0, d3, tq)
        || on(q0, q1, p1, d4, tq)
}

/// No two non-adjacent edges meet, and adjacent edges do not fold back on each other. The pairs
/// are pruned by their bounding boxes (padded by `BOX_PAD`, far above the touching tolerance)
/// swept in x: O(n log n) plus the overlapping pairs, which is O(n) for polygons of short
/// edges and O(n²) at worst. Reports the first offending pair in (i, j) order.
fn check_simple(v: &[[f64; 2]]) -> Result<()> {
    const BOX_PAD: f64 = 1e-9;
    let n = v.len();
    for i in 0..n {
        let (a0, a1) = (v[i], v[(i + 1) % n]);
        // Adjacent edge i+1: only the shared vertex, unless it folds back.
        let a2 = v[(i + 2) % n];
        let (e0, e1) = (sub(a1, a0), sub(a2, a1));
        let scale = dot(e0, e0).sqrt() * dot(e1, e1).sqrt();
        if cross(e0, e1).abs() <= LENGTH_TOL * scale && dot(e0, e1) < 0.0 {
            return Err(invalid(
                "polygon",
                format!("is not simple: edges {i} and {} overlap", (i + 1) % n),
            ));
        }
    }
    let boxes: Vec<([f64; 2], [f64; 2])> = (0..n)
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % n]);
            (
                [a[0].min(b[0]) - BOX_PAD, a[1].min(b[1]) - BOX_PAD],
                [a[0].max(b[0]) + BOX_PAD, a[1].max(b[1]) + BOX_PAD],
            )
        })
        .collect();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| boxes[a].0[0].total_cmp(&boxes[b].0[0]));
    let mut first: Option<(usize, usize)> = None;
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if boxes[j].0[0] > boxes[i].1[0] {
                break;
            }
            if boxes[j].0[1] > boxes[i].1[1] || boxes[i].0[1] > boxes[j].1[1] {
                continue;
            }
            let (p, q) = (i.min(j), i.max(j));
            let adjacent = q == p + 1 || (p == 0 && q == n - 1);
            if !adjacent
                && first.is_none_or(|f| (p, q) < f)
                && segments_meet(v[p], v[(p + 1) % n], v[q], v[(q + 1) % n])
            {
                first = Some((p, q));
            }
        }
    }
    match first {
        Some((i, j)) => Err(invalid(
            "polygon",
            format!("is not simple: edges {i} and {j} intersect"),
        )),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_polygons() {
        assert!(Polygon::new(&[[0.0, 0.0], [1.0, 0.0]]).is_err());
        assert!(Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]]).is_err());
        let bowtie = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
        let e = Polygon::new(&bowtie).unwrap_err().to_string();
        assert!(e.starts_with("polygon:"), "{e}");
        assert!(Polygon::new(&[[0.0, 0.0], [f64::NAN, 0.0], [0.0, 1.0]]).is_err());
        assert!(Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).is_err());
    }

    #[test]
    fn orientation_and_normals() {
        let sq = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        for pts in [sq.to_vec(), sq.iter().rev().copied().collect()] {
            let p = Polygon::new(&pts).unwrap();
            assert!(p.convex);
            for s in p.segments(None).unwrap() {
                let mid = [(s.a[0] + s.b[0]) / 2.0, (s.a[1] + s.b[1]) / 2.0];
                // The inner normal points to the centre (the origin of the local frame).
                assert!(dot(s.normal, [-mid[0], -mid[1]]) > 0.0);
            }
        }
    }

    /// The O(n²) test of every pair of non-adjacent edges, the reference for `check_simple`.
    fn every_pair_meets(v: &[[f64; 2]]) -> Option<(usize, usize)> {
        let n = v.len();
        for i in 0..n {
            for j in i + 2..n {
                if !(i == 0 && j == n - 1)
                    && segments_meet(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n])
                {
                    return Some((i, j));
                }
            }
        }
        None
    }

    #[test]
    fn box_pruned_simplicity_equals_every_pair() {
        let mut rng = crate::lp::SplitMix::new(17);
        let mut rejected = 0;
        for trial in 0..400 {
            let n = 4 + trial % 40;
            // Star-shaped (simple) polygons, some with vertices swapped (self-intersecting) and
            // some snapped to a coarse grid (touching vertices and collinear edges).
            let mut v: Vec<[f64; 2]> = (0..n)
                .map(|i| {
                    let t = std::f64::consts::TAU * i as f64 / n as f64;
                    let r = 0.3 + 0.7 * rng.unit();
                    [r * t.cos(), r * t.sin()]
                })
                .collect();
            if trial % 3 == 1 {
                let (a, b) = (rng.below(n), rng.below(n));
                v.swap(a, b);
            }
            if trial % 5 == 2 {
                v.iter_mut()
                    .for_each(|p| *p = [(p[0] * 4.0).round() / 4.0, (p[1] * 4.0).round() / 4.0]);
            }
            let want = every_pair_meets(&v);
            let got = check_simple(&v);
            // Folded adjacent edges are reported before any crossing; skip those inputs.
            if got
                .as_ref()
                .is_err_and(|e| e.to_string().contains("overlap"))
            {
                continue;
            }
            match want {
                Some((i, j)) => {
                    rejected += 1;
                    let msg = got.unwrap_err().to_string();
                    assert!(
                        msg.contains(&format!("edges {i} and {j} intersect")),
                        "{msg}"
                    );
                }
                None => assert!(got.is_ok(), "{v:?}"),
            }
        }
        assert!(rejected > 50, "{rejected}");
    }

    #[test]
    fn nonconvex_simple_is_accepted() {
        let l = crate::planar::L_SHAPE;
        let p = Polygon::new(&l).unwrap();
        assert!(!p.convex);
    }
}
