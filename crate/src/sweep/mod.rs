//! Sweeps and searches over many runs: the flat length × speed grid (Figs 4-10 and
//! 4-11), lift-off critical speeds (Section 4.3's zero-load table), joint P1/P2 versus
//! speed (Fig 4-7), and the questions asked after a wheel impact load detector alarm.
//! Every loop reports progress and can be cancelled.

use crate::error::{Error, Result};
use crate::formulas::flat::{self, FlatShape};
use crate::formulas::joint::JointGeometry;
use crate::impact::Model;
use crate::model::excitation::{Excitation, Source};
use crate::model::{four_dof, seven_dof};
use crate::sim::{self, RunSettings, Summary};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// Lead time before the flat first touches the rail, s (shows the static state).
pub const FLAT_LEAD_S: f64 = 1e-3;
/// Default relative tolerance of sweeps (peaks within 0.5 % of converged; `bench` measures it).
pub const SWEEP_RTOL: f64 = 1e-5;
/// Time simulated after the flat has passed, s.
pub const FLAT_POST_S: f64 = 20e-3;

/// A flat on a wheel of radius `radius_m`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatSpec {
    pub shape: FlatShape,
    pub length_m: f64,
    pub radius_m: f64,
}

impl FlatSpec {
    /// The excitation at `speed` (one passage, first contact after [`FLAT_LEAD_S`]).
    pub fn excitation(&self, speed_m_s: f64) -> Excitation {
        Excitation::new(
            speed_m_s,
            vec![Source::Flat {
                shape: self.shape,
                length_m: self.length_m,
                depth_m: flat::depth(self.shape, self.length_m, self.radius_m),
                radius_m: self.radius_m,
                start_m: speed_m_s * FLAT_LEAD_S,
                period_m: None,
            }],
        )
    }

    /// Run length for one passage at `speed`, s.
    pub fn duration(&self, speed_m_s: f64, post_s: f64) -> f64 {
        FLAT_LEAD_S + self.length_m / speed_m_s + post_s
    }
}

/// One flat impact: its peaks and contact losses (no history, no energy account).
pub fn flat_impact(
    model: &Model,
    flat: &FlatSpec,
    speed_m_s: f64,
    post_s: f64,
    rs: &RunSettings,
) -> Result<Summary> {
    let exc = flat.excitation(speed_m_s);
    // peaks and contact loss need no recorded history, nor the energy account
    let rs = RunSettings {
        record: false,
        keep_history: false,
        energy_account: false,
        ..*rs
    };
    model
        .run(
            &exc,
            flat.duration(speed_m_s, post_s),
            None,
            &rs,
            &mut |_| true,
        )
        .map(|r| r.0)
}

/// One flat impact with the force history recorded (for the pulse width).
pub fn flat_impact_recorded(
    model: &Model,
    flat: &FlatSpec,
    speed_m_s: f64,
    rs: &RunSettings,
) -> Result<Summary> {
    let exc = flat.excitation(speed_m_s);
    let rs = RunSettings {
        record: true,
        ..*rs
    };
    model
        .run(
            &exc,
            flat.duration(speed_m_s, FLAT_POST_S),
            None,
            &rs,
            &mut |_| true,
        )
        .map(|r| r.0)
}

/// One joint passage: from the start of the long dip to 40 ms after the gap.
pub fn joint_passage(
    model: &Model,
    geom: &JointGeometry,
    speed_m_s: f64,
    rs: &RunSettings,
) -> Result<(Summary, Option<sim::History>)> {
    let exc = Excitation::new(
        speed_m_s,
        vec![Source::Joint {
            geom: *geom,
            start_m: 0.0,
        }],
    );
    let gap = geom.gap_m() / speed_m_s;
    model.run(&exc, gap + 40e-3, Some(gap), rs, &mut |_| true)
}

/// Threads of native sweeps and searches: 0 = every core (the default).
static THREADS: AtomicUsize = AtomicUsize::new(0);

/// Sets the threads of native sweeps and searches (`railimpact --threads N`); 0 = every
/// core. The results do not depend on it (each cell is its own run). wasm: always 1.
pub fn set_threads(n: usize) {
    THREADS.store(n, Ordering::Relaxed);
}

/// The threads a sweep uses now.
pub fn threads() -> usize {
    if cfg!(target_arch = "wasm32") {
        return 1;
    }
    match THREADS.load(Ordering::Relaxed) {
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
        n => n,
    }
}

/// Evaluates `f(0..n)` on `threads` threads (this one included), in order of the
/// index; `progress` (called on this thread after each of its items with the share
/// done) returning `false` cancels. On an error the smallest index's error is returned,
/// the one a sequential loop would meet first (items are dealt out in index order, so
/// every smaller index has been run).
pub fn par_map<T: Send>(
    n: usize,
    threads: usize,
    f: &(dyn Fn(usize) -> Result<T> + Sync),
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Vec<T>> {
    let total = n.max(1) as f64;
    if threads <= 1 || n <= 1 || cfg!(target_arch = "wasm32") {
        return seq_map(n, f, progress);
    }
    let dealer = Dealer::new(n);
    let budget = crate::budget::active();
    let mut cancelled = false;
    let all: Vec<(usize, Result<T>)> = std::thread::scope(|sc| {
        let handles: Vec<_> = (1..threads.min(n))
            // the caller's wall-clock budget is per thread: the spawned threads run
            // under the same one (its clock and start time are copied)
            .map(|_| {
                sc.spawn(|| crate::budget::run_within(budget, || Ok(dealer.work(f, &mut |_| true))))
            })
            .collect();
        let mut all = dealer.work(f, &mut |d| {
            let go = progress(d as f64 / total);
            cancelled |= !go;
            go
        });
        for h in handles {
            match h.join() {
                Ok(Ok(v)) => all.extend(v),
                // over budget before its first cell: the other threads meet the same
                // budget in their cells and report it
                Ok(Err(_)) => {}
                Err(p) => std::panic::resume_unwind(p),
            }
        }
        all
    });
    if cancelled {
        return Err(Error::Cancelled);
    }
    let out = in_index_order(all, n)?;
    if !progress(1.0) {
        return Err(Error::Cancelled);
    }
    Ok(out)
}

/// [`par_map`] on this thread alone.
fn seq_map<T>(
    n: usize,
    f: &dyn Fn(usize) -> Result<T>,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Vec<T>> {
    let total = n.max(1) as f64;
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        out.push(f(i)?);
        if !progress((i + 1) as f64 / total) {
            return Err(Error::Cancelled);
        }
    }
    Ok(out)
}

/// Deals the indices `0..n` out to [`par_map`]'s threads in index order, and stops
/// them all after an error or a cancel.
struct Dealer {
    n: usize,
    /// The next index to deal.
    next: AtomicUsize,
    /// Items finished, on every thread.
    done: AtomicUsize,
    stop: AtomicBool,
}

impl Dealer {
    fn new(n: usize) -> Self {
        Self {
            n,
            next: AtomicUsize::new(0),
            done: AtomicUsize::new(0),
            stop: AtomicBool::new(false),
        }
    }

    /// One thread's share: takes indices until none is left or the dealer stops, and
    /// returns the results with their index; `report(items done)` returning `false`
    /// stops every thread.
    fn work<T>(
        &self,
        f: &dyn Fn(usize) -> Result<T>,
        report: &mut dyn FnMut(usize) -> bool,
    ) -> Vec<(usize, Result<T>)> {
        let mut mine = Vec::new();
        while !self.stop.load(Ordering::Relaxed) {
            let i = self.next.fetch_add(1, Ordering::Relaxed);
            if i >= self.n {
                break;
            }
            // a budget that stopped the run is reported as the budget, not "cancelled"
            let r = crate::budget::explain(f(i));
            if r.is_err() {
                self.stop.store(true, Ordering::Relaxed);
            }
            mine.push((i, r));
            let d = self.done.fetch_add(1, Ordering::Relaxed) + 1;
            if !report(d) {
                self.stop.store(true, Ordering::Relaxed);
                break;
            }
        }
        mine
    }
}

/// The threads' results in index order: the smallest index's error if any, and
/// [`Error::Cancelled`] when fewer than `n` items ran (another thread's error stopped
/// them, and it sorted first).
fn in_index_order<T>(mut all: Vec<(usize, Result<T>)>, n: usize) -> Result<Vec<T>> {
    all.sort_by_key(|(i, _)| *i);
    let mut out = Vec::with_capacity(n);
    for (_, r) in all {
        out.push(r?);
    }
    if out.len() < n {
        return Err(Error::Cancelled);
    }
    Ok(out)
}

/// A grid cell of the flat sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridCell {
    pub peak_fwz_n: f64,
    pub peak_ftr_n: f64,
    pub zero_load: bool,
}

/// The flat length × speed grid: `cells[i_len * speeds.len() + i_speed]`, on
/// [`threads`] threads, each 4-DOF or 7-DOF cell stopped once settled (see [`flat_grid_with`]).
pub fn flat_grid(
    model: &Model,
    shape: FlatShape,
    radius_m: f64,
    lengths_m: &[f64],
    speeds_m_s: &[f64],
    post_s: f64,
    rs: &RunSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Vec<GridCell>> {
    flat_grid_with(
        model,
        shape,
        radius_m,
        lengths_m,
        speeds_m_s,
        post_s,
        rs,
        GridOptions {
            threads: threads(),
            early_stop: true,
        },
        progress,
    )
}

/// How [`flat_grid_with`] runs; neither option changes a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GridOptions {
    /// Threads (1 = this one only).
    pub threads: usize,
    /// Stop a 4-DOF or 7-DOF cell's run once its excess energy can no longer reach the peaks
    /// seen nor unload the wheel (`sim::settle`): the cell's peaks and zero-load flag are
    /// those of the full post-window.
    pub early_stop: bool,
}

/// [`flat_grid`] with explicit options.
pub fn flat_grid_with(
    model: &Model,
    shape: FlatShape,
    radius_m: f64,
    lengths_m: &[f64],
    speeds_m_s: &[f64],
    post_s: f64,
    rs: &RunSettings,
    opt: GridOptions,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Vec<GridCell>> {
    let ns = speeds_m_s.len();
    let cell = |k: usize| {
        let spec = FlatSpec {
            shape,
            length_m: lengths_m[k / ns],
            radius_m,
        };
        let v = speeds_m_s[k % ns];
        let s = if opt.early_stop {
            flat_impact_settling(model, &spec, v, post_s, rs)?
        } else {
            flat_impact(model, &spec, v, post_s, rs)?
        };
        Ok(GridCell {
            peak_fwz_n: s.peak_fwz_n,
            peak_ftr_n: s.peak_ftr_n,
            zero_load: s.has_zero_load(),
        })
    };
    par_map(lengths_m.len() * ns, opt.threads, &cell, progress)
}

/// [`flat_impact`] stopped once settled (4-DOF and 7-DOF; the beam runs to the end): its peaks
/// and zero-load intervals' presence are the full run's, its end time is not; it keeps no
/// energy account (`None`; with the "compact" feature, that of the shortened run).
pub fn flat_impact_settling(
    model: &Model,
    flat: &FlatSpec,
    speed_m_s: f64,
    post_s: f64,
    rs: &RunSettings,
) -> Result<Summary> {
    match model {
        // the motion alone (`peaks_only`): the same peaks as with the energy account,
        // 14-15 % fewer instructions
        Model::Four(m) => {
            let exc = flat.excitation(speed_m_s);
            let sys = four_dof::Impact::peaks_only(m, &exc);
            settling_run(&sys, &exc, flat, speed_m_s, post_s, rs)
        }
        Model::Seven(m) => {
            let exc = flat.excitation(speed_m_s);
            let sys = seven_dof::Impact7::peaks_only(m, &exc);
            settling_run(&sys, &exc, flat, speed_m_s, post_s, rs)
        }
        Model::Beam(_) => flat_impact(model, flat, speed_m_s, post_s, rs),
    }
}

/// One lumped-model flat run that may stop once settled, unrecorded: the window of
/// [`flat_impact`], quiet once the flat has passed.
fn settling_run<const N: usize, S: crate::model::settle::Settle<N>>(
    sys: &S,
    exc: &crate::model::excitation::Excitation,
    flat: &FlatSpec,
    speed_m_s: f64,
    post_s: f64,
    rs: &RunSettings,
) -> Result<Summary> {
    let rs = RunSettings {
        record: false,
        keep_history: false,
        ..*rs
    };
    // the caller's wall-clock budget as `Model::run` reads it
    crate::budget::guarded(&mut |_| true, |progress| {
        sim::run_until_settled(
            sys,
            exc,
            flat.duration(speed_m_s, post_s),
            FLAT_LEAD_S + flat.length_m / speed_m_s,
            &rs,
            progress,
        )
    })
}

/// Result of a lift-off search for one flat.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Liftoff {
    pub length_m: f64,
    /// Lowest speed with a zero-load interval, m/s; `None` if none up to the maximum.
    pub critical_m_s: Option<f64>,
    /// Speed resolution of the answer, m/s.
    pub resolution_m_s: f64,
}

/// The lowest speed in [v_lo, v_hi] at which the wheel loses contact within `post_s` s
/// after the flat has passed: scanned on `n_scan` speeds, then bisected to `tol_m_s`.
pub fn liftoff_speed(
    model: &Model,
    flat: &FlatSpec,
    v_lo: f64,
    v_hi: f64,
    n_scan: usize,
    tol_m_s: f64,
    post_s: f64,
    rs: &RunSettings,
    cancel: &mut dyn FnMut() -> bool,
) -> Result<Liftoff> {
    // the zero-load flag of a run stopped once settled is the full run's
    let lifts =
        |v: f64| flat_impact_settling(model, flat, v, post_s, rs).map(|s| s.has_zero_load());
    let n = n_scan.max(2);
    if lifts(v_lo)? {
        return Ok(Liftoff {
            length_m: flat.length_m,
            critical_m_s: Some(v_lo),
            resolution_m_s: 0.0,
        });
    }
    let speed = |i: usize| v_lo + (v_hi - v_lo) * i as f64 / (n - 1) as f64;
    // the scan in batches of one speed per thread; the first lifting speed in order is
    // the sequential scan's
    let th = threads().max(1);
    let mut i0 = 1;
    while i0 < n {
        let i1 = (i0 + th).min(n);
        let batch = par_map(i1 - i0, th, &|k| lifts(speed(i0 + k)), &mut |_| cancel())?;
        if let Some(k) = batch.iter().position(|l| *l) {
            let i = i0 + k;
            let (mut a, mut b) = (speed(i - 1), speed(i));
            while b - a > tol_m_s {
                if !cancel() {
                    return Err(Error::Cancelled);
                }
                let m = 0.5 * (a + b);
                if lifts(m)? {
                    b = m;
                } else {
                    a = m;
                }
            }
            return Ok(Liftoff {
                length_m: flat.length_m,
                critical_m_s: Some(0.5 * (a + b)),
                resolution_m_s: b - a,
            });
        }
        i0 = i1;
    }
    Ok(Liftoff {
        length_m: flat.length_m,
        critical_m_s: None,
        resolution_m_s: (v_hi - v_lo) / (n - 1) as f64,
    })
}

/// Where a scanned function crosses a level: each bracket [a, b] refined by bisection
/// to `tol`. `f` returns the value at a point. Returns the crossing points with the
/// direction (+1 rising through the level, −1 falling).
pub fn crossings(
    xs: &[f64],
    level: f64,
    tol: f64,
    f: &mut dyn FnMut(f64) -> Result<f64>,
    cancel: &mut dyn FnMut(f64) -> bool,
) -> Result<(Vec<(f64, i8)>, Vec<f64>)> {
    let mut vals = Vec::with_capacity(xs.len());
    for (i, &x) in xs.iter().enumerate() {
        vals.push(f(x)?);
        if !cancel(0.7 * (i + 1) as f64 / xs.len() as f64) {
            return Err(Error::Cancelled);
        }
    }
    let mut out = Vec::new();
    for i in 1..xs.len() {
        let (fa, fb) = (vals[i - 1] - level, vals[i] - level);
        if (fa < 0.0) == (fb < 0.0) {
            continue;
        }
        let dir = if fb >= 0.0 { 1 } else { -1 };
        let (mut a, mut b, mut ga) = (xs[i - 1], xs[i], fa);
        while (b - a).abs() > tol {
            let m = 0.5 * (a + b);
            let gm = f(m)? - level;
            if (gm < 0.0) == (ga < 0.0) {
                a = m;
                ga = gm;
            } else {
                b = m;
            }
        }
        out.push((0.5 * (a + b), dir));
        if !cancel(0.7 + 0.3 * i as f64 / xs.len() as f64) {
            return Err(Error::Cancelled);
        }
    }
    Ok((out, vals))
}

/// Evenly spaced values from `a` to `b` inclusive.
pub fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    if n <= 1 {
        return vec![a];
    }
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

/// Rows `0..n` dealt to `parts` workers in turn (row i to worker i mod parts), so each
/// gets short and long flats alike: equal work. No empty part (at most `n` parts).
pub fn interleave(n: usize, parts: usize) -> Vec<Vec<usize>> {
    let parts = parts.clamp(1, n.max(1));
    (0..parts)
        .map(|k| (k..n).step_by(parts).collect())
        .collect()
}

/// A grid of `rows` rows of `nx` values (row-major) put together from the parts
/// [`interleave`] dealt out: `parts[k]` holds the rows `rows[k]`, in that order. Rows
/// no part holds (or a part too short) stay NaN.
pub fn merge_rows(rows: &[Vec<usize>], parts: &[&[f64]], nx: usize) -> Vec<f64> {
    let n = rows.iter().flatten().map(|&i| i + 1).max().unwrap_or(0);
    let mut z = vec![f64::NAN; n * nx];
    for (ids, part) in rows.iter().zip(parts) {
        for (jj, &i) in ids.iter().enumerate() {
            if let Some(src) = part.get(jj * nx..(jj + 1) * nx) {
                z[i * nx..(i + 1) * nx].copy_from_slice(src);
            }
        }
    }
    z
}

#[cfg(test)]
mod tests;
