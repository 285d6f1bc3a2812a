//! The active set of a cell (section 6.1): the normals q(e) of the slabs containing the cell,
//! kept in angular order. The paper uses a balanced search tree; here the universe of normals
//! is known before the sweep, so the set is a bitset over their angular ranks (insertion and
//! deletion O(1), an order query O(n/64) words at worst, skipped 64 words at a time by a
//! summary level) — the same order queries as the tree, several times cheaper per event.
//!
//! [`ActiveSet::partners`] is the O(log n) test of Figure 6: with respect to the circle
//! C(rho_k), rho_k = cos(delta/2), two normals are mutually visible iff their angular
//! separation is at most delta. The newly inserted q has a triangle of residual radius
//! at least rho_k iff its leftmost partner LP(q) (the farthest visible normal
//! counter-clockwise) and its rightmost partner RP(q) (the farthest clockwise) exist and are
//! mutually visible.

use std::f64::consts::TAU;

use super::residual::ccw;

/// Normals in angular order; angles are in `[0, 2π)`.
#[derive(Debug, Default)]
pub struct ActiveSet {
    /// The universe's angles in increasing order (ties by segment), and rank ↔ segment.
    sorted: Vec<f64>,
    seg_of: Vec<u32>,
    rank_of: Vec<u32>,
    words: Vec<u64>,
    /// Bit w set iff `words[w] != 0`.
    summary: Vec<u64>,
    len: usize,
}

impl ActiveSet {
    /// An empty set over the normals `angles[seg]` of every segment.
    pub fn new(angles: &[f64]) -> Self {
        let mut seg_of: Vec<u32> = (0..angles.len() as u32).collect();
        seg_of.sort_by(|&a, &b| {
            angles[a as usize]
                .total_cmp(&angles[b as usize])
                .then(a.cmp(&b))
        });
        let mut rank_of = vec![0u32; angles.len()];
        for (r, &s) in seg_of.iter().enumerate() {
            rank_of[s as usize] = r as u32;
        }
        let words = angles.len().div_ceil(64);
        ActiveSet {
            sorted: seg_of.iter().map(|&s| angles[s as usize] + 0.0).collect(),
            seg_of,
            rank_of,
            words: vec![0; words],
            summary: vec![0; words.div_ceil(64)],
            len: 0,
        }
    }

    /// Adds segment `seg` (whose normal has angle `_angle`, fixed by [`ActiveSet::new`]).
    pub fn insert(&mut self, _angle: f64, seg: u32) {
        let r = self.rank_of[seg as usize] as usize;
        let (w, b) = (r / 64, r % 64);
        if self.words[w] >> b & 1 == 0 {
            self.words[w] |= 1 << b;
            self.summary[w / 64] |= 1 << (w % 64);
            self.len += 1;
        }
    }

    pub fn remove(&mut self, _angle: f64, seg: u32) {
        let r = self.rank_of[seg as usize] as usize;
        let (w, b) = (r / 64, r % 64);
        if self.words[w] >> b & 1 == 1 {
            self.words[w] &= !(1 << b);
            if self.words[w] == 0 {
                self.summary[w / 64] &= !(1 << (w % 64));
            }
            self.len -= 1;
        }
    }

    pub fn clear(&mut self) {
        self.words.iter_mut().for_each(|w| *w = 0);
        self.summary.iter_mut().for_each(|w| *w = 0);
        self.len = 0;
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The first rank whose angle is above `x` (`strict`) or at least `x`.
    fn rank_after(&self, x: f64, strict: bool) -> usize {
        if strict {
            self.sorted.partition_point(|&a| a <= x)
        } else {
            self.sorted.partition_point(|&a| a < x)
        }
    }

    /// The smallest member rank in `lo..hi`.
    fn first_in(&self, lo: usize, hi: usize) -> Option<usize> {
        if lo >= hi {
            return None;
        }
        let last = (hi - 1) / 64;
        let mut w = lo / 64;
        let mut bits = self.words[w] & (!0u64 << (lo % 64));
        loop {
            if bits != 0 {
                let r = w * 64 + bits.trailing_zeros() as usize;
                return (r < hi).then_some(r);
            }
            w = self.next_word(w + 1)?;
            if w > last {
                return None;
            }
            bits = self.words[w];
        }
    }

    /// The largest member rank in `lo..hi`.
    fn last_in(&self, lo: usize, hi: usize) -> Option<usize> {
        if lo >= hi {
            return None;
        }
        let first = lo / 64;
        let mut w = (hi - 1) / 64;
        let mut bits = self.words[w] & (!0u64 >> (63 - (hi - 1) % 64));
        loop {
            if bits != 0 {
                let r = w * 64 + 63 - bits.leading_zeros() as usize;
                return (r >= lo).then_some(r);
            }
            if w == 0 {
                return None;
            }
            w = self.prev_word(w - 1)?;
            if w < first {
                return None;
            }
            bits = self.words[w];
        }
    }

    /// The first non-empty word at or after `from`.
    fn next_word(&self, from: usize) -> Option<usize> {
        let mut s = from / 64;
        let mut m = *self.summary.get(s)? & (!0u64 << (from % 64));
        loop {
            if m != 0 {
                return Some(s * 64 + m.trailing_zeros() as usize);
            }
            s += 1;
            m = *self.summary.get(s)?;
        }
    }

    /// The last non-empty word at or before `from`.
    fn prev_word(&self, from: usize) -> Option<usize> {
        let mut s = from / 64;
        let mut m = self.summary[s] & (!0u64 >> (63 - from % 64));
        loop {
            if m != 0 {
                return Some(s * 64 + 63 - m.leading_zeros() as usize);
            }
            s = s.checked_sub(1)?;
            m = self.summary[s];
        }
    }

    fn key(&self, r: usize) -> (f64, u32) {
        (self.sorted[r], self.seg_of[r])
    }

    /// The farthest normal at counter-clockwise angle in `(0, d]` from `theta` (d < π).
    fn leftmost_partner(&self, theta: f64, d: f64) -> Option<(f64, u32)> {
        let n = self.sorted.len();
        let after = self.rank_after(theta, true);
        let hi = theta + d;
        let r = if hi < TAU {
            self.last_in(after, self.rank_after(hi, true))
        } else {
            let hi2 = (hi - TAU).max(0.0);
            self.last_in(0, self.rank_after(hi2, true))
                .or_else(|| self.last_in(after, n))
        };
        r.map(|r| self.key(r))
    }

    /// The farthest normal at clockwise angle in `(0, d]` from `theta` (d < π).
    fn rightmost_partner(&self, theta: f64, d: f64) -> Option<(f64, u32)> {
        let n = self.sorted.len();
        let below = self.rank_after(theta, false);
        let lo = theta - d;
        let r = if lo >= 0.0 {
            self.first_in(self.rank_after(lo, false), below)
        } else {
            self.first_in(self.rank_after(lo + TAU, false), n)
                .or_else(|| self.first_in(0, below))
        };
        r.map(|r| self.key(r))
    }

    /// Two active normals forming with the normal at `theta` a triangle whose arcs are all at
    /// most `d` (< π), or `None`: the leftmost/rightmost-partner test.
    pub fn partners(&self, theta: f64, d: f64) -> Option<(u32, u32)> {
        let (la, ls) = self.leftmost_partner(theta, d)?;
        let (ra, rs) = self.rightmost_partner(theta, d)?;
        if ccw(theta, la) <= d && ccw(ra, theta) <= d && ccw(la, ra) <= d {
            Some((ls, rs))
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn partners_wrap_around() {
        let angles = [0.1, 2.2, 4.3, 6.2];
        let mut s = ActiveSet::new(&angles);
        for (i, a) in angles.iter().enumerate() {
            s.insert(*a, i as u32);
        }
        // From 0.1: LP = 2.2 (within 2.2), RP = 4.3 (cw 1.8+...); 2.2 -> 4.3 = 2.1.
        assert_eq!(s.partners(0.1, 2.2), Some((1, 2)));
        assert_eq!(s.partners(0.1, 2.0), None);
        // From 6.2: ccw to 2.2 is 2.28, cw to 4.3 is 1.9.
        assert!(s.partners(6.2, 2.3).is_some());
        assert!(s.partners(6.2, 2.0).is_none());
        assert!(s.partners(6.2, PI - 1e-9).is_some());
    }

    /// The partners by scanning every member: the farthest ccw within (0, d], the farthest
    /// cw within (0, d], ties by (angle, segment) as the ordered set breaks them.
    type Partners = (Option<(f64, u32)>, Option<(f64, u32)>);

    fn scan(members: &[(f64, u32)], theta: f64, d: f64) -> Partners {
        let cmp = |a: &(f64, u32), b: &(f64, u32)| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1));
        let hi = theta + d;
        let left: Vec<(f64, u32)> = if hi < TAU {
            members
                .iter()
                .copied()
                .filter(|m| m.0 > theta && m.0 <= hi)
                .collect()
        } else {
            let low: Vec<_> = members
                .iter()
                .copied()
                .filter(|m| m.0 <= (hi - TAU).max(0.0))
                .collect();
            if low.is_empty() {
                members.iter().copied().filter(|m| m.0 > theta).collect()
            } else {
                low
            }
        };
        let lo = theta - d;
        let right: Vec<(f64, u32)> = if lo >= 0.0 {
            members
                .iter()
                .copied()
                .filter(|m| m.0 >= lo && m.0 < theta)
                .collect()
        } else {
            let up: Vec<_> = members
                .iter()
                .copied()
                .filter(|m| m.0 >= lo + TAU)
                .collect();
            if up.is_empty() {
                members.iter().copied().filter(|m| m.0 < theta).collect()
            } else {
                up
            }
        };
        (left.into_iter().max_by(cmp), right.into_iter().min_by(cmp))
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]
        /// The bitset's order queries equal a scan of the members, across word and summary
        /// boundaries (up to 5000 normals, repeated angles, inserts and removals).
        #[test]
        fn order_queries_equal_a_scan(
            n in 1usize..5000,
            ops in proptest::collection::vec((0usize..5000, proptest::bool::ANY), 0..400),
            queries in proptest::collection::vec((0.0f64..TAU, 0.0f64..3.1), 1..20),
            coarse in proptest::bool::ANY,
        ) {
            let angles: Vec<f64> = (0..n)
                .map(|i| {
                    let a = (i as f64 * 2.399_963).rem_euclid(TAU);
                    if coarse { (a * 4.0).floor() / 4.0 } else { a }
                })
                .collect();
            let mut set = ActiveSet::new(&angles);
            let mut members: Vec<(f64, u32)> = Vec::new();
            for (i, add) in ops {
                let s = (i % n) as u32;
                if add {
                    set.insert(angles[s as usize], s);
                    if !members.iter().any(|m| m.1 == s) {
                        members.push((angles[s as usize], s));
                    }
                } else {
                    set.remove(angles[s as usize], s);
                    members.retain(|m| m.1 != s);
                }
            }
            proptest::prop_assert_eq!(set.len(), members.len());
            for (theta, d) in queries {
                let (l, r) = scan(&members, theta, d);
                proptest::prop_assert_eq!(set.leftmost_partner(theta, d), l);
                proptest::prop_assert_eq!(set.rightmost_partner(theta, d), r);
            }
        }
    }
}
