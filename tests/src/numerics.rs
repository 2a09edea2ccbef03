//! Analytic and numerical checks: exact static equilibrium, energy balance, a
//! closed-form oscillator, convergence with the solver's tolerance and step.

use crate::{joint_model, run};
use railimpact::formulas::flat::FlatShape;
use railimpact::impact::Model;
use railimpact::model::four_dof::{DefectSite, FourDof, V_EPS_DEFAULT};
use railimpact::presets;
use railimpact::scenario;
use railimpact::sim::{Method, RunSettings};
use railimpact::sweep::{self, FlatSpec};
use railimpact::units::{INCH, MPH};
use serde_json::json;

/// The all-zero state is an exact equilibrium (Table 4-1 with docs/MODEL.md's readings).
pub fn static_state_is_equilibrium_under_every_preset() {
    use railimpact::model::excitation::Excitation;
    use railimpact::model::four_dof::Impact;
    use railimpact::solver::Ode;
    for name in presets::TABLE42_PRESETS {
        let t = presets::table4_2(name).unwrap();
        for site in [DefectSite::Wheel, DefectSite::RailJoint] {
            let m = FourDof::new(&t, site, V_EPS_DEFAULT).unwrap();
            let exc = Excitation::new(25.0, vec![]);
            let d = Impact {
                model: &m,
                exc: &exc,
            }
            .rhs(0.0, &[0.0; 13]);
            assert!(d[..8].iter().all(|a| a.abs() < 1e-8), "{name}: {d:?}");
            // and a 50 ms run without excitation stays there
            let (s, _) = Model::Four(m)
                .run(&exc, 0.05, None, &RunSettings::default(), &mut |_| true)
                .unwrap();
            assert!(
                (s.peak_fwz_n / t.fst - 1.0).abs() < 1e-9,
                "{name}: {} vs {}",
                s.peak_fwz_n,
                t.fst
            );
        }
    }
}

/// Halving rtol changes the peaks by under 0.5 % at the defaults.
pub fn halving_tolerance_changes_peaks_under_half_percent() {
    let m = joint_model();
    let mut a = RunSettings::default();
    let mut b = a;
    b.solver.rtol = 0.5 * a.solver.rtol;
    let ja = sweep::joint_passage(&m, &presets::joint50(), 65.0 * MPH, &a)
        .unwrap()
        .0
        .joint
        .unwrap();
    let jb = sweep::joint_passage(&m, &presets::joint50(), 65.0 * MPH, &b)
        .unwrap()
        .0
        .joint
        .unwrap();
    assert!((ja.p1_n / jb.p1_n - 1.0).abs() < 0.005);
    assert!((ja.p2_n / jb.p2_n - 1.0).abs() < 0.005);
    let t = presets::table4_2_flat();
    let mf = FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT)
        .map(Model::Four)
        .unwrap();
    for (l, v) in [(1.0, 30.0), (2.0, 60.0), (3.0, 20.0)] {
        let spec = FlatSpec {
            shape: FlatShape::Rounded,
            length_m: l * INCH,
            radius_m: t.rwhl,
        };
        a.solver.rtol = sweep::SWEEP_RTOL;
        b.solver.rtol = 0.5 * sweep::SWEEP_RTOL;
        let pa = sweep::flat_impact(&mf, &spec, v * MPH, sweep::FLAT_POST_S, &a)
            .unwrap()
            .peak_fwz_n;
        let pb = sweep::flat_impact(&mf, &spec, v * MPH, sweep::FLAT_POST_S, &b)
            .unwrap()
            .peak_fwz_n;
        assert!((pa / pb - 1.0).abs() < 0.005, "{l} in {v} mph: {pa} {pb}");
    }
}

/// Fixed-step RK4 (2 µs, and 1 µs) agrees with the adaptive solver within 0.5 %.
pub fn rk4_and_dopri5_agree() {
    let t = presets::table4_2_flat_empty();
    let m = FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT)
        .map(Model::Four)
        .unwrap();
    let spec = FlatSpec {
        shape: FlatShape::Rounded,
        length_m: 2.0 * INCH,
        radius_m: t.rwhl,
    };
    let dp = sweep::flat_impact(
        &m,
        &spec,
        40.0 * MPH,
        sweep::FLAT_POST_S,
        &RunSettings::default(),
    )
    .unwrap();
    let mut rk = RunSettings {
        method: Method::Rk4,
        ..Default::default()
    };
    let r2 = sweep::flat_impact(&m, &spec, 40.0 * MPH, sweep::FLAT_POST_S, &rk).unwrap();
    rk.solver.h_fixed = 1e-6;
    let r1 = sweep::flat_impact(&m, &spec, 40.0 * MPH, sweep::FLAT_POST_S, &rk).unwrap();
    assert!(
        (r2.peak_fwz_n / dp.peak_fwz_n - 1.0).abs() < 0.005,
        "{} {}",
        r2.peak_fwz_n,
        dp.peak_fwz_n
    );
    assert!((r1.peak_fwz_n / r2.peak_fwz_n - 1.0).abs() < 0.005);
    assert!((r2.peak_ftr_n / dp.peak_ftr_n - 1.0).abs() < 0.005);
}

/// Work done by the excitation = dissipated + change of stored energy, within 1 %,
/// for a joint, both flat shapes and a measured profile.
pub fn energy_balance_within_one_percent() {
    let docs = [
        json!({"speed": "65 mph", "excitations": [{"type": "joint"}]}),
        json!({"speed": "30 mph", "excitations": [{"type": "flat", "shape": "rounded", "length": "2 in"}]}),
        json!({"speed": "30 mph", "excitations": [{"type": "flat", "shape": "fresh", "length": "2 in"}]}),
        json!({"speed": "60 mph", "excitations": [{"type": "profile", "source": "rail", "interpolation": "spline",
            "x_unit": "in", "y_unit": "in",
            "points": (0..121).map(|i| { let x = i as f64 * 0.5; vec![x, -0.045 * (1.0 - (std::f64::consts::TAU * x / 60.0).cos())] }).collect::<Vec<_>>() }]}),
    ];
    for inputs in docs {
        let mut inputs = inputs;
        inputs["history"] = json!(false);
        let out = run(json!({"version": 1, "kind": "impact", "inputs": inputs}));
        let err = out.get("energy_balance_error").unwrap();
        assert!(err < 0.01, "energy balance error {err} for {inputs}");
        assert!(out.get("work_excitation").unwrap().abs() > 0.0);
    }
}

/// Peaks are insensitive to the snubber regularisation speed (0.1 vs 0.02 in/s).
pub fn snubber_regularisation_does_not_matter() {
    let t = presets::table4_2_flat();
    let spec = FlatSpec {
        shape: FlatShape::Rounded,
        length_m: 2.0 * INCH,
        radius_m: t.rwhl,
    };
    let a = FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT)
        .map(Model::Four)
        .unwrap();
    let b = FourDof::new(&t, DefectSite::Wheel, 0.2 * V_EPS_DEFAULT)
        .map(Model::Four)
        .unwrap();
    let rs = RunSettings::default();
    let pa = sweep::flat_impact(&a, &spec, 30.0 * MPH, sweep::FLAT_POST_S, &rs)
        .unwrap()
        .peak_fwz_n;
    let pb = sweep::flat_impact(&b, &spec, 30.0 * MPH, sweep::FLAT_POST_S, &rs)
        .unwrap()
        .peak_fwz_n;
    assert!((pa / pb - 1.0).abs() < 0.005, "{pa} {pb}");
}

/// A linear damped single-DOF oscillator released from rest with an offset matches its
/// closed form through the same Dormand-Prince integrator.
pub fn damped_single_dof_matches_closed_form() {
    use railimpact::solver::{dopri5, Control, Ode, Settings};
    struct Sdof {
        wn: f64,
        zeta: f64,
    }
    impl Ode<2> for Sdof {
        fn rhs(&self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
            [
                y[1],
                -2.0 * self.zeta * self.wn * y[1] - self.wn * self.wn * y[0],
            ]
        }
        fn scales(&self) -> [f64; 2] {
            [1e-3, 1e-3 * self.wn]
        }
        type End = ();
        fn end(&self, _t: f64, _y: &[f64; 2]) {}
    }
    let (wn, zeta): (f64, f64) = (2.0 * std::f64::consts::PI * 845.0, 0.05);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let exact =
        |t: f64| 1e-3 * (-zeta * wn * t).exp() * ((wd * t).cos() + zeta * wn / wd * (wd * t).sin());
    let mut worst: f64 = 0.0;
    dopri5::integrate(
        &Sdof { wn, zeta },
        0.0,
        [1e-3, 0.0],
        0.02,
        &[],
        &Settings {
            rtol: 1e-8,
            ..Default::default()
        },
        |s, _| {
            worst = worst.max((s.y1[0] - exact(s.t1)).abs());
            Control::Continue
        },
    )
    .unwrap();
    assert!(worst < 1e-9, "max error {worst} m on a 1 mm amplitude");
}

/// The 7-DOF static state is an exact equilibrium, and its energy balance closes within
/// 1 % for a flat, a joint-like rail defect and a rail profile.
pub fn seven_dof_static_equilibrium_and_energy() {
    use railimpact::model::excitation::Excitation;
    use railimpact::model::seven_dof::{Impact7, SevenDof, N, NQ};
    use railimpact::presets::{amcoach, freight_on_concrete};
    use railimpact::solver::Ode;
    for t in [amcoach(), freight_on_concrete()] {
        let m = SevenDof::new(&t, V_EPS_DEFAULT).unwrap();
        let exc = Excitation::new(30.0, vec![]);
        let d = Impact7 {
            model: &m,
            exc: &exc,
        }
        .rhs(0.0, &[0.0; N]);
        assert!(d[NQ..2 * NQ].iter().all(|a| a.abs() < 1e-8), "{d:?}");
        let (s, _) = Model::Seven(m)
            .run(&exc, 0.05, None, &RunSettings::default(), &mut |_| true)
            .unwrap();
        assert!(
            (s.peak_fwz_n / t.fst - 1.0).abs() < 1e-9,
            "{}",
            s.peak_fwz_n / t.fst
        );
    }
    for exc in [
        json!([{"type": "flat", "shape": "rounded", "length": "2 in"}]),
        json!([{"type": "joint", "preset": "engine_burn"}]),
        json!([{"type": "profile", "source": "rail", "x_unit": "in", "y_unit": "in", "points": [[0, 0], [10, -0.02], [20, 0.0], [30, -0.01], [40, 0]]}]),
    ] {
        let out = run(
            json!({"version": 1, "kind": "impact", "inputs": {"model": "7dof", "speed": "80 mph", "history": false, "excitations": exc}}),
        );
        let err = out.get("energy_balance_error").unwrap();
        assert!(err < 0.01, "7-DOF energy balance {err}");
    }
}

/// Halving rtol changes the 7-DOF peak by under 0.5 %.
pub fn seven_dof_converges_with_tolerance() {
    let doc = |rtol: f64| {
        json!({"version": 1, "kind": "impact", "inputs": {"model": "7dof", "speed": "90 mph", "history": false,
        "solver": {"rtol": rtol}, "excitations": [{"type": "flat", "shape": "rounded", "length": "2 in"}]}})
    };
    let a = run(doc(1e-6)).get("peak_wheel_rail").unwrap();
    let b = run(doc(5e-7)).get("peak_wheel_rail").unwrap();
    assert!((a / b - 1.0).abs() < 0.005, "{a} {b}");
}

/// Issue 10, defect 1: the edges of a zero-load ("airborne wheel") interval come from
/// the located contact events, not from the step that contains them, so halving
/// `rtol` and `h_max` moves an edge by less than 1 µs. Cases: the empty car on fresh and
/// rounded flats of 1-2 in at 30-55 mph, where the wheel leaves the rail.
pub fn zero_load_edges_converge_with_the_solver() {
    let t = presets::table4_2_flat_empty();
    let m = FourDof::new(&t, DefectSite::Wheel, V_EPS_DEFAULT)
        .map(Model::Four)
        .unwrap();
    let mut cases = 0;
    for (shape, len_in, mph) in [
        (FlatShape::Fresh, 1.0, 30.0),
        (FlatShape::Fresh, 2.0, 40.0),
        (FlatShape::Rounded, 1.0, 55.0),
        (FlatShape::Rounded, 2.0, 40.0),
    ] {
        let spec = FlatSpec {
            shape,
            length_m: len_in * INCH,
            radius_m: t.rwhl,
        };
        let edges = |scale: f64| {
            let mut rs = RunSettings::default();
            rs.solver.rtol *= scale;
            rs.solver.h_max *= scale;
            let s = sweep::flat_impact(&m, &spec, mph * MPH, sweep::FLAT_POST_S, &rs).unwrap();
            s.zero_load
        };
        let (a, b) = (edges(1.0), edges(0.5));
        if a.is_empty() && b.is_empty() {
            continue;
        }
        assert_eq!(
            a.len(),
            b.len(),
            "{shape:?} {len_in} in {mph} mph: {a:?} vs {b:?}"
        );
        for ((a0, a1), (b0, b1)) in a.iter().zip(&b) {
            assert!(
                (a0 - b0).abs() < 1e-6 && (a1 - b1).abs() < 1e-6,
                "{shape:?} {len_in} in {mph} mph: [{a0}, {a1}] vs [{b0}, {b1}]"
            );
        }
        cases += 1;
    }
    assert!(cases >= 3, "only {cases} cases lost contact");
}

/// Issue 10, defect 2: `liftoff` reads `post_time` and its search runs end that long
/// after the flat (reported back); the empty car's 1 in flat lifts off during the
/// flat's passage, so its critical speed is the same for a 2 ms and the default 20 ms
/// window, while a run shorter than the flat's passage is refused by the range.
pub fn liftoff_honours_post_time() {
    let doc = |post: &str| {
        json!({"version": 1, "kind": "liftoff", "inputs": {
            "vehicle_track": {"preset": "table4_2_flat_empty"}, "lengths": ["1 in"],
            "speed_min": "30 mph", "speed_max": "60 mph", "scan_count": 7, "post_time": post}})
    };
    let short = run(doc("2 ms"));
    let long = run(doc("20 ms"));
    assert!((short.get("post_time").unwrap() - 2e-3).abs() < 1e-15);
    assert!((long.get("post_time").unwrap() - 20e-3).abs() < 1e-15);
    let crit = |o: &railimpact::Output| match &o.tables[0].rows[0][2] {
        railimpact::output::Cell::Num(v) => *v,
        other => panic!("no critical speed: {other:?}"),
    };
    assert!((crit(&short) / crit(&long) - 1.0).abs() < 1e-9);
    let err = scenario::run(&doc("0.1 ms")).unwrap_err();
    assert_eq!(err.field(), "inputs.post_time");
}
