//! The expansion engine: the residual radius `r = min_{|u|=1} h_G(u)` of any feasible wrench set
//! G given by its support function (paper 2.3–2.4; DESIGN.md, "The one seam").
//!
//! # Algorithm
//! An expanding polytope in d dimensions — EPA generalised from collision detection, as used for
//! grasp quality by Borst, Fischer and Hirzinger (ICRA 2004) and Zheng (IEEE T-RO 2013):
//!
//! 1. **Start.** An inner full-dimensional simplex of support points: the extreme points of G in
//!    ±v, where v is each time a direction orthogonal to the affine span of the points found so
//!    far. If G's width along such a v is below the geometric tolerance, G is flat (not
//!    full-dimensional) and `r = 0`.
//! 2. **Expand.** The inner polytope P = conv(support points) ⊆ G keeps its (simplicial) facets
//!    in a priority queue by offset. Pop the nearest facet F, with outer unit normal n and offset
//!    o, and query the support point x of G along n. Then `o <= r_P <= r <= h(n)`, so
//!    `lower = o` and `upper = min h over queried normals` bracket r at every step. If
//!    `h(n) <= o + eps`, F lies on a facet of G and the bracket is closed: exact, stop.
//!    Otherwise x is inserted by beneath–beyond: the facets x is strictly beyond (by more than
//!    eps) are found by a search from F, removed, and the horizon's ridges are coned to x.
//! 3. **Outside.** If a queried `h(n)` is negative, the origin is outside G (the grasp is not
//!    closure): `r = 0` and the signed value is `-dist(0, G)` by Wolfe's algorithm
//!    ([`crate::distance`]), as the paper's metrics are only defined for closure grasps.
//!
//! For polytopes (χ_con, χ_max, χ_hyb of 2.3) every inserted point is a new vertex of G, so the
//! expansion ends after finitely many steps with the exact minimum facet — the quantity the
//! paper's O(n^7) enumeration of 7.1 computes. For smooth sets (χ_2 of 2.4 (1), exact Coulomb
//! cones) it stops when the relative gap `(upper - lower) / upper` reaches
//! [`ExpandOptions::tolerance`].
//!
//! # Degenerate geometry
//! The friction cones of a grasp put all edges of one cone on a 2-plane, so the facets of G carry
//! many coplanar points. A point is *visible* from a facet only when it lies beyond the facet's
//! hyperplane by more than `eps = 1e-10 · scale` ([`crate::tol::SIDE`]); a point within eps of
//! the hyperplane of the nearest facet makes that facet final instead of being inserted. Points
//! coplanar with a non-visible facet extend it (the new facet is coplanar with it), which keeps the
//! complex a valid triangulation. Every insertion is checked (non-degenerate new facets, consistent
//! adjacency, local convexity at the horizon) before it is committed; a failed check, the iteration
//! cap or the facet cap ends the expansion with the current bracket and `exact == false`, never a
//! hang or a panic.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::distance::nearest_point;
use crate::error::{invalid, Error, Result};
use crate::linalg::{dot, norm};
use crate::support::SupportSet;
use crate::tol;

/// Stopping rules of the expansion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExpandOptions {
    /// Relative gap `(upper - lower) / upper` at which a smooth set's expansion stops. Polytopes
    /// normally end exactly before the gap gets this small.
    pub tolerance: f64,
    /// The most support queries of the expansion.
    pub max_iterations: usize,
    /// The most facets the inner polytope may allocate (bounds memory).
    pub max_facets: usize,
}

impl Default for ExpandOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-9,
            max_iterations: 100_000,
            max_facets: 2_000_000,
        }
    }
}

/// The result of an expansion.
#[derive(Debug, Clone, PartialEq)]
pub struct Expansion {
    /// A lower bound of the residual radius r (0 when the origin is not interior).
    pub lower: f64,
    /// An upper bound of r: the smallest support value queried (0 when not interior).
    pub upper: f64,
    /// `min_{|u|=1} h(u)`: r when the origin is interior, else `-dist(0, G)` (0 on the boundary).
    pub signed: f64,
    /// Unit direction u of the smallest support value: the weakest wrench direction.
    pub direction: Vec<f64>,
    /// Support points spanning the limiting facet (or the nearest face when outside).
    pub support_points: Vec<Vec<f64>>,
    /// Support queries made by the expansion.
    pub iterations: usize,
    /// Whether the bracket closed within the geometric tolerance (always, for polytopes, unless a
    /// cap was hit or a numerical check failed).
    pub exact: bool,
}

impl Expansion {
    /// The residual radius reported as the metric value: `upper`, which the engine attains.
    pub fn value(&self) -> f64 {
        self.upper
    }
    /// Whether the origin is interior to G (the grasp is closure under the metric).
    pub fn closed(&self) -> bool {
        self.lower > 0.0
    }
}

/// The residual radius of `set` by the expanding polytope (module docs).
pub fn residual_radius(set: &dyn SupportSet, opts: &ExpandOptions) -> Result<Expansion> {
    let d = set.dim();
    if d == 0 {
        return Err(invalid("set", "dimension must be at least 1"));
    }
    if !(opts.tolerance >= 0.0 && opts.tolerance.is_finite()) {
        return Err(invalid("tolerance", "must be finite and >= 0"));
    }
    let scale = set.scale();
    if !scale.is_finite() || scale < 0.0 {
        return Err(invalid("set", "scale is not finite"));
    }
    if scale == 0.0 {
        // G = {0} or empty: nothing to expand.
        return Ok(Expansion {
            lower: 0.0,
            upper: 0.0,
            signed: 0.0,
            direction: unit_axis(d, 0),
            support_points: Vec::new(),
            iterations: 0,
            exact: true,
        });
    }
    let eps = tol::SIDE * scale;
    let mut oracle = Oracle { set, calls: 0 };
    let simplex = match initial_simplex(&mut oracle, d, eps)? {
        Start::Flat(normal) => return flat(set, normal, oracle.calls),
        Start::Full(points) => points,
    };
    let mut poly = match Polytope::new(d, simplex, eps) {
        Some(p) => p,
        None => return Err(Error::Numerical("degenerate initial simplex".into())),
    };
    let mut best = (f64::INFINITY, unit_axis(d, 0));
    let mut point = vec![0.0; d];
    loop {
        let Some((lower, f)) = poly.pop() else {
            return Err(Error::Numerical("expansion lost its facets".into()));
        };
        let normal = poly.normal(f).to_vec();
        let h = oracle.support(&normal, &mut point)?;
        if h < best.0 {
            best = (h, normal.clone());
        }
        let upper = best.0;
        if upper < -eps {
            return outside(set, oracle.calls);
        }
        let final_facet = h <= lower + eps;
        let converged = lower > 0.0 && upper - lower <= opts.tolerance * upper;
        let capped = oracle.calls >= opts.max_iterations || poly.n_facets() >= opts.max_facets;
        let stuck = !(final_facet || converged || capped) && {
            let pi = poly.add_point(&point);
            !poly.insert(pi, f)
        };
        if final_facet || converged || capped || stuck {
            if upper <= eps {
                // The origin is on the boundary (or outside by less than eps).
                return outside(set, oracle.calls);
            }
            let exact = upper - lower <= eps;
            return Ok(Expansion {
                lower: lower.max(0.0).min(upper),
                upper,
                signed: upper,
                support_points: poly.points_on(&best.1, upper),
                direction: best.1,
                iterations: oracle.calls,
                exact,
            });
        }
    }
}

/// `e_i` in R^d.
fn unit_axis(d: usize, i: usize) -> Vec<f64> {
    let mut e = vec![0.0; d];
    e[i] = 1.0;
    e
}

/// Counts support queries and rejects non-finite support values.
struct Oracle<'a> {
    set: &'a dyn SupportSet,
    calls: usize,
}

impl Oracle<'_> {
    fn support(&mut self, u: &[f64], point: &mut [f64]) -> Result<f64> {
        self.calls += 1;
        let h = self.set.support(u, point);
        if h.is_finite() && point.iter().all(|x| x.is_finite()) {
            Ok(h)
        } else {
            Err(invalid(
                "set",
                "support function is not finite (NaN or inf in the input?)",
            ))
        }
    }
}

/// The result when the origin is not interior: `r = 0`, `signed = -dist(0, G)` (0 when the
/// distance is within the radius tolerance).
fn outside(set: &dyn SupportSet, calls: usize) -> Result<Expansion> {
    let d = set.dim();
    let np = nearest_point(set);
    let scale = set.scale();
    let (signed, direction) = if np.distance > tol::RADIUS * scale {
        let u: Vec<f64> = np.point.iter().map(|x| -x / np.distance).collect();
        (-np.distance, u)
    } else {
        // On the boundary: the weakest direction is the outer normal there, which the
        // (possibly tiny) nearest point still indicates when it is non-zero.
        let n = norm(&np.point);
        let u = if n > 0.0 {
            np.point.iter().map(|x| -x / n).collect()
        } else {
            unit_axis(d, 0)
        };
        (0.0, u)
    };
    Ok(Expansion {
        lower: 0.0,
        upper: 0.0,
        signed,
        direction,
        support_points: np.corral,
        iterations: calls,
        exact: true,
    })
}

/// The result for a flat G, lying within eps of a hyperplane with unit normal `normal`.
fn flat(set: &dyn SupportSet, normal: Vec<f64>, calls: usize) -> Result<Expansion> {
    let mut e = outside(set, calls)?;
    if e.signed == 0.0 {
        // The origin is in the flat set: the weakest direction is the side of smaller support.
        let neg: Vec<f64> = normal.iter().map(|x| -x).collect();
        e.direction = if set.support_value(&normal) <= set.support_value(&neg) {
            normal
        } else {
            neg
        };
    }
    Ok(e)
}

enum Start {
    /// d + 1 affinely independent support points, row-major.
    Full(Vec<f64>),
    /// G lies within eps of a hyperplane with this unit normal.
    Flat(Vec<f64>),
}

/// Extreme points of G along directions orthogonal to the affine span found so far.
fn initial_simplex(oracle: &mut Oracle, d: usize, eps: f64) -> Result<Start> {
    let mut pts: Vec<f64> = Vec::with_capacity((d + 1) * d);
    let mut basis: Vec<f64> = Vec::with_capacity(d * d);
    let mut a = vec![0.0; d];
    let mut b = vec![0.0; d];
    for k in 0..d {
        let v = complement_direction(&basis, d);
        let neg: Vec<f64> = v.iter().map(|x| -x).collect();
        let ha = oracle.support(&v, &mut a)?;
        let hb = oracle.support(&neg, &mut b)?;
        if ha + hb <= 2.0 * eps {
            return Ok(Start::Flat(v));
        }
        if k == 0 {
            pts.extend_from_slice(&a);
            pts.extend_from_slice(&b);
            let diff: Vec<f64> = a.iter().zip(&b).map(|(x, y)| x - y).collect();
            push_orthonormal(&mut basis, diff, d);
        } else {
            let base = dot(&v, &pts[..d]);
            let chosen = if ha - base >= hb + base { &a } else { &b };
            let diff: Vec<f64> = chosen.iter().zip(&pts[..d]).map(|(x, y)| x - y).collect();
            pts.extend_from_slice(chosen);
            push_orthonormal(&mut basis, diff, d);
        }
    }
    Ok(Start::Full(pts))
}

/// A unit vector orthogonal to the orthonormal rows of `basis`: the coordinate axis farthest
/// from their span, projected.
fn complement_direction(basis: &[f64], d: usize) -> Vec<f64> {
    let mut best = (0, f64::NEG_INFINITY);
    for j in 0..d {
        let residual = 1.0 - basis.chunks_exact(d).map(|b| b[j] * b[j]).sum::<f64>();
        if residual > best.1 {
            best = (j, residual);
        }
    }
    let mut v = unit_axis(d, best.0);
    orthogonalise(&mut v, basis, d);
    let n = norm(&v);
    v.iter_mut().for_each(|x| *x /= n);
    v
}

fn orthogonalise(v: &mut [f64], basis: &[f64], d: usize) {
    for _ in 0..2 {
        for b in basis.chunks_exact(d) {
            let c = dot(v, b);
            v.iter_mut().zip(b).for_each(|(x, y)| *x -= c * y);
        }
    }
}

fn push_orthonormal(basis: &mut Vec<f64>, mut v: Vec<f64>, d: usize) {
    orthogonalise(&mut v, basis, d);
    let n = norm(&v);
    if n > 0.0 {
        basis.extend(v.iter().map(|x| x / n));
    }
}

/// A facet in the priority queue: smallest offset first, ties by id (deterministic).
#[derive(Debug, Clone, Copy)]
struct Entry {
    offset: f64,
    id: u32,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .offset
            .total_cmp(&self.offset)
            .then_with(|| other.id.cmp(&self.id))
    }
}

const NONE: u32 = u32::MAX;

/// The inner polytope: a simplicial complex of facets over support points. Facet `f` has
/// vertices `verts[f*d..][..d]`; `nbrs[f*d + s]` is the facet across the ridge opposite vertex
/// slot `s`.
struct Polytope {
    d: usize,
    eps: f64,
    /// An interior point (the initial simplex's centroid) that orients every facet.
    center: Vec<f64>,
    pts: Vec<f64>,
    verts: Vec<u32>,
    nbrs: Vec<u32>,
    normals: Vec<f64>,
    offsets: Vec<f64>,
    alive: Vec<bool>,
    /// Epoch stamps of the current insertion's search.
    seen: Vec<u32>,
    visible: Vec<u32>,
    /// For a visible facet's horizon slot: the new facet coned over that ridge.
    cone_of: Vec<u32>,
    epoch: u32,
    heap: BinaryHeap<Entry>,
    // Scratch space, kept to avoid allocation per insertion.
    elim: Vec<f64>,
    perm: Vec<usize>,
    stack: Vec<u32>,
    visible_list: Vec<u32>,
    /// (new facet, visible facet, horizon slot).
    created: Vec<(u32, u32, usize)>,
}

impl Polytope {
    /// The simplex on d + 1 points; `None` if a facet is degenerate.
    fn new(d: usize, simplex: Vec<f64>, eps: f64) -> Option<Self> {
        let mut center = vec![0.0; d];
        for p in simplex.chunks_exact(d) {
            center
                .iter_mut()
                .zip(p)
                .for_each(|(c, x)| *c += x / (d + 1) as f64);
        }
        let mut poly = Polytope {
            d,
            eps,
            center,
            pts: simplex,
            verts: Vec::new(),
            nbrs: Vec::new(),
            normals: Vec::new(),
            offsets: Vec::new(),
            alive: Vec::new(),
            seen: Vec::new(),
            visible: Vec::new(),
            cone_of: Vec::new(),
            epoch: 0,
            heap: BinaryHeap::new(),
            elim: vec![0.0; d * d],
            perm: vec![0; d],
            stack: Vec::new(),
            visible_list: Vec::new(),
            created: Vec::new(),
        };
        // Facet k omits vertex k; across the ridge opposite vertex m lies facet m.
        for k in 0..=d {
            let vs: Vec<u32> = (0..=d as u32).filter(|&v| v != k as u32).collect();
            let id = poly.add_facet(&vs)?;
            poly.nbrs[id as usize * d..(id as usize + 1) * d].copy_from_slice(&vs);
        }
        for k in 0..=d as u32 {
            poly.push(k);
        }
        Some(poly)
    }

    fn n_facets(&self) -> usize {
        self.offsets.len()
    }

    fn normal(&self, f: u32) -> &[f64] {
        &self.normals[f as usize * self.d..(f as usize + 1) * self.d]
    }

    fn point(&self, i: u32) -> &[f64] {
        &self.pts[i as usize * self.d..(i as usize + 1) * self.d]
    }

    fn distance(&self, f: u32, p: &[f64]) -> f64 {
        dot(self.normal(f), p) - self.offsets[f as usize]
    }

    fn push(&mut self, f: u32) {
        self.heap.push(Entry {
            offset: self.offsets[f as usize],
            id: f,
        });
    }

    /// The alive facet of smallest offset, removed from the queue.
    fn pop(&mut self) -> Option<(f64, u32)> {
        while let Some(e) = self.heap.pop() {
            if self.alive[e.id as usize] {
                return Some((e.offset, e.id));
            }
        }
        None
    }

    fn add_point(&mut self, p: &[f64]) -> u32 {
        let i = (self.pts.len() / self.d) as u32;
        self.pts.extend_from_slice(p);
        i
    }

    /// Appends a facet on `vs` with its oriented hyperplane; `None` when it is degenerate.
    fn add_facet(&mut self, vs: &[u32]) -> Option<u32> {
        let d = self.d;
        let mut normal = vec![0.0; d];
        if !self.plane(vs, &mut normal) {
            return None;
        }
        let mut offset = vs.iter().map(|&v| dot(&normal, self.point(v))).sum::<f64>() / d as f64;
        let inner = dot(&normal, &self.center);
        if offset < inner {
            normal.iter_mut().for_each(|x| *x = -*x);
            offset = -offset;
        }
        if offset - dot(&normal, &self.center) <= 0.0 {
            return None;
        }
        let id = self.offsets.len() as u32;
        self.verts.extend_from_slice(vs);
        self.nbrs.extend(std::iter::repeat_n(NONE, d));
        self.normals.extend_from_slice(&normal);
        self.offsets.push(offset);
        self.alive.push(true);
        self.seen.push(0);
        self.visible.push(0);
        self.cone_of.extend(std::iter::repeat_n(NONE, d));
        Some(id)
    }

    /// Unit normal of the hyperplane through the points `vs`, by elimination with full pivoting
    /// on their differences; false when they are affinely dependent.
    fn plane(&mut self, vs: &[u32], out: &mut [f64]) -> bool {
        let d = self.d;
        let rows = d - 1;
        let p0 = vs[0] as usize * d;
        for i in 0..rows {
            let pi = vs[i + 1] as usize * d;
            for j in 0..d {
                self.elim[i * d + j] = self.pts[pi + j] - self.pts[p0 + j];
            }
        }
        let m = &mut self.elim;
        let perm = &mut self.perm;
        perm.iter_mut().enumerate().for_each(|(i, p)| *p = i);
        let tiny = 1e-4 * self.eps;
        for k in 0..rows {
            let (mut pr, mut pc, mut best) = (k, k, 0.0);
            for i in k..rows {
                for j in k..d {
                    let a = m[i * d + perm[j]].abs();
                    if a > best {
                        best = a;
                        pr = i;
                        pc = j;
                    }
                }
            }
            if best <= tiny {
                return false;
            }
            if pr != k {
                for j in 0..d {
                    m.swap(k * d + j, pr * d + j);
                }
            }
            perm.swap(k, pc);
            let piv = m[k * d + perm[k]];
            for i in (k + 1)..rows {
                let f = m[i * d + perm[k]] / piv;
                if f != 0.0 {
                    for &c in &perm[k..d] {
                        m[i * d + c] -= f * m[k * d + c];
                    }
                }
            }
        }
        out.iter_mut().for_each(|x| *x = 0.0);
        out[perm[d - 1]] = 1.0;
        for k in (0..rows).rev() {
            let mut s = 0.0;
            for &c in &perm[k + 1..d] {
                s += m[k * d + c] * out[c];
            }
            out[perm[k]] = -s / m[k * d + perm[k]];
        }
        let n = norm(out);
        if !n.is_finite() || n == 0.0 {
            return false;
        }
        out.iter_mut().for_each(|x| *x /= n);
        true
    }

    fn slot_of(&self, f: u32, v: u32) -> Option<usize> {
        let d = self.d;
        self.verts[f as usize * d..(f as usize + 1) * d]
            .iter()
            .position(|&x| x == v)
    }

    fn slot_towards(&self, f: u32, g: u32) -> Option<usize> {
        let d = self.d;
        self.nbrs[f as usize * d..(f as usize + 1) * d]
            .iter()
            .position(|&x| x == g)
    }

    /// Beneath–beyond insertion of point `pi`, which lies beyond facet `start` by more than eps.
    /// Returns false (and leaves the polytope unchanged) when a consistency check fails.
    fn insert(&mut self, pi: u32, start: u32) -> bool {
        let base = self.offsets.len();
        let ok = self.try_insert(pi, start, base);
        if !ok {
            self.rollback(base);
        }
        ok
    }

    fn rollback(&mut self, base: usize) {
        let d = self.d;
        self.verts.truncate(base * d);
        self.nbrs.truncate(base * d);
        self.normals.truncate(base * d);
        self.offsets.truncate(base);
        self.alive.truncate(base);
        self.seen.truncate(base);
        self.visible.truncate(base);
        self.cone_of.truncate(base * d);
    }

    fn try_insert(&mut self, pi: u32, start: u32, base: usize) -> bool {
        let d = self.d;
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.seen.iter_mut().for_each(|x| *x = 0);
            self.visible.iter_mut().for_each(|x| *x = 0);
            self.epoch = 1;
        }
        let ep = self.epoch;
        let p = self.point(pi).to_vec();

        // The visible region: facets p is strictly beyond, connected to `start`.
        let mut stack = std::mem::take(&mut self.stack);
        let mut visible = std::mem::take(&mut self.visible_list);
        stack.clear();
        visible.clear();
        self.seen[start as usize] = ep;
        self.visible[start as usize] = ep;
        stack.push(start);
        while let Some(f) = stack.pop() {
            visible.push(f);
            for s in 0..d {
                let g = self.nbrs[f as usize * d + s];
                if self.seen[g as usize] != ep {
                    self.seen[g as usize] = ep;
                    if self.distance(g, &p) > self.eps {
                        self.visible[g as usize] = ep;
                        stack.push(g);
                    }
                }
            }
        }
        self.stack = stack;

        // Cone the horizon ridges to p.
        let mut created = std::mem::take(&mut self.created);
        created.clear();
        let mut ok = true;
        let mut vs = vec![0u32; d];
        'horizon: for &f in &visible {
            for i in 0..d {
                let g = self.nbrs[f as usize * d + i];
                if self.visible[g as usize] == ep {
                    continue;
                }
                vs.copy_from_slice(&self.verts[f as usize * d..(f as usize + 1) * d]);
                vs[i] = pi;
                let Some(id) = self.add_facet(&vs) else {
                    ok = false;
                    break 'horizon;
                };
                // Local convexity: the far vertex of the kept neighbour is beneath the new facet.
                let Some(back) = self.slot_towards(g, f) else {
                    ok = false;
                    break 'horizon;
                };
                let q = self.verts[g as usize * d + back];
                if self.distance(id, &self.pts[q as usize * d..(q as usize + 1) * d])
                    > 10.0 * self.eps
                {
                    ok = false;
                    break 'horizon;
                }
                self.nbrs[id as usize * d + i] = g;
                self.cone_of[f as usize * d + i] = id;
                created.push((id, f, i));
            }
        }

        // Adjacency among the new facets: rotate about each codimension-2 face through the
        // visible region until the horizon is reached.
        if ok {
            let limit = visible.len() + 2;
            'adjacency: for &(id, f, i) in &created {
                for j in 0..d {
                    if j == i {
                        continue;
                    }
                    match self.rotate(f, i, j, ep, limit) {
                        Some(m) if m as usize >= base => self.nbrs[id as usize * d + j] = m,
                        _ => {
                            ok = false;
                            break 'adjacency;
                        }
                    }
                }
            }
        }
        if ok {
            ok = created.iter().all(|&(id, _, i)| {
                (0..d).all(|j| {
                    j == i || {
                        let m = self.nbrs[id as usize * d + j];
                        self.slot_towards(m, id).is_some()
                    }
                })
            }) && created.iter().all(|&(id, f, i)| {
                let g = self.nbrs[id as usize * d + i];
                self.slot_towards(g, f).is_some()
            });
        }
        if ok {
            for &(id, f, i) in &created {
                let g = self.nbrs[id as usize * d + i];
                if let Some(s) = self.slot_towards(g, f) {
                    self.nbrs[g as usize * d + s] = id;
                }
            }
            for &f in &visible {
                self.alive[f as usize] = false;
            }
            for &(id, _, _) in &created {
                self.push(id);
            }
        }
        self.visible_list = visible;
        self.created = created;
        ok
    }

    /// The new facet across the ridge opposite slot `j` of the facet coned over ridge `i` of the
    /// visible facet `f`: walk around the codimension-2 face `verts(f) \ {v_i, v_j}` through
    /// visible facets until a horizon ridge.
    fn rotate(&self, f: u32, i: usize, j: usize, ep: u32, limit: usize) -> Option<u32> {
        let d = self.d;
        let mut cur = f;
        let mut exit = self.verts[f as usize * d + j];
        let mut kept = self.verts[f as usize * d + i];
        for _ in 0..limit {
            let s = self.slot_of(cur, exit)?;
            let next = self.nbrs[cur as usize * d + s];
            if self.visible[next as usize] != ep {
                let m = self.cone_of[cur as usize * d + s];
                return (m != NONE).then_some(m);
            }
            let back = self.slot_towards(next, cur)?;
            let far = self.verts[next as usize * d + back];
            cur = next;
            exit = kept;
            kept = far;
        }
        None
    }

    /// Every point of the polytope within eps of the hyperplane `{x : u·x = offset}`.
    fn points_on(&self, u: &[f64], offset: f64) -> Vec<Vec<f64>> {
        let mut out: Vec<Vec<f64>> = Vec::new();
        for p in self.pts.chunks_exact(self.d) {
            if (dot(u, p) - offset).abs() <= self.eps && !out.iter().any(|q| q == p) {
                out.push(p.to_vec());
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support::PointHull;

    #[test]
    fn cross_polytope() {
        for d in 1..=6 {
            let mut pts = Vec::new();
            for i in 0..d {
                for s in [1.0, -1.0] {
                    let mut p = vec![0.0; d];
                    p[i] = s;
                    pts.extend(p);
                }
            }
            let e = residual_radius(&PointHull::new(&pts, d), &ExpandOptions::default()).unwrap();
            assert!(e.exact, "d={d}");
            assert!(
                (e.upper - 1.0 / (d as f64).sqrt()).abs() < 1e-12,
                "d={d}: {e:?}"
            );
        }
    }

    #[test]
    fn shifted_square_is_outside() {
        let pts = [1.0, 1.0, 1.0, -1.0, 3.0, 1.0, 3.0, -1.0];
        let e = residual_radius(&PointHull::new(&pts, 2), &ExpandOptions::default()).unwrap();
        assert_eq!(e.upper, 0.0);
        assert!((e.signed + 1.0).abs() < 1e-12);
    }

    #[test]
    fn flat_and_empty() {
        let pts = [1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0];
        let e = residual_radius(&PointHull::new(&pts, 3), &ExpandOptions::default()).unwrap();
        assert_eq!((e.upper, e.signed), (0.0, 0.0));
        let e = residual_radius(&PointHull::new(&[], 3), &ExpandOptions::default()).unwrap();
        assert_eq!(e.upper, 0.0);
    }
}
