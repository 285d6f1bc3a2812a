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
use super::polygon::{dot, Segment};
use super::residual::{candidates, TEST_SLACK};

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

/// The best triple of segments (indices into `segs`) whose slabs share a cell, or `None`.
pub fn best_triple(segs: &[Segment]) -> Option<[usize; 3]> {
    if segs.len() < 3 {
        return None;
    }
    let angles: Vec<f64> = segs.iter().map(|s| s.angle).collect();
    let cand = candidates(&angles);
    if cand.is_empty() {
        return None;
    }
    let mut hps = Vec::with_capacity(2 * segs.len());
    for (i, s) in segs.iter().enumerate() {
        let seg = i as u32;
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
        events: Vec::with_capacity(hps.len()),
        active: ActiveSet::new(&angles),
    };
    for line in &hps {
        walk.run(line, &hps, &angles, &mut best);
        if best.done() {
            break;
        }
    }
    best.triple
}

/// Reusable buffers of one walk along a line.
struct Walk {
    count: Vec<u8>,
    events: Vec<(f64, u32, bool)>,
    active: ActiveSet,
}

impl Walk {
    fn run(&mut self, line: &HalfPlane, hps: &[HalfPlane], angles: &[f64], best: &mut Best<'_>) {
        // Direction of L with angle in [0, π); n is its left normal; p a point on L.
        let mut d = [-line.a[1], line.a[0]];
        if d[1] < 0.0 || (d[1] == 0.0 && d[0] < 0.0) {
            d = [-d[0], -d[1]];
        }
        let n = [-d[1], d[0]];
        let p = [line.a[0] * line.b, line.a[1] * line.b];
        self.count.iter_mut().for_each(|c| *c = 0);
        self.events.clear();
        self.active.clear();
        for (m, h) in hps.iter().enumerate() {
            let ad = dot(h.a, d);
            let g0 = dot(h.a, p) - h.b;
            if ad.abs() <= PARALLEL_TOL {
                let inside = if g0.abs() <= GROUP_TOL {
                    dot(h.a, n) > 0.0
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
                self.events.push((-g0 / ad, m as u32, ad > 0.0));
            }
        }
        for (s, &c) in self.count.iter().enumerate() {
            if c == 2 {
                self.active.insert(angles[s], s as u32);
            }
        }
        self.events.sort_unstable_by(|x, y| x.0.total_cmp(&y.0));
        let mut i = 0;
        while i < self.events.len() {
            let mut j = i + 1;
            while j < self.events.len() && self.events[j].0 - self.events[j - 1].0 <= GROUP_TOL {
                j += 1;
            }
            // Deletions first.
            for &(_, m, entering) in &self.events[i..j] {
                if !entering {
                    let s = hps[m as usize].seg as usize;
                    if self.count[s] == 2 {
                        self.active.remove(angles[s], s as u32);
                    }
                    self.count[s] -= 1;
                }
            }
            for &(_, m, entering) in &self.events[i..j] {
                if entering {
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
