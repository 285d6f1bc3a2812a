//! Fixed-dimension linear programming (paper, section 7.2) for the small dimensions of grasp
//! analysis (d <= 7): `maximize c·x subject to a_i·x <= b_i, |x_j| <= bound`.
//!
//! Two solvers:
//! * [`maximize`], the production solver: a dual simplex on vertices. The box's vertex in the
//!   objective's orthant is dual feasible, so no phase 1 is needed; each pivot brings in a
//!   violated constraint and drops an active one by the dual ratio test, O(m·d + d³) a pivot.
//!   Most-violated entering first, Bland's rule after `2 (m + d)` pivots (no cycling). The
//!   leaving row comes from Harris's two-pass ratio test, which prefers large pivot elements
//!   among near-ties; a pivot that still leaves the basis singular to rounding is undone and
//!   its row set aside until the next pivot succeeds.
//! * [`maximize_seidel`]: Seidel's randomized incremental algorithm, expected O(d! · m) — linear
//!   in m, but its constant (about 5·10³ at d = 6) makes it 10–100× slower here; it is kept as
//!   the independent reference the tests compare the simplex with, and as the fallback should
//!   the simplex hit its pivot cap.
//!
//! The program is `maximize c·x subject to a_i·x <= b_i, |x_j| <= bound`. The box keeps every
//! subproblem bounded; callers choose `bound` so that it does not cut the optimum they need.
//! Constraints are normalised (`|a_i| = 1`) so that the feasibility tolerance is a distance.
//!
//! Seidel's argument needs no uniqueness of the optimum: when the current optimum violates a new
//! constraint, some optimum of the enlarged program lies on that constraint's hyperplane, and the
//! recursion finds one there.

use crate::error::Result;
use crate::tol;

/// Outcome of a linear program.
#[derive(Debug, Clone, PartialEq)]
pub enum LpOutcome {
    Optimal { x: Vec<f64>, value: f64 },
    Infeasible,
}

#[derive(Clone)]
struct Constraint {
    a: Vec<f64>,
    b: f64,
}

/// A small deterministic generator (SplitMix64) for the random constraint order.
pub struct SplitMix(u64);

impl SplitMix {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `0..n` (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Maximises `c·x` subject to `a x <= b` (`a` row-major `(m, d)`, `d = c.len()`) and
/// `|x_j| <= bound`, by the dual simplex; Seidel's algorithm (with `seed`) if it hits its pivot
/// cap. Deterministic. Every solver here polls [`crate::interrupt`] (a pivot over 10⁶ rows takes
/// milliseconds): `Err` only when the computation was stopped.
pub fn maximize(c: &[f64], a: &[f64], b: &[f64], bound: f64, seed: u64) -> Result<LpOutcome> {
    match dual_simplex(c, a, b, bound)? {
        Some((outcome, _)) => Ok(outcome),
        None => maximize_seidel(c, a, b, bound, seed),
    }
}

/// [`maximize`] by the dual simplex alone, for programs beyond the fixed dimensions, where
/// Seidel's fallback would cost like d!: `None` when the simplex gives up (its pivot cap, or a
/// singular basis).
pub fn maximize_by_simplex(
    c: &[f64],
    a: &[f64],
    b: &[f64],
    bound: f64,
) -> Result<Option<LpOutcome>> {
    Ok(dual_simplex(c, a, b, bound)?.map(|(outcome, _)| outcome))
}

/// The optimum of [`maximize_with_duals`]: x, c·x, and the multipliers y_i >= 0 of the active
/// general constraints (`c = Σ y_i a_i` over them plus the box faces), as (row, y_i) pairs.
#[derive(Debug, Clone, PartialEq)]
pub struct Vertex {
    pub x: Vec<f64>,
    pub value: f64,
    pub duals: Vec<(usize, f64)>,
}

/// [`maximize`] with the optimal dual multipliers, from the dual simplex alone: `None` when it
/// could not finish (pivot cap or a singular basis) or the program is infeasible.
pub fn maximize_with_duals(c: &[f64], a: &[f64], b: &[f64], bound: f64) -> Result<Option<Vertex>> {
    Ok(match dual_simplex(c, a, b, bound)? {
        Some((LpOutcome::Optimal { x, value }, duals)) => Some(Vertex { x, value, duals }),
        _ => None,
    })
}

/// The multipliers of an optimal basis' general rows, as (row, y_i) pairs.
type Duals = Vec<(usize, f64)>;

/// The dual simplex of [`maximize`] with the multipliers of the optimal basis' general rows;
/// `None` when the pivot cap is reached.
fn dual_simplex(c: &[f64], a: &[f64], b: &[f64], bound: f64) -> Result<Option<(LpOutcome, Duals)>> {
    let d = c.len();
    if d == 0 {
        let outcome = if b.iter().all(|&bi| bi >= -tol::LP * bound) {
            LpOutcome::Optimal {
                x: Vec::new(),
                value: 0.0,
            }
        } else {
            LpOutcome::Infeasible
        };
        return Ok(Some((outcome, Vec::new())));
    }
    let eps = tol::LP * bound;
    let mut origin: Vec<usize> = Vec::with_capacity(b.len());
    let mut norms: Vec<f64> = Vec::with_capacity(b.len());
    // Rows: the m general constraints (normalised), then the 2d box faces.
    let mut rows_a: Vec<f64> = Vec::with_capacity((b.len() + 2 * d) * d);
    let mut rows_b: Vec<f64> = Vec::with_capacity(b.len() + 2 * d);
    for (i, (row, &bi)) in a.chunks_exact(d).zip(b).enumerate() {
        let n = crate::linalg::norm(row);
        if n <= 1e-14 * (1.0 + bi.abs()) {
            if bi < -eps {
                return Ok(Some((LpOutcome::Infeasible, Vec::new())));
            }
            continue;
        }
        rows_a.extend(row.iter().map(|x| x / n));
        rows_b.push(bi / n);
        origin.push(i);
        norms.push(n);
    }
    let general = rows_b.len();
    for j in 0..d {
        for sign in [1.0, -1.0] {
            let mut e = vec![0.0; d];
            e[j] = sign;
            rows_a.extend_from_slice(&e);
            rows_b.push(bound);
        }
    }
    // Start: the box vertex the objective prefers (dual feasible: y_j = |c_j| >= 0).
    let mut active: Vec<usize> = (0..d)
        .map(|j| general + 2 * j + usize::from(c[j] < 0.0))
        .collect();
    let total = rows_b.len();
    let cap = 50 * (total + d);
    let bland_after = 2 * (total + d);
    let mut lu = Lu::new(d);
    // The basis inverse M = A_B⁻¹ (row-major, column k for basis position k), updated by one
    // rank-one pivot per iteration (O(d²)) and refactored from scratch every REFRESH pivots,
    // on a small pivot element, and before an optimum is accepted.
    let mut inv = vec![0.0; d * d];
    for (j, &i) in active.iter().enumerate() {
        inv[j * d + j] = rows_a[i * d + j]; // the start basis is diag(±1): its own inverse
    }
    let mut since_refresh = 0usize;
    let c_norm = crate::linalg::norm(c);
    // Rows whose pivot made the basis singular, skipped until the next pivot succeeds.
    let mut set_aside: Vec<usize> = Vec::new();
    let mut x = vec![0.0; d];
    let mut y = vec![0.0; d];
    let mut w = vec![0.0; d];
    for iter in 0..cap {
        crate::interrupt::poll()?;
        for (r, xr) in x.iter_mut().enumerate() {
            let row = &inv[r * d..(r + 1) * d];
            *xr = active.iter().zip(row).map(|(&i, m)| m * rows_b[i]).sum();
        }
        let bland = iter >= bland_after;
        let mut entering = price(&rows_a, &rows_b, &x, eps, bland);
        if entering.is_some_and(|e| set_aside.contains(&e)) {
            // None: only rows whose pivots are singular to rounding are violated.
            let Some(e) = price_except(&rows_a, &rows_b, &x, eps, bland, &set_aside) else {
                return Ok(None);
            };
            entering = Some(e);
        }
        if entering.is_none() && since_refresh > 0 {
            // Confirm the optimum on a fresh inverse (rank-one updates accumulate rounding).
            if !refresh(&mut lu, &mut inv, &active, &rows_a) {
                return Ok(None);
            }
            since_refresh = 0;
            continue;
        }
        // Dual multipliers y = M^T c (A_Bᵀ y = c).
        transposed_product(&inv, c, &mut y);
        let Some(e) = entering else {
            let value = crate::linalg::dot(c, &x);
            // Multipliers of the normalised rows, returned for the caller's rows (a_i / n_i).
            let duals = active
                .iter()
                .zip(&y)
                .filter(|(&i, _)| i < general)
                .map(|(&i, &yi)| (origin[i], yi.max(0.0) / norms[i]))
                .collect();
            return Ok(Some((LpOutcome::Optimal { x, value }, duals)));
        };
        // The entering row in the basis: w = M^T a_e (A_Bᵀ w = a_e).
        transposed_product(&inv, &rows_a[e * d..(e + 1) * d], &mut w);
        let Some(k) = leaving(&w, &y, &active, c_norm, bland) else {
            return Ok(Some((LpOutcome::Infeasible, Vec::new())));
        };
        let left = std::mem::replace(&mut active[k], e);
        since_refresh += 1;
        if w[k] < 1e-6 || since_refresh >= REFRESH {
            if !refresh(&mut lu, &mut inv, &active, &rows_a) {
                // On a degenerate program the only pivot can be 1e-12, rounding of a zero:
                // the basis it makes is singular. Undo it and let another violated row enter.
                active[k] = left;
                if !refresh(&mut lu, &mut inv, &active, &rows_a) {
                    return Ok(None);
                }
                set_aside.push(e);
                since_refresh = 0;
                continue;
            }
            set_aside.clear();
            since_refresh = 0;
        } else {
            set_aside.clear();
            // Row k of A_B becomes a_e: column k of M is divided by w_k and every other column j
            // loses w_j / w_k of it (Sherman–Morrison, with a_e·M e_j = w_j).
            let wk = w[k];
            for r in 0..d {
                let row = &mut inv[r * d..(r + 1) * d];
                let mk = row[k] / wk;
                for (j, m) in row.iter_mut().enumerate() {
                    *m -= mk * w[j];
                }
                row[k] = mk;
            }
        }
    }
    Ok(None)
}

/// The dual ratio test: the basis position whose multiplier reaches zero first as the entering
/// row comes in, or `None` when no position can leave (the program is infeasible).
///
/// Harris's two passes: the first finds the step the multipliers allow when each may go
/// `DUAL_SLACK · |c|` below zero; the second takes, among the positions whose ratio is within
/// that step, the one with the largest pivot element (under Bland's rule, the first row). A
/// textbook ratio test takes the smallest ratio whatever its pivot, and on degenerate programs
/// (many multipliers at zero) that pivot can be 1e-12: the next basis is singular to rounding.
/// Positions with pivots below `STABLE_PIVOT` are used only when no other can leave.
fn leaving(w: &[f64], y: &[f64], active: &[usize], c_norm: f64, bland: bool) -> Option<usize> {
    let slack = DUAL_SLACK * c_norm;
    for floor in [STABLE_PIVOT, TINY_PIVOT] {
        let step = w
            .iter()
            .zip(y)
            .filter(|(&wk, _)| wk > floor)
            .map(|(&wk, &yk)| (yk.max(0.0) + slack) / wk)
            .fold(f64::INFINITY, f64::min);
        if step == f64::INFINITY {
            continue;
        }
        let within = (0..w.len()).filter(|&k| w[k] > floor && y[k].max(0.0) / w[k] <= step);
        return if bland {
            within.min_by_key(|&k| active[k])
        } else {
            within.max_by(|&a, &b| w[a].total_cmp(&w[b]).then(active[b].cmp(&active[a])))
        };
    }
    None
}

/// [`price`] over the rows not in `except`, without the fixed-dimension loops (rarely needed).
fn price_except(
    rows_a: &[f64],
    rows_b: &[f64],
    x: &[f64],
    eps: f64,
    bland: bool,
    except: &[usize],
) -> Option<usize> {
    let violation = |i: usize| {
        let row = &rows_a[i * x.len()..(i + 1) * x.len()];
        crate::linalg::dot(row, x) - rows_b[i]
    };
    let mut candidates = (0..rows_b.len()).filter(|i| !except.contains(i) && violation(*i) > eps);
    if bland {
        candidates.next()
    } else {
        candidates.max_by(|&a, &b| violation(a).total_cmp(&violation(b)).then(b.cmp(&a)))
    }
}

/// The relative amount by which [`leaving`] lets a multiplier go negative.
const DUAL_SLACK: f64 = 1e-12;

/// Pivot elements below this are avoided (the rows are unit vectors, so this is relative).
const STABLE_PIVOT: f64 = 1e-9;

/// Pivot elements at or below this never leave.
const TINY_PIVOT: f64 = 1e-12;

/// The entering row: a violated constraint (`a_i·x - b_i > eps`), the most violated one, or
/// under Bland's rule the first. The scan is most of an iteration's cost, so the common
/// dimensions get a loop over fixed-size rows that the compiler unrolls.
fn price(rows_a: &[f64], rows_b: &[f64], x: &[f64], eps: f64, bland: bool) -> Option<usize> {
    fn scan(
        rows: std::slice::ChunksExact<'_, f64>,
        rows_b: &[f64],
        dot: impl Fn(&[f64]) -> f64,
        eps: f64,
        bland: bool,
    ) -> Option<usize> {
        let mut entering = None;
        let mut worst = eps;
        for (i, (r, &bi)) in rows.zip(rows_b).enumerate() {
            let v = dot(r) - bi;
            if v > worst {
                entering = Some(i);
                if bland {
                    break;
                }
                worst = v;
            }
        }
        entering
    }
    fn fixed<const D: usize>(
        rows_a: &[f64],
        rows_b: &[f64],
        x: &[f64],
        eps: f64,
        bland: bool,
    ) -> Option<usize> {
        let x: [f64; D] = x.try_into().ok()?;
        let dot = |r: &[f64]| (0..D).map(|k| r[k] * x[k]).sum::<f64>();
        scan(rows_a.chunks_exact(D), rows_b, dot, eps, bland)
    }
    match x.len() {
        2 => fixed::<2>(rows_a, rows_b, x, eps, bland),
        3 => fixed::<3>(rows_a, rows_b, x, eps, bland),
        4 => fixed::<4>(rows_a, rows_b, x, eps, bland),
        5 => fixed::<5>(rows_a, rows_b, x, eps, bland),
        6 => fixed::<6>(rows_a, rows_b, x, eps, bland),
        7 => fixed::<7>(rows_a, rows_b, x, eps, bland),
        d => scan(
            rows_a.chunks_exact(d),
            rows_b,
            |r| crate::linalg::dot(r, x),
            eps,
            bland,
        ),
    }
}

/// Pivots between two refactorisations of the basis inverse.
const REFRESH: usize = 24;

/// `out = Mᵀ v` for the row-major `d × d` matrix M.
fn transposed_product(m: &[f64], v: &[f64], out: &mut [f64]) {
    let d = v.len();
    out.iter_mut().for_each(|o| *o = 0.0);
    for (r, &vr) in v.iter().enumerate() {
        for (o, &mrk) in out.iter_mut().zip(&m[r * d..(r + 1) * d]) {
            *o += mrk * vr;
        }
    }
}

/// Recomputes the basis inverse from the active rows by LU; false when the basis is singular.
fn refresh(lu: &mut Lu, inv: &mut [f64], active: &[usize], rows_a: &[f64]) -> bool {
    let d = lu.d;
    for (k, &i) in active.iter().enumerate() {
        lu.a[k * d..(k + 1) * d].copy_from_slice(&rows_a[i * d..(i + 1) * d]);
    }
    if !lu.factor() {
        return false;
    }
    let mut col = vec![0.0; d];
    for j in 0..d {
        col.iter_mut()
            .enumerate()
            .for_each(|(r, c)| *c = f64::from(r == j));
        lu.solve(&mut col);
        for (r, &v) in col.iter().enumerate() {
            inv[r * d + j] = v;
        }
    }
    true
}

/// An LU factorisation with partial pivoting of a small `d x d` row-major matrix, reused across
/// pivots without allocation.
struct Lu {
    d: usize,
    a: Vec<f64>,
    perm: Vec<usize>,
    scratch: Vec<f64>,
}

impl Lu {
    fn new(d: usize) -> Self {
        Lu {
            d,
            a: vec![0.0; d * d],
            perm: (0..d).collect(),
            scratch: vec![0.0; d],
        }
    }

    /// Factors `a` in place (P A = L U, unit L); false when singular.
    fn factor(&mut self) -> bool {
        let d = self.d;
        let a = &mut self.a;
        for (k, p) in self.perm.iter_mut().enumerate() {
            *p = k;
        }
        for k in 0..d {
            let mut p = k;
            for i in (k + 1)..d {
                if a[i * d + k].abs() > a[p * d + k].abs() {
                    p = i;
                }
            }
            if a[p * d + k].abs() < 1e-14 {
                return false;
            }
            if p != k {
                for j in 0..d {
                    a.swap(k * d + j, p * d + j);
                }
                self.perm.swap(k, p);
            }
            let piv = a[k * d + k];
            for i in (k + 1)..d {
                let f = a[i * d + k] / piv;
                a[i * d + k] = f;
                if f != 0.0 {
                    for j in (k + 1)..d {
                        a[i * d + j] -= f * a[k * d + j];
                    }
                }
            }
        }
        true
    }

    /// `x <- A⁻¹ x`.
    fn solve(&mut self, x: &mut [f64]) {
        let d = self.d;
        let a = &self.a;
        for (k, &p) in self.perm.iter().enumerate() {
            self.scratch[k] = x[p];
        }
        let v = &mut self.scratch;
        for i in 0..d {
            let s: f64 = (0..i).map(|j| a[i * d + j] * v[j]).sum();
            v[i] -= s;
        }
        for i in (0..d).rev() {
            let s: f64 = ((i + 1)..d).map(|j| a[i * d + j] * v[j]).sum();
            v[i] = (v[i] - s) / a[i * d + i];
        }
        x.copy_from_slice(v);
    }
}

/// Seidel's algorithm for the program of [`maximize`]. The constraint order is shuffled with
/// `seed`; the result is deterministic for a given seed. It polls [`crate::interrupt`] at every
/// recursion (a violated constraint).
pub fn maximize_seidel(
    c: &[f64],
    a: &[f64],
    b: &[f64],
    bound: f64,
    seed: u64,
) -> Result<LpOutcome> {
    let d = c.len();
    let eps = tol::LP * bound;
    let mut cons = Vec::with_capacity(b.len());
    for (row, &bi) in a.chunks_exact(d.max(1)).zip(b) {
        match normalised(row.to_vec(), bi, eps) {
            Normalised::Keep(k) => cons.push(k),
            Normalised::Redundant => {}
            Normalised::Infeasible => return Ok(LpOutcome::Infeasible),
        }
    }
    let mut rng = SplitMix::new(seed);
    for i in (1..cons.len()).rev() {
        let j = rng.below(i + 1);
        cons.swap(i, j);
    }
    Ok(match solve(c, &cons, bound, eps)? {
        Some(x) => {
            let value = crate::linalg::dot(c, &x);
            LpOutcome::Optimal { x, value }
        }
        None => LpOutcome::Infeasible,
    })
}

enum Normalised {
    Keep(Constraint),
    Redundant,
    Infeasible,
}

fn normalised(mut a: Vec<f64>, b: f64, eps: f64) -> Normalised {
    let n = crate::linalg::norm(&a);
    if n <= 1e-14 * (1.0 + b.abs()) || n == 0.0 {
        return if b < -eps {
            Normalised::Infeasible
        } else {
            Normalised::Redundant
        };
    }
    a.iter_mut().for_each(|x| *x /= n);
    Normalised::Keep(Constraint { a, b: b / n })
}

/// The optimum of the box alone: each coordinate at the bound its objective sign prefers.
fn box_optimum(c: &[f64], bound: f64) -> Vec<f64> {
    c.iter()
        .map(|&cj| {
            if cj > 0.0 {
                bound
            } else if cj < 0.0 {
                -bound
            } else {
                0.0
            }
        })
        .collect()
}

/// The optimum of `cons` and the box, `None` when infeasible.
fn solve(c: &[f64], cons: &[Constraint], bound: f64, eps: f64) -> Result<Option<Vec<f64>>> {
    let d = c.len();
    if d == 0 {
        return Ok(cons.iter().all(|h| h.b >= -eps).then(Vec::new));
    }
    if d == 1 {
        return Ok(solve_1d(c[0], cons, bound, eps));
    }
    let mut x = box_optimum(c, bound);
    for i in 0..cons.len() {
        let h = &cons[i];
        if crate::linalg::dot(&h.a, &x) <= h.b + eps {
            continue;
        }
        crate::interrupt::poll()?;
        match on_hyperplane(c, h, &cons[..i], bound, eps)? {
            Some(on) => x = on,
            None => return Ok(None),
        }
    }
    Ok(Some(x))
}

/// Optimum of `cons` and the box restricted to `h.a · x = h.b`, by eliminating the coordinate
/// with the largest coefficient in `h.a`.
fn on_hyperplane(
    c: &[f64],
    h: &Constraint,
    cons: &[Constraint],
    bound: f64,
    eps: f64,
) -> Result<Option<Vec<f64>>> {
    let d = c.len();
    let k = (0..d)
        .max_by(|&i, &j| h.a[i].abs().total_cmp(&h.a[j].abs()))
        .expect("d >= 1");
    let ak = h.a[k];
    // x_k = (h.b - Σ_{j≠k} h.a_j x_j) / ak
    let reduce = |g: &[f64]| -> Vec<f64> {
        (0..d)
            .filter(|&j| j != k)
            .map(|j| g[j] - g[k] * h.a[j] / ak)
            .collect()
    };
    let c_sub = reduce(c);
    let mut sub = Vec::with_capacity(cons.len() + 2);
    // The eliminated coordinate's box, x_k <= bound and -x_k <= bound, becomes two constraints.
    for sign in [1.0, -1.0] {
        let mut g = vec![0.0; d];
        g[k] = sign;
        let a = reduce(&g);
        let b = bound - sign * h.b / ak;
        match normalised(a, b, eps) {
            Normalised::Keep(kc) => sub.push(kc),
            Normalised::Redundant => {}
            Normalised::Infeasible => return Ok(None),
        }
    }
    for g in cons {
        let a = reduce(&g.a);
        let b = g.b - g.a[k] * h.b / ak;
        match normalised(a, b, eps) {
            Normalised::Keep(kc) => sub.push(kc),
            Normalised::Redundant => {}
            Normalised::Infeasible => return Ok(None),
        }
    }
    let Some(y) = solve(&c_sub, &sub, bound, eps)? else {
        return Ok(None);
    };
    let mut x = Vec::with_capacity(d);
    let mut yi = y.iter();
    for j in 0..d {
        if j == k {
            x.push(0.0);
        } else {
            x.push(*yi.next().expect("d - 1 values"));
        }
    }
    let s: f64 = (0..d).filter(|&j| j != k).map(|j| h.a[j] * x[j]).sum();
    x[k] = (h.b - s) / ak;
    Ok(Some(x))
}

fn solve_1d(c: f64, cons: &[Constraint], bound: f64, eps: f64) -> Option<Vec<f64>> {
    let (mut lo, mut hi) = (-bound, bound);
    for h in cons {
        let a = h.a[0];
        if a > 0.0 {
            hi = hi.min(h.b / a);
        } else if a < 0.0 {
            lo = lo.max(h.b / a);
        } else if h.b < -eps {
            return None;
        }
    }
    if lo > hi + eps {
        return None;
    }
    if lo > hi {
        let mid = 0.5 * (lo + hi);
        return Some(vec![mid]);
    }
    let x = if c > 0.0 {
        hi
    } else if c < 0.0 {
        lo
    } else {
        0.0f64.clamp(lo, hi)
    };
    Some(vec![x])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simplex_and_seidel_agree_on_degenerate_cones() {
        // Many constraints through the origin (the closure LP's shape).
        let mut rng = SplitMix::new(9);
        for _ in 0..200 {
            let d = 2 + rng.below(5);
            let m = d + rng.below(30);
            let a: Vec<f64> = (0..m * d).map(|_| rng.unit() - 0.5).collect();
            let b = vec![0.0; m];
            let c: Vec<f64> = (0..d).map(|_| rng.unit() - 0.5).collect();
            let s = value(&maximize(&c, &a, &b, 1.0, 1).unwrap());
            let z = value(&maximize_seidel(&c, &a, &b, 1.0, 1).unwrap());
            assert!((s - z).abs() < 1e-9, "{s} vs {z}");
        }
    }

    fn value(o: &LpOutcome) -> f64 {
        match o {
            LpOutcome::Optimal { value, .. } => *value,
            LpOutcome::Infeasible => f64::NAN,
        }
    }

    #[test]
    fn triangle() {
        // max x + y s.t. x + 2y <= 4, 3x + y <= 6, x, y >= 0
        let a = [1.0, 2.0, 3.0, 1.0, -1.0, 0.0, 0.0, -1.0];
        let b = [4.0, 6.0, 0.0, 0.0];
        let o = maximize(&[1.0, 1.0], &a, &b, 100.0, 1).unwrap();
        assert!((value(&o) - 2.8).abs() < 1e-9, "{o:?}");
    }

    #[test]
    fn infeasible() {
        let a = [1.0, 0.0, -1.0, 0.0];
        let b = [-1.0, -1.0];
        assert_eq!(
            maximize(&[1.0, 0.0], &a, &b, 10.0, 3).unwrap(),
            LpOutcome::Infeasible
        );
    }

    #[test]
    fn degenerate_cone_through_origin() {
        // max x+y+z s.t. x,y,z <= 0 (all through the origin), box 1: optimum 0.
        let a = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
        let b = [0.0; 4];
        for seed in 0..20 {
            let o = maximize(&[1.0, 1.0, 1.0], &a, &b, 1.0, seed).unwrap();
            assert!(value(&o).abs() < 1e-9);
        }
    }
}
