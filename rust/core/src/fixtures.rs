//! Analytic point sets shared by the unit tests: the cross-polytope and the cube.

/// The 2d points ±e_i of R^d, row-major (inradius 1/√d).
pub fn cross_polytope(d: usize) -> Vec<f64> {
    let mut pts = Vec::with_capacity(2 * d * d);
    for i in 0..d {
        for s in [1.0, -1.0] {
            let mut p = vec![0.0; d];
            p[i] = s;
            pts.extend(p);
        }
    }
    pts
}

/// The 2^d vertices of [-1, 1]^d, row-major.
pub fn cube(d: usize) -> Vec<f64> {
    (0..1u32 << d)
        .flat_map(|b| (0..d).map(move |k| if b >> k & 1 == 1 { 1.0 } else { -1.0 }))
        .collect()
}
