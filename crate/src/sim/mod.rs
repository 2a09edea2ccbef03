//! The generic runner: one time-domain run of any impact model (anything that
//! implements [`ImpactSystem`]) from static equilibrium — integrate, then extract what
//! an engineer reads off the report's figures: peaks with their times (located on the
//! dense output, so a sharp peak between steps is not missed), P1/P2 at a joint (P2
//! after an optional zero-phase low-pass), zero-load intervals, the impact pulse width
//! and the energy account of Section 5.1. It names no model.
//!
//! `peaks` holds the peak extraction, `recorder` the step observer and the sampled
//! history.

mod peaks;
mod recorder;
mod settle;

pub use peaks::filtfilt_lowpass;
pub use peaks::{pulse_width, window_min};
pub use recorder::History;
pub(crate) use settle::run_until_settled;

use crate::error::{Error, Result};
use crate::model::excitation::Excitation;
use crate::model::system::ImpactSystem;
use crate::solver::dopri5;
use crate::solver::{rk4, Settings, Stats};
use peaks::window_max;
use recorder::{Recorder, StepObserver};

/// Integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Adaptive Dormand-Prince 5(4) with events (default).
    Dopri5,
    /// Fixed-step classical RK4 (cross-check).
    Rk4,
}

/// How to run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSettings {
    pub method: Method,
    pub solver: Settings,
    /// Sampling interval of the recorded history, s.
    pub record_dt: f64,
    /// Keep the full history (all forces and displacements) for output.
    pub keep_history: bool,
    /// Low-pass cut-off for P2 (zero-phase), Hz; `None` for the raw force.
    pub p2_lowpass_hz: Option<f64>,
    /// Order of the P2 low-pass (switch `p2_lowpass_order`; default 2, today's biquad).
    pub p2_lowpass_order: crate::signal::LowPassOrder,
    /// Record the wheel/rail force at `record_dt` (needed for P2 and the pulse width;
    /// sweeps of peaks switch it off).
    pub record: bool,
    /// The P1 and P2 time windows (switches `p1_window`, `p2_delay`, `p2_end`).
    pub windows: crate::model::options::JointWindows,
    /// Keep the energy account of Section 5.1 (its quadratures integrated with the
    /// motion). A run of peaks only (a sweep's cell, a search over speeds) switches it off
    /// and runs a lumped model's motion alone: the same steps and forces to the bit,
    /// 14-15 % fewer instructions, and [`Summary::energy`] `None` (the crate's feature
    /// `compact` keeps the quadratures, so its runner is compiled once per model).
    pub energy_account: bool,
}

impl Default for RunSettings {
    fn default() -> Self {
        RunSettings {
            method: Method::Dopri5,
            solver: Settings::default(),
            record_dt: 2.5e-5,
            keep_history: false,
            p2_lowpass_hz: Some(200.0),
            p2_lowpass_order: crate::signal::LowPassOrder::Two,
            record: true,
            windows: Default::default(),
            energy_account: true,
        }
    }
}

/// Joint peaks (Section 4.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointPeaks {
    /// P1: the wheel/rail force peak within 3 ms after the gap, N.
    pub p1_n: f64,
    pub t_p1_s: f64,
    /// P1 "as if measured at the tie plates": rail/tie force peak in the same window, N.
    pub p1_tieplate_n: f64,
    /// P2: the peak of the (low-passed) wheel/rail force from 2 ms after P1 to 30 ms after
    /// the gap, N.
    pub p2_n: f64,
    pub t_p2_s: f64,
    /// P2 of the unfiltered force in the same window, N.
    pub p2_raw_n: f64,
    /// The smallest wheel/rail force before the gap (the unloading down the dip) and
    /// its time, N and s; from the recorded samples (every `record_dt`).
    pub min_before_n: f64,
    pub t_min_before_s: f64,
    /// The smallest wheel/rail force after the gap to the end of the run and its time.
    pub min_after_n: f64,
    pub t_min_after_s: f64,
}

/// Energy account over the run (Section 5.1, Table 5-1 method), J.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Energy {
    /// Dissipated in the vehicle suspension (snubbing).
    pub vehicle_j: f64,
    /// Dissipated in the wheel/rail contact damping (counted with the track).
    pub contact_j: f64,
    /// Dissipated in the rail/tie pad damping.
    pub pad_j: f64,
    /// Dissipated in the tie/ballast damping.
    pub ballast_j: f64,
    /// Dissipated in the rail's own (modal) damping: the beam model only, 0 for the
    /// lumped models.
    pub rail_j: f64,
    /// Work done by the excitation.
    pub work_j: f64,
    /// Change of stored mechanical energy, end minus start.
    pub stored_change_j: f64,
}

impl Energy {
    /// Dissipated in the track: contact, pad and ballast (and the beam's rail).
    pub fn track_j(&self) -> f64 {
        self.contact_j + self.pad_j + self.ballast_j + self.rail_j
    }

    /// All dissipation.
    pub fn dissipated_j(&self) -> f64 {
        self.vehicle_j + self.track_j()
    }

    /// Relative energy-balance error |W − (D + ΔE)| / W.
    pub fn balance_error(&self) -> f64 {
        let w = self.work_j.abs().max(self.dissipated_j().abs()).max(1e-300);
        (self.work_j - self.dissipated_j() - self.stored_change_j).abs() / w
    }
}

/// What a run produces.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub peak_fwz_n: f64,
    pub t_peak_fwz_s: f64,
    pub peak_ftr_n: f64,
    pub t_peak_ftr_s: f64,
    pub peak_ftt_n: f64,
    pub t_peak_ftt_s: f64,
    pub min_fwz_n: f64,
    /// Intervals with zero wheel/rail force ("airborne wheel"), s.
    pub zero_load: Vec<(f64, f64)>,
    /// Width of the impact pulse: the contiguous time around the peak with F_wz above
    /// the static load, s.
    pub pulse_s: f64,
    pub joint: Option<JointPeaks>,
    /// The energy account; `None` for a run of peaks only (a model without its energy
    /// quadratures, [`ImpactSystem::ENERGY_ACCOUNT`]).
    pub energy: Option<Energy>,
    pub stats: Stats,
    pub t_end_s: f64,
}

impl Summary {
    /// Whether the wheel lost contact at any time.
    pub fn has_zero_load(&self) -> bool {
        !self.zero_load.is_empty()
    }

    /// Total time at zero load, s.
    pub fn zero_load_s(&self) -> f64 {
        self.zero_load.iter().map(|(a, b)| b - a).sum()
    }
}

/// Steps between progress reports of a single run.
pub const PROGRESS_EVERY: usize = 20_000;

/// The one way to start a run: integrates `sys` from static equilibrium at t = 0 to
/// `t_end_s` (s) under `exc`; `gap_s` is the joint gap passage time (s) for P1/P2, if
/// any. Reports the fraction of simulated time every [`PROGRESS_EVERY`] steps;
/// `progress` returning `false` cancels the run. Errors name fields relative to the
/// scenario inputs (`duration`, `solver.max_steps`).
pub fn run<const N: usize, S: ImpactSystem<N>>(
    sys: &S,
    exc: &Excitation,
    t_end_s: f64,
    gap_s: Option<f64>,
    rs: &RunSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<(Summary, Option<History>)> {
    run_with(sys, exc, t_end_s, gap_s, rs, progress, None)
}

/// A check made after each accepted step: `true` stops the run (the early stop of
/// [`settle`]; `None` in every run but a sweep's).
type StopCheck<'a, const N: usize> =
    Option<&'a dyn Fn(&recorder::Peaks, &recorder::ContactLog, &dopri5::Step<N>) -> bool>;

/// [`run`] with an optional early stop.
fn run_with<const N: usize, S: ImpactSystem<N>>(
    sys: &S,
    exc: &Excitation,
    t_end_s: f64,
    gap_s: Option<f64>,
    rs: &RunSettings,
    progress: &mut dyn FnMut(f64) -> bool,
    stop: StopCheck<'_, N>,
) -> Result<(Summary, Option<History>)> {
    if !(t_end_s > 0.0 && t_end_s.is_finite()) {
        return Err(Error::invalid(
            "duration",
            "the run must last a positive, finite time",
        ));
    }
    let rs = &stable_settings(sys, rs);
    let e0 = sys.energy(0.0, &[0.0; N]);
    let record = rs.record || rs.keep_history || gap_s.is_some();
    let recorder = Recorder::new(record, rs.record_dt.max(1e-7), rs.keep_history);
    let p1_window = gap_s.map(|g| (g, g + rs.windows.p1_s));
    let mut obs = StepObserver::new(sys, t_end_s, p1_window, recorder, progress);
    obs.stop = stop;
    let bps = exc.breakpoints(t_end_s, 4_000_000);
    let stats = {
        let mut on_step =
            |s: &dopri5::Step<N>, end: &crate::model::system::Sample| obs.on_step(s, end);
        let y0 = [0.0; N];
        match rs.method {
            Method::Dopri5 => {
                dopri5::integrate(sys, 0.0, y0, t_end_s, &bps, &rs.solver, &mut on_step)?
            }
            Method::Rk4 => rk4::integrate(sys, 0.0, y0, t_end_s, &bps, &rs.solver, &mut on_step)?,
        }
    };
    if obs.cancelled {
        return Err(Error::Cancelled);
    }
    Ok(summarise(sys, obs, stats, e0, gap_s, rs))
}

/// The settings with the largest step kept inside the stability region of the stiffest
/// linearised mode (DP5 reaches |hλ| ≈ 3.3 on the imaginary axis, RK4 2.8; measured:
/// 3.2 stays at round-off, 3.4 drifts), so an unexcited interval never lets round-off
/// grow into the tolerance band.
fn stable_settings<const N: usize, S: ImpactSystem<N>>(sys: &S, rs: &RunSettings) -> RunSettings {
    let mut set = rs.solver;
    if sys.omega_max() > 0.0 {
        set.h_max = set.h_max.min(3.0 / sys.omega_max());
    }
    RunSettings { solver: set, ..*rs }
}

/// What the observer saw, as the run's summary and history: peaks, zero-load intervals
/// (one still open at the end closes there), the pulse width, the joint peaks and, for a
/// model with its energy account, that account from the quadratures (the last five
/// states) and the start energy `e0` (J).
fn summarise<const N: usize, S: ImpactSystem<N>>(
    sys: &S,
    obs: StepObserver<'_, N, S>,
    stats: Stats,
    e0: f64,
    gap_s: Option<f64>,
    rs: &RunSettings,
) -> (Summary, Option<History>) {
    let mut contact = obs.contact;
    if let Some(t0) = contact.airborne_since {
        contact.zero_load.push((t0, stats.t_end));
    }
    let y_end = obs.y_end;
    let energy = S::ENERGY_ACCOUNT.then(|| Energy {
        vehicle_j: y_end[N - 5],
        contact_j: y_end[N - 4],
        pad_j: y_end[N - 3],
        ballast_j: y_end[N - 2],
        rail_j: 0.0,
        work_j: y_end[N - 1],
        stored_change_j: sys.energy(stats.t_end, &y_end) - e0,
    });
    let rec = obs.recorder;
    let pk = obs.peaks;
    let pulse_s = pulse_width(
        &rec.t,
        &rec.wheel_rail_n,
        pk.wheel_rail.t_best,
        sys.static_load(),
    );
    let joint = match (gap_s, pk.p1) {
        (Some(g), Some((p1, p1_tieplate))) => Some(joint_peaks(g, &p1, &p1_tieplate, &rec, rs)),
        _ => None,
    };
    let summary = Summary {
        peak_fwz_n: pk.wheel_rail.best,
        t_peak_fwz_s: pk.wheel_rail.t_best,
        peak_ftr_n: pk.rail_tie.best,
        t_peak_ftr_s: pk.rail_tie.t_best,
        peak_ftt_n: pk.foundation.best,
        t_peak_ftt_s: pk.foundation.t_best,
        min_fwz_n: contact.min_n,
        zero_load: contact.zero_load,
        pulse_s,
        joint,
        energy,
        stats,
        t_end_s: stats.t_end,
    };
    (summary, rec.history)
}

/// P1 from the tracked window peaks; P2 from the recorded (low-passed) wheel/rail force
/// from 2 ms after P1 to 30 ms after the gap at `gap_s` (s).
fn joint_peaks(
    gap_s: f64,
    p1: &peaks::PeakTracker,
    p1_tieplate: &peaks::PeakTracker,
    rec: &Recorder,
    rs: &RunSettings,
) -> JointPeaks {
    let w = rs.windows;
    let lo = if p1.t_best.is_finite() {
        p1.t_best + w.p2_delay_s
    } else {
        gap_s + w.p2_delay_s
    };
    let hi = gap_s + w.p2_end_s;
    let filtered = match rs.p2_lowpass_hz {
        Some(fc) => {
            crate::signal::filtfilt_lowpass(&rec.wheel_rail_n, rec.dt, fc, rs.p2_lowpass_order)
        }
        None => rec.wheel_rail_n.clone(),
    };
    let (p2, t_p2) = window_max(&rec.t, &filtered, lo, hi);
    let (p2_raw, _) = window_max(&rec.t, &rec.wheel_rail_n, lo, hi);
    let (min_before, t_min_before) =
        peaks::window_min(&rec.t, &rec.wheel_rail_n, f64::NEG_INFINITY, gap_s);
    let (min_after, t_min_after) =
        peaks::window_min(&rec.t, &rec.wheel_rail_n, gap_s, f64::INFINITY);
    JointPeaks {
        p1_n: p1.best,
        t_p1_s: p1.t_best,
        p1_tieplate_n: p1_tieplate.best,
        p2_n: p2,
        t_p2_s: t_p2,
        p2_raw_n: p2_raw,
        min_before_n: min_before,
        t_min_before_s: t_min_before,
        min_after_n: min_after,
        t_min_after_s: t_min_after,
    }
}
