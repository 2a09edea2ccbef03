//! Wheel-flat geometry, Section 2.2 (Eqs 8 and 9) and Section 4.3 (British Rail's
//! flat depths). Positions are along the rail from the flat's first contact, m; the
//! geometry error e_z is negative where the wheel drops (m); its slope de_z/dx is
//! dimensionless, so the velocity input is ė_z = V·de_z/dx.

use serde::Serialize;

/// Which flat shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FlatShape {
    /// Freshly slid: a chord of length L (Eq 8), a cusped error.
    Fresh,
    /// Rounded / versine (Eq 9), Lyon's service-worn shape, depth L²/16R.
    Rounded,
}

/// Eq 8: freshly slid flat of length `l_m` on a wheel of radius `r_m`, at position
/// `x_m` from first contact. Returns (e_z m, de_z/dx). The report prints ė_z = ∓V sin ψ
/// (small-angle); the exact derivative of e_z = −R(1 − cos ψ), sin ψ = x/R, is ∓V tan ψ.
pub fn fresh_error(x_m: f64, l_m: f64, r_m: f64) -> (f64, f64) {
    if x_m <= 0.0 || x_m >= l_m {
        return (0.0, 0.0);
    }
    let (s, sign) = if x_m <= 0.5 * l_m {
        (x_m / r_m, -1.0)
    } else {
        ((l_m - x_m) / r_m, 1.0)
    };
    let c = (1.0 - s * s).max(0.0).sqrt();
    (-r_m * (1.0 - c), sign * s / c)
}

/// Eq 9: rounded (versine) flat of length `l_m` and depth `d_m` at position `x_m`.
/// Returns (e_z m, de_z/dx). The printed ė_z lacks a factor π; this is the exact
/// derivative −(π D_f / L) sin(2πx/L) (docs/MODEL.md).
pub fn rounded_error(x_m: f64, l_m: f64, d_m: f64) -> (f64, f64) {
    if x_m <= 0.0 || x_m >= l_m {
        return (0.0, 0.0);
    }
    let w = std::f64::consts::TAU / l_m;
    let (s, c) = sin_cos_turns(x_m / l_m);
    (-0.5 * d_m * (1.0 - c), -0.5 * d_m * w * s)
}

/// (sin 2πθ, cos 2πθ) for a fraction of a turn θ (here 0 < θ < 1, a position along a
/// rounded flat), to within an ulp or two of `f64::sin_cos`: the quadrant is taken off θ
/// itself (θ − q/4, no reduction by an inexact π/2), and sine and cosine of the rest
/// (|2π r| ≤ π/4) come from the minimax polynomials of fdlibm's `__kernel_sin` and
/// `__kernel_cos` (Sun Microsystems, 1993). A rounded flat's excitation is evaluated at
/// every stage of every step; the library routine, with its general range reduction,
/// was the largest single cost of a flat sweep's right-hand side (13 % of a 4-DOF cell's
/// instructions; a larger share in wasm, whose libm is slower).
#[inline]
fn sin_cos_turns(theta: f64) -> (f64, f64) {
    // the nearest quarter turn; θ ≥ 0 here, so truncation is the floor (one instruction,
    // where `round` is a library call on x86-64's baseline)
    let q = if theta >= 0.0 {
        (4.0 * theta + 0.5) as i64 as f64
    } else {
        (4.0 * theta + 0.5).floor()
    };
    let (sin, cos) = sin_cos_kernel(std::f64::consts::TAU * (theta - 0.25 * q));
    match (q as i64).rem_euclid(4) {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

/// (sin x, cos x) for |x| ≤ π/4: fdlibm's `__kernel_sin` and `__kernel_cos` polynomials.
#[inline]
#[allow(clippy::excessive_precision)] // fdlibm's coefficients as it prints them
fn sin_cos_kernel(x: f64) -> (f64, f64) {
    const S: [f64; 6] = [
        -1.666_666_666_666_663_243_48e-1,
        8.333_333_333_322_489_461_24e-3,
        -1.984_126_982_985_794_931_34e-4,
        2.755_731_370_707_006_767_89e-6,
        -2.505_076_025_340_686_341_95e-8,
        1.589_690_995_211_550_102_21e-10,
    ];
    const C: [f64; 6] = [
        4.166_666_666_666_660_190_37e-2,
        -1.388_888_888_887_410_957_49e-3,
        2.480_158_728_947_672_941_78e-5,
        -2.755_731_435_139_066_330_35e-7,
        2.087_572_321_298_174_827_90e-9,
        -1.135_964_755_778_819_482_65e-11,
    ];
    let z = x * x;
    let sp = z * (S[1] + z * (S[2] + z * (S[3] + z * (S[4] + z * S[5]))));
    let sin = x + x * z * (S[0] + sp);
    let r = z * z * (C[0] + z * (C[1] + z * (C[2] + z * (C[3] + z * (C[4] + z * C[5])))));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    (sin, w + (((1.0 - w) - hz) + r))
}

/// British Rail "rounded" flat depth d = L²/(16 R_w) (Section 4.3; Eq 9's D_f), m.
pub fn rounded_depth(l_m: f64, r_m: f64) -> f64 {
    l_m * l_m / (16.0 * r_m)
}

/// British Rail freshly-slid flat depth d = R_w − √(R_w² − L²/4) (Section 4.3), m.
pub fn fresh_depth(l_m: f64, r_m: f64) -> f64 {
    r_m - (r_m * r_m - 0.25 * l_m * l_m).max(0.0).sqrt()
}

/// Inverse of [`rounded_depth`]: L = 4√(R d), m.
pub fn rounded_length(d_m: f64, r_m: f64) -> f64 {
    4.0 * (r_m * d_m).sqrt()
}

/// Inverse of [`fresh_depth`]: L = 2√(2 R d − d²), m.
pub fn fresh_length(d_m: f64, r_m: f64) -> f64 {
    2.0 * (2.0 * r_m * d_m - d_m * d_m).max(0.0).sqrt()
}

/// Depth for a shape, m.
pub fn depth(shape: FlatShape, l_m: f64, r_m: f64) -> f64 {
    match shape {
        FlatShape::Fresh => fresh_depth(l_m, r_m),
        FlatShape::Rounded => rounded_depth(l_m, r_m),
    }
}

/// The longest flat a wheel of radius `r_m` may carry, m: the radius itself, a chord
/// subtending ~58° (far beyond any service flat). Every flat input is checked against it.
pub fn max_length(r_m: f64) -> f64 {
    r_m
}

/// The depth of the longest flat ([`max_length`]) of `shape` on a wheel of radius `r_m`,
/// m: the cap of a flat given by its depth (R/16 rounded, R(1 − √3/2) freshly slid).
pub fn max_depth(shape: FlatShape, r_m: f64) -> f64 {
    depth(shape, max_length(r_m), r_m)
}

/// Length for a shape, m.
pub fn length(shape: FlatShape, d_m: f64, r_m: f64) -> f64 {
    match shape {
        FlatShape::Fresh => fresh_length(d_m, r_m),
        FlatShape::Rounded => rounded_length(d_m, r_m),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_deepest_flat_is_that_of_a_chord_as_long_as_the_radius() {
        let r = 0.4572; // 18 in
        assert!((max_depth(FlatShape::Rounded, r) - r / 16.0).abs() < 1e-15);
        let fresh = r * (1.0 - 3f64.sqrt() / 2.0);
        assert!((max_depth(FlatShape::Fresh, r) - fresh).abs() < 1e-15);
        for shape in [FlatShape::Rounded, FlatShape::Fresh] {
            let d = max_depth(shape, r);
            assert!((length(shape, d, r) - max_length(r)).abs() < 1e-12);
        }
    }

    #[test]
    fn the_sin_cos_kernel_matches_the_library_to_an_ulp() {
        let mut worst: f64 = 0.0;
        let n = 200_000;
        for i in -n..=n {
            let x = std::f64::consts::FRAC_PI_4 * i as f64 / n as f64;
            let (s, c) = sin_cos_kernel(x);
            let (s0, c0) = x.sin_cos();
            worst = worst
                .max((s - s0).abs() / f64::EPSILON / s0.abs().max(f64::MIN_POSITIVE))
                .max((c - c0).abs() / f64::EPSILON / c0.abs());
        }
        assert!(worst <= 1.0, "worst difference {worst} ulp");
    }

    #[test]
    fn sin_cos_turns_matches_the_library_in_every_quadrant() {
        // the library's argument 2π·θ is itself rounded (up to ~7e-16 near a full turn),
        // sin_cos_turns reduces θ exactly: they agree to that rounding
        let mut worst: f64 = 0.0;
        let n = 200_000;
        for i in 0..=n {
            let theta = i as f64 / n as f64;
            for th in [theta, theta + 1e-9, (theta - 1e-9).max(0.0)] {
                let (s, c) = sin_cos_turns(th);
                let (s0, c0) = (std::f64::consts::TAU * th).sin_cos();
                worst = worst.max((s - s0).abs()).max((c - c0).abs());
            }
        }
        for th in [-0.7, -0.3, -0.125, -0.1, -1e-9] {
            let (s, c) = sin_cos_turns(th);
            let (s0, c0) = (std::f64::consts::TAU * th).sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst <= 1e-15, "worst |difference| {worst:e}");
        // exact where the turn is exact
        assert_eq!(sin_cos_turns(0.0), (0.0, 1.0));
        assert_eq!(sin_cos_turns(0.5), (-0.0, -1.0));
        assert_eq!(sin_cos_turns(0.25), (1.0, -0.0));
        assert_eq!(sin_cos_turns(1.0), (0.0, 1.0));
    }

    #[test]
    fn depths_invert_and_fresh_is_about_twice_rounded() {
        let r = 18.0 * 0.0254;
        for l_in in [0.5, 1.0, 2.0, 3.0, 4.0] {
            let l = l_in * 0.0254;
            assert!((rounded_length(rounded_depth(l, r), r) / l - 1.0).abs() < 1e-12);
            assert!((fresh_length(fresh_depth(l, r), r) / l - 1.0).abs() < 1e-9);
            let ratio = fresh_depth(l, r) / rounded_depth(l, r);
            assert!((ratio - 2.0).abs() < 0.01, "{ratio}");
        }
    }

    #[test]
    fn slopes_are_derivatives() {
        let r = 0.4572;
        let l = 0.0508;
        let d = rounded_depth(l, r);
        for x in [0.003, 0.01, 0.02, 0.03, 0.045] {
            let h = 1e-7;
            let num = (rounded_error(x + h, l, d).0 - rounded_error(x - h, l, d).0) / (2.0 * h);
            assert!((num - rounded_error(x, l, d).1).abs() < 1e-6);
            let num = (fresh_error(x + h, l, r).0 - fresh_error(x - h, l, r).0) / (2.0 * h);
            assert!((num - fresh_error(x, l, r).1).abs() < 1e-6);
        }
        // the centre of a fresh flat is its deepest point
        assert!((fresh_error(0.5 * l, l, r).0 + fresh_depth(l, r)).abs() < 1e-15);
    }
}
