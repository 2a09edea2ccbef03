//! Concrete-tie transverse bending modes, Section 4.1, Eqs 22-24 and 27: free-free
//! beam mode shapes φ_n(x) = cosh βx + cos βx − α_n (sinh βx + sin βx) with
//! cosh(β_n L)·cos(β_n L) = 1, normalised so that ∫φ² dx = L (Eq 24a), hence the
//! generalised mass of every mode is the tie mass (Eqs 25, 27).

/// The first `n` roots β_n·L of cosh(x)·cos(x) = 1 (Eq 23), excluding the rigid-body
/// root 0, found by bisection near (n + ½)π.
pub fn beta_l_roots(n: usize) -> Vec<f64> {
    let f = |x: f64| x.cosh() * x.cos() - 1.0;
    (1..=n)
        .map(|k| {
            let c = (k as f64 + 0.5) * std::f64::consts::PI;
            let (mut a, mut b) = (c - 0.5, c + 0.5);
            let fa = f(a);
            for _ in 0..200 {
                let m = 0.5 * (a + b);
                if (f(m) < 0.0) == (fa < 0.0) {
                    a = m;
                } else {
                    b = m;
                }
            }
            0.5 * (a + b)
        })
        .collect()
}

/// α_n of Eq 22 for root β_n·L.
pub fn alpha(beta_l: f64) -> f64 {
    (beta_l.cosh() - beta_l.cos()) / (beta_l.sinh() - beta_l.sin())
}

/// Eq 22: φ_n at the fraction ξ = x/L of the tie length (dimensionless).
pub fn shape(beta_l: f64, xi: f64) -> f64 {
    let x = beta_l * xi;
    let a = alpha(beta_l);
    // the hyperbolic terms cancel to leave O(1) values; evaluate as differences
    let ch_sh = x.cosh() - a * x.sinh();
    ch_sh + x.cos() - a * x.sin()
}

/// The rail-seat position ξ = L_o/L_t (< 0.2242, between the tie end and the first
/// mode's node) at which |φ_1| equals `phi1`: the reading that turns Table 4-3's first
/// influence coefficient into a rail-seat position. Bisection on the monotone branch.
pub fn rail_seat_from_phi1(phi1: f64) -> Option<f64> {
    let b1 = beta_l_roots(1)[0];
    if !(0.0..2.0).contains(&phi1) {
        return None;
    }
    let (mut a, mut b) = (0.0, 0.2242);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if shape(b1, m) > phi1 {
            a = m;
        } else {
            b = m;
        }
    }
    Some(0.5 * (a + b))
}

/// Eq 27 solved for the bending rigidity per unit of the first mode: ω_n²/(β_nL)⁴ is
/// EI_t/(M_t L³); the text computes the 4th mode "based on an average bending rigidity
/// from the first three measured modes". Returns ω_4 (rad/s) from ω_1..ω_3.
pub fn fourth_mode_from_first_three(omega: [f64; 3]) -> f64 {
    let r = beta_l_roots(4);
    let ei: f64 = (0..3)
        .map(|i| omega[i] * omega[i] / r[i].powi(4))
        .sum::<f64>()
        / 3.0;
    (ei * r[3].powi(4)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_and_normalisation() {
        let r = beta_l_roots(4);
        let known = [4.730_040_7, 7.853_204_6, 10.995_607_8, 14.137_165_5];
        for (a, b) in r.iter().zip(known) {
            assert!((a - b).abs() < 1e-6, "{a} {b}");
        }
        for bl in r {
            // Eq 24a: ∫φ² dξ = 1 (midpoint rule)
            let n = 4000;
            let s: f64 = (0..n)
                .map(|i| shape(bl, (i as f64 + 0.5) / n as f64).powi(2))
                .sum::<f64>()
                / n as f64;
            assert!((s - 1.0).abs() < 1e-5, "{s}");
            // Eq 24b: ∫φ dξ = 0
            let m: f64 = (0..n)
                .map(|i| shape(bl, (i as f64 + 0.5) / n as f64))
                .sum::<f64>()
                / n as f64;
            assert!(m.abs() < 1e-5, "{m}");
        }
    }

    #[test]
    fn table4_3_influence_coefficients_agree_on_one_rail_seat() {
        // PHILD1 = 0.147 and PHILD2 = 0.8491 both hold at one rail-seat position
        let xi = rail_seat_from_phi1(0.147).unwrap();
        let r = beta_l_roots(2);
        assert!(
            (shape(r[1], xi).abs() - 0.8491).abs() < 0.01,
            "{}",
            shape(r[1], xi)
        );
        assert!((xi - 0.2058).abs() < 0.001, "{xi}");
    }

    #[test]
    fn fourth_mode_is_the_texts_1033_hz() {
        let w4 = fourth_mode_from_first_three([679.0, 2098.0, 3977.0]);
        assert!(
            (w4 / std::f64::consts::TAU - 1033.0).abs() < 2.0,
            "{}",
            w4 / std::f64::consts::TAU
        );
    }
}
