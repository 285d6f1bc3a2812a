//! graspcore-core: exact grasp analysis after B. Mishra, "Grasp Metrics: Optimality and
//! Complexity" (1995). Pure Rust; the Python bindings live in a separate crate.
//!
//! One module per idea of the paper:
//! [`screw`] (A.2), [`wrench`] and [`contact`] (2), [`lp`] (fixed-dimension LP, 7.2),
//! [`closure`](mod@closure) (2.1, 2.5), [`support`] (support functions of feasible wrench sets, 2.3),
//! [`distance`] (nearest point of a convex set), [`brute`] (the enumerations of 7.1),
//! [`metrics`] (2.3–2.5), [`object`] (meshes of the body B, 2.7), [`qst`] (Steinitz
//! selection, 2.7 and 3), [`selection`] (quantitative Steinitz: B.K.P., K.M.Y., 3 and 7.2).

pub mod batch;
pub mod brute;
pub mod closure;
pub mod contact;
pub mod control;
pub mod distance;
pub mod error;
pub mod expand;
#[cfg(test)]
mod fixtures;
pub mod interrupt;
pub mod linalg;
pub mod lp;
pub mod metrics;
pub mod nasty;
pub mod null;
pub mod object;
pub mod parallel;
pub mod planar;
pub mod qst;
pub mod ray;
pub mod screw;
pub mod selection;
pub mod support;
pub mod support_sets;
pub mod svd;
pub mod tol;
pub mod wrench;

pub use closure::{closure, Closure};
pub use contact::{contact_wrenches, ContactModel, ContactWrenches};
pub use error::{Error, Result};
pub use metrics::{quality, Method, Metric, Quality, Request};
pub use wrench::WrenchSystem;
