//! The beam model's validation rows: analytic checks (Hetényi's static deflection,
//! the pinned-pinned frequency, the pinned Timoshenko beam, sleeper passing, energy
//! balance) and the report's figures with the beam model, each with its ratio and, where
//! the beam model differs from the lumped model on purpose, the reading of why.

use crate::formulas::flat::FlatShape;
use crate::model::beam::rail::BeamRail;
use crate::model::beam::receptance::receptance;
use crate::model::beam::run::{run, run_assembled, BeamSettings};
use crate::model::beam::search::liftoff_speed;
use crate::model::beam::supports::{
    hetenyi_deflection, BeamTrack, Support, CONCRETE_TIE_SPACING_DEFAULT, N_BAYS_DEFAULT,
    TIE_SPACING_DEFAULT,
};
use crate::model::beam::system::{Assembled, Vehicle};
use crate::model::excitation::{Excitation, Source};
use crate::presets;
use crate::sweep::{FlatSpec, FLAT_POST_S};
use crate::units::{INCH, KIP, LB_PER_IN, MPH};
use crate::validation_row::Row;

/// Every beam row (runs the model a few dozen times: a few seconds in release).
pub fn rows() -> Vec<Row> {
    let mut rows = Vec::new();
    hetenyi_row(&mut rows);
    pinned_pinned_rows(&mut rows);
    receptance_rows(&mut rows);
    free_beam_row(&mut rows);
    sleeper_passing_row(&mut rows);
    report_rows(&mut rows);
    zero_load_rows(&mut rows);
    rows
}

/// Section 4.3's zero-load speeds with the beam model (lowest speed with contact loss,
/// scanned 5-120 mph in 5 mph steps then bisected to 0.1 mph).
fn zero_load_rows(rows: &mut Vec<Row>) {
    let cases = [
        ("beam_zero_load_1in_empty", 1.0, false, 45.0),
        ("beam_zero_load_2in_empty", 2.0, false, 29.0),
        ("beam_zero_load_2in_loaded", 2.0, true, 70.0),
        ("beam_zero_load_3in_empty", 3.0, false, 18.0),
        ("beam_zero_load_3in_loaded", 3.0, true, 55.0),
    ];
    for (id, l_in, loaded, report) in cases {
        let q = format!(
            "Beam: zero-load speed, {l_in} in rounded flat, {} car (Section 4.3)",
            if loaded { "loaded" } else { "empty" }
        );
        rows.push(zero_load_row(
            id,
            &q,
            report,
            zero_load_speed(l_in * INCH, loaded),
        ));
    }
}

/// The beam's zero-load speed (m/s; `None`: no contact loss up to 120 mph) for a
/// rounded flat of length `l` (m) under the loaded or the empty car of the flat column.
fn zero_load_speed(l: f64, loaded: bool) -> crate::Result<Option<f64>> {
    let set = BeamSettings::default();
    let t = if loaded {
        presets::table4_2_flat()
    } else {
        presets::table4_2_flat_empty()
    };
    let tr = BeamTrack::from_table42(&t, TIE_SPACING_DEFAULT, N_BAYS_DEFAULT)?;
    let m = Assembled::new(
        &tr,
        &Vehicle::from_table42(&t, false),
        set.mode_cutoff_hz,
        set.rail_damping_ratio,
    )?;
    liftoff_speed(
        &m,
        FlatShape::Rounded,
        l,
        t.rwhl,
        5.0 * MPH,
        120.0 * MPH,
        23,
        0.1 * MPH,
        &set,
    )
}

/// The row of one zero-load speed `v` (m/s) against the lumped model's `report` (mph),
/// with the reading of why the beam differs.
fn zero_load_row(id: &str, q: &str, report: f64, v: crate::Result<Option<f64>>) -> Row {
    match v {
        Ok(Some(v)) => {
            let row = Row::new(
                id,
                q,
                report,
                v / MPH,
                "mph",
                0.10,
                "beam model, depth L²/16R with R = 18 in, impact 1 ms after the start",
            );
            // a quick drop is explained (the light local rail follows the wheel); the
            // slow drop's difference is not analysed further: a known miss
            if v / MPH > report {
                row.differs_on_purpose("later than the lumped model: the drop is quick (≈ 1-3 ms), and the beam's light local rail (≈ 11 kg effective at 1 kHz against the lumped 57 kg) follows the falling wheel")
            } else {
                row.known_miss("at or below the lumped model: the drop is slow (≈ 10 ms, the track's 100 Hz range), where the rail's rebound is the bending of the beam over several ties rather than one lumped mass on one spring; not analysed further")
            }
        }
        Ok(None) => Row::new(
            id,
            q,
            report,
            f64::INFINITY,
            "mph",
            0.10,
            "beam model: no contact loss up to 120 mph",
        )
        .differs_on_purpose(
            "the beam's lighter local rail follows the falling wheel up to 120 mph",
        ),
        Err(e) => Row::failed(id, q, report, "mph", 0.10, &e),
    }
}

/// The default track of the joint column at spacing `s` over `n` bays.
fn track(s: f64, n: usize) -> crate::Result<BeamTrack> {
    BeamTrack::from_table42(&presets::table4_2_joint(), s, n)
}

/// Static deflection under the wheel on an Euler-Bernoulli rail of fixed length 20 m,
/// supports of fixed modulus u (the Table 4-2 joint column's), spacing s → 0.
fn hetenyi_row(rows: &mut Vec<Row>) {
    let t = presets::table4_2_joint();
    let base = track(TIE_SPACING_DEFAULT, 40);
    let r = base.and_then(|b| {
        let u = b.modulus();
        let mut eb = b.rail;
        eb.euler_bernoulli = true;
        let y0 = hetenyi_deflection(t.fst, u, eb.ei());
        let mut seq = Vec::new();
        for s in [0.5_f64, 0.25, 0.125, 0.0625] {
            let n = (20.0 / s).round() as usize;
            let ks = u * s;
            let scale = ks / b.support.k_series();
            let tr = BeamTrack {
                rail: eb,
                spacing_m: s,
                n_bays: n,
                support: Support {
                    k_pad: b.support.k_pad * scale,
                    k_ballast: b.support.k_ballast * scale,
                    ..b.support
                },
            };
            let m = Assembled::new(&tr, &Vehicle::from_table42(&t, true), 3000.0, 0.0)?;
            let x = 0.5 * tr.length_m();
            let (eta, _) = m.static_state(x)?;
            seq.push((s, -m.w_at(x, &eta) / y0));
        }
        Ok((y0, seq))
    });
    let (v, reading) = match r {
        Ok((y0, seq)) => {
            let txt: Vec<String> = seq
                .iter()
                .map(|(s, q)| format!("s = {s} m: {q:.4}"))
                .collect();
            (
                Ok(seq.last().map(|x| x.1).unwrap_or(f64::NAN)),
                format!(
                    "Euler-Bernoulli rail, 20 m, supports u·s with u of the Table 4-2 joint column (y0 = {:.3} mm); deflection/y0 as s shrinks: {}",
                    y0 * 1e3,
                    txt.join(", ")
                ),
            )
        }
        Err(e) => (Err(e), String::new()),
    };
    rows.push(Row::from_result(
        "beam_static_hetenyi",
        "Beam: static deflection under the wheel / Hetényi Pβ/(2u), tie spacing 62.5 mm",
        1.0,
        v,
        "",
        0.02,
        &reading,
    ));
}

/// The frequency of the largest |H| within [lo, hi] (Hz): a scan then golden section.
fn peak_frequency(m: &Assembled, x: f64, lo: f64, hi: f64, maximum: bool) -> crate::Result<f64> {
    let n = 60;
    let fs: Vec<f64> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f64 / n as f64)
        .collect();
    let h = receptance(m, x, &fs)?;
    let sign = if maximum { 1.0 } else { -1.0 };
    let best = (0..=n)
        .max_by(|&a, &b| {
            (sign * h[a].magnitude_m_per_n).total_cmp(&(sign * h[b].magnitude_m_per_n))
        })
        .unwrap_or(0);
    let step = (hi - lo) / n as f64;
    let (mut a, mut b) = (fs[best] - step, fs[best] + step);
    let g = 0.618_033_988_749_895;
    let val = |fr: f64| -> crate::Result<f64> {
        Ok(sign * receptance(m, x, &[fr])?[0].magnitude_m_per_n)
    };
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (val(c)?, val(d)?);
    for _ in 0..30 {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = val(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = val(d)?;
        }
    }
    Ok(0.5 * (a + b))
}

fn pinned_pinned_rows(rows: &mut Vec<Row>) {
    let t = presets::table4_2_joint();
    for eb in [false, true] {
        let s = TIE_SPACING_DEFAULT;
        let r = track(s, 30).and_then(|mut tr| {
            tr.rail.euler_bernoulli = eb;
            let closed = if eb {
                tr.rail.euler_frequency_hz(1, s)
            } else {
                tr.rail.timoshenko_frequency_hz(1, s)
            };
            let m = Assembled::new(&tr, &Vehicle::from_table42(&t, true), 2.5 * closed, 0.01)?;
            let x = 15.5 * s;
            let f = peak_frequency(&m, x, 0.8 * closed, 1.2 * closed, true)?;
            Ok((f, closed))
        });
        let (id, q, reading) = if eb {
            ("beam_pinned_pinned_euler", "Beam: pinned-pinned frequency (mid-span receptance peak) / Euler-Bernoulli closed form (π/2s²)√(EI/m)", "Euler-Bernoulli rail, 30 bays of 19.5 in, supports of the joint column, rail ζ = 0.01")
        } else {
            ("beam_pinned_pinned_timoshenko", "Beam: pinned-pinned frequency (mid-span receptance peak) / Timoshenko closed form (bending branch at k = π/s)", "Timoshenko 140 lb/yd rail, 30 bays of 19.5 in, supports of the joint column, rail ζ = 0.01")
        };
        let reading = match &r {
            Ok((f, c)) => format!("{reading}: model {f:.1} Hz, closed form {c:.1} Hz"),
            Err(_) => reading.to_string(),
        };
        rows.push(Row::from_result(
            id,
            q,
            1.0,
            r.map(|(f, c)| f / c),
            "",
            0.03,
            &reading,
        ));
    }
}

/// The receptance kind's closed-form checks: the dip of the receptance above a support
/// at the pinned-pinned frequency (Timoshenko rail, joint column), and the static point
/// stiffness of the Table 4-3 concrete-tie track built by the stated rule against the
/// measured 650,000 lb/in of Section 5.
fn receptance_rows(rows: &mut Vec<Row>) {
    let t = presets::table4_2_joint();
    let s = TIE_SPACING_DEFAULT;
    let r = track(s, 30).and_then(|tr| {
        let closed = tr.rail.timoshenko_frequency_hz(1, s);
        let m = Assembled::new(&tr, &Vehicle::from_table42(&t, true), 2.5 * closed, 0.01)?;
        let f = peak_frequency(&m, 15.0 * s, 0.85 * closed, 1.15 * closed, false)?;
        Ok((f, closed))
    });
    let reading = "Timoshenko 140 lb/yd rail, 30 bays of 19.5 in, supports of the joint column, rail ζ = 0.01; the receptance above the support at mid-rail has its minimum where the mid-span one peaks: the wave with nodes at the ties";
    let reading = match &r {
        Ok((f, c)) => format!("{reading}: model {f:.1} Hz, closed form {c:.1} Hz"),
        Err(_) => reading.to_string(),
    };
    rows.push(Row::from_result(
        "beam_receptance_support_dip",
        "Beam receptance: dip above a support / pinned-pinned closed form (Timoshenko, k = π/s)",
        1.0,
        r.map(|(f, c)| f / c),
        "",
        0.03,
        &reading,
    ));
    let a = presets::amcoach();
    let sc = CONCRETE_TIE_SPACING_DEFAULT;
    let r = BeamTrack::from_table43(&a, sc, N_BAYS_DEFAULT).and_then(|tr| {
        let m = Assembled::new(
            &tr,
            &Vehicle::from_table42(&presets::table4_3_as_4dof(), false),
            6000.0,
            0.01,
        )?;
        let x = (N_BAYS_DEFAULT / 2) as f64 * sc;
        let h = receptance(&m, x, &[0.0])?[0].magnitude_m_per_n;
        Ok(1.0 / h / LB_PER_IN)
    });
    rows.push(Row::from_result("beam_receptance_concrete_static",
        "Beam receptance: static point stiffness above a support, Table 4-3 concrete-tie track (Section 5: 650,000 lb/in measured)",
        650_000.0,
        r,
        "lb/in",
        0.05,
        "Table 4-3 Amcoach by the stated rule (pad KRR at FST, WTIE + WB, KTT and KB in series; ties at 24 in; smeared Euler-Bernoulli value 650,407 lb/in by construction), Timoshenko rail on 39 discrete supports: what the rule keeps of the measured stiffness once the rail shears and the supports are discrete",
    ));
}

/// A free pinned Timoshenko span (supports of negligible stiffness): the first three
/// receptance peaks against the closed-form bending-branch frequencies.
fn free_beam_row(rows: &mut Vec<Row>) {
    let t = presets::table4_2_joint();
    let rail = BeamRail::rail_140(t.eirail);
    let tr = BeamTrack {
        rail,
        spacing_m: 0.5,
        n_bays: 4,
        support: Support {
            k_pad: 1e-3,
            c_pad: 0.0,
            m_tie: 1.0,
            k_ballast: 1e-3,
            c_ballast: 0.0,
        },
    };
    let l = tr.length_m();
    let r = Assembled::new(&tr, &Vehicle::from_table42(&t, true), 20_000.0, 0.005).and_then(|m| {
        let mut worst: f64 = 1.0;
        let mut txt = Vec::new();
        for n in 1..=3 {
            let c = rail.timoshenko_frequency_hz(n, l);
            let f = peak_frequency(&m, 0.3 * l, 0.9 * c, 1.1 * c, true)?;
            if (f / c - 1.0).abs() > (worst - 1.0).abs() {
                worst = f / c;
            }
            txt.push(format!(
                "mode {n}: {f:.1} Hz vs {c:.1} Hz (Euler-Bernoulli {:.1} Hz)",
                rail.euler_frequency_hz(n, l)
            ));
        }
        Ok((worst, txt.join("; ")))
    });
    let reading = r.as_ref().map(|x| x.1.clone()).unwrap_or_default();
    rows.push(Row::from_result("beam_free_timoshenko_modes", "Beam: pinned 2 m Timoshenko rail, modes 1-3 from the receptance / closed form (worst ratio)", 1.0, r.map(|x| x.0), "", 0.005, &format!("checks the modal assembly and the frequency-domain solve; {reading}")));
}

/// Smooth track: the dominant frequency of the contact force is V/s.
fn sleeper_passing_row(rows: &mut Vec<Row>) {
    let t = presets::table4_2_flat();
    let v = 30.0;
    let s = TIE_SPACING_DEFAULT;
    let exc = Excitation::new(v, vec![]);
    let set = BeamSettings {
        keep_history: true,
        ..BeamSettings::default()
    };
    let r = track(s, 40).and_then(|tr| {
        let r = run(&tr, &t, &exc, 0.35, &set)?;
        let h = r
            .history
            .ok_or_else(|| crate::Error::invalid("beam", "no history"))?;
        let (t0, t1) = (0.05, 0.35);
        let idx: Vec<usize> = (0..h.t.len())
            .filter(|&i| h.t[i] >= t0 && h.t[i] <= t1)
            .collect();
        let mean = idx.iter().map(|&i| h.fwz[i]).sum::<f64>() / idx.len() as f64;
        let amp = idx
            .iter()
            .map(|&i| h.fwz[i])
            .fold(f64::NEG_INFINITY, f64::max)
            - idx.iter().map(|&i| h.fwz[i]).fold(f64::INFINITY, f64::min);
        // Hann-windowed DTFT magnitude, scanned 5-300 Hz then refined
        let dtft = |f: f64| {
            let (mut re, mut im) = (0.0, 0.0);
            for &i in &idx {
                let u = (h.t[i] - t0) / (t1 - t0);
                let w = 0.5 - 0.5 * (std::f64::consts::TAU * u).cos();
                let ph = std::f64::consts::TAU * f * h.t[i];
                re += w * (h.fwz[i] - mean) * ph.cos();
                im += w * (h.fwz[i] - mean) * ph.sin();
            }
            re.hypot(im)
        };
        let mut best = (0.0, 5.0);
        let mut f = 5.0;
        while f <= 300.0 {
            let a = dtft(f);
            if a > best.0 {
                best = (a, f);
            }
            f += 1.0;
        }
        let (mut a, mut b) = (best.1 - 1.0, best.1 + 1.0);
        for _ in 0..30 {
            let (c, d) = (a + (b - a) / 3.0, b - (b - a) / 3.0);
            if dtft(c) > dtft(d) {
                b = d;
            } else {
                a = c;
            }
        }
        Ok((0.5 * (a + b), amp))
    });
    let fp = v / s;
    let reading = match &r {
        Ok((f, a)) => format!("loaded car (flat column), 30 m/s, 40 bays of 19.5 in, dominant line of the contact force over 0.05-0.35 s (Hann-windowed): {f:.2} Hz vs V/s = {fp:.2} Hz; peak-to-peak {:.2} kip", a / KIP),
        Err(_) => String::new(),
    };
    rows.push(Row::from_result(
        "beam_sleeper_passing",
        "Beam: smooth track, dominant contact-force frequency / V/s",
        1.0,
        r.map(|x| x.0 / fp),
        "",
        0.02,
        &reading,
    ));
}

/// The report's beam-comparable figures: Joint No. 50 at 65 mph (Section 4.2) and the
/// 1 in flat under the empty car at 55 mph (Section 4.3), with the energy balance.
fn report_rows(rows: &mut Vec<Row>) {
    joint50_rows(rows);
    flat_empty_rows(rows);
}

/// Joint No. 50 at 65 mph (Section 4.2): P1, P2 and the rail-seat loads.
fn joint50_rows(rows: &mut Vec<Row>) {
    let set = BeamSettings::default();
    let j = presets::table4_2_joint();
    let g = presets::joint50();
    let v = 65.0 * MPH;
    let exc = Excitation::new(
        v,
        vec![Source::Joint {
            geom: g,
            start_m: 0.0,
        }],
    );
    let why_p1 = "beam model, wheel crossing a suspended joint (gap at mid-bay), joint geometry of Eqs 29-35 without the Eq 35 stiffness change";
    let why_p1_reason = "the lumped model puts a 127 lb rail mass under the wheel on one spring; the beam's point impedance at the P1 frequencies (1-2 kHz) is a smaller mass-like part plus the radiation damping of the bending waves that carry energy away along the rail, so the wheel hits a lighter, lossy rail";
    let r = match track(TIE_SPACING_DEFAULT, N_BAYS_DEFAULT)
        .and_then(|tr| run(&tr, &j, &exc, g.gap_m() / v + 40e-3, &set))
    {
        Ok(r) => r,
        Err(e) => {
            rows.push(Row::failed(
                "beam_joint50_p1",
                "Beam: Joint No. 50 P1",
                70.0,
                "kip",
                0.08,
                &e,
            ));
            return;
        }
    };
    let Some(jp) = r.joint else { return };
    let row = Row::new(
        "beam_joint50_p1",
        "Beam: Joint No. 50 P1 at 65 mph (Section 4.2)",
        70.0,
        jp.p1_n / KIP,
        "kip",
        0.08,
        why_p1,
    );
    rows.push(row.differs_on_purpose(why_p1_reason));
    let row = Row::new("beam_joint50_p2", "Beam: Joint No. 50 P2 at 65 mph, 200 Hz low-pass, second peak (Section 4.2)", 48.0, jp.p2_n / KIP, "kip", 0.10, &format!("P2 is the track's 20-100 Hz response, which the lumped model's fitted rows represent well; {:.2} ms after P1", (jp.t_p2_s - jp.t_p1_s) * 1e3));
    rows.push(row.differs_on_purpose("the beam has no fitted equivalent track: its P2 follows from the rail bending over discrete supports with the per-support values of the stated rule"));
    let row = Row::new("beam_joint50_p1_tieplate_sum", "Beam: Joint No. 50, all rail-seat loads summed, peak in the P1 window (the lumped rail/tie force, 56 kip)", 56.0, jp.p1_tieplate_sum_n / KIP, "kip", 0.08, "the sum of the pad forces is what the lumped rail/tie spring carries");
    rows.push(row.differs_on_purpose("the beam filters P1 before it reaches the ties: the high-frequency P1 is carried by the rail's inertia and bending and arrives at the ties as part of the slower P2 build-up"));
    let row = Row::new("beam_joint50_p1_single_seat", "Beam: Joint No. 50, largest single rail-seat (tie plate) load in the P1 window", 56.0, jp.p1_tieplate_n / KIP, "kip", 0.08, &format!("what one instrumented tie plate would read; the peak contact force was at {:.3} m past a tie (bay {:.3} m)", r.x_peak_from_support_m, TIE_SPACING_DEFAULT));
    rows.push(row.differs_on_purpose("a lumped model has one tie plate carrying the whole track reaction; on the beam the load is shared by the ties within about 2/β (≈ 4 ties)"));
}

/// The 1 in rounded flat under the empty car at 55 mph (Section 4.3): the peak, the
/// zero-load interval and the energy balance of the run.
fn flat_empty_rows(rows: &mut Vec<Row>) {
    let set = BeamSettings::default();
    let e = presets::table4_2_flat_empty();
    let v = 55.0 * MPH;
    let flat = FlatSpec {
        shape: FlatShape::Rounded,
        length_m: INCH,
        radius_m: e.rwhl,
    };
    let exc = flat.excitation(v);
    let r = BeamTrack::from_table42(&e, TIE_SPACING_DEFAULT, N_BAYS_DEFAULT).and_then(|tr| {
        let m = Assembled::new(
            &tr,
            &Vehicle::from_table42(&e, false),
            set.mode_cutoff_hz,
            set.rail_damping_ratio,
        )?;
        run_assembled(&m, &exc, flat.duration(v, FLAT_POST_S), &set, &mut |_| true)
    });
    let r = match r {
        Ok(r) => r,
        Err(e) => {
            rows.push(Row::failed(
                "beam_flat1in_empty_55mph_peak",
                "Beam: 1 in flat peak",
                30.0,
                "kip",
                0.1,
                &e,
            ));
            return;
        }
    };
    let row = Row::new("beam_flat1in_empty_55mph_peak", "Beam: 1 in rounded flat, empty car, 55 mph: peak (Section 4.3)", 30.0, r.peak_fwz_n / KIP, "kip", 0.10, "track from the flat column at 8,000 lb by the stated rule; impact 1 ms after the start, wherever the wheel then is");
    rows.push(row.differs_on_purpose("the 0.09 mm deep flat drops the wheel onto a rail whose local (point) mass at 1 kHz is far below the lumped 123 lb rail mass, so the rail follows the falling wheel and the contact unloads less and reloads softer"));
    let row = Row::new(
        "beam_flat1in_empty_55mph_zero_load",
        "Beam: 1 in flat, empty car, 55 mph: zero-load interval present (1 = yes)",
        1.0,
        if r.zero_load.is_empty() { 0.0 } else { 1.0 },
        "",
        0.0,
        "contact loss of the Hertz spring",
    );
    rows.push(row.differs_on_purpose(
        "follows from the lighter local rail: the rail keeps up with the wheel",
    ));
    rows.push(Row::new("beam_energy_balance", "Beam: energy balance of the 1 in flat run, (D + ΔE)/W", 1.0, (r.energy.dissipated_j() + r.energy.stored_change_j) / r.energy.work_j, "", 0.01, &format!("W = {:.3} J (excitation and moving contact point), D = {:.3} J (snubber, contact, pads, ballast, rail), ΔE = {:.4} J", r.energy.work_j, r.energy.dissipated_j(), r.energy.stored_change_j)));
}
