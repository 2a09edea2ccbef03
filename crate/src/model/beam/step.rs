//! The beam model's equations of motion evaluated at one instant (see `system.rs` for
//! the equations), with the powers the energy account integrates, and its stored
//! mechanical energy. State layout: positions and velocities `[η (M), Z (S), z_a,
//! z_c]`, SI (m·√kg for η, m otherwise), Z the ties in the base harmonics of the
//! supports (see `Moving::supports`).

use crate::formulas::hertz;
use crate::model::beam::system::{dot, Assembled};
use crate::model::excitation::{Excitation, Point};

/// The model under one excitation with the wheel starting at `x0` (m).
pub struct Moving<'a> {
    pub m: &'a Assembled,
    pub exc: &'a Excitation,
    /// Wheel position at t = 0 along the rail, m.
    pub x0: f64,
    /// Static wheelset position z_a (m): the suspension stroke is measured from it.
    pub za0: f64,
    /// A joint's modal stiffness change (n_modes², row-major), if any.
    pub dk: Option<&'a [f64]>,
}

/// Work buffers for one evaluation (allocation-free stepping).
pub struct Scratch {
    pub phi_w: Vec<f64>,
    pub dphi_w: Vec<f64>,
    /// The harmonic pad forces P_r, N: the rail-seat load of support j is
    /// Σ_r B_jr P_r ([`Assembled::seat_force`]).
    pub p: Vec<f64>,
    /// The rail's displacement and velocity folded onto the base harmonics.
    c: Vec<f64>,
    cd: Vec<f64>,
}

impl Scratch {
    pub fn new(m: &Assembled) -> Scratch {
        Scratch {
            phi_w: vec![0.0; m.n_modes()],
            dphi_w: vec![0.0; m.n_modes()],
            p: vec![0.0; m.n_supports()],
            c: vec![0.0; m.n_supports()],
            cd: vec![0.0; m.n_supports()],
        }
    }
}

/// What one evaluation reports besides the accelerations: forces (N) and powers (W).
#[derive(Debug, Clone, Copy, Default)]
pub struct Instant {
    /// Wheel/rail force F_wz ≥ 0.
    pub fwz: f64,
    /// Contact approach δ, m.
    pub delta: f64,
    /// Suspension force per spring group F_kz.
    pub fkz: f64,
    /// Geometry error at the wheel, m.
    pub ez: f64,
    /// Power dissipated by the snubber, the contact damper, the pads, the ballast and
    /// the rail's modal damping.
    pub p_vehicle: f64,
    pub p_contact: f64,
    pub p_pad: f64,
    pub p_ballast: f64,
    pub p_rail: f64,
    /// Power of the moving contact point: F_wz·V·w'(x_w) (the prescribed forward motion
    /// climbing the deflected rail). The excitation's own work F_wz·ė_z is integrated as
    /// ∫F_wz de_z, exact across the kinks of a fresh flat or a joint gap.
    pub p_move: f64,
}

/// The Hertz contact at the moving point (Table 4-1 rows 7-9).
struct Contact {
    /// F_wz (N), never tensile, and the Hertz spring part of it (N).
    fwz: f64,
    fh: f64,
    /// Approach δ (m) and its rate (m/s).
    delta: f64,
    ddot: f64,
    /// Rail slope under the wheel w'(x_w).
    slope: f64,
}

/// The suspension (Table 4-1 rows 5-6, the regularised Coulomb snubber).
struct Suspension {
    /// Spring group force F_kz (N), the snubber's part of it (N) and the stroke rate (m/s).
    fkz: f64,
    snub: f64,
    sd: f64,
}

impl Moving<'_> {
    /// Number of positions (= velocities).
    pub fn state_len(&self) -> usize {
        self.m.n_modes() + self.m.n_supports() + 2
    }

    /// Wheel position at time `t` (s), m.
    #[inline]
    pub fn x_wheel(&self, t: f64) -> f64 {
        self.x0 + self.exc.speed_m_s() * t
    }

    /// Accelerations at (t, x, v) into `acc`; the forces and powers of the instant.
    pub fn eval(&self, t: f64, x: &[f64], v: &[f64], acc: &mut [f64], sc: &mut Scratch) -> Instant {
        let (nm, ns) = (self.m.n_modes(), self.m.n_supports());
        let veh = &self.m.vehicle;
        let e: Point = self.exc.at(t);
        self.m
            .shapes_at(self.x_wheel(t), &mut sc.phi_w, &mut sc.dphi_w);
        let c = self.contact(x, v, &e, sc);
        let s = self.suspension(x, v);
        let p_rail = self.rail_modes(x, v, c.fwz, acc, sc);
        let (p_pad, p_ballast) = self.supports(x, v, acc, sc);
        // Table 4-1 rows 1-2
        acc[nm + ns] = (c.fwz - veh.fst - veh.rc * s.fkz) / veh.ma;
        acc[nm + ns + 1] = 4.0 * s.fkz / veh.mc;
        Instant {
            fwz: c.fwz,
            delta: c.delta,
            fkz: s.fkz,
            ez: e.ez,
            p_vehicle: s.snub * s.sd,
            p_contact: if c.delta > 0.0 {
                (c.fwz - c.fh) * c.ddot
            } else {
                0.0
            },
            p_pad,
            p_ballast,
            p_rail,
            p_move: c.fwz * self.exc.speed_m_s() * c.slope,
        }
    }

    /// Rows 7-9: Hertz contact at the moving point (the shapes at the wheel in `sc`).
    #[inline]
    fn contact(&self, x: &[f64], v: &[f64], e: &Point, sc: &Scratch) -> Contact {
        let nm = self.m.n_modes();
        let ns = self.m.n_supports();
        let veh = &self.m.vehicle;
        let (eta, etad) = (&x[..nm], &v[..nm]);
        let w_c = dot(&sc.phi_w, eta);
        let wd_c = dot(&sc.phi_w, etad);
        let slope = dot(&sc.dphi_w, eta);
        let delta = w_c - x[nm + ns] + e.ez;
        let ddot = wd_c + self.exc.speed_m_s() * slope - v[nm + ns] + e.ezd;
        let fh = hertz::force(veh.kh, delta);
        let fwz = if delta > 0.0 {
            (fh + veh.ch * ddot).max(0.0)
        } else {
            0.0
        };
        Contact {
            fwz,
            fh,
            delta,
            ddot,
            slope,
        }
    }

    /// Rows 5-6: the suspension with the regularised Coulomb snubber.
    #[inline]
    fn suspension(&self, x: &[f64], v: &[f64]) -> Suspension {
        let i = self.m.n_modes() + self.m.n_supports();
        let veh = &self.m.vehicle;
        let s = veh.rc * (x[i] - self.za0) - veh.rho * x[i + 1];
        let sd = veh.rc * v[i] - veh.rho * v[i + 1];
        let u = sd / veh.v_eps;
        let snub = veh.fsnub * u / (1.0 + u * u).sqrt();
        Suspension {
            fkz: veh.kz * s + snub,
            snub,
            sd,
        }
    }

    /// The rail modes' own stiffness and damping, a joint's bars and the contact force
    /// into `acc[..M]`; the power of the modal damping, W.
    #[inline]
    fn rail_modes(&self, x: &[f64], v: &[f64], fwz: f64, acc: &mut [f64], sc: &Scratch) -> f64 {
        let m = self.m;
        let nm = m.n_modes();
        let (eta, etad) = (&x[..nm], &v[..nm]);
        // four partial sums of the damping power: independent chains
        let mut p_rail = [0.0; 4];
        for n in 0..nm {
            let c = m.damping[n];
            acc[n] = -m.omega2[n] * eta[n] - c * etad[n] - fwz * sc.phi_w[n];
            p_rail[n % 4] += c * etad[n] * etad[n];
        }
        if let Some(dk) = self.dk {
            for n in 0..nm {
                acc[n] -= dot(&dk[n * nm..(n + 1) * nm], eta);
            }
        }
        (p_rail[0] + p_rail[1]) + (p_rail[2] + p_rail[3])
    }

    /// The supports (pad, tie, ballast), adding their forces on the rail to `acc[..M]`
    /// and the ties' accelerations into `acc[M..M + S]`; the pad and ballast powers, W.
    ///
    /// The ties are carried in the base harmonics of the supports: z_tj = Σ_r B_jr Z_r,
    /// as the rail at the ties is w_j = Σ_r B_jr c_r with c the folded modal state
    /// (`Fold`). Every support is alike, so with P_r = k_p (Z_r − c_r) +
    /// c_p (Ż_r − ċ_r) the pad load of support j is Σ_r B_jr P_r, each tie harmonic obeys
    /// m_t Z̈_r = −k_b Z_r − c_b Ż_r − P_r, and the force on mode n is σ_n/√M_n ·
    /// Σ_j B_rj F_pj = σ_n/√M_n · (N/2) P_r (B² = (N/2)·I): S work instead of the S²
    /// of the support-by-support sums; the powers are (N/2) Σ_r of the harmonics'.
    #[inline]
    fn supports(&self, x: &[f64], v: &[f64], acc: &mut [f64], sc: &mut Scratch) -> (f64, f64) {
        let m = self.m;
        let (nm, ns) = (m.n_modes(), m.n_supports());
        let sp = &m.track.support;
        m.fold.onto(&x[..nm], &mut sc.c);
        m.fold.onto(&v[..nm], &mut sc.cd);
        let (mut rv2, mut zd2) = (0.0, 0.0);
        for r in 0..ns {
            let (z, zd) = (x[nm + r], v[nm + r]);
            let rel_v = zd - sc.cd[r];
            let p = sp.k_pad * (z - sc.c[r]) + sp.c_pad * rel_v;
            acc[nm + r] = (-sp.k_ballast * z - sp.c_ballast * zd - p) / sp.m_tie;
            sc.p[r] = p;
            rv2 += rel_v * rel_v;
            zd2 += zd * zd;
        }
        let half = m.harmonic_norm();
        m.fold.unfold_add(&sc.p, half, acc);
        (sp.c_pad * half * rv2, sp.c_ballast * half * zd2)
    }

    /// Stored mechanical energy at (t, x, v), J: kinetic energy (the body with its
    /// energy-consistent mass ρM_c/4, as the 4-DOF model), modal strain energy, pad,
    /// ballast, Hertz and suspension spring energies, and the static-load potential
    /// F_st·z_a. The ties' sums over the supports are (N/2) times their harmonics'.
    pub fn energy(&self, t: f64, x: &[f64], v: &[f64], sc: &mut Scratch) -> f64 {
        let m = self.m;
        let (nm, ns) = (m.n_modes(), m.n_supports());
        let veh = &m.vehicle;
        let sp = &m.track.support;
        let eta = &x[..nm];
        let mut e = 0.0;
        for n in 0..nm {
            e += 0.5 * (v[n] * v[n] + m.omega[n] * m.omega[n] * eta[n] * eta[n]);
            if let Some(dk) = self.dk {
                e += 0.5 * eta[n] * dot(&dk[n * nm..(n + 1) * nm], eta);
            }
        }
        m.fold.onto(eta, &mut sc.c);
        let mut ties = 0.0;
        for r in 0..ns {
            let (z, zd) = (x[nm + r], v[nm + r]);
            ties += 0.5 * sp.m_tie * zd * zd
                + 0.5 * sp.k_pad * (z - sc.c[r]) * (z - sc.c[r])
                + 0.5 * sp.k_ballast * z * z;
        }
        e += m.harmonic_norm() * ties;
        let (za, zc, va, vc) = (x[nm + ns], x[nm + ns + 1], v[nm + ns], v[nm + ns + 1]);
        m.shapes_at(self.x_wheel(t), &mut sc.phi_w, &mut sc.dphi_w);
        let delta = dot(&sc.phi_w, eta) - za + self.exc.at(t).ez;
        let s = veh.rc * (za - self.za0) - veh.rho * zc;
        e + 0.5 * veh.ma * va * va
            + 0.5 * (veh.rho * veh.mc / 4.0) * vc * vc
            + hertz::energy(veh.kh, delta)
            + 0.5 * veh.kz * s * s
            + veh.fst * za
    }

    /// The state at rest in the static equilibrium with rail modes `eta0`: positions
    /// `[η, Z, z_a, z_c]` (the ties' harmonics carry the pad and ballast in series).
    pub fn static_positions(&self, eta0: &[f64]) -> Vec<f64> {
        let (nm, ns) = (self.m.n_modes(), self.m.n_supports());
        let sp = &self.m.track.support;
        let mut x = vec![0.0; self.state_len()];
        x[..nm].copy_from_slice(eta0);
        let mut c = vec![0.0; ns];
        self.m.fold.onto(eta0, &mut c);
        for r in 0..ns {
            x[nm + r] = c[r] * sp.k_pad / (sp.k_pad + sp.k_ballast);
        }
        x[nm + ns] = self.za0;
        x
    }
}
