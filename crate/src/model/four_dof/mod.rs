//! The simplified 4-DOF wheel/rail impact model, Section 4.1, Table 4-1 (as
//! reconstructed in docs/MODEL.md) with Table 4-2 parameters: car body z_c, wheelset z_a,
//! rail effective mass z_r, tie/ballast mass z_t; z positive up, measured from static
//! equilibrium.
//!
//! State: `[zc, za, zr, zt, vc, va, vr, vt, E_susp, E_contact, E_pad, E_ballast, W_exc]`
//! (m, m/s, J). The last five are quadratures of dissipated energy and of the work done
//! by the excitation (Section 5.1), kept out of the error norm. A run of peaks only (a
//! sweep's cell) integrates the first [`N_MECH`] states alone ([`Impact::peaks_only`]).

mod modes;
mod table;

pub use modes::{mass_matrix, modes, stiffness_matrix, Mode};
pub use table::{Table42, Table42Derived, TABLE42_ROWS};

use crate::error::{Error, Result};
use crate::formulas::{hertz, springs};
use crate::model::excitation::{Excitation, Point};
use crate::model::options::{Coupling, ModelOptions};
use crate::model::system::{ImpactSystem, Lumped, Sample};

/// Number of states.
pub const N: usize = 13;
/// The mechanical states (displacements and velocities), ahead of the quadratures.
pub const N_MECH: usize = 8;
/// The states of a run of peaks only ([`Impact::peaks_only`]).
pub const N_PEAKS: usize = crate::model::system::peaks_only_states(N, N_MECH);

/// The mechanical states of a state of `K` ≥ [`N_MECH`] states (checked at compile time).
#[inline]
fn mechanical<const K: usize>(y: &[f64; K]) -> [f64; N_MECH] {
    const { assert!(K >= N_MECH) };
    std::array::from_fn(|i| y[i])
}

/// Model constants, SI, validated at construction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FourDof {
    /// Car body mass WCAR/g, kg.
    pub mc: f64,
    /// Wheelset effective mass MA, kg.
    pub ma: f64,
    /// Rail effective mass WRT/g, kg.
    pub mr: f64,
    /// Tie/ballast mass WTB/g, kg.
    pub mt: f64,
    /// Spring group stiffness KZ, N/m.
    pub kz: f64,
    /// Snubbing force FSNUB, N.
    pub fsnub: f64,
    /// Regularisation speed of the Coulomb snubber: F = FSNUB·u/√(1 + u²), u = ṡ/v_eps,
    /// m/s (a smooth sign function like tanh, a third of its cost).
    pub v_eps: f64,
    /// Hertz constant K_H (Table 4-1 row 7), N^(2/3)/m.
    pub kh: f64,
    /// Wheel/rail damping CH, N·s/m.
    pub ch: f64,
    /// Rail/tie constant K_r (row 11), N^(1/2)/m.
    pub kr: f64,
    /// Rail/tie damping CR in compression, N·s/m.
    pub cr: f64,
    /// Extension damping over CR (1/5).
    pub cr_ext: f64,
    /// Tie/ballast stiffness KTT, N/m.
    pub kt: f64,
    /// Tie/ballast damping CT, N·s/m.
    pub ct: f64,
    /// Suspension lever R_c (row 6).
    pub rc: f64,
    /// Body coupling ρ (row 5): 2 joint, 1 flats.
    pub rho: f64,
    /// Static wheel load FST, N.
    pub fst: f64,
    /// Static approach ΔZ_H (row 10), m.
    pub dzh: f64,
    /// Static rail/tie deflection ΔZ_r (row 14), m.
    pub dzr: f64,
    /// Static tie/ballast deflection ΔZ_t (row 17), m.
    pub dzt: f64,
    /// Highest linearised natural angular frequency, rad/s (bounds explicit steps).
    pub omega_max: f64,
    /// The readings it was built with (docs/MODEL.md, "Switches"): the snubber law, and
    /// whether the rail/tie damper may pull while the pad is compressed (`false`: the
    /// total rail/tie force is clamped at ≥ 0).
    pub options: ModelOptions,
}

pub use crate::model::options::V_EPS_DEFAULT;

/// Where the excitation sits, which sets how the car body couples to the wheelset
/// (Table 4-1 rows 5-6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DefectSite {
    /// A rail joint: both wheels of the truck side pass it, ρ = 2, R_c = (1 + LBA/G)/4.
    RailJoint,
    /// A defect on the wheel (flat, measured profile): ρ = 1, R_c = 1/2.
    Wheel,
}

impl FourDof {
    /// Builds the model from Table 4-2 rows for a defect at `site` (Table 4-1 rows 5-6)
    /// with today's readings; `v_eps` is the snubber regularisation speed, m/s.
    pub fn new(t: &Table42, site: DefectSite, v_eps: f64) -> Result<FourDof> {
        FourDof::with_options(t, site, &ModelOptions::with_v_eps(v_eps))
    }

    /// Builds the model from Table 4-2 rows for a defect at `site` with the readings of
    /// `opt` (docs/MODEL.md, "Switches"): the coupling terms of Table 4-1 rows 5-6 from
    /// the site unless `opt.coupling` fixes them, masses = weights / `opt.gravity_m_s2`,
    /// K_H of row 7 from the table (KEH/FREF^(1/3)) or from the contact geometry.
    pub fn with_options(t: &Table42, site: DefectSite, opt: &ModelOptions) -> Result<FourDof> {
        let joint = match opt.coupling {
            Coupling::Auto => site == DefectSite::RailJoint,
            Coupling::Joint => true,
            Coupling::Wheel => false,
        };
        let g = opt.gravity_m_s2;
        let v_eps = opt.v_eps;
        let kh = opt
            .contact
            .hertz_constant(t.hertz_constant(), t.rwhl, t.fst)?;
        let kr = t.rail_tie_constant();
        let m = FourDof {
            mc: t.wcar / g,
            ma: t.ma,
            mr: t.wrt / g,
            mt: t.wtb / g,
            kz: t.kz,
            fsnub: t.fsnub,
            v_eps,
            kh,
            ch: t.ch,
            kr,
            cr: t.cr,
            cr_ext: t.cr_extension_ratio,
            kt: t.ktt,
            ct: t.ct,
            rc: if joint {
                (1.0 + t.lba / t.gauge) / 4.0
            } else {
                0.5
            },
            rho: if joint { 2.0 } else { 1.0 },
            fst: t.fst,
            dzh: hertz::static_approach(t.fst, kh),
            dzr: 2.0 * t.fst.sqrt() / kr,
            dzt: t.fst / t.ktt,
            omega_max: 0.0,
            options: *opt,
        };
        let mut m = m;
        m.omega_max = modes(&m)
            .iter()
            .map(|md| md.frequency_hz * std::f64::consts::TAU)
            .fold(0.0, f64::max);
        m.check()?;
        Ok(m)
    }

    fn check(&self) -> Result<()> {
        let all = [
            self.mc,
            self.ma,
            self.mr,
            self.mt,
            self.kz,
            self.fsnub,
            self.v_eps,
            self.kh,
            self.ch,
            self.kr,
            self.cr,
            self.cr_ext,
            self.kt,
            self.ct,
            self.rc,
            self.rho,
            self.fst,
            self.dzh,
            self.dzr,
            self.dzt,
        ];
        if !(self.mc > 0.0 && self.mr > 0.0 && self.mt > 0.0) {
            return Err(Error::invalid(
                "gravity",
                "must give positive, finite masses (a positive acceleration in m/s²)",
            ));
        }
        if all.iter().any(|v| !v.is_finite()) {
            return Err(Error::invalid(
                "vehicle_track",
                "the parameters give a non-finite model constant",
            ));
        }
        if self.v_eps <= 0.0 {
            return Err(Error::invalid("solver.snub_v_eps", "must be positive"));
        }
        Ok(())
    }

    /// Tangent contact stiffness at the static load, N/m.
    pub fn k_contact(&self) -> f64 {
        self.kh * self.fst.cbrt()
    }

    /// Tangent rail/tie stiffness at the static load, N/m.
    pub fn k_pad(&self) -> f64 {
        self.kr * self.fst.sqrt()
    }

    /// Track stiffness under the wheel at the static load: rail/tie pad and tie/ballast
    /// in series, N/m.
    pub fn track_stiffness(&self) -> f64 {
        springs::series(&[self.k_pad(), self.kt])
    }

    /// The forces at (t, y) for excitation point `e`, from the mechanical states of `y`.
    #[inline]
    pub fn forces<const K: usize>(&self, y: &[f64; K], e: &Point) -> Forces {
        let [zc, za, zr, zt, vc, va, vr, vt] = mechanical(y);
        // row 5: suspension, Coulomb snubbing regularised
        let s = self.rc * za - self.rho * zc;
        let sd = self.rc * va - self.rho * vc;
        let snub = self.options.snubber.force(self.fsnub, sd / self.v_eps);
        let fkz = self.kz * s + snub;
        // rows 7-9: Hertz contact, never tensile
        let dzw = zr - za + e.ez + self.dzh;
        let dzwd = vr - va + e.ezd;
        let fh = hertz::force(self.kh, dzw);
        let fwz_raw = if dzw > 0.0 { fh + self.ch * dzwd } else { dzw };
        let fwz = fwz_raw.max(0.0);
        // rows 11-15: stiffening rail/tie spring, no tension, 1/5 damping in extension;
        // the total clamped at ≥ 0 unless the damper may pull (then only a separated pad
        // carries nothing, and the event is the separation itself)
        let kj = self.kr * e.kfac;
        let dztr = zt - zr + self.dzr;
        let dztrd = vt - vr;
        let fr = if dztr > 0.0 {
            let u = 0.5 * kj * dztr;
            u * u
        } else {
            0.0
        };
        let c = if dztrd > 0.0 {
            self.cr
        } else {
            self.cr * self.cr_ext
        };
        let (ftr_raw, ftr) = if self.options.pad_damper_may_pull {
            (dztr, if dztr > 0.0 { fr + c * dztrd } else { 0.0 })
        } else {
            let raw = if dztr > 0.0 { fr + c * dztrd } else { dztr };
            (raw, raw.max(0.0))
        };
        // rows 16-17: linear tie/ballast
        let ftt = self.kt * (self.dzt - zt) - self.ct * vt;
        Forces {
            fkz,
            snub,
            sd,
            fwz,
            fwz_raw,
            fh,
            dzwd,
            ftr,
            ftr_raw,
            fr,
            dztr,
            dztrd,
            kj,
            ftt,
        }
    }

    /// Mechanical energy of the model (J): kinetic energy with the body's
    /// energy-consistent mass ρ·M_c/4 (the body row reads M_c/4 · z̈_c = F_kz while the
    /// spring acts through ρ), spring energies and the static-load potential F_st·z_a.
    pub fn energy<const K: usize>(&self, y: &[f64; K], e: &Point) -> f64 {
        let [zc, za, zr, zt, vc, va, vr, vt] = mechanical(y);
        let ke = 0.5 * (self.rho * self.mc / 4.0) * vc * vc
            + 0.5 * self.ma * va * va
            + 0.5 * self.mr * vr * vr
            + 0.5 * self.mt * vt * vt;
        let s = self.rc * za - self.rho * zc;
        let dzw = zr - za + e.ez + self.dzh;
        let uh = hertz::energy(self.kh, dzw);
        let dztr = zt - zr + self.dzr;
        let kj = self.kr * e.kfac;
        let ur = if dztr > 0.0 {
            kj * kj * dztr.powi(3) / 12.0
        } else {
            0.0
        };
        let db = self.dzt - zt;
        ke + 0.5 * self.kz * s * s + uh + ur + 0.5 * self.kt * db * db + self.fst * za
    }
}

/// All forces of one instant (N), with the pieces the energy account needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forces {
    /// Suspension force per spring group F_kz.
    pub fkz: f64,
    /// Its snubbing part.
    pub snub: f64,
    /// Suspension stroke rate ṡ, m/s.
    pub sd: f64,
    /// Wheel/rail force F_wz ≥ 0.
    pub fwz: f64,
    /// Unclamped contact force (spring + damper), or the approach (m) when apart: its
    /// sign change is the contact loss/regain event.
    pub fwz_raw: f64,
    /// Hertz spring part.
    pub fh: f64,
    /// Contact closing rate, m/s.
    pub dzwd: f64,
    /// Rail/tie (tie-plate) force F_tr ≥ 0.
    pub ftr: f64,
    /// Unclamped rail/tie force, or deflection when separated (event); the deflection
    /// throughout when the damper may pull.
    pub ftr_raw: f64,
    /// Rail/tie spring part.
    pub fr: f64,
    /// Rail/tie deflection, m.
    pub dztr: f64,
    /// Its rate, m/s.
    pub dztrd: f64,
    /// Current rail/tie constant K_J.
    pub kj: f64,
    /// Tie/ballast (ballast) force F_tt.
    pub ftt: f64,
}

/// The model under an excitation: the ODE the solver integrates, of `K` states: all
/// [`N`] ([`Impact::new`]: the energy account of Section 5.1 with the motion) or the
/// [`N_MECH`] mechanical ones ([`Impact::peaks_only`]: a run of peaks only, such as a
/// sweep's cell, where the five quadratures were more than a third of each step's
/// arithmetic). The quadratures never feed back and stay out of the error norm, so both
/// give the same motion, forces and steps to the bit.
pub struct Impact<'a, const K: usize = N> {
    pub model: &'a FourDof,
    pub exc: &'a Excitation,
}

impl<'a> Impact<'a> {
    /// The model with its energy account.
    pub fn new(model: &'a FourDof, exc: &'a Excitation) -> Self {
        Impact { model, exc }
    }
}

impl<'a> Impact<'a, N_PEAKS> {
    /// The model for a run of peaks only: its motion alone, without the energy account
    /// ([`N_PEAKS`]: all states in the compact build).
    pub fn peaks_only(model: &'a FourDof, exc: &'a Excitation) -> Self {
        Impact { model, exc }
    }
}

impl<const K: usize> Lumped<K> for Impact<'_, K> {
    type Forces = Forces;

    fn excitation(&self) -> &Excitation {
        self.exc
    }

    #[inline]
    fn forces(&self, y: &[f64; K], e: &Point) -> Forces {
        self.model.forces(y, e)
    }

    /// Table 4-1's equations of motion and, with all [`N`] states, the energy quadratures
    /// of Section 5.1 at state `y` with the excitation `e` and the forces `f` there.
    #[inline]
    fn derivative(&self, y: &[f64; K], e: &Point, f: &Forces) -> [f64; K] {
        const { assert!(K == N || K == N_MECH) };
        let m = self.model;
        let ac = 4.0 * f.fkz / m.mc;
        let aa = (f.fwz - m.fst - m.rc * f.fkz) / m.ma;
        let ar = (f.ftr - f.fwz) / m.mr;
        let at = (f.ftt - f.ftr) / m.mt;
        let mut d = [0.0; K];
        d[..N_MECH].copy_from_slice(&[y[4], y[5], y[6], y[7], ac, aa, ar, at]);
        if K == N {
            // dissipation: (actual force − spring force) × closing rate, ≥ 0 for every
            // element
            let d_susp = f.snub * f.sd;
            let d_contact = (f.fwz - f.fh) * f.dzwd;
            let d_pad = (f.ftr - f.fr) * f.dztrd;
            let d_ballast = m.ct * y[7] * y[7];
            // work of the excitation: contact force on the moving geometry, plus the
            // energy a time-varying joint stiffness puts into the rail/tie spring (∂U/∂t)
            let dur_dt = if f.dztr > 0.0 {
                f.kj * (m.kr * e.kfac_d) * f.dztr.powi(3) / 6.0
            } else {
                0.0
            };
            let w_exc = f.fwz * e.ezd + dur_dt;
            d[N_MECH..].copy_from_slice(&[d_susp, d_contact, d_pad, d_ballast, w_exc]);
        }
        d
    }

    /// What a run reports at state `y` with the excitation `e` and the forces `f` there.
    #[inline]
    fn sample_of(&self, y: &[f64; K], e: &Point, f: &Forces) -> Sample {
        Sample {
            wheel_rail_n: f.fwz,
            rail_tie_n: f.ftr,
            foundation_n: f.ftt,
            suspension_n: f.fkz,
            geometry_error_m: e.ez,
            displacements_m: [y[0], y[1], y[2], y[3]],
        }
    }

    /// The event functions from the forces: contact (the unclamped wheel/rail force) and
    /// the rail/tie pad (its unclamped force, or its deflection when the damper may pull).
    #[inline]
    fn event_values(f: &Forces, out: &mut [f64]) {
        out[0] = f.fwz_raw;
        out[1] = f.ftr_raw;
    }

    fn scales(&self) -> [f64; K] {
        let m = self.model;
        let p = m.dzh;
        let w = (m.k_contact() * (1.0 / m.ma + 1.0 / m.mr)).sqrt();
        let v = p * w;
        let all = [p, p, p, p, v, v, v, v, 1.0, 1.0, 1.0, 1.0, 1.0];
        std::array::from_fn(|i| all[i])
    }

    fn error_controlled(&self) -> usize {
        N_MECH
    }

    fn event_count(&self) -> usize {
        2
    }
}

impl<const K: usize> ImpactSystem<K> for Impact<'_, K> {
    const ENERGY_ACCOUNT: bool = K == N;
    fn energy(&self, t: f64, y: &[f64; K]) -> f64 {
        self.model.energy(y, &self.exc.at(t))
    }
    fn static_load(&self) -> f64 {
        self.model.fst
    }
    fn omega_max(&self) -> f64 {
        self.model.omega_max
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;
    use crate::solver::Ode;

    #[test]
    fn static_state_is_an_exact_equilibrium() {
        for (t, site) in [
            (presets::table4_2_joint(), DefectSite::RailJoint),
            (presets::table4_2_flat(), DefectSite::Wheel),
            (presets::table4_2_flat_empty(), DefectSite::Wheel),
        ] {
            let m = FourDof::new(&t, site, V_EPS_DEFAULT).unwrap();
            let exc = Excitation::new(20.0, vec![]);
            let sys = Impact::new(&m, &exc);
            let d = sys.rhs(0.0, &[0.0; N]);
            for (i, a) in d.iter().take(8).enumerate() {
                // accelerations relative to g: round-off only
                assert!(a.abs() < 1e-9 * 9.81, "state {i}: {a}");
            }
        }
    }
}
