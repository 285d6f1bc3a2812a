//! Shared by the Criterion benches: friction-cone grasps spread over the unit sphere.
use graspcore_core::{contact_wrenches, ContactModel, ContactWrenches};

/// `m` contacts spread over the unit sphere with inward normals (a Fibonacci lattice),
/// `mu = 0.5`, `edges`-edge cones.
pub fn sphere_grasp(m: usize, edges: usize) -> ContactWrenches {
    let mut pts = Vec::new();
    let mut nrm = Vec::new();
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    for i in 0..m {
        let z = 1.0 - 2.0 * (i as f64 + 0.5) / m as f64;
        let r = (1.0 - z * z).sqrt();
        let phi = golden * i as f64;
        let p = [r * phi.cos(), r * phi.sin(), z];
        pts.extend(p);
        nrm.extend(p.iter().map(|x| -x));
    }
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
