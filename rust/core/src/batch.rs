//! Scoring many grasps at once. Each grasp's wrench system is built transiently from a view of
//! the caller's array inside the parallel map, so memory stays bounded by the input plus one
//! system per worker. Results do not depend on the number of workers: every grasp is scored
//! independently, by the same deterministic code.

use rayon::prelude::*;

use crate::error::{invalid, Error, Result};
use crate::metrics::{quality, Method, Metric};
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
}

impl DenseBatch<'_> {
    fn system(&self, i: usize) -> Result<WrenchSystem> {
        let (n, k, d) = (self.n, self.k, self.dim);
        let uni = self.unisense[i * n * d..(i + 1) * n * d].to_vec();
        let bi = self.bisense[i * k * d..(i + 1) * k * d].to_vec();
        WrenchSystem::new(d, bi, uni)
    }
}

/// Runs `f` on a pool of `workers` threads (`None`: all cores; `Some(1)`: the calling thread).
pub fn with_workers<T: Send>(workers: Option<usize>, f: impl FnOnce() -> T + Send) -> Result<T> {
    match workers {
        Some(0) => Err(invalid("workers", "must be at least 1")),
        Some(1) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(1)
                .use_current_thread()
                .build()
                .map_err(|e| Error::Numerical(e.to_string()))?;
            Ok(pool.install(f))
        }
        Some(w) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(w)
                .build()
                .map_err(|e| Error::Numerical(e.to_string()))?;
            Ok(pool.install(f))
        }
        None => Ok(f()),
    }
}

/// Quality values of every grasp of a dense batch (0 for non-closure).
pub fn quality_dense(
    batch: &DenseBatch<'_>,
    metric: Metric,
    method: Method,
    workers: Option<usize>,
) -> Result<Vec<f64>> {
    let expect_u = batch.count * batch.n * batch.dim;
    let expect_b = batch.count * batch.k * batch.dim;
    if batch.unisense.len() != expect_u {
        return Err(invalid("wrenches", "length does not match (B, n, d)"));
    }
    if batch.bisense.len() != expect_b {
        return Err(invalid("bisense", "length does not match (B, k, d)"));
    }
    with_workers(workers, || {
        (0..batch.count)
            .into_par_iter()
            .map(|i| Ok(quality(&batch.system(i)?, metric, method, None)?.value))
            .collect::<Result<Vec<f64>>>()
    })?
}

/// Quality values of a list of (possibly ragged) wrench systems.
pub fn quality_many(
    systems: &[WrenchSystem],
    metric: Metric,
    method: Method,
    workers: Option<usize>,
) -> Result<Vec<f64>> {
    with_workers(workers, || {
        systems
            .par_iter()
            .map(|ws| Ok(quality(ws, metric, method, None)?.value))
            .collect::<Result<Vec<f64>>>()
    })?
}
