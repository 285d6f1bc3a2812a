//! Criterion benches of the core: closure, the reference metrics and force targets on
//! friction-cone grasps.
use criterion::{criterion_group, criterion_main, Criterion};
use graspcore_core::control::ForceTargets;
use graspcore_core::{closure, quality, Method, Metric, Request};
use std::hint::black_box;

mod common;

fn sphere_grasp(m: usize, edges: usize) -> graspcore_core::WrenchSystem {
    common::sphere_grasp(m, edges).system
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
    for m in [10, 100, 1000] {
        // O(d²) in the number of wrenches: flat in m.
        let ft = ForceTargets::new(&sphere_grasp(m, 8)).expect("closure grasp");
        let w = [0.3, -0.2, 0.9, 0.05, 0.1, -0.4];
        c.bench_function(&format!("force targets coefficients {m}x8"), |b| {
            b.iter(|| ft.coefficients(black_box(&w)).unwrap())
        });
    }
    c.bench_function("sigma_min 4x8", |b| {
        b.iter(|| quality(black_box(&g48), &Request::new(Metric::SigmaMin)).unwrap())
    });
}

criterion_group!(core_benches, benches);
criterion_main!(core_benches);
