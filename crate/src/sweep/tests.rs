//! The sweeps' tests: thread order, errors and cancel, the caller's budget in every
//! thread, the early stop, and the worker split of the page.

use super::*;
use crate::model::four_dof::{DefectSite, FourDof, V_EPS_DEFAULT};
use crate::units::{INCH, MPH};

#[test]
fn par_map_keeps_order_and_returns_the_first_error_in_order() {
    let f = |i: usize| -> Result<usize> {
        if i == 37 || i == 80 {
            Err(Error::invalid("x", format!("item {i}")))
        } else {
            Ok(i * i)
        }
    };
    for th in [1, 2, 3] {
        let ok = par_map(30, th, &|i| Ok(i * i), &mut |_| true).unwrap();
        assert_eq!(ok, (0..30).map(|i| i * i).collect::<Vec<_>>());
        let e = par_map(100, th, &f, &mut |_| true).unwrap_err();
        assert!(e.to_string().contains("item 37"), "{th} threads: {e}");
        let c = par_map(100, th, &|i| Ok(i), &mut |p| p < 0.2).unwrap_err();
        assert!(matches!(c, Error::Cancelled));
    }
}

#[test]
fn par_map_runs_every_item_under_the_callers_budget() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    fn clock() -> f64 {
        0.0
    }
    let b = crate::budget::Budget::start(clock, 3600.0, "a test").unwrap();
    let seen = AtomicUsize::new(0);
    let f = |i: usize| -> Result<usize> {
        if crate::budget::active().is_some() {
            seen.fetch_add(1, Ordering::Relaxed);
        }
        // long enough that the other threads take items too
        std::thread::sleep(std::time::Duration::from_millis(5));
        Ok(i)
    };
    let out = crate::budget::run_within(Some(b), || par_map(16, 4, &f, &mut |_| true)).unwrap();
    assert_eq!(out, (0..16).collect::<Vec<_>>());
    assert_eq!(
        seen.load(Ordering::Relaxed),
        16,
        "items run without the budget"
    );
}

#[test]
fn the_callers_budget_reaches_every_thread_of_a_sweep() {
    use std::sync::atomic::{AtomicU64, Ordering};
    // a clock shared by the threads that advances 1 ms per reading
    static TICKS: AtomicU64 = AtomicU64::new(0);
    fn clock() -> f64 {
        TICKS.fetch_add(1, Ordering::Relaxed) as f64 * 1e-3
    }
    let t = crate::presets::table4_2_flat();
    let m = Model::Four(FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT).unwrap());
    let rs = RunSettings::default();
    let lengths = linspace(0.5 * INCH, 4.0 * INCH, 8);
    let speeds = linspace(5.0 * MPH, 100.0 * MPH, 8);
    for threads in [1, 2] {
        let b = crate::budget::Budget::start(clock, 0.05, "a test").unwrap();
        let r = crate::budget::run_within(Some(b), || {
            flat_grid_with(
                &m,
                FlatShape::Rounded,
                t.rwhl,
                &lengths,
                &speeds,
                FLAT_POST_S,
                &rs,
                GridOptions {
                    threads,
                    early_stop: false,
                },
                &mut |_| true,
            )
        });
        assert!(
            matches!(r, Err(Error::TimeBudget { seconds, .. }) if seconds == 0.05),
            "{threads} thread(s): {:?}",
            r.err()
        );
    }
}

#[test]
fn grid_cells_do_not_depend_on_threads_or_the_early_stop() {
    let t = crate::presets::table4_2_flat();
    let m = Model::Four(FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT).unwrap());
    let mut rs = RunSettings::default();
    rs.solver.rtol = SWEEP_RTOL;
    let lengths = linspace(0.5 * INCH, 4.0 * INCH, 6);
    let speeds = linspace(5.0 * MPH, 100.0 * MPH, 7);
    let grid = |threads, early_stop| {
        flat_grid_with(
            &m,
            FlatShape::Rounded,
            t.rwhl,
            &lengths,
            &speeds,
            FLAT_POST_S,
            &rs,
            GridOptions {
                threads,
                early_stop,
            },
            &mut |_| true,
        )
        .unwrap()
    };
    let full = grid(1, false);
    assert_eq!(full.len(), 42);
    // both outcomes occur, so the zero-load flag is really compared
    assert!(full.iter().any(|c| c.zero_load) && full.iter().any(|c| !c.zero_load));
    for (threads, early) in [(1, true), (2, true), (3, false)] {
        assert_eq!(
            grid(threads, early),
            full,
            "{threads} threads, early stop {early}"
        );
    }
    let m7 = Model::Seven(
        crate::model::seven_dof::SevenDof::new(
            &crate::presets::freight_on_concrete(),
            V_EPS_DEFAULT,
        )
        .unwrap(),
    );
    let g7 = |early_stop| {
        flat_grid_with(
            &m7,
            FlatShape::Rounded,
            t.rwhl,
            &lengths[..3],
            &speeds,
            FLAT_POST_S,
            &rs,
            GridOptions {
                threads: 2,
                early_stop,
            },
            &mut |_| true,
        )
        .unwrap()
    };
    assert_eq!(g7(true), g7(false), "7-DOF");
    // the early stop does shorten the runs
    let spec = FlatSpec {
        shape: FlatShape::Rounded,
        length_m: 2.0 * INCH,
        radius_m: t.rwhl,
    };
    let a = flat_impact(&m, &spec, 30.0 * MPH, FLAT_POST_S, &rs).unwrap();
    let b = flat_impact_settling(&m, &spec, 30.0 * MPH, FLAT_POST_S, &rs).unwrap();
    assert!(b.t_end_s < a.t_end_s, "{} vs {}", b.t_end_s, a.t_end_s);
    assert_eq!(a.peak_fwz_n, b.peak_fwz_n);
}

#[test]
fn the_early_stop_applies_where_the_impact_adds_under_two_percent() {
    // a bound of 98 % of the peak, below the static force, could never be met there
    let t = crate::presets::table4_2_flat();
    let m = Model::Four(FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT).unwrap());
    let mut rs = RunSettings::default();
    rs.solver.rtol = SWEEP_RTOL;
    let spec = FlatSpec {
        shape: FlatShape::Rounded,
        length_m: 0.5 * INCH,
        radius_m: t.rwhl,
    };
    let a = flat_impact(&m, &spec, 5.0 * MPH, FLAT_POST_S, &rs).unwrap();
    let b = flat_impact_settling(&m, &spec, 5.0 * MPH, FLAT_POST_S, &rs).unwrap();
    let fst = t.fst;
    assert!(a.peak_fwz_n < fst / 0.98, "{} vs {fst}", a.peak_fwz_n);
    assert!(b.t_end_s < a.t_end_s, "{} vs {}", b.t_end_s, a.t_end_s);
    assert_eq!((a.peak_fwz_n, a.peak_ftr_n), (b.peak_fwz_n, b.peak_ftr_n));
}

#[test]
fn interleaved_parts_merge_back_to_the_grid() {
    let (n, nx) = (7, 3);
    let grid: Vec<f64> = (0..n * nx).map(|v| v as f64).collect();
    for parts in 1..=9 {
        let rows = interleave(n, parts);
        assert_eq!(rows.len(), parts.min(n));
        assert!(rows.iter().all(|r| !r.is_empty()));
        let mut all: Vec<usize> = rows.iter().flatten().copied().collect();
        all.sort_unstable();
        assert_eq!(all, (0..n).collect::<Vec<_>>());
        let split: Vec<Vec<f64>> = rows
            .iter()
            .map(|ids| {
                ids.iter()
                    .flat_map(|&i| grid[i * nx..(i + 1) * nx].to_vec())
                    .collect()
            })
            .collect();
        let refs: Vec<&[f64]> = split.iter().map(Vec::as_slice).collect();
        assert_eq!(merge_rows(&rows, &refs, nx), grid, "{parts} parts");
    }
    assert_eq!(interleave(0, 4), vec![Vec::<usize>::new()]);
}

#[test]
fn a_short_part_leaves_its_rows_unset() {
    let rows = interleave(2, 2);
    let z = merge_rows(&rows, &[&[1.0, 2.0], &[]], 2);
    assert_eq!(&z[..2], &[1.0, 2.0]);
    assert!(z[2].is_nan() && z[3].is_nan());
}

/// A run of peaks only (`RunSettings::energy_account` off: a sweep's cells, the searches)
/// runs a lumped model's motion alone (`Impact::peaks_only`, `Impact7::peaks_only`): the
/// same steps, peaks, minima, zero-load intervals and history to the bit as the run with
/// the quadratures, only the energy account missing.
#[test]
fn a_run_without_the_energy_account_is_the_same_run_to_the_bit() {
    let t = crate::presets::table4_2_flat();
    let models = [
        Model::Four(FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT).unwrap()),
        Model::Seven(
            crate::model::seven_dof::SevenDof::new(
                &crate::presets::freight_on_concrete(),
                V_EPS_DEFAULT,
            )
            .unwrap(),
        ),
    ];
    let mut airborne = 0;
    for (len_in, mph) in [(1.0, 20.0), (2.0, 40.0), (3.0, 70.0), (0.5, 100.0)] {
        let spec = FlatSpec {
            shape: FlatShape::Rounded,
            length_m: len_in * INCH,
            radius_m: t.rwhl,
        };
        let v = mph * MPH;
        let exc = spec.excitation(v);
        let dur = spec.duration(v, FLAT_POST_S);
        for m in &models {
            let run = |energy_account| {
                let rs = RunSettings {
                    keep_history: true,
                    energy_account,
                    ..RunSettings::default()
                };
                m.run(&exc, dur, None, &rs, &mut |_| true).unwrap()
            };
            let (name, (with, with_h), (without, without_h)) = (m.name(), run(true), run(false));
            assert!(with.energy.is_some() && without.energy.is_none(), "{name}");
            assert!(with.stats.accepted > 50, "{name}: {:?}", with.stats);
            airborne += with.has_zero_load() as usize;
            let case = format!("{name} {len_in} in {mph} mph");
            assert_eq!(
                Summary {
                    energy: None,
                    ..with
                },
                without,
                "{case}"
            );
            let (a, b) = (with_h.unwrap(), without_h.unwrap());
            assert!(a.t.len() > 100, "{case}: {} samples", a.t.len());
            assert!(a == b, "{case}: the histories differ");
        }
    }
    assert!(
        airborne > 0,
        "no run lost contact: the zero-load intervals went untested"
    );
}
