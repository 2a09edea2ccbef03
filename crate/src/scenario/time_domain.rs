//! What the time-domain kinds share: ranges, the readings every result depends on,
//! the summary and energy scalars, and the flat and joint inputs of the sweeps.

use super::closed_form::joint_geometry_inputs;
use super::excitation_inputs::ImpactScenario;
use super::inputs::Axis;
use super::vehicle::{solver_inputs, vehicle_for_model, SolverInputs, VehicleTable};
use crate::error::{Error, Result};
use crate::formulas::flat::{self, FlatShape};
use crate::formulas::joint::JointGeometry;
use crate::impact::Model;
use crate::input::{Obj, Range};
use crate::model::four_dof::DefectSite;
use crate::model::options::{Coupling, SnubberLaw};
use crate::output::Output;
use crate::sim::{RunSettings, Summary};
use crate::sweep::{self};
use crate::units::Quantity as Q;

/// The 7-DOF reconstruction (docs/MODEL.md).
pub(super) const SEVEN_DOF_READING: &str = "7-DOF model (Section 4.1) as reconstructed in docs/MODEL.md: one side of one truck, primary and bearing in series, far wheel on smooth track, tie bending modes at the rail seat (φ_n(L_o) from Table 4-3, φ3-4 and ω4 reconstructed), pad clip holding up to FTRUP in tension";

/// The beam model's readings (docs/MODEL.md, "The beam model").
pub(super) const BEAM_READINGS: [&str; 4] = [
    "beam model (Sections 2 and 6: the British Rail model): a Timoshenko rail (140 lb/yd, EI = EIRAIL, κ = 0.4) of N tie bays, pinned ends, modal (the rail's normal modes as a Fourier series) up to the mode cut-off, under a wheel moving at the speed with Hertz contact and the 4-DOF vehicle",
    "beam supports from the Table 4-2 rows by one stated rule: the lumped track stiffness is the Hetényi point-load stiffness 2u/β of the rail, which gives the track modulus u; each tie carries the fraction u·s/K_TR of every lumped pad, tie/ballast and ballast element; tie spacing 19.5 in unless given",
    "beam: tie-plate force = the most loaded single rail seat (pad force) near the wheel's path; the ballast force is not computed; the lumped rail/tie stiffness change at a joint (Eq 35) is not used, the rail is continuous at the joint",
    "beam: fixed-step velocity Verlet (step capped at 1.5/ω_max), steps landing on every kink of the excitation; peaks refined by a parabola through the largest sample",
];

/// Readings every time-domain result depends on (with today's switches; a switched
/// reading replaces its line, [`add_model_readings`]).
pub(super) const MODEL_READINGS: [&str; 4] = [
    "Table 4-1 as reconstructed in docs/MODEL.md: z up from static equilibrium; K_H = KEH/FST^(1/3), K_r = KRR/FST^(1/2) (asterisked Table 4-2 rows are tangents at the static load)",
    "rail/tie spring carries no tension; its damping is CR in compression and CR/5 in extension (Table 4-2 footnote); wheel/rail force never tensile",
    "Coulomb snubbing regularised as FSNUB·u/√(1+u²), u = ṡ/v_eps, v_eps = 0.1 in/s by default (results insensitive to v_eps: tested)",
    "Table 4-2 flat column FSNUB read as 2,310 lb (printed .2310E+6)",
];

/// The model readings of a result: [`MODEL_READINGS`] with each switched reading
/// stated instead, and the contact stiffness the model used (issue 10 item 4).
pub(super) fn add_model_readings(out: &mut Output, model: &Model) {
    let (opt, kh) = match model {
        Model::Four(m) => (Some(m.options), m.kh),
        Model::Seven(m) => (Some(m.options), m.kh),
        Model::Beam(_) => (None, f64::NAN),
    };
    let Some(opt) = opt else {
        for r in MODEL_READINGS {
            out.reading(r);
        }
        return;
    };
    out.reading(MODEL_READINGS[0]);
    if opt.pad_damper_may_pull {
        out.reading("rail/tie spring carries no tension, but its damper may pull while the pad is compressed (switch pad_damper_may_pull: the total rail/tie force may be negative); damping CR in compression and CR/5 in extension (Table 4-2 footnote); wheel/rail force never tensile");
    } else {
        out.reading(MODEL_READINGS[1]);
    }
    match opt.snubber {
        SnubberLaw::Smooth => out.reading(MODEL_READINGS[2]),
        SnubberLaw::Tanh => out.reading("Coulomb snubbing regularised as FSNUB·tanh(u), u = ṡ/v_eps (switch snubber_law = tanh)"),
    }
    out.reading(MODEL_READINGS[3]);
    match opt.coupling {
        Coupling::Auto => {}
        Coupling::Joint => out.reading("suspension coupling fixed to the joint terms ρ = 2, R_c = (1 + LBA/G)/4 (switch suspension_coupling = joint; Table 4-1 rows 5-6)"),
        Coupling::Wheel => out.reading("suspension coupling fixed to the wheel-defect terms ρ = 1, R_c = 1/2 (switch suspension_coupling = wheel; Table 4-1 rows 5-6)"),
    }
    if opt.gravity_m_s2 != crate::units::GRAVITY {
        out.reading(&format!(
            "masses from the tables' weights with g = {} m/s² (switch gravity; the report's 386.09 in/s² = {} m/s²)",
            crate::format::g(opt.gravity_m_s2),
            crate::format::g(crate::units::GRAVITY)
        ));
    }
    out.reading(&opt.contact.describe(kh));
}

pub(super) fn summary_scalars(out: &mut Output, s: &Summary, fst: f64) {
    out.scalar(
        "peak_wheel_rail",
        "Peak wheel/rail force",
        Q::Force,
        s.peak_fwz_n,
    );
    out.scalar(
        "t_peak_wheel_rail",
        "Time of peak wheel/rail force",
        Q::Time,
        s.t_peak_fwz_s,
    );
    out.scalar(
        "impact_factor",
        "Impact factor (peak / static)",
        Q::Dimensionless,
        s.peak_fwz_n / fst,
    );
    out.scalar(
        "peak_tie_plate",
        "Peak rail/tie (tie-plate) force",
        Q::Force,
        s.peak_ftr_n,
    );
    out.scalar(
        "t_peak_tie_plate",
        "Time of peak tie-plate force",
        Q::Time,
        s.t_peak_ftr_s,
    );
    // the beam model does not compute the ballast force
    if s.peak_ftt_n.is_finite() {
        out.scalar(
            "peak_ballast",
            "Peak tie/ballast force",
            Q::Force,
            s.peak_ftt_n,
        );
    }
    out.scalar(
        "min_wheel_rail",
        "Minimum wheel/rail force",
        Q::Force,
        s.min_fwz_n,
    );
    out.scalar(
        "zero_load_time",
        "Total time at zero load (airborne wheel)",
        Q::Time,
        s.zero_load_s(),
    );
    out.scalar(
        "pulse",
        "Impact pulse base width (landing or preceding minimum to return to static)",
        Q::Time,
        s.pulse_s,
    );
    out.scalar("static_wheel_load", "Static wheel load", Q::Force, fst);
}

pub(super) fn energy_out(out: &mut Output, s: &Summary, sc: &ImpactScenario) {
    // every run of a scenario keeps its energy account (only a sweep's cells do not)
    let Some(e) = s.energy.as_ref() else {
        return;
    };
    let total = e.dissipated_j();
    let v = sc.exc.speed_m_s();
    let circ = std::f64::consts::TAU * sc.rwhl;
    out.scalar(
        "energy_vehicle",
        "Energy dissipated in the vehicle suspension",
        Q::Energy,
        e.vehicle_j,
    );
    out.scalar(
        "energy_track",
        "Energy dissipated in the track (contact, pad, ballast)",
        Q::Energy,
        e.track_j(),
    );
    out.scalar(
        "energy_contact",
        "  of which wheel/rail contact damping",
        Q::Energy,
        e.contact_j,
    );
    out.scalar(
        "energy_pad",
        "  of which rail/tie pad damping",
        Q::Energy,
        e.pad_j,
    );
    out.scalar(
        "energy_ballast",
        "  of which tie/ballast damping",
        Q::Energy,
        e.ballast_j,
    );
    out.scalar(
        "vehicle_share",
        "Vehicle share of dissipation",
        Q::Dimensionless,
        if total > 0.0 {
            e.vehicle_j / total
        } else {
            0.0
        },
    );
    out.scalar(
        "work_excitation",
        "Work done by the excitation",
        Q::Energy,
        e.work_j,
    );
    out.scalar(
        "energy_balance_error",
        "Energy balance error |W − D − ΔE| / W",
        Q::Dimensionless,
        e.balance_error(),
    );
    out.scalar(
        "power_over_run",
        "Average power over the run",
        Q::Power,
        total / s.t_end_s,
    );
    out.scalar(
        "power_once_per_rev",
        "Average power if once per wheel revolution",
        Q::Power,
        total * v / circ,
    );
    out.scalar(
        "drag_force",
        "Equivalent drag force (energy per revolution / circumference)",
        Q::Force,
        total / circ,
    );
    out.reading("energy account as Section 5.1 / Table 5-1: damping forces × relative velocities summed over the run for vehicle and track; wheel/rail contact damping counted with the track");
}

/// Most samples in a returned history.
pub const MAX_HISTORY: usize = 200_000;

/// Most single runs a search may start (lift-off scans and bisections).
pub const MAX_RUNS: u64 = 20_000;

/// Most cells in one sweep (a million-cell request is refused before it starts).
pub const MAX_CELLS: u64 = 250_000;

/// Common flat-sweep inputs.
/// The inputs every flat kind shares (flat_sweep, liftoff, speed_limit,
/// flat_from_reading).
pub(super) struct FlatCommon {
    /// Wheel radius, m.
    pub rwhl: f64,
    pub model: Model,
    pub shape: FlatShape,
    pub run: RunSettings,
    /// Time run after the impact, s.
    pub post_s: f64,
}

pub(super) fn flat_common(o: &mut Obj<'_>, rtol: f64) -> Result<FlatCommon> {
    let table = vehicle_for_model(o, "table4_2_flat")?;
    let shape = match o.get_choice(&super::inputs::time_domain::SHAPE)? {
        "fresh" => FlatShape::Fresh,
        _ => FlatShape::Rounded,
    };
    let solver = solver_inputs(o, rtol)?;
    let post_s = o.get(&super::inputs::time_domain::POST_TIME)?;
    let model = table.build(DefectSite::Wheel, &solver.model)?;
    Ok(FlatCommon {
        rwhl: table.rwhl(),
        model,
        shape,
        run: solver.run,
        post_s,
    })
}

/// A sweep axis read through its declaration: its `list`, or `min`, `max` and `count`
/// (not both), each value at most `cap` (SI; the wheel radius for flat lengths).
pub(super) fn axis(o: &mut Obj<'_>, ax: &'static Axis, cap: f64) -> Result<Vec<f64>> {
    if let Some(list) = o.get_list_capped(&ax.list, cap)? {
        if [&ax.min, &ax.max, &ax.count].iter().any(|f| o.has(f.key)) {
            return Err(Error::invalid(
                o.path_of(ax.list.key),
                format!(
                    "give either {} or {}/{}/{}, not both",
                    ax.list.key, ax.min.key, ax.max.key, ax.count.key
                ),
            ));
        }
        return Ok(list);
    }
    let a = o.get_capped(&ax.min, cap)?;
    let b = o.get_capped(&ax.max, cap)?;
    let n = o.get_count(&ax.count)?;
    if b < a {
        return Err(Error::invalid(
            o.path_of(ax.max.key),
            format!("must not be below {}", ax.min.key),
        ));
    }
    Ok(sweep::linspace(a, b, n as usize))
}

pub(super) fn flat_length_range(c: &FlatCommon) -> Range {
    flat_lengths_up_to(c.rwhl)
}

/// The flat lengths a wheel of radius `rwhl` (m) allows: up to its radius.
pub(super) fn flat_lengths_up_to(rwhl: f64) -> Range {
    Range::new(1e-4, flat::max_length(rwhl))
}

pub(super) fn joint_common(o: &mut Obj<'_>) -> Result<(VehicleTable, JointGeometry, SolverInputs)> {
    let t = vehicle_for_model(o, "table4_2_joint")?;
    let g = match o.obj_opt(super::inputs::joint_speed_sweep::JOINT.key)? {
        Some(mut j) => {
            // the joint object "as above" (an excitation) may say "type": "joint"
            j.get_choice(&super::inputs::excitation_joint::TYPE)?;
            let g = joint_geometry_inputs(&mut j)?;
            j.finish()?;
            g
        }
        None => crate::presets::joint50(),
    };
    let s = solver_inputs(o, 1e-6)?;
    Ok((t, g, s))
}

#[cfg(test)]
mod tests {
    //! Issue 10 item 6: each switch changes the result in the expected direction; the
    //! defaults are today's readings (the validation table is unchanged: diffed).
    use crate::output::Output;
    use crate::scenario;
    use serde_json::{json, Value};

    /// Joint No. 50 at 65 mph (Section 4.2, Fig 4-6) with `extra` inputs.
    fn joint(extra: Value) -> Output {
        let mut i = json!({"speed": "65 mph", "vehicle_track": {"preset": "table4_2_joint"},
            "excitations": [{"type": "joint", "preset": "joint50"}], "solver": {"rtol": 1e-6}});
        merge(&mut i, extra);
        scenario::run(&json!({"version": 1, "kind": "impact", "inputs": i})).expect("runs")
    }

    /// The 1 in rounded flat on the empty car at 55 mph (Section 4.3, Fig 4-9).
    fn flat(extra: Value) -> Output {
        let mut i = json!({"speed": "55 mph", "vehicle_track": {"preset": "table4_2_flat_empty"},
            "excitations": [{"type": "flat", "shape": "rounded", "length": "1 in"}],
            "solver": {"rtol": 1e-6}});
        merge(&mut i, extra);
        scenario::run(&json!({"version": 1, "kind": "impact", "inputs": i})).expect("runs")
    }

    fn merge(i: &mut Value, extra: Value) {
        if let (Some(i), Value::Object(e)) = (i.as_object_mut(), extra) {
            for (k, v) in e {
                if let (Some(Value::Object(a)), Value::Object(b)) = (i.get_mut(&k), &v) {
                    a.extend(b.clone());
                } else {
                    i.insert(k, v);
                }
            }
        }
    }

    fn val(o: &Output, key: &str) -> f64 {
        o.get(key)
            .unwrap_or_else(|| panic!("no {key} in {:?}", o.scalars))
    }

    fn reading<'a>(o: &'a Output, start: &str) -> &'a str {
        o.readings
            .iter()
            .find(|r| r.starts_with(start))
            .map(String::as_str)
            .unwrap_or_else(|| panic!("no reading '{start}' in {:?}", o.readings))
    }

    /// Giving every switch its default value changes no figure at all.
    #[test]
    fn explicit_defaults_are_todays_readings() {
        let base = joint(json!({}));
        let same = joint(
            json!({"snubber_law": "smooth", "pad_damper_may_pull": false,
            "suspension_coupling": "auto", "gravity": "386.09 in/s2", "contact": "table",
            "p1_window": "3 ms", "p2_delay": "2 ms", "p2_end": "30 ms"}),
        );
        assert_eq!(base.scalars, same.scalars);
        assert!(reading(&base, "contact stiffness used: table").contains("302212"));
    }

    /// The P1 and P2 windows: a window is a maximum over a time span, so a shorter P1
    /// window cannot raise P1 (nor its tie-plate value), an earlier P2 start cannot
    /// lower P2 and an earlier P2 end cannot raise it.
    #[test]
    fn the_joint_windows_move_p1_and_p2_the_expected_way() {
        let base = joint(json!({}));
        let short = joint(json!({"p1_window": "0.5 ms"}));
        assert!(val(&short, "p1") <= val(&base, "p1"));
        // Fig 4-6 figures: the tie-plate force peaks after 0.5 ms
        assert!(val(&short, "p1_tie_plate") < val(&base, "p1_tie_plate") - 1e3);
        let early = joint(json!({"p2_delay": "0 ms"}));
        assert!(val(&early, "p2") > val(&base, "p2") + 1e3);
        // with no delay the unfiltered window reaches back to the P1 spike
        assert!(val(&early, "p2_unfiltered") > 0.99 * val(&base, "p1"));
        let cut = joint(json!({"p2_end": "6 ms"}));
        assert!(val(&cut, "p2") <= val(&base, "p2"));
        let err = scenario::run(&json!({"version": 1, "kind": "impact", "inputs": {
            "speed": "65 mph", "excitations": [{"type": "joint"}], "p2_end": "4 ms"}}))
        .expect_err("empty P2 window");
        assert!(err.to_string().contains("p2_end"), "{err}");
    }

    /// Snubber law: tanh u ≥ u/√(1+u²) for u ≥ 0, so at a regularisation speed large
    /// enough for the difference to matter (10 in/s) the tanh snubber dissipates more in
    /// the suspension; at the default 0.1 in/s both are near a sign function and agree
    /// within 1 %.
    #[test]
    fn tanh_snubbing_dissipates_more_at_a_large_regularisation_speed() {
        let wide = json!({"solver": {"snub_v_eps": "10 in/s"}});
        let smooth = joint(wide.clone());
        let mut t = wide;
        t["snubber_law"] = json!("tanh");
        let tanh = joint(t);
        assert!(val(&tanh, "energy_vehicle") > 1.03 * val(&smooth, "energy_vehicle"));
        let a = joint(json!({}));
        let b = joint(json!({"snubber_law": "tanh"}));
        let rel = (val(&b, "p1") / val(&a, "p1") - 1.0).abs();
        assert!(rel > 0.0 && rel < 0.01, "{rel}");
        assert!(reading(&b, "Coulomb snubbing").contains("tanh"));
    }

    /// Rail/tie damper: clamped at ≥ 0 by default; allowed to pull, the tie-plate force
    /// goes negative while the rail rebounds after a 3 in fresh flat hits at 60 mph
    /// (empty car, the wheel airborne).
    #[test]
    fn a_pulling_pad_damper_lets_the_tie_plate_force_go_negative() {
        let hard = |pull: bool| {
            flat(json!({"speed": "60 mph", "pad_damper_may_pull": pull,
                "excitations": [{"type": "flat", "shape": "fresh", "length": "3 in"}],
                "solver": {"record_dt": "2 us"}}))
        };
        let min_tie = |o: &Output| {
            let s = o.series.iter().find(|s| s.key == "forces").expect("forces");
            let (_, y) = s.y.iter().find(|(c, _)| c.key == "tie_plate").expect("tie");
            y.iter().copied().fold(f64::INFINITY, f64::min)
        };
        let clamped = hard(false);
        let pull = hard(true);
        assert!(min_tie(&clamped) >= 0.0, "{}", min_tie(&clamped));
        assert!(min_tie(&pull) < -1e3, "{}", min_tie(&pull));
        // where the clamp never binds (the default 1 in flat at 55 mph) nothing changes
        let a = flat(json!({}));
        let b = flat(json!({"pad_damper_may_pull": true}));
        assert!(min_tie(&a) > 1e4);
        assert!((val(&b, "peak_wheel_rail") / val(&a, "peak_wheel_rail") - 1.0).abs() < 1e-4);
        assert!(reading(&pull, "rail/tie spring").contains("may pull"));
        let err = scenario::run(&json!({"version": 1, "kind": "impact", "inputs": {
            "speed": "55 mph", "model": "7dof", "excitations": [{"type": "flat"}],
            "pad_damper_may_pull": true}}))
        .expect_err("7-DOF has its clip law");
        assert!(err.to_string().contains("pad_damper_may_pull"), "{err}");
    }

    /// Coupling terms (Table 4-1 rows 5-6): fixing them to the joint terms on a flat
    /// builds exactly the joint-site model, and the wheel terms at a joint lower P2 (the
    /// lighter body coupling ρ = 1 lets the wheelset ride on less suspension load).
    #[test]
    fn the_coupling_switch_gives_the_other_sites_terms() {
        use crate::model::four_dof::{DefectSite, FourDof};
        use crate::model::options::{Coupling, ModelOptions};
        let t = crate::presets::table4_2_flat_empty();
        let o = ModelOptions {
            coupling: Coupling::Joint,
            ..Default::default()
        };
        let forced = FourDof::with_options(&t, DefectSite::Wheel, &o).expect("builds");
        let at_joint = FourDof::with_options(&t, DefectSite::RailJoint, &ModelOptions::default())
            .expect("builds");
        assert_eq!(forced.rho, 2.0);
        assert_eq!(forced.rc, at_joint.rc);
        assert!(forced.rc > 0.5);
        let base = joint(json!({}));
        let wheel = joint(json!({"suspension_coupling": "wheel"}));
        assert!(val(&wheel, "p2") < val(&base, "p2") - 1e3);
        assert!(reading(&wheel, "suspension coupling").contains("ρ = 1"));
    }

    /// g: the tables give weights, so a larger g gives lighter rail and tie masses and
    /// (Eq 1: P1 grows with the rail's effective mass) a lower P1 at the joint.
    #[test]
    fn a_larger_g_lowers_p1() {
        let lo = joint(json!({"gravity": "9.0 m/s2"}));
        let base = joint(json!({}));
        let hi = joint(json!({"gravity": "10.6 m/s2"}));
        assert!(val(&lo, "p1") > val(&base, "p1") + 1e3);
        assert!(val(&hi, "p1") < val(&base, "p1") - 1e3);
        assert!(reading(&hi, "masses from the tables' weights").contains("10.6"));
    }

    /// K_H from the geometry (issue 10 item 4): the model takes exactly the elliptical
    /// C1; for the 18 in conical wheel on a 10 in crown it is below the table's K_H
    /// (≈ 2.8e5 against 3.02e5 lb/in per lb^(1/3)), so the contact is softer and P1
    /// lower; a convex tread radius adds curvature and softens it further. Every result
    /// names the contact stiffness it used.
    #[test]
    fn contact_from_the_geometry_uses_the_elliptical_c1() {
        use crate::formulas::hertz_ellipse::ContactBodies;
        use crate::units::{INCH, PSI};
        let mut b = ContactBodies::steel_conical(18.0 * INCH, 10.0 * INCH);
        b.wheel_modulus_pa = 30e6 * PSI;
        b.rail_modulus_pa = 30e6 * PSI;
        let c1 = b.solve(1e5).expect("solves").c1_tangent;
        let us = crate::formulas::hertz::c1_to_us(c1);
        assert!((2.7e5..2.9e5).contains(&us), "{us}");
        let base = joint(json!({}));
        let geo = joint(json!({"contact": "geometry"}));
        let profiled = joint(json!({"contact": "geometry",
            "contact_geometry": {"wheel_transverse_radius": "14 in"}}));
        assert!(val(&geo, "p1") < val(&base, "p1") - 1e3);
        assert!(val(&profiled, "p1") < val(&geo, "p1") - 1e3);
        let r = reading(&geo, "contact stiffness used: geometry");
        assert!(r.contains(&crate::format::g(us)), "{r} / {us}");
        let t = crate::presets::table4_2_joint();
        let o = crate::model::options::ModelOptions {
            contact: crate::model::options::ContactSource::Geometry {
                bodies: b,
                wheel_radius_from_table: true,
            },
            ..Default::default()
        };
        let m = crate::model::four_dof::FourDof::with_options(
            &t,
            crate::model::four_dof::DefectSite::RailJoint,
            &o,
        )
        .expect("builds");
        assert!((m.kh / c1 - 1.0).abs() < 1e-12, "{} {c1}", m.kh);
        let err = scenario::run(&json!({"version": 1, "kind": "impact", "inputs": {
            "speed": "65 mph", "excitations": [{"type": "joint"}],
            "contact_geometry": {"rail_crown_radius": "8 in"}}}))
        .expect_err("geometry without contact = geometry");
        assert!(err.to_string().contains("contact_geometry"), "{err}");
    }

    /// The 7-DOF model honours the snubber law (its secondary snubber, Table 4-3
    /// freight preset), g and the contact source, each moving the result the way the
    /// 4-DOF tests show: tanh snubbing changes P1, a larger g (lighter rail and tie)
    /// lowers it, the softer elliptical contact lowers it.
    #[test]
    fn the_seven_dof_model_honours_the_switches() {
        let f = json!({"model": "7dof", "vehicle_track": {"preset": "table4_3_freight"}});
        let run = |extra: Value| {
            let mut e = f.clone();
            merge(&mut e, extra);
            joint(e)
        };
        let base = run(json!({}));
        let tanh = run(json!({"snubber_law": "tanh"}));
        assert!(val(&tanh, "p1") != val(&base, "p1"));
        let heavy = run(json!({"gravity": "10.6 m/s2"}));
        assert!(val(&heavy, "p1") < val(&base, "p1") - 1e3);
        let geo = run(json!({"contact": "geometry"}));
        assert!(val(&geo, "p1") < val(&base, "p1") - 1e3);
        assert!(reading(&geo, "contact stiffness used: geometry").contains("conical"));
    }
}
