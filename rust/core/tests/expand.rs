//! The expansion engine against the paper's reference enumerations (7.1) and the inequalities
//! of 2.3–2.4. Every random input comes from a proptest-drawn seed, so failures reproduce.

use graspcore_core::brute::{min_zonotope_support, task_support};
use graspcore_core::contact::{contact_wrenches, ContactModel};
use graspcore_core::expand::{residual_radius, ExpandOptions, Expansion};
use graspcore_core::metrics::residual_radius_brute;
use graspcore_core::support::{PointHull, SupportSet, Zonotope};
use graspcore_core::WrenchSystem;
use proptest::prelude::*;

/// A small deterministic generator (xorshift64*), seeded by proptest.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn uniform(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    fn int(&mut self, lo: usize, hi: usize) -> usize {
        lo + (self.next() % (hi - lo + 1) as u64) as usize
    }
    fn gauss(&mut self) -> f64 {
        let u = self.uniform().max(1e-300);
        let v = self.uniform();
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
    /// A scale factor 10^k, k uniform in [-6, 6].
    fn scale(&mut self) -> f64 {
        10f64.powf(self.range(-6.0, 6.0))
    }
}

fn opts() -> ExpandOptions<'static> {
    ExpandOptions::default()
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()) + 1e-13 * scale
}

/// A friction-cone grasp: `m` contacts near a sphere (or circle) with jittered inward normals.
fn friction_grasp(rng: &mut Rng, m: usize, edges: usize, planar: bool) -> (Vec<f64>, usize) {
    let s = if planar { 2 } else { 3 };
    let mut pts = Vec::new();
    let mut nrm = Vec::new();
    for _ in 0..m {
        let mut p: Vec<f64> = (0..s).map(|_| rng.gauss()).collect();
        let l = p.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-9);
        let radius = rng.range(0.5, 1.5);
        p.iter_mut().for_each(|x| *x *= radius / l);
        let n: Vec<f64> = p.iter().map(|x| -x + 0.3 * rng.gauss()).collect();
        pts.extend(p);
        nrm.extend(n);
    }
    let center: Vec<f64> = (0..s).map(|_| 0.1 * rng.gauss()).collect();
    let mu = rng.range(0.1, 1.0);
    let torque_scale = rng.range(0.5, 2.0);
    let cw = contact_wrenches(
        &pts,
        &nrm,
        s,
        ContactModel::Friction { mu, edges },
        &center,
        torque_scale,
    )
    .unwrap();
    let d = cw.system.dim();
    (cw.system.hull_points().0, d)
}

fn scaled(mut pts: Vec<f64>, k: f64) -> Vec<f64> {
    pts.iter_mut().for_each(|x| *x *= k);
    pts
}

/// The expansion of conv(pts) equals the brute-force enumeration.
fn check_hull(pts: &[f64], d: usize) -> Expansion {
    let hull = PointHull::new(pts, d);
    let e = residual_radius(&hull, &opts()).unwrap();
    let n = pts.len() / d;
    let q =
        residual_radius_brute(pts, &(0..n).collect::<Vec<_>>(), d, &Default::default()).unwrap();
    let scale = hull.scale();
    assert!(e.exact, "not exact: {e:?}");
    assert!(
        close(e.upper, q.value, scale),
        "expand {} vs brute {} (scale {scale}, d {d}, n {n})",
        e.upper,
        q.value
    );
    assert!(
        close(e.signed, q.signed, scale),
        "signed: expand {} vs brute {}",
        e.signed,
        q.signed
    );
    assert!(e.lower <= e.upper);
    let u_norm = e.direction.iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!((u_norm - 1.0).abs() < 1e-9);
    if e.upper > 0.0 {
        // The reported direction attains the radius.
        assert!(close(hull.support_value(&e.direction), e.upper, scale));
    }
    e
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    /// Planar friction grasps, 3–20 contacts (d = 3, up to 40 points), scales 1e-6..1e6.
    #[test]
    fn planar_friction_grasps(seed in any::<u64>()) {
        let mut rng = Rng::new(seed);
        let m = rng.int(3, 20);
        let (pts, d) = friction_grasp(&mut rng, m, 2, true);
        let k = rng.scale();
        check_hull(&scaled(pts, k), d);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 250, ..ProptestConfig::default() })]

    /// Spatial friction grasps with up to 20 cone edges in all (d = 6).
    #[test]
    fn spatial_friction_grasps(seed in any::<u64>()) {
        let mut rng = Rng::new(seed);
        let edges = rng.int(4, 6);
        let m = rng.int(3, 20 / edges);
        let (pts, d) = friction_grasp(&mut rng, m, edges, false);
        let k = rng.scale();
        check_hull(&scaled(pts, k), d);
    }

    /// Gaussian point sets in d = 2..6, some shifted off the origin.
    #[test]
    fn gaussian_sets(seed in any::<u64>()) {
        let mut rng = Rng::new(seed);
        let d = rng.int(2, 6);
        let max_n = [0, 0, 60, 40, 24, 20, 16][d];
        let n = rng.int(d + 1, max_n);
        let shift: Vec<f64> = (0..d).map(|_| if rng.uniform() < 0.3 { rng.gauss() } else { 0.0 }).collect();
        let k = rng.scale();
        let pts: Vec<f64> = (0..n * d).map(|i| k * (rng.gauss() + shift[i % d])).collect();
        check_hull(&pts, d);
    }

    /// Bisense and unisense wrenches mixed: conv(±b ∪ w).
    #[test]
    fn bisense_mixes(seed in any::<u64>()) {
        let mut rng = Rng::new(seed);
        let d = rng.int(2, 6);
        let kb = rng.int(1, d);
        let nu = rng.int(1, [0, 0, 20, 16, 12, 10, 8][d]);
        let k = rng.scale();
        let b: Vec<f64> = (0..kb * d).map(|_| k * rng.gauss()).collect();
        let w: Vec<f64> = (0..nu * d).map(|_| k * rng.gauss()).collect();
        let ws = WrenchSystem::new(d, b, w).unwrap();
        check_hull(&ws.hull_points().0, d);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 120, ..ProptestConfig::default() })]

    /// Flat sets (in a hyperplane, through the origin or not): r = 0 and the same signed value.
    #[test]
    fn flat_sets(seed in any::<u64>()) {
        let mut rng = Rng::new(seed);
        let d = rng.int(2, 6);
        let n = rng.int(d, 3 * d);
        let k = rng.scale();
        // Points in span(e_1..e_{d-1}) + offset·e_d, then rotated by a random orthogonal map.
        let offset = if rng.uniform() < 0.5 { 0.0 } else { rng.gauss() };
        let flat: Vec<f64> = (0..n).flat_map(|_| {
            let mut p: Vec<f64> = (0..d - 1).map(|_| rng.gauss()).collect();
            p.push(offset);
            p
        }).collect();
        let rot = random_rotation(&mut rng, d);
        let pts: Vec<f64> = flat.chunks(d).flat_map(|p| {
            (0..d).map(|i| k * (0..d).map(|j| rot[i * d + j] * p[j]).sum::<f64>()).collect::<Vec<_>>()
        }).collect();
        let e = check_hull(&pts, d);
        prop_assert_eq!(e.upper, 0.0);
    }

    /// Repeated points and points repeated up to rounding.
    #[test]
    fn repeated_points(seed in any::<u64>()) {
        let mut rng = Rng::new(seed);
        let d = rng.int(2, 5);
        let n = rng.int(d + 1, [0, 0, 12, 10, 8, 7][d]);
        let k = rng.scale();
        let base: Vec<f64> = (0..n * d).map(|_| k * rng.gauss()).collect();
        let mut pts = base.clone();
        for _ in 0..rng.int(1, n) {
            let i = rng.int(0, n - 1);
            let jitter = if rng.uniform() < 0.5 { 0.0 } else { 1e-15 };
            pts.extend(base[i * d..(i + 1) * d].iter().map(|x| x * (1.0 + jitter)));
        }
        check_hull(&pts, d);
    }

    /// Zonotopes (χ_max) against the (d−1)-subset enumeration.
    #[test]
    fn zonotopes(seed in any::<u64>()) {
        let mut rng = Rng::new(seed);
        let d = rng.int(2, 6);
        let kb = rng.int(0, 2);
        let nu = rng.int(1, [0, 0, 30, 20, 14, 12, 12][d]);
        let k = rng.scale();
        let b: Vec<f64> = (0..kb * d).map(|_| k * rng.gauss()).collect();
        let w: Vec<f64> = (0..nu * d).map(|_| k * rng.gauss()).collect();
        let z = Zonotope::new(&w, &b, d);
        let e = residual_radius(&z, &opts()).unwrap();
        let reference = min_zonotope_support(&w, &b, d, None).unwrap().map_or(0.0, |f| f.offset.max(0.0));
        prop_assert!(e.exact);
        let eps = 1e-10 * z.scale();
        let reference = if reference <= eps { 0.0 } else { reference };
        prop_assert!(close(e.upper, reference, z.scale()), "{} vs {}", e.upper, reference);
        prop_assert_eq!(task_support(None, &e.direction), 0.0);
    }
}

/// A random orthogonal d × d matrix (Gram–Schmidt of a Gaussian matrix), row-major.
fn random_rotation(rng: &mut Rng, d: usize) -> Vec<f64> {
    let mut q: Vec<Vec<f64>> = Vec::new();
    while q.len() < d {
        let mut v: Vec<f64> = (0..d).map(|_| rng.gauss()).collect();
        for b in &q {
            let c: f64 = v.iter().zip(b).map(|(x, y)| x * y).sum();
            v.iter_mut().zip(b).for_each(|(x, y)| *x -= c * y);
        }
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 1e-6 {
            q.push(v.iter().map(|x| x / n).collect());
        }
    }
    q.concat()
}

#[test]
fn larger_spatial_grasps_against_brute() {
    // 3 contacts × 8 edges = 24 points in d = 6: C(24, 6) hyperplanes for the reference.
    let mut rng = Rng::new(7);
    for _ in 0..4 {
        let (pts, d) = friction_grasp(&mut rng, 3, 8, false);
        check_hull(&pts, d);
    }
}

mod support_sets {
    use super::*;
    use graspcore_core::linalg::{dot, norm, rows, singular_values};
    use graspcore_core::screw::cross;
    use graspcore_core::support_sets::{ConeSlice, CoulombCones, Hybrid, Smooth2};

    /// A friction-cone grasp as a wrench system with its contact groups.
    fn grasp(rng: &mut Rng, m: usize, edges: usize, planar: bool) -> (WrenchSystem, Vec<usize>) {
        let (pts, nrm, s) = contacts(rng, m, planar);
        let mu = rng.range(0.2, 1.0);
        let cw = contact_wrenches(
            &pts,
            &nrm,
            s,
            ContactModel::Friction { mu, edges },
            &vec![0.0; s],
            1.0,
        )
        .unwrap();
        (cw.system, cw.contact)
    }

    fn contacts(rng: &mut Rng, m: usize, planar: bool) -> (Vec<f64>, Vec<f64>, usize) {
        let s = if planar { 2 } else { 3 };
        let mut pts = Vec::new();
        let mut nrm = Vec::new();
        for _ in 0..m {
            let p: Vec<f64> = (0..s).map(|_| rng.gauss()).collect();
            let l = p.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-9);
            pts.extend(p.iter().map(|x| x / l));
            nrm.extend(p.iter().map(|x| -x / l + 0.2 * rng.gauss()));
        }
        (pts, nrm, s)
    }

    fn radius(set: &dyn SupportSet) -> Expansion {
        residual_radius(set, &opts()).unwrap()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 150, ..ProptestConfig::default() })]

        /// The paper's chain r_con <= r_hyb <= r_max <= n·r_con (2.3), per-contact groups.
        #[test]
        fn hybrid_chain(seed in any::<u64>()) {
            let mut rng = Rng::new(seed);
            let planar = rng.uniform() < 0.5;
            let m = rng.int(2, if planar { 8 } else { 5 });
            let edges = rng.int(3, 6);
            let (ws, groups) = grasp(&mut rng, m, edges, planar);
            let d = ws.dim();
            let (pts, _) = ws.hull_points();
            let con = radius(&PointHull::new(&pts, d));
            let hyb_set = Hybrid::from_system(&ws, &groups).unwrap();
            let hyb = radius(&hyb_set);
            let max = radius(&Zonotope::new(ws.unisense(), ws.bisense(), d));
            prop_assert!(con.exact && hyb.exact && max.exact);
            let slack = 1e-9 * max.upper;
            prop_assert!(con.upper <= hyb.upper + slack, "{} {}", con.upper, hyb.upper);
            prop_assert!(hyb.upper <= max.upper + slack, "{} {}", hyb.upper, max.upper);
            prop_assert!(hyb.upper <= hyb_set.n_groups() as f64 * con.upper + slack);
            prop_assert!(max.upper <= ws.len() as f64 * con.upper + slack);
        }

        /// Singleton groups make χ_hyb the zonotope; one group makes it conv({0} ∪ points).
        #[test]
        fn hybrid_extremes(seed in any::<u64>()) {
            let mut rng = Rng::new(seed);
            let d = rng.int(2, 5);
            let kb = rng.int(0, 2);
            let nu = rng.int(d, 10);
            let b: Vec<f64> = (0..kb * d).map(|_| rng.gauss()).collect();
            let w: Vec<f64> = (0..nu * d).map(|_| rng.gauss()).collect();
            let singles = Hybrid::new(&w, &(0..nu).collect::<Vec<_>>(), &b, &(nu..nu + kb).collect::<Vec<_>>(), d).unwrap();
            let z = min_zonotope_support(&w, &b, d, None).unwrap().map_or(0.0, |f| f.offset.max(0.0));
            let e = radius(&singles);
            let z = if z <= 1e-10 * singles.scale() { 0.0 } else { z };
            prop_assert!(close(e.upper, z, singles.scale()), "{} vs {}", e.upper, z);
            let one = Hybrid::new(&w, &vec![0; nu], &b, &vec![0; kb], d).unwrap();
            let ws = WrenchSystem::new(d, b.clone(), w.clone()).unwrap();
            let mut pts = ws.hull_points().0;
            pts.extend(vec![0.0; d]);
            let q = residual_radius_brute(&pts, &vec![0; pts.len() / d], d, &Default::default()).unwrap();
            prop_assert!(close(radius(&one).upper, q.value, one.scale()));
        }

        /// χ_2 (2.4 (1)): r_con <= r_chi2 <= sigma_min, with a bracket at the tolerance.
        #[test]
        fn smooth2_chain(seed in any::<u64>()) {
            let mut rng = Rng::new(seed);
            let planar = rng.uniform() < 0.5;
            let m = rng.int(2, if planar { 6 } else { 4 });
            let edges = rng.int(3, 5);
            let (ws, _) = grasp(&mut rng, m, edges, planar);
            let d = ws.dim();
            let con = radius(&PointHull::new(&ws.hull_points().0, d));
            let o = ExpandOptions { tolerance: 1e-6, ..opts() };
            let chi2 = residual_radius(&Smooth2::from_system(&ws), &o).unwrap();
            let sigma = singular_values(&ws.all_rows(), ws.len(), d)[d - 1];
            prop_assert!(chi2.lower <= chi2.upper);
            if chi2.upper > 0.0 {
                let eps = 1e-10 * Smooth2::from_system(&ws).scale();
                prop_assert!(chi2.upper - chi2.lower <= 1e-6 * chi2.upper + 10.0 * eps, "{:?}", chi2);
            }
            prop_assert!(con.upper <= chi2.upper * (1.0 + 1e-9), "{} {}", con.upper, chi2.upper);
            prop_assert!(chi2.lower <= sigma * (1.0 + 1e-9));
            prop_assert!((con.upper > 0.0) == (chi2.upper > 0.0));
        }

        /// Exact cones (soft fingers among them) are bracketed by inscribed and circumscribed
        /// linearisations, and the engine's own bracket is consistent with them.
        #[test]
        fn coulomb_cones_bracketed(seed in any::<u64>()) {
            let mut rng = Rng::new(seed);
            let planar = rng.uniform() < 0.4;
            let m = rng.int(2, if planar { 6 } else { 4 });
            let (pts, nrm, s) = contacts(&mut rng, m, planar);
            let mu = rng.range(0.2, 1.0);
            let center: Vec<f64> = (0..s).map(|_| 0.1 * rng.gauss()).collect();
            let slice = if rng.uniform() < 0.5 { ConeSlice::Disc } else { ConeSlice::Cap };
            let torsion = if planar || rng.uniform() < 0.5 { 0.0 } else { rng.range(0.02, 0.5) };
            let cones = CoulombCones::new(&pts, &nrm, s, mu, &center, rng.range(0.5, 2.0), slice)
                .unwrap()
                .with_torsion(torsion)
                .unwrap();
            let o = ExpandOptions { tolerance: 1e-6, ..opts() };
            let exact = residual_radius(&cones, &o).unwrap();
            let d = cones.dim();
            let edges = if planar { 24 } else { 12 };
            let inner = radius(&PointHull::new(&cones.linearisation(edges, false), d));
            let outer = radius(&PointHull::new(&cones.linearisation(edges, true), d));
            let slack = 1e-9 * cones.scale();
            prop_assert!(inner.upper <= exact.upper + slack, "inner {} exact {:?}", inner.upper, exact);
            prop_assert!(exact.lower <= outer.upper + slack, "outer {} exact {:?}", outer.upper, exact);
            prop_assert!(inner.upper <= outer.upper + slack);
            // The bracket is always valid; on smooth sets it may stop short of the requested 1e-6
            // when an insertion fails its convexity check (`exact == false`), at a few 1e-6.
            if exact.upper > 0.0 {
                prop_assert!(exact.upper - exact.lower <= 1e-5 * exact.upper + 10.0 * slack,
                    "bracket {:?} exact={} iters={}", (exact.lower, exact.upper), exact.exact, exact.iterations);
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

        /// A soft finger's support point is a wrench of the set — a cone force of unit length
        /// (at most unit for the cap) and a moment about the normal within γ times its normal
        /// force — that attains the support value, and no inscribed linearisation's point
        /// exceeds that value.
        #[test]
        fn soft_cone_support_is_attained_and_maximal(seed in any::<u64>()) {
            let mut rng = Rng::new(seed);
            let m = rng.int(1, 4);
            let (pts, nrm, _) = contacts(&mut rng, m, false);
            let (mu, torsion, scale) = (rng.range(0.1, 1.5), rng.range(0.0, 0.5), rng.range(0.5, 2.0));
            let cap = rng.uniform() < 0.5;
            let slice = if cap { ConeSlice::Cap } else { ConeSlice::Disc };
            let cones = CoulombCones::new(&pts, &nrm, 3, mu, &[0.0; 3], scale, slice)
                .unwrap()
                .with_torsion(torsion)
                .unwrap();
            let u: Vec<f64> = (0..6).map(|_| rng.gauss()).collect();
            let mut w = [0.0; 6];
            let h = cones.support(&u, &mut w);
            let tol = 1e-12 * (1.0 + h.abs());
            prop_assert!((dot(&u, &w) - h).abs() <= tol, "{} {h}", dot(&u, &w));
            let f = [w[0], w[1], w[2]];
            let len = norm(&f);
            let unit = if cap { len <= 1.0 + 1e-12 } else { (len - 1.0).abs() <= 1e-12 };
            prop_assert!(unit, "force of length {len}");
            let feasible = (0..m).any(|k| {
                let n = &nrm[3 * k..3 * k + 3];
                let n: Vec<f64> = n.iter().map(|x| x / norm(n)).collect();
                let fn_ = dot(&f, &n);
                let inside = fn_ >= len / (1.0 + mu * mu).sqrt() - 1e-12;
                let arm = [pts[3 * k] / scale, pts[3 * k + 1] / scale, pts[3 * k + 2] / scale];
                let t = cross(&arm, &f);
                let moment: Vec<f64> = (0..3).map(|i| w[3 + i] - t[i]).collect();
                let along = dot(&moment, &n);
                let off: f64 = (0..3).map(|i| (moment[i] - along * n[i]).powi(2)).sum::<f64>().sqrt();
                inside && off <= 1e-12 && along.abs() <= torsion / scale * fn_ + 1e-12
            });
            prop_assert!(feasible, "{w:?} is not a wrench of the set");
            let lin = cones.linearisation(16, false);
            let best = rows(&lin, 6).map(|x| dot(x, &u)).fold(f64::NEG_INFINITY, f64::max);
            prop_assert!(best <= h + tol, "{best} > {h}");
        }
    }

    /// Soft fingers' torsion must be finite, non-negative, and on 3-D contacts.
    #[test]
    fn soft_cone_torsion_is_checked() {
        let cones = |s: usize, torsion: f64| {
            let p = vec![1.0; 2 * s];
            CoulombCones::new(&p, &p, s, 0.5, &vec![0.0; s], 1.0, ConeSlice::Disc)
                .unwrap()
                .with_torsion(torsion)
        };
        for (s, torsion) in [(3, -0.1), (3, f64::NAN), (3, f64::INFINITY), (2, 0.1)] {
            let err = cones(s, torsion).unwrap_err().to_string();
            assert!(err.contains("torsion"), "{err}");
        }
        assert!(cones(2, 0.0).is_ok() && cones(3, 0.3).is_ok());
        // Torque arms or torsion beyond the engine's range are errors naming the argument.
        let far = CoulombCones::new(
            &[1e160, 0.0, 0.0],
            &[-1.0, 0.0, 0.0],
            3,
            0.5,
            &[0.0; 3],
            1.0,
            ConeSlice::Disc,
        );
        assert!(far.unwrap_err().to_string().contains("points"));
        let twist = cones(3, 1e160).unwrap_err().to_string();
        assert!(
            twist.contains("torsion") && twist.contains("torque_scale"),
            "{twist}"
        );
    }

    /// Bisense-only χ_2 is the ellipsoid W·Bⁿ: r = sigma_min exactly.
    #[test]
    fn smooth2_bisense_is_sigma_min() {
        let mut rng = Rng::new(11);
        for d in 2..=6 {
            let n = d + 3;
            let b: Vec<f64> = (0..n * d).map(|_| rng.gauss()).collect();
            let sigma = singular_values(&b, n, d)[d - 1];
            let o = ExpandOptions {
                tolerance: 1e-8,
                ..opts()
            };
            let e = residual_radius(&Smooth2::new(&[], &b, d), &o).unwrap();
            assert!(
                e.lower <= sigma * (1.0 + 1e-12) && sigma <= e.upper * (1.0 + 1e-12),
                "{e:?} {sigma}"
            );
            assert!((e.upper - sigma).abs() <= 1e-7 * sigma);
        }
    }

    /// The planar disc is exactly the two-edge cone: the engine is exact there.
    #[test]
    fn planar_disc_equals_two_edges() {
        let mut rng = Rng::new(5);
        for _ in 0..50 {
            let (pts, nrm, _) = contacts(&mut rng, 4, true);
            let mu = rng.range(0.2, 1.0);
            let cones =
                CoulombCones::new(&pts, &nrm, 2, mu, &[0.0, 0.0], 1.0, ConeSlice::Disc).unwrap();
            let cw = contact_wrenches(
                &pts,
                &nrm,
                2,
                ContactModel::Friction { mu, edges: 2 },
                &[0.0, 0.0],
                1.0,
            )
            .unwrap();
            let lin = radius(&PointHull::new(&cw.system.hull_points().0, 3));
            let e = radius(&cones);
            assert!(
                close(e.upper, lin.upper, 1.0),
                "{} {} {pts:?} {nrm:?} {mu} {e:?} {lin:?}",
                e.upper,
                lin.upper
            );
        }
    }

    /// The fine linearisations squeeze the exact value.
    #[test]
    fn fine_linearisations_converge() {
        let mut rng = Rng::new(3);
        let mut checked = 0;
        while checked < 5 {
            let (pts, nrm, _) = contacts(&mut rng, 4, false);
            for slice in [ConeSlice::Disc, ConeSlice::Cap] {
                let cones = CoulombCones::new(&pts, &nrm, 3, 0.6, &[0.0; 3], 1.0, slice).unwrap();
                let e = residual_radius(
                    &cones,
                    &ExpandOptions {
                        tolerance: 1e-7,
                        ..opts()
                    },
                )
                .unwrap();
                if e.upper == 0.0 {
                    continue;
                }
                let inner = radius(&PointHull::new(&cones.linearisation(24, false), 6)).upper;
                let outer = radius(&PointHull::new(&cones.linearisation(24, true), 6)).upper;
                assert!(inner <= e.upper * (1.0 + 1e-9) && e.lower <= outer * (1.0 + 1e-9));
                assert!(outer - inner <= 0.05 * e.upper, "{inner} {outer} {e:?}");
                checked += 1;
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(60))]
    /// Balls of other norms and flat ellipsoids (2.4 (3)): the largest cube, cross-polytope
    /// and force-section disc inside G by the expansion equal the reference enumeration's
    /// `min_f c_f / h_B(n_f)`, for l1 and linf, with and without a task set.
    #[test]
    fn box_cross_and_section_balls_equal_the_enumeration(seed in any::<u64>(), planar in any::<bool>()) {
        use graspcore_core::expand::BallNorm;
        use graspcore_core::metrics::{quality, Method, Metric, Request};
        let mut rng = Rng::new(seed);
        let (m, e) = if planar { (rng.int(3, 5), 2) } else { (rng.int(3, 4), rng.int(3, 4)) };
        let (pts, d) = friction_grasp(&mut rng, m, e, planar);
        let ws = WrenchSystem::unisense_only(d, pts).unwrap();
        let task: Vec<f64> = (0..2 * d).map(|_| 0.02 * rng.gauss()).collect();
        // the force-only section (a projector: a flat ellipsoid)
        let mut force = vec![0.0; d * d];
        (0..d / 2).for_each(|i| force[i * d + i] = 1.0);
        for ball in [BallNorm::Box, BallNorm::Cross, BallNorm::Lp(3.0), BallNorm::Shape(&force)] {
            for metric in [Metric::L1, Metric::Linf] {
                for t in [None, Some(&task[..])] {
                    let mut req = match ball {
                        BallNorm::Shape(a) => Request::new(metric).shape(a),
                        _ => Request::new(metric).ball(ball),
                    };
                    if let Some(t) = t {
                        req = req.task(t);
                    }
                    let fast = quality(&ws, &req).unwrap();
                    let slow = quality(&ws, &req.method(Method::Brute)).unwrap();
                    prop_assert!(close(fast.value, slow.value, 1.0), "{ball:?} {metric:?}: {} vs {}", fast.value, slow.value);
                }
            }
        }
    }

    /// A task set that leaves G: the expansion and the reference enumeration agree on
    /// `signed`, minus the largest distance from a task wrench to G (full and flat sets).
    #[test]
    fn tasks_outside_g_have_the_same_signed_value(seed in any::<u64>(), flat in any::<bool>()) {
        use graspcore_core::metrics::{quality, Method, Metric, Request};
        let mut rng = Rng::new(seed);
        let d = rng.int(2, 4);
        let n = rng.int(d + 1, 8);
        let mut pts: Vec<f64> = (0..n * d).map(|_| rng.gauss()).collect();
        if flat {
            (0..n).for_each(|i| pts[i * d + d - 1] = 0.0);
        }
        let ws = WrenchSystem::unisense_only(d, pts).unwrap();
        let task: Vec<f64> = (0..2 * d).map(|_| 3.0 * rng.gauss()).collect();
        for metric in [Metric::L1, Metric::Linf] {
            let req = Request::new(metric).task(&task);
            let fast = quality(&ws, &req).unwrap();
            let slow = quality(&ws, &req.method(Method::Brute)).unwrap();
            prop_assert!(close(fast.signed, slow.signed, 1.0), "{metric:?}: {} vs {}", fast.signed, slow.signed);
            prop_assert!(close(fast.value, slow.value, 1.0));
        }
    }

    /// `value_only` (what the batch asks) changes nothing but the direction and support, which
    /// come back empty, and a task's closure flag, which it does not test: the same value,
    /// signed value and bounds, bit for bit (and closure without a task), for the
    /// support-function metrics, with and without an offset, a task set or an ellipsoid.
    #[test]
    fn value_only_keeps_the_value(seed in any::<u64>(), shift in -0.1f64..0.1) {
        use graspcore_core::metrics::{quality, Metric, Request};
        let mut rng = Rng::new(seed);
        let (m, e) = (rng.int(3, 5), rng.int(3, 6));
        let (pts, d) = friction_grasp(&mut rng, m, e, false);
        let ws = WrenchSystem::unisense_only(d, pts).unwrap();
        let task: Vec<f64> = (0..2 * d).map(|_| shift * rng.gauss()).collect();
        let shape: Vec<f64> = (0..d * d).map(|k| if k % (d + 1) == 0 { 1.0 + (k % 3) as f64 } else { 0.0 }).collect();
        for metric in [Metric::L1, Metric::Linf, Metric::Hybrid, Metric::L2] {
            let plain = Request::new(metric);
            for req in [plain, plain.task(&task[..d]), plain.task(&task), plain.shape(&shape)] {
                let full = quality(&ws, &req).unwrap();
                let value = quality(&ws, &req.value_only()).unwrap();
                prop_assert_eq!(
                    (value.value, value.signed, value.bounds),
                    (full.value, full.signed, full.bounds),
                    "{:?}", metric
                );
                prop_assert!(req.task.is_some() || value.closed == full.closed);
                prop_assert!(value.direction.is_empty() && value.support.is_empty());
            }
        }
    }
}

#[test]
fn box_and_cross_balls_of_analytic_polytopes() {
    use graspcore_core::expand::BallNorm;
    use graspcore_core::metrics::{quality, Metric, Request};
    for d in 2..=6usize {
        let mut cross = Vec::new();
        for i in 0..d {
            for s in [1.0, -1.0] {
                let mut p = vec![0.0; d];
                p[i] = s;
                cross.extend(p);
            }
        }
        let cube: Vec<f64> = (0..1u32 << d)
            .flat_map(|b| (0..d).map(move |k| if b >> k & 1 == 1 { 1.0 } else { -1.0 }))
            .collect();
        let r = |pts: &[f64], ball| {
            let ws = WrenchSystem::unisense_only(d, pts.to_vec()).unwrap();
            quality(&ws, &Request::new(Metric::L1).ball(ball))
                .unwrap()
                .value
        };
        // a cube [-r, r]^d fits in the cross-polytope for d·r <= 1; the other three are 1
        assert!(
            (r(&cross, BallNorm::Box) - 1.0 / d as f64).abs() < 1e-12,
            "d={d}"
        );
        assert!((r(&cross, BallNorm::Cross) - 1.0).abs() < 1e-12);
        assert!((r(&cube, BallNorm::Box) - 1.0).abs() < 1e-12);
        assert!((r(&cube, BallNorm::Cross) - 1.0).abs() < 1e-12);
        assert!((r(&cube, BallNorm::Euclidean) - 1.0).abs() < 1e-12);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// The outside probe (Wolfe's point, certified by a separating hyperplane) changes no
    /// result: with and without it the expansion returns the same radius and signed value (to
    /// rounding: an inside origin starts the expansion from Wolfe's corral instead of its own
    /// simplex), on friction grasps shifted so that the origin sits near, inside or outside the
    /// boundary.
    #[test]
    fn the_outside_probe_changes_no_result(seed in any::<u64>(), shift in -1.5f64..1.5) {
        let mut rng = Rng::new(seed);
        let (m, e) = (rng.int(3, 5), rng.int(3, 6));
        let (mut pts, d) = friction_grasp(&mut rng, m, e, false);
        let dir: Vec<f64> = (0..d).map(|_| rng.gauss()).collect();
        let n = dir.iter().map(|x| x * x).sum::<f64>().sqrt();
        let r = residual_radius(&PointHull::new(&pts, d), &opts()).unwrap().upper.max(1e-3);
        pts.chunks_exact_mut(d).for_each(|p| {
            p.iter_mut().zip(&dir).for_each(|(x, v)| *x += shift * r * v / n);
        });
        let plain = residual_radius(&PointHull::new(&pts, d), &opts()).unwrap();
        let probed = residual_radius(
            &PointHull::new(&pts, d),
            &ExpandOptions { probe_outside: true, ..opts() },
        )
        .unwrap();
        prop_assert!((plain.upper - probed.upper).abs() <= 1e-12 * (1.0 + plain.upper.abs()));
        prop_assert_eq!(plain.exact, probed.exact);
        prop_assert!((plain.signed - probed.signed).abs() <= 1e-12 * (1.0 + plain.signed.abs()));
    }
}

/// `min_{|u|=1} h(u)` of a convex polygon conv(pts) from its edges: the origin's smallest edge
/// offset when it is inside, minus its distance to the nearest edge segment when outside. Only
/// cross products and projections onto segments, accurate to rounding on thin polygons too.
fn polygon_signed_distance(pts: &[[f64; 2]]) -> f64 {
    let scale = pts.iter().map(|p| p[0].hypot(p[1])).fold(0.0, f64::max);
    let cross = |o: &[f64; 2], a: &[f64; 2], b: &[f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let (mut offset, mut distance) = (f64::INFINITY, f64::INFINITY);
    for p in pts {
        for q in pts {
            let (ex, ey) = (q[0] - p[0], q[1] - p[1]);
            let len = ex.hypot(ey);
            // An edge (or a chord within rounding of one) has every point on its left.
            if len == 0.0 || pts.iter().any(|r| cross(p, q, r) < -1e-13 * scale * scale) {
                continue;
            }
            offset = offset.min(cross(p, q, &[0.0, 0.0]) / len);
            let t = (-(p[0] * ex + p[1] * ey) / (len * len)).clamp(0.0, 1.0);
            distance = distance.min((p[0] + t * ex).hypot(p[1] + t * ey));
        }
    }
    if offset > 0.0 {
        offset
    } else {
        -distance
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    /// Polygons 1e-9 to 1e-4 of their size thick, the origin often within that of their
    /// boundary: the expansion's `signed` (radius inside, minus Wolfe's distance outside) is
    /// the edges'. Wolfe once stopped at a gap measured against the scale squared, which left
    /// distances below 1e-6 of the scale without a correct digit, and then picked support
    /// points along a direction its rounding had turned.
    #[test]
    fn thin_polygons_against_their_edges(seed in any::<u64>()) {
        let mut rng = Rng::new(seed);
        let n = rng.int(3, 12);
        let thickness = 10f64.powf(rng.range(-9.0, -4.0));
        let (c, s) = rng.range(0.0, std::f64::consts::TAU).sin_cos();
        let shift = [rng.gauss() * thickness, rng.gauss() * thickness];
        let k = rng.scale();
        let pts: Vec<[f64; 2]> = (0..n)
            .map(|_| {
                let (x, y) = (rng.gauss(), rng.gauss() * thickness);
                [(c * x - s * y + shift[0]) * k, (s * x + c * y + shift[1]) * k]
            })
            .collect();
        let flat: Vec<f64> = pts.iter().flatten().copied().collect();
        let hull = PointHull::new(&flat, 2);
        let scale = hull.scale();
        let e = residual_radius(&hull, &opts()).unwrap();
        let truth = polygon_signed_distance(&pts);
        // Inside, a support point within the side tolerance of the nearest facet ends the
        // expansion (`tol::SIDE`); outside, Wolfe's distance is within `tol::DISTANCE`.
        let tolerance = if truth > 0.0 { 1.01e-10 } else { 1e-11 };
        if truth.abs() > 1e-10 * scale {
            prop_assert!(
                (e.signed - truth).abs() <= tolerance * scale,
                "signed {} against the edges' {} (scale {scale})", e.signed / scale, truth / scale
            );
        }
    }
}
