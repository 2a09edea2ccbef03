//! The `impact` kind: one time-domain run with its summary, joint peaks, energy
//! account and (thinned) history.

use super::excitation_inputs::*;
use super::modes::modes_table;
use super::time_domain::*;
use super::Progress;
use crate::error::{Error, Result};
use crate::impact::Model;
use crate::input::Obj;
use crate::model::beam::BeamRun;
use crate::output::{Cell, Column, Output, Series, Table};
use crate::sim::{History, Summary};
use crate::units::{Quantity as Q, System};

/// A step-budget error whose cause is a part so light on its springs that it rings
/// above 10 kHz and its period alone needs a tenth of the budget: the error is placed on that part's input
/// (`vehicle_track.wcar`, `ma`, `wrt` or `wtb` of the 4-DOF model), so the message
/// names the mass rather than only the solver (issue 16 item 7). `duration_s`, s.
fn name_light_mass(e: Error, model: &Model, duration_s: f64) -> Error {
    let (
        Error::StepBudget {
            steps, t_s, end_s, ..
        },
        Model::Four(m),
    ) = (&e, model)
    else {
        return e;
    };
    let k_contact = m.kh * m.fst.cbrt();
    let k_pad = m.kr * m.fst.sqrt();
    // each lumped mass on the springs it touches: local angular frequency, rad/s
    let parts = [
        ("wcar", m.mc, m.kz),
        ("ma", m.ma, m.kz + k_contact),
        ("wrt", m.mr, k_contact + k_pad),
        ("wtb", m.mt, k_pad + m.kt),
    ];
    let fastest = parts
        .iter()
        .map(|&(key, mass, k)| (key, (k / mass).sqrt()))
        .fold(("", 0.0), |a, b| if b.1 > a.1 { b } else { a });
    // oscillations of that part over the run, at ~10 steps each
    let periods = fastest.1 * duration_s / std::f64::consts::TAU;
    // no real vehicle/track part rings above ~1 kHz (the rail on the contact spring of
    // the presets); above 10 kHz the part, not the budget, is the cause
    let ringing = fastest.1 > std::f64::consts::TAU * 1e4;
    if fastest.0.is_empty() || !ringing || periods * 10.0 <= *steps as f64 / 10.0 {
        return e;
    }
    Error::StepBudget {
        field: format!("inputs.vehicle_track.{}", fastest.0),
        steps: *steps,
        t_s: *t_s,
        end_s: *end_s,
    }
}

pub(super) fn impact(o: Obj<'_>, sys: System, progress: Progress<'_>) -> Result<Output> {
    let (sc, thinned) = read_impact(o)?;
    let (s, hist, beam) = run_impact(&sc, progress)?;
    Ok(impact_out(sys, &sc, &s, hist, beam.as_ref(), thinned))
}

/// Reads the `impact` inputs; a kept history is thinned to at most [`MAX_HISTORY`]
/// samples (a history is for looking at). Returns the scenario and the thinned
/// recording interval, s, when it was thinned.
fn read_impact(mut o: Obj<'_>) -> Result<(ImpactScenario, Option<f64>)> {
    let keep = o.get_flag(&super::inputs::impact::HISTORY)?;
    let mut sc = parse_impact(&mut o)?;
    o.finish()?;
    sc.run.keep_history = keep;
    let mut thinned = None;
    if keep && sc.duration_s / sc.run.record_dt > MAX_HISTORY as f64 {
        sc.run.record_dt = sc.duration_s / MAX_HISTORY as f64;
        thinned = Some(sc.run.record_dt);
    }
    Ok((sc, thinned))
}

/// One run of the scenario's model: its summary, its history when kept, and the beam
/// model's own results when the model is the beam.
fn run_impact(
    sc: &ImpactScenario,
    progress: Progress<'_>,
) -> Result<(Summary, Option<History>, Option<BeamRun>)> {
    Ok(match &sc.model {
        Model::Beam(b) => b
            .run_full(&sc.exc, sc.duration_s, &sc.run, progress)
            .map(|(s, h, r)| (s, h, Some(r)))?,
        m => m
            .run(&sc.exc, sc.duration_s, sc.gap_s, &sc.run, progress)
            .map(|(s, h)| (s, h, None))
            .map_err(|e| name_light_mass(e, &sc.model, sc.duration_s))?,
    })
}

/// The `impact` output: readings and warnings, the summary, the joint peaks, the energy
/// account, the zero-load intervals, the modes, the solver's counts and the history.
fn impact_out(
    sys: System,
    sc: &ImpactScenario,
    s: &Summary,
    hist: Option<History>,
    beam: Option<&BeamRun>,
    thinned: Option<f64>,
) -> Output {
    let mut out = Output::new("impact", sys);
    add_model_readings(&mut out, &sc.model);
    out.reading(&super::vehicle::rows_used_reading(
        &sc.model,
        sc.exc.has_joint(),
        sc.defect_end_s > 0.0,
    ));
    if let Some(dt) = thinned {
        out.warnings.push(format!(
            "the history is sampled every {} µs to keep it under {MAX_HISTORY} samples; peaks are read on the solver's dense output and are not affected",
            crate::format::g(dt * 1e6)
        ));
    }
    if let Some(w) = short_window_warning(sc) {
        out.warnings.push(w);
    }
    out.scalar("speed", "Speed", Q::Speed, sc.exc.speed_m_s());
    summary_scalars(&mut out, s, sc.model.fst());
    if let Model::Seven(_) = sc.model {
        out.reading(SEVEN_DOF_READING);
    }
    if let Some(r) = beam {
        beam_out(&mut out, r);
    }
    joint_out(&mut out, s, sc);
    energy_out(&mut out, s, sc);
    out.tables.push(Table {
        key: "zero_load_intervals".into(),
        title: "Zero-load (airborne wheel) intervals".into(),
        columns: vec![
            Column::new("start", "From", Q::Time),
            Column::new("end", "To", Q::Time),
            Column::new("length", "Duration", Q::Time),
        ],
        rows: s
            .zero_load
            .iter()
            .map(|(a, b)| vec![Cell::Num(*a), Cell::Num(*b), Cell::Num(b - a)])
            .collect(),
    });
    if beam.is_none() {
        modes_table(&mut out, &sc.model);
    }
    out.scalar(
        "steps_accepted",
        "Solver steps accepted",
        Q::Dimensionless,
        s.stats.accepted as f64,
    );
    out.scalar(
        "steps_rejected",
        "Solver steps rejected",
        Q::Dimensionless,
        s.stats.rejected as f64,
    );
    out.scalar(
        "events",
        "Contact events located",
        Q::Dimensionless,
        s.stats.events as f64,
    );
    if let Some(h) = hist {
        if beam.is_some() {
            beam_series(&mut out, &h);
        } else {
            history_series(&mut out, h);
        }
    }
    out
}

/// The joint peaks P1 and P2 (Section 4.2) when the run covers their windows, else a
/// warning.
fn joint_out(out: &mut Output, s: &Summary, sc: &ImpactScenario) {
    let joint = s.joint.filter(|j| {
        let ok = j.p1_n.is_finite() && j.p2_n.is_finite() && j.p1_tieplate_n.is_finite();
        if !ok {
            out.warnings.push("the run ends before the P1/P2 windows (3 ms and 30 ms after the gap) are complete: P1/P2 are not reported; lengthen inputs.duration".into());
        }
        ok
    });
    if let Some(j) = joint {
        let gap = sc.gap_s.unwrap_or(0.0);
        out.scalar(
            "p1",
            "P1 (wheel/rail, ≤ 3 ms after the gap)",
            Q::Force,
            j.p1_n,
        );
        out.scalar(
            "t_p1_after_gap",
            "P1 time after the gap",
            Q::Time,
            j.t_p1_s - gap,
        );
        out.scalar(
            "p1_tie_plate",
            "P1 at the tie plate (rail/tie force)",
            Q::Force,
            j.p1_tieplate_n,
        );
        out.scalar("p2", "P2 (after the low-pass)", Q::Force, j.p2_n);
        out.scalar("p2_unfiltered", "P2, unfiltered", Q::Force, j.p2_raw_n);
        out.scalar(
            "min_force_before_gap",
            "Minimum wheel/rail force before the gap",
            Q::Force,
            j.min_before_n,
        );
        out.scalar(
            "min_force_after_gap",
            "Minimum wheel/rail force after the gap",
            Q::Force,
            j.min_after_n,
        );
        out.scalar(
            "t_min_force_after_gap",
            "Time of the minimum after the gap, after the gap",
            Q::Time,
            j.t_min_after_s - gap,
        );
        out.scalar(
            "t_p2_after_p1",
            "P2 time after P1",
            Q::Time,
            j.t_p2_s - j.t_p1_s,
        );
        if let Some(fc) = sc.run.p2_lowpass_hz {
            out.scalar(
                "p2_lowpass",
                "P2 low-pass cut-off (zero-phase)",
                Q::Frequency,
                fc,
            );
            let order = match sc.run.p2_lowpass_order {
                crate::signal::LowPassOrder::Two => "2nd",
                crate::signal::LowPassOrder::Four => "4th",
            };
            out.reading(&format!("P2 read after a zero-phase {order}-order Butterworth low-pass (run forwards and backwards; switch p2_lowpass_order), as Section 3.2 advises filtering below 200 Hz"));
        }
    }
}

/// The lumped models' history: forces and displacements against time.
fn history_series(out: &mut Output, h: History) {
    out.series.push(Series {
        key: "forces".into(),
        title: "Forces".into(),
        x: Column::new("time", "Time", Q::Time),
        x_data: h.t.clone(),
        y: vec![
            (
                Column::new("wheel_rail", "Wheel/rail", Q::Force),
                h.wheel_rail_n,
            ),
            (
                Column::new("tie_plate", "Rail/tie (tie plate)", Q::Force),
                h.rail_tie_n,
            ),
            (
                Column::new("ballast", "Tie/ballast", Q::Force),
                h.foundation_n,
            ),
            (
                Column::new("suspension", "Spring group", Q::Force),
                h.suspension_n,
            ),
        ],
        log_y: false,
    });
    out.series.push(Series {
        key: "displacements".into(),
        title: "Displacements from static equilibrium".into(),
        x: Column::new("time", "Time", Q::Time),
        x_data: h.t,
        y: vec![
            (Column::new("car_body", "Car body", Q::Length), h.car_body_m),
            (Column::new("wheelset", "Wheelset", Q::Length), h.wheelset_m),
            (Column::new("rail", "Rail", Q::Length), h.rail_m),
            (Column::new("tie", "Tie/ballast", Q::Length), h.tie_m),
            (
                Column::new("geometry_error", "Geometry error e_z", Q::Length),
                h.geometry_error_m,
            ),
        ],
        log_y: false,
    });
}

/// The beam model's own results: the most loaded rail seat, the position of the peak,
/// the model's size, and its readings (docs/MODEL.md, "The beam model").
fn beam_out(out: &mut Output, r: &BeamRun) {
    for rd in BEAM_READINGS {
        out.reading(rd);
    }
    if let Some(seat) = r
        .rail_seats
        .iter()
        .max_by(|a, b| a.peak_n.total_cmp(&b.peak_n))
    {
        out.scalar(
            "rail_seat_peak",
            "Peak rail-seat load of the most loaded support",
            Q::Force,
            seat.peak_n,
        );
        out.scalar(
            "rail_seat_position",
            "Position along the rail of that support",
            Q::Length,
            seat.x_m,
        );
        out.scalar(
            "t_rail_seat_peak",
            "Time of that rail-seat peak",
            Q::Time,
            seat.t_peak_s,
        );
    }
    out.scalar(
        "peak_position",
        "Wheel position along the rail at the peak wheel/rail force",
        Q::Length,
        r.x_peak_m,
    );
    out.scalar(
        "peak_past_support",
        "Distance of the peak past the nearest support",
        Q::Length,
        r.x_peak_from_support_m,
    );
    if let Some(j) = r.joint {
        out.scalar(
            "p1_tie_plate_sum",
            "P1 window: largest sum of all rail-seat loads",
            Q::Force,
            j.p1_tieplate_sum_n,
        );
    }
    out.scalar(
        "energy_rail",
        "  of which rail (modal) damping",
        Q::Energy,
        r.energy.rail_j,
    );
    out.scalar(
        "beam_modes",
        "Rail modes kept",
        Q::Dimensionless,
        r.n_modes as f64,
    );
    out.scalar(
        "beam_supports",
        "Discrete supports",
        Q::Dimensionless,
        r.n_supports as f64,
    );
    out.scalar("beam_step", "Time step used", Q::Time, r.dt_s);
}

/// The beam model's force history: the wheel/rail force, the sum of the rail-seat
/// loads near the wheel's path and the geometry error (the lumped model's other
/// histories have no beam counterpart).
fn beam_series(out: &mut Output, h: &crate::sim::History) {
    out.series.push(Series {
        key: "forces".into(),
        title: "Forces".into(),
        x: Column::new("time", "Time", Q::Time),
        x_data: h.t.clone(),
        y: vec![
            (
                Column::new("wheel_rail", "Wheel/rail", Q::Force),
                h.wheel_rail_n.clone(),
            ),
            (
                Column::new("tie_plate", "Rail seats near the wheel, summed", Q::Force),
                h.rail_tie_n.clone(),
            ),
        ],
        log_y: false,
    });
    out.series.push(Series {
        key: "displacements".into(),
        title: "Geometry error at the wheel".into(),
        x: Column::new("time", "Time", Q::Time),
        x_data: h.t.clone(),
        y: vec![(
            Column::new("geometry_error", "Geometry error e_z", Q::Length),
            h.geometry_error_m.clone(),
        )],
        log_y: false,
    });
}

#[cfg(test)]
mod tests {
    use crate::error::Error;
    use crate::output::Output;
    use crate::scenario::{self, run};
    use serde_json::json;

    fn joint(extra: serde_json::Value) -> Output {
        let mut inputs = json!({"speed": "65 mph", "history": false,
            "excitations": [{"type": "joint"}]});
        if let (Some(m), Some(e)) = (inputs.as_object_mut(), extra.as_object()) {
            m.extend(e.clone());
        }
        run(&json!({"version": 1, "kind": "impact", "inputs": inputs})).unwrap()
    }

    #[test]
    fn four_pole_p2_lowpass_changes_p2_only() {
        let two = joint(json!({}));
        let four = joint(json!({"p2_lowpass_order": 4}));
        let (p2_2, p2_4) = (two.get("p2").unwrap_or(0.0), four.get("p2").unwrap_or(0.0));
        // the 4-pole passband is flatter (|H|² = 1/(1 + (f/fc)^8) against ^4), so the
        // P2 oscillation below the cut-off is attenuated less: P2 rises towards the raw
        // peak (65 mph Joint No. 50: 212.0 kN with order 2, 215.5 kN with order 4)
        assert!(p2_4 > p2_2, "P2 order 2 {p2_2} order 4 {p2_4}");
        assert!(p2_4 <= two.get("p2_unfiltered").unwrap_or(0.0));
        // P1 is read from the raw force
        assert_eq!(two.get("p1"), four.get("p1"));
        assert_eq!(
            two.get("min_force_after_gap"),
            four.get("min_force_after_gap")
        );
        assert_eq!(two.get("p2_unfiltered"), four.get("p2_unfiltered"));
    }

    #[test]
    fn joint_results_hold_the_minimum_force_before_and_after_the_gap() {
        let fst = crate::presets::table4_2_joint().fst;
        let slow = joint(json!({"speed": "30 mph"}));
        let fast = joint(json!({}));
        let g = |o: &Output, k: &str| o.get(k).unwrap_or(f64::NAN);
        // Joint No. 50: before the gap 103.2 kN (30 mph), 88.8 kN (65 mph); after it
        // 99.4 kN and 57.1 kN; static 114.8 kN
        for o in [&slow, &fast] {
            // the wheel unloads down the dip before the gap and rebounds after P2
            assert!(g(o, "min_force_before_gap") < fst);
            assert!(g(o, "min_force_after_gap") < fst);
            assert!(g(o, "t_min_force_after_gap") > 0.0);
        }
        // faster: deeper unloading on both sides of the gap
        assert!(g(&fast, "min_force_before_gap") < g(&slow, "min_force_before_gap"));
        assert!(g(&fast, "min_force_after_gap") < g(&slow, "min_force_after_gap"));
    }

    /// Issue 16 item 7: a step budget used up by a tiny car-body mass names the mass.
    #[test]
    fn a_step_budget_from_a_tiny_mass_names_it() {
        let doc = json!({"version": 1, "kind": "impact", "inputs": {
            "speed": "40 mph", "excitations": [{"type": "flat"}],
            "vehicle_track": {"wcar": "0.001 lb"},
            "solver": {"max_steps": 20000}}});
        match scenario::run(&doc) {
            Err(e @ Error::StepBudget { .. }) => {
                assert_eq!(e.field(), "inputs.vehicle_track.wcar", "{e}")
            }
            other => panic!("expected a step budget error, got {other:?}"),
        }
    }
}
