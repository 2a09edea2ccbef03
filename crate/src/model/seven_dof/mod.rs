//! The 7-DOF concrete-tie impact model, Section 4.1 (Figure 4-1, Eqs 17-28, Table 4-3),
//! as reconstructed in docs/MODEL.md: car body (one side of one truck), side frame in
//! bounce and pitch, half-wheelset, rail, tie, ballast — plus the tie's first four
//! free-free bending modes by the mode-acceleration method (one rail: the rail seat
//! moves as w = z_t + Σ φ_n(L_o) q_n, Eqs 25-26 with φ(L_t − L_o) terms dropped).
//!
//! State: `[zc, zs, θs, za, zr, zt, zb, q1..q4, velocities (11), E_vehicle, E_contact,
//! E_pad, E_foundation, W_exc]` (m, rad, m/s, rad/s, J); a run of peaks only integrates
//! the first [`N_MECH`] (the motion, [`Impact7::peaks_only`]).

mod modes;
mod table;

pub use modes::modes;
pub use table::{Table43, TABLE43_ROWS};

use crate::error::{Error, Result};
use crate::formulas::{hertz, springs};
use crate::model::excitation::{Excitation, Point};
use crate::model::options::{Coupling, ModelOptions};
use crate::model::system::{ImpactSystem, Lumped, Sample};

/// Positions (7 bodies + 4 tie modes).
pub const NQ: usize = 11;
/// States.
pub const N: usize = 2 * NQ + 5;
/// The mechanical states (positions and velocities), ahead of the quadratures.
pub const N_MECH: usize = 2 * NQ;
/// The states of a run of peaks only ([`Impact7::peaks_only`]).
pub const N_PEAKS: usize = crate::model::system::peaks_only_states(N, N_MECH);

/// Model constants of the 7-DOF model, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SevenDof {
    pub mc: f64,
    pub ms: f64,
    pub js: f64,
    pub ma: f64,
    pub mr: f64,
    pub mt: f64,
    pub mb: f64,
    /// Secondary per side (stiffness, damping, snubbing).
    pub k2: f64,
    pub c2: f64,
    pub snub2: f64,
    pub v_eps: f64,
    /// Primary + bearing at each wheel (series), and at the other wheel of the side frame
    /// (also in series with its contact and the track).
    pub kp: f64,
    pub cp: f64,
    pub kp_far: f64,
    /// Half axle spacing, m.
    pub arm: f64,
    pub kthe: f64,
    pub cthe: f64,
    pub kh: f64,
    pub ch: f64,
    pub kr: f64,
    pub cr: f64,
    pub cr_ext: f64,
    pub k_clip: f64,
    pub ftrup: f64,
    pub ktt: f64,
    pub ctt: f64,
    pub kb: f64,
    pub cb: f64,
    pub omega: [f64; 4],
    pub zeta: [f64; 4],
    pub phi: [f64; 4],
    pub fst: f64,
    pub dzh: f64,
    pub dzr: f64,
    pub omega_max: f64,
    /// The readings it was built with (docs/MODEL.md, "Switches").
    pub options: ModelOptions,
}

/// Two springs in series, N/m; a non-positive one disconnects the path (0).
fn series(a: f64, b: f64) -> f64 {
    if a <= 0.0 || b <= 0.0 {
        0.0
    } else {
        1.0 / (1.0 / a + 1.0 / b)
    }
}

/// The readings the 7-DOF model refuses (they switch 4-DOF terms only).
fn check_options(opt: &ModelOptions) -> Result<()> {
    if opt.coupling != Coupling::Auto {
        return Err(Error::invalid(
            "suspension_coupling",
            "applies to the 4-DOF model only (Table 4-1 rows 5-6); the 7-DOF side frame carries both wheels, use \"auto\"",
        ));
    }
    if opt.pad_damper_may_pull {
        return Err(Error::invalid(
            "pad_damper_may_pull",
            "applies to the 4-DOF model only; the 7-DOF pad already carries tension up to FTRUP through its clip",
        ));
    }
    Ok(())
}

impl SevenDof {
    /// Builds the model from Table 4-3 rows (docs/MODEL.md gives each reading) with
    /// today's readings; `v_eps` is the snubber regularisation speed, m/s.
    pub fn new(t: &Table43, v_eps: f64) -> Result<SevenDof> {
        SevenDof::with_options(t, &ModelOptions::with_v_eps(v_eps))
    }

    /// Builds the model with the readings of `opt` (docs/MODEL.md, "Switches"): masses =
    /// weights / `opt.gravity_m_s2`, K_H from the table (KH·FST^(1/3) = KEH at FREF) or
    /// from the contact geometry, the snubber law. The 4-DOF coupling terms (Table 4-1
    /// rows 5-6) and the clamp of the 4-DOF rail/tie force have no counterpart here (one
    /// side frame carries both wheels; the pad clip holds tension up to FTRUP), so
    /// switching them is refused.
    pub fn with_options(t: &Table43, opt: &ModelOptions) -> Result<SevenDof> {
        check_options(opt)?;
        let mut m = SevenDof::constants(t, opt)?;
        if m.kp <= 0.0 {
            return Err(Error::invalid(
                "vehicle_track.kz1",
                "primary and bearing stiffness must be positive",
            ));
        }
        m.omega_max = modes(&m)
            .iter()
            .map(|md| md.frequency_hz * std::f64::consts::TAU)
            .fold(0.0, f64::max);
        let all = [
            m.mc,
            m.ms,
            m.js,
            m.kh,
            m.kr,
            m.dzh,
            m.dzr,
            m.kp_far,
            m.omega_max,
        ];
        if all.iter().any(|v| !v.is_finite()) {
            return Err(Error::invalid(
                "vehicle_track",
                "the parameters give a non-finite model constant",
            ));
        }
        Ok(m)
    }

    /// The model constants from Table 4-3 rows with the readings of `opt` (ω_max not
    /// yet known: 0).
    fn constants(t: &Table43, opt: &ModelOptions) -> Result<SevenDof> {
        let g = opt.gravity_m_s2;
        let v_eps = opt.v_eps;
        let kh = opt
            .contact
            .hertz_constant(t.keh / t.fref.cbrt(), t.rwhl, t.fst)?;
        let kr = t.krr / t.fref.sqrt();
        let kp = series(t.kz1 / 4.0, t.kbrg);
        let cp = series(t.cz1 / 4.0, t.cbrg);
        let k_contact = kh * t.fst.cbrt();
        let k_pad = kr * t.fst.sqrt();
        let track = springs::series(&[k_pad, t.ktt, t.kb]);
        Ok(SevenDof {
            mc: t.wcar / 4.0 / g,
            ms: (t.wsf + 0.5 * t.wtrf) / g,
            js: t.pjsf,
            ma: t.ma,
            mr: t.wrt / g,
            mt: t.wtie / g,
            mb: t.wb / g,
            k2: 0.5 * t.kz2,
            c2: 0.5 * t.cz2,
            snub2: t.fsnub2,
            v_eps,
            kp,
            cp,
            kp_far: springs::series(&[kp, k_contact, track]),
            arm: 0.5 * t.la,
            kthe: t.kthe,
            cthe: t.cthe,
            kh,
            ch: t.chm,
            kr,
            cr: t.cre,
            cr_ext: t.cre_extension_ratio,
            k_clip: k_pad,
            ftrup: t.ftrup,
            ktt: t.ktt,
            ctt: t.ctt,
            kb: t.kb,
            cb: t.cb,
            omega: [t.omega1, t.omega2, t.omega3, t.omega4],
            zeta: [t.zeta1, t.zeta2, t.zeta3, t.zeta4],
            phi: [t.phild1, t.phild2, t.phild3, t.phild4],
            fst: t.fst,
            dzh: hertz::static_approach(t.fst, kh),
            dzr: 2.0 * t.fst.sqrt() / kr,
            omega_max: 0.0,
            options: *opt,
        })
    }

    /// Tangent contact stiffness at FST, N/m.
    pub fn k_contact(&self) -> f64 {
        self.kh * self.fst.cbrt()
    }

    /// Tangent pad stiffness at FST, N/m.
    pub fn k_pad(&self) -> f64 {
        self.kr * self.fst.sqrt()
    }

    /// Track stiffness under the wheel at FST: pad, tie/ballast and ballast in series,
    /// N/m.
    pub fn track_stiffness(&self) -> f64 {
        springs::series(&[self.k_pad(), self.ktt, self.kb])
    }

    /// Pad force law (spring part) at deflection d: stiffening (½K d)² in compression,
    /// linear clip stiffness in tension up to FTRUP; and its potential energy.
    #[inline]
    fn pad_spring(&self, kj: f64, d: f64) -> (f64, f64) {
        if d > 0.0 {
            let u = 0.5 * kj * d;
            (u * u, kj * kj * d * d * d / 12.0)
        } else {
            let f = self.k_clip * d;
            if -f <= self.ftrup {
                (f, 0.5 * self.k_clip * d * d)
            } else {
                let d0 = self.ftrup / self.k_clip;
                (
                    -self.ftrup,
                    0.5 * self.k_clip * d0 * d0 + self.ftrup * (-d - d0),
                )
            }
        }
    }

    /// The element forces at state `y` (m, rad, m/s) under excitation point `e`, N and
    /// N·m: the rail seat moves as w = z_t + Σ φ_n(L_o) q_n (Eq 21's rail-seat term with
    /// the mode shapes of Eqs 22-23 evaluated at L_o, one rail: the φ(L_t − L_o) terms
    /// dropped as the report does after Eq 28); the contact is the Hertz spring of the
    /// 4-DOF model (Table 4-1 rows 7-9), the pad stiffens as (½K_r·d)² in compression.
    ///
    /// Always inlined, here and in [`Lumped::forces`]: each caller (a stage, a step's end,
    /// a sample, the energy) reads a few of the twenty results, and inlined the compiler
    /// drops the rest. Called out of line it built all twenty through memory (31 % of a
    /// 7-DOF sweep cell's instructions); inlined, a cell takes 14 % fewer instructions
    /// and 10 % less time, the same cells to the bit (callgrind and `railimpact bench`).
    /// Not in the `compact` build (the page's small wasm, which runs no time-domain kind):
    /// 3.4 KB there for nothing. The 4-DOF's `forces` stays `inline`: forced there, a cell
    /// took 4 % more instructions.
    #[cfg_attr(not(feature = "compact"), inline(always))]
    #[cfg_attr(feature = "compact", inline)]
    fn forces<const K: usize>(&self, y: &[f64; K], e: &Point) -> Forces7 {
        const { assert!(K >= N_MECH) };
        let q = &y[..NQ];
        let v = &y[NQ..2 * NQ];
        let (zc, zs, th, za, zr, zt, zb) = (q[0], q[1], q[2], q[3], q[4], q[5], q[6]);
        let (vc, vs, vth, va, vr, vt, vb) = (v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
        // rail-seat motion with the tie bending modes
        let mut w = zt;
        let mut wd = vt;
        for n in 0..4 {
            w += self.phi[n] * q[7 + n];
            wd += self.phi[n] * v[7 + n];
        }
        // secondary (body ↔ side frame), with optional Coulomb snubbing
        let snub = self
            .options
            .snubber
            .force(self.snub2, (vs - vc) / self.v_eps);
        let f2 = self.k2 * (zs - zc) + self.c2 * (vs - vc) + snub;
        // primary + bearing at the impacted wheel (journal at +arm) and the far wheel
        let zj1 = zs + self.arm * th;
        let vj1 = vs + self.arm * vth;
        let fp1 = self.kp * (za - zj1) + self.cp * (va - vj1);
        let zj2 = zs - self.arm * th;
        let vj2 = vs - self.arm * vth;
        let fp2 = -self.kp_far * zj2 - self.cp * vj2;
        let mth = -self.kthe * th - self.cthe * vth;
        // contact
        let dzw = zr - za + e.ez + self.dzh;
        let dzwd = vr - va + e.ezd;
        let fh = hertz::force(self.kh, dzw);
        let fwz_raw = if dzw > 0.0 { fh + self.ch * dzwd } else { dzw };
        let fwz = fwz_raw.max(0.0);
        // pad (rail ↔ rail seat), clip holds up to FTRUP in tension
        let kj = self.kr * e.kfac;
        let d = w - zr + self.dzr;
        let dd = wd - vr;
        let (fr, ur) = self.pad_spring(kj, d);
        let c = if dd > 0.0 {
            self.cr
        } else {
            self.cr * self.cr_ext
        };
        let ftr = (fr + c * dd).max(-self.ftrup);
        // tie ↔ ballast at the rail seat, ballast ↔ subgrade
        let ftb = self.fst + self.ktt * (zb - w) + self.ctt * (vb - wd);
        let fbg = self.fst - self.kb * zb - self.cb * vb;
        Forces7 {
            f2,
            snub,
            s2d: vs - vc,
            fp1,
            fp2,
            mth,
            fwz,
            fwz_raw,
            fh,
            dzwd,
            ftr,
            fr,
            ur,
            d,
            dd,
            kj,
            ftb,
            fbg,
            w,
            wd,
        }
    }

    /// Mechanical energy (J) of the state: the kinetic energy T and potential V of the
    /// Lagrange equation (Eq 17), with each tie mode's strain energy ½ω_n²M_t q_n²
    /// (Eq 19 integrated with Eq 24c and Eq 27).
    pub fn energy<const K: usize>(&self, y: &[f64; K], e: &Point) -> f64 {
        let f = self.forces(y, e);
        let q = &y[..NQ];
        let v = &y[NQ..2 * NQ];
        let masses = [
            self.mc, self.ms, self.js, self.ma, self.mr, self.mt, self.mb, self.mt, self.mt,
            self.mt, self.mt,
        ];
        let ke: f64 = masses.iter().zip(v).map(|(m, v)| 0.5 * m * v * v).sum();
        let (zc, zs, th, za, zr) = (q[0], q[1], q[2], q[3], q[4]);
        let zj1 = zs + self.arm * th;
        let zj2 = zs - self.arm * th;
        let dzw = zr - za + e.ez + self.dzh;
        let uh = hertz::energy(self.kh, dzw);
        let db = self.fst / self.ktt + q[6] - f.w;
        let dg = self.fst / self.kb - q[6];
        let modal: f64 = (0..4)
            .map(|n| 0.5 * self.omega[n].powi(2) * self.mt * q[7 + n].powi(2))
            .sum();
        ke + 0.5 * self.k2 * (zs - zc).powi(2)
            + 0.5 * self.kp * (za - zj1).powi(2)
            + 0.5 * self.kp_far * zj2 * zj2
            + 0.5 * self.kthe * th * th
            + uh
            + f.ur
            + 0.5 * self.ktt * db * db
            + 0.5 * self.kb * dg * dg
            + modal
            + self.fst * za
    }
}

/// The element forces of one instant of the 7-DOF model (N, N·m) with the deflections
/// and rates the equations of motion and the energy account need; read inside this
/// module only (the run sees them through [`Sample`]).
#[derive(Debug, Clone, Copy)]
pub struct Forces7 {
    f2: f64,
    snub: f64,
    s2d: f64,
    fp1: f64,
    fp2: f64,
    mth: f64,
    fwz: f64,
    fwz_raw: f64,
    fh: f64,
    dzwd: f64,
    ftr: f64,
    fr: f64,
    ur: f64,
    d: f64,
    dd: f64,
    kj: f64,
    ftb: f64,
    fbg: f64,
    w: f64,
    wd: f64,
}

/// The 7-DOF model under an excitation, of `K` states: all [`N`] ([`Impact7::new`]: with
/// the energy account) or the [`N_MECH`] of the motion ([`Impact7::peaks_only`]: peaks
/// only; the same motion, forces and steps to the bit, the quadratures never feeding
/// back nor entering the error norm).
pub struct Impact7<'a, const K: usize = N> {
    pub model: &'a SevenDof,
    pub exc: &'a Excitation,
}

impl<'a> Impact7<'a> {
    /// The model with its energy account.
    pub fn new(model: &'a SevenDof, exc: &'a Excitation) -> Self {
        Impact7 { model, exc }
    }
}

impl<'a> Impact7<'a, N_PEAKS> {
    /// The model for a run of peaks only: its motion alone, without the energy account
    /// ([`N_PEAKS`]: all states in the compact build).
    pub fn peaks_only(model: &'a SevenDof, exc: &'a Excitation) -> Self {
        Impact7 { model, exc }
    }
}

impl<const K: usize> Lumped<K> for Impact7<'_, K> {
    type Forces = Forces7;

    fn excitation(&self) -> &Excitation {
        self.exc
    }

    // always inlined as `SevenDof::forces` is (its doc says why)
    #[cfg_attr(not(feature = "compact"), inline(always))]
    #[cfg_attr(feature = "compact", inline)]
    fn forces(&self, y: &[f64; K], e: &Point) -> Forces7 {
        self.model.forces(y, e)
    }

    /// The equations of motion at state `y` with the excitation `e` and the forces `f`
    /// there (Lagrange, Eq 17): body, side frame bounce and pitch,
    /// wheelset, rail, rigid tie (Eq 26 for one rail, z̄_t = z_t) and ballast, then the
    /// tie bending modes (Eq 25: M_t q̈_n + 2ζ_nω_nM_t q̇_n + ω_n²M_t q_n = φ_n(L_o)·(F_B −
    /// F_R), the generalized force of Eq 21, with ω_n from Eq 27 and ζ_n from Eq 28
    /// given as Table 4-3 rows), then, with all [`N`] states, the energy quadratures
    /// (Eq 20's modal damping among them). State and derivatives in m, rad, m/s, rad/s, J.
    #[inline]
    fn derivative(&self, y: &[f64; K], e: &Point, f: &Forces7) -> [f64; K] {
        const { assert!(K == N || K == N_MECH) };
        let m = self.model;
        let mut d = [0.0; K];
        d[..NQ].copy_from_slice(&y[NQ..2 * NQ]);
        let a = &mut d[NQ..2 * NQ];
        a[0] = f.f2 / m.mc;
        a[1] = (f.fp1 + f.fp2 - f.f2) / m.ms;
        a[2] = (m.arm * f.fp1 - m.arm * f.fp2 + f.mth) / m.js;
        a[3] = (f.fwz - m.fst - f.fp1) / m.ma;
        a[4] = (f.ftr - f.fwz) / m.mr;
        a[5] = (f.ftb - f.ftr) / m.mt;
        a[6] = (f.fbg - f.ftb) / m.mb;
        // net force on the rail seat (the static preloads of both cancel)
        let net = f.ftb - f.ftr;
        for n in 0..4 {
            let (qn, vn) = (y[7 + n], y[NQ + 7 + n]);
            a[7 + n] = -2.0 * m.zeta[n] * m.omega[n] * vn - m.omega[n] * m.omega[n] * qn
                + m.phi[n] * net / m.mt;
        }
        if K == N {
            self.energy_rates(y, e, f, &mut d[N_MECH..]);
        }
        d
    }

    /// What a run reports at state `y` with the excitation `e` and the forces `f` there.
    #[inline]
    fn sample_of(&self, y: &[f64; K], e: &Point, f: &Forces7) -> Sample {
        Sample {
            wheel_rail_n: f.fwz,
            rail_tie_n: f.ftr,
            foundation_n: f.fbg,
            suspension_n: f.fp1,
            geometry_error_m: e.ez,
            displacements_m: [y[0], y[3], y[4], y[5]],
        }
    }

    /// The event functions from the forces: contact (the unclamped wheel/rail force) and
    /// the rail/tie pad's deflection.
    #[inline]
    fn event_values(f: &Forces7, out: &mut [f64]) {
        out[0] = f.fwz_raw;
        out[1] = f.d;
    }

    fn scales(&self) -> [f64; K] {
        let m = self.model;
        let p = m.dzh;
        let w = (m.k_contact() * (1.0 / m.ma + 1.0 / m.mr)).sqrt();
        let mut s = [1.0; K];
        for (i, v) in s.iter_mut().enumerate().take(2 * NQ) {
            let base = if i % NQ == 2 { p / m.arm } else { p };
            *v = if i < NQ { base } else { base * w };
        }
        s
    }

    fn error_controlled(&self) -> usize {
        N_MECH
    }

    fn event_count(&self) -> usize {
        2
    }
}

impl<const K: usize> Impact7<'_, K> {
    /// The rates of the energy quadratures into `d` (five).
    #[inline]
    fn energy_rates(&self, y: &[f64; K], e: &Point, f: &Forces7, d: &mut [f64]) {
        let m = self.model;
        // energy account (≥ 0 each): vehicle, contact, pad, foundation; excitation work
        let v = &y[NQ..2 * NQ];
        let vj1 = v[1] + m.arm * v[2];
        let vj2 = v[1] - m.arm * v[2];
        let rel2 = v[1] - v[0];
        let d_vehicle = m.c2 * rel2 * rel2
            + f.snub * f.s2d
            + m.cp * (v[3] - vj1).powi(2)
            + m.cp * vj2 * vj2
            + m.cthe * v[2] * v[2];
        let d_contact = (f.fwz - f.fh) * f.dzwd;
        let d_pad = (f.ftr - f.fr) * f.dd;
        let modal_d: f64 = (0..4)
            .map(|n| 2.0 * m.zeta[n] * m.omega[n] * m.mt * y[NQ + 7 + n].powi(2))
            .sum();
        let d_found = m.ctt * (v[6] - f.wd).powi(2) + m.cb * v[6] * v[6] + modal_d;
        let dur_dt = if f.d > 0.0 {
            f.kj * (m.kr * e.kfac_d) * f.d.powi(3) / 6.0
        } else {
            0.0
        };
        d.copy_from_slice(&[d_vehicle, d_contact, d_pad, d_found, f.fwz * e.ezd + dur_dt]);
    }
}

impl<const K: usize> ImpactSystem<K> for Impact7<'_, K> {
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
    use crate::model::options::V_EPS_DEFAULT;
    use crate::presets;

    /// The early stop's energy bound (`model::settle`) needs every element dissipative:
    /// the pad with its clip as well, in compression, in tension and where the clip holds.
    #[test]
    fn the_pad_and_its_clip_never_add_energy() {
        let m = SevenDof::new(&presets::freight_on_concrete(), V_EPS_DEFAULT).unwrap();
        let e = Point {
            ez: 0.0,
            ezd: 0.0,
            kfac: 1.0,
            kfac_d: 0.0,
        };
        let d0 = m.ftrup / m.k_clip;
        let (mut clipped, mut worst) = (0, f64::INFINITY);
        for i in 0..=200 {
            // deflection from 4 clip lengths of tension to 3 static deflections
            let d = -4.0 * d0 + (3.0 * m.dzr + 4.0 * d0) * i as f64 / 200.0;
            for j in 0..=40 {
                let rate = -2.0 + 4.0 * j as f64 / 40.0; // m/s
                let mut y = [0.0; N];
                y[4] = m.dzr - d; // rail: d = w − z_r + ΔZ_r with the tie at rest
                y[NQ + 4] = -rate;
                let f = m.forces(&y, &e);
                assert!((f.d - d).abs() < 1e-15 && (f.dd - rate).abs() < 1e-15);
                assert!(f.ftr >= -m.ftrup && f.fr >= -m.ftrup);
                if f.ftr == -m.ftrup && f.fr + m.cr * m.cr_ext * rate < -m.ftrup {
                    clipped += 1;
                }
                worst = worst.min((f.ftr - f.fr) * f.dd);
            }
        }
        assert!(worst >= 0.0, "dissipation {worst} W");
        assert!(clipped > 100, "the clip held in {clipped} states only");
    }
}
