//! The energy bounds behind a sweep cell's early stop (the runner's `settle`): once
//! the excitation is over the model is autonomous and dissipative, so its excess energy
//! over the static state can only fall, and from it each model bounds its later forces.
//!
//! The bound: every element of the 4-DOF model (Table 4-1) is a convex potential (linear
//! springs, the Hertz spring F ∝ δ^1.5, the rail/tie spring F ∝ δ², gravity) plus a
//! dissipative damper (snubbing, contact, pad and ballast damping: Section 5.1's energy
//! account, each rate ≥ 0). With y = 0 the static equilibrium, the excess energy
//! E − E_static is the sum of each element's Bregman divergence D(δ) = U(δ) − U(δ*) −
//! F*(δ − δ*) ≥ 0 and of the kinetic energy, so each is at most the excess energy now,
//! at all later times. The kinetic energy of the relative motion of the two bodies an
//! element joins is at least ½μḋ² (μ their reduced mass), and the element's divergence
//! and that kinetic energy share the excess energy: D(δ) + ½μḋ² ≤ E_excess bounds the
//! spring and damper force together (`spring_damper_bounded`; each at the whole excess
//! energy at once, as before, is a bound too, but up to 8 % of a 4-DOF cell's steps
//! later).

use crate::model::system::ImpactSystem;
use crate::model::{four_dof, seven_dof};

/// Factor on the excess energy: a margin for the solver's error against the exact
/// energy decay (the cells are compared with full runs by `bench`).
const ENERGY_MARGIN: f64 = 1.05;

/// A model whose later forces can be bounded from its excess energy once the
/// excitation is over: it names its contact and pad ([`LumpedBounds`]).
pub(crate) trait Settle<const N: usize>: ImpactSystem<N> {
    /// The model's two bounded elements.
    fn bounds(&self) -> LumpedBounds;

    /// Whether, from (t, y) on with no excitation, the wheel/rail force stays below
    /// `fwz_lim` (N), the rail/tie force below `ftr_lim` (N) and, when `keep_contact`,
    /// the wheel/rail force stays positive. `e_static` is the static state's energy, J.
    fn settled(
        &self,
        t: f64,
        y: &[f64; N],
        e_static: f64,
        fwz_lim: f64,
        ftr_lim: f64,
        keep_contact: bool,
    ) -> bool {
        let excess = self.energy(t, y) - e_static;
        self.bounds()
            .bounded(excess, fwz_lim, ftr_lim, keep_contact)
    }
}

/// A stiffening spring of the bounds, carrying f ≥ 0 (N) at the deflection d(f) =
/// d_st·(f/f_st)^p: the Hertz contact (p = 2/3, Table 4-1 row 7, U = F δ / 2.5) and the
/// rail/tie pad in compression (p = 1/2, rows 11-14 with K_J = K_r, U = F δ / 3); the
/// static force `fst` N at the deflection `dst` m.
#[derive(Debug, Clone, Copy)]
struct Spring {
    fst: f64,
    dst: f64,
    law: Law,
}

#[derive(Debug, Clone, Copy)]
enum Law {
    Hertz,
    Pad,
}

impl Spring {
    fn exponent(&self) -> f64 {
        match self.law {
            Law::Hertz => 2.0 / 3.0,
            Law::Pad => 0.5,
        }
    }

    /// d(f), m.
    fn deflection(&self, f: f64) -> f64 {
        let x = f.max(0.0) / self.fst;
        self.dst
            * match self.law {
                Law::Hertz => x.cbrt() * x.cbrt(),
                Law::Pad => x.sqrt(),
            }
    }

    /// The Bregman divergence of its potential U = p/(1+p)·f·d at the deflection where it
    /// carries f, D(f) = U(f) − U(f_st) − f_st·(d − d_st) ≥ 0 (J), and its first two
    /// derivatives in f: p·d·(1 − f_st/f) and p·d/f·(p(1 − f_st/f) + f_st/f), convex in f.
    fn divergence(&self, f: f64) -> (f64, f64, f64) {
        let p = self.exponent();
        let d = self.deflection(f);
        let value = p / (1.0 + p) * (f * d - self.fst * self.dst) - self.fst * (d - self.dst);
        if f <= 0.0 {
            return (value, f64::NEG_INFINITY, f64::INFINITY);
        }
        let r = self.fst / f;
        (value, p * d * (1.0 - r), p * d / f * (p * (1.0 - r) + r))
    }
}

/// Whether the spring `s` with a damper of at most `c` N·s/m beside it keeps its force
/// f + c·ḋ below `lim` (N) and, when `low`, above zero, while the excess energy `e` (J)
/// bounds the sum of the spring's divergence and the kinetic energy of the relative
/// motion: D(f) + ½μḋ² ≤ e (μ the reduced mass of the two bodies it joins, 1/μ =
/// `inv_mu` 1/kg; Cauchy-Schwarz). The energy is shared: with κ = μ/(2c²), f + c·ḋ < lim
/// for every such state iff g(f) = D(f) + κ(lim − f)² > e on [f_st, lim], and f − c|ḋ| >
/// 0 iff D(f) + κf² > e on [0, f_st], both convex ([`convex_min_above`]). Where the
/// speed's bound alone suffices (the whole energy as kinetic energy and as divergence at
/// once, the earlier test) the answer is taken from it.
fn spring_damper_bounded(s: &Spring, c: f64, inv_mu: f64, e: f64, lim: f64, low: bool) -> bool {
    if !(lim > s.fst && s.divergence(lim).0 > e) {
        return false; // the spring alone could reach lim
    }
    let v = (2.0 * e * inv_mu).sqrt();
    // κ = μ/(2c²); none without a damper (or without relative motion), where the
    // speed's bound is exact
    let kappa = (c * c * inv_mu > 0.0).then(|| 0.5 / (c * c * inv_mu));
    let upper = {
        let f = lim - c * v;
        (f > s.fst && s.divergence(f).0 > e)
            || kappa.is_some_and(|k| {
                convex_min_above(
                    |f| {
                        let (g, g1, g2) = s.divergence(f);
                        let r = lim - f;
                        (g + k * r * r, g1 - 2.0 * k * r, g2 + 2.0 * k)
                    },
                    s.fst,
                    lim,
                    e,
                )
            })
    };
    if !upper || !low {
        return upper;
    }
    let f = c * v;
    (f < s.fst && s.divergence(f).0 > e)
        || kappa.is_some_and(|k| {
            convex_min_above(
                |f| {
                    let (g, g1, g2) = s.divergence(f);
                    (g + k * f * f, g1 + 2.0 * k * f, g2 + 2.0 * k)
                },
                0.0,
                s.fst,
                e,
            )
        })
}

/// The two bounds of a lumped model: its Hertz contact (static approach `dzh` m under
/// `fst` N, damping `ch` N·s/m, 1/μ of wheelset and rail `inv_mu_contact` 1/kg) and its
/// rail/tie pad (static deflection `dzr` m, damping at most `c_pad`, 1/μ of the rail and
/// what the pad's other side moves with `inv_mu_pad`).
pub(crate) struct LumpedBounds {
    fst: f64,
    dzh: f64,
    ch: f64,
    inv_mu_contact: f64,
    dzr: f64,
    c_pad: f64,
    inv_mu_pad: f64,
}

impl LumpedBounds {
    /// Whether with the excess energy `excess` (J, taken with [`ENERGY_MARGIN`]) the
    /// wheel/rail force stays below `fwz_lim`, the rail/tie force below `ftr_lim` (N)
    /// and, when `keep_contact`, the contact closed.
    fn bounded(&self, excess: f64, fwz_lim: f64, ftr_lim: f64, keep_contact: bool) -> bool {
        let e = (excess * ENERGY_MARGIN).max(0.0);
        if !e.is_finite() {
            return false;
        }
        let contact = Spring {
            fst: self.fst,
            dst: self.dzh,
            law: Law::Hertz,
        };
        let pad = Spring {
            fst: self.fst,
            dst: self.dzr,
            law: Law::Pad,
        };
        spring_damper_bounded(
            &contact,
            self.ch,
            self.inv_mu_contact,
            e,
            fwz_lim,
            keep_contact,
        ) && spring_damper_bounded(&pad, self.c_pad, self.inv_mu_pad, e, ftr_lim, false)
    }
}

/// Whether the convex g (its value, slope and curvature at a point) stays above `e` on
/// [lo, hi]: the minimum is bracketed by the slope's sign, approached by Newton steps
/// inside the bracket (a bisection where one leaves it), and bounded below by a point's
/// tangent over the bracket [a, b] that holds it, g ≥ g(x) − |g'(x)|·(b − a). `false` as
/// soon as a point is at or below `e`, and when 40 evaluations leave it undecided.
fn convex_min_above(g: impl Fn(f64) -> (f64, f64, f64), lo: f64, hi: f64, e: f64) -> bool {
    let (mut a, mut b) = (lo, hi);
    let mut x = 0.5 * (lo + hi);
    for _ in 0..40 {
        let (v, slope, curv) = g(x);
        if v.is_nan() || v <= e {
            return false;
        }
        if v - slope.abs() * (b - a) > e {
            return true;
        }
        if slope > 0.0 {
            b = x;
        } else {
            a = x;
        }
        let n = x - slope / curv;
        x = if n > a && n < b { n } else { 0.5 * (a + b) };
    }
    false
}

impl<const K: usize> Settle<K> for four_dof::Impact<'_, K> {
    fn bounds(&self) -> LumpedBounds {
        let m = self.model;
        LumpedBounds {
            fst: m.fst,
            dzh: m.dzh,
            ch: m.ch,
            inv_mu_contact: 1.0 / m.ma + 1.0 / m.mr,
            dzr: m.dzr,
            c_pad: m.cr * m.cr_ext.max(1.0),
            inv_mu_pad: 1.0 / m.mr + 1.0 / m.mt,
        }
    }
}

/// The 7-DOF model: the same two bounds, with the rail seat's rate w' = z_t' + Σ φ_n q_n'
/// (the tie modes' masses M_t in the kinetic energy). Its clip, which holds the pad's
/// total force at ≥ −FTRUP, dissipates too: the pad's spring force is never below
/// −FTRUP, so the clip can act only while the pad extends (its damper pulling), and then
/// the element's dissipation (F_tr − F_r)·ḋ = (−FTRUP − F_r)·ḋ is a product of two
/// non-positive factors (tested in `seven_dof`); the energy can only fall, the pad in
/// compression or not. (The bound asked before that the pad stay in compression with
/// its damper's pull below FTRUP, which held a cell in its post-window 5 % longer.)
impl<const K: usize> Settle<K> for seven_dof::Impact7<'_, K> {
    fn bounds(&self) -> LumpedBounds {
        let m = self.model;
        let phi2: f64 = m.phi.iter().map(|p| p * p).sum();
        LumpedBounds {
            fst: m.fst,
            dzh: m.dzh,
            ch: m.ch,
            inv_mu_contact: 1.0 / m.ma + 1.0 / m.mr,
            dzr: m.dzr,
            c_pad: m.cr * m.cr_ext.max(1.0),
            inv_mu_pad: 1.0 / m.mr + (1.0 + phi2) / m.mt,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_minimum_of_a_convex_function_is_decided_on_either_side() {
        let g = |x: f64| ((x - 2.0) * (x - 2.0) + 1.0, 2.0 * (x - 2.0), 2.0);
        assert!(convex_min_above(g, 0.0, 5.0, 0.999_999));
        assert!(!convex_min_above(g, 0.0, 5.0, 1.000_001));
        // the minimum at an end of the interval
        assert!(convex_min_above(g, 3.0, 5.0, 1.999_999));
        assert!(!convex_min_above(g, 3.0, 5.0, 2.000_001));
    }

    /// The shared-energy test against brute force: the largest force f + c·ḋ over the
    /// states D(f) + ½μḋ² ≤ e, sampled finely along the boundary of that region.
    #[test]
    fn the_spring_and_damper_bound_matches_a_search_over_the_states() {
        let (fst, inv_mu) = (146_800.0, 1.0 / 1050.0 + 1.0 / 250.0);
        let mut seen = [0usize; 2];
        for (law, dst, c) in [
            (Law::Hertz, 1.1e-4, 61_600.0),
            (Law::Pad, 4.2e-4, 159_500.0),
            (Law::Hertz, 1.1e-4, 0.0),
        ] {
            let s = Spring { fst, dst, law };
            for k in 0..60 {
                let e = 0.02 * 1.18f64.powi(k); // 0.02 J to 380 J
                let (mut hi, mut lo) = (f64::NEG_INFINITY, f64::INFINITY);
                let n = 20_000;
                for i in 0..=n {
                    let f = 3.0 * fst * i as f64 / n as f64;
                    let room = e - s.divergence(f).0;
                    if room < 0.0 {
                        continue;
                    }
                    let v = (2.0 * room * inv_mu).sqrt();
                    hi = hi.max(f + c * v);
                    lo = lo.min(f - c * v);
                }
                for lim in [1.05, 1.3, 1.8, 2.5].map(|x| x * fst) {
                    for low in [false, true] {
                        let got = spring_damper_bounded(&s, c, inv_mu, e, lim, low);
                        let holds = hi < lim && (!low || lo > 0.0);
                        let margin =
                            (lim - hi)
                                .abs()
                                .min(if low { lo.abs() } else { f64::INFINITY });
                        if margin > 1e-3 * fst {
                            assert_eq!(
                                got, holds,
                                "{law:?} c {c} e {e} J lim {lim} low {low}: max {hi}, min {lo}"
                            );
                            seen[holds as usize] += 1;
                        }
                    }
                }
            }
        }
        assert!(
            seen[0] > 50 && seen[1] > 50,
            "cases decided either way: {seen:?}"
        );
    }

    #[test]
    fn sharing_the_energy_stops_where_the_whole_energy_in_both_did_not() {
        // the earlier test: D(lim − c·v_max) > e with v_max from the whole energy
        let (fst, inv_mu, c) = (146_800.0, 1.0 / 1050.0 + 1.0 / 250.0, 61_600.0);
        let s = Spring {
            fst,
            dst: 1.1e-4,
            law: Law::Hertz,
        };
        let lim = 1.6 * fst;
        let box_test = |e: f64| {
            let f = lim - c * (2.0 * e * inv_mu).sqrt();
            f > fst && s.divergence(f).0 > e
        };
        let (mut only_shared, mut both) = (0, 0);
        for k in 0..200 {
            let e = 0.05 * 1.03f64.powi(k);
            let shared = spring_damper_bounded(&s, c, inv_mu, e, lim, false);
            assert!(
                shared || !box_test(e),
                "e {e}: the box held, the shared test did not"
            );
            if box_test(e) {
                both += 1;
            } else if shared {
                only_shared += 1;
            }
        }
        assert!(
            both > 0 && only_shared > 0,
            "box and shared {both}, shared only {only_shared}"
        );
    }
}
