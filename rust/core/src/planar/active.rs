//! The active set of a cell (section 6.1): the normals q(e) of the slabs containing the cell,
//! kept in angular order in a balanced search tree (a B-tree keyed by angle, then segment).
//!
//! [`ActiveSet::partners`] is the O(log n) test of Figure 6: with respect to the circle
//! C(rho_k), rho_k = cos(delta/2), two normals are mutually visible iff their angular
//! separation is at most delta. The newly inserted q has a triangle of residual radius
//! at least rho_k iff its leftmost partner LP(q) (the farthest visible normal
//! counter-clockwise) and its rightmost partner RP(q) (the farthest clockwise) exist and are
//! mutually visible.

use std::collections::BTreeSet;
use std::f64::consts::TAU;
use std::ops::Bound::{Excluded, Included, Unbounded};

use super::residual::ccw;

type Key = (u64, u32);

/// Normals in angular order; angles are in `[0, 2π)`, so their bits sort like their values.
#[derive(Default, Debug)]
pub struct ActiveSet {
    tree: BTreeSet<Key>,
}

impl ActiveSet {
    pub fn insert(&mut self, angle: f64, seg: u32) {
        self.tree.insert((angle.to_bits(), seg));
    }

    pub fn remove(&mut self, angle: f64, seg: u32) {
        self.tree.remove(&(angle.to_bits(), seg));
    }

    pub fn clear(&mut self) {
        self.tree.clear();
    }

    pub fn len(&self) -> usize {
        self.tree.len()
    }

    pub fn is_empty(&self) -> bool {
        self.tree.is_empty()
    }

    /// The farthest normal at counter-clockwise angle in `(0, d]` from `theta` (d < π).
    fn leftmost_partner(&self, theta: f64, d: f64) -> Option<Key> {
        let tb = theta.to_bits();
        let hi = theta + d;
        if hi < TAU {
            self.tree
                .range((Excluded((tb, u32::MAX)), Included((hi.to_bits(), u32::MAX))))
                .next_back()
                .copied()
        } else {
            let hi2 = (hi - TAU).max(0.0);
            self.tree
                .range(..=(hi2.to_bits(), u32::MAX))
                .next_back()
                .or_else(|| {
                    self.tree
                        .range((Excluded((tb, u32::MAX)), Unbounded))
                        .next_back()
                })
                .copied()
        }
    }

    /// The farthest normal at clockwise angle in `(0, d]` from `theta` (d < π).
    fn rightmost_partner(&self, theta: f64, d: f64) -> Option<Key> {
        let tb = theta.to_bits();
        let lo = theta - d;
        if lo >= 0.0 {
            self.tree
                .range((Included((lo.to_bits(), 0)), Excluded((tb, 0))))
                .next()
                .copied()
        } else {
            let lo2 = lo + TAU;
            self.tree
                .range((lo2.to_bits(), 0)..)
                .next()
                .or_else(|| self.tree.range(..(tb, 0)).next())
                .copied()
        }
    }

    /// Two active normals forming with the normal at `theta` a triangle whose arcs are all at
    /// most `d` (< π), or `None`: the leftmost/rightmost-partner test.
    pub fn partners(&self, theta: f64, d: f64) -> Option<(u32, u32)> {
        let (la, ls) = self.leftmost_partner(theta, d)?;
        let (ra, rs) = self.rightmost_partner(theta, d)?;
        let (la, ra) = (f64::from_bits(la), f64::from_bits(ra));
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
        let mut s = ActiveSet::default();
        for (i, a) in [0.1, 2.2, 4.3, 6.2].iter().enumerate() {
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
}
