//! The assembled beam model: the rail's modal coordinates (mass-normalised sine modes
//! of the pinned rail, Timoshenko bending branch), the discrete supports, the moving
//! wheel with Hertz contact and the 4-DOF model's vehicle above it (Table 4-1 rows
//! 1-2, 5-10). Positions x run along the rail from its left pin; z is positive up.
//!
//! Equations (per mode n, support j, η_n mass-normalised, φ_n(x) = sin(k_n x)/√M_n):
//!   η̈_n = −ω_n² η_n − 2ζω_n η̇_n + Σ_j F_pj φ_n(x_j) − F_wz φ_n(x_w)
//!   m_t z̈_tj = −k_b z_tj − c_b ż_tj − F_pj,   F_pj = k_p (z_tj − w_j) + c_p (ż_tj − ẇ_j)
//!   M_a z̈_a = F_wz − F_st − R_c F_kz,   (M_c/4) z̈_c = F_kz   (Table 4-1 rows 1-2, 5)
//!   F_wz = (2 K_H δ/3)^1.5 + C_H δ̇ ≥ 0,  δ = w(x_w) − z_a + e_z   (rows 7-9)
//! with x_w = x_0 + V t, w(x) = Σ η_n φ_n(x).

use crate::error::{Error, Result};
use crate::formulas::hertz;
use crate::model::beam::fold::{base_table, Fold};
use crate::model::beam::supports::BeamTrack;
use crate::model::four_dof::Table42;
use crate::units::GRAVITY;
use crate::units::INCH;

/// The vehicle above the wheel: the 4-DOF model's car body and suspension (Table 4-1
/// rows 1-2, 5-6 with Table 4-2 values), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    /// Car body mass WCAR/g, kg.
    pub mc: f64,
    /// Wheelset effective mass MA, kg.
    pub ma: f64,
    /// Spring group stiffness KZ, N/m.
    pub kz: f64,
    /// Snubbing force FSNUB, N.
    pub fsnub: f64,
    /// Regularisation speed of the snubber, m/s (as the 4-DOF model: 0.1 in/s).
    pub v_eps: f64,
    /// Hertz constant K_H, N^(2/3)/m.
    pub kh: f64,
    /// Contact damping CH, N·s/m.
    pub ch: f64,
    /// Suspension lever R_c (row 6).
    pub rc: f64,
    /// Body coupling ρ (row 5).
    pub rho: f64,
    /// Static wheel load FST, N.
    pub fst: f64,
}

impl Vehicle {
    /// From a Table 4-2 column; `joint` selects ρ = 2, R_c = (1 + LBA/G)/4 (row 6).
    pub fn from_table42(t: &Table42, joint: bool) -> Vehicle {
        Vehicle {
            mc: t.wcar / (GRAVITY),
            ma: t.ma,
            kz: t.kz,
            fsnub: t.fsnub,
            v_eps: 0.1 * INCH,
            kh: t.hertz_constant(),
            ch: t.ch,
            rc: if joint {
                (1.0 + t.lba / t.gauge) / 4.0
            } else {
                0.5
            },
            rho: if joint { 2.0 } else { 1.0 },
            fst: t.fst,
        }
    }
}

/// The assembled, validated model.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembled {
    pub track: BeamTrack,
    pub vehicle: Vehicle,
    /// Rail length, m.
    pub l: f64,
    /// Modal angular frequencies ω_n, rad/s.
    pub omega: Vec<f64>,
    /// Wavenumbers k_n = nπ/L, 1/m.
    pub k: Vec<f64>,
    /// 1/√M_n, 1/√kg.
    pub inv_sqrt_m: Vec<f64>,
    /// k_n/√M_n, 1/(m·√kg) (the slope of a mode shape's amplitude).
    pub k_inv_sqrt_m: Vec<f64>,
    /// Modal stiffness ω_n² (1/s²) and damping 2ζω_n (1/s).
    pub omega2: Vec<f64>,
    pub damping: Vec<f64>,
    /// Rail modal damping ratio ζ.
    pub zeta: f64,
    /// Support positions x_j, m.
    pub xs: Vec<f64>,
    /// φ_n(x_j), row j (support-major, length n_modes each).
    pub phi: Vec<f64>,
    /// The support values of every mode folded onto the S = n_bays − 1 base harmonics
    /// ([`Fold`]).
    pub fold: Fold,
    /// sin(rπj/N), S × S, symmetric; B² = (N/2)·I, so the supports (all alike) are
    /// uncoupled in these harmonics (see `step.rs`).
    pub base: Vec<f64>,
}

impl Assembled {
    /// Builds the modes up to `cutoff_hz` (Hz) and the support table.
    pub fn new(track: &BeamTrack, vehicle: &Vehicle, cutoff_hz: f64, zeta: f64) -> Result<Self> {
        track.check()?;
        if !(cutoff_hz.is_finite() && (100.0..=1.0e5).contains(&cutoff_hz)) {
            return Err(Error::invalid(
                "beam.mode_cutoff_hz",
                "must be 100-100,000 Hz",
            ));
        }
        if !(zeta.is_finite() && (0.0..0.5).contains(&zeta)) {
            return Err(Error::invalid(
                "beam.rail_damping_ratio",
                "must be in [0, 0.5)",
            ));
        }
        let v = vehicle;
        let vals = [v.mc, v.ma, v.kz, v.v_eps, v.kh, v.rc, v.rho, v.fst];
        if vals.iter().any(|x| !(x.is_finite() && *x > 0.0))
            || !(v.fsnub.is_finite() && v.fsnub >= 0.0 && v.ch.is_finite() && v.ch >= 0.0)
        {
            return Err(Error::invalid(
                "vehicle_track",
                "the vehicle constants must be finite and positive",
            ));
        }
        let l = track.length_m();
        let pi = std::f64::consts::PI;
        let k_max = track.rail.wavenumber_at(cutoff_hz * std::f64::consts::TAU);
        let n_modes = ((k_max * l / pi).ceil() as usize).max(track.n_bays + 1);
        if n_modes > 20_000 {
            return Err(Error::invalid(
                "beam.mode_cutoff_hz",
                "gives more than 20,000 rail modes: lower the cut-off or the rail length",
            ));
        }
        let mut omega = Vec::with_capacity(n_modes);
        let mut k = Vec::with_capacity(n_modes);
        let mut inv_sqrt_m = Vec::with_capacity(n_modes);
        for n in 1..=n_modes {
            let kn = n as f64 * pi / l;
            let (w, r) = track.rail.bending_mode(kn);
            omega.push(w);
            k.push(kn);
            inv_sqrt_m.push(1.0 / (track.rail.modal_mass_per_m(r) * l / 2.0).sqrt());
        }
        let xs = track.support_positions();
        let mut phi = Vec::with_capacity(xs.len() * n_modes);
        for &x in &xs {
            for n in 0..n_modes {
                phi.push((k[n] * x).sin() * inv_sqrt_m[n]);
            }
        }
        let fold = Fold::new(track.n_bays, &inv_sqrt_m);
        let base = base_table(track.n_bays);
        let k_inv_sqrt_m = k.iter().zip(&inv_sqrt_m).map(|(k, s)| k * s).collect();
        let omega2 = omega.iter().map(|w| w * w).collect();
        let damping = omega.iter().map(|w| 2.0 * zeta * w).collect();
        Ok(Assembled {
            k_inv_sqrt_m,
            omega2,
            damping,
            track: *track,
            fold,
            base,
            vehicle: *vehicle,
            l,
            omega,
            k,
            inv_sqrt_m,
            zeta,
            xs,
            phi,
        })
    }

    /// Number of rail modes.
    pub fn n_modes(&self) -> usize {
        self.omega.len()
    }

    /// Number of supports.
    pub fn n_supports(&self) -> usize {
        self.xs.len()
    }

    /// φ_n(x) and φ_n'(x) for every mode into `phi`, `dphi` (Chebyshev recurrence on
    /// sin/cos of nθ, θ = πx/L: two trigonometric calls per point instead of 2M). The
    /// recurrence runs in four interleaved chains of stride 4 — sin((n+4)θ) =
    /// 2cos 4θ · sin nθ − sin((n−4)θ), likewise cos — so that no chain of dependent
    /// multiply-adds runs through all the modes (the wheel's shapes are evaluated at
    /// every step); a perturbation of the start values grows at most linearly along a
    /// chain (M/4 links), ~1e-14 relative.
    pub fn shapes_at(&self, x: f64, phi: &mut [f64], dphi: &mut [f64]) {
        let th = std::f64::consts::PI * x / self.l;
        let (s1, c1) = th.sin_cos();
        // sin nθ and cos nθ for n = 0..=8 by the two-term recurrence
        let (mut s, mut c) = ([0.0; 9], [0.0; 9]);
        (s[1], c[0], c[1]) = (s1, 1.0, c1);
        for n in 2..9 {
            s[n] = 2.0 * c1 * s[n - 1] - s[n - 2];
            c[n] = 2.0 * c1 * c[n - 1] - c[n - 2];
        }
        let t4 = 2.0 * c[4];
        let lanes = |v: &[f64; 9], from: usize| [v[from], v[from + 1], v[from + 2], v[from + 3]];
        // modes i = 4b..4b+3 are n = 4b+1..4b+4: block b and the one after it
        let (mut s_b, mut s_next) = (lanes(&s, 1), lanes(&s, 5));
        let (mut c_b, mut c_next) = (lanes(&c, 1), lanes(&c, 5));
        let blocks = phi
            .chunks_mut(4)
            .zip(dphi.chunks_mut(4))
            .zip(self.inv_sqrt_m.chunks(4).zip(self.k_inv_sqrt_m.chunks(4)));
        for ((p, d), (ism, kism)) in blocks {
            for l in 0..p.len() {
                p[l] = s_b[l] * ism[l];
                d[l] = c_b[l] * kism[l];
            }
            let (mut s2, mut c2) = ([0.0; 4], [0.0; 4]);
            for l in 0..4 {
                s2[l] = t4 * s_next[l] - s_b[l];
                c2[l] = t4 * c_next[l] - c_b[l];
            }
            (s_b, s_next, c_b, c_next) = (s_next, s2, c_next, c2);
        }
    }

    /// The static state with the wheel at `x_m` (m): rail modal displacements η (the
    /// solution of K η = −F_st φ(x), K = diag ω² + Σ_j k_series φ(x_j)φ(x_j)ᵀ, see
    /// [`Assembled::static_solve`]) and the tie displacements (pad and ballast in
    /// series), m.
    pub fn static_state(&self, x_m: f64) -> Result<(Vec<f64>, Vec<f64>)> {
        self.static_state_with(x_m, None)
    }

    /// As [`Assembled::static_state`] with a modal stiffness change `dk` (n_modes²,
    /// row-major) added to K — a joint's bars (a dense Cholesky solve).
    pub fn static_state_with(&self, x_m: f64, dk: Option<&[f64]>) -> Result<(Vec<f64>, Vec<f64>)> {
        let m = self.n_modes();
        let mut rhs = vec![0.0; m];
        let mut d = vec![0.0; m];
        self.shapes_at(x_m, &mut rhs, &mut d);
        for r in rhs.iter_mut() {
            *r *= -self.vehicle.fst;
        }
        let eta = match dk {
            None => self.static_solve(rhs),
            Some(dk) => cholesky_solve(
                &cholesky_factor(self.static_stiffness(Some(dk)), m)?,
                m,
                rhs,
            ),
        };
        let sp = &self.track.support;
        let zt = (0..self.n_supports())
            .map(|j| self.w_at_support(j, &eta) * sp.k_pad / (sp.k_pad + sp.k_ballast))
            .collect();
        Ok((eta, zt))
    }

    /// Solves K η = `b` for the static stiffness K = diag ω² + Σ_j k_series
    /// φ(x_j)φ(x_j)ᵀ. Through the fold, Σ_j φ_n(x_j)φ_m(x_j) = (N/2) u_n u_m δ(r_n, r_m)
    /// (u_n = σ_n/√M_n, B² = (N/2)·I): K is block diagonal by base harmonic, each block
    /// diag ω² + α u uᵀ (α = k_series N/2), solved by Sherman–Morrison, η_n = (b_n −
    /// α u_n (Σ u b/ω²)/(1 + α Σ u²/ω²))/ω_n², in O(M) instead of a dense O(M³) solve.
    pub fn static_solve(&self, b: Vec<f64>) -> Vec<f64> {
        let alpha = self.track.support.k_series() * self.harmonic_norm();
        let ns = self.n_supports();
        let (mut ub, mut uu) = (vec![0.0; ns], vec![0.0; ns]);
        for (n, &(r, u)) in self.fold.pairs.iter().enumerate() {
            ub[r] += u * b[n] / self.omega2[n];
            uu[r] += u * u / self.omega2[n];
        }
        let pairs = self.fold.pairs.iter().zip(&self.omega2);
        b.iter()
            .zip(pairs)
            .map(|(bn, (&(r, u), w2))| (bn - alpha * u * ub[r] / (1.0 + alpha * uu[r])) / w2)
            .collect()
    }

    /// K = diag ω² + Σ_j k_series φ(x_j)φ(x_j)ᵀ (+ `dk`), lower triangle, row-major.
    fn static_stiffness(&self, dk: Option<&[f64]>) -> Vec<f64> {
        let m = self.n_modes();
        let ks = self.track.support.k_series();
        let mut a = vec![0.0; m * m];
        for i in 0..m {
            a[i * m + i] = self.omega[i] * self.omega[i];
        }
        for j in 0..self.n_supports() {
            let row = &self.phi[j * m..(j + 1) * m];
            for i in 0..m {
                let f = ks * row[i];
                if f == 0.0 {
                    continue;
                }
                for (aij, rj) in a[i * m..i * m + i + 1].iter_mut().zip(row) {
                    *aij += f * rj;
                }
            }
        }
        if let Some(dk) = dk {
            for (x, y) in a.iter_mut().zip(dk) {
                *x += y;
            }
        }
        a
    }

    /// The rail-seat load at support `j` (N) from the harmonic pad forces `p` (N):
    /// Σ_r B_jr p_r.
    #[inline]
    pub fn seat_force(&self, j: usize, p: &[f64]) -> f64 {
        let ns = self.n_supports();
        dot(&self.base[j * ns..(j + 1) * ns], p)
    }

    /// N/2, the norm of the base harmonics over the supports: Σ_j B_jr B_jr' = (N/2) δ_rr'.
    #[inline]
    pub fn harmonic_norm(&self) -> f64 {
        0.5 * self.track.n_bays as f64
    }

    /// Rail displacement at support `j` for modal state `eta`, m.
    #[inline]
    pub fn w_at_support(&self, j: usize, eta: &[f64]) -> f64 {
        let m = self.n_modes();
        dot(&self.phi[j * m..(j + 1) * m], eta)
    }

    /// Rail displacement at position `x_m` (m) for modal state `eta`, m.
    pub fn w_at(&self, x_m: f64, eta: &[f64]) -> f64 {
        let (mut p, mut d) = (vec![0.0; self.n_modes()], vec![0.0; self.n_modes()]);
        self.shapes_at(x_m, &mut p, &mut d);
        dot(&p, eta)
    }

    /// Highest angular frequency the explicit step must resolve, rad/s: the top rail
    /// mode, or the wheel contact on the rail's point mass at twice the static contact
    /// stiffness (an impact's stiffening), whichever is higher.
    pub fn omega_max(&self) -> f64 {
        let top = self.omega.last().copied().unwrap_or(0.0);
        // point receptance mass of the truncated rail: 1/Σ φ_n² ≈ ρA L / (2M)
        let m_pt = self.l * self.track.rail.mass_per_m() / (2.0 * self.n_modes() as f64);
        let kc = 2.0 * self.vehicle.kh * self.vehicle.fst.cbrt();
        let sp = &self.track.support;
        let w_tie = ((sp.k_pad + sp.k_ballast) / sp.m_tie).sqrt();
        top.max((kc / m_pt).sqrt()).max(w_tie)
    }
}

/// Static contact approach under the static load, m (Table 4-1 row 10).
pub fn static_approach(v: &Vehicle) -> f64 {
    hertz::static_approach(v.fst, v.kh)
}

#[inline]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    // four partial sums: independent chains the compiler can vectorise
    let mut s = [0.0; 4];
    let n4 = a.len() / 4 * 4;
    for (ca, cb) in a[..n4].chunks_exact(4).zip(b[..n4].chunks_exact(4)) {
        for i in 0..4 {
            s[i] += ca[i] * cb[i];
        }
    }
    let mut t = (s[0] + s[1]) + (s[2] + s[3]);
    for i in n4..a.len() {
        t += a[i] * b[i];
    }
    t
}

/// The Cholesky factor L (A = L Lᵀ) of a symmetric positive definite `a` (lower
/// triangle used, n × n, row-major), in the lower triangle of the returned matrix.
fn cholesky_factor(mut a: Vec<f64>, n: usize) -> Result<Vec<f64>> {
    for j in 0..n {
        let mut d = a[j * n + j];
        for k in 0..j {
            d -= a[j * n + k] * a[j * n + k];
        }
        if !(d > 0.0 && d.is_finite()) {
            return Err(Error::invalid(
                "beam",
                "the static stiffness matrix is not positive definite",
            ));
        }
        let d = d.sqrt();
        a[j * n + j] = d;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= a[i * n + k] * a[j * n + k];
            }
            a[i * n + j] = s / d;
        }
    }
    Ok(a)
}

/// Solves L Lᵀ x = b for the factor `l` of [`cholesky_factor`].
fn cholesky_solve(l: &[f64], n: usize, mut b: Vec<f64>) -> Vec<f64> {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i * n + k] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= l[k * n + i] * b[k];
        }
        b[i] = s / l[i * n + i];
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::beam::supports::TIE_SPACING_DEFAULT;
    use crate::presets;

    fn model(n_bays: usize) -> Assembled {
        let t = presets::table4_2_joint();
        let tr = BeamTrack::from_table42(&t, TIE_SPACING_DEFAULT, n_bays).unwrap();
        Assembled::new(&tr, &Vehicle::from_table42(&t, true), 8000.0, 0.01).unwrap()
    }

    #[test]
    fn shapes_recurrence_matches_direct_sine() {
        let m = model(20);
        let (mut p, mut d) = (vec![0.0; m.n_modes()], vec![0.0; m.n_modes()]);
        let x = 3.217;
        m.shapes_at(x, &mut p, &mut d);
        for n in 0..m.n_modes() {
            let ps = (m.k[n] * x).sin() * m.inv_sqrt_m[n];
            let ds = (m.k[n] * x).cos() * m.k[n] * m.inv_sqrt_m[n];
            assert!((p[n] - ps).abs() < 1e-12 * m.inv_sqrt_m[n], "mode {n}");
            assert!(
                (d[n] - ds).abs() < 1e-10 * m.k[n] * m.inv_sqrt_m[n],
                "mode {n}"
            );
        }
    }

    /// The four-chain recurrence against sin/cos at points where 4θ is near 0 and π
    /// (the recurrence's least stable places).
    #[test]
    fn shapes_recurrence_is_accurate_where_the_chains_are_least_stable() {
        let m = model(40);
        let (mut p, mut d) = (vec![0.0; m.n_modes()], vec![0.0; m.n_modes()]);
        for x in [
            m.l / 4.0,
            m.l / 2.0,
            m.l / 4.0 + 1e-7,
            3.0 * m.l / 4.0 - 1e-9,
            0.6,
        ] {
            m.shapes_at(x, &mut p, &mut d);
            for n in 0..m.n_modes() {
                let ps = (m.k[n] * x).sin() * m.inv_sqrt_m[n];
                let ds = (m.k[n] * x).cos() * m.k[n] * m.inv_sqrt_m[n];
                assert!(
                    (p[n] - ps).abs() < 1e-12 * m.inv_sqrt_m[n],
                    "x {x} mode {n}"
                );
                assert!(
                    (d[n] - ds).abs() < 1e-12 * m.k[n] * m.inv_sqrt_m[n],
                    "x {x} mode {n}"
                );
            }
        }
    }

    /// The block solve of the static stiffness against a dense Cholesky solve of the
    /// same K assembled support by support.
    #[test]
    fn the_static_block_solve_matches_a_dense_solve() {
        for nb in [4, 13, 40] {
            let m = model(nb);
            let n = m.n_modes();
            let b: Vec<f64> = (0..n).map(|i| ((i * 37) % 11) as f64 - 5.0).collect();
            let dense = cholesky_solve(
                &cholesky_factor(m.static_stiffness(None), n).unwrap(),
                n,
                b.clone(),
            );
            let fast = m.static_solve(b);
            let scale = dense.iter().fold(0.0, |a: f64, x| a.max(x.abs()));
            for i in 0..n {
                assert!(
                    (fast[i] - dense[i]).abs() < 1e-12 * scale,
                    "{nb} bays, mode {i}"
                );
            }
        }
    }

    #[test]
    fn static_support_loads_carry_the_wheel_load() {
        let m = model(40);
        let x = 20.0 * TIE_SPACING_DEFAULT + 0.1;
        let (eta, zt) = m.static_state(x).unwrap();
        let sp = m.track.support;
        let total: f64 = (0..m.n_supports())
            .map(|j| sp.k_pad * (zt[j] - m.w_at_support(j, &eta)))
            .sum();
        // far pins carry nothing measurable: the supports take F_st to 0.1 %
        assert!((total / m.vehicle.fst - 1.0).abs() < 1e-3, "{total}");
    }
}
