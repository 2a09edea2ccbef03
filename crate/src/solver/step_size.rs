//! Step-size selection of the adaptive integrator ([`super::dopri5`]): the starting
//! step (Hairer's heuristic; E. Hairer, S. P. Nørsett, G. Wanner, *Solving ODEs I*,
//! 2nd ed., Sec. II.4), the growth after an accepted attempt and the cut after a
//! rejected one (the error norm's fifth root, the method's order being 5).

use super::{Ode, Settings};

/// The step's cut after a rejected attempt of error norm `err` (> 1): 0.9·err^(−1/5)
/// within [0.1, 0.9], and 0.1 for an error that is not finite.
#[inline]
pub(super) fn shrink(err: f64) -> f64 {
    if err.is_finite() {
        (0.9 * err.powf(-0.2)).clamp(0.1, 0.9)
    } else {
        0.1
    }
}

/// The step's growth factor after an accepted attempt of error norm `err` (≤ 1):
/// 0.9·err^(−1/5) within [0.2, 5]. An error below (0.9/5)⁵ gives the upper bound; above
/// it the fifth root is [`inv_fifth_root`], not the power function (a library call of
/// some 120 instructions a step natively, more in wasm).
#[inline]
pub(super) fn growth(err: f64) -> f64 {
    const FULL: f64 = 0.18 * 0.18 * 0.18 * 0.18 * 0.18;
    if err <= FULL {
        5.0
    } else if err <= 1.0 {
        (0.9 * inv_fifth_root(err)).clamp(0.2, 5.0)
    } else {
        (0.9 * err.powf(-0.2)).clamp(0.2, 5.0)
    }
}

/// x^(−1/5) for x in [1e-4, 1], to round-off: a first guess from the exponent
/// bits (the bit pattern is about a scaled log₂ x) and five Newton steps
/// y ← y·(6 − x·y⁵)/5, each squaring the relative error (times 3).
#[inline]
fn inv_fifth_root(x: f64) -> f64 {
    const ONE: i64 = 0x3FF0_0000_0000_0000;
    let bits = x.to_bits() as i64;
    let mut y = f64::from_bits((ONE - (bits - ONE) / 5) as u64);
    for _ in 0..5 {
        let y2 = y * y;
        y *= (6.0 - x * y2 * y2 * y) * 0.2;
    }
    y
}

/// The first step from (t, y) with derivative `k1` there: Hairer's starting-step
/// heuristic (one extra evaluation of the right-hand side).
pub(super) fn initial_step<const N: usize, S: Ode<N>>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    k1: &[f64; N],
    set: &Settings,
    scales: &[f64; N],
    ne: usize,
) -> f64 {
    // Hairer's starting-step heuristic
    let sc = |i: usize| set.rtol * (scales[i] + y[i].abs());
    let mut d0: f64 = 0.0;
    let mut d1: f64 = 0.0;
    for i in 0..ne {
        d0 += (y[i] / sc(i)).powi(2);
        d1 += (k1[i] / sc(i)).powi(2);
    }
    let (d0, d1) = ((d0 / ne as f64).sqrt(), (d1 / ne as f64).sqrt());
    let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h0 = h0.min(set.h_max);
    let mut y1 = *y;
    for (yi, ki) in y1.iter_mut().zip(k1) {
        *yi += h0 * ki;
    }
    let k2 = sys.rhs(t + h0, &y1);
    let mut d2: f64 = 0.0;
    for i in 0..ne {
        d2 += ((k2[i] - k1[i]) / sc(i)).powi(2);
    }
    let d2 = (d2 / ne as f64).sqrt() / h0;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(0.2)
    };
    (100.0 * h0).min(h1).min(set.h_max).max(1e-12)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fifth_root_of_the_step_control_matches_powf() {
        let mut worst: f64 = 0.0;
        let n = 100_000;
        for i in 0..=n {
            // log-uniform over [1e-4, 1], and the domain's ends
            let x = 10f64.powf(-4.0 * i as f64 / n as f64);
            let exact = x.powf(-0.2);
            worst = worst.max((inv_fifth_root(x) - exact).abs() / exact);
        }
        assert!(worst < 5e-16, "worst relative error {worst:e}"); // about 2 ulp
        assert_eq!(growth(1e-6), 5.0);
        assert!((growth(1.0) - 0.9).abs() < 1e-12);
        assert!((growth(0.5) - 0.9 * 0.5f64.powf(-0.2)).abs() < 1e-12);
    }

    #[test]
    fn a_rejected_step_is_cut_to_between_a_tenth_and_nine_tenths() {
        assert_eq!(shrink(f64::INFINITY), 0.1);
        assert_eq!(shrink(f64::NAN), 0.1);
        assert_eq!(shrink(1e9), 0.1);
        assert!((shrink(1.0) - 0.9).abs() < 1e-15);
        assert!((shrink(2.0) - 0.9 * 2f64.powf(-0.2)).abs() < 1e-15);
    }
}
