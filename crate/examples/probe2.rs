use railimpact::formulas::flat::FlatShape;
use railimpact::model::four_dof::{FourDof, V_EPS_DEFAULT};
use railimpact::presets;
use railimpact::sim::RunSettings;
use railimpact::sweep::*;
use railimpact::units::*;
fn main() {
    let t = presets::table4_2_flat();
    let m = FourDof::new(&t, false, V_EPS_DEFAULT).unwrap();
    let mut rs = RunSettings::default();
    rs.solver.rtol = SWEEP_RTOL;
    for &l in &[0.5, 2.0, 4.0] { for &v in &[5.0, 30.0, 100.0] {
        let f = FlatSpec { shape: FlatShape::Rounded, length_m: l * INCH, radius_m: t.rwhl };
        let s = flat_impact(&m, &f, v * MPH, FLAT_POST_S, &rs).unwrap();
        println!("L {l} V {v}: acc {} rej {} rhs {} ev {} dur {:.1} ms peak {:.1}", s.stats.accepted, s.stats.rejected, s.stats.rhs_evals, s.stats.events, s.t_end_s*1e3, s.peak_fwz_n/KIP);
    }}
}
