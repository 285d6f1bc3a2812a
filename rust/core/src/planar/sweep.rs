//! The arrangement sweep of Theorem 6.8 (section 6.1), O(n² log n).
//!
//! **Cells.** A normal q(e) is active in a cell iff the cell lies in slab(e), the intersection
//! of two open half-planes bounded by the normal lines at the ends of e. Only these 2n lines
//! change active sets; the paper's third line per edge (the line containing the edge) never
//! does, so the arrangement here has the 2n slab lines.
//!
//! **Traversal.** Every cell with a positive residual radius is bounded (an unbounded cell
//! contains a ray, so all its slabs are parallel to it and its normals are ±one direction).
//! Orient each line L with direction angle in [0, π); every bounded cell has an edge on some
//! line L with the cell on L's left. So walking along every line L, on its left side, from
//! t = −∞ to +∞ visits every bounded cell: the walk starts in an unbounded cell (residual
//! radius 0, active set computed directly in O(n)) and crosses the other lines at their
//! intersection parameters, each crossing adding or deleting one normal. Degeneracy by design:
//! crossings closer than `GROUP_TOL` form one event (many lines through one point, coincident
//! lines of opposite edges of a rectangle, split collinear edges); within an event all
//! deletions are done before the insertions, one update at a time (the paper's discipline), so
//! every intermediate active set is a subset of the next cell's. Lines parallel to L (within
//! `PARALLEL_TOL`) never cross it; coincident ones (within `GROUP_TOL`) are decided by the side.
//!
//! **Point contacts** (`feasible=` entries with `t0 == t1`) have a line for a slab. They take
//! no part in the walks above (no open cell lies on a line); each gets its own walk along its
//! line, where it is always active: the open intervals between crossings get the open slabs
//! holding them, and a crossing with another point contact's line makes that one active at the
//! crossing point alone, with every point contact whose line passes within [`LINE_TOL`] of it
//! (inserted, tested, removed, between the event's deletions and insertions: concurrency with
//! point contacts decided as by the other methods). Lines that coincide with the walked one are
//! active all along.
//!
//! **Best radius so far.** The possible optimal values are the pair separations (sorted once,
//! [`super::residual::candidates`]); the sweep keeps the index of the best one reached. On each
//! insertion of q it tests the next candidates in increasing radius with the leftmost/
//! rightmost-partner test ([`super::active::ActiveSet::partners`]) until one fails. A deletion
//! never raises the radius, so it needs no test. Each failing test is charged to an insertion
//! and each successful one to a distinct candidate: O(n² log n) in all, as in the paper.
//!
//! Cost: 2n walks × (2n crossings sorted + tree updates) = O(n² log n); memory O(n²) for the
//! candidate values (as in the paper's proof).

use super::active::ActiveSet;
use super::polygon::{dot, Segment, LINE_TOL};
use super::residual::{candidates, TEST_SLACK};
use crate::error::Result;

/// Two crossings along a line closer than this (local frame) are one event.
pub const GROUP_TOL: f64 = 1e-10;
/// A line whose unit normal has a component below this along L is parallel to L.
pub const PARALLEL_TOL: f64 = 1e-12;

/// An open half-plane `a·x > b` bounding the slab of segment `seg`.
#[derive(Clone, Copy)]
struct HalfPlane {
    a: [f64; 2],
    b: f64,
    seg: u32,
}

/// The global best: index of the next candidate value to test and the best triple found.
struct Best<'a> {
    cand: &'a [f64],
    next: usize,
    triple: Option<[usize; 3]>,
}

impl Best<'_> {
    /// Tests candidates after an insertion of `q` (angle `theta`) into `active`.
    fn improve(&mut self, active: &ActiveSet, q: u32, theta: f64) {
        while self.next < self.cand.len() {
            match active.partners(theta, self.cand[self.next] + TEST_SLACK) {
                Some((a, b)) => {
                    self.triple = Some([q as usize, a as usize, b as usize]);
                    self.next += 1;
                }
                None => break,
            }
        }
    }

    fn done(&self) -> bool {
        self.next >= self.cand.len()
    }
}

/// The best triple of segments (indices into `segs`) whose slabs share a cell, or `None`; an
/// error only when interrupted ([`crate::interrupt`]).
pub fn best_triple(segs: &[Segment]) -> Result<Option<[usize; 3]>> {
    if segs.len() < 3 {
        return Ok(None);
    }
    let angles: Vec<f64> = segs.iter().map(|s| s.angle).collect();
    let cand = candidates(&angles)?;
    if cand.is_empty() {
        return Ok(None);
    }
    let mut hps = Vec::with_capacity(2 * segs.len());
    let mut point_lines = Vec::new();
    for (i, s) in segs.iter().enumerate() {
        let seg = i as u32;
        if s.is_point() {
            point_lines.push(HalfPlane {
                a: s.u,
                b: s.lo,
                seg,
            });
            continue;
        }
        hps.push(HalfPlane {
            a: s.u,
            b: s.lo,
            seg,
        });
        hps.push(HalfPlane {
            a: [-s.u[0], -s.u[1]],
            b: -s.hi,
            seg,
        });
    }
    let mut best = Best {
        cand: &cand,
        next: 0,
        triple: None,
    };
    let mut walk = Walk {
        count: vec![0u8; segs.len()],
        events: Vec::with_capacity(hps.len() + point_lines.len()),
        active: ActiveSet::new(&angles),
    };
    for line in &hps {
        if best.done() {
            break;
        }
        crate::interrupt::poll()?;
        walk.run(line, &hps, &angles, &mut best);
    }
    for line in &point_lines {
        if best.done() {
            break;
        }
        crate::interrupt::poll()?;
        walk.run_on_point_line(line, &hps, &point_lines, &angles, &mut best);
    }
    Ok(best.triple)
}

/// What a crossing along the walked line does to a segment's activity.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Crossing {
    /// Into one of the segment's two half-planes.
    Enter,
    /// Out of one of them.
    Leave,
    /// A point contact's normal line, or one within [`LINE_TOL`] of another's crossing:
    /// active at the crossing point only.
    Instant,
}

/// Reusable buffers of one walk along a line.
struct Walk {
    /// Per segment, the half-planes of its slab holding the walk (a point contact's: 1 while
    /// it is active at a crossing).
    count: Vec<u8>,
    events: Vec<(f64, u32, Crossing)>,
    active: ActiveSet,
}

/// The walked line `a·x = b` as a direction with angle in [0, π), its left normal and a point.
fn frame_of(line: &HalfPlane) -> ([f64; 2], [f64; 2], [f64; 2]) {
    let mut d = [-line.a[1], line.a[0]];
    if d[1] < 0.0 || (d[1] == 0.0 && d[0] < 0.0) {
        d = [-d[0], -d[1]];
    }
    (d, [-d[1], d[0]], [line.a[0] * line.b, line.a[1] * line.b])
}

impl Walk {
    /// The bounded cells on the left of `line`, a boundary line of an open slab.
    fn run(&mut self, line: &HalfPlane, hps: &[HalfPlane], angles: &[f64], best: &mut Best<'_>) {
        let (d, n, p) = frame_of(line);
        self.reset();
        // On the boundary of a parallel half-plane, the cells on the left decide.
        self.crossings(hps, d, p, |h| dot(h.a, n) > 0.0);
        self.activate_counted(angles);
        self.sweep(hps, angles, best);
    }

    /// The cells on the normal line of a point contact (section 6.2 (1) with `t0 == t1`): the
    /// open intervals between crossings, where the point contact is active with the open slabs
    /// containing them, and the crossings with other point contacts' lines, where those are
    /// active too. Open slabs whose boundary is this line never contain it.
    fn run_on_point_line(
        &mut self,
        line: &HalfPlane,
        hps: &[HalfPlane],
        point_lines: &[HalfPlane],
        angles: &[f64],
        best: &mut Best<'_>,
    ) {
        let (d, _, p) = frame_of(line);
        self.reset();
        self.crossings(hps, d, p, |_| false);
        self.activate_counted(angles);
        let own = line.seg as usize;
        self.active.insert(angles[own], line.seg);
        let others = || point_lines.iter().filter(|q| q.seg != line.seg);
        for q in others() {
            let ad = dot(q.a, d);
            let g0 = dot(q.a, p) - q.b;
            if ad.abs() > PARALLEL_TOL {
                // Where q's line crosses, with the point contacts whose lines pass within
                // LINE_TOL of that crossing: concurrency with point contacts as the other
                // methods decide it (c where two lines cross, the others within LINE_TOL).
                let t = -g0 / ad;
                let x = [p[0] + t * d[0], p[1] + t * d[1]];
                for r in others().filter(|r| (dot(r.a, x) - r.b).abs() <= LINE_TOL) {
                    self.events.push((t, r.seg, Crossing::Instant));
                }
            } else if g0.abs() <= GROUP_TOL {
                // The same normal line: active all along.
                self.active.insert(angles[q.seg as usize], q.seg);
            }
        }
        self.sweep(hps, angles, best);
    }

    fn reset(&mut self) {
        self.count.iter_mut().for_each(|c| *c = 0);
        self.events.clear();
        self.active.clear();
    }

    /// Counts, for t → −∞ along `p + t d`, the half-planes of `hps` holding the walk, and
    /// queues the crossings; `on_boundary` decides a parallel half-plane whose boundary is
    /// the walked line.
    fn crossings(
        &mut self,
        hps: &[HalfPlane],
        d: [f64; 2],
        p: [f64; 2],
        on_boundary: impl Fn(&HalfPlane) -> bool,
    ) {
        for (m, h) in hps.iter().enumerate() {
            let ad = dot(h.a, d);
            let g0 = dot(h.a, p) - h.b;
            if ad.abs() <= PARALLEL_TOL {
                let inside = if g0.abs() <= GROUP_TOL {
                    on_boundary(h)
                } else {
                    g0 > 0.0
                };
                if inside {
                    self.count[h.seg as usize] += 1;
                }
            } else {
                // Inside at t → −∞ iff a·d < 0; the crossing toggles it.
                if ad < 0.0 {
                    self.count[h.seg as usize] += 1;
                }
                let kind = if ad > 0.0 {
                    Crossing::Enter
                } else {
                    Crossing::Leave
                };
                self.events.push((-g0 / ad, m as u32, kind));
            }
        }
    }

    /// Activates every segment inside both of its half-planes.
    fn activate_counted(&mut self, angles: &[f64]) {
        for (s, &c) in self.count.iter().enumerate() {
            if c == 2 {
                self.active.insert(angles[s], s as u32);
            }
        }
    }

    /// Processes the crossings in order. Within one event (crossings closer than `GROUP_TOL`)
    /// deletions come first, then the point contacts active at the crossing point alone
    /// (inserted, tested, removed), then the insertions: every intermediate active set is that
    /// of a cell.
    fn sweep(&mut self, hps: &[HalfPlane], angles: &[f64], best: &mut Best<'_>) {
        self.events.sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
        let mut i = 0;
        while i < self.events.len() {
            let mut j = i + 1;
            while j < self.events.len() && self.events[j].0 - self.events[j - 1].0 <= GROUP_TOL {
                j += 1;
            }
            for &(_, m, kind) in &self.events[i..j] {
                if kind == Crossing::Leave {
                    let s = hps[m as usize].seg as usize;
                    if self.count[s] == 2 {
                        self.active.remove(angles[s], s as u32);
                    }
                    self.count[s] -= 1;
                }
            }
            // A point contact can come with several crossings of one event: it is active
            // once (its count marks it).
            for &(_, s, kind) in &self.events[i..j] {
                if kind == Crossing::Instant && self.count[s as usize] == 0 {
                    self.count[s as usize] = 1;
                    self.active.insert(angles[s as usize], s);
                    best.improve(&self.active, s, angles[s as usize]);
                }
            }
            for &(_, s, kind) in &self.events[i..j] {
                if kind == Crossing::Instant && self.count[s as usize] == 1 {
                    self.count[s as usize] = 0;
                    self.active.remove(angles[s as usize], s);
                }
            }
            for &(_, m, kind) in &self.events[i..j] {
                if kind == Crossing::Enter {
                    let s = hps[m as usize].seg as usize;
                    self.count[s] += 1;
                    if self.count[s] == 2 {
                        self.active.insert(angles[s], s as u32);
                        best.improve(&self.active, s as u32, angles[s]);
                    }
                }
            }
            i = j;
        }
    }
}
