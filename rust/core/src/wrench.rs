//! Wrench systems (paper, section 2): `k` bisense wrenches, applicable in either sense, and
//! `n` unisense wrenches, applicable only positively, in R^d. The grip matrix has the bisense
//! wrenches as its first `k` columns and the unisense ones after them.

use crate::error::{invalid, Result};
use crate::tol;

/// A wrench system in R^d, rows stored row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct WrenchSystem {
    dim: usize,
    bisense: Vec<f64>,
    unisense: Vec<f64>,
    /// [`Self::scale`], computed once.
    scale: f64,
}

impl WrenchSystem {
    /// Builds a system from row-major `(k, d)` bisense and `(n, d)` unisense arrays.
    pub fn new(dim: usize, bisense: Vec<f64>, unisense: Vec<f64>) -> Result<Self> {
        if dim == 0 {
            return Err(invalid("unisense", "wrench dimension must be at least 1"));
        }
        if !bisense.len().is_multiple_of(dim) {
            return Err(invalid(
                "bisense",
                "length is not a multiple of the dimension",
            ));
        }
        if !unisense.len().is_multiple_of(dim) {
            return Err(invalid(
                "unisense",
                "length is not a multiple of the dimension",
            ));
        }
        if !tol::all_finite(&bisense) {
            return Err(invalid("bisense", "contains NaN or inf"));
        }
        if !tol::all_finite(&unisense) {
            return Err(invalid("unisense", "contains NaN or inf"));
        }
        let scale = tol::finite_scale(&bisense, dim, "bisense")?
            .max(tol::finite_scale(&unisense, dim, "unisense")?);
        Ok(Self {
            dim,
            bisense,
            unisense,
            scale,
        })
    }

    /// A system of unisense wrenches only.
    pub fn unisense_only(dim: usize, unisense: Vec<f64>) -> Result<Self> {
        Self::new(dim, Vec::new(), unisense)
    }

    pub fn dim(&self) -> usize {
        self.dim
    }
    pub fn bisense(&self) -> &[f64] {
        &self.bisense
    }
    pub fn unisense(&self) -> &[f64] {
        &self.unisense
    }
    pub fn n_bisense(&self) -> usize {
        self.bisense.len() / self.dim
    }
    pub fn n_unisense(&self) -> usize {
        self.unisense.len() / self.dim
    }
    /// Number of wrenches, `k + n`.
    pub fn len(&self) -> usize {
        self.n_bisense() + self.n_unisense()
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Wrench `i` in grip-matrix order: bisense first, then unisense.
    pub fn wrench(&self, i: usize) -> &[f64] {
        let k = self.n_bisense();
        let d = self.dim;
        if i < k {
            &self.bisense[i * d..(i + 1) * d]
        } else {
            &self.unisense[(i - k) * d..(i - k + 1) * d]
        }
    }

    /// All wrenches in grip-matrix order as rows: `(k + n, d)`.
    pub fn all_rows(&self) -> Vec<f64> {
        let mut out = self.bisense.clone();
        out.extend_from_slice(&self.unisense);
        out
    }

    /// The grip matrix `(d, k + n)`, row-major.
    pub fn grip_matrix(&self) -> Vec<f64> {
        let cols = self.len();
        let d = self.dim;
        let mut out = vec![0.0; d * cols];
        for j in 0..cols {
            for (i, x) in self.wrench(j).iter().enumerate() {
                out[i * cols + j] = *x;
            }
        }
        out
    }

    /// The largest wrench norm: the scale that every tolerance is relative to.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The system divided by the power of two at or below its scale, and that factor: its
    /// largest wrench norm is then in [1, 2), where no square of an entry underflows or
    /// overflows. The division is exact (a product by the inverse unless that overflows).
    /// `None` when there is nothing to do: the scale is already in [1, 2), or 0.
    pub fn at_unit_scale(&self) -> Option<(WrenchSystem, f64)> {
        if self.scale == 0.0 {
            return None;
        }
        let factor = tol::power_of_two_below(self.scale);
        if factor == 1.0 {
            return None;
        }
        let unit = |v: &[f64]| tol::divided_exactly(v, factor);
        let system = WrenchSystem {
            dim: self.dim,
            bisense: unit(&self.bisense),
            unisense: unit(&self.unisense),
            scale: self.scale / factor,
        };
        Some((system, factor))
    }

    /// The points whose convex hull is G_{χcon}: `+b_i`, `-b_i` for every bisense wrench, then
    /// every unisense wrench; with the grip-matrix index of the wrench behind each point.
    pub fn hull_points(&self) -> (Vec<f64>, Vec<usize>) {
        let k = self.n_bisense();
        let d = self.dim;
        let mut pts = Vec::with_capacity((2 * k + self.n_unisense()) * d);
        let mut origin = Vec::with_capacity(2 * k + self.n_unisense());
        for i in 0..k {
            let b = &self.bisense[i * d..(i + 1) * d];
            pts.extend_from_slice(b);
            pts.extend(b.iter().map(|x| -x));
            origin.push(i);
            origin.push(i);
        }
        pts.extend_from_slice(&self.unisense);
        origin.extend(k..k + self.n_unisense());
        (pts, origin)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grip_matrix_puts_bisense_first() {
        let ws = WrenchSystem::new(2, vec![1.0, 2.0], vec![3.0, 4.0, 5.0, 6.0]).unwrap();
        assert_eq!(ws.grip_matrix(), vec![1.0, 3.0, 5.0, 2.0, 4.0, 6.0]);
        let (pts, origin) = ws.hull_points();
        assert_eq!(pts, vec![1.0, 2.0, -1.0, -2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(origin, vec![0, 0, 1, 2]);
    }

    #[test]
    fn rejects_nan() {
        assert!(WrenchSystem::new(2, vec![], vec![f64::NAN, 0.0]).is_err());
    }
}
