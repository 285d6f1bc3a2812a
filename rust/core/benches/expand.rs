//! Criterion benches of the expansion engine on friction-cone grasps (issue 3's speed targets:
//! scipy's Qhull takes about 4–5 ms for l1 on 4 × 8 and about 460 ms on 20 × 16).
use criterion::{criterion_group, criterion_main, Criterion};
use graspcore_core::expand::{residual_radius, BallNorm, ExpandOptions};
use graspcore_core::metrics::exact_cone_quality;
use graspcore_core::support::{PointHull, Zonotope};
use graspcore_core::support_sets::{ConeModel, ConeSlice, CoulombCones, Hybrid};
use std::hint::black_box;

mod common;
use common::{fibonacci_contacts, random_grasps_4x8, sphere_grasp};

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
    // Random grasps, as the batch scores them: the outside probe first (a quarter are open).
    let grasps = random_grasps_4x8(200);
    let probed = ExpandOptions {
        probe_outside: true,
        ..ExpandOptions::default()
    };
    c.bench_function("l1 expand 200 random 4x8", |b| {
        b.iter(|| {
            for w in black_box(&grasps).chunks_exact(32 * 6) {
                residual_radius(&PointHull::new(w, 6), &probed).expect("ok");
            }
        })
    });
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

/// Exact cones of 4 contacts, point contacts and soft fingers (torsion 0.2), bracketed to 1e-9.
fn exact_cones(c: &mut Criterion) {
    let opts = ExpandOptions {
        tolerance: 1e-9,
        ..ExpandOptions::default()
    };
    let (pts, nrm) = fibonacci_contacts(4);
    for torsion in [0.0, 0.2] {
        let cones = CoulombCones::new(&pts, &nrm, 3, 0.5, &[0.0; 3], 1.0, ConeSlice::Disc)
            .and_then(|c| c.with_torsion(torsion))
            .expect("valid contacts");
        c.bench_function(&format!("exact cones 4, torsion {torsion}"), |b| {
            b.iter(|| residual_radius(black_box(&cones), &opts).expect("ok"))
        });
    }
    // A parallel-jaw grasp off the centre (the pytest-benchmark case of the same name): two soft
    // fingers at ±5 cm along z, the jaw line 5 mm off, μ = 0.3, torsion 2 cm, torque scale 5 cm.
    let points = [0.005, 0.0, 0.05, 0.005, 0.0, -0.05];
    let normals = [0.0, 0.0, -1.0, 0.0, 0.0, 1.0];
    let model = ConeModel {
        mu: 0.3,
        torsion: 0.02,
        center: vec![0.0; 3],
        torque_scale: 0.05,
        slice: ConeSlice::Disc,
    };
    let jaws = model.cones(&points, &normals, 3).expect("valid contacts");
    c.bench_function("exact cones, parallel-jaw pinch off the centre", |b| {
        b.iter(|| {
            exact_cone_quality(black_box(&jaws), 1e-9, None, BallNorm::Euclidean).expect("ok")
        })
    });
}

criterion_group!(expand_benches, benches, hybrid, exact_cones);
criterion_main!(expand_benches);
