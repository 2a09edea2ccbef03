//! One time-domain run of the 4-DOF model: integrate, then extract what an engineer
//! reads off the report's figures — peaks with their times (located on the dense
//! output, so a sharp peak between steps is not missed), P1/P2 at a joint (P2 after an
//! optional zero-phase low-pass), zero-load intervals, the impact pulse width and the
//! energy account of Section 5.1.

use crate::error::{Error, Result};
use crate::model::excitation::Excitation;
use crate::model::excitation::Point;
use crate::model::four_dof::{FourDof, Impact};
use crate::solver::dopri5::{self, Step};
use crate::solver::Ode;
use crate::solver::{rk4, Control, Settings, Stats};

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
    /// Record the wheel/rail force at `record_dt` (needed for P2 and the pulse width;
    /// sweeps of peaks switch it off).
    pub record: bool,
}

impl Default for RunSettings {
    fn default() -> Self {
        RunSettings {
            method: Method::Dopri5,
            solver: Settings::default(),
            record_dt: 2.5e-5,
            keep_history: false,
            p2_lowpass_hz: Some(200.0),
            record: true,
        }
    }
}

/// Uniformly sampled time history (SI).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    pub t: Vec<f64>,
    pub fwz: Vec<f64>,
    pub ftr: Vec<f64>,
    pub ftt: Vec<f64>,
    pub fkz: Vec<f64>,
    pub zc: Vec<f64>,
    pub za: Vec<f64>,
    pub zr: Vec<f64>,
    pub zt: Vec<f64>,
    pub ez: Vec<f64>,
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
    /// Work done by the excitation.
    pub work_j: f64,
    /// Change of stored mechanical energy, end minus start.
    pub stored_change_j: f64,
}

impl Energy {
    /// Dissipated in the track: contact, pad and ballast.
    pub fn track_j(&self) -> f64 {
        self.contact_j + self.pad_j + self.ballast_j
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
    pub energy: Energy,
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

/// The maximum of a function of the state over a time window, tracked step by step on
/// the dense output and refined by golden-section search inside the best step.
#[derive(Debug, Clone, Copy)]
struct PeakTracker {
    lo: f64,
    hi: f64,
    best: f64,
    t_best: f64,
}

impl PeakTracker {
    fn new(lo: f64, hi: f64) -> Self {
        PeakTracker {
            lo,
            hi,
            best: f64::NEG_INFINITY,
            t_best: f64::NAN,
        }
    }

    /// Updates from samples at θ = 1/K … 1 of a whole step, refining an interior maximum.
    #[inline]
    fn update<const N: usize, const K: usize>(
        &mut self,
        step: &Step<N>,
        vals: &[f64; K],
        f: &impl Fn(f64, &[f64; N]) -> f64,
    ) {
        let mut imax = 0;
        for j in 1..K {
            if vals[j] > vals[imax] {
                imax = j;
            }
        }
        if vals[imax] <= self.best {
            return;
        }
        let h = step.t1 - step.t0;
        self.best = vals[imax];
        self.t_best = step.t0 + h * (imax + 1) as f64 / K as f64;
        if imax + 1 < K {
            let (best, t) = golden(
                step,
                f,
                step.t0 + h * imax as f64 / K as f64,
                step.t0 + h * (imax + 2) as f64 / K as f64,
            );
            if best > self.best {
                self.best = best;
                self.t_best = t;
            }
        }
    }

    /// Updates from samples without refinement.
    #[inline]
    fn update_coarse<const N: usize, const K: usize>(&mut self, step: &Step<N>, vals: &[f64; K]) {
        for (j, v) in vals.iter().enumerate() {
            if *v > self.best {
                self.best = *v;
                self.t_best = step.t0 + (step.t1 - step.t0) * (j + 1) as f64 / K as f64;
            }
        }
    }

    #[inline]
    fn observe<const N: usize>(
        &mut self,
        step: &Step<N>,
        f: &impl Fn(f64, &[f64; N]) -> f64,
        refine: bool,
    ) {
        let a = step.t0.max(self.lo);
        let b = step.t1.min(self.hi);
        if b < a {
            return;
        }
        const K: usize = 4;
        let mut vals = [0.0; K + 1];
        let mut imax = 0;
        for (j, v) in vals.iter_mut().enumerate() {
            let t = a + (b - a) * j as f64 / K as f64;
            let y = if j == K && b == step.t1 {
                step.y1
            } else {
                step.dense(t)
            };
            *v = f(t, &y);
        }
        for j in 1..=K {
            if vals[j] > vals[imax] {
                imax = j;
            }
        }
        let mut best = vals[imax];
        let mut t_best = a + (b - a) * imax as f64 / K as f64;
        if refine && imax > 0 && imax < K && best > self.best {
            let x0 = a + (b - a) * (imax - 1) as f64 / K as f64;
            let x1 = a + (b - a) * (imax + 1) as f64 / K as f64;
            let (fm, tm) = golden(step, f, x0, x1);
            if fm > best {
                best = fm;
                t_best = tm;
            }
        }
        if best > self.best {
            self.best = best;
            self.t_best = t_best;
        }
    }
}

/// Golden-section search for the maximum of `f` on the dense output in [x0, x1].
fn golden<const N: usize>(
    step: &Step<N>,
    f: &impl Fn(f64, &[f64; N]) -> f64,
    mut x0: f64,
    mut x1: f64,
) -> (f64, f64) {
    let g = 0.618_033_988_749_894_8;
    let mut c = x1 - g * (x1 - x0);
    let mut d = x0 + g * (x1 - x0);
    let mut fc = f(c, &step.dense(c));
    let mut fd = f(d, &step.dense(d));
    for _ in 0..16 {
        if fc > fd {
            x1 = d;
            d = c;
            fd = fc;
            c = x1 - g * (x1 - x0);
            fc = f(c, &step.dense(c));
        } else {
            x0 = c;
            c = d;
            fc = fd;
            d = x0 + g * (x1 - x0);
            fd = f(d, &step.dense(d));
        }
    }
    if fc > fd {
        (fc, c)
    } else {
        (fd, d)
    }
}

/// What the run needs from an impact model beyond its equations of motion. The last
/// five states of every model are the quadratures [vehicle, contact, pad, foundation
/// dissipation, excitation work] (J).
pub trait ImpactSystem<const N: usize>: Ode<N> {
    /// Forces and displacements at (t, y).
    fn sample(&self, t: f64, y: &[f64; N]) -> Sample;
    /// Mechanical energy at (t, y), J.
    fn energy(&self, t: f64, y: &[f64; N]) -> f64;
    /// Static wheel load, N.
    fn static_load(&self) -> f64;
    /// Highest linearised angular frequency, rad/s (bounds explicit steps).
    fn omega_max(&self) -> f64;
}

/// One instant of an impact run (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Wheel/rail force.
    pub fwz: f64,
    /// Rail/tie (tie-plate) force.
    pub ftr: f64,
    /// Force into the foundation (tie/ballast for the 4-DOF, ballast/subgrade for the 7-DOF).
    pub ftt: f64,
    /// Suspension force at the wheel (spring group, or primary).
    pub fsusp: f64,
    /// Geometry error.
    pub ez: f64,
    /// Car body, wheelset, rail and tie displacements.
    pub z: [f64; 4],
}

impl ImpactSystem<{ crate::model::four_dof::N }> for Impact<'_> {
    #[inline]
    fn sample(&self, t: f64, y: &[f64; crate::model::four_dof::N]) -> Sample {
        let e: Point = self.exc.at(t);
        let f = self.model.forces(y, &e);
        Sample {
            fwz: f.fwz,
            ftr: f.ftr,
            ftt: f.ftt,
            fsusp: f.fkz,
            ez: e.ez,
            z: [y[0], y[1], y[2], y[3]],
        }
    }
    fn energy(&self, t: f64, y: &[f64; crate::model::four_dof::N]) -> f64 {
        self.model.energy(y, &self.exc.at(t))
    }
    fn static_load(&self) -> f64 {
        self.model.fst
    }
    fn omega_max(&self) -> f64 {
        self.model.omega_max
    }
}

/// Runs the 4-DOF model from static equilibrium at t = 0 to `t_end_s`. `gap_s` is the
/// joint gap passage time (for P1/P2), if any.
pub fn run(
    model: &FourDof,
    exc: &Excitation,
    t_end_s: f64,
    gap_s: Option<f64>,
    rs: &RunSettings,
) -> Result<(Summary, Option<History>)> {
    run_system(&Impact { model, exc }, exc, t_end_s, gap_s, rs)
}

/// Runs any impact model from static equilibrium at t = 0 to `t_end_s`.
pub fn run_system<const N: usize, S: ImpactSystem<N>>(
    sys: &S,
    exc: &Excitation,
    t_end_s: f64,
    gap_s: Option<f64>,
    rs: &RunSettings,
) -> Result<(Summary, Option<History>)> {
    run_system_with_progress(sys, exc, t_end_s, gap_s, rs, &mut |_| true)
}

/// Steps between progress reports of a single run.
pub const PROGRESS_EVERY: usize = 20_000;

/// As [`run_system`], reporting the fraction of simulated time every
/// [`PROGRESS_EVERY`] steps; `progress` returning `false` cancels the run.
pub fn run_system_with_progress<const N: usize, S: ImpactSystem<N>>(
    sys: &S,
    exc: &Excitation,
    t_end_s: f64,
    gap_s: Option<f64>,
    rs: &RunSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<(Summary, Option<History>)> {
    if !(t_end_s > 0.0 && t_end_s.is_finite()) {
        return Err(Error::invalid(
            "inputs.duration",
            "the run must last a positive, finite time",
        ));
    }
    // keep explicit steps inside the stability region of the stiffest linearised mode
    // (DP5 reaches |hλ| ≈ 3.3 on the imaginary axis, RK4 2.8; measured: 3.2 stays at round-off, 3.4 drifts), so an unexcited interval never
    // lets round-off grow into the tolerance band
    let mut set = rs.solver;
    if sys.omega_max() > 0.0 {
        set.h_max = set.h_max.min(3.0 / sys.omega_max());
    }
    let rs = &RunSettings { solver: set, ..*rs };
    let y0 = [0.0; N];
    let e0 = sys.energy(0.0, &y0);
    let fwz_of = |t: f64, y: &[f64; N]| sys.sample(t, y).fwz;
    let ftr_of = |t: f64, y: &[f64; N]| sys.sample(t, y).ftr;
    let mut pk_w = PeakTracker::new(0.0, t_end_s);
    let mut pk_r = PeakTracker::new(0.0, t_end_s);
    let mut pk_t = PeakTracker::new(0.0, t_end_s);
    let record = rs.record || rs.keep_history || gap_s.is_some();
    let p1_window = gap_s.map(|g| (g, g + 3e-3));
    let mut pk_p1 = p1_window.map(|(a, b)| PeakTracker::new(a, b));
    let mut pk_p1r = p1_window.map(|(a, b)| PeakTracker::new(a, b));
    let mut min_fwz = f64::INFINITY;
    let mut zero_load: Vec<(f64, f64)> = Vec::new();
    let mut airborne_since: Option<f64> = None;
    let mut rec_t = Vec::new();
    let mut rec_f = Vec::new();
    let mut hist = if rs.keep_history {
        Some(History::default())
    } else {
        None
    };
    let mut next_rec = 0.0;
    let mut y_end = y0;
    let dt = rs.record_dt.max(1e-7);
    let max_rec = 2_000_000usize;
    let mut steps = 0usize;
    let mut cancelled = false;
    let mut observer = |s: &Step<N>| {
        // one pass of samples inside the step feeds every peak and the contact state
        const K: usize = 3;
        let mut fw = [0.0; K];
        let mut fr = [0.0; K];
        let mut ft = [0.0; K];
        let h = s.t1 - s.t0;
        for j in 0..K {
            let t = s.t0 + h * (j + 1) as f64 / K as f64;
            let y = if j + 1 == K { s.y1 } else { s.dense(t) };
            let f = sys.sample(t, &y);
            fw[j] = f.fwz;
            fr[j] = f.ftr;
            ft[j] = f.ftt;
        }
        pk_w.update(s, &fw, &fwz_of);
        pk_r.update(s, &fr, &ftr_of);
        pk_t.update_coarse(s, &ft);
        if let Some(p) = pk_p1.as_mut() {
            p.observe(s, &fwz_of, true);
        }
        if let Some(p) = pk_p1r.as_mut() {
            p.observe(s, &ftr_of, true);
        }
        // contact state at the step end (events put step ends on contact changes)
        let f1 = fw[K - 1];
        let mid = fw.iter().copied().fold(f64::INFINITY, f64::min);
        min_fwz = min_fwz.min(mid);
        match (airborne_since, f1 <= 0.0 || mid <= 0.0) {
            (None, true) => airborne_since = Some(if mid <= 0.0 { s.t0 } else { s.t1 }),
            (Some(t0), false) => {
                zero_load.push((t0, s.t1));
                airborne_since = None;
            }
            _ => {}
        }
        while record && next_rec <= s.t1 + 1e-15 && rec_t.len() < max_rec {
            let t = next_rec.min(s.t1);
            let y = s.dense(t);
            let f = sys.sample(t, &y);
            rec_t.push(t);
            rec_f.push(f.fwz);
            if let Some(h) = hist.as_mut() {
                h.t.push(t);
                h.fwz.push(f.fwz);
                h.ftr.push(f.ftr);
                h.ftt.push(f.ftt);
                h.fkz.push(f.fsusp);
                h.zc.push(f.z[0]);
                h.za.push(f.z[1]);
                h.zr.push(f.z[2]);
                h.zt.push(f.z[3]);
                h.ez.push(f.ez);
            }
            next_rec += dt;
        }
        y_end = s.y1;
        steps += 1;
        if steps % PROGRESS_EVERY == 0 && !progress(s.t1 / t_end_s) {
            cancelled = true;
            return Control::Stop;
        }
        Control::Continue
    };
    let bps = exc.breakpoints(t_end_s, 4_000_000);
    let stats = match rs.method {
        Method::Dopri5 => {
            dopri5::integrate(sys, 0.0, y0, t_end_s, &bps, &rs.solver, &mut observer)?
        }
        Method::Rk4 => rk4::integrate(sys, 0.0, y0, t_end_s, &bps, &rs.solver, &mut observer)?,
    };
    if cancelled {
        return Err(Error::Cancelled);
    }
    if let Some(t0) = airborne_since {
        zero_load.push((t0, stats.t_end));
    }
    let e_end = sys.energy(stats.t_end, &y_end);
    let energy = Energy {
        vehicle_j: y_end[N - 5],
        contact_j: y_end[N - 4],
        pad_j: y_end[N - 3],
        ballast_j: y_end[N - 2],
        work_j: y_end[N - 1],
        stored_change_j: e_end - e0,
    };
    let pulse_s = pulse_width(&rec_t, &rec_f, pk_w.t_best, sys.static_load());
    let joint = match (gap_s, pk_p1, pk_p1r) {
        (Some(g), Some(p1), Some(p1r)) => {
            let lo = if p1.t_best.is_finite() {
                p1.t_best + 2e-3
            } else {
                g + 2e-3
            };
            let hi = g + 30e-3;
            let filtered = match rs.p2_lowpass_hz {
                Some(fc) => filtfilt_lowpass(&rec_f, dt, fc),
                None => rec_f.clone(),
            };
            let (p2, t_p2) = window_max(&rec_t, &filtered, lo, hi);
            let (p2_raw, _) = window_max(&rec_t, &rec_f, lo, hi);
            Some(JointPeaks {
                p1_n: p1.best,
                t_p1_s: p1.t_best,
                p1_tieplate_n: p1r.best,
                p2_n: p2,
                t_p2_s: t_p2,
                p2_raw_n: p2_raw,
            })
        }
        _ => None,
    };
    if let Some(h) = hist.as_mut() {
        // keep the recorded force consistent with the summary
        h.t.shrink_to_fit();
    }
    Ok((
        Summary {
            peak_fwz_n: pk_w.best,
            t_peak_fwz_s: pk_w.t_best,
            peak_ftr_n: pk_r.best,
            t_peak_ftr_s: pk_r.t_best,
            peak_ftt_n: pk_t.best,
            t_peak_ftt_s: pk_t.t_best,
            min_fwz_n: min_fwz,
            zero_load,
            pulse_s,
            joint,
            energy,
            stats,
            t_end_s: stats.t_end,
        },
        hist,
    ))
}

fn window_max(t: &[f64], f: &[f64], lo: f64, hi: f64) -> (f64, f64) {
    let mut best = (f64::NAN, f64::NAN);
    for (ti, fi) in t.iter().zip(f) {
        if *ti >= lo && *ti <= hi && (best.0.is_nan() || *fi > best.0) {
            best = (*fi, *ti);
        }
    }
    best
}

fn pulse_width(t: &[f64], f: &[f64], t_peak: f64, fst: f64) -> f64 {
    // base width of the impact spike: from the minimum that precedes the peak (the
    // landing, after an airborne interval) to the first return to the static load or
    // the next minimum after it
    if t.is_empty() || !t_peak.is_finite() {
        return 0.0;
    }
    let i = t.partition_point(|x| *x < t_peak).min(t.len() - 1);
    if f[i] <= fst {
        return 0.0;
    }
    let mut a = i;
    while a > 0 && f[a - 1] <= f[a] {
        a -= 1;
    }
    let mut b = i;
    while b + 1 < f.len() && f[b + 1] > fst && f[b + 1] <= f[b] {
        b += 1;
    }
    t[b] - t[a]
}

/// Zero-phase low-pass: a 2nd-order Butterworth biquad (bilinear transform, prewarped)
/// run forwards then backwards, each pass started in steady state at the end value.
pub fn filtfilt_lowpass(x: &[f64], dt: f64, fc_hz: f64) -> Vec<f64> {
    if x.len() < 3 || fc_hz.is_nan() || fc_hz <= 0.0 || fc_hz * dt >= 0.5 {
        return x.to_vec();
    }
    let k = (std::f64::consts::PI * fc_hz * dt).tan();
    let q = std::f64::consts::FRAC_1_SQRT_2;
    let norm = 1.0 / (1.0 + k / q + k * k);
    let b0 = k * k * norm;
    let b1 = 2.0 * b0;
    let b2 = b0;
    let a1 = 2.0 * (k * k - 1.0) * norm;
    let a2 = (1.0 - k / q + k * k) * norm;
    let pass = |input: &mut Vec<f64>| {
        let x0 = input[0];
        // steady state for a constant input x0: output x0, states consistent
        let (mut x1, mut x2, mut y1, mut y2) = (x0, x0, x0, x0);
        for v in input.iter_mut() {
            let xn = *v;
            let yn = b0 * xn + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
            x2 = x1;
            x1 = xn;
            y2 = y1;
            y1 = yn;
            *v = yn;
        }
    };
    let mut y = x.to_vec();
    pass(&mut y);
    y.reverse();
    pass(&mut y);
    y.reverse();
    y
}
