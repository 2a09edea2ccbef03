//! The time-domain validation rows: the 4-DOF model against Joint No. 50, the
//! empty-car flat and the zero-load speeds (Sections 4.2, 4.3), and the 7-DOF
//! concrete-tie rows (Sections 4.1, 5.1, 5.2; Table 4-3). `crate::validate::rows`
//! appends them.

use super::Row;
use crate::formulas::flat::FlatShape;
use crate::formulas::tie_modes;
use crate::impact::Model;
use crate::model::excitation::{Excitation, Source};
use crate::model::four_dof::{DefectSite, FourDof, V_EPS_DEFAULT};
use crate::model::seven_dof::{self, SevenDof, Table43};
use crate::presets;
use crate::sim::{JointPeaks, RunSettings};
use crate::sweep::{self, FlatSpec};
use crate::units::{INCH, LBF, LB_PER_IN, MPH};

/// A thousand pounds force, N (the unit of the report's forces).
const KIP_N: f64 = 1000.0 * LBF;

/// The time-domain rows: Joint No. 50, the empty-car flat, the zero-load speeds.
pub fn dynamic_rows(rows: &mut Vec<Row>) {
    let rs = RunSettings::default();
    joint50_rows(rows, &rs);
    flat_empty_rows(rows, &rs);
    zero_load_rows(rows, &rs);
}

/// Joint No. 50, loaded hopper, 65 mph (Section 4.2, Fig 4-6): P1, P2, the tie-plate
/// P1, their timing, and Fig 4-7's rise with speed.
fn joint50_rows(rows: &mut Vec<Row>, rs: &RunSettings) {
    let joint_reading = "Table 4-2 joint column, Joint No. 50 (Eqs 29-35), 4-DOF model (Table 4-1 as in docs/MODEL.md), P2 after a zero-phase 200 Hz low-pass";
    let joint = FourDof::new(
        &presets::table4_2_joint(),
        DefectSite::RailJoint,
        V_EPS_DEFAULT,
    )
    .map(Model::Four)
    .and_then(|m| sweep::joint_passage(&m, &presets::joint50(), 65.0 * MPH, rs).map(|r| (m, r.0)));
    let (m, s) = match joint {
        Ok(x) => x,
        Err(e) => {
            rows.push(Row::failed(
                "joint50_p1",
                "Joint No. 50 P1",
                70.0,
                "kip",
                0.08,
                &e,
            ));
            return;
        }
    };
    if let Some(j) = s.joint {
        rows.extend(joint50_peak_rows(&j, joint_reading));
    }
    let ok = joint50_rises_with_speed(&m, rs);
    rows.push(Row::new(
        "joint50_monotonic_10_80mph",
        "P1 and P2 rise monotonically with speed, 10-80 mph (Fig 4-7): 1 = yes",
        1.0,
        if ok { 1.0 } else { 0.0 },
        "",
        0.0,
        joint_reading,
    ));
}

/// The figures of one Joint No. 50 passage at 65 mph: P1, P2, the tie-plate P1, and
/// the times of P1 after the gap and of P2 after P1 (Section 2.1).
fn joint50_peak_rows(j: &JointPeaks, reading: &str) -> [Row; 5] {
    let kip = KIP_N;
    let gap = presets::joint50().gap_m() / (65.0 * MPH);
    [
        Row::new(
            "joint50_p1",
            "Joint No. 50 P1 at 65 mph (Section 4.2)",
            70.0,
            j.p1_n / kip,
            "kip",
            0.08,
            reading,
        ),
        Row::new(
            "joint50_p2",
            "Joint No. 50 P2 at 65 mph, low-passed (Section 4.2)",
            48.0,
            j.p2_n / kip,
            "kip",
            0.08,
            reading,
        ),
        Row::new(
            "joint50_p1_tieplate",
            "Joint No. 50 P1 at the tie plate, 65 mph (Section 4.2)",
            56.0,
            j.p1_tieplate_n / kip,
            "kip",
            0.08,
            reading,
        ),
        Row::new(
            "joint50_p1_after_gap",
            "P1 time after the gap: 0.25-0.5 ms (Section 2.1)",
            0.375,
            (j.t_p1_s - gap) * 1e3,
            "ms",
            1.0 / 3.0,
            "passes anywhere in the report's 0.25-0.5 ms range",
        ),
        Row::new(
            "joint50_p2_after_p1",
            "P2 time after P1: 5-10 ms (Section 2.1)",
            7.5,
            (j.t_p2_s - j.t_p1_s) * 1e3,
            "ms",
            1.0 / 3.0,
            "passes anywhere in the report's 5-10 ms range",
        ),
    ]
}

/// Fig 4-7: whether P1 and P2 at Joint No. 50 both rise monotonically over 10-80 mph.
fn joint50_rises_with_speed(m: &Model, rs: &RunSettings) -> bool {
    let speeds: Vec<f64> = (1..=8).map(|k| 10.0 * k as f64 * MPH).collect();
    let mut ok = true;
    let (mut last1, mut last2) = (0.0, 0.0);
    for v in speeds {
        match sweep::joint_passage(m, &presets::joint50(), v, rs) {
            Ok((s, _)) => {
                let j = s
                    .joint
                    .map(|j| (j.p1_n, j.p2_n))
                    .unwrap_or((f64::NAN, f64::NAN));
                ok &= j.0 > last1 && j.1 > last2;
                last1 = j.0;
                last2 = j.1;
            }
            Err(_) => ok = false,
        }
    }
    ok
}

/// 1 in rounded flat, empty car, 55 mph (Section 4.3, Fig 4-9): peak, zero-load
/// interval, pulse width.
fn flat_empty_rows(rows: &mut Vec<Row>, rs: &RunSettings) {
    let kip = KIP_N;
    let empty = presets::table4_2_flat_empty();
    let flat_reading = "empty car: FST = 8,000 lb, WCAR = 8·FST − 22,400 lb, other rows from the flat column (docs/MODEL.md); BR rounded flat depth L²/16R, R = 18 in";
    let r = empty.rwhl;
    match FourDof::new(&empty, DefectSite::Wheel, V_EPS_DEFAULT)
        .map(Model::Four)
        .and_then(|m| {
            sweep::flat_impact_recorded(
                &m,
                &FlatSpec {
                    shape: FlatShape::Rounded,
                    length_m: INCH,
                    radius_m: r,
                },
                55.0 * MPH,
                rs,
            )
        }) {
        Ok(s) => {
            rows.push(Row::new(
                "flat1in_empty_55mph_peak",
                "1 in rounded flat, empty car, 55 mph: peak (Section 4.3)",
                30.0,
                s.peak_fwz_n / kip,
                "kip",
                0.10,
                flat_reading,
            ));
            rows.push(Row::new(
                "flat1in_empty_55mph_zero_load",
                "1 in flat, empty car, 55 mph: zero-load interval present (1 = yes)",
                1.0,
                if s.has_zero_load() { 1.0 } else { 0.0 },
                "",
                0.0,
                flat_reading,
            ));
            rows.push(Row::new("flat1in_empty_55mph_pulse", "1 in flat, empty car, 55 mph: impact pulse \"about 1 ms\" (Section 4.3)", 1.0, s.pulse_s * 1e3, "ms", 0.5, "pulse = base width of the impact spike (from the preceding minimum, here the landing, to the first return to the static load); the report gives only \"about 1 millisecond\", so ±50 %"));
        }
        Err(e) => rows.push(Row::failed(
            "flat1in_empty_55mph_peak",
            "1 in flat peak",
            30.0,
            "kip",
            0.1,
            &e,
        )),
    }
}

/// The zero-load speeds of Section 4.3's table (lowest speed with contact loss).
fn zero_load_rows(rows: &mut Vec<Row>, rs: &RunSettings) {
    let empty = presets::table4_2_flat_empty();
    let loaded = presets::table4_2_flat();
    let cases = [
        ("zero_load_1in_empty", 1.0, false, 45.0, false),
        ("zero_load_2in_empty", 2.0, false, 29.0, false),
        ("zero_load_2in_loaded", 2.0, true, 70.0, false),
        ("zero_load_3in_empty", 3.0, false, 18.0, true),
        ("zero_load_3in_loaded", 3.0, true, 55.0, true),
    ];
    for (id, l_in, is_loaded, report, may_miss) in cases {
        let t = if is_loaded { &loaded } else { &empty };
        let q = format!(
            "Zero-load speed, {l_in} in rounded flat, {} car (Section 4.3)",
            if is_loaded { "loaded" } else { "empty" }
        );
        let res = FourDof::new(t, DefectSite::Wheel, V_EPS_DEFAULT)
            .map(Model::Four)
            .and_then(|m| {
                let spec = FlatSpec {
                    shape: FlatShape::Rounded,
                    length_m: l_in * INCH,
                    radius_m: t.rwhl,
                };
                sweep::liftoff_speed(
                    &m,
                    &spec,
                    2.0 * MPH,
                    120.0 * MPH,
                    60,
                    0.05 * MPH,
                    sweep::FLAT_POST_S,
                    rs,
                    &mut || true,
                )
            });
        let v = res.and_then(|l| {
            l.critical_m_s
                .map(|v| v / MPH)
                .ok_or_else(|| crate::Error::invalid("speed_max", "no lift-off up to 120 mph"))
        });
        let reading = "lowest speed with a zero-load interval, scanned 2-120 mph then bisected to 0.05 mph; depth L²/16R with R = 18 in (the table's depth column used the 36 in diameter)";
        rows.push(match v {
            Ok(v) => {
                let row = Row::new(id, &q, report, v, "mph", 0.10, reading);
                if may_miss && !row.pass {
                    row.known_miss(
                        "for longer flats the model's zero-load speed levels off towards a flat-size-independent value, as the report notes from Ver et al.'s formulae (25 mph empty, 53 mph loaded; this model: 24.7 and 61 mph for 3 in); the report's own program kept falling with flat length, which its unpublished empty-car parameters may explain but the text does not let us reproduce",
                    )
                } else {
                    row
                }
            }
            Err(e) => Row::failed(id, &q, report, "mph", 0.10, &e),
        });
    }
}

/// The 7-DOF concrete-tie rows (Sections 4.1, 5.1, 5.2; Table 4-3).
pub fn seven_dof_rows(rows: &mut Vec<Row>) {
    let t = presets::amcoach();
    table4_3_rows(rows, &t);
    let m7 = match SevenDof::new(&t, V_EPS_DEFAULT) {
        Ok(m) => m,
        Err(e) => {
            rows.push(Row::failed(
                "engine_burn_120mph_peak",
                "engine burn peak",
                66.0,
                "kip",
                0.15,
                &e,
            ));
            return;
        }
    };
    rows.push(tie_mode_in_track_row(&m7));
    engine_burn_rows(rows, m7);
}

/// The closed-form checks of Table 4-3 and the tie modes (Sections 4.1, 5).
fn table4_3_rows(rows: &mut Vec<Row>, t: &Table43) {
    let tau = std::f64::consts::TAU;
    rows.push(Row::new(
        "table4_3_track_stiffness",
        "Track stiffness: KRR, KTT, KB in series vs the measured 650,000 lb/in (Section 5)",
        650_000.0,
        t.track_stiffness() / LB_PER_IN,
        "lb/in",
        0.01,
        "the pad, tie/ballast and ballast springs of Table 4-3 act in series under the wheel",
    ));
    let wheel = (t.wcar + 2.0 * t.wtrf + 4.0 * t.wsf + 4.0 * t.waxle + 8.0 * t.whl) / 8.0;
    rows.push(Row::new(
        "table4_3_wheel_load",
        "Nominal wheel load from the Table 4-3 weights / 8 wheels (Section 5: 16,000 lb)",
        16_000.0,
        wheel / LBF,
        "lb",
        0.01,
        "(WCAR + 2 WTRF + 4 WSF + 4 WAXLE + 8 WHL) / 8",
    ));
    rows.push(Row::new(
        "tie_mode4_1033hz",
        "4th tie bending mode from the average rigidity of modes 1-3 (Section 4.1: 1033 Hz)",
        1033.0,
        tie_modes::fourth_mode_from_first_three([679.0, 2098.0, 3977.0]) / tau,
        "Hz",
        0.01,
        "Eq 27 with β_nL from Eq 23; OMEGA3 read as 3977 rad/s (633 Hz, Fig 4-3)",
    ));
    let xi = tie_modes::rail_seat_from_phi1(0.147).unwrap_or(f64::NAN);
    let r = tie_modes::beta_l_roots(2);
    rows.push(Row::new(
        "tie_phild2_from_phild1",
        "φ2 at the rail seat where φ1 = PHILD1 = 0.147 (Eq 22) vs PHILD2 = 0.8491",
        0.8491,
        tie_modes::shape(r[1], xi).abs(),
        "",
        0.01,
        "PHILD_n read as the free-free mode shape φ_n(L_o) normalised by Eq 24a; both printed values agree on one rail seat, L_o/L_t = 0.206",
    ));
}

/// The first tie bending mode in track (Fig 4-2: 108 Hz in the laboratory, 154 Hz in
/// track), from the linearised 7-DOF model.
fn tie_mode_in_track_row(m7: &SevenDof) -> Row {
    let md = seven_dof::modes(m7);
    let tie1 = md
        .iter()
        .max_by(|a, b| a.shape[7].abs().total_cmp(&b.shape[7].abs()))
        .map(|m| m.frequency_hz)
        .unwrap_or(f64::NAN);
    let row = Row::new(
        "tie_mode1_in_track",
        "First tie bending mode in track (Section 4.1: 154 Hz; 108 Hz free-free)",
        154.0,
        tie1,
        "Hz",
        0.15,
        "linearised 7-DOF mode dominated by the first tie mode",
    );
    row.known_miss(
        "with support only at the rail seat (the report's own mode-acceleration assumption) and φ1(L_o) = 0.147 near the mode's node, pad and ballast add little to the first mode; the measured shift needs ballast support along the tie, which the model omits",
    )
}

/// The battered engine burn at 120 mph (Section 5.2) with the 7-DOF model `m7`, and the
/// 4-DOF model on the same case (Section 4.1).
fn engine_burn_rows(rows: &mut Vec<Row>, m7: SevenDof) {
    let kip = KIP_N;
    let burn = presets::engine_burn();
    let v = 120.0 * MPH;
    let exc = Excitation::new(
        v,
        vec![Source::Joint {
            geom: burn,
            start_m: 0.0,
        }],
    );
    let dur = burn.track_span_m() / v + 30e-3;
    let rs = RunSettings {
        record: false,
        ..Default::default()
    };
    let reading = "7-DOF model (docs/MODEL.md), Table 4-3 Amcoach, engine burn read as a 60 in cusped dip of 0.075 in plus the 0.015 in × 6.5 in burn (Eqs 29-33 shape)";
    let p7 = Model::Seven(m7)
        .run(&exc, dur, None, &rs, &mut |_| true)
        .map(|r| r.0);
    match &p7 {
        Ok(s) => {
            rows.push(Row::new(
                "engine_burn_120mph_peak",
                "Battered engine burn, passenger car, 120 mph: peak (Section 5.2)",
                66.0,
                s.peak_fwz_n / kip,
                "kip",
                0.15,
                reading,
            ));
            rows.push(Row::new(
                "engine_burn_120mph_impact_factor",
                "Battered engine burn, 120 mph: impact factor (Section 5.2)",
                4.1,
                s.peak_fwz_n / m7.fst,
                "",
                0.15,
                reading,
            ));
        }
        Err(e) => rows.push(Row::failed(
            "engine_burn_120mph_peak",
            "engine burn peak",
            66.0,
            "kip",
            0.15,
            e,
        )),
    }
    let p4 = FourDof::new(
        &presets::table4_3_as_4dof(),
        DefectSite::RailJoint,
        V_EPS_DEFAULT,
    )
    .and_then(|m| {
        Model::Four(m)
            .run(&exc, dur, None, &rs, &mut |_| true)
            .map(|r| r.0)
    });
    if let (Ok(a), Ok(b)) = (&p7, &p4) {
        rows.push(Row::new(
            "engine_burn_4dof_over_7dof",
            "4-DOF peak above the 7-DOF peak on the same concrete-tie case (Section 4.1): 1 = yes",
            1.0,
            if b.peak_fwz_n > a.peak_fwz_n {
                1.0
            } else {
                0.0
            },
            "",
            0.0,
            "4-DOF with Table 4-3 mapped onto Table 4-2 rows (preset table4_3_as_4dof)",
        ));
    }
}
