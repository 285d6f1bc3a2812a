//! Sweep against brute force on random and degenerate polygons, and the variants against brute
//! force restricted the same way.

use super::*;
use proptest::prelude::*;
use std::f64::consts::{PI, TAU};

fn opts(method: PlanarMethod) -> PlanarOptions {
    PlanarOptions {
        method,
        ..Default::default()
    }
}

fn solve(p: &[[f64; 2]], o: &PlanarOptions) -> Option<PlanarGrasp> {
    optimal_three_finger(p, o).unwrap().into_iter().next()
}

fn rho(g: &Option<PlanarGrasp>) -> f64 {
    g.as_ref().map_or(0.0, |g| g.rho)
}

/// Contacts on their edges, normals inward unit and concurrent at the centre, rho = formula.
fn check_valid(p: &[[f64; 2]], g: &PlanarGrasp, metric: PlanarMetric) {
    let n = p.len();
    let scale = p
        .iter()
        .flat_map(|v| v.iter())
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(1.0);
    for i in 0..3 {
        let (a, b) = (p[g.edges[i]], p[(g.edges[i] + 1) % n]);
        let c = g.contacts[i];
        let e = [b[0] - a[0], b[1] - a[1]];
        let len2 = e[0] * e[0] + e[1] * e[1];
        let t = ((c[0] - a[0]) * e[0] + (c[1] - a[1]) * e[1]) / len2;
        assert!(t > 0.0 && t < 1.0, "contact off its edge: t = {t}");
        let off = ((c[0] - a[0]) * e[1] - (c[1] - a[1]) * e[0]) / len2.sqrt();
        assert!(
            off.abs() < 1e-9 * scale,
            "contact off the edge line by {off}"
        );
        let q = g.normals[i];
        assert!((q[0] * q[0] + q[1] * q[1] - 1.0).abs() < 1e-12);
        assert!((q[0] * e[0] + q[1] * e[1]).abs() < 1e-9 * len2.sqrt());
        let d = [g.center[0] - c[0], g.center[1] - c[1]];
        assert!(
            (d[0] * q[1] - d[1] * q[0]).abs() < 1e-9 * scale,
            "normal line misses centre"
        );
    }
    let a = residual::alpha_max(g.normals.map(residual::angle_of));
    assert!((metric.rho(a) - g.rho).abs() < 1e-12);
    assert!(g.rho > 0.0);
}

fn regular(n: usize, r: f64, phase: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let t = phase + TAU * i as f64 / n as f64;
            [r * t.cos(), r * t.sin()]
        })
        .collect()
}

fn star(radii: &[f64], jitter: &[f64]) -> Vec<[f64; 2]> {
    let n = radii.len();
    (0..n)
        .map(|i| {
            let t = TAU * (i as f64 + 0.8 * jitter[i]) / n as f64;
            [radii[i] * t.cos(), radii[i] * t.sin()]
        })
        .collect()
}

/// The sweep (with and without its best-first start) against the brute force.
fn compare(p: &[[f64; 2]]) {
    for metric in [PlanarMetric::L1, PlanarMetric::Linf] {
        let mut o = opts(PlanarMethod::Brute);
        o.metric = metric;
        let b = solve(p, &o);
        for method in [PlanarMethod::Sweep, PlanarMethod::Arrangement] {
            o.method = method;
            let s = solve(p, &o);
            assert!(
                (rho(&s) - rho(&b)).abs() < 1e-9,
                "{method:?} {} brute {} on {p:?}",
                rho(&s),
                rho(&b)
            );
            for g in s.iter() {
                check_valid(p, g, metric);
            }
        }
        for g in b.iter() {
            check_valid(p, g, metric);
        }
    }
}

#[test]
fn triangle_is_grasped_at_its_normals() {
    let p = [[0.0, 0.0], [4.0, 0.0], [1.0, 3.0]];
    let g = solve(&p, &opts(PlanarMethod::Sweep)).unwrap();
    check_valid(&p, &g, PlanarMetric::L1);
    compare(&p);
    let rev: Vec<_> = p.iter().rev().copied().collect();
    compare(&rev);
}

#[test]
fn rectangles_l_and_combs_have_no_closure() {
    let rect = [[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [0.0, 1.0]];
    let l = crate::planar::L_SHAPE;
    let mut comb = vec![[0.0, 0.0], [7.0, 0.0], [7.0, 3.0]];
    for k in (0..3).rev() {
        let x = 2.0 * k as f64 + 1.0;
        comb.extend([[x + 1.0, 3.0], [x + 1.0, 1.0], [x, 1.0], [x, 3.0]]);
    }
    comb.push([0.0, 3.0]);
    for p in [rect.to_vec(), l.to_vec(), comb] {
        for m in [PlanarMethod::Sweep, PlanarMethod::Brute] {
            assert!(solve(&p, &opts(m)).is_none());
        }
    }
}

#[test]
fn regular_polygons_agree() {
    for n in 3..=13 {
        for phase in [0.0, 0.3] {
            let p = regular(n, 1.0, phase);
            compare(&p);
            let g = solve(&p, &opts(PlanarMethod::Sweep));
            // A square has no three-finger closure (any three of its normals contain an
            // antiparallel pair); n divisible by 3 has an equilateral triple of normals.
            assert_eq!(g.is_none(), n == 4);
            if let Some(g) = g.filter(|_| n % 3 == 0) {
                assert!((g.rho - 0.5).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn collinear_split_edges_agree() {
    // A triangle whose sides are split into 2 and 3 collinear edges.
    let mut p = Vec::new();
    let tri = [[0.0, 0.0], [6.0, 0.0], [2.0, 5.0]];
    for i in 0..3 {
        let (a, b) = (tri[i], tri[(i + 1) % 3]);
        let parts = i + 1;
        for k in 0..parts {
            let t = k as f64 / parts as f64;
            p.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    compare(&p);
    let whole = solve(&tri, &opts(PlanarMethod::Sweep)).unwrap();
    let split = solve(&p, &opts(PlanarMethod::Sweep)).unwrap();
    assert!((whole.rho - split.rho).abs() < 1e-12);
}

#[test]
fn circular_and_center_match_restricted_brute() {
    for n in [3, 5, 8, 12, 31] {
        let p = regular(n, 2.0, 0.1);
        let c = solve(&p, &opts(PlanarMethod::Circular)).unwrap();
        let b = solve(&p, &opts(PlanarMethod::Brute)).unwrap();
        assert!((c.rho - b.rho).abs() < 1e-12);
        check_valid(&p, &c, PlanarMetric::L1);
        let mut o = opts(PlanarMethod::Sweep);
        o.center = Some([0.3, -0.2]);
        let s = solve(&p, &o);
        o.method = PlanarMethod::Brute;
        let bb = solve(&p, &o);
        assert!((rho(&s) - rho(&bb)).abs() < 1e-12);
        if let Some(g) = s {
            check_valid(&p, &g, PlanarMetric::L1);
            assert!((g.center[0] - 0.3).abs() < 1e-12 && (g.center[1] + 0.2).abs() < 1e-12);
        }
    }
    let l = crate::planar::L_SHAPE;
    assert!(optimal_three_finger(&l, &opts(PlanarMethod::Circular)).is_err());
}

#[test]
fn all_optimal_of_a_hexagon() {
    let p = regular(6, 1.0, 0.0);
    let mut o = opts(PlanarMethod::Sweep);
    o.all_optimal = true;
    let all = optimal_three_finger(&p, &o).unwrap();
    o.method = PlanarMethod::Brute;
    let reference = optimal_three_finger(&p, &o).unwrap();
    assert_eq!(all.len(), 2);
    assert_eq!(all, reference);
}

#[test]
fn feasible_segments_restrict_the_brute_force() {
    let p = [[0.0, 0.0], [4.0, 0.0], [1.0, 3.0]];
    let mut o = opts(PlanarMethod::Sweep);
    // Only the first tenth of every edge: the slabs no longer meet.
    o.feasible = Some(
        (0..3)
            .map(|e| FeasibleSegment {
                edge: e,
                t0: 0.0,
                t1: 0.1,
            })
            .collect(),
    );
    assert!(solve(&p, &o).is_none());
    o.feasible = Some(
        (0..3)
            .map(|e| FeasibleSegment {
                edge: e,
                t0: 0.2,
                t1: 0.9,
            })
            .collect(),
    );
    let s = solve(&p, &o).unwrap();
    o.method = PlanarMethod::Brute;
    let b = solve(&p, &o).unwrap();
    assert!((s.rho - b.rho).abs() < 1e-12);
    check_valid(&p, &s, PlanarMetric::L1);
}

fn point(edge: usize, t: f64) -> FeasibleSegment {
    FeasibleSegment { edge, t0: t, t1: t }
}

fn whole(edge: usize) -> FeasibleSegment {
    FeasibleSegment {
        edge,
        t0: 0.0,
        t1: 1.0,
    }
}

/// Sweep and brute force with these feasible segments: the same rho, and contacts on point
/// segments exactly at their points.
fn compare_feasible(p: &[[f64; 2]], feasible: Vec<FeasibleSegment>) -> Option<PlanarGrasp> {
    let mut o = opts(PlanarMethod::Arrangement);
    o.feasible = Some(feasible.clone());
    let a = solve(p, &o);
    o.method = PlanarMethod::Sweep;
    let s = solve(p, &o);
    o.method = PlanarMethod::Brute;
    let b = solve(p, &o);
    assert!((rho(&s) - rho(&b)).abs() < 1e-9, "sweep {s:?} brute {b:?}");
    assert!(
        (rho(&a) - rho(&b)).abs() < 1e-9,
        "arrangement {a:?} brute {b:?}"
    );
    let n = p.len();
    for g in s.iter().chain(&a).chain(&b) {
        check_valid(p, g, PlanarMetric::L1);
        for (e, c) in g.edges.iter().zip(&g.contacts) {
            let pts: Vec<[f64; 2]> = feasible
                .iter()
                .filter(|f| f.edge == *e && f.t0 == f.t1)
                .map(|f| {
                    let (a, b) = (p[f.edge], p[(f.edge + 1) % n]);
                    [a[0] + f.t0 * (b[0] - a[0]), a[1] + f.t0 * (b[1] - a[1])]
                })
                .collect();
            let whole_edge = feasible.iter().any(|f| f.edge == *e && f.t0 < f.t1);
            if !whole_edge && !pts.is_empty() {
                assert!(
                    pts.iter().any(|q| (q[0] - c[0]).hypot(q[1] - c[1]) < 1e-9),
                    "contact {c:?} is not at a point contact of edge {e}"
                );
            }
        }
    }
    s
}

#[test]
fn point_contacts_at_the_midpoints_of_a_triangle() {
    let p = regular(3, 1.0, 0.3);
    let g = compare_feasible(&p, (0..3).map(|e| point(e, 0.5)).collect()).unwrap();
    assert!((g.rho - 0.5).abs() < 1e-12); // normals 120° apart: cos 60°
    assert!(g.center[0].hypot(g.center[1]) < 1e-12); // they meet at the centroid
                                                     // Off the midpoints the three normal lines form a small triangle: no grasp.
    assert!(compare_feasible(&p, (0..3).map(|e| point(e, 0.3)).collect()).is_none());
    // One point contact off its midpoint, the other two edges whole: the normals still meet.
    let g = compare_feasible(&p, vec![point(0, 0.3), whole(1), whole(2)]).unwrap();
    assert!(g.rho > 0.0);
}

#[test]
fn point_contacts_with_open_segments_on_a_hexagon() {
    let p = regular(6, 1.0, 0.0);
    // Midpoints of edges 0 and 2 (normal lines through the centre) and all of edge 4.
    let g = compare_feasible(&p, vec![point(0, 0.5), point(2, 0.5), whole(4)]).unwrap();
    assert!((g.rho - 0.5).abs() < 1e-12);
    assert_eq!(g.edges.map(|e| e % 2), [0, 0, 0]);
    // Two point contacts whose normal lines coincide (opposite midpoints) and one more.
    let g = compare_feasible(&p, vec![point(0, 0.5), point(3, 0.5), point(1, 0.5)]);
    assert!(g.is_none()); // normals at 0°, 60°, 180°: no closure
    let g = compare_feasible(&p, vec![point(0, 0.5), point(3, 0.5), whole(1), whole(4)]);
    assert!(g.is_none()); // every triple has a gap of 180° between its normals
                          // Alternate midpoints: three point contacts whose lines meet at the centre.
    let g = compare_feasible(&p, vec![point(0, 0.5), point(2, 0.5), point(4, 0.5)]).unwrap();
    assert!((g.rho - 0.5).abs() < 1e-12);
    assert!(g.center[0].hypot(g.center[1]) < 1e-12);
    // Validation: t0 > t1 is an error naming `feasible`.
    let mut o = opts(PlanarMethod::Sweep);
    o.feasible = Some(vec![FeasibleSegment {
        edge: 0,
        t0: 0.6,
        t1: 0.4,
    }]);
    let err = optimal_three_finger(&p, &o).unwrap_err().to_string();
    assert!(err.contains("feasible"), "{err}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn sweep_matches_brute_on_star_polygons(
        n in 3usize..16,
        radii in proptest::collection::vec(0.3f64..1.0, 16),
        jitter in proptest::collection::vec(-0.5f64..0.5, 16),
        flip in any::<bool>(),
    ) {
        let mut p = star(&radii[..n], &jitter[..n]);
        if flip { p.reverse(); }
        if polygon::Polygon::new(&p).is_ok() {
            compare(&p);
        }
    }

    #[test]
    fn feasible_sweep_matches_brute(
        n in 3usize..10,
        radii in proptest::collection::vec(0.5f64..1.0, 10),
        cuts in proptest::collection::vec((0.0f64..0.5, 0.5f64..1.0), 20),
    ) {
        let jitter = vec![0.0; n];
        let p = star(&radii[..n], &jitter);
        let feasible: Vec<FeasibleSegment> = (0..2 * n)
            .map(|k| FeasibleSegment { edge: k % n, t0: cuts[k].0 * (k / n) as f64 + 0.5 * cuts[k].0 * (1 - k / n) as f64, t1: cuts[k].1 })
            .collect();
        let mut o = opts(PlanarMethod::Sweep);
        o.feasible = Some(feasible);
        let s = solve(&p, &o);
        o.method = PlanarMethod::Arrangement;
        let a = solve(&p, &o);
        o.method = PlanarMethod::Brute;
        let b = solve(&p, &o);
        prop_assert!((rho(&s) - rho(&b)).abs() < 1e-9);
        prop_assert!((rho(&a) - rho(&b)).abs() < 1e-9);
        let _ = PI;
    }

    /// Point contacts mixed with sub-segments on star polygons, and midpoint contacts on
    /// regular polygons (whose normal lines all meet at the centre).
    #[test]
    fn point_contacts_sweep_matches_brute(
        n in 3usize..10,
        radii in proptest::collection::vec(0.5f64..1.0, 10),
        kinds in proptest::collection::vec(0u8..3, 10),
        ts in proptest::collection::vec(0.05f64..0.95, 10),
        regular_polygon in any::<bool>(),
    ) {
        let p = if regular_polygon {
            regular(n + 2, 1.0, radii[0])
        } else {
            star(&radii[..n], &vec![0.0; n])
        };
        let feasible: Vec<FeasibleSegment> = (0..p.len())
            .filter_map(|e| match kinds[e % 10] {
                0 => Some(point(e, if regular_polygon { 0.5 } else { ts[e % 10] })),
                1 => Some(FeasibleSegment { edge: e, t0: ts[e % 10] / 2.0, t1: 0.5 + ts[e % 10] / 2.0 }),
                _ => None,
            })
            .collect();
        compare_feasible(&p, feasible);
    }
}
