//! graspcore-core: exact grasp analysis after B. Mishra, "Grasp Metrics: Optimality and
//! Complexity" (1995). Pure Rust; the Python bindings live in a separate crate.
//!
//! One module per idea of the paper:
//! - wrenches: [`screw`] (A.2), [`wrench`] and [`contact`] (2);
//! - closure: [`closure`](mod@closure) (2.1, 2.5) with certificates either way;
//! - metrics (2.3–2.5): [`metrics`] (the dispatch), [`support`] and [`support_sets`] (support
//!   functions of the feasible wrench sets), [`expand`] (the expansion engine), [`distance`]
//!   (nearest point of a convex set), [`null`] (r_null, d(W*), 2.4 (2)), [`nasty`] (2.4 (5)),
//!   [`pinch`] (exact cones of parallel-jaw grasps), [`brute`] (the reference enumerations of
//!   7.1), [`batch`] (many grasps at once);
//! - linear programming and selection: [`lp`] and [`ray`] (7.2), [`qst`] (Steinitz, 2.7),
//!   [`selection`] (quantitative Steinitz, 3);
//! - [`planar`] (optimal three-finger grasps, 6), [`object`] (the body B, 2.7), [`control`]
//!   (force distributions, 2.1);
//! - support: [`linalg`], [`svd`], [`tol`] (the tolerances), [`parallel`] (thread pools),
//!   [`interrupt`] (Ctrl-C), [`error`].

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
pub mod pinch;
pub mod planar;
pub mod qst;
pub mod ray;
pub mod refine;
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
pub use support_sets::ConeModel;
pub use wrench::WrenchSystem;
