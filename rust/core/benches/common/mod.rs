//! Shared by the Criterion benches: friction-cone grasps spread over the unit sphere.
use graspcore_core::{contact_wrenches, ContactModel, ContactWrenches};

/// `m` points spread over the unit sphere (a Fibonacci lattice), row-major `(m, 3)`, and their
/// inward normals.
pub fn fibonacci_contacts(m: usize) -> (Vec<f64>, Vec<f64>) {
    let mut pts = Vec::new();
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    for i in 0..m {
        let z = 1.0 - 2.0 * (i as f64 + 0.5) / m as f64;
        let r = (1.0 - z * z).sqrt();
        let phi = golden * i as f64;
        pts.extend([r * phi.cos(), r * phi.sin(), z]);
    }
    let nrm = pts.iter().map(|x| -x).collect();
    (pts, nrm)
}

/// `m` contacts spread over the unit sphere with inward normals (a Fibonacci lattice),
/// `mu = 0.5`, `edges`-edge cones.
pub fn sphere_grasp(m: usize, edges: usize) -> ContactWrenches {
    let (pts, nrm) = fibonacci_contacts(m);
    contact_wrenches(
        &pts,
        &nrm,
        3,
        ContactModel::Friction { mu: 0.5, edges },
        &[0.0; 3],
        1.0,
    )
    .expect("valid contacts")
}

/// `count` grasps of 4 contacts at uniform random points of the unit sphere with inward normals,
/// `mu = 0.5`, 8-edge cones (about 75 % force closure): the batch benchmark's grasps, as one
/// row-major `(count, 32, 6)` array of unisense wrenches. A fixed xorshift stream, so every run
/// scores the same grasps.
#[allow(dead_code)] // used by some of the bench binaries only
pub fn random_grasps_4x8(count: usize) -> Vec<f64> {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut uniform = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut gauss = move || {
        let (a, b) = (uniform().max(f64::MIN_POSITIVE), uniform());
        (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos()
    };
    let mut out = Vec::with_capacity(count * 32 * 6);
    for _ in 0..count {
        let mut pts = Vec::with_capacity(12);
        for _ in 0..4 {
            let p = [gauss(), gauss(), gauss()];
            let len = p.iter().map(|x| x * x).sum::<f64>().sqrt();
            pts.extend(p.iter().map(|x| x / len));
        }
        let nrm: Vec<f64> = pts.iter().map(|x| -x).collect();
        let model = ContactModel::Friction { mu: 0.5, edges: 8 };
        let g = contact_wrenches(&pts, &nrm, 3, model, &[0.0; 3], 1.0).expect("valid contacts");
        out.extend_from_slice(g.system.unisense());
    }
    out
}
