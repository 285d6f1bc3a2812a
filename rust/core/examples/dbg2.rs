use graspcore_core::expand::{residual_radius, ExpandOptions};
use graspcore_core::support::PointHull;
use graspcore_core::{contact_wrenches, ContactModel};
fn main() {
    let (m, e) = (4usize, 8usize);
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
    let g = contact_wrenches(
        &pts,
        &nrm,
        3,
        ContactModel::Friction { mu: 0.5, edges: e },
        &[0.0; 3],
        1.0,
    )
    .unwrap();
    let (hp, _) = g.system.hull_points();
    let t = std::time::Instant::now();
    for _ in 0..3000 {
        std::hint::black_box(
            residual_radius(&PointHull::new(&hp, 6), &ExpandOptions::default()).unwrap(),
        );
    }
    println!("time {:?}", t.elapsed() / 3000);
}
