//! Rigid objects as closed triangle meshes (paper, section 2.7: the body B and its boundary
//! ∂B, whose wrench map Γ(∂B) drives grasp synthesis).
//!
//! A [`Mesh`] is validated once: finite vertices, at least 4 of them, face indices in range, no
//! face repeating a vertex, every undirected edge shared by exactly two faces traversing it in
//! opposite directions (closed and consistently oriented), one connected piece, and non-zero
//! enclosed volume. Vertices at identical positions are welded first (OBJ exporters duplicate
//! vertices along texture seams). A mesh whose signed volume is negative is flipped globally so
//! that every face is oriented outward.
//!
//! Mass properties (unit density: mass = volume) are integrated exactly over the tetrahedra
//! from a point to each face (`mass_properties`); the characteristic length used as torque
//! scale (2.6) is
//! the largest distance from the centre of mass to a vertex. Surface samples are area weighted
//! and seeded, with inward unit normals as the contact model of 2.7 expects.

use std::collections::HashMap;

use parry3d_f64::math::Vector;

use crate::error::{invalid, Result};
use crate::lp::SplitMix;

/// A validated closed, outward-oriented triangle mesh with its mass properties.
#[derive(Debug, Clone)]
pub struct Mesh {
    vertices: Vec<[f64; 3]>,
    faces: Vec<[u32; 3]>,
    volume: f64,
    com: [f64; 3],
    inertia: [[f64; 3]; 3],
    length: f64,
    area: f64,
    /// Cumulative face areas (for area-weighted sampling).
    cumulative: Vec<f64>,
    /// Outward unit face normals.
    normals: Vec<[f64; 3]>,
    flipped: bool,
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm3(a: &[f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Finds the root of `i` with path halving (iterative: no recursion on user data).
fn find(parent: &mut [usize], mut i: usize) -> usize {
    while parent[i] != i {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    i
}

/// Welds vertices at bit-identical positions; returns the unique vertices and the remap.
fn weld(vertices: &[[f64; 3]]) -> (Vec<[f64; 3]>, Vec<u32>) {
    let mut seen: HashMap<[u64; 3], u32> = HashMap::with_capacity(vertices.len());
    let mut unique = Vec::with_capacity(vertices.len());
    let mut remap = Vec::with_capacity(vertices.len());
    for v in vertices {
        // +0.0 and -0.0 are the same position.
        let key = v.map(|x| (x + 0.0).to_bits());
        let next = unique.len() as u32;
        let id = *seen.entry(key).or_insert_with(|| {
            unique.push(*v);
            next
        });
        remap.push(id);
    }
    (unique, remap)
}

impl Mesh {
    /// Builds and validates a mesh from row-major `(nv, 3)` vertices and `(nf, 3)` faces.
    pub fn new(vertices: &[f64], faces: &[i64]) -> Result<Self> {
        if !vertices.len().is_multiple_of(3) {
            return Err(invalid("vertices", "must have shape (n, 3)"));
        }
        if !faces.len().is_multiple_of(3) {
            return Err(invalid("faces", "must have shape (m, 3)"));
        }
        if vertices.iter().any(|x| !x.is_finite()) {
            return Err(invalid("vertices", "contains NaN or inf"));
        }
        let raw: Vec<[f64; 3]> = vertices
            .chunks_exact(3)
            .map(|r| [r[0], r[1], r[2]])
            .collect();
        if raw.len() < 4 {
            return Err(invalid(
                "vertices",
                format!("a closed mesh needs at least 4 vertices, got {}", raw.len()),
            ));
        }
        if raw.len() > u32::MAX as usize {
            return Err(invalid("vertices", "too many vertices"));
        }
        check_magnitude(&raw)?;
        if faces.len() < 12 {
            return Err(invalid(
                "faces",
                format!(
                    "a closed mesh needs at least 4 triangles, got {}",
                    faces.len() / 3
                ),
            ));
        }
        let nv = raw.len() as i64;
        for (f, tri) in faces.chunks_exact(3).enumerate() {
            if let Some(&bad) = tri.iter().find(|&&i| i < 0 || i >= nv) {
                return Err(invalid(
                    "faces",
                    format!("face {f} has vertex index {bad} outside 0 to {}", nv - 1),
                ));
            }
        }
        let (unique, remap) = weld(&raw);
        let mut tris: Vec<[u32; 3]> = faces
            .chunks_exact(3)
            .map(|t| {
                [
                    remap[t[0] as usize],
                    remap[t[1] as usize],
                    remap[t[2] as usize],
                ]
            })
            .collect();
        for (f, t) in tris.iter().enumerate() {
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                return Err(invalid(
                    "faces",
                    format!("face {f} repeats a vertex (degenerate triangle)"),
                ));
            }
        }
        check_closed_oriented(&tris)?;
        let pieces = components(&tris, unique.len());
        if pieces > 1 {
            return Err(invalid(
                "faces",
                format!(
                    "the mesh has {pieces} separate closed pieces; an object must be one solid \
                     (overlapping pieces such as a convex decomposition would count their \
                     overlap twice): pass pieces=\"union\" to accept their union"
                ),
            ));
        }
        let signed = signed_volume(&unique, &tris);
        // The mesh's own size, not its distance from the origin: the volume is summed relative
        // to a vertex, so its rounding is relative to the size (a 2 mm box 20 m away was
        // rejected, against the largest coordinate).
        let o = unique[tris[0][0] as usize];
        let extent = unique
            .iter()
            .flat_map(|v| sub(v, &o))
            .fold(0.0_f64, |m, x| m.max(x.abs()))
            .max(f64::MIN_POSITIVE);
        if signed.abs() <= 1e-12 * extent.powi(3) {
            return Err(invalid("faces", "the mesh encloses zero volume"));
        }
        let flipped = signed < 0.0;
        if flipped {
            for t in &mut tris {
                t.swap(1, 2);
            }
        }
        Ok(Self::assemble(unique, tris, flipped))
    }

    /// The convex hull of a point cloud as a mesh (used for multi-piece collision meshes).
    pub fn convex_hull(points: &[f64]) -> Result<Self> {
        if !points.len().is_multiple_of(3) {
            return Err(invalid("vertices", "must have shape (n, 3)"));
        }
        if points.iter().any(|x| !x.is_finite()) {
            return Err(invalid("vertices", "contains NaN or inf"));
        }
        if points.len() < 12 {
            return Err(invalid("vertices", "a hull needs at least 4 points"));
        }
        // Before the hull, which degenerates beyond the range ("needs at least 4 vertices").
        let rows: Vec<[f64; 3]> = points.chunks_exact(3).map(|r| [r[0], r[1], r[2]]).collect();
        check_magnitude(&rows)?;
        let pts: Vec<Vector> = points
            .chunks_exact(3)
            .map(|r| Vector::new(r[0], r[1], r[2]))
            .collect();
        let (hv, hf) = parry3d_f64::transformation::try_convex_hull(&pts)
            .map_err(|e| invalid("vertices", format!("convex hull failed: {e:?}")))?;
        let flat: Vec<f64> = hv.iter().flat_map(|v| [v.x, v.y, v.z]).collect();
        let faces: Vec<i64> = hf.iter().flat_map(|t| t.map(i64::from)).collect();
        Self::new(&flat, &faces)
    }

    fn assemble(vertices: Vec<[f64; 3]>, faces: Vec<[u32; 3]>, flipped: bool) -> Self {
        let (volume, com, inertia) = mass_properties(&vertices, &faces);
        let mut used = vec![false; vertices.len()];
        faces
            .iter()
            .flatten()
            .for_each(|&i| used[i as usize] = true);
        let length = vertices
            .iter()
            .zip(&used)
            .filter(|(_, u)| **u)
            .map(|(v, _)| norm3(&sub(v, &com)))
            .fold(0.0, f64::max);
        let mut cumulative = Vec::with_capacity(faces.len());
        let mut normals = Vec::with_capacity(faces.len());
        let mut total = 0.0;
        for t in &faces {
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            let n = cross(&sub(&b, &a), &sub(&c, &a));
            let len = norm3(&n);
            total += 0.5 * len;
            cumulative.push(total);
            normals.push(if len > 0.0 {
                n.map(|x| x / len)
            } else {
                [0.0; 3]
            });
        }
        Mesh {
            volume,
            vertices,
            faces,
            com,
            inertia,
            length,
            area: total,
            cumulative,
            normals,
            flipped,
        }
    }

    pub fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }
    /// Outward-oriented triangles.
    pub fn faces(&self) -> &[[u32; 3]] {
        &self.faces
    }
    pub fn volume(&self) -> f64 {
        self.volume
    }
    pub fn area(&self) -> f64 {
        self.area
    }
    pub fn center_of_mass(&self) -> [f64; 3] {
        self.com
    }
    /// Inertia tensor about the centre of mass at unit density.
    pub fn inertia(&self) -> [[f64; 3]; 3] {
        self.inertia
    }
    pub fn characteristic_length(&self) -> f64 {
        self.length
    }
    /// Whether the input faces were oriented inward and have been flipped.
    pub fn flipped(&self) -> bool {
        self.flipped
    }

    /// `n` seeded surface points, uniform by area, with inward unit normals; also the face of
    /// each sample. Returns row-major `(n, 3)` points and normals.
    pub fn sample_surface(&self, n: usize, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<usize>) {
        let mut rng = SplitMix::new(seed ^ 0x5A4D_504C_4553);
        let mut pts = Vec::with_capacity(3 * n);
        let mut nrm = Vec::with_capacity(3 * n);
        let mut which = Vec::with_capacity(n);
        let last = self.faces.len() - 1;
        for _ in 0..n {
            let target = rng.unit() * self.area;
            let f = self.cumulative.partition_point(|&c| c <= target).min(last);
            let [a, b, c] = self.faces[f].map(|i| self.vertices[i as usize]);
            let (r1, r2) = (rng.unit().sqrt(), rng.unit());
            let (wa, wb, wc) = (1.0 - r1, r1 * (1.0 - r2), r1 * r2);
            for k in 0..3 {
                pts.push(wa * a[k] + wb * b[k] + wc * c[k]);
                nrm.push(-self.normals[f][k]);
            }
            which.push(f);
        }
        (pts, nrm, which)
    }
}

/// The most surface samples one call may ask for (memory guard: 2.4 GB of output).
pub const MAX_SAMPLES: usize = 50_000_000;

/// Where a point of one piece's surface lies against another piece of a union.
enum Against {
    Outside,
    /// On a face of the piece that faces the same way (their faces overlap in one plane).
    OnAFaceAlike,
    /// Inside, or on its boundary otherwise (pieces that touch face to face).
    Within,
}

/// Grid cells along the longest side of the bounding box when integrating a union of pieces.
const UNION_GRID: usize = 160;

/// A solid: one closed mesh, or the union of several closed convex pieces that may overlap
/// (a convex decomposition such as V-HACD output, the usual collision format).
///
/// For a union, the boundary ∂B is the part of each piece's surface outside every other piece:
/// samples on a piece that fall inside or on another piece are rejected (exact, since the
/// pieces are convex: a half-space test), except on a face of the other that faces the same
/// way: such faces overlap in one plane on the union's boundary, and the first piece keeps
/// their samples. Its mass properties are integrated over columns along
/// z at the centres of an (x, y) grid (160 cells along the longer side): exact along
/// each column (the union of the pieces' z-intervals), midpoint rule across columns, so they
/// are approximate (the pieces' sum when no column meets one); a single mesh has exact ones.
#[derive(Debug, Clone)]
pub struct Body {
    pieces: Vec<Mesh>,
    /// Per piece: outward face planes (n, offset) with n·(x − origin) <= offset inside.
    planes: Vec<Vec<([f64; 3], f64)>>,
    /// A corner of the union's bounding box: the planes' offsets and the integration are taken
    /// from it, so that they carry a piece thinner than its coordinates' rounding (a piece
    /// 6e-14 thick 600 from the origin had no column span: volume 0, centre at the origin).
    origin: [f64; 3],
    aabbs: Vec<([f64; 3], [f64; 3])>,
    tol: f64,
    volume: f64,
    com: [f64; 3],
    inertia: [[f64; 3]; 3],
    length: f64,
    exact: bool,
    /// Ray-cast acceleration structure of a single mesh, built on first use.
    caster: std::sync::OnceLock<Option<parry3d_f64::shape::TriMesh>>,
}

fn aabb(v: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in v {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

impl Body {
    /// A body of one closed mesh (exact mass properties).
    pub fn single(mesh: Mesh) -> Self {
        let box_ = aabb(mesh.vertices());
        Body {
            volume: mesh.volume(),
            com: mesh.center_of_mass(),
            inertia: mesh.inertia(),
            length: mesh.characteristic_length(),
            exact: true,
            planes: vec![Vec::new()],
            origin: [0.0; 3],
            aabbs: vec![box_],
            tol: 0.0,
            caster: std::sync::OnceLock::new(),
            pieces: vec![mesh],
        }
    }

    /// The union of closed convex pieces. Errors name `faces` when a piece is not convex.
    pub fn union(mut pieces: Vec<Mesh>) -> Result<Self> {
        if pieces.is_empty() {
            return Err(invalid("faces", "no pieces"));
        }
        if pieces.len() == 1 {
            if let Some(only) = pieces.pop() {
                return Ok(Self::single(only));
            }
        }
        let all: Vec<[f64; 3]> = pieces.iter().flat_map(|m| m.vertices().to_vec()).collect();
        let (lo, hi) = aabb(&all);
        let extent = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
        let tol = 1e-6 * extent;
        let origin = lo;
        let mut planes = Vec::with_capacity(pieces.len());
        for (i, m) in pieces.iter().enumerate() {
            let mut ps = Vec::with_capacity(m.faces().len());
            for (f, t) in m.faces().iter().enumerate() {
                let n = m.normals[f];
                if n == [0.0; 3] {
                    continue;
                }
                let a = sub(&m.vertices()[t[0] as usize], &origin);
                let off = n[0] * a[0] + n[1] * a[1] + n[2] * a[2];
                let worst = m
                    .vertices()
                    .iter()
                    .map(|v| sub(v, &origin))
                    .map(|v| n[0] * v[0] + n[1] * v[1] + n[2] * v[2] - off)
                    .fold(f64::NEG_INFINITY, f64::max);
                if worst > 1e3 * tol {
                    return Err(invalid(
                        "faces",
                        format!(
                            "piece {i} is not convex (a vertex lies {worst:.3e} outside the \
                             plane of its face {f}); a union needs convex pieces"
                        ),
                    ));
                }
                ps.push((n, off));
            }
            planes.push(ps);
        }
        let aabbs = pieces.iter().map(|m| aabb(m.vertices())).collect();
        let mut body = Body {
            pieces,
            planes,
            origin,
            aabbs,
            tol,
            volume: 0.0,
            com: [0.0; 3],
            inertia: [[0.0; 3]; 3],
            length: 0.0,
            exact: false,
            caster: std::sync::OnceLock::new(),
        };
        body.integrate(sub(&hi, &origin));
        body.length = all
            .iter()
            .map(|v| norm3(&sub(v, &body.com)))
            .fold(0.0, f64::max);
        Ok(body)
    }

    /// Splits row-major vertices/faces into edge-connected pieces (after welding identical
    /// positions), validates each as a closed mesh and returns their union.
    pub fn union_of_components(vertices: &[f64], faces: &[i64]) -> Result<Self> {
        if !vertices.len().is_multiple_of(3) || !faces.len().is_multiple_of(3) {
            return Err(invalid(
                "faces",
                "vertices and faces must have shape (n, 3)",
            ));
        }
        if vertices.iter().any(|x| !x.is_finite()) {
            return Err(invalid("vertices", "contains NaN or inf"));
        }
        let raw: Vec<[f64; 3]> = vertices
            .chunks_exact(3)
            .map(|r| [r[0], r[1], r[2]])
            .collect();
        let nv = raw.len() as i64;
        if let Some(bad) = faces.iter().find(|&&i| i < 0 || i >= nv) {
            return Err(invalid(
                "faces",
                format!("vertex index {bad} outside 0 to {}", nv - 1),
            ));
        }
        // Pieces by the file's own indices first (touching pieces may share positions);
        // if that leaves open pieces (texture seams), by welded positions.
        let identity: Vec<u32> = (0..raw.len() as u32).collect();
        match split_pieces(&raw, &identity, faces) {
            Ok(pieces) => Self::union(pieces),
            Err(first) => {
                let (unique, remap) = weld(&raw);
                split_pieces(&unique, &remap, faces)
                    .map_err(|_| first)
                    .and_then(Self::union)
            }
        }
    }

    /// Where `p`, a point of another piece's surface with the outward normal `outward`, lies
    /// against piece `j` (within the tolerance).
    fn against(&self, j: usize, p: &[f64; 3], outward: &[f64; 3]) -> Against {
        let (lo, hi) = self.aabbs[j];
        if (0..3).any(|k| p[k] < lo[k] - self.tol || p[k] > hi[k] + self.tol) {
            return Against::Outside;
        }
        let mut on_a_face_alike = false;
        let p = sub(p, &self.origin);
        for (n, off) in &self.planes[j] {
            let side = n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - off;
            if side > self.tol {
                return Against::Outside;
            }
            let alike = n[0] * outward[0] + n[1] * outward[1] + n[2] * outward[2] > 1.0 - 1e-9;
            on_a_face_alike |= side >= -self.tol && alike;
        }
        match on_a_face_alike {
            true => Against::OnAFaceAlike,
            false => Against::Within,
        }
    }

    /// The mass properties of a union whose bounding box is `[origin, origin + hi]`.
    fn integrate(&mut self, hi: [f64; 3]) {
        // Columns along z over a grid of (x, y) cell centres; along each column the union of
        // the pieces' exact z-intervals is integrated in closed form (coordinates from
        // `origin`).
        let lo = [0.0; 3];
        let ext = [hi[0] - lo[0], hi[1] - lo[1]];
        let longest = ext[0].max(ext[1]).max(f64::MIN_POSITIVE);
        let cells: Vec<usize> = ext
            .iter()
            .map(|e| ((e / longest * UNION_GRID as f64).ceil() as usize).max(8))
            .collect();
        let h = [ext[0] / cells[0] as f64, ext[1] / cells[1] as f64];
        let da = h[0] * h[1];
        let (mut vol, mut first, mut second) = (0.0, [0.0; 3], [[0.0; 3]; 3]);
        let mut spans: Vec<(f64, f64)> = Vec::with_capacity(self.pieces.len());
        for i in 0..cells[0] {
            let x = lo[0] + (i as f64 + 0.5) * h[0];
            for j in 0..cells[1] {
                let y = lo[1] + (j as f64 + 0.5) * h[1];
                spans.clear();
                for q in 0..self.pieces.len() {
                    let (a, b) = self.aabbs[q];
                    let (a, b) = (sub(&a, &self.origin), sub(&b, &self.origin));
                    if x < a[0] || x > b[0] || y < a[1] || y > b[1] {
                        continue;
                    }
                    let (mut z0, mut z1) = (a[2], b[2]);
                    for (n, off) in &self.planes[q] {
                        let rhs = off - n[0] * x - n[1] * y;
                        if n[2] > 1e-12 {
                            z1 = z1.min(rhs / n[2]);
                        } else if n[2] < -1e-12 {
                            z0 = z0.max(rhs / n[2]);
                        } else if rhs < 0.0 {
                            z1 = f64::NEG_INFINITY;
                        }
                        if z1 <= z0 {
                            break;
                        }
                    }
                    if z1 > z0 {
                        spans.push((z0, z1));
                    }
                }
                spans.sort_by(|p, q| p.0.total_cmp(&q.0));
                let mut merged: Vec<(f64, f64)> = Vec::with_capacity(spans.len());
                for &(z0, z1) in &spans {
                    match merged.last_mut() {
                        Some(last) if z0 <= last.1 => last.1 = last.1.max(z1),
                        _ => merged.push((z0, z1)),
                    }
                }
                for (z0, z1) in merged {
                    let l = z1 - z0;
                    let m1 = (z1 * z1 - z0 * z0) / 2.0;
                    let m2 = (z1 * z1 * z1 - z0 * z0 * z0) / 3.0;
                    vol += da * l;
                    first[0] += da * x * l;
                    first[1] += da * y * l;
                    first[2] += da * m1;
                    second[0][0] += da * l * (x * x + h[0] * h[0] / 12.0);
                    second[1][1] += da * l * (y * y + h[1] * h[1] / 12.0);
                    second[2][2] += da * m2;
                    second[0][1] += da * x * y * l;
                    second[0][2] += da * x * m1;
                    second[1][2] += da * y * m1;
                }
            }
        }
        second[1][0] = second[0][1];
        second[2][0] = second[0][2];
        second[2][1] = second[1][2];
        if vol <= 0.0 {
            // Every piece narrower than a cell across x or y: no column meets one.
            self.sum_of_the_pieces();
            return;
        }
        let com = first.map(|x| x / vol);
        // Central second moments (the cells' own x, y spread is already in `second`).
        let mut c = [[0.0; 3]; 3];
        for a in 0..3 {
            for b in 0..3 {
                c[a][b] = second[a][b] - vol * com[a] * com[b];
            }
        }
        self.volume = vol;
        self.com = add(&com, &self.origin);
        self.inertia = inertia_of(&c);
    }

    /// The pieces' own (exact) mass properties summed, overlaps counted twice: the union's
    /// when the pieces are disjoint.
    fn sum_of_the_pieces(&mut self) {
        let volume: f64 = self.pieces.iter().map(Mesh::volume).sum();
        let mut com = [0.0; 3];
        for m in &self.pieces {
            let c = m.center_of_mass();
            (0..3).for_each(|k| com[k] += m.volume() / volume * c[k]);
        }
        // Parallel axes: I = Σ I_i + m_i (|r_i|² E − r_i r_iᵀ), r_i from the common centre.
        let mut inertia = [[0.0; 3]; 3];
        for m in &self.pieces {
            let (own, r) = (m.inertia(), sub(&m.center_of_mass(), &com));
            let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
            for a in 0..3 {
                for b in 0..3 {
                    let shift = if a == b { r2 } else { 0.0 } - r[a] * r[b];
                    inertia[a][b] += own[a][b] + m.volume() * shift;
                }
            }
        }
        (self.volume, self.com, self.inertia) = (volume, com, inertia);
    }

    pub fn pieces(&self) -> &[Mesh] {
        &self.pieces
    }
    pub fn volume(&self) -> f64 {
        self.volume
    }
    pub fn center_of_mass(&self) -> [f64; 3] {
        self.com
    }
    pub fn inertia(&self) -> [[f64; 3]; 3] {
        self.inertia
    }
    pub fn characteristic_length(&self) -> f64 {
        self.length
    }
    /// Whether the mass properties are exact (one mesh) or grid estimates (a union).
    pub fn exact(&self) -> bool {
        self.exact
    }

    /// The frictionless wrench map Γ(p) = (n, (p − c) × n / L) (inward unit normal n, centre of
    /// mass c, characteristic length L; paper 2.7) at the three corners of every face, without
    /// repeats, row-major `(k, 6)`. Γ is affine on a face (n is constant and p × n linear in p),
    /// so for one closed mesh conv Γ(∂B) is exactly the hull of these wrenches. `None` for a
    /// union of pieces, whose boundary is not made of whole faces.
    pub fn face_corner_wrenches(&self) -> Option<Vec<f64>> {
        let [mesh] = &self.pieces[..] else {
            return None;
        };
        let (c, l) = (self.com, self.length.max(f64::MIN_POSITIVE));
        let mut seen = std::collections::HashSet::new();
        let mut out = Vec::with_capacity(18 * mesh.faces.len());
        for (face, outward) in mesh.faces.iter().zip(&mesh.normals) {
            let n = outward.map(|x| -x);
            for &v in face {
                let p = mesh.vertices[v as usize];
                let t = cross(&[p[0] - c[0], p[1] - c[1], p[2] - c[2]], &n);
                // `+ 0.0` folds -0.0 into 0.0, so equal wrenches have equal bits.
                let w = [n[0], n[1], n[2], t[0] / l, t[1] / l, t[2] / l].map(|x| x + 0.0);
                if seen.insert(w.map(f64::to_bits)) {
                    out.extend(w);
                }
            }
        }
        Some(out)
    }

    /// Antipodal candidate pairs by ray casting: for each of `n` seeded surface samples p with
    /// inward normal n, the point q where the ray p + t n (t > 0) leaves the solid, with its
    /// inward normal. Row-major `(k, 2, 3)` points and normals, `k <= n` (a ray grazing an edge
    /// of the mesh may miss and is dropped).
    pub fn antipodal_pairs(&self, n: usize, seed: u64) -> Result<(Vec<f64>, Vec<f64>)> {
        let (pts, nrm, _) = self.sample_surface(n, seed)?;
        let mut out_p = Vec::with_capacity(6 * n);
        let mut out_n = Vec::with_capacity(6 * n);
        let mesh = if self.pieces.len() == 1 {
            let built = self.caster.get_or_init(|| {
                let m = &self.pieces[0];
                let v: Vec<Vector> = m
                    .vertices()
                    .iter()
                    .map(|v| Vector::new(v[0], v[1], v[2]))
                    .collect();
                parry3d_f64::shape::TriMesh::new(v, m.faces().to_vec()).ok()
            });
            match built {
                Some(tri) => Some(tri),
                None => return Err(invalid("faces", "cannot build a ray-cast mesh")),
            }
        } else {
            None
        };
        let reach = 4.0 * self.length.max(f64::MIN_POSITIVE);
        for (p, d) in pts.chunks_exact(3).zip(nrm.chunks_exact(3)) {
            crate::interrupt::poll()?;
            let p = [p[0], p[1], p[2]];
            let d = [d[0], d[1], d[2]];
            let hit = match mesh {
                Some(tri) => self.cast_mesh(tri, &p, &d, reach),
                None => self.cast_union(&p, &d),
            };
            if let Some((q, nq)) = hit {
                out_p.extend(p.iter().chain(q.iter()));
                out_n.extend(d.iter().chain(nq.iter()));
            }
        }
        Ok((out_p, out_n))
    }

    fn cast_mesh(
        &self,
        tri: &parry3d_f64::shape::TriMesh,
        p: &[f64; 3],
        d: &[f64; 3],
        reach: f64,
    ) -> Option<([f64; 3], [f64; 3])> {
        use parry3d_f64::query::{Ray, RayCast};
        let m = &self.pieces[0];
        // Start just inside, so the ray does not hit its own face.
        let eps = 1e-9 * self.length;
        let origin = Vector::new(p[0] + eps * d[0], p[1] + eps * d[1], p[2] + eps * d[2]);
        let ray = Ray::new(origin, Vector::new(d[0], d[1], d[2]));
        let hit = tri.cast_local_ray_and_get_normal(&ray, reach, false)?;
        let face = hit.subshape as usize;
        if face >= m.faces().len() {
            return None;
        }
        let out = m.normals[face];
        if out[0] * d[0] + out[1] * d[1] + out[2] * d[2] <= 0.0 {
            return None; // entered another part of the surface from outside: not an exit
        }
        let t = hit.time_of_impact + eps;
        let q = [p[0] + t * d[0], p[1] + t * d[1], p[2] + t * d[2]];
        Some((q, out.map(|x| -x)))
    }

    /// Exit of the ray from the union of convex pieces: merge the pieces' exact intervals.
    fn cast_union(&self, p: &[f64; 3], d: &[f64; 3]) -> Option<([f64; 3], [f64; 3])> {
        let mut spans: Vec<(f64, f64, [f64; 3])> = Vec::new();
        let from = sub(p, &self.origin);
        for q in 0..self.pieces.len() {
            let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
            let mut exit = [0.0; 3];
            for (n, off) in &self.planes[q] {
                let nd = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
                let gap = off - (n[0] * from[0] + n[1] * from[1] + n[2] * from[2]);
                if nd > 1e-12 {
                    let t = gap / nd;
                    if t < t1 {
                        t1 = t;
                        exit = *n;
                    }
                } else if nd < -1e-12 {
                    t0 = t0.max(gap / nd);
                } else if gap < -self.tol {
                    t1 = f64::NEG_INFINITY;
                }
            }
            if t1 > t0 && t1 > self.tol {
                spans.push((t0, t1, exit));
            }
        }
        let mut end = 0.0_f64;
        let mut normal: Option<[f64; 3]> = None;
        // Extend the reach from t = 0 through overlapping intervals (at most one pass each).
        for _ in 0..spans.len() {
            let mut grew = false;
            for &(t0, t1, n) in &spans {
                if t0 <= end + self.tol && t1 > end + self.tol {
                    end = t1;
                    normal = Some(n);
                    grew = true;
                }
            }
            if !grew {
                break;
            }
        }
        let n = normal?;
        let q = [p[0] + end * d[0], p[1] + end * d[1], p[2] + end * d[2]];
        Some((q, n.map(|x| -x)))
    }

    /// `n` seeded samples uniform by area on ∂B with inward unit normals, and the piece of each.
    /// Errors when a union exposes (almost) no surface.
    pub fn sample_surface(&self, n: usize, seed: u64) -> Result<(Vec<f64>, Vec<f64>, Vec<usize>)> {
        if n > MAX_SAMPLES {
            return Err(crate::Error::TooLarge(format!(
                "n: {n} samples exceed the limit of {MAX_SAMPLES}"
            )));
        }
        if self.pieces.len() == 1 {
            let (p, nr, _) = self.pieces[0].sample_surface(n, seed);
            return Ok((p, nr, vec![0; n]));
        }
        let total: f64 = self.pieces.iter().map(|m| m.area()).sum();
        let mut cum = Vec::with_capacity(self.pieces.len());
        let mut acc = 0.0;
        for m in &self.pieces {
            acc += m.area();
            cum.push(acc);
        }
        let mut rng = SplitMix::new(seed ^ 0x0055_4E49_4F4E);
        let (mut pts, mut nrm, mut owner) = (
            Vec::with_capacity(3 * n),
            Vec::with_capacity(3 * n),
            Vec::with_capacity(n),
        );
        let budget = 1000 * n.max(1) + 10_000;
        let mut tries = 0;
        while owner.len() < n {
            tries += 1;
            if tries > budget {
                return Err(invalid(
                    "faces",
                    "the pieces expose almost no surface (each lies inside the others)",
                ));
            }
            let target = rng.unit() * total;
            let i = cum
                .partition_point(|&c| c <= target)
                .min(self.pieces.len() - 1);
            let (p, nr, _) = self.pieces[i].sample_surface(1, rng.next_u64());
            let q = [p[0], p[1], p[2]];
            let outward = [-nr[0], -nr[1], -nr[2]];
            // A face that pieces share (coplanar, facing alike) is the union's boundary: it
            // is sampled on the first of them only.
            let hidden = (0..self.pieces.len()).any(|j| {
                j != i
                    && match self.against(j, &q, &outward) {
                        Against::Outside => false,
                        Against::OnAFaceAlike => j < i,
                        Against::Within => true,
                    }
            });
            if hidden {
                continue;
            }
            pts.extend(p);
            nrm.extend(nr);
            owner.push(i);
        }
        Ok((pts, nrm, owner))
    }
}

/// Validated meshes of the connected pieces of `faces` over `verts` (after `remap`).
fn split_pieces(verts: &[[f64; 3]], remap: &[u32], faces: &[i64]) -> Result<Vec<Mesh>> {
    let tris: Vec<[usize; 3]> = faces
        .chunks_exact(3)
        .map(|t| [0, 1, 2].map(|k| remap[t[k] as usize] as usize))
        .collect();
    let mut parent: Vec<usize> = (0..verts.len()).collect();
    for t in &tris {
        let r0 = find(&mut parent, t[0]);
        for &v in &t[1..] {
            let r = find(&mut parent, v);
            if r != r0 {
                parent[r] = r0;
            }
        }
    }
    let mut groups: Vec<Vec<usize>> = Vec::new();
    let mut slot: HashMap<usize, usize> = HashMap::new();
    for (f, t) in tris.iter().enumerate() {
        let root = find(&mut parent, t[0]);
        let g = *slot.entry(root).or_insert_with(|| {
            groups.push(Vec::new());
            groups.len() - 1
        });
        groups[g].push(f);
    }
    let mut pieces = Vec::with_capacity(groups.len());
    for (i, fs) in groups.iter().enumerate() {
        let mut local: HashMap<usize, i64> = HashMap::new();
        let mut pv = Vec::new();
        let mut pf = Vec::with_capacity(3 * fs.len());
        for &f in fs {
            for &v in &tris[f] {
                let next = local.len() as i64;
                let id = *local.entry(v).or_insert_with(|| {
                    pv.extend_from_slice(&verts[v]);
                    next
                });
                pf.push(id);
            }
        }
        let mesh = Mesh::new(&pv, &pf).map_err(|e| match e {
            crate::Error::InvalidInput { name, reason } => {
                invalid(name, format!("piece {i}: {reason}"))
            }
            other => other,
        })?;
        pieces.push(mesh);
    }
    Ok(pieces)
}

/// Every undirected edge must be traversed exactly once in each direction.
fn check_closed_oriented(tris: &[[u32; 3]]) -> Result<()> {
    // (min, max) -> (times traversed min->max, times traversed max->min)
    let mut edges: HashMap<(u32, u32), (u32, u32)> = HashMap::with_capacity(tris.len() * 2);
    for t in tris {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let e = edges.entry((a.min(b), a.max(b))).or_insert((0, 0));
            if a < b {
                e.0 += 1;
            } else {
                e.1 += 1;
            }
        }
    }
    let mut keys: Vec<_> = edges.iter().collect();
    keys.sort_unstable_by_key(|(k, _)| **k);
    for (&(a, b), &(fwd, bwd)) in keys {
        let shared = fwd + bwd;
        if shared != 2 {
            return Err(invalid(
                "faces",
                format!(
                    "the mesh is not closed: edge ({a}, {b}) is shared by {shared} face(s), \
                     expected exactly 2"
                ),
            ));
        }
        if fwd != 1 {
            return Err(invalid(
                "faces",
                format!(
                    "faces are not consistently oriented: both faces at edge ({a}, {b}) \
                     traverse it in the same direction"
                ),
            ));
        }
    }
    Ok(())
}

/// Number of edge-connected pieces of the triangle set.
fn components(tris: &[[u32; 3]], nv: usize) -> usize {
    let mut parent: Vec<usize> = (0..nv).collect();
    for t in tris {
        let r0 = find(&mut parent, t[0] as usize);
        for &v in &t[1..] {
            let r = find(&mut parent, v as usize);
            if r != r0 {
                parent[r] = r0;
            }
        }
    }
    let mut roots: Vec<usize> = tris
        .iter()
        .map(|t| find(&mut parent, t[0] as usize))
        .collect();
    roots.sort_unstable();
    roots.dedup();
    roots.len()
}

/// The coordinates' magnitudes a mesh may have: its inertia grows as the fifth power of its
/// size, so a size beyond about 1e±60 overflows or underflows it (at 1e-100 the centre of mass
/// came out 0, at 1e100 NaN); these bounds keep every mass property far from both.
const COORDINATE_RANGE: (f64, f64) = (1e-30, 1e30);

/// Errors naming `vertices` when the mesh's size (its bounding box's longest side) or its
/// coordinates are outside [`COORDINATE_RANGE`].
fn check_magnitude(vertices: &[[f64; 3]]) -> Result<()> {
    let (lo, hi) = aabb(vertices);
    let size = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
    let reach = (0..3)
        .map(|k| lo[k].abs().max(hi[k].abs()))
        .fold(0.0, f64::max);
    let (small, large) = COORDINATE_RANGE;
    if reach > large || (size > 0.0 && size < small) {
        return Err(invalid(
            "vertices",
            format!(
                "the mesh's size {size:.3e} and coordinates up to {reach:.3e} must lie within \
                 [{small:e}, {large:e}] (its volume and inertia grow as the third and fifth \
                 powers of its size): rescale the mesh"
            ),
        ));
    }
    Ok(())
}

/// Signed enclosed volume (divergence theorem, positive for outward faces).
/// Volume, centre of mass and inertia tensor about it (unit density) of a closed outward mesh,
/// exactly: the tetrahedron from a point o to a face (p, q, r), relative to o, has the signed
/// volume `V = p·(q × r) / 6`, first moment `V (p + q + r) / 4` and second moment
/// `V / 20 (ppᵀ + qqᵀ + rrᵀ + s sᵀ)`, `s = p + q + r`, and their sums are the solid's. The
/// first pass is relative to a vertex and the second to the centre of mass, so that neither
/// loses digits far from the origin. (parry's `MassProperties::reconstruct_inertia_matrix`
/// returned the principal moments in the wrong axes: a cylinder along z had its axial moment
/// on x.)
fn mass_properties(v: &[[f64; 3]], tris: &[[u32; 3]]) -> (f64, [f64; 3], [[f64; 3]; 3]) {
    let o = v[tris[0][0] as usize];
    let (mut volume, mut first) = (0.0, [0.0; 3]);
    for (vt, [p, q, r]) in tetrahedra(v, tris, o) {
        volume += vt;
        (0..3).for_each(|k| first[k] += vt * (p[k] + q[k] + r[k]) / 4.0);
    }
    let com: [f64; 3] = std::array::from_fn(|k| o[k] + first[k] / volume);
    let mut second = [[0.0; 3]; 3];
    for (vt, [p, q, r]) in tetrahedra(v, tris, com) {
        let s: [f64; 3] = std::array::from_fn(|k| p[k] + q[k] + r[k]);
        for a in 0..3 {
            for b in 0..3 {
                second[a][b] += vt / 20.0 * (p[a] * p[b] + q[a] * q[b] + r[a] * r[b] + s[a] * s[b]);
            }
        }
    }
    (volume, com, inertia_of(&second))
}

/// The inertia tensor `tr(C) I - C` of the central second moments C.
fn inertia_of(c: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let tr = c[0][0] + c[1][1] + c[2][2];
    std::array::from_fn(|a| std::array::from_fn(|b| if a == b { tr - c[a][a] } else { -c[a][b] }))
}

/// The tetrahedra from `o` to the faces: each one's signed volume and its vertices relative
/// to `o`.
fn tetrahedra<'a>(
    v: &'a [[f64; 3]],
    tris: &'a [[u32; 3]],
    o: [f64; 3],
) -> impl Iterator<Item = (f64, [[f64; 3]; 3])> + 'a {
    tris.iter().map(move |t| {
        let [p, q, r] = t.map(|i| sub(&v[i as usize], &o));
        let qr = cross(&q, &r);
        (
            (p[0] * qr[0] + p[1] * qr[1] + p[2] * qr[2]) / 6.0,
            [p, q, r],
        )
    })
}

fn signed_volume(v: &[[f64; 3]], tris: &[[u32; 3]]) -> f64 {
    // Relative to the first vertex, for accuracy far from the origin.
    tetrahedra(v, tris, v[tris[0][0] as usize])
        .map(|(vt, _)| vt)
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn box_mesh(h: [f64; 3], c: [f64; 3]) -> (Vec<f64>, Vec<i64>) {
        let mut v = Vec::new();
        for i in 0..8 {
            for (k, hk) in h.iter().enumerate() {
                let s = if (i >> k) & 1 == 1 { 1.0 } else { -1.0 };
                v.push(c[k] + s * hk);
            }
        }
        // outward quads as vertex bit patterns
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        let mut f = Vec::new();
        for q in quads {
            f.extend([q[0], q[1], q[2], q[0], q[2], q[3]]);
        }
        (v, f)
    }

    #[test]
    fn box_mass_properties_match_the_formulas() {
        let h = [0.5, 0.3, 0.2];
        let (v, f) = box_mesh(h, [1.0, -2.0, 3.0]);
        let m = Mesh::new(&v, &f).unwrap();
        assert!(!m.flipped());
        let vol = 8.0 * h[0] * h[1] * h[2];
        assert!((m.volume() - vol).abs() < 1e-12);
        let c = m.center_of_mass();
        assert!((c[0] - 1.0).abs() < 1e-12 && (c[1] + 2.0).abs() < 1e-12);
        let i = m.inertia();
        let ixx = vol / 3.0 * (h[1] * h[1] + h[2] * h[2]);
        assert!((i[0][0] - ixx).abs() < 1e-12, "{i:?}");
        assert!(i[0][1].abs() < 1e-12);
        let len = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
        assert!((m.characteristic_length() - len).abs() < 1e-12);
    }

    #[test]
    fn inertia_is_in_the_mesh_axes() {
        // The tetrahedron (0, e1, e2, e3): V = 1/6, centre (1/4, 1/4, 1/4), central second
        // moments 1/160 on the diagonal and -1/480 off it, so I = 1/80 and +1/480.
        let v = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        let tetra = Mesh::new(&v, &[0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]).unwrap();
        let i = tetra.inertia();
        for a in 0..3 {
            for b in 0..3 {
                let exact = if a == b { 1.0 / 80.0 } else { 1.0 / 480.0 };
                assert!((i[a][b] - exact).abs() < 1e-15, "{i:?}");
            }
        }
        // A box turned by 30° about z, far from the origin: R diag(I) Rᵀ (parry's tensor was
        // the unturned box's).
        let h = [0.5, 0.3, 0.2];
        let (v, f) = box_mesh(h, [0.0; 3]);
        let (sin, cos) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
        let turned: Vec<f64> = v
            .chunks_exact(3)
            .flat_map(|p| [cos * p[0] - sin * p[1] + 1e3, sin * p[0] + cos * p[1], p[2]])
            .collect();
        let i = Mesh::new(&turned, &f).unwrap().inertia();
        let vol = 8.0 * h[0] * h[1] * h[2];
        let d = [
            vol / 3.0 * (h[1] * h[1] + h[2] * h[2]),
            vol / 3.0 * (h[0] * h[0] + h[2] * h[2]),
        ];
        let exact = [
            [
                cos * cos * d[0] + sin * sin * d[1],
                sin * cos * (d[0] - d[1]),
            ],
            [
                sin * cos * (d[0] - d[1]),
                sin * sin * d[0] + cos * cos * d[1],
            ],
        ];
        for a in 0..2 {
            for b in 0..2 {
                assert!((i[a][b] - exact[a][b]).abs() < 1e-10 * d[1], "{i:?}");
            }
        }
    }

    #[test]
    fn a_small_mesh_far_from_the_origin_has_its_volume() {
        // A 2 × 1.2 × 0.8 mm box 20 m away (in metres) was "zero volume" against the largest
        // coordinate.
        let h = [1e-3, 0.6e-3, 0.4e-3];
        let (v, f) = box_mesh(h, [20.0, -20.0, 5.0]);
        let m = Mesh::new(&v, &f).unwrap();
        let vol = 8.0 * h[0] * h[1] * h[2];
        assert!((m.volume() - vol).abs() < 1e-9 * vol, "{}", m.volume());
        assert!((m.center_of_mass()[0] - 20.0).abs() < 1e-12);
    }

    #[test]
    fn inward_mesh_is_flipped_and_bad_meshes_rejected() {
        let (v, mut f) = box_mesh([1.0; 3], [0.0; 3]);
        for t in f.chunks_exact_mut(3) {
            t.swap(1, 2);
        }
        let m = Mesh::new(&v, &f).unwrap();
        assert!(m.flipped() && m.volume() > 0.0);
        let open = &f[..f.len() - 3];
        assert!(matches!(
            Mesh::new(&v, open),
            Err(crate::Error::InvalidInput { name: "faces", .. })
        ));
        let mut bad = f.clone();
        bad.swap(1, 2);
        assert!(Mesh::new(&v, &bad).is_err());
        let mut oob = f.clone();
        oob[0] = 8;
        assert!(Mesh::new(&v, &oob).is_err());
        let mut nan = v.clone();
        nan[0] = f64::NAN;
        assert!(Mesh::new(&nan, &f).is_err());
        let (v2, f2) = box_mesh([1.0; 3], [5.0, 0.0, 0.0]);
        let mut vv = v.clone();
        vv.extend(v2);
        let mut ff = f.clone();
        ff.extend(f2.iter().map(|i| i + 8));
        assert!(Mesh::new(&vv, &ff).is_err());
    }

    #[test]
    fn union_of_overlapping_boxes_is_an_l_block() {
        // [0,2]x[0,1]x[0,1] and [0,1]x[0,2]x[0,1] overlap in the unit cube: an L of volume 3.
        let (va, fa) = box_mesh([1.0, 0.5, 0.5], [1.0, 0.5, 0.5]);
        let (vb, fb) = box_mesh([0.5, 1.0, 0.5], [0.5, 1.0, 0.5]);
        let body = Body::union(vec![
            Mesh::new(&va, &fa).unwrap(),
            Mesh::new(&vb, &fb).unwrap(),
        ])
        .unwrap();
        assert!(!body.exact());
        assert!((body.volume() - 3.0).abs() < 1e-9, "{}", body.volume());
        let c = body.center_of_mass();
        let cx = (2.0 * 1.0 + 1.0 * 0.5) / 3.0;
        assert!((c[0] - cx).abs() < 1e-9 && (c[1] - cx).abs() < 1e-9 && (c[2] - 0.5).abs() < 1e-9);
        let (p, _, _) = body.sample_surface(400, 1).unwrap();
        for q in p.chunks_exact(3) {
            // never in the open interior of the L (which includes the shared face y = 1)
            let e = 1e-9;
            let inner_z = q[2] > e && q[2] < 1.0 - e;
            let in_a = q[0] > e && q[0] < 2.0 - e && q[1] > e && q[1] < 1.0 - e;
            let in_b = q[0] > e && q[0] < 1.0 - e && q[1] > e && q[1] < 2.0 - e;
            assert!(!(inner_z && (in_a || in_b)), "{q:?}");
            assert!(!(q[0] > 1.0 + 1e-9 && q[1] > 1.0 + 1e-9));
        }
    }

    #[test]
    fn antipodal_pairs_of_a_box_are_opposite() {
        let (v, f) = box_mesh([1.0, 2.0, 3.0], [0.0; 3]);
        let body = Body::single(Mesh::new(&v, &f).unwrap());
        let (p, n) = body.antipodal_pairs(200, 3).unwrap();
        assert!(p.len() >= 6 * 190);
        for (pp, nn) in p.chunks_exact(6).zip(n.chunks_exact(6)) {
            for k in 0..3 {
                assert!((nn[k] + nn[3 + k]).abs() < 1e-12);
                // the segment runs along the first normal
                let t = (0..3).map(|j| (pp[3 + j] - pp[j]) * nn[j]).sum::<f64>();
                assert!((pp[3 + k] - pp[k] - t * nn[k]).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn samples_lie_on_the_surface_with_inward_normals() {
        let (v, f) = box_mesh([1.0, 2.0, 3.0], [0.0; 3]);
        let m = Mesh::new(&v, &f).unwrap();
        let (p, n, _) = m.sample_surface(500, 7);
        for (pi, ni) in p.chunks_exact(3).zip(n.chunks_exact(3)) {
            // On a face: some |coordinate| equals its half extent and the normal points in.
            let h = [1.0, 2.0, 3.0];
            let k = (0..3)
                .find(|&k| (pi[k].abs() - h[k]).abs() < 1e-12)
                .unwrap();
            assert!((ni[k] + pi[k].signum()).abs() < 1e-12);
        }
        let (p2, _, _) = m.sample_surface(500, 7);
        assert_eq!(p, p2);
    }
}
