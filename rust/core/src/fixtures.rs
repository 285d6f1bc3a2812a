//! Point sets shared by the unit tests: the analytic cross-polytope and cube, and a fixed
//! random stream.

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

/// A fixed xorshift stream of uniform numbers in [-1, 1), for tests that need many random
/// cases reproducibly.
pub fn uniform_stream(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}
