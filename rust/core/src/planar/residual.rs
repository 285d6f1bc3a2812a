//! The residual radius of three unit normals (paper, section 6).
//!
//! Three inner unit normals on the unit circle split it into three arcs; `alpha_max` is the
//! largest. They positively span the plane iff `alpha_max < π`, and then
//! - under chi_con (`"l1"`, sum of forces <= 1) the residual radius is the distance from the
//!   origin to the nearest side of the triangle of the three points, `cos(alpha_max / 2)`;
//! - under chi_max (`"linf"`, each force <= 1) it is the inradius of the hexagon (zonotope)
//!   `sum_i [0, 1] n_i`, whose facet distances are `sin(alpha_i)`; the smallest is
//!   `sin(alpha_max)` because `alpha_min + alpha_max = 2π − alpha_mid >= π`.
//!
//! Both are decreasing in `alpha_max` on `[2π/3, π]`, so every algorithm minimises
//! `alpha_max`. The value of the best triple is the separation of one pair of normals
//! (section 6.1: the "possible residual radii"), which [`candidates`] lists.

use std::f64::consts::{PI, TAU};

use crate::error::Result;

/// A triple is a closure only if `alpha_max <= π − CLOSURE_ANGLE` (radians). Below this margin
/// the residual radius (about `CLOSURE_ANGLE / 2`) counts as zero: an exact rectangle, whose
/// opposite normals are antiparallel up to rounding, has no three-finger closure.
pub const CLOSURE_ANGLE: f64 = 1e-10;

/// Slack (radians) of the mutual-visibility test of the sweep, so that a triple whose largest
/// gap equals a candidate value up to rounding passes the test for that value.
pub const TEST_SLACK: f64 = 1e-12;

/// Two triples are equally good (for `all_optimal`) if their `alpha_max` differ by at most this.
pub const OPTIMAL_TIE: f64 = 1e-9;

/// The finger-force constraint that defines the residual radius.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PlanarMetric {
    /// chi_con: `f_i >= 0, sum f_i <= 1`; rho = cos(alpha_max / 2).
    #[default]
    L1,
    /// chi_max: `0 <= f_i <= 1`; rho = sin(alpha_max).
    Linf,
}

impl PlanarMetric {
    /// Parses `"l1"` or `"linf"`.
    pub fn parse(s: &str) -> crate::Result<Self> {
        match s {
            "l1" => Ok(Self::L1),
            "linf" => Ok(Self::Linf),
            other => Err(crate::error::invalid(
                "metric",
                format!("unknown metric {other:?}; expected 'l1' or 'linf'"),
            )),
        }
    }

    /// The residual radius of three normals whose largest gap is `alpha_max`.
    pub fn rho(self, alpha_max: f64) -> f64 {
        if !is_closure(alpha_max) {
            return 0.0;
        }
        match self {
            Self::L1 => (alpha_max / 2.0).cos(),
            Self::Linf => alpha_max.sin(),
        }
    }
}

/// The angle of a vector in `[0, 2π)`; never `-0.0`, so that its bits sort like its value.
pub fn angle_of(v: [f64; 2]) -> f64 {
    let a = v[1].atan2(v[0]);
    if a < 0.0 {
        let b = a + TAU;
        if b >= TAU {
            0.0
        } else {
            b
        }
    } else {
        a + 0.0
    }
}

/// The counter-clockwise angle from `from` to `to`, in `[0, 2π)`.
#[inline]
pub fn ccw(from: f64, to: f64) -> f64 {
    let d = to - from;
    if d < 0.0 {
        d + TAU
    } else {
        d
    }
}

/// The shorter angular distance between two directions, in `[0, π]`.
#[inline]
pub fn separation(a: f64, b: f64) -> f64 {
    ccw(a, b).min(ccw(b, a))
}

/// The largest of the three arcs cut by three directions (2π if they coincide).
pub fn alpha_max(t: [f64; 3]) -> f64 {
    let mut s = t;
    s.sort_by(f64::total_cmp);
    if s[0] == s[2] {
        return TAU;
    }
    ccw(s[0], s[1]).max(ccw(s[1], s[2])).max(ccw(s[2], s[0]))
}

/// Whether three normals with largest gap `alpha` positively span the plane.
#[inline]
pub fn is_closure(alpha: f64) -> bool {
    alpha <= PI - CLOSURE_ANGLE
}

/// The possible optimal values of `alpha_max` (section 6.1): pair separations in
/// `[2π/3, π − CLOSURE_ANGLE]`, in decreasing order (increasing residual radius), with values
/// closer than `TEST_SLACK / 4` merged. O(n²) of them, which take seconds for thousands of
/// edges: the work polls for Ctrl-C ([`crate::interrupt`]), which is its only error.
pub fn candidates(angles: &[f64]) -> Result<Vec<f64>> {
    let lo = 2.0 * PI / 3.0 - 1e-9;
    let hi = PI - CLOSURE_ANGLE;
    let mut out = Vec::new();
    for (i, &a) in angles.iter().enumerate() {
        crate::interrupt::poll()?;
        for &b in &angles[i + 1..] {
            let s = separation(a, b);
            if s >= lo && s <= hi {
                out.push(s);
            }
        }
    }
    let mut out = sorted_descending(out)?;
    out.dedup_by(|next, kept| *kept - *next <= TEST_SLACK / 4.0);
    Ok(out)
}

/// `v` in decreasing order: runs sorted one by one, then merged pass by pass, with a poll
/// between steps (one sort of millions of values could not be stopped). Equal values are
/// equal bit for bit (`total_cmp`), so the result is the one sort's.
fn sorted_descending(mut v: Vec<f64>) -> Result<Vec<f64>> {
    const RUN: usize = 1 << 14;
    for run in v.chunks_mut(RUN) {
        crate::interrupt::poll()?;
        run.sort_unstable_by(|x, y| y.total_cmp(x));
    }
    let mut merged = vec![0.0; v.len()];
    let mut width = RUN;
    while width < v.len() {
        for start in (0..v.len()).step_by(2 * width) {
            crate::interrupt::poll()?;
            let mid = (start + width).min(v.len());
            let end = (start + 2 * width).min(v.len());
            merge_descending(&v[start..mid], &v[mid..end], &mut merged[start..end]);
        }
        std::mem::swap(&mut v, &mut merged);
        width *= 2;
    }
    Ok(v)
}

/// Merges two decreasing runs into `out`.
fn merge_descending(x: &[f64], y: &[f64], out: &mut [f64]) {
    let (mut i, mut j) = (0, 0);
    for o in out.iter_mut() {
        if j == y.len() || (i < x.len() && x[i].total_cmp(&y[j]).is_ge()) {
            *o = x[i];
            i += 1;
        } else {
            *o = y[j];
            j += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The passes of merges give what one sort gives, at run boundaries and ragged ends.
    #[test]
    fn merged_runs_are_the_one_sort() {
        let mut state = 11u64;
        for n in [0, 1, 5, 1 << 14, (1 << 14) + 1, 3 * (1 << 14) + 7, 1 << 17] {
            let v: Vec<f64> = (0..n)
                .map(|_| {
                    state ^= state << 13;
                    state ^= state >> 7;
                    state ^= state << 17;
                    (state % 1000) as f64 / 7.0
                })
                .collect();
            let mut once = v.clone();
            once.sort_unstable_by(|x, y| y.total_cmp(x));
            assert_eq!(sorted_descending(v).unwrap(), once, "n = {n}");
        }
    }

    #[test]
    fn equilateral_values() {
        let t = [0.0, 2.0 * PI / 3.0, 4.0 * PI / 3.0];
        let a = alpha_max(t);
        assert!((a - 2.0 * PI / 3.0).abs() < 1e-12);
        assert!((PlanarMetric::L1.rho(a) - 0.5).abs() < 1e-12);
        assert!((PlanarMetric::Linf.rho(a) - 3f64.sqrt() / 2.0).abs() < 1e-12);
    }

    #[test]
    fn antiparallel_is_not_closure() {
        let a = alpha_max([0.0, PI / 2.0, PI]);
        assert_eq!(PlanarMetric::L1.rho(a), 0.0);
        assert_eq!(alpha_max([1.0, 1.0, 1.0]), TAU);
    }

    #[test]
    fn angle_of_is_nonnegative() {
        assert_eq!(angle_of([1.0, -0.0]).to_bits(), 0.0f64.to_bits());
        assert!(angle_of([1.0, -1e-300]) < TAU);
    }
}
