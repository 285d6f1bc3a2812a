//! Property tests of the core against independent computations: Seidel's LP against vertex
//! enumeration, closure against the hull enumeration, and the metric desiderata.

use graspcore_core::expand::BallNorm;
use graspcore_core::linalg::dot;
use graspcore_core::lp::{maximize, maximize_seidel, LpOutcome};
use graspcore_core::metrics::{l1_brute, linf_brute};
use graspcore_core::{closure, quality, Method, Metric, Request, WrenchSystem};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;

/// max c·x over {a x <= b, |x| <= bound} by enumerating every vertex (d-subsets of the
/// constraints and box faces).
fn lp_by_vertices(c: &[f64], a: &[f64], b: &[f64], bound: f64) -> Option<f64> {
    let d = c.len();
    let mut rows: Vec<(Vec<f64>, f64)> = a.chunks(d).map(|r| r.to_vec()).zip(b.to_vec()).collect();
    for j in 0..d {
        for s in [1.0, -1.0] {
            let mut e = vec![0.0; d];
            e[j] = s;
            rows.push((e, bound));
        }
    }
    let m = rows.len();
    let mut best: Option<f64> = None;
    let mut idx: Vec<usize> = (0..d).collect();
    loop {
        let mat = DMatrix::from_fn(d, d, |i, j| rows[idx[i]].0[j]);
        let rhs = DVector::from_fn(d, |i, _| rows[idx[i]].1);
        if let Some(x) = mat.lu().solve(&rhs) {
            let x: Vec<f64> = x.iter().copied().collect();
            if rows.iter().all(|(r, bb)| dot(r, &x) <= bb + 1e-7) {
                let v = dot(c, &x);
                best = Some(best.map_or(v, |b: f64| b.max(v)));
            }
        }
        if !graspcore_core::brute::next_subset(&mut idx, m) {
            return best;
        }
    }
}

fn coords(n: usize) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(-5.0f64..5.0, n)
}

/// A pyramid in R^d whose base facet lies on `x_0 = -delta`, so the origin is `|delta|` inside
/// it (delta > 0) or outside it (delta < 0), the base facet nearest: the base is a simplex
/// around the axis (`d` points, jittered by `raw`), the apexes have `x_0` in [0.5, 1]. A
/// Householder reflection by `raw` turns it off the axes.
fn pyramid(d: usize, delta: f64, apexes: usize, raw: &[f64]) -> Vec<f64> {
    let mut jitter = raw.iter().map(|x| x / 25.0).cycle();
    let mut points = Vec::new();
    for j in 0..d {
        points.push(-delta);
        for i in 1..d {
            let c = match (j + 1 == d, i == j + 1) {
                (true, _) => -2.0 / (d - 1) as f64,
                (false, true) => 2.0,
                (false, false) => 0.0,
            };
            points.push(c + jitter.next().unwrap());
        }
    }
    for _ in 0..apexes {
        points.push(0.75 + jitter.next().unwrap());
        points.extend((1..d).map(|_| 2.0 * jitter.next().unwrap()));
    }
    let v: Vec<f64> = raw[raw.len() - d..].to_vec();
    let vv = dot(&v, &v).max(1e-3);
    points
        .chunks(d)
        .flat_map(|p| {
            let k = 2.0 * dot(p, &v) / vv;
            p.iter()
                .zip(&v)
                .map(move |(x, vi)| x - k * vi)
                .collect::<Vec<_>>()
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Within 1e-8 of the boundary of closure the closure test decides every engine's
    /// `closed`; beyond it, both decide as the geometry does and `l1` measures the distance.
    #[test]
    fn quality_and_closure_agree_near_the_boundary_of_closure(
        d in 2usize..6,
        apexes in 1usize..4,
        exponent in -13.0f64..-3.0,
        inside in any::<bool>(),
        raw in coords(40),
    ) {
        let delta = if inside { 1.0 } else { -1.0 } * 10f64.powf(exponent);
        let ws = WrenchSystem::unisense_only(d, pyramid(d, delta, apexes, &raw)).unwrap();
        let closed = closure(&ws).unwrap().closed;
        if delta.abs() > 1e-8 {
            prop_assert_eq!(closed, inside);
        }
        let requests = [
            Request::new(Metric::L1),
            Request::new(Metric::L1).method(Method::Brute),
            Request::new(Metric::Linf),
            Request::new(Metric::Hybrid),
            Request::new(Metric::L2),
        ];
        for req in &requests {
            let q = quality(&ws, req).unwrap();
            prop_assert_eq!(q.closed, closed, "{:?} {:?}", req.metric, q);
            prop_assert!(q.value >= 0.0 && (q.closed || q.value == 0.0), "{:?}", q);
            if req.metric == Metric::L1 && delta > 1e-8 {
                prop_assert!((q.value - delta).abs() <= 1e-9 * delta + 1e-13, "{:?}", q);
            }
        }
    }

    #[test]
    fn simplex_and_seidel_match_vertex_enumeration(
        d in 2usize..4,
        m in 1usize..9,
        seed in any::<u64>(),
        raw in coords(64),
    ) {
        let c: Vec<f64> = raw[..d].to_vec();
        let a: Vec<f64> = raw[d..d + m * d].to_vec();
        let b: Vec<f64> = raw[d + m * d..d + m * d + m].iter().map(|x| x.abs() - 1.0).collect();
        let reference = lp_by_vertices(&c, &a, &b, 10.0);
        for outcome in [maximize(&c, &a, &b, 10.0, seed), maximize_seidel(&c, &a, &b, 10.0, seed)] {
        let outcome = outcome.unwrap();
        match outcome {
            LpOutcome::Optimal { value, x } => {
                let r = reference.expect("vertex enumeration finds the optimum");
                prop_assert!((value - r).abs() <= 1e-6 * (1.0 + r.abs()), "{value} vs {r}");
                for (row, bb) in a.chunks(d).zip(&b) {
                    prop_assert!(dot(row, &x) <= bb + 1e-7);
                }
            }
            LpOutcome::Infeasible => prop_assert!(reference.is_none()),
        }
        }
    }

    #[test]
    fn closure_agrees_with_hull_radius(
        d in 2usize..5,
        n in 2usize..10,
        k in 0usize..2,
        raw in coords(60),
    ) {
        let uni = raw[..n * d].to_vec();
        let bi = raw[n * d..(n + k) * d].to_vec();
        let ws = WrenchSystem::new(d, bi, uni).unwrap();
        let c = closure(&ws).unwrap();
        let q = l1_brute(&ws, &Default::default()).unwrap();
        prop_assert_eq!(c.closed, q.value > 0.0);
        if let Some(f) = c.internal_force {
            let mut r = vec![0.0; d];
            for (i, fi) in f.iter().enumerate() {
                r.iter_mut().zip(ws.wrench(i)).for_each(|(a, b)| *a += fi * b);
            }
            prop_assert!(r.iter().all(|x| x.abs() < 1e-9));
            prop_assert!(f[k..].iter().all(|&x| x > 0.0));
        }
        // r_con <= r_max <= (k + n) r_con
        let rmax = linf_brute(&ws, &Default::default()).unwrap().value;
        prop_assert!(q.value <= rmax * (1.0 + 1e-9) + 1e-12);
        prop_assert!(rmax <= (n + k) as f64 * q.value * (1.0 + 1e-9) + 1e-9);
    }

    #[test]
    fn a_balls_inradius_is_its_least_support(d in 2usize..7, raw in coords(48), p in 1.05f64..8.0) {
        let mut u = raw[..d].to_vec();
        let length = dot(&u, &u).sqrt();
        prop_assume!(length > 1e-3);
        u.iter_mut().for_each(|x| *x /= length);
        // A symmetric positive definite A = MᵀM / d + I / 10 from the other coordinates.
        let m = DMatrix::from_row_slice(d, d, &raw[d..d + d * d]);
        let a = (m.transpose() * &m) / d as f64 + DMatrix::identity(d, d) / 10.0;
        let a_rows: Vec<f64> = a.transpose().iter().copied().collect();
        let diagonal = vec![1.0 / (d as f64).sqrt(); d];
        let eig = a.clone().symmetric_eigen();
        let (least, _) = eig.eigenvalues.iter().enumerate().fold((0, f64::INFINITY), |b, (i, &x)| {
            if x < b.1 { (i, x) } else { b }
        });
        let weakest: Vec<f64> = eig.eigenvectors.column(least).iter().copied().collect();
        let e0: Vec<f64> = (0..d).map(|i| f64::from(i == 0)).collect();
        let balls = [
            (BallNorm::Euclidean, e0.clone()),
            (BallNorm::Box, e0.clone()),
            (BallNorm::Cross, diagonal.clone()),
            (BallNorm::Lp(p), if p < 2.0 { diagonal.clone() } else { e0.clone() }),
            (BallNorm::Shape(&a_rows), weakest),
        ];
        for (ball, attains) in balls {
            let inradius = ball.inradius(d);
            prop_assert!(ball.support(&u) >= inradius * (1.0 - 1e-12), "{ball:?} along {u:?}");
            prop_assert!((ball.support(&attains) - inradius).abs() <= 1e-12, "{ball:?}");
        }
    }

    #[test]
    fn radius_scales_linearly(d in 2usize..4, n in 3usize..9, lam in 1e-6f64..1e6, raw in coords(40)) {
        let uni = raw[..n * d].to_vec();
        let scaled: Vec<f64> = uni.iter().map(|x| x * lam).collect();
        let r = l1_brute(&WrenchSystem::unisense_only(d, uni).unwrap(), &Default::default()).unwrap().value;
        let rs = l1_brute(&WrenchSystem::unisense_only(d, scaled).unwrap(), &Default::default()).unwrap().value;
        prop_assert!((rs - lam * r).abs() <= 1e-9 * lam * (1.0 + r));
    }
}
