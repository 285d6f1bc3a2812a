//! Criterion benches of `planar` (paper, section 6): the sweep (with its best-first start) and
//! the arrangement sweep alone against n, both against brute force at n = 1000, and the
//! circular method on a 10^6-gon.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use graspcore_core::planar::{optimal_three_finger, PlanarMethod, PlanarOptions};
use std::f64::consts::TAU;
use std::hint::black_box;

/// A star-shaped n-gon with deterministic pseudo-random radii in [0.5, 1].
fn star(n: usize) -> Vec<[f64; 2]> {
    let mut s = 0x2545_f491_4f6c_dd1d_u64;
    (0..n)
        .map(|i| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            let r = 0.5 + 0.5 * (s >> 11) as f64 / (1u64 << 53) as f64;
            let t = TAU * i as f64 / n as f64;
            [r * t.cos(), r * t.sin()]
        })
        .collect()
}

fn opts(method: PlanarMethod) -> PlanarOptions {
    PlanarOptions {
        method,
        ..Default::default()
    }
}

fn sweep_vs_n(c: &mut Criterion) {
    for (group, method) in [
        ("planar_sweep", PlanarMethod::Sweep),
        ("planar_arrangement", PlanarMethod::Arrangement),
    ] {
        let mut g = c.benchmark_group(group);
        g.sample_size(10);
        for n in [100, 200, 400, 800, 1600, 3200] {
            let p = star(n);
            g.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
                b.iter(|| optimal_three_finger(black_box(p), &opts(method)).unwrap())
            });
        }
        g.finish();
    }
}

fn sweep_vs_brute(c: &mut Criterion) {
    let mut g = c.benchmark_group("planar_1000");
    g.sample_size(10);
    let p = star(1000);
    for (name, m) in [
        ("sweep", PlanarMethod::Sweep),
        ("arrangement", PlanarMethod::Arrangement),
        ("brute", PlanarMethod::Brute),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| optimal_three_finger(black_box(&p), &opts(m)).unwrap())
        });
    }
    g.finish();
}

fn circular_million(c: &mut Criterion) {
    let mut g = c.benchmark_group("planar_circular");
    g.sample_size(10);
    let n = 1_000_000;
    let p: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let t = TAU * i as f64 / n as f64;
            [t.cos(), t.sin()]
        })
        .collect();
    g.bench_function("1e6", |b| {
        b.iter(|| optimal_three_finger(black_box(&p), &opts(PlanarMethod::Circular)).unwrap())
    });
    g.finish();
}

criterion_group!(benches, sweep_vs_n, sweep_vs_brute, circular_million);
criterion_main!(benches);
