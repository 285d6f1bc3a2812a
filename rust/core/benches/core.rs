//! Criterion benches of the core: closure and the reference metrics on friction-cone grasps.
use criterion::{criterion_group, criterion_main, Criterion};
use graspcore_core::{closure, contact_wrenches, quality, ContactModel, Method, Metric, Request};
use std::hint::black_box;

/// `m` contacts spread over the unit sphere with inward normals (a Fibonacci lattice).
fn sphere_grasp(m: usize, edges: usize) -> graspcore_core::WrenchSystem {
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
    .unwrap()
    .system
}

fn benches(c: &mut Criterion) {
    let g48 = sphere_grasp(4, 8);
    let g44 = sphere_grasp(4, 4);
    c.bench_function("closure 4x8", |b| b.iter(|| closure(black_box(&g48))));
    c.bench_function("closure 20x16", |b| {
        let g = sphere_grasp(20, 16);
        b.iter(|| closure(black_box(&g)))
    });
    c.bench_function("l1 brute 4x4", |b| {
        b.iter(|| {
            quality(
                black_box(&g44),
                &Request::new(Metric::L1).method(Method::Brute),
            )
            .unwrap()
        })
    });
    c.bench_function("linf brute 4x4", |b| {
        b.iter(|| {
            quality(
                black_box(&g44),
                &Request::new(Metric::Linf).method(Method::Brute),
            )
            .unwrap()
        })
    });
    c.bench_function("sigma_min 4x8", |b| {
        b.iter(|| quality(black_box(&g48), &Request::new(Metric::SigmaMin)).unwrap())
    });
}

criterion_group!(core_benches, benches);
criterion_main!(core_benches);
