//! What a wheel impact load detector sees (Section 5, the Edgewood site): circuits that
//! each read the wheel/rail force through an influence zone, a defect whose position on
//! the circumference relative to the site is random, and so a reading that is often
//! below the true peak. `layout` describes the site, `reading` what it reads for one
//! phase of the defect, `capture` the statistics over all phases.
//!
//! Cost: the defect repeats once per revolution, so one time-domain run per speed —
//! from static equilibrium through `warmup` revolutions and one more, the last sampled
//! at n equal steps of the circumference — gives a [`reading::Revolution`] that serves
//! every phase by shifting the wheel position (x = x0 + V t). The run is the only call
//! into the time-domain core, [`wheel_rail_force`].

pub mod alarm;
pub mod capture;
pub mod layout;
pub mod reading;
pub mod validate;

use crate::error::{Error, Result};
use crate::formulas::flat::FlatShape;
use crate::impact::Model;
use crate::model::excitation::{Excitation, Source};
use crate::model::profile::Profile;
use crate::sim::RunSettings;
use crate::sweep;

pub use capture::{at_least_one, passes_for, Capture};
pub use layout::{Layout, Zone};
pub use reading::Revolution;

/// Default revolutions run before the sampled one (the response to the previous impact
/// has decayed by then: `warmup_changes_capture_under_one_percent`).
pub const DEFAULT_WARMUP: usize = 1;
/// Most warm-up revolutions.
pub const MAX_WARMUP: usize = 5;
/// Most samples of one revolution (the core keeps at most 2,000,000 history samples).
pub const MAX_SAMPLES_PER_REV: usize = 250_000;

/// A wheel defect that repeats once per revolution.
#[derive(Debug, Clone, PartialEq)]
pub enum Defect {
    /// A wheel flat (Eq 8 fresh, Eq 9 rounded): length and depth, m.
    Flat {
        shape: FlatShape,
        length_m: f64,
        depth_m: f64,
    },
    /// A measured wheel profile whose period is the circumference.
    WheelProfile(Profile),
}

impl Defect {
    /// The excitation source on a wheel of radius `radius_m` at `speed_m_s`.
    fn source(&self, radius_m: f64, speed_m_s: f64) -> Source {
        match self {
            Defect::Flat {
                shape,
                length_m,
                depth_m,
            } => Source::Flat {
                shape: *shape,
                length_m: *length_m,
                depth_m: *depth_m,
                radius_m,
                start_m: speed_m_s * sweep::FLAT_LEAD_S,
                period_m: Some(std::f64::consts::TAU * radius_m),
            },
            Defect::WheelProfile(p) => Source::Profile {
                profile: p.clone(),
                offset_m: 0.0,
            },
        }
    }
}

/// The one call into the time-domain core: the wheel/rail force of `model` under `exc`
/// sampled every `record_dt_s` from t = 0 to `t_end_s` (s), N.
pub fn wheel_rail_force(
    model: &Model,
    exc: &Excitation,
    t_end_s: f64,
    record_dt_s: f64,
    rs: &RunSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Vec<f64>> {
    let rs = RunSettings {
        record: true,
        keep_history: true,
        record_dt: record_dt_s,
        ..*rs
    };
    let (_, hist) = model.run(exc, t_end_s, None, &rs, progress)?;
    hist.map(|h| h.wheel_rail_n)
        .ok_or_else(|| Error::invalid("solver", "the run kept no force history"))
}

/// One revolution of the wheel/rail force in steady running at `speed_m_s`, on a wheel
/// of radius `radius_m` (m), after `warmup` revolutions from static equilibrium. The
/// sample step is the largest C/n not above `rs.record_dt` × V (n ≤
/// [`MAX_SAMPLES_PER_REV`]), so every sample sits on the same rail grid.
pub fn revolution(
    model: &Model,
    defect: &Defect,
    radius_m: f64,
    speed_m_s: f64,
    warmup: usize,
    rs: &RunSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<Revolution> {
    let c = std::f64::consts::TAU * radius_m;
    let n = ((c / (speed_m_s * rs.record_dt)).ceil() as usize).clamp(64, MAX_SAMPLES_PER_REV);
    let dt = c / (n as f64 * speed_m_s);
    let exc = Excitation::new(speed_m_s, vec![defect.source(radius_m, speed_m_s)]);
    let revs = warmup.min(MAX_WARMUP) + 1;
    // two samples beyond the end so round-off in the sample clock never drops the last
    let t_end = revs as f64 * c / speed_m_s + 2.0 * dt;
    let f = wheel_rail_force(model, &exc, t_end, dt, rs, progress)?;
    let start = (revs - 1) * n;
    if f.len() < start + n {
        return Err(Error::invalid(
            "speed",
            format!(
                "the run recorded {} force samples, {} are needed: lower the speed range or raise solver.record_dt",
                f.len(),
                start + n
            ),
        ));
    }
    Revolution::new(f[start..start + n].to_vec(), c).ok_or_else(|| {
        Error::invalid(
            "solver",
            "the wheel/rail force over the revolution is not finite",
        )
    })
}

/// The capture statistics of `layout` for `defect` at `speed_m_s`: the revolution and
/// the reading at `phases` phases.
#[allow(clippy::too_many_arguments)]
pub fn analyse(
    model: &Model,
    defect: &Defect,
    radius_m: f64,
    speed_m_s: f64,
    layout: &Layout,
    phases: usize,
    warmup: usize,
    rs: &RunSettings,
    progress: &mut dyn FnMut(f64) -> bool,
) -> Result<(Revolution, Capture)> {
    let rev = revolution(model, defect, radius_m, speed_m_s, warmup, rs, progress)?;
    let cap = Capture::compute(layout, &rev, phases);
    Ok((rev, cap))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formulas::flat;
    use crate::model::four_dof::{FourDof, V_EPS_DEFAULT};
    use crate::presets;
    use crate::units::{INCH, MPH};

    fn loaded() -> Model {
        Model::Four(
            FourDof::new(
                &presets::table4_2_flat(),
                crate::model::four_dof::DefectSite::Wheel,
                V_EPS_DEFAULT,
            )
            .unwrap(),
        )
    }

    fn flat2() -> Defect {
        Defect::Flat {
            shape: FlatShape::Rounded,
            length_m: 2.0 * INCH,
            depth_m: flat::rounded_depth(2.0 * INCH, 18.0 * INCH),
        }
    }

    fn rs() -> RunSettings {
        let mut rs = RunSettings::default();
        rs.solver.rtol = sweep::SWEEP_RTOL;
        rs
    }

    fn rev_at(mph: f64, warmup: usize, rs: &RunSettings) -> Revolution {
        revolution(
            &loaded(),
            &flat2(),
            18.0 * INCH,
            mph * MPH,
            warmup,
            rs,
            &mut |_| true,
        )
        .unwrap()
    }

    fn edgewood_like(n: usize, full_in: f64) -> Layout {
        Layout::regular(n, 12.0 * INCH, 24.0 * INCH, full_in * INCH, 4.0 * INCH, "l").unwrap()
    }

    #[test]
    fn capture_rises_with_circuits_and_zone_length() {
        let r = rev_at(50.0, 1, &rs());
        let p = |l: &Layout| Capture::compute(l, &r, 2048).probability_within(0.05);
        let by_n: Vec<f64> = (1..=4).map(|n| p(&edgewood_like(n, 8.0))).collect();
        let by_len: Vec<f64> = [2.0, 4.0, 8.0, 12.0, 16.0]
            .iter()
            .map(|&l| p(&edgewood_like(4, l)))
            .collect();
        for w in by_n.windows(2).chain(by_len.windows(2)) {
            assert!(w[1] > w[0], "{by_n:?} {by_len:?}");
        }
        // each circuit adds about its full length over the circumference (8/113.1 in)
        let step = 8.0 / (36.0 * std::f64::consts::PI);
        for w in by_n.windows(2) {
            assert!((w[1] - w[0] - step).abs() < 0.01, "{by_n:?}");
        }
    }

    #[test]
    fn reading_never_exceeds_peak_times_largest_weight() {
        let r = rev_at(40.0, 1, &rs());
        let user = Layout::new(
            vec![
                Zone::from_points(&[(0.0, 0.0), (0.1, 1.5), (0.2, 0.0)], "z").unwrap(),
                Zone::from_points(&[(0.5, 0.7), (0.9, 0.7)], "z").unwrap(),
                Zone::trapezoid(1.3, 0.0, 0.0),
            ],
            "z",
        )
        .unwrap();
        for l in [Layout::edgewood(), edgewood_like(2, 16.0), user] {
            let cap = Capture::compute(&l, &r, 1024);
            let hi = cap.ratio_range().1;
            assert!(
                hi <= l.max_weight() * (1.0 + 1e-12),
                "{hi} > {}",
                l.max_weight()
            );
        }
    }

    #[test]
    fn results_do_not_depend_on_phases_beyond_the_default() {
        let r = rev_at(50.0, 1, &rs());
        let l = Layout::edgewood();
        let a = Capture::compute(&l, &r, capture::DEFAULT_PHASES);
        let b = Capture::compute(&l, &r, 4 * capture::DEFAULT_PHASES);
        for tol in [0.02, 0.05, 0.10] {
            let (pa, pb) = (a.probability_within(tol), b.probability_within(tol));
            assert!((pa / pb - 1.0).abs() < 0.01, "{tol}: {pa} vs {pb}");
            assert!(
                a.phase_error(tol) < 0.01 * pa,
                "{tol}: {}",
                a.phase_error(tol)
            );
        }
        assert!((a.expected_ratio() / b.expected_ratio() - 1.0).abs() < 0.001);
    }

    #[test]
    fn warmup_and_sample_step_change_capture_under_one_percent() {
        let l = Layout::edgewood();
        let base = Capture::compute(&l, &rev_at(50.0, 1, &rs()), 2048);
        let cold = Capture::compute(&l, &rev_at(50.0, 0, &rs()), 2048);
        let warm = Capture::compute(&l, &rev_at(50.0, 2, &rs()), 2048);
        let fine_rs = RunSettings {
            record_dt: 0.5 * rs().record_dt,
            ..rs()
        };
        let fine = Capture::compute(&l, &rev_at(50.0, 1, &fine_rs), 2048);
        let p = base.probability_within(0.05);
        for other in [&cold, &warm, &fine] {
            let q = other.probability_within(0.05);
            assert!((q / p - 1.0).abs() < 0.01, "{p} vs {q}");
            assert!((other.true_peak_n / base.true_peak_n - 1.0).abs() < 0.005);
        }
    }

    #[test]
    fn revolution_mean_is_the_static_load_and_peak_the_single_impact() {
        // the wheelset's momentum returns every revolution, so the mean wheel/rail force
        // is the static load (a check of the sampling and of the shift-per-phase)
        let m = loaded();
        let r = rev_at(50.0, 1, &rs());
        assert!(
            (r.mean() / m.fst() - 1.0).abs() < 1e-3,
            "{} vs {}",
            r.mean(),
            m.fst()
        );
        let spec = sweep::FlatSpec {
            shape: FlatShape::Rounded,
            length_m: 2.0 * INCH,
            radius_m: 18.0 * INCH,
        };
        let single = sweep::flat_impact(&m, &spec, 50.0 * MPH, sweep::FLAT_POST_S, &rs()).unwrap();
        assert!((r.peak() / single.peak_fwz_n - 1.0).abs() < 0.005);
    }
}
