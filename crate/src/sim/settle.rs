//! The early stop of a sweep cell: once the excitation is over the model is autonomous
//! and dissipative, so its excess energy over the static state can only fall; when that
//! energy can no longer lift the wheel/rail or the rail/tie force back to 98 % of the
//! peaks' rise over the static force, nor unload the wheel (if it has not lost contact
//! yet), the rest of the post-window cannot change a grid cell (peak forces and the
//! zero-load flag) and the run stops. Used by `sweep::flat_grid` only; every single run integrates to its end.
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

use super::{run_with, RunSettings, Summary};
use crate::error::Result;
use crate::model::excitation::Excitation;
use crate::model::settle::Settle;

/// Share of the peak's rise over the static force that the bounds must stay below: a
/// margin for the solver's error against the exact energy decay (the cells are compared
/// with full runs by `bench`). Of the rise, not of the peak: a bound of 98 % of the peak
/// lies below the static force when an impact adds less than 2 % to it (a short flat at
/// low speed), and such a cell could never stop (15 % of a flat sweep's cells ran their
/// whole post-window).
const MARGIN: f64 = 0.98;

/// The force a bound must stay below for a peak `peak` over the static force `stat`, N.
fn limit(peak: f64, stat: f64) -> f64 {
    if peak > stat {
        stat + MARGIN * (peak - stat)
    } else {
        MARGIN * peak
    }
}
/// One run of a flat sweep cell that may stop once settled: `t_quiet_s` is when the
/// excitation ends (s; nothing excites the model after it). The peak forces and the
/// zero-load flag are those of the full run; the end time, energy account and statistics
/// are those of the shortened run. `progress` as in [`super::run`].
pub(crate) fn run_until_settled<const N: usize, S: Settle<N>>(
    sys: &S,
    exc: &Excitation,
    t_end_s: f64,
    t_quiet_s: f64,
    rs: &RunSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Summary> {
    let e_static = sys.energy(0.0, &[0.0; N]);
    let at_rest = sys.sample(0.0, &[0.0; N]);
    let check = |pk: &super::recorder::Peaks,
                 c: &super::recorder::ContactLog,
                 s: &crate::solver::dopri5::Step<N>| {
        if s.t0 < t_quiet_s {
            return false;
        }
        let lost = !c.zero_load.is_empty() || c.airborne_since.is_some();
        sys.settled(
            s.t1,
            &s.y1,
            e_static,
            limit(pk.wheel_rail.best, at_rest.wheel_rail_n),
            limit(pk.rail_tie.best, at_rest.rail_tie_n),
            !lost,
        )
    };
    run_with(sys, exc, t_end_s, None, rs, progress, Some(&check)).map(|r| r.0)
}
