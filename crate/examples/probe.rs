use railimpact::formulas::flat::FlatShape;
use railimpact::model::four_dof::{FourDof, V_EPS_DEFAULT};
use railimpact::presets;
use railimpact::sim::RunSettings;
use railimpact::sweep::*;
use railimpact::units::*;
fn main() {
    let rs = RunSettings::default();
    let t = presets::table4_2_joint();
    let m = FourDof::new(&t, true, V_EPS_DEFAULT).unwrap();
    for mph in [10.0, 30.0, 50.0, 65.0, 80.0] {
        let tm = std::time::Instant::now();
        let (s, _) = joint_passage(&m, &presets::joint50(), mph * MPH, &rs).unwrap();
        let j = s.joint.unwrap();
        let gap = presets::joint50().gap_m() / (mph * MPH);
        println!("joint {mph} mph: P1 {:.1} kip at +{:.3} ms, tieplate {:.1}, P2 {:.1} kip (raw {:.1}) at +{:.2} ms after P1; steps {} ev {} {:?}",
            j.p1_n / KIP, (j.t_p1_s - gap) * 1e3, j.p1_tieplate_n / KIP, j.p2_n / KIP, j.p2_raw_n / KIP, (j.t_p2_s - j.t_p1_s) * 1e3, s.stats.accepted, s.stats.events, tm.elapsed());
    }
    let e = presets::table4_2_flat_empty();
    let me = FourDof::new(&e, false, V_EPS_DEFAULT).unwrap();
    let f1 = FlatSpec { shape: FlatShape::Rounded, length_m: INCH, radius_m: e.rwhl };
    let tm = std::time::Instant::now();
    let s = flat_impact(&me, &f1, 55.0 * MPH, FLAT_POST_S, &rs).unwrap();
    println!("1in empty 55: peak {:.1} kip pulse {:.2} ms zero {:?} steps {} {:?} energy bal {:.2e}", s.peak_fwz_n / KIP, s.pulse_s * 1e3, s.zero_load, s.stats.accepted, tm.elapsed(), s.energy.balance_error());
    let l = presets::table4_2_flat();
    let ml = FourDof::new(&l, false, V_EPS_DEFAULT).unwrap();
    for (len, mm, name) in [(1.0, &me, "empty"), (2.0, &me, "empty"), (3.0, &me, "empty"), (2.0, &ml, "loaded"), (3.0, &ml, "loaded")] {
        let f = FlatSpec { shape: FlatShape::Rounded, length_m: len * INCH, radius_m: e.rwhl };
        let r = liftoff_speed(mm, &f, 2.0 * MPH, 120.0 * MPH, 60, 0.05 * MPH, &rs, &mut || true).unwrap();
        println!("liftoff {len} in {name}: {:?} mph", r.critical_m_s.map(|v| v / MPH));
    }
}
