//! The wall-clock budget of a run. The caller sets it — the CLI's `--time-budget`
//! (default [`CLI_DEFAULT_S`]), the page's per-run budget — and passes the clock in:
//! the core has no clock of its own (wasm has no `Instant`; the wasm adapter passes
//! `Date.now`, the CLI `std::time::Instant`, tests a fake clock that advances).
//!
//! [`run_within`] makes a budget the active one while a scenario runs (one per
//! thread: a run is single-threaded, on the page one per worker). It is checked at
//! every progress report, so between the cells and runs of every sweep and search, and
//! at the start of every time-domain run ([`crate::impact::Model::run`] and a sweep's
//! settling cell, on whichever thread it runs, also check it inside each run at its
//! progress reports). Exceeding it ends the run with
//! [`Error::TimeBudget`], which names the budget and what to change.

use std::cell::Cell;

use crate::error::{Error, Result};

/// The CLI's budget when `--time-budget` is not given, s.
pub const CLI_DEFAULT_S: f64 = 60.0;
/// Largest budget a caller may set, s (a day).
pub const MAX_S: f64 = 86_400.0;

/// A wall-clock budget: `seconds` from `started_s` on the caller's clock.
#[derive(Debug, Clone, Copy)]
pub struct Budget {
    /// The caller's clock, s (any origin; only differences are used).
    pub clock: fn() -> f64,
    /// The budget, s.
    pub seconds: f64,
    /// The clock's reading when the budget started, s.
    pub started_s: f64,
    /// How the caller's user raises the budget (e.g. "--time-budget SECONDS").
    pub raise: &'static str,
}

impl Budget {
    /// A budget of `seconds` starting now on `clock`. Refuses a budget that is not
    /// positive and at most [`MAX_S`] (field `time_budget`).
    pub fn start(clock: fn() -> f64, seconds: f64, raise: &'static str) -> Result<Budget> {
        if !(seconds > 0.0 && seconds <= MAX_S) {
            return Err(Error::invalid(
                "time_budget",
                format!(
                    "the wall-clock budget must be more than 0 s and at most {MAX_S} s (a day); got {}",
                    crate::format::g(seconds)
                ),
            ));
        }
        Ok(Budget {
            clock,
            seconds,
            started_s: clock(),
            raise,
        })
    }

    /// Seconds used so far.
    pub fn elapsed_s(&self) -> f64 {
        (self.clock)() - self.started_s
    }

    /// `Err(TimeBudget)` once the budget is used up.
    pub fn check(&self) -> Result<()> {
        let used = self.elapsed_s();
        // a clock that returns NaN counts as used up: never run unbounded by mistake
        if used <= self.seconds {
            Ok(())
        } else {
            Err(Error::TimeBudget {
                seconds: self.seconds,
                elapsed_s: used,
                raise: self.raise,
            })
        }
    }
}

thread_local! {
    static ACTIVE: Cell<Option<Budget>> = const { Cell::new(None) };
    /// The error of the check that stopped the run (so a `false` from a progress
    /// callback can be reported as the budget, not as "cancelled").
    static TRIPPED: Cell<Option<(f64, f64, &'static str)>> = const { Cell::new(None) };
}

/// The budget active on this thread (to carry it into threads a run spawns).
pub fn active() -> Option<Budget> {
    ACTIVE.with(Cell::get)
}

/// Checks the active budget (none: always `Ok`).
pub fn check() -> Result<()> {
    match ACTIVE.with(Cell::get) {
        None => Ok(()),
        Some(b) => b.check().inspect_err(|e| {
            if let Error::TimeBudget {
                seconds,
                elapsed_s,
                raise,
            } = e
            {
                TRIPPED.with(|t| t.set(Some((*seconds, *elapsed_s, raise))));
            }
        }),
    }
}

/// Whether the active budget still has time left (for a progress callback).
pub fn within() -> bool {
    check().is_ok()
}

/// `Error::Cancelled` after a budget check stopped the run becomes that check's
/// [`Error::TimeBudget`]; every other result passes through.
pub fn explain<T>(r: Result<T>) -> Result<T> {
    match r {
        Err(Error::Cancelled) => match TRIPPED.with(Cell::get) {
            Some((seconds, elapsed_s, raise)) => Err(Error::TimeBudget {
                seconds,
                elapsed_s,
                raise,
            }),
            None => Err(Error::Cancelled),
        },
        other => other,
    }
}

/// A run under the active budget, as every run reads it: checked at the start (on
/// whichever thread runs it), at each progress report (`f` gets `progress` with that
/// check in front) and a `Cancelled` it caused [`explain`]ed.
pub fn guarded<T>(
    progress: &mut dyn FnMut(f64) -> bool,
    f: impl FnOnce(&mut dyn FnMut(f64) -> bool) -> Result<T>,
) -> Result<T> {
    check()?;
    explain(f(&mut |x: f64| within() && progress(x)))
}

/// Runs `f` with `budget` active (none: unbounded), then restores the budget that was
/// active before (also when `f` panics). `progress` callbacks inside see it through
/// [`within`]; the result's `Cancelled` caused by the budget is [`explain`]ed.
pub fn run_within<T>(budget: Option<Budget>, f: impl FnOnce() -> Result<T>) -> Result<T> {
    struct Restore(Option<Budget>, Option<(f64, f64, &'static str)>);
    impl Drop for Restore {
        fn drop(&mut self) {
            ACTIVE.with(|a| a.set(self.0));
            TRIPPED.with(|t| t.set(self.1));
        }
    }
    let _restore = Restore(
        ACTIVE.with(|a| a.replace(budget)),
        TRIPPED.with(|t| t.replace(None)),
    );
    explain(check().and_then(|()| f()))
}

#[cfg(test)]
mod tests {
    use super::*;

    thread_local! {
        static FAKE_NOW: Cell<f64> = const { Cell::new(0.0) };
    }
    /// A fake clock: each reading advances it by 1 s.
    fn ticking() -> f64 {
        FAKE_NOW.with(|n| {
            let t = n.get();
            n.set(t + 1.0);
            t
        })
    }

    thread_local! {
        static READINGS: Cell<u32> = const { Cell::new(0) };
    }
    /// A fake clock for whole scenarios: 0.1 s per reading, counting its readings.
    fn slow_machine() -> f64 {
        READINGS.with(|n| {
            n.set(n.get() + 1);
            0.1 * f64::from(n.get())
        })
    }

    fn doc(text: &str) -> serde_json::Value {
        crate::scenario::parse_text(text).unwrap()
    }

    const SWEEP: &str = r#"{"version": 1, "kind": "flat_sweep", "units": "us", "inputs": {
        "vehicle_track": {"preset": "table4_2_flat"}, "shape": "rounded",
        "length_min": "1 in", "length_max": "2 in", "length_count": 3,
        "speed_min": "20 mph", "speed_max": "60 mph", "speed_count": 4}}"#;

    #[test]
    fn a_sweep_stops_between_cells_with_an_error_naming_the_budget() {
        let d = doc(SWEEP);
        // unbounded and generous budgets give the same result as no budget at all
        let free = crate::scenario::run_with_progress(&d, &mut |_| true).unwrap();
        let big = Budget::start(slow_machine, 1e4, "--time-budget SECONDS").unwrap();
        let roomy = crate::scenario::run_with_budget(&d, &mut |_| true, Some(big)).unwrap();
        assert_eq!(free.to_json(), roomy.to_json());
        // 12 cells and at least two readings per cell: 0.5 s cannot be enough
        READINGS.with(|n| n.set(0));
        let mut reports = 0;
        let b = Budget::start(slow_machine, 0.5, "--time-budget SECONDS").unwrap();
        let Err(e) = crate::scenario::run_with_budget(
            &d,
            &mut |_| {
                reports += 1;
                true
            },
            Some(b),
        ) else {
            panic!("the budget did not stop the run");
        };
        let Error::TimeBudget {
            seconds, elapsed_s, ..
        } = e
        else {
            panic!("expected the budget error, got {e:?}");
        };
        assert_eq!(seconds, 0.5);
        assert!(elapsed_s > 0.5, "{elapsed_s}");
        assert!(
            reports < 12,
            "stopped part-way, after {reports} of 12 cells"
        );
        let msg = e.to_string();
        assert!(msg.contains("wall-clock budget of 0.5 s"), "{msg}");
        assert!(msg.contains("--time-budget SECONDS"), "{msg}");
        assert!(!msg.contains("cancelled"), "{msg}");
        assert_eq!(e.field(), "");
    }

    /// Every run of a sweep reads the budget, on whichever thread it runs: a cell that
    /// may stop once settled as well as a full one (a sweep's spawned threads report no
    /// progress; before this, a settling cell never read the clock there).
    #[test]
    fn every_kind_of_sweep_cell_reads_the_budget() {
        use crate::formulas::flat::FlatShape;
        use crate::model::four_dof::{DefectSite, FourDof, V_EPS_DEFAULT};
        use crate::sweep::{flat_impact, flat_impact_settling, FlatSpec, FLAT_POST_S};
        let t = crate::presets::table4_2_flat();
        let m =
            crate::impact::Model::Four(FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT).unwrap());
        let spec = FlatSpec {
            shape: FlatShape::Rounded,
            length_m: 0.05,
            radius_m: t.rwhl,
        };
        let rs = crate::sim::RunSettings::default();
        for settling in [true, false] {
            let cell = || {
                if settling {
                    flat_impact_settling(&m, &spec, 13.4, FLAT_POST_S, &rs)
                } else {
                    flat_impact(&m, &spec, 13.4, FLAT_POST_S, &rs)
                }
            };
            assert!(run_within(None, cell).is_ok());
            // the ticking clock (1 s a reading): run_within's own check at 1 s passes,
            // the cell's first at 2 s is over
            let b = Budget::start(ticking, 1.5, "x").unwrap();
            let r = run_within(Some(b), cell);
            assert!(
                matches!(r, Err(Error::TimeBudget { .. })),
                "settling {settling}: {r:?}"
            );
        }
    }

    #[test]
    fn a_single_long_run_stops_at_a_progress_report_inside_it() {
        // one impact run of 20,000+ steps: the budget is read at its start and at its
        // progress reports (every PROGRESS_EVERY steps), not only once
        let d = doc(
            r#"{"version": 1, "kind": "impact", "units": "us", "inputs": {
            "vehicle_track": {"preset": "table4_2_flat"}, "speed": "40 mph",
            "duration": "0.5 s", "solver": {"h_max": "0.01 ms"}, "excitations": [{"type": "flat", "shape": "rounded", "length": "2 in"}]}}"#,
        );
        READINGS.with(|n| n.set(0));
        // readings: the start, run_within, Model::run, the first report (0.4 s: within),
        // the second report (0.5 s: over)
        let b = Budget::start(slow_machine, 0.45, "--time-budget SECONDS").unwrap();
        let mut reports = 0;
        let Err(e) = crate::scenario::run_with_budget(
            &d,
            &mut |_| {
                reports += 1;
                true
            },
            Some(b),
        ) else {
            panic!("the budget did not stop the run");
        };
        assert!(matches!(e, Error::TimeBudget { .. }), "{e:?}");
        assert_eq!(reports, 1, "stopped at the run's second progress report");
        // a user's cancel is still a cancel, with a budget active
        let b = Budget::start(slow_machine, 1e4, "x").unwrap();
        let Err(e) = crate::scenario::run_with_budget(&d, &mut |_| false, Some(b)) else {
            panic!("a cancel did not stop the run");
        };
        assert_eq!(e, Error::Cancelled);
    }

    #[test]
    fn budget_refuses_nonsense_and_checks_the_clock() {
        assert!(Budget::start(ticking, 0.0, "x").is_err());
        assert!(Budget::start(ticking, f64::NAN, "x").is_err());
        assert!(Budget::start(ticking, 2.0 * MAX_S, "x").is_err());
        let b = Budget::start(ticking, 2.5, "x").unwrap();
        assert!(b.check().is_ok()); // 1 s
        assert!(b.check().is_ok()); // 2 s
        let e = b.check().unwrap_err(); // 3 s
        assert!(
            matches!(e, Error::TimeBudget { seconds, .. } if seconds == 2.5),
            "{e:?}"
        );
    }

    #[test]
    fn no_budget_is_unbounded_and_the_outer_one_is_restored() {
        assert!(within());
        let r: Result<()> = run_within(None, || {
            assert!(within());
            Err(Error::Cancelled)
        });
        assert_eq!(r, Err(Error::Cancelled), "a plain cancel stays a cancel");
        let b = Budget::start(ticking, 1e4, "x").unwrap();
        run_within(Some(b), || {
            run_within(None, || Ok(())).unwrap();
            assert_eq!(ACTIVE.with(Cell::get).map(|a| a.seconds), Some(b.seconds));
            Ok(())
        })
        .unwrap();
        assert!(ACTIVE.with(Cell::get).is_none());
    }
}
