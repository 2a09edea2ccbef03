//! The beam model as an entry of the model catalogue ([`crate::impact::Model::Beam`]):
//! the track built from a Table 4-2 column by the stated support rule, and the mapping
//! of a [`BeamRun`] onto the generic runner's [`Summary`] and [`History`], so that every
//! time-domain kind runs the beam model unchanged (docs/MODEL.md, "The beam model in the
//! scenario kinds"). It sits at the impact layer, above the runner whose types it fills.

use crate::error::Result;
use crate::model::beam::derived::Derived;
use crate::model::beam::run::{joint_gap_s, run_assembled, BeamRun, BeamSettings};
use crate::model::beam::supports::BeamTrack;
use crate::model::beam::system::{Assembled, Vehicle};
use crate::model::excitation::Excitation;
use crate::model::four_dof::Table42;
use crate::peaks::{pulse_width, window_min};
use crate::sim::{Energy, History, JointPeaks, RunSettings, Summary};
use crate::solver::Stats;

/// A built beam model: the vehicle of a Table 4-2 column, the track derived from it,
/// and the beam's own settings (time step, mode cut-off). The assembled model (rail
/// modes, support tables, static stiffness factor: nothing that depends on the speed) is
/// built on the first run and shared by every later run — every cell of a sweep, on
/// every thread — once for the flat suspension geometry and once for a joint's.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamModel {
    table: Table42,
    track: BeamTrack,
    settings: BeamSettings,
    /// Assembled without and with a joint (the vehicle's ρ and R_c, Table 4-1 row 6).
    assembled: [Derived<Assembled>; 2],
}

impl BeamModel {
    /// The track of `table` (the stated rule, [`BeamTrack::from_table42`]) with ties at
    /// `spacing_m` (m) over `n_bays` bays, rail modes up to `mode_cutoff_hz` (Hz), time
    /// step `dt_s` (s). Errors name fields under `beam`.
    pub fn new(
        table: &Table42,
        spacing_m: f64,
        n_bays: usize,
        mode_cutoff_hz: f64,
        dt_s: f64,
    ) -> Result<BeamModel> {
        let track = BeamTrack::from_table42(table, spacing_m, n_bays)?;
        Ok(BeamModel {
            table: *table,
            track,
            settings: BeamSettings {
                dt_s,
                mode_cutoff_hz,
                ..BeamSettings::default()
            },
            assembled: [Derived::new(), Derived::new()],
        })
    }

    /// The assembled model for an excitation with (`joint`) or without a joint.
    fn assembled(&self, joint: bool) -> Result<&Assembled> {
        self.assembled[usize::from(joint)].get_or_try(|| {
            Assembled::new(
                &self.track,
                &Vehicle::from_table42(&self.table, joint),
                self.settings.mode_cutoff_hz,
                self.settings.rail_damping_ratio,
            )
        })
    }

    /// Static wheel load, N.
    pub fn fst(&self) -> f64 {
        self.table.fst
    }

    /// One run under `exc` to `t_end_s` (s) with the runner's settings `rs` (its step
    /// budget `solver.max_steps`, P2 low-pass and history sampling `record_dt`), mapped to
    /// the runner's summary and (when `rs.keep_history`) history; also the beam's own
    /// result. The joint gap is the excitation's first joint (as the scenario readers
    /// compute it).
    pub fn run_full(
        &self,
        exc: &Excitation,
        t_end_s: f64,
        rs: &RunSettings,
        progress: &mut dyn FnMut(f64) -> bool,
    ) -> Result<(Summary, Option<History>, BeamRun)> {
        // the step history serves the pulse width, a joint's minima and the resampled
        // history; a sweep's peaks need none of them
        let set = BeamSettings {
            max_steps: rs.solver.max_steps,
            p2_lowpass_hz: rs.p2_lowpass_hz,
            keep_history: rs.record || rs.keep_history || exc.has_joint(),
            ..self.settings
        };
        let m = self.assembled(exc.has_joint())?;
        let mut r = run_assembled(m, exc, t_end_s, &set, progress)?;
        let summary = to_summary(&r, self.fst(), t_end_s, joint_gap_s(exc));
        let hist = if rs.keep_history {
            r.history
                .as_ref()
                .map(|h| resample(h, rs.record_dt.max(1e-7), t_end_s))
        } else {
            None
        };
        // the step-resolution history was needed for the pulse and the resampling only
        r.history = None;
        Ok((summary, hist, r))
    }
}

/// The runner's summary of a beam run; `fst` the static wheel load (N), `t_end_s` (s).
/// The tie-plate force is the most loaded single rail seat (what one instrumented tie
/// plate reads); the ballast force is not computed by the beam model (NaN).
fn to_summary(r: &BeamRun, fst: f64, t_end_s: f64, gap_s: Option<f64>) -> Summary {
    let (peak_ftr, t_ftr) = r
        .rail_seats
        .iter()
        .fold((f64::NEG_INFINITY, f64::NAN), |(p, t), s| {
            if s.peak_n > p {
                (s.peak_n, s.t_peak_s)
            } else {
                (p, t)
            }
        });
    let pulse_s = match &r.history {
        Some(h) => pulse_width(&h.t, &h.fwz, r.t_peak_fwz_s, fst),
        None => 0.0,
    };
    let e = &r.energy;
    Summary {
        peak_fwz_n: r.peak_fwz_n,
        t_peak_fwz_s: r.t_peak_fwz_s,
        peak_ftr_n: peak_ftr,
        t_peak_ftr_s: t_ftr,
        peak_ftt_n: f64::NAN,
        t_peak_ftt_s: f64::NAN,
        min_fwz_n: r.min_fwz_n,
        zero_load: r.zero_load.clone(),
        pulse_s,
        joint: r.joint.map(|j| {
            // the lowest wheel/rail force before and after the gap, from the step history
            let (min_before, t_min_before, min_after, t_min_after) = match (&r.history, gap_s) {
                (Some(h), Some(g)) => {
                    let (a, ta) = window_min(&h.t, &h.fwz, f64::NEG_INFINITY, g);
                    let (b, tb) = window_min(&h.t, &h.fwz, g, f64::INFINITY);
                    (a, ta, b, tb)
                }
                _ => (f64::NAN, f64::NAN, f64::NAN, f64::NAN),
            };
            JointPeaks {
                p1_n: j.p1_n,
                t_p1_s: j.t_p1_s,
                p1_tieplate_n: j.p1_tieplate_n,
                p2_n: j.p2_n,
                t_p2_s: j.t_p2_s,
                p2_raw_n: j.p2_raw_n,
                min_before_n: min_before,
                t_min_before_s: t_min_before,
                min_after_n: min_after,
                t_min_after_s: t_min_after,
            }
        }),
        energy: Some(Energy {
            vehicle_j: e.vehicle_j,
            contact_j: e.contact_j,
            pad_j: e.pad_j,
            ballast_j: e.ballast_j,
            rail_j: e.rail_j,
            work_j: e.work_j,
            stored_change_j: e.stored_change_j,
        }),
        stats: Stats {
            accepted: r.steps,
            rejected: 0,
            rhs_evals: r.steps,
            events: 0,
            t_end: t_end_s,
        },
        t_end_s,
    }
}

/// Most samples of a resampled history (the generic recorder's bound).
const MAX_SAMPLES: usize = 2_000_000;

/// The beam history (every step) resampled linearly at `dt` (s) from 0 to `t_end` (s),
/// at the times k·dt ≤ t_end, as the generic recorder samples. Fills the wheel/rail force,
/// the tie-plate force (the sum of the reported rail seats) and the geometry error; the
/// lumped model's other histories have no beam counterpart and stay empty.
fn resample(h: &crate::model::beam::outputs::BeamHistory, dt: f64, t_end: f64) -> History {
    let n_seat = h.rail_seat.len();
    let sum: Vec<f64> = (0..h.t.len())
        .map(|i| (0..n_seat).map(|k| h.rail_seat[k][i]).sum())
        .collect();
    let mut out = History::default();
    let mut j = 0;
    let mut k = 0usize;
    while (k as f64) * dt <= t_end + 1e-15 && out.t.len() < MAX_SAMPLES {
        let t = (k as f64 * dt).min(t_end);
        while j + 2 < h.t.len() && h.t[j + 1] < t {
            j += 1;
        }
        let lin = |y: &[f64]| -> f64 {
            if h.t.len() < 2 {
                return y.first().copied().unwrap_or(0.0);
            }
            let (t0, t1) = (h.t[j], h.t[j + 1]);
            let a = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
            y[j] + a * (y[j + 1] - y[j])
        };
        out.t.push(t);
        out.wheel_rail_n.push(lin(&h.fwz));
        out.rail_tie_n.push(lin(&sum));
        out.geometry_error_m.push(lin(&h.ez));
        k += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::formulas::flat::{self, FlatShape};
    use crate::model::beam::outputs::BeamHistory;
    use crate::model::beam::run::run;
    use crate::model::beam::supports::{N_BAYS_DEFAULT, TIE_SPACING_DEFAULT};
    use crate::model::excitation::Source;
    use crate::presets;
    use crate::sweep::{FLAT_LEAD_S, FLAT_POST_S};
    use crate::units::{INCH, MPH};

    const EXAMPLE: &str = include_str!("../../../examples/flat_1in_empty_55mph_beam.json");

    /// The impact kind with `"model": "beam"` is a thin mapping: its peak is that of
    /// `beam::run` on the same case built here from the report's inputs (the 1 in
    /// rounded flat on the empty car at 55 mph, the scenario reader's default lead and
    /// post time), to round-off (1e-12 relative: the same arithmetic, one run each).
    #[test]
    fn impact_kind_with_model_beam_matches_a_direct_beam_run() {
        let out = crate::scenario::run_text(EXAMPLE).unwrap();
        let t = presets::table4_2_flat_empty();
        let v = 55.0 * MPH;
        let l = INCH;
        let exc = Excitation::new(
            v,
            vec![Source::Flat {
                shape: FlatShape::Rounded,
                length_m: l,
                depth_m: flat::depth(FlatShape::Rounded, l, t.rwhl),
                radius_m: t.rwhl,
                start_m: v * FLAT_LEAD_S,
                period_m: None,
            }],
        );
        let dur = ((v * FLAT_LEAD_S + l) / v + FLAT_POST_S).max(5e-3);
        let tr = BeamTrack::from_table42(&t, TIE_SPACING_DEFAULT, N_BAYS_DEFAULT).unwrap();
        let r = run(&tr, &t, &exc, dur, &BeamSettings::default()).unwrap();
        let peak = out.get("peak_wheel_rail").unwrap();
        assert!(
            (peak - r.peak_fwz_n).abs() <= 1e-12 * r.peak_fwz_n,
            "{peak} {}",
            r.peak_fwz_n
        );
        let seat = r.rail_seats.iter().map(|s| s.peak_n).fold(0.0, f64::max);
        assert!((out.get("rail_seat_peak").unwrap() - seat).abs() <= 1e-12 * seat);
        assert!((out.get("peak_position").unwrap() - r.x_peak_m).abs() < 1e-12);
        assert!(out.readings.iter().any(|x| x.starts_with("beam model")));
    }

    /// flat_sweep runs the beam model unchanged: every cell finite and above the
    /// static load (a flat only adds to it at the peak).
    #[test]
    fn flat_sweep_with_model_beam_returns_finite_cells() {
        let doc = r#"{"version": 1, "kind": "flat_sweep", "inputs": {"model": "beam",
            "vehicle_track": {"preset": "table4_2_flat_empty"},
            "lengths": ["1 in", "2 in"], "speeds": ["20 mph", "40 mph"], "post_time": "5 ms"}}"#;
        let out = crate::scenario::run_text(doc).unwrap();
        assert!(!out.grids.is_empty());
        let fst = presets::table4_2_flat_empty().fst;
        for g in &out.grids {
            assert_eq!(g.z_data.len(), 4, "{}", g.key);
            assert!(
                g.z_data.iter().all(|z| z.is_finite()),
                "{}: {:?}",
                g.key,
                g.z_data
            );
        }
        let peak = out
            .grids
            .iter()
            .find(|g| g.key == "peak_wheel_rail")
            .unwrap();
        assert!(peak.z_data.iter().all(|z| *z > fst), "{:?}", peak.z_data);
    }

    /// A bad beam input is refused with its field named: zero tie spacing, too few bays,
    /// a beam object with another model, and the beam's own step budget.
    #[test]
    fn bad_beam_inputs_name_their_field() {
        let case = |extra: &str| {
            let doc = format!(
                r#"{{"version": 1, "kind": "impact", "inputs": {{"speed": "30 mph",
                "excitations": [{{"type": "flat"}}], {extra}}}}}"#
            );
            match crate::scenario::run_text(&doc) {
                Ok(_) => panic!("accepted: {extra}"),
                Err(e) => e,
            }
        };
        let e = case(r#""model": "beam", "beam": {"tie_spacing": 0}"#);
        assert_eq!(e.field(), "inputs.beam.tie_spacing", "{e}");
        let e = case(r#""model": "beam", "beam": {"n_bays": 2}"#);
        assert_eq!(e.field(), "inputs.beam.n_bays", "{e}");
        // the wheel's 2.7 m path does not fit a 4-bay (2 m) rail
        let e = case(r#""model": "beam", "beam": {"n_bays": 4}, "duration": "0.2 s""#);
        assert_eq!(e.field(), "inputs.beam.n_bays", "{e}");
        let e = case(r#""model": "4dof", "beam": {"n_bays": 40}"#);
        assert_eq!(e.field(), "inputs.beam", "{e}");
        let e = case(r#""model": "beam", "solver": {"max_steps": 100}"#);
        assert_eq!(e.field(), "inputs.solver.max_steps", "{e}");
    }

    /// The assembled model a `BeamModel` keeps (built on its first run, one for a joint
    /// and one without) gives every later run, and a clone's, the bits of a fresh
    /// `beam::run` that assembles its own.
    #[test]
    fn runs_sharing_the_assembled_model_equal_fresh_runs() {
        let t = presets::table4_2_flat();
        let bm = BeamModel::new(&t, TIE_SPACING_DEFAULT, 24, 4000.0, 1e-5).unwrap();
        let rs = RunSettings {
            record: false,
            ..RunSettings::default()
        };
        let flat = |v: f64| {
            Excitation::new(
                v,
                vec![Source::Flat {
                    shape: FlatShape::Rounded,
                    length_m: INCH,
                    depth_m: flat::depth(FlatShape::Rounded, INCH, t.rwhl),
                    radius_m: t.rwhl,
                    start_m: v * 1e-3,
                    period_m: None,
                }],
            )
        };
        let geom = crate::formulas::joint::JointGeometry {
            beta_t_per_m: 5.0,
            ..presets::joint50()
        };
        let joint = Excitation::new(30.0, vec![Source::Joint { geom, start_m: 0.0 }]);
        let cases = [
            (flat(10.0), 8e-3),
            (joint, geom.gap_m() / 30.0 + 5e-3),
            (flat(40.0), 6e-3),
        ];
        for (exc, dur) in &cases {
            let fresh = run(&bm.track, &t, exc, *dur, &bm.settings).unwrap();
            for m in [&bm, &bm.clone()] {
                let (s, _, r) = m.run_full(exc, *dur, &rs, &mut |_| true).unwrap();
                assert_eq!(r.peak_fwz_n.to_bits(), fresh.peak_fwz_n.to_bits());
                assert_eq!(
                    s.peak_ftr_n.to_bits(),
                    to_summary(&fresh, t.fst, *dur, None).peak_ftr_n.to_bits()
                );
                assert_eq!(
                    r.joint.map(|j| j.p1_n.to_bits()),
                    fresh.joint.map(|j| j.p1_n.to_bits())
                );
            }
        }
        assert_eq!(bm, bm.clone());
    }

    #[test]
    fn resampling_a_linear_history_is_exact_and_ends_on_t_end() {
        let t: Vec<f64> = (0..=100).map(|i| i as f64 * 1e-5).collect();
        let f: Vec<f64> = t.iter().map(|x| 3.0 + 2e5 * x).collect();
        let h = BeamHistory {
            t: t.clone(),
            fwz: f.clone(),
            x_wheel: t.clone(),
            ez: f.clone(),
            rail_seat: vec![f.clone(), f.clone()],
        };
        let r = resample(&h, 2.5e-5, 1e-3);
        assert_eq!(r.t.len(), 41);
        assert!((r.t[40] - 1e-3).abs() < 1e-15);
        for (t, y) in r.t.iter().zip(&r.wheel_rail_n) {
            assert!((y - (3.0 + 2e5 * t)).abs() < 1e-9, "{t} {y}");
        }
        assert!((r.rail_tie_n[10] - 2.0 * r.wheel_rail_n[10]).abs() < 1e-9);
    }
}
