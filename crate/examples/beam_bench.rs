//! The beam model's speed and convergence figures (printed, never asserted):
//! `cargo run --release -p railimpact --example beam_bench`.

use std::time::Instant;

use railimpact::bench::thread_cpu_s;
use railimpact::formulas::flat::FlatShape;
use railimpact::impact::{BeamModel, Model};
use railimpact::model::beam::supports::{N_BAYS_DEFAULT, TIE_SPACING_DEFAULT};
use railimpact::model::beam::system::{Assembled, Vehicle};
use railimpact::model::beam::{self, BeamSettings, BeamTrack};
use railimpact::model::excitation::{Excitation, Source};
use railimpact::model::four_dof::Table42;
use railimpact::presets;
use railimpact::sim::RunSettings;
use railimpact::sweep::{self, GridCell, GridOptions};
use railimpact::units::{INCH, KIP, MPH};

fn flat_case() -> (Table42, Excitation, f64) {
    // the same case as `railimpact bench`: 2 in rounded flat, loaded car, 30 mph, 20 ms
    let t = presets::table4_2_flat();
    let v = 30.0 * MPH;
    let l = 2.0 * INCH;
    let flat = sweep::FlatSpec {
        shape: FlatShape::Rounded,
        length_m: l,
        radius_m: t.rwhl,
    };
    let exc = flat.excitation(v);
    (t, exc, 20e-3)
}

fn joint_case() -> (Table42, Excitation, f64) {
    let g = presets::joint50();
    let v = 65.0 * MPH;
    let exc = Excitation::new(
        v,
        vec![Source::Joint {
            geom: g,
            start_m: 0.0,
        }],
    );
    (presets::table4_2_joint(), exc, g.gap_m() / v + 40e-3)
}

fn main() -> railimpact::Result<()> {
    let set = BeamSettings::default();
    flat_impact(&set)?;
    flat_sweep(&set)?;
    joint_convergence(&set)?;
    joint_bars(&set)?;
    receptance_table(&set)
}

/// This thread's CPU time of `f` (wall when unknown), s.
fn cpu<T>(f: impl FnOnce() -> railimpact::Result<T>) -> railimpact::Result<(T, f64)> {
    let (c0, t0) = (thread_cpu_s(), Instant::now());
    let r = f()?;
    let s = match (c0, thread_cpu_s()) {
        (Some(a), Some(b)) => b - a,
        _ => t0.elapsed().as_secs_f64(),
    };
    Ok((r, s))
}

/// One 20 ms flat impact: the run alone, and with the assembly of the model.
fn flat_impact(set: &BeamSettings) -> railimpact::Result<()> {
    let (t, exc, dur) = flat_case();
    let tr = BeamTrack::from_table42(&t, TIE_SPACING_DEFAULT, N_BAYS_DEFAULT)?;
    let m = Assembled::new(
        &tr,
        &Vehicle::from_table42(&t, false),
        set.mode_cutoff_hz,
        set.rail_damping_ratio,
    )?;
    // CPU time over 100 runs (the thread's clock advances by scheduler ticks, coarser
    // than one run), wall per run
    let mut walls = Vec::new();
    let (peak, cpu_100) = cpu(|| {
        let mut peak = 0.0;
        for _ in 0..100 {
            let t0 = Instant::now();
            peak = beam::run::run_assembled(&m, &exc, dur, set, &mut |_| true)?.peak_fwz_n;
            walls.push(t0.elapsed().as_secs_f64());
        }
        Ok(peak)
    })?;
    walls.sort_by(f64::total_cmp);
    let t0 = Instant::now();
    beam::run(&tr, &t, &exc, dur, set)?;
    let with_build = t0.elapsed().as_secs_f64();
    println!(
        "beam model, one 20 ms flat impact (2 in rounded, loaded, 30 mph; {} modes, {} supports, {} steps): {:.2} ms CPU (mean of 100), wall median {:.2} ms, {:.2} ms wall with the assembly, 1 thread; peak {:.2} kip",
        m.n_modes(),
        m.n_supports(),
        (dur / set.dt_s).ceil(),
        cpu_100 / 100.0 * 1e3,
        walls[50] * 1e3,
        with_build * 1e3,
        peak / KIP
    );
    Ok(())
}

/// The 20 × 20 flat sweep of `railimpact bench` (0.5-4 in × 5-100 mph, loaded car,
/// 20 ms after the flat): through the catalogue (one assembly shared by every cell) on
/// one thread and on every core, and each cell against a fresh `beam::run` of its own
/// (assembled per cell, as the sweep did before), which must give the same bits.
fn flat_sweep(set: &BeamSettings) -> railimpact::Result<()> {
    let t = presets::table4_2_flat();
    let model = || {
        BeamModel::new(
            &t,
            TIE_SPACING_DEFAULT,
            N_BAYS_DEFAULT,
            set.mode_cutoff_hz,
            set.dt_s,
        )
        .map(|b| Model::Beam(Box::new(b)))
    };
    let lengths = sweep::linspace(0.5 * INCH, 4.0 * INCH, 20);
    let speeds = sweep::linspace(5.0 * MPH, 100.0 * MPH, 20);
    let rs = RunSettings::default();
    let grid = |m: &Model, threads: usize| {
        let opt = GridOptions {
            threads,
            early_stop: true,
        };
        let (r, w) = (t.rwhl, sweep::FLAT_POST_S);
        sweep::flat_grid_with(
            m,
            FlatShape::Rounded,
            r,
            &lengths,
            &speeds,
            w,
            &rs,
            opt,
            &mut |_| true,
        )
    };
    let (cells, one_cpu) = cpu(|| grid(&model()?, 1))?;
    let t0 = Instant::now();
    let par = grid(&model()?, sweep::threads())?;
    let all_wall = t0.elapsed().as_secs_f64();
    let (fresh, fresh_cpu) = cpu(|| fresh_cells(&t, set, &lengths, &speeds))?;
    let same = |a: &GridCell, b: &GridCell| {
        a.peak_fwz_n.to_bits() == b.peak_fwz_n.to_bits()
            && a.peak_ftr_n.to_bits() == b.peak_ftr_n.to_bits()
            && a.zero_load == b.zero_load
    };
    let n_same = cells.iter().zip(&fresh).filter(|(a, b)| same(a, b)).count();
    let n_par = cells.iter().zip(&par).filter(|(a, b)| same(a, b)).count();
    println!(
        "beam model, 20 x 20 flat sweep: {one_cpu:.2} s CPU on 1 thread ({:.1} ms a cell), {all_wall:.2} s wall on {} threads; a fresh assembly per cell: {fresh_cpu:.2} s CPU; cells bit-identical to the fresh runs {n_same} of {}, to the threaded sweep {n_par} of {}",
        one_cpu / cells.len() as f64 * 1e3,
        sweep::threads(),
        cells.len(),
        cells.len()
    );
    Ok(())
}

/// Every cell of the sweep by `beam::run` (the model assembled for each), one thread.
fn fresh_cells(
    t: &Table42,
    set: &BeamSettings,
    lengths: &[f64],
    speeds: &[f64],
) -> railimpact::Result<Vec<GridCell>> {
    let tr = BeamTrack::from_table42(t, TIE_SPACING_DEFAULT, N_BAYS_DEFAULT)?;
    let mut out = Vec::with_capacity(lengths.len() * speeds.len());
    for &l in lengths {
        for &v in speeds {
            let spec = sweep::FlatSpec {
                shape: FlatShape::Rounded,
                length_m: l,
                radius_m: t.rwhl,
            };
            let r = beam::run(
                &tr,
                t,
                &spec.excitation(v),
                spec.duration(v, sweep::FLAT_POST_S),
                set,
            )?;
            out.push(GridCell {
                peak_fwz_n: r.peak_fwz_n,
                peak_ftr_n: r
                    .rail_seats
                    .iter()
                    .map(|s| s.peak_n)
                    .fold(f64::NEG_INFINITY, f64::max),
                zero_load: !r.zero_load.is_empty(),
            });
        }
    }
    Ok(out)
}

/// Joint No. 50 at 65 mph: the passage's time and the convergence table (halving the
/// step, doubling the modes, doubling the bays).
fn joint_convergence(set: &BeamSettings) -> railimpact::Result<()> {
    let (tj, excj, durj) = joint_case();
    let trj = BeamTrack::from_table42(&tj, TIE_SPACING_DEFAULT, N_BAYS_DEFAULT)?;
    let (r, s) = cpu(|| beam::run(&trj, &tj, &excj, durj, set))?;
    println!(
        "beam model, Joint No. 50 passage at 65 mph ({:.0} ms simulated): {:.1} ms CPU",
        durj * 1e3,
        s * 1e3
    );
    let base = r
        .joint
        .map(|j| (j.p1_n, j.p2_n, j.p1_tieplate_n))
        .unwrap_or_default();
    println!(
        "convergence, Joint No. 50 at 65 mph (P1, P2, largest rail seat in the P1 window, kip):"
    );
    println!(
        "  default (dt {:e} s, cut-off {} Hz, {} bays): {:.3} {:.3} {:.3}",
        set.dt_s,
        set.mode_cutoff_hz,
        N_BAYS_DEFAULT,
        base.0 / KIP,
        base.1 / KIP,
        base.2 / KIP
    );
    let variants: [(&str, BeamSettings, usize); 3] = [
        (
            "dt / 2",
            BeamSettings {
                dt_s: set.dt_s / 2.0,
                ..*set
            },
            N_BAYS_DEFAULT,
        ),
        (
            "2 x cut-off (2 x modes)",
            BeamSettings {
                mode_cutoff_hz: 2.0 * set.mode_cutoff_hz,
                ..*set
            },
            N_BAYS_DEFAULT,
        ),
        ("2 x bays", *set, 2 * N_BAYS_DEFAULT),
    ];
    for (what, s, nb) in variants {
        let trv = BeamTrack::from_table42(&tj, TIE_SPACING_DEFAULT, nb)?;
        let r = beam::run(&trv, &tj, &excj, durj, &s)?;
        if let Some(j) = r.joint {
            let pct = |a: f64, b: f64| (a / b - 1.0) * 100.0;
            println!(
                "  {what}: {:.3} ({:+.2} %) {:.3} ({:+.2} %) {:.3} ({:+.2} %)  [{} modes]",
                j.p1_n / KIP,
                pct(j.p1_n, base.0),
                j.p2_n / KIP,
                pct(j.p2_n, base.1),
                j.p1_tieplate_n / KIP,
                pct(j.p1_tieplate_n, base.2),
                r.n_modes
            );
        }
    }
    Ok(())
}

/// The joint's reduced bending stiffness (not a report figure: the report gives none).
fn joint_bars(set: &BeamSettings) -> railimpact::Result<()> {
    let (tj, excj, durj) = joint_case();
    let trj = BeamTrack::from_table42(&tj, TIE_SPACING_DEFAULT, N_BAYS_DEFAULT)?;
    for ratio in [0.5, 0.25] {
        let s = BeamSettings {
            joint_bar: Some(beam::joint_bar::JointBar {
                ei_ratio: ratio,
                length_m: 36.0 * INCH,
            }),
            ..*set
        };
        let r = beam::run(&trj, &tj, &excj, durj, &s)?;
        if let Some(j) = r.joint {
            println!(
                "Joint No. 50 with 36 in joint bars of EI ratio {ratio}: P1 {:.2}, P2 {:.2}, largest rail seat {:.2} kip",
                j.p1_n / KIP,
                j.p2_n / KIP,
                j.p1_tieplate_n / KIP
            );
        }
    }
    Ok(())
}

/// The receptance of the joint-column track, mid-span and above a support.
fn receptance_table(set: &BeamSettings) -> railimpact::Result<()> {
    let (tj, _, _) = joint_case();
    let trj = BeamTrack::from_table42(&tj, TIE_SPACING_DEFAULT, N_BAYS_DEFAULT)?;
    let m = Assembled::new(
        &trj,
        &Vehicle::from_table42(&tj, true),
        set.mode_cutoff_hz,
        set.rail_damping_ratio,
    )?;
    let fs = [
        50.0, 100.0, 200.0, 400.0, 700.0, 1000.0, 1420.0, 2000.0, 3000.0,
    ];
    let xs = 20.0 * TIE_SPACING_DEFAULT;
    let mid = beam::receptance(&m, xs + 0.5 * TIE_SPACING_DEFAULT, &fs)?;
    let sup = beam::receptance(&m, xs, &fs)?;
    println!(
        "receptance, joint-column track (|H| in m/N, phase in deg): f, mid-span, above a support"
    );
    for i in 0..fs.len() {
        println!(
            "  {:6.0} Hz  {:.3e} {:7.1}   {:.3e} {:7.1}",
            fs[i],
            mid[i].magnitude_m_per_n,
            mid[i].phase_rad.to_degrees(),
            sup[i].magnitude_m_per_n,
            sup[i].phase_rad.to_degrees()
        );
    }
    Ok(())
}
