//! Hertz wheel/rail contact, Section 2.1, Eqs 2-4 (and Table 4-1 rows 7 and 10).
//!
//! Eq 2 gives the approach of two steel bodies; Eq 3 defines the secant stiffness
//! K_H = P/δ; Eq 4 writes it as C1·P^(1/3). The report's C1 ≈ 3e5 (lb, in) and its
//! tables are *tangent* stiffnesses dP/dδ (docs/MODEL.md): for F = (2 K δ / 3)^1.5 the
//! tangent is K·F^(1/3) and the secant is (2/3)·K·F^(1/3). This module keeps both.

use crate::units::{LBF, LB_PER_IN};

/// The dimensionless constant of Eq 2 (steel on steel, Poisson's ratio 0.3).
pub const EQ2_CONSTANT: f64 = 0.775;

/// Eq 2: approach δ (m) of two bodies of radii `r1_m`, `r2_m` (m) and moduli
/// `e1_pa`, `e2_pa` (Pa) under load `p_n` (N). Eq 2 is dimensionally consistent, so
/// the constant 0.775 holds in SI as in the report's in-lb units.
pub fn deflection(p_n: f64, r1_m: f64, r2_m: f64, e1_pa: f64, e2_pa: f64) -> f64 {
    let geo = (1.0 / r1_m + 1.0 / r2_m) * (1.0 / e1_pa + 1.0 / e2_pa).powi(2);
    EQ2_CONSTANT * (p_n * p_n * geo).cbrt()
}

/// Eqs 2-4: the coefficient C1 (N^(2/3)/m) of the *secant* stiffness K = C1·P^(1/3)
/// implied by Eq 2 for the given radii (m) and moduli (Pa).
pub fn c1_secant(r1_m: f64, r2_m: f64, e1_pa: f64, e2_pa: f64) -> f64 {
    let geo = (1.0 / r1_m + 1.0 / r2_m) * (1.0 / e1_pa + 1.0 / e2_pa).powi(2);
    1.0 / (EQ2_CONSTANT * geo.cbrt())
}

/// Eq 4 with the tangent reading: C1 (N^(2/3)/m) of dP/dδ = C1·P^(1/3); 1.5 times the
/// secant coefficient. This is also the Hertz constant K_H of Table 4-1 row 7.
pub fn c1_tangent(r1_m: f64, r2_m: f64, e1_pa: f64, e2_pa: f64) -> f64 {
    1.5 * c1_secant(r1_m, r2_m, e1_pa, e2_pa)
}

/// Eq 4: stiffness (N/m) C1·P^(1/3) at load `p_n` (N) for a coefficient `c1` (N^(2/3)/m).
pub fn stiffness(c1: f64, p_n: f64) -> f64 {
    c1 * p_n.max(0.0).cbrt()
}

/// Table 4-1 row 10: static approach ΔZ_H = 1.5·F^(2/3)/K_H (m) for load `f_n` (N) and
/// Hertz constant `k_h` (N^(2/3)/m).
pub fn static_approach(f_n: f64, k_h: f64) -> f64 {
    1.5 * f_n.max(0.0).powf(2.0 / 3.0) / k_h
}

/// Table 4-1 row 7 (spring part): contact force (N) at approach `dz_m` (m),
/// F = (2 K_H δ / 3)^1.5, zero when the wheel is off the rail (δ ≤ 0).
#[inline]
pub fn force(k_h: f64, dz_m: f64) -> f64 {
    if dz_m <= 0.0 {
        0.0
    } else {
        let u = 2.0 * k_h * dz_m / 3.0;
        u * u.sqrt()
    }
}

/// Potential energy of the contact spring of [`force`] (Table 4-1 row 7) at approach
/// `dz_m` (m), J: ∫₀^δ F dδ = (2K_H/3)^1.5 δ^2.5 / 2.5 = 0.4·F(δ)·δ (no power function:
/// the energy account is evaluated after every step of a sweep's early stop).
#[inline]
pub fn energy(k_h: f64, dz_m: f64) -> f64 {
    0.4 * force(k_h, dz_m) * dz_m.max(0.0)
}

/// Converts a Hertz coefficient from the report's units (lb/in per lb^(1/3)) to SI.
pub fn c1_from_us(c1_lb_in: f64) -> f64 {
    c1_lb_in * LB_PER_IN / LBF.cbrt()
}

/// Converts a Hertz coefficient from SI to the report's units (lb/in per lb^(1/3)).
pub fn c1_to_us(c1_si: f64) -> f64 {
    c1_si * LBF.cbrt() / LB_PER_IN
}

/// Converts a track-stiffness coefficient C2 of Eq 6 (lb/in per lb^(1/2)) to SI.
pub fn c2_from_us(c2_lb_in: f64) -> f64 {
    c2_lb_in * LB_PER_IN / LBF.sqrt()
}

/// Converts a track-stiffness coefficient C2 of Eq 6 from SI to lb/in per lb^(1/2).
pub fn c2_to_us(c2_si: f64) -> f64 {
    c2_si * LBF.sqrt() / LB_PER_IN
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangent_is_derivative_of_force() {
        let k_h = c1_from_us(3.022e5);
        let f0 = 25_800.0 * LBF;
        let d0 = static_approach(f0, k_h);
        assert!((force(k_h, d0) / f0 - 1.0).abs() < 1e-12);
        let h = d0 * 1e-6;
        let tangent = (force(k_h, d0 + h) - force(k_h, d0 - h)) / (2.0 * h);
        assert!((tangent / stiffness(k_h, f0) - 1.0).abs() < 1e-8);
        // secant P/δ is two thirds of the tangent
        assert!(((f0 / d0) / stiffness(k_h, f0) - 2.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn eq2_gives_report_order_c1() {
        // 36 in wheel on a 10 in crown, steel: C1 of the order of the report's 3e5
        let e = 30e6 * crate::units::PSI;
        let c = c1_to_us(c1_tangent(18.0 * 0.0254, 10.0 * 0.0254, e, e));
        assert!((1.5e5..4e5).contains(&c), "{c}");
    }
}
