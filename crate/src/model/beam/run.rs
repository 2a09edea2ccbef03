//! One time-domain run of the beam model: start from the static state under the wheel
//! at its start point, step with a fixed-step explicit velocity-Verlet scheme (argued
//! in docs/MODEL.md), and read off the contact force peak and its position along the
//! rail, the rail-seat load of each support near the wheel's path, P1/P2 at a joint,
//! contact-loss intervals and the energy balance.

use crate::error::{Error, Result};
use crate::model::beam::joint_bar::{stiffness_change, JointBar};
pub use crate::model::beam::outputs::{
    refined_max, second_peak, BeamEnergy, BeamHistory, BeamJoint, BeamRun, RailSeat,
};
use crate::model::beam::outputs::{Recorder, P1_WINDOW_S};
use crate::model::beam::step::{Instant, Moving, Scratch};
use crate::model::beam::supports::BeamTrack;
use crate::model::beam::system::{static_approach, Assembled, Vehicle};
use crate::model::excitation::{Excitation, Source};
use crate::model::four_dof::Table42;

/// How to run the beam model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamSettings {
    /// Time step, s (capped at 1.5/ω_max of the assembled model for stability).
    pub dt_s: f64,
    /// Highest rail-mode frequency kept, Hz.
    pub mode_cutoff_hz: f64,
    /// Rail modal damping ratio ζ (steel and fastening hysteresis; also damps the
    /// waves reflected at the far pinned ends).
    pub rail_damping_ratio: f64,
    /// Wheel position along the rail at t = 0, m; `None`: the wheel's path is centred on
    /// the rail, and a joint's gap is moved to the nearest mid-bay (a suspended joint).
    pub start_m: Option<f64>,
    /// Low-pass cut-off for P2 (zero-phase), Hz; `None` for the raw force.
    pub p2_lowpass_hz: Option<f64>,
    /// Supports on either side of the wheel's path whose rail-seat loads are reported.
    pub rail_seat_margin_bays: usize,
    /// Keep the force histories.
    pub keep_history: bool,
    /// A joint's bars of reduced bending stiffness, centred on the excitation's joint
    /// gap (`None`: the rail is continuous at the joint).
    pub joint_bar: Option<JointBar>,
    /// Step budget.
    pub max_steps: usize,
}

impl Default for BeamSettings {
    fn default() -> Self {
        BeamSettings {
            dt_s: 1.0e-5,
            mode_cutoff_hz: 6000.0,
            rail_damping_ratio: 0.01,
            start_m: None,
            p2_lowpass_hz: Some(200.0),
            rail_seat_margin_bays: 3,
            keep_history: false,
            joint_bar: None,
            max_steps: 5_000_000,
        }
    }
}

/// Runs the beam model: the track `track`, the vehicle of Table 4-2 column `table`, the
/// excitation `exc` (its speed is the wheel's, m/s) for `t_end_s` (s).
pub fn run(
    track: &BeamTrack,
    table: &Table42,
    exc: &Excitation,
    t_end_s: f64,
    set: &BeamSettings,
) -> Result<BeamRun> {
    run_with_progress(track, table, exc, t_end_s, set, &mut |_| true)
}

/// As [`run`], reporting the fraction of simulated time; `false` cancels.
pub fn run_with_progress(
    track: &BeamTrack,
    table: &Table42,
    exc: &Excitation,
    t_end_s: f64,
    set: &BeamSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<BeamRun> {
    let vehicle = Vehicle::from_table42(table, exc.has_joint());
    let m = Assembled::new(track, &vehicle, set.mode_cutoff_hz, set.rail_damping_ratio)?;
    run_assembled(&m, exc, t_end_s, set, progress)
}

/// Time of the first joint gap of `exc`, s.
pub fn joint_gap_s(exc: &Excitation) -> Option<f64> {
    exc.sources().iter().find_map(|s| match s {
        Source::Joint { geom, start_m } => Some((start_m + geom.gap_m()) / exc.speed_m_s()),
        _ => None,
    })
}

/// Runs an assembled model (reuse it across runs of the same track and vehicle: its
/// modes, support tables and static stiffness factor are built once).
pub fn run_assembled(
    m: &Assembled,
    exc: &Excitation,
    t_end_s: f64,
    set: &BeamSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<BeamRun> {
    let v = exc.speed_m_s();
    check_run(v, t_end_s, set)?;
    let gap_s = joint_gap_s(exc);
    let x0 = placement(m, exc, t_end_s, set, gap_s)?;
    let h = set.dt_s.min(1.5 / m.omega_max());
    let grid = step_grid(
        t_end_s,
        h,
        &exc.breakpoints(t_end_s, 100_000),
        set.max_steps,
    )?;
    let dk = match (set.joint_bar, gap_s) {
        (Some(bar), Some(g)) => Some(stiffness_change(m, &bar, x0 + v * g)?),
        _ => None,
    };
    // bars of the rail's own stiffness (R_b = 1) change nothing: the continuous rail's run
    let dk = dk.filter(|d| d.iter().any(|x| *x != 0.0));
    let (eta0, _) = m.static_state_with(x0, dk.as_deref())?;
    let sys = Moving {
        m,
        exc,
        x0,
        za0: m.w_at(x0, &eta0) - static_approach(&m.vehicle),
        dk: dk.as_deref(),
    };
    let seats = reported_seats(m, x0, x0 + v * t_end_s, set.rail_seat_margin_bays);
    // every support's load is read only in a joint's P1 window (and the samples beside it)
    let window = gap_s.map(|g| (g - 2.0 * h, g + P1_WINDOW_S + 2.0 * h));
    let mut rec = Recorder::new(grid.len() + 1, &seats, set.keep_history, window);
    let energy =
        Verlet::at_rest(&sys, &eta0).integrate(&sys, &grid, t_end_s, h, &mut rec, progress)?;
    Ok(rec.finish(m, &sys, gap_s, set, energy, x0, grid.len(), h))
}

/// The supports within `margin_bays` bays of the wheel's path from `x0` to `x_end` (m),
/// whose rail-seat loads a run reports.
fn reported_seats(m: &Assembled, x0: f64, x_end: f64, margin_bays: usize) -> Vec<usize> {
    let margin = margin_bays as f64 * m.track.spacing_m;
    (0..m.n_supports())
        .filter(|&j| m.xs[j] >= x0 - margin && m.xs[j] <= x_end + margin)
        .collect()
}

/// The fixed-step velocity-Verlet scheme's state: positions, velocities, accelerations
/// (layout of `step.rs`) and the work buffers of an evaluation.
struct Verlet {
    x: Vec<f64>,
    vel: Vec<f64>,
    acc: Vec<f64>,
    vhalf: Vec<f64>,
    sc: Scratch,
}

impl Verlet {
    /// At rest in the static state with rail modes `eta0`.
    fn at_rest(sys: &Moving<'_>, eta0: &[f64]) -> Verlet {
        let n = sys.state_len();
        Verlet {
            x: sys.static_positions(eta0),
            vel: vec![0.0; n],
            acc: vec![0.0; n],
            vhalf: vec![0.0; n],
            sc: Scratch::new(sys.m),
        }
    }

    /// Steps over `grid` (step end times and kink flags, steps of at most `h` s) to
    /// `t_end_s` (s), recording every step into `rec`; the energy account.
    fn integrate(
        mut self,
        sys: &Moving<'_>,
        grid: &[(f64, bool)],
        t_end_s: f64,
        h: f64,
        rec: &mut Recorder,
        progress: &mut dyn FnMut(f64) -> bool,
    ) -> Result<BeamEnergy> {
        let nz = sys.m.n_modes() + sys.m.n_supports();
        let e0 = sys.energy(0.0, &self.x, &self.vel, &mut self.sc);
        let mut inst = sys.eval(0.0, &self.x, &self.vel, &mut self.acc, &mut self.sc);
        rec.push(0.0, sys, &inst, &self.sc);
        let mut en = Quadrature::default();
        let mut t_prev = 0.0;
        // at a kink of the excitation (joint gap, flat edge) the step ends on the left
        // limit and the next one starts from the right limit: a jump of ė_z (and of the
        // contact damping force) falls between steps, never inside one
        let eps = 1e-6 * h;
        for (i, &(t, kink)) in grid.iter().enumerate() {
            let hs = t - t_prev;
            t_prev = t;
            let next = self.step(sys, hs, if kink { t - eps } else { t });
            en.add(&inst, &next, hs);
            inst = next;
            if !inst.fwz.is_finite() || !self.x[nz].is_finite() {
                return Err(Error::Diverged {
                    field: crate::error::SOLVER_FIELD.into(),
                    t_s: t,
                });
            }
            rec.push(t, sys, &inst, &self.sc);
            if kink {
                inst = sys.eval(t + eps, &self.x, &self.vel, &mut self.acc, &mut self.sc);
            }
            if (i + 1) % 2000 == 0 && !progress(t / t_end_s) {
                return Err(Error::Cancelled);
            }
        }
        let e1 = sys.energy(t_end_s, &self.x, &self.vel, &mut self.sc);
        Ok(BeamEnergy {
            stored_change_j: e1 - e0,
            ..en.total
        })
    }

    /// One step of `hs` (s), the new acceleration evaluated at `t_eval` (s).
    #[inline]
    fn step(&mut self, sys: &Moving<'_>, hs: f64, t_eval: f64) -> Instant {
        for k in 0..self.x.len() {
            self.vhalf[k] = self.vel[k] + 0.5 * hs * self.acc[k];
            self.x[k] += hs * self.vhalf[k];
            // velocity predictor for the damping forces of the new acceleration
            self.vel[k] = self.vhalf[k] + 0.5 * hs * self.acc[k];
        }
        let next = sys.eval(t_eval, &self.x, &self.vel, &mut self.acc, &mut self.sc);
        for k in 0..self.x.len() {
            self.vel[k] = self.vhalf[k] + 0.5 * hs * self.acc[k];
        }
        next
    }
}

/// Step end times up to `t_end` (s) no longer than `h` (s), landing on every breakpoint
/// (flagged `true`); each segment between breakpoints in equal steps.
fn step_grid(t_end: f64, h: f64, bps: &[f64], max_steps: usize) -> Result<Vec<(f64, bool)>> {
    let mut ends: Vec<(f64, bool)> = bps
        .iter()
        .filter(|b| **b > 0.0 && **b < t_end)
        .map(|b| (*b, true))
        .collect();
    ends.push((t_end, false));
    let total: f64 = (t_end / h).ceil() + ends.len() as f64;
    if total > max_steps as f64 {
        return Err(Error::StepBudget {
            field: crate::error::SOLVER_BUDGET_FIELD.into(),
            steps: max_steps,
            t_s: 0.0,
            end_s: t_end,
        });
    }
    let mut grid = Vec::with_capacity(total as usize);
    let mut t0 = 0.0;
    for (te, kink) in ends {
        if te <= t0 {
            continue;
        }
        let n = ((te - t0) / h).ceil().max(1.0) as usize;
        let hs = (te - t0) / n as f64;
        for i in 1..n {
            grid.push((t0 + i as f64 * hs, false));
        }
        grid.push((te, kink));
        t0 = te;
    }
    Ok(grid)
}

/// Speed (m/s), duration (s) and step must be positive and finite.
fn check_run(v: f64, t_end_s: f64, set: &BeamSettings) -> Result<()> {
    if !(v.is_finite() && v > 0.0) {
        return Err(Error::invalid("speed", "must be positive and finite"));
    }
    if !(t_end_s.is_finite() && t_end_s > 0.0) {
        return Err(Error::invalid("duration", "must be positive and finite"));
    }
    if !(set.dt_s.is_finite() && set.dt_s > 0.0) {
        return Err(Error::invalid("beam.dt_s", "must be positive and finite"));
    }
    Ok(())
}

/// The wheel's start position (m), checked to keep its path inside the rail.
fn placement(
    m: &Assembled,
    exc: &Excitation,
    t_end_s: f64,
    set: &BeamSettings,
    gap_s: Option<f64>,
) -> Result<f64> {
    let travel = exc.speed_m_s() * t_end_s;
    let s = m.track.spacing_m;
    let x0 = match set.start_m {
        Some(x) => x,
        None => {
            let mut x0 = 0.5 * (m.l - travel);
            if let Some(g) = gap_s {
                let x_gap = x0 + exc.speed_m_s() * g;
                let mid = ((x_gap / s - 0.5).round() + 0.5) * s;
                x0 += mid - x_gap;
            }
            x0
        }
    };
    if !(x0.is_finite() && x0 >= s && x0 + travel <= m.l - s) {
        return Err(Error::invalid(
            "beam.n_bays",
            format!(
                "the wheel's path ({:.2} m from {:.2} m) must stay a bay inside the {:.2} m rail: add bays",
                travel, x0, m.l
            ),
        ));
    }
    Ok(x0)
}

/// Trapezoidal quadrature of the powers.
#[derive(Default)]
struct Quadrature {
    total: BeamEnergy,
}

impl Quadrature {
    fn add(&mut self, a: &Instant, b: &Instant, h: f64) {
        let q = |x: f64, y: f64| 0.5 * h * (x + y);
        let e = &mut self.total;
        e.vehicle_j += q(a.p_vehicle, b.p_vehicle);
        e.contact_j += q(a.p_contact, b.p_contact);
        e.pad_j += q(a.p_pad, b.p_pad);
        e.ballast_j += q(a.p_ballast, b.p_ballast);
        e.rail_j += q(a.p_rail, b.p_rail);
        e.work_j += q(a.p_move, b.p_move) + 0.5 * (a.fwz + b.fwz) * (b.ez - a.ez);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formulas::flat::{self, FlatShape};
    use crate::model::beam::supports::TIE_SPACING_DEFAULT;
    use crate::presets;
    use crate::units::{INCH, MPH};

    fn flat_exc(v: f64) -> Excitation {
        let r = presets::table4_2_flat().rwhl;
        let l = 2.0 * INCH;
        Excitation::new(
            v,
            vec![Source::Flat {
                shape: FlatShape::Rounded,
                length_m: l,
                depth_m: flat::depth(FlatShape::Rounded, l, r),
                radius_m: r,
                start_m: v * 1e-3,
                period_m: None,
            }],
        )
    }

    fn flat_run(n_bays: usize, set: &BeamSettings) -> BeamRun {
        let t = presets::table4_2_flat();
        let tr = BeamTrack::from_table42(&t, TIE_SPACING_DEFAULT, n_bays).unwrap();
        let v = 30.0 * MPH;
        run(&tr, &t, &flat_exc(v), 1e-3 + 2.0 * INCH / v + 15e-3, set).unwrap()
    }

    #[test]
    fn the_run_starts_in_static_equilibrium() {
        let t = presets::table4_2_flat();
        let tr = BeamTrack::from_table42(&t, TIE_SPACING_DEFAULT, 40).unwrap();
        let veh = Vehicle::from_table42(&t, false);
        let m = Assembled::new(&tr, &veh, 4000.0, 0.01).unwrap();
        let x0 = 20.3 * TIE_SPACING_DEFAULT;
        let (eta, zt) = m.static_state(x0).unwrap();
        let exc = Excitation::new(1e-9, vec![]);
        let (nm, ns) = (m.n_modes(), m.n_supports());
        let za0 = m.w_at(x0, &eta) - static_approach(&veh);
        let sys = Moving {
            m: &m,
            exc: &exc,
            x0,
            za0,
            dk: None,
        };
        let x = sys.static_positions(&eta);
        // the ties' harmonics hold the support-by-support static state
        let zmax = zt.iter().fold(0.0, |a: f64, z| a.max(z.abs()));
        for (j, z) in zt.iter().enumerate() {
            let zj: f64 = (0..ns).map(|r| m.base[j * ns + r] * x[nm + r]).sum();
            assert!((zj - z).abs() <= 1e-12 * zmax, "tie {j}: {zj} vs {z}");
        }
        let v = vec![0.0; sys.state_len()];
        let mut acc = vec![0.0; sys.state_len()];
        let mut sc = Scratch::new(&m);
        let inst = sys.eval(0.0, &x, &v, &mut acc, &mut sc);
        assert!((inst.fwz / veh.fst - 1.0).abs() < 1e-12);
        // each acceleration against the scale of its largest force term
        for n in 0..nm {
            let scale = m.omega[n] * m.omega[n] * eta[n].abs() + veh.fst * m.inv_sqrt_m[n];
            assert!(
                acc[n].abs() < 1e-9 * scale,
                "mode {n}: {} vs {scale}",
                acc[n]
            );
        }
        for r in 0..ns {
            let scale = tr.support.k_pad * x[nm + r].abs() / tr.support.m_tie + 1e-30;
            assert!(
                acc[nm + r].abs() < 1e-9 * scale.max(1e-12),
                "tie harmonic {r}"
            );
        }
        assert!(acc[nm + ns].abs() < 1e-9 * veh.fst / veh.ma);
        // the rail seats carry the wheel load
        let total: f64 = (0..ns).map(|j| m.seat_force(j, &sc.p)).sum();
        assert!((total / veh.fst - 1.0).abs() < 1e-3);
    }

    #[test]
    fn halving_the_step_doubling_modes_and_bays_changes_peaks_below_one_percent() {
        let base = BeamSettings::default();
        let r0 = flat_run(40, &base);
        let halved = flat_run(
            40,
            &BeamSettings {
                dt_s: 0.5 * base.dt_s,
                ..base
            },
        );
        let modes = flat_run(
            40,
            &BeamSettings {
                mode_cutoff_hz: 2.0 * base.mode_cutoff_hz,
                ..base
            },
        );
        let bays = flat_run(80, &base);
        for (what, r) in [
            ("dt/2", &halved),
            ("2x cut-off", &modes),
            ("2x bays", &bays),
        ] {
            let d = r.peak_fwz_n / r0.peak_fwz_n - 1.0;
            assert!(d.abs() < 0.01, "{what}: peak changes {d:e}");
            let seat = |r: &BeamRun| r.rail_seats.iter().map(|s| s.peak_n).fold(0.0, f64::max);
            let ds = seat(r) / seat(&r0) - 1.0;
            assert!(ds.abs() < 0.01, "{what}: rail seat changes {ds:e}");
        }
        // doubling the cut-off frequency doubles the modes
        assert!(modes.n_modes as f64 > 1.8 * r0.n_modes as f64);
        assert!(r0.energy.balance_error() < 0.01, "{:?}", r0.energy);
    }

    #[test]
    fn bad_inputs_are_typed_errors_and_cancel_stops() {
        let t = presets::table4_2_flat();
        let tr = BeamTrack::from_table42(&t, TIE_SPACING_DEFAULT, 10).unwrap();
        let set = BeamSettings::default();
        // a path longer than the rail
        assert!(run(&tr, &t, &flat_exc(30.0), 1.0, &set).is_err());
        assert!(run(&tr, &t, &flat_exc(f64::NAN), 0.01, &set).is_err());
        assert!(run(&tr, &t, &flat_exc(30.0), -1.0, &set).is_err());
        let bad = BeamSettings { dt_s: 0.0, ..set };
        assert!(run(&tr, &t, &flat_exc(30.0), 0.01, &bad).is_err());
        let small = BeamSettings {
            max_steps: 10,
            ..set
        };
        assert!(matches!(
            run(&tr, &t, &flat_exc(30.0), 0.01, &small),
            Err(Error::StepBudget { .. })
        ));
        let r = run_with_progress(&tr, &t, &flat_exc(30.0), 0.05, &set, &mut |_| false);
        assert!(matches!(r, Err(Error::Cancelled)));
    }

    #[test]
    fn refined_max_finds_a_parabola_vertex() {
        let t: Vec<f64> = (0..11).map(|i| i as f64 * 0.1).collect();
        let f: Vec<f64> = t.iter().map(|x| 2.0 - (x - 0.437).powi(2)).collect();
        let (v, tm) = refined_max(&t, &f, 0.0, 1.0);
        assert!((v - 2.0).abs() < 1e-12 && (tm - 0.437).abs() < 1e-12);
        assert!(refined_max(&t, &f, 5.0, 6.0).0.is_nan());
    }

    #[test]
    fn generated_cases_run_bounded_with_balanced_energy() {
        // a fixed pseudo-random set of flats (fresh and rounded), speeds and loads
        let mut seed: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let set = BeamSettings::default();
        for _ in 0..6 {
            let mut t = presets::table4_2_flat();
            t.fst *= 0.25 + next();
            let tr = BeamTrack::from_table42(&t, TIE_SPACING_DEFAULT, 24).unwrap();
            let v = (5.0 + 115.0 * next()) * MPH;
            let l = (0.5 + 3.5 * next()) * INCH;
            let shape = if next() < 0.5 {
                FlatShape::Fresh
            } else {
                FlatShape::Rounded
            };
            let exc = Excitation::new(
                v,
                vec![Source::Flat {
                    shape,
                    length_m: l,
                    depth_m: flat::depth(shape, l, t.rwhl),
                    radius_m: t.rwhl,
                    start_m: v * 1e-3,
                    period_m: None,
                }],
            );
            let r = run(&tr, &t, &exc, 1e-3 + l / v + 5e-3, &set).unwrap();
            assert!(r.peak_fwz_n.is_finite() && r.peak_fwz_n > 0.0);
            assert!(r.min_fwz_n >= 0.0);
            assert!(r.rail_seats.iter().all(|s| s.peak_n.is_finite()));
            assert!(
                r.energy.balance_error() < 0.01,
                "{v} m/s {l} m: {:?}",
                r.energy
            );
        }
    }

    #[test]
    fn joint_bars_soften_the_joint_and_keep_the_balance() {
        let t = presets::table4_2_joint();
        let tr = BeamTrack::from_table42(&t, TIE_SPACING_DEFAULT, 24).unwrap();
        // a short joint (gap 0.5 m after the dip starts) keeps the debug run quick
        let geom = crate::formulas::joint::JointGeometry {
            beta_t_per_m: 5.0,
            ..presets::joint50()
        };
        let v = 65.0 * MPH;
        let exc = Excitation::new(v, vec![Source::Joint { geom, start_m: 0.0 }]);
        let dur = geom.gap_m() / v + 10e-3;
        let base = BeamSettings::default();
        let with = |ratio: f64| BeamSettings {
            joint_bar: Some(JointBar {
                ei_ratio: ratio,
                length_m: 0.6,
            }),
            ..base
        };
        let r0 = run(&tr, &t, &exc, dur, &base).unwrap();
        let r1 = run(&tr, &t, &exc, dur, &with(1.0)).unwrap();
        let rh = run(&tr, &t, &exc, dur, &with(0.3)).unwrap();
        // R_b = 1 is the continuous rail (ΔK = 0 exactly)
        assert_eq!(r0.peak_fwz_n, r1.peak_fwz_n);
        let (j0, jh) = (r0.joint.unwrap(), rh.joint.unwrap());
        assert!(jh.p1_n != j0.p1_n && jh.p1_n.is_finite());
        assert!(rh.energy.balance_error() < 0.01, "{:?}", rh.energy);
        assert!(run(&tr, &t, &exc, dur, &with(0.0)).is_err());
        assert!(run(&tr, &t, &exc, dur, &with(1.5)).is_err());
    }
}
