//! Criterion benches of the expansion engine on friction-cone grasps (issue 3's speed targets:
//! scipy's Qhull takes about 4–5 ms for l1 on 4 × 8 and about 460 ms on 20 × 16).
use criterion::{criterion_group, criterion_main, Criterion};
use graspcore_core::expand::{residual_radius, ExpandOptions};
use graspcore_core::support::{PointHull, Zonotope};
use graspcore_core::support_sets::Hybrid;
use graspcore_core::{contact_wrenches, ContactModel, ContactWrenches};
use std::hint::black_box;

/// `m` contacts spread over the unit sphere with inward normals (a Fibonacci lattice).
fn sphere_grasp(m: usize, edges: usize) -> ContactWrenches {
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
    .expect("valid grasp")
}

fn benches(c: &mut Criterion) {
    let opts = ExpandOptions::default();
    for (m, e) in [(4, 8), (20, 16)] {
        let g = sphere_grasp(m, e);
        let (pts, _) = g.system.hull_points();
        let d = g.system.dim();
        c.bench_function(&format!("l1 expand {m}x{e}"), |b| {
            b.iter(|| residual_radius(&PointHull::new(black_box(&pts), d), &opts).expect("ok"))
        });
    }
    let g = sphere_grasp(4, 8);
    let d = g.system.dim();
    c.bench_function("linf expand 4x8", |b| {
        b.iter(|| {
            let z = Zonotope::new(black_box(g.system.unisense()), g.system.bisense(), d);
            residual_radius(&z, &opts).expect("ok")
        })
    });
}

fn hybrid(c: &mut Criterion) {
    let opts = ExpandOptions::default();
    let g = sphere_grasp(4, 8);
    let set = Hybrid::from_system(&g.system, &g.contact).expect("groups");
    c.bench_function("hybrid expand 4x8", |b| {
        b.iter(|| residual_radius(black_box(&set), &opts).expect("ok"))
    });
}

criterion_group!(expand_benches, benches, hybrid);
criterion_main!(expand_benches);
