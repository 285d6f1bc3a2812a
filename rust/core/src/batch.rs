//! Scoring many grasps at once. Each grasp's wrench system is built transiently from a view of
//! the caller's array inside the parallel map, so memory stays bounded by the input plus one
//! system per worker. Results do not depend on the number of workers: every grasp is scored
//! independently, by the same deterministic code.

use crate::closure::closure;
use crate::error::{invalid, Error, Result};
use crate::expand::BallNorm;
#[cfg(test)]
use crate::metrics::exact_cone_quality;
use crate::metrics::{check_cone_target, exact_cone_bracket, quality, Request};
use crate::parallel::map_indexed;
use crate::support_sets::ConeModel;
use crate::wrench::WrenchSystem;

/// A batch of `count` grasps, each with `n` unisense and `k` bisense wrenches in R^d, stored
/// contiguously as `(count, n, d)` and `(count, k, d)`.
pub struct DenseBatch<'a> {
    pub unisense: &'a [f64],
    pub bisense: &'a [f64],
    pub count: usize,
    pub n: usize,
    pub k: usize,
    pub dim: usize,
    /// The caller's number for grasp 0 (past 0 when this is a chunk of a larger batch): the
    /// grasp an error names is counted from it.
    pub first: usize,
}

impl DenseBatch<'_> {
    fn check_lengths(&self) -> Result<()> {
        if self.unisense.len() != self.count * self.n * self.dim {
            return Err(invalid("wrenches", "length does not match (B, n, d)"));
        }
        if self.bisense.len() != self.count * self.k * self.dim {
            return Err(invalid("bisense", "length does not match (B, k, d)"));
        }
        Ok(())
    }

    fn system(&self, i: usize) -> Result<WrenchSystem> {
        let (n, k, d) = (self.n, self.k, self.dim);
        let uni = self.unisense[i * n * d..(i + 1) * n * d].to_vec();
        let bi = self.bisense[i * k * d..(i + 1) * k * d].to_vec();
        WrenchSystem::new(d, bi, uni)
    }
}

/// The values of a batch, in order (0 for non-closure), and the positions of the grasps whose
/// engine stopped short ([`crate::Quality::stopped_short`]): their values are not exact.
#[derive(Debug, Clone, PartialEq)]
pub struct Scores {
    pub values: Vec<f64>,
    pub stopped_short: Vec<usize>,
}

impl Scores {
    fn of(scored: Vec<(f64, bool)>) -> Self {
        let stopped_short = scored
            .iter()
            .enumerate()
            .filter_map(|(i, &(_, short))| short.then_some(i))
            .collect();
        let values = scored.into_iter().map(|(v, _)| v).collect();
        Scores {
            values,
            stopped_short,
        }
    }
}

/// The value of one grasp of a batch, and whether its engine stopped short.
fn score(ws: &WrenchSystem, req: &Request<'_>) -> Result<(f64, bool)> {
    let q = quality(ws, req)?;
    Ok((q.value, q.stopped_short()))
}

/// The contacts of `count` grasps of `m` contacts each: row-major `(count, m, s)` points and
/// inward normals, s = 2 or 3.
pub struct ContactBatch<'a> {
    pub points: &'a [f64],
    pub normals: &'a [f64],
    pub count: usize,
    pub m: usize,
    pub space_dim: usize,
    /// The caller's number for grasp 0 (past 0 when this is a chunk of a larger batch): the
    /// grasp an error names is counted from it.
    pub first: usize,
}

/// The contacts of grasps of any sizes: row-major `(n, s)` points and inward normals, grasp i
/// holding the rows `ends[i - 1]..ends[i]` (from 0 for the first).
pub struct RaggedContacts<'a> {
    pub points: &'a [f64],
    pub normals: &'a [f64],
    pub ends: &'a [usize],
    pub space_dim: usize,
    /// The caller's number for grasp 0 (past 0 when this is a chunk of a larger batch): the
    /// grasp an error names is counted from it.
    pub first: usize,
}

/// Grasps given by their contacts, for [`exact_cones`]: how many, and grasp i's rows.
trait Contacts: Sync {
    fn count(&self) -> usize;
    /// Grasp i's points and normals, row-major `(m_i, s)`.
    fn grasp(&self, i: usize) -> (&[f64], &[f64]);
    fn space_dim(&self) -> usize;
    fn first(&self) -> usize;
}

impl Contacts for ContactBatch<'_> {
    fn count(&self) -> usize {
        self.count
    }
    fn grasp(&self, i: usize) -> (&[f64], &[f64]) {
        let rows = i * self.m * self.space_dim..(i + 1) * self.m * self.space_dim;
        (&self.points[rows.clone()], &self.normals[rows])
    }
    fn space_dim(&self) -> usize {
        self.space_dim
    }
    fn first(&self) -> usize {
        self.first
    }
}

impl Contacts for RaggedContacts<'_> {
    fn count(&self) -> usize {
        self.ends.len()
    }
    fn grasp(&self, i: usize) -> (&[f64], &[f64]) {
        let span = item(self.ends, i);
        let rows = span.start * self.space_dim..span.end * self.space_dim;
        (&self.points[rows.clone()], &self.normals[rows])
    }
    fn space_dim(&self) -> usize {
        self.space_dim
    }
    fn first(&self) -> usize {
        self.first
    }
}

/// The exact-cone χ_con values of a batch of grasps, in order: every grasp's contacts under
/// `model`, scored by [`crate::metrics::exact_cone_quality`] to the relative `tolerance` (about
/// the `target`'s task wrenches when given, in its ball); a value is its bracket's upper end,
/// and the grasps whose bracket is wider than promised are listed.
pub fn exact_cones_dense(
    batch: &ContactBatch<'_>,
    model: &ConeModel,
    tolerance: f64,
    target: (Option<&[f64]>, BallNorm<'_>),
    workers: Option<usize>,
) -> Result<Scores> {
    let per_grasp = batch.m * batch.space_dim;
    let expected = batch.count.checked_mul(per_grasp);
    if expected != Some(batch.points.len()) || batch.normals.len() != batch.points.len() {
        return Err(invalid("points", "length does not match (B, m, s)"));
    }
    exact_cones(batch, model, tolerance, target, workers)
}

/// [`exact_cones_dense`] of grasps of any sizes; a grasp without contacts is an error.
pub fn exact_cones_ragged(
    batch: &RaggedContacts<'_>,
    model: &ConeModel,
    tolerance: f64,
    target: (Option<&[f64]>, BallNorm<'_>),
    workers: Option<usize>,
) -> Result<Scores> {
    let rows = batch.points.len() / batch.space_dim.max(1);
    let rising = batch.ends.windows(2).all(|w| w[0] < w[1]);
    if batch.points.len() != rows * batch.space_dim
        || batch.normals.len() != batch.points.len()
        || batch.ends.last().copied().unwrap_or(0) != rows
        || batch.ends.first() == Some(&0)
        || !rising
    {
        return Err(invalid(
            "points",
            "grasps must hold at least one contact each, and the rows every grasp's",
        ));
    }
    exact_cones(batch, model, tolerance, target, workers)
}

fn exact_cones(
    batch: &impl Contacts,
    model: &ConeModel,
    tolerance: f64,
    (task, ball): (Option<&[f64]>, BallNorm<'_>),
    workers: Option<usize>,
) -> Result<Scores> {
    check_cone_target(task, ball, if batch.space_dim() == 2 { 3 } else { 6 })?;
    let scored = map_indexed(batch.count(), workers, |i| {
        let (points, normals) = batch.grasp(i);
        let bracket = model
            .cones(points, normals, batch.space_dim())
            .and_then(|set| exact_cone_bracket(&set, tolerance, task, ball));
        let (q, short) = bracket.map_err(in_batch_terms(batch.first() + i))?;
        Ok((q.value, short))
    })?;
    Ok(Scores::of(scored))
}

/// Force closure of every grasp of a dense batch ([`crate::closure()`] of each, without its
/// certificates).
pub fn closure_dense(batch: &DenseBatch<'_>, workers: Option<usize>) -> Result<Vec<bool>> {
    batch.check_lengths()?;
    map_indexed(batch.count, workers, |i| {
        crate::interrupt::poll()?; // a closure takes microseconds: Ctrl-C is seen per grasp
        Ok(closure(&batch.system(i).map_err(in_batch_terms(batch.first + i))?)?.closed)
    })
}

/// Quality values of every grasp of a dense batch. `req.groups`, when given, holds one group
/// per wrench of a grasp and serves every grasp, as `req`'s task and ball do.
pub fn quality_dense(
    batch: &DenseBatch<'_>,
    req: &Request<'_>,
    workers: Option<usize>,
) -> Result<Scores> {
    batch.check_lengths()?;
    let req = req.checked(batch.dim)?;
    // Each grasp's system checks its own entries (a NaN fails as `wrenches` or `bisense`), in
    // the workers: a first pass over the whole input would be serial (20 ms for 10⁵ 4 × 8
    // grasps), and a numpy-side isfinite would allocate a byte per input element.
    let req = req.value_only();
    let scored = map_indexed(batch.count, workers, |i| {
        batch
            .system(i)
            .and_then(|ws| score(&ws, &req))
            .map_err(in_batch_terms(batch.first + i))
    })?;
    Ok(Scores::of(scored))
}

/// The error of the caller's grasp `i` in the batch's own terms: its wrench systems are the
/// `wrenches` argument, and the message says which grasp ([`map_indexed`] reports the first).
fn in_batch_terms(i: usize) -> impl Fn(Error) -> Error {
    move |e| match e {
        Error::InvalidInput { name, reason } => {
            let name = match name {
                "ws" | "unisense" => "wrenches",
                name => name,
            };
            invalid(name, format!("{reason} (grasp {i})"))
        }
        Error::TooLarge(reason) => Error::TooLarge(format!("{reason} (grasp {i})")),
        e => e,
    }
}

/// Wrench systems of any sizes and dimensions, flat: system i's unisense entries are
/// `unisense[unisense_ends[i - 1]..unisense_ends[i]]` (from 0 for the first), row-major
/// `(n_i, dims[i])`, its bisense entries likewise, and `groups`, when given (the hybrid
/// metric), holds one label per wrench, each system's bisense first, the systems in order.
pub struct RaggedBatch<'a> {
    pub unisense: &'a [f64],
    pub unisense_ends: &'a [usize],
    pub bisense: &'a [f64],
    pub bisense_ends: &'a [usize],
    pub dims: &'a [usize],
    pub groups: Option<&'a [usize]>,
    /// The caller's number for grasp 0 (past 0 when this is a chunk of a larger batch): the
    /// grasp an error names is counted from it.
    pub first: usize,
}

impl RaggedBatch<'_> {
    /// Where each system's wrenches start among all systems' (one more entry than systems),
    /// once the layout is checked.
    fn wrench_starts(&self) -> Result<Vec<usize>> {
        let count = self.dims.len();
        if self.unisense_ends.len() != count || self.bisense_ends.len() != count {
            return Err(invalid(
                "wrenches",
                "needs the ends of every system's wrenches",
            ));
        }
        let mut starts = Vec::with_capacity(count + 1);
        starts.push(0);
        let (mut u0, mut b0) = (0, 0);
        for i in 0..count {
            let (u1, b1, d) = (self.unisense_ends[i], self.bisense_ends[i], self.dims[i]);
            if d == 0 {
                return Err(invalid(
                    "wrenches",
                    format!(
                        "wrench dimension must be at least 1 (system {})",
                        self.first + i
                    ),
                ));
            }
            if u1 < u0 || b1 < b0 || !(u1 - u0).is_multiple_of(d) || !(b1 - b0).is_multiple_of(d) {
                return Err(invalid(
                    "wrenches",
                    format!(
                        "system {}'s entries are not whole rows of {d}",
                        self.first + i
                    ),
                ));
            }
            starts.push(starts[i] + (u1 - u0) / d + (b1 - b0) / d);
            (u0, b0) = (u1, b1);
        }
        if u0 != self.unisense.len() || b0 != self.bisense.len() {
            return Err(invalid("wrenches", "the ends do not match the entries"));
        }
        if self.groups.is_some_and(|g| g.len() != starts[count]) {
            return Err(invalid(
                "groups",
                "needs one group per wrench of every system",
            ));
        }
        Ok(starts)
    }

    fn system(&self, i: usize) -> Result<WrenchSystem> {
        let uni = &self.unisense[item(self.unisense_ends, i)];
        let bi = &self.bisense[item(self.bisense_ends, i)];
        WrenchSystem::new(self.dims[i], bi.to_vec(), uni.to_vec())
    }
}

/// Item i of a ragged layout whose items end at `ends` (the first from 0).
fn item(ends: &[usize], i: usize) -> std::ops::Range<usize> {
    (if i == 0 { 0 } else { ends[i - 1] })..ends[i]
}

/// Force closure of wrench systems of any sizes and dimensions ([`crate::closure()`] of each,
/// without its certificates); the batch's groups, if any, are not read.
pub fn closure_ragged(batch: &RaggedBatch<'_>, workers: Option<usize>) -> Result<Vec<bool>> {
    batch.wrench_starts()?;
    map_indexed(batch.dims.len(), workers, |i| {
        crate::interrupt::poll()?;
        Ok(closure(&batch.system(i).map_err(in_batch_terms(batch.first + i))?)?.closed)
    })
}

/// Quality values of wrench systems of any sizes, each with its own groups (the hybrid
/// metric) when the batch holds them; `req`'s task and ball serve every system (and must
/// fit each one's dimension). Each system is built from its view inside the workers,
/// as in [`quality_dense`].
pub fn quality_ragged(
    batch: &RaggedBatch<'_>,
    req: &Request<'_>,
    workers: Option<usize>,
) -> Result<Scores> {
    let starts = batch.wrench_starts()?;
    let dims: std::collections::BTreeSet<usize> = batch.dims.iter().copied().collect();
    // With an ellipsoid every system has its dimension (the others fail its check), whose
    // checked request keeps its eigenvalues.
    let mut checked = *req;
    for &d in &dims {
        checked = req.checked(d)?;
    }
    let req = checked.value_only();
    let scored = map_indexed(batch.dims.len(), workers, |i| {
        let ws = batch.system(i).map_err(in_batch_terms(batch.first + i))?;
        match batch.groups {
            Some(g) => score(&ws, &req.groups(&g[starts[i]..starts[i + 1]])),
            None => score(&ws, &req),
        }
        .map_err(in_batch_terms(batch.first + i))
    })?;
    Ok(Scores::of(scored))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scores_keep_the_order_and_list_the_grasps_stopped_short() {
        let s = Scores::of(vec![(1.0, false), (2.0, true), (0.0, false), (3.0, true)]);
        assert_eq!(s.values, vec![1.0, 2.0, 0.0, 3.0]);
        assert_eq!(s.stopped_short, vec![1, 3]);
    }

    #[test]
    fn closure_of_a_dense_batch_grasp_by_grasp() {
        // The octahedron ±e_i holds the origin inside; e_1, e_2, e_3 and their sum do not.
        let octahedron = [
            1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
            -1.0,
        ];
        let orthant = [
            1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 2.0, 0.0, 0.0, 0.0, 2.0,
            0.0,
        ];
        let unisense = [octahedron, orthant, octahedron].concat();
        let batch = DenseBatch {
            unisense: &unisense,
            bisense: &[],
            count: 3,
            n: 6,
            k: 0,
            dim: 3,
            first: 0,
        };
        for workers in [Some(1), Some(2)] {
            assert_eq!(closure_dense(&batch, workers).unwrap(), [true, false, true]);
        }
        // A chunk of a larger batch names the grasp in the caller's numbering.
        let mut nan = unisense.clone();
        nan[18 + 4] = f64::NAN;
        let chunk = DenseBatch {
            unisense: &nan,
            first: 40,
            ..batch
        };
        match closure_dense(&chunk, Some(2)) {
            Err(Error::InvalidInput { name, reason }) => {
                assert_eq!(name, "wrenches");
                assert!(reason.ends_with("(grasp 41)"), "{reason}");
            }
            other => panic!("{other:?}"),
        }
        let short = DenseBatch { count: 4, ..batch };
        assert!(matches!(
            closure_dense(&short, None),
            Err(Error::InvalidInput {
                name: "wrenches",
                ..
            })
        ));
    }

    /// A request's task and ellipsoid are checked once for the whole batch, before any grasp:
    /// an empty batch reports them, under their own names.
    #[test]
    fn a_batch_checks_its_target_once() {
        use crate::metrics::Metric;
        let empty = DenseBatch {
            unisense: &[],
            bisense: &[],
            count: 0,
            n: 4,
            k: 0,
            dim: 3,
            first: 0,
        };
        let skew = [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        let nan_task = [f64::NAN, 0.0, 0.0];
        let l1 = Request::new(Metric::L1);
        for (req, name) in [
            (l1.shape(&skew), "ball"),
            (l1.task(&nan_task), "task"),
            (l1.task(&[0.0, 0.0]), "task"),
            (Request::new(Metric::SigmaMin).task(&[0.0; 3]), "task"),
        ] {
            match quality_dense(&empty, &req, None) {
                Err(Error::InvalidInput { name: got, .. }) => assert_eq!(got, name),
                other => panic!("{other:?}"),
            }
        }
        let no_systems = RaggedBatch {
            unisense: &[],
            unisense_ends: &[],
            bisense: &[],
            bisense_ends: &[],
            dims: &[],
            groups: None,
            first: 0,
        };
        assert_eq!(
            quality_ragged(&no_systems, &l1.shape(&skew), None)
                .unwrap()
                .values,
            []
        );
        let one = RaggedBatch {
            unisense: &[1.0, 0.0, 0.0],
            unisense_ends: &[3],
            bisense_ends: &[0],
            dims: &[3],
            ..no_systems
        };
        assert!(matches!(
            quality_ragged(&one, &l1.shape(&skew), None),
            Err(Error::InvalidInput { name: "ball", .. })
        ));
    }

    /// Each grasp of an exact-cone batch scores as it does alone, whatever the workers, and a
    /// batch whose arrays do not match its shape is an error naming `points`.
    #[test]
    fn exact_cones_of_a_batch_grasp_by_grasp() {
        use crate::support_sets::ConeSlice;
        // Three grasps of four contacts on the unit sphere: a tetrahedron, the same one
        // rotated, and four contacts on one side (open).
        let r = 1.0 / 3f64.sqrt();
        let grasps = [
            [r, r, r, r, -r, -r, -r, r, -r, -r, -r, r],
            [-r, r, r, -r, -r, -r, r, r, -r, r, -r, r],
            [0.0, 0.0, 1.0, 0.6, 0.0, 0.8, 0.0, 0.6, 0.8, -0.6, 0.0, 0.8],
        ];
        let points = grasps.concat();
        let normals: Vec<f64> = points.iter().map(|x| -x).collect();
        let batch = ContactBatch {
            points: &points,
            normals: &normals,
            count: 3,
            m: 4,
            space_dim: 3,
            first: 0,
        };
        let model = ConeModel {
            mu: 0.5,
            torsion: 0.1,
            center: vec![0.0; 3],
            torque_scale: 1.0,
            slice: ConeSlice::Disc,
        };
        let alone: Vec<f64> = grasps
            .iter()
            .map(|p| {
                let n: Vec<f64> = p.iter().map(|x| -x).collect();
                exact_cone_quality(
                    &model.cones(p, &n, 3).unwrap(),
                    1e-9,
                    None,
                    BallNorm::Euclidean,
                )
                .unwrap()
                .0
                .value
            })
            .collect();
        assert!(
            alone[0] > 0.0 && alone[1] > 0.0 && alone[2] == 0.0,
            "{alone:?}"
        );
        for workers in [Some(1), Some(2), None] {
            let scores =
                exact_cones_dense(&batch, &model, 1e-9, (None, BallNorm::Euclidean), workers)
                    .unwrap();
            assert_eq!(scores.values, alone);
            assert!(scores.stopped_short.is_empty());
        }
        let short = ContactBatch { count: 4, ..batch };
        assert!(matches!(
            exact_cones_dense(&short, &model, 1e-9, (None, BallNorm::Euclidean), None),
            Err(Error::InvalidInput { name: "points", .. })
        ));
        // Grasps of 4, 2 and 4 contacts (the second the first's first two), ragged: each
        // scores as alone.
        let ragged_points = [&grasps[0][..], &grasps[0][..6], &grasps[2][..]].concat();
        let ragged_normals: Vec<f64> = ragged_points.iter().map(|x| -x).collect();
        let pair = exact_cone_quality(
            &model.cones(&points[..6], &normals[..6], 3).unwrap(),
            1e-9,
            None,
            BallNorm::Euclidean,
        )
        .unwrap()
        .0
        .value;
        let ragged = RaggedContacts {
            points: &ragged_points,
            normals: &ragged_normals,
            ends: &[4, 6, 10],
            space_dim: 3,
            first: 0,
        };
        for workers in [Some(1), Some(2)] {
            let scores =
                exact_cones_ragged(&ragged, &model, 1e-9, (None, BallNorm::Euclidean), workers)
                    .unwrap();
            assert_eq!(scores.values, [alone[0], pair, alone[2]]);
        }
        for ends in [&[4, 6, 9][..], &[4, 4, 10], &[0, 6, 10], &[6, 4, 10], &[]] {
            let bad = RaggedContacts { ends, ..ragged };
            assert!(matches!(
                exact_cones_ragged(&bad, &model, 1e-9, (None, BallNorm::Euclidean), None),
                Err(Error::InvalidInput { name: "points", .. })
            ));
        }
    }

    /// Wrench systems of different sizes and dimensions score as they do alone, with their
    /// own groups, whatever the workers; a layout that does not add up names its argument.
    #[test]
    fn ragged_closure_grasp_by_grasp() {
        // A closure grasp in R³ (the octahedron), an open one in R², a closure one in R²
        // with a bisense wrench.
        let unisense = [
            1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
            -1.0, 1.0, 0.0, 0.0, 1.0, 0.0, 1.0, -1.0, -1.0,
        ];
        let bisense = [1.0, 0.0];
        let batch = RaggedBatch {
            unisense: &unisense,
            unisense_ends: &[18, 22, 26],
            bisense: &bisense,
            bisense_ends: &[0, 0, 2],
            dims: &[3, 2, 2],
            groups: None,
            first: 0,
        };
        for workers in [Some(1), Some(2)] {
            assert_eq!(
                closure_ragged(&batch, workers).unwrap(),
                [true, false, true]
            );
        }
        let bad = RaggedBatch {
            unisense_ends: &[18, 22, 25],
            ..batch
        };
        assert!(closure_ragged(&bad, None).is_err());
    }

    #[test]
    fn ragged_systems_grasp_by_grasp() {
        use crate::metrics::Metric;
        let octahedron = [
            1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
            -1.0,
        ];
        // A square of the plane with a bisense pair (±e_1 as one bisense wrench), and the
        // octahedron scaled by 2.
        let square = [0.0, 1.0, 0.0, -1.0];
        let bisense = [1.0, 0.0];
        let doubled: Vec<f64> = octahedron.iter().map(|x| 2.0 * x).collect();
        let unisense = [&octahedron[..], &square, &doubled].concat();
        let systems = [
            WrenchSystem::new(3, vec![], octahedron.to_vec()).unwrap(),
            WrenchSystem::new(2, bisense.to_vec(), square.to_vec()).unwrap(),
            WrenchSystem::new(3, vec![], doubled.clone()).unwrap(),
        ];
        let groups: Vec<usize> = [vec![0; 6], vec![0, 1, 1], vec![0, 1, 2, 3, 4, 5]].concat();
        let batch = RaggedBatch {
            unisense: &unisense,
            unisense_ends: &[18, 22, 40],
            bisense: &bisense,
            bisense_ends: &[0, 2, 2],
            dims: &[3, 2, 3],
            groups: None,
            first: 0,
        };
        for metric in [Metric::L1, Metric::Linf] {
            let req = Request::new(metric);
            let alone: Vec<f64> = systems
                .iter()
                .map(|ws| quality(ws, &req).unwrap().value)
                .collect();
            assert!(alone.iter().all(|&v| v > 0.0), "{alone:?}");
            for workers in [Some(1), Some(2)] {
                assert_eq!(quality_ragged(&batch, &req, workers).unwrap().values, alone);
            }
        }
        let req = Request::new(Metric::Hybrid);
        let with_groups = RaggedBatch {
            groups: Some(&groups),
            ..batch
        };
        let starts = [0, 6, 9, 15];
        let alone: Vec<f64> = (0..3)
            .map(|i| {
                let g = &groups[starts[i]..starts[i + 1]];
                quality(&systems[i], &req.groups(g)).unwrap().value
            })
            .collect();
        assert_eq!(
            quality_ragged(&with_groups, &req, Some(2)).unwrap().values,
            alone
        );
        // One group for all is the octahedron's l1 radius, 1/√3; one group per vertex is the
        // zonotope's, the cube [-2, 2]³ for the doubled one (without groups both are cubes).
        assert!((alone[0] - 1.0 / 3f64.sqrt()).abs() < 1e-12, "{alone:?}");
        assert!((alone[2] - 2.0).abs() < 1e-12, "{alone:?}");
        let bad_groups = RaggedBatch {
            groups: Some(&groups[1..]),
            ..batch
        };
        let bad_rows = RaggedBatch {
            unisense_ends: &[18, 21, 40],
            ..batch
        };
        let bad_end = RaggedBatch {
            unisense_ends: &[18, 22, 39],
            ..batch
        };
        let no_dim = RaggedBatch {
            dims: &[3, 0, 3],
            ..batch
        };
        let short = RaggedBatch {
            dims: &[3, 2],
            ..batch
        };
        for (bad, name) in [
            (bad_groups, "groups"),
            (bad_rows, "wrenches"),
            (bad_end, "wrenches"),
            (no_dim, "wrenches"),
            (short, "wrenches"),
        ] {
            match quality_ragged(&bad, &req, None) {
                Err(Error::InvalidInput { name: got, .. }) => assert_eq!(got, name),
                other => panic!("{other:?}"),
            }
        }
    }
}
