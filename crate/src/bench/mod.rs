//! `railimpact bench`: speed figures, printed and never asserted (timed tests flake).
//! Native only (std::time::Instant is not available on wasm32-unknown-unknown; the
//! browser benchmark times the same core from JavaScript).
//!
//! Single-thread figures are given twice: wall time, and the thread's own CPU time
//! (Linux `/proc/thread-self/schedstat`), which other work on the machine does not
//! inflate; the targets are judged on the CPU time when it is available. The load
//! average and the core count are printed with them.

pub mod detector;

use std::time::Instant;

use serde_json::{json, Value};

use crate::error::Result;
use crate::formulas::flat::FlatShape;
use crate::impact::BeamModel;
use crate::impact::Model;
use crate::model::beam::supports::{N_BAYS_DEFAULT, TIE_SPACING_DEFAULT};
use crate::model::beam::BeamSettings;
use crate::model::four_dof::{DefectSite, FourDof, Table42, V_EPS_DEFAULT};
use crate::presets;
use crate::sim::RunSettings;
use crate::sweep::{self, FlatSpec, GridCell, GridOptions};
use crate::units::{INCH, MPH};

/// This thread's CPU time, s (`None` where the kernel does not say).
pub fn thread_cpu_s() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Wall and CPU time of `f`, s (CPU: this thread's; wall when unknown).
fn timed<T>(f: impl FnOnce() -> Result<T>) -> Result<(T, f64, f64)> {
    let c0 = thread_cpu_s();
    let t0 = Instant::now();
    let r = f()?;
    let wall = t0.elapsed().as_secs_f64();
    let cpu = match (c0, thread_cpu_s()) {
        (Some(a), Some(b)) => b - a,
        _ => wall,
    };
    Ok((r, wall, cpu))
}

/// One figure against its target.
#[derive(Debug, Clone)]
pub struct Target {
    pub name: String,
    pub figure: f64,
    pub unit: &'static str,
    /// The figure must be at most (`at_most`) or at least this.
    pub target: f64,
    pub at_most: bool,
}

impl Target {
    pub fn pass(&self) -> bool {
        if self.at_most {
            self.figure <= self.target
        } else {
            self.figure >= self.target
        }
    }
}

/// The figures.
#[derive(Debug, Clone)]
pub struct Report {
    pub single_flat_impact_s: f64,
    pub joint_passage_s: f64,
    pub sweep_n: usize,
    /// 4-DOF sweep, one thread, wall and CPU, s.
    pub sweep_s: f64,
    pub sweep_cpu_s: f64,
    pub sweep_cells_per_s: f64,
    /// The same without the early stop (full 20 ms post-window), CPU s.
    pub sweep_full_window_cpu_s: f64,
    /// Cells whose peaks or zero-load flag differ with and without the early stop, on
    /// one thread and on all, or between the timed repetitions, 4-DOF and 7-DOF (must
    /// be 0).
    pub early_stop_changed_cells: usize,
    /// The same sweep on every core: threads, wall s, speed-up over 1 thread (wall).
    pub threads: usize,
    pub sweep_threads_s: f64,
    pub thread_speedup: f64,
    /// The largest relative error of a cell's wheel/rail peak against the reference run
    /// at `reference_rtol`, over `sampled_cells` cells (every cell of the grid).
    pub sweep_max_rel_error: f64,
    pub sweep_rtol: f64,
    pub reference_rtol: f64,
    pub sampled_cells: usize,
    /// The same grid with the 7-DOF model (freight car on concrete ties), wall and CPU s.
    pub sweep_7dof_s: f64,
    pub sweep_7dof_cpu_s: f64,
    pub sweep_7dof_full_window_cpu_s: f64,
    /// The beam model: one 20 ms flat impact (wall, CPU s), a 20 × 20 sweep (wall s,
    /// every core).
    pub beam_flat_impact_s: f64,
    pub beam_flat_impact_cpu_s: f64,
    pub beam_sweep_20x20_s: f64,
    pub load_average: f64,
    pub cores: usize,
}

impl Report {
    /// Every target of issue 15 (and the beam's of issue 13) with its figure.
    pub fn targets(&self) -> Vec<Target> {
        let t = |name: &str, figure: f64, unit, target, at_most| Target {
            name: name.into(),
            figure,
            unit,
            target,
            at_most,
        };
        let n = self.sweep_n;
        let mut v = vec![
            t(
                &format!("4-DOF {n}x{n} sweep, 1 thread (CPU)"),
                self.sweep_cpu_s,
                "s",
                0.30 * (n * n) as f64 / 1e4,
                true,
            ),
            t(
                "its max rel. error vs the tight reference",
                self.sweep_max_rel_error,
                "",
                0.005,
                true,
            ),
            t(
                &format!("7-DOF {n}x{n} sweep, 1 thread (CPU)"),
                self.sweep_7dof_cpu_s,
                "s",
                0.8 * (n * n) as f64 / 1e4,
                true,
            ),
            t(
                "cells changed by the early stop",
                self.early_stop_changed_cells as f64,
                "",
                0.0,
                true,
            ),
            t(
                "beam model, one 20 ms flat impact (CPU)",
                self.beam_flat_impact_cpu_s,
                "s",
                0.030,
                true,
            ),
        ];
        if self.threads >= 2 {
            v.push(t(
                &format!("speed-up on {} threads (wall)", self.threads),
                self.thread_speedup,
                "x",
                0.9 * self.threads.min(2) as f64,
                false,
            ));
        }
        v
    }

    pub fn to_json(&self) -> Value {
        let n = self.sweep_n;
        let targets: Vec<Value> = self
            .targets()
            .iter()
            .map(|t| {
                json!({
                    "name": t.name, "figure": t.figure, "unit": t.unit, "target": t.target,
                    "at_most": t.at_most, "pass": t.pass(),
                })
            })
            .collect();
        json!({
            "single_flat_impact_s": self.single_flat_impact_s,
            "joint_passage_s": self.joint_passage_s,
            format!("sweep_{n}x{n}_s"): self.sweep_s,
            format!("sweep_{n}x{n}_cpu_s"): self.sweep_cpu_s,
            format!("sweep_{n}x{n}_full_window_cpu_s"): self.sweep_full_window_cpu_s,
            "early_stop_changed_cells": self.early_stop_changed_cells,
            "sweep_cells_per_s": self.sweep_cells_per_s,
            "sweep_max_rel_error": self.sweep_max_rel_error,
            "sweep_rtol": self.sweep_rtol,
            "reference_rtol": self.reference_rtol,
            "sampled_cells": self.sampled_cells,
            format!("sweep_{n}x{n}_7dof_s"): self.sweep_7dof_s,
            format!("sweep_{n}x{n}_7dof_cpu_s"): self.sweep_7dof_cpu_s,
            format!("sweep_{n}x{n}_7dof_full_window_cpu_s"): self.sweep_7dof_full_window_cpu_s,
            "threads": self.threads,
            format!("sweep_{n}x{n}_threads_s"): self.sweep_threads_s,
            "thread_speedup": self.thread_speedup,
            "beam": {
                "model": "beam",
                "flat_impact_s": self.beam_flat_impact_s,
                "flat_impact_cpu_s": self.beam_flat_impact_cpu_s,
                "sweep_20x20_s": self.beam_sweep_20x20_s,
            },
            "load_average": self.load_average,
            "cores": self.cores,
            "targets": targets,
        })
    }

    pub fn to_text(&self) -> String {
        let n = self.sweep_n;
        let mut s = format!(
            "machine: {} cores, load average {:.2} (CPU times are this thread's own)\n\
             single 20 ms flat impact (2 in rounded, loaded, 30 mph): {:.1} µs\n\
             Joint No. 50 passage at 65 mph: {:.2} ms\n\
             {n}x{n} flat sweep (0.5-4 in x 5-100 mph, loaded, 1 thread, rtol {:e}; best of {TIMING_REPS}): {:.3} s wall, {:.3} s CPU, {:.0} cells/s\n\
             the same without the early stop (20 ms post-window run out): {:.3} s CPU; cells changed by the early stop: {}\n\
             the same on {} threads (best of {TIMING_REPS}, alternated with the 1-thread runs): {:.3} s wall, {:.2}x over 1 thread\n\
             max relative error of the peak vs rtol {:e} on {} cells (all): {:.2e}\n\
             the same sweep with the 7-DOF model (freight car on concrete ties; best of {TIMING_REPS}): {:.3} s wall, {:.3} s CPU ({:.3} s CPU without the early stop)\n\
             beam model: one 20 ms flat impact {:.1} ms wall, {:.1} ms CPU; 20x20 sweep on {} threads {:.2} s\n",
            self.cores,
            self.load_average,
            self.single_flat_impact_s * 1e6,
            self.joint_passage_s * 1e3,
            self.sweep_rtol,
            self.sweep_s,
            self.sweep_cpu_s,
            self.sweep_cells_per_s,
            self.sweep_full_window_cpu_s,
            self.early_stop_changed_cells,
            self.threads,
            self.sweep_threads_s,
            self.thread_speedup,
            self.reference_rtol,
            self.sampled_cells,
            self.sweep_max_rel_error,
            self.sweep_7dof_s,
            self.sweep_7dof_cpu_s,
            self.sweep_7dof_full_window_cpu_s,
            self.beam_flat_impact_s * 1e3,
            self.beam_flat_impact_cpu_s * 1e3,
            self.threads,
            self.beam_sweep_20x20_s,
        );
        for t in self.targets() {
            s += &format!(
                "{} {}: {:.4} {} (target {} {} {})\n",
                if t.pass() { "PASS" } else { "MISS" },
                t.name,
                t.figure,
                t.unit,
                if t.at_most { "<=" } else { ">=" },
                t.target,
                t.unit
            );
        }
        s
    }
}

fn load_average() -> f64 {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse().ok())
        .unwrap_or(f64::NAN)
}

/// Runs the benchmark; `quick` uses a 20 × 20 grid.
pub fn run(quick: bool) -> Result<Report> {
    let t = presets::table4_2_flat();
    let m = FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT).map(Model::Four)?;
    let mut rs = RunSettings::default();
    rs.solver.rtol = crate::sweep::SWEEP_RTOL;
    let spec = FlatSpec {
        shape: FlatShape::Rounded,
        length_m: 2.0 * INCH,
        radius_m: t.rwhl,
    };
    let (single, joint) = single_runs(&m, &spec, &rs)?;
    let n = if quick { 20 } else { 100 };
    let grid = Grid::new(n, t.rwhl, rs);
    let four = grid.figures(&m, true)?;
    let max_err = grid.max_rel_error(&m, &four.cells)?;
    let m7 = Model::Seven(crate::model::seven_dof::SevenDof::new(
        &crate::presets::freight_on_concrete(),
        V_EPS_DEFAULT,
    )?);
    let seven = grid.figures(&m7, false)?;
    let beam = beam_figures(&t, &spec, &rs)?;
    Ok(Report {
        sweep_7dof_s: seven.wall_s,
        sweep_7dof_cpu_s: seven.cpu_s,
        sweep_7dof_full_window_cpu_s: seven.full_window_cpu_s,
        single_flat_impact_s: single,
        joint_passage_s: joint,
        sweep_n: n,
        sweep_s: four.wall_s,
        sweep_cpu_s: four.cpu_s,
        sweep_cells_per_s: (n * n) as f64 / four.wall_s,
        sweep_full_window_cpu_s: four.full_window_cpu_s,
        early_stop_changed_cells: four.changed + seven.changed,
        threads: four.threads,
        sweep_threads_s: four.threads_s,
        thread_speedup: four.wall_s / four.threads_s,
        sweep_max_rel_error: max_err,
        sweep_rtol: rs.solver.rtol,
        reference_rtol: REFERENCE_RTOL,
        sampled_cells: four.cells.len(),
        beam_flat_impact_s: beam.0,
        beam_flat_impact_cpu_s: beam.1,
        beam_sweep_20x20_s: beam.2,
        load_average: load_average(),
        cores: std::thread::available_parallelism().map_or(1, |n| n.get()),
    })
}

/// One flat impact (2 in rounded, 30 mph) and one Joint No. 50 passage at 65 mph, each
/// repeated for a stable figure: wall s per run.
fn single_runs(m: &Model, spec: &FlatSpec, rs: &RunSettings) -> Result<(f64, f64)> {
    let reps = 200;
    let t0 = Instant::now();
    for _ in 0..reps {
        sweep::flat_impact(m, spec, 30.0 * MPH, sweep::FLAT_POST_S, rs)?;
    }
    let single = t0.elapsed().as_secs_f64() / reps as f64;
    let mj = FourDof::new(
        &presets::table4_2_joint(),
        DefectSite::RailJoint,
        V_EPS_DEFAULT,
    )
    .map(Model::Four)?;
    let t0 = Instant::now();
    let jr = RunSettings::default();
    for _ in 0..10 {
        sweep::joint_passage(&mj, &presets::joint50(), 65.0 * MPH, &jr)?;
    }
    Ok((single, t0.elapsed().as_secs_f64() / 10.0))
}

/// The flat lengths and the speeds of the bench's sweeps, `n` of each: 0.5-4 in and
/// 5-100 mph, m and m/s.
pub fn sweep_axes(n: usize) -> (Vec<f64>, Vec<f64>) {
    (
        sweep::linspace(0.5 * INCH, 4.0 * INCH, n),
        sweep::linspace(5.0 * MPH, 100.0 * MPH, n),
    )
}

/// The tolerance of the reference grid the sweep's error is measured against.
pub const REFERENCE_RTOL: f64 = 1e-10;

/// The grid of rounded flats `lengths` × `speeds` (wheel radius `radius_m`, m) run at
/// [`REFERENCE_RTOL`] to the end of its window on every core: what the sweep's error is
/// measured against.
pub fn reference_grid(
    m: &Model,
    lengths: &[f64],
    speeds: &[f64],
    radius_m: f64,
) -> Result<Vec<GridCell>> {
    let mut tight = RunSettings::default();
    tight.solver.rtol = REFERENCE_RTOL;
    sweep::flat_grid_with(
        m,
        FlatShape::Rounded,
        radius_m,
        lengths,
        speeds,
        sweep::FLAT_POST_S,
        &tight,
        GridOptions {
            threads: sweep::threads(),
            early_stop: false,
        },
        &mut |_| true,
    )
}

/// Each cell's relative error of its wheel/rail peak against the same cell of the
/// [`reference_grid`], in order. Every cell, not a sample: the worst cells are few (short
/// flats at speed, re-impacts after a lift-off) and a sample of 64 missed them (0.17 %
/// there, 0.58 % over all cells before the peak refinement at step ends).
pub fn peak_errors(cells: &[GridCell], reference: &[GridCell]) -> Vec<f64> {
    cells
        .iter()
        .zip(reference)
        .map(|(c, r)| (c.peak_fwz_n / r.peak_fwz_n - 1.0).abs())
        .collect()
}

/// The flat length × speed grid of the sweep figures (rounded flats).
struct Grid {
    lengths: Vec<f64>,
    speeds: Vec<f64>,
    radius_m: f64,
    rs: RunSettings,
}

/// The timings of one model's sweep.
struct SweepFigures {
    cells: Vec<GridCell>,
    wall_s: f64,
    cpu_s: f64,
    full_window_cpu_s: f64,
    /// Cells that differ without the early stop (and, when timed, on every core).
    changed: usize,
    threads: usize,
    threads_s: f64,
}

impl Grid {
    /// The bench's `n` × `n` grid ([`sweep_axes`]) on a wheel of `radius_m`, run with `rs`.
    fn new(n: usize, radius_m: f64, rs: RunSettings) -> Grid {
        let (lengths, speeds) = sweep_axes(n);
        Grid {
            lengths,
            speeds,
            radius_m,
            rs,
        }
    }

    fn run(
        &self,
        model: &Model,
        lengths: &[f64],
        speeds: &[f64],
        opt: GridOptions,
    ) -> Result<Vec<GridCell>> {
        sweep::flat_grid_with(
            model,
            FlatShape::Rounded,
            self.radius_m,
            lengths,
            speeds,
            sweep::FLAT_POST_S,
            &self.rs,
            opt,
            &mut |_| true,
        )
    }

    /// The sweep on one thread with and without the early stop and, with `threads`, on
    /// every core; the cells that differ between them. The one-thread and the threaded
    /// runs are timed [`TIMING_REPS`] times, alternately, and the best of each is kept:
    /// this host's other load (a VM's neighbours) only ever adds time, and both figures of
    /// the speed-up see the same conditions. Every repetition's cells are compared too.
    fn figures(&self, model: &Model, threads: bool) -> Result<SweepFigures> {
        let (l, v) = (&self.lengths, &self.speeds);
        let one = GridOptions {
            threads: 1,
            early_stop: true,
        };
        let full_opt = GridOptions {
            early_stop: false,
            ..one
        };
        let all = GridOptions {
            threads: sweep::threads(),
            ..one
        };
        let (cells, mut wall_s, mut cpu_s) = timed(|| self.run(model, l, v, one))?;
        let (full, _, full_window_cpu_s) = timed(|| self.run(model, l, v, full_opt))?;
        let mut changed = changed_cells(&cells, &full);
        let n_threads = if threads { all.threads } else { 1 };
        let mut threads_s = f64::INFINITY;
        for rep in 0..TIMING_REPS {
            if rep > 0 {
                let (again, w, c) = timed(|| self.run(model, l, v, one))?;
                changed += changed_cells(&cells, &again);
                wall_s = wall_s.min(w);
                cpu_s = cpu_s.min(c);
            }
            if threads {
                let (par, s, _) = timed(|| self.run(model, l, v, all))?;
                changed += changed_cells(&cells, &par);
                threads_s = threads_s.min(s);
            }
        }
        if !threads {
            threads_s = wall_s;
        }
        Ok(SweepFigures {
            cells,
            wall_s,
            cpu_s,
            full_window_cpu_s,
            changed,
            threads: n_threads,
            threads_s,
        })
    }

    /// The largest relative error of the wheel/rail peak of every one of `cells`
    /// against the [`reference_grid`].
    fn max_rel_error(&self, m: &Model, cells: &[GridCell]) -> Result<f64> {
        let reference = reference_grid(m, &self.lengths, &self.speeds, self.radius_m)?;
        Ok(peak_errors(cells, &reference)
            .into_iter()
            .fold(0.0, f64::max))
    }
}

/// How often each sweep's one-thread and threaded times are taken (the best is kept).
pub const TIMING_REPS: usize = 3;

/// Cells whose peaks or zero-load flag differ (bit for bit).
fn changed_cells(a: &[GridCell], b: &[GridCell]) -> usize {
    let same = |a: &GridCell, b: &GridCell| {
        a.peak_fwz_n.to_bits() == b.peak_fwz_n.to_bits()
            && a.peak_ftr_n.to_bits() == b.peak_ftr_n.to_bits()
            && a.zero_load == b.zero_load
    };
    a.iter().zip(b).filter(|(a, b)| !same(a, b)).count()
}

/// The beam model (issue 13): one 20 ms flat impact (mean of a batch of 50, best of 3
/// batches; wall and CPU s) and a 20 × 20 sweep on every core (wall s).
fn beam_figures(t: &Table42, spec: &FlatSpec, rs: &RunSettings) -> Result<(f64, f64, f64)> {
    let bs = BeamSettings::default();
    let mb = Model::Beam(Box::new(BeamModel::new(
        t,
        TIE_SPACING_DEFAULT,
        N_BAYS_DEFAULT,
        bs.mode_cutoff_hz,
        bs.dt_s,
    )?));
    let beam_rs = RunSettings {
        record: false,
        ..*rs
    };
    let exc = spec.excitation(30.0 * MPH);
    // The thread's CPU clock advances in scheduler ticks (~4 ms), longer than one impact
    // (~1.5 ms): time a batch and divide, best of 3 batches.
    const BATCH: usize = 50;
    let mut best = (f64::INFINITY, f64::INFINITY);
    for _ in 0..3 {
        let (_, w, c) = timed(|| {
            for _ in 0..BATCH {
                mb.run(&exc, 20e-3, None, &beam_rs, &mut |_| true)?;
            }
            Ok(())
        })?;
        let n = BATCH as f64;
        best = (best.0.min(w / n), best.1.min(c / n));
    }
    let grid = Grid::new(20, t.rwhl, *rs);
    let all = GridOptions {
        threads: sweep::threads(),
        early_stop: true,
    };
    let (_, beam_sweep_s, _) = timed(|| grid.run(&mb, &grid.lengths, &grid.speeds, all))?;
    Ok((best.0, best.1, beam_sweep_s))
}
