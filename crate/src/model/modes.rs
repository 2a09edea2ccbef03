//! Linearised natural frequencies and mode shapes of the 4-DOF model about its static
//! state (Table 4-1 rows 1-17 with every nonlinear spring replaced by its tangent at
//! the static load, and snubbing and damping dropped). The 4×4 mass and stiffness
//! matrices are glam `DMat4`s; the symmetric eigenproblem M^-½ K M^-½ is solved by
//! cyclic Jacobi rotations.

use glam::{DMat4, DVec4};

use crate::model::four_dof::FourDof;

/// One mode: frequency (Hz) and shape over (body, wheelset, rail, tie), largest
/// component +1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    pub frequency_hz: f64,
    pub shape: [f64; 4],
}

/// The linearised mass matrix, kg. The body row uses the energy-consistent mass
/// ρ·M_c/4 (M_c/4·z̈_c = F_kz multiplied by ρ), which makes K symmetric.
pub fn mass_matrix(m: &FourDof) -> DMat4 {
    DMat4::from_diagonal(DVec4::new(m.rho * m.mc / 4.0, m.ma, m.mr, m.mt))
}

/// The linearised stiffness matrix, N/m, in coordinates (z_c, z_a, z_r, z_t).
pub fn stiffness_matrix(m: &FourDof) -> DMat4 {
    let (kz, rc, rho) = (m.kz, m.rc, m.rho);
    let kh = m.k_contact();
    let kp = m.k_pad();
    let kt = m.kt;
    // columns (glam is column-major); the matrix is symmetric so rows read the same
    DMat4::from_cols(
        DVec4::new(rho * rho * kz, -rho * rc * kz, 0.0, 0.0),
        DVec4::new(-rho * rc * kz, rc * rc * kz + kh, -kh, 0.0),
        DVec4::new(0.0, -kh, kh + kp, -kp),
        DVec4::new(0.0, 0.0, -kp, kp + kt),
    )
}

/// The four modes, lowest frequency first.
pub fn modes(m: &FourDof) -> Vec<Mode> {
    let mm = mass_matrix(m);
    let k = stiffness_matrix(m);
    let inv_sqrt = DMat4::from_diagonal(DVec4::new(
        1.0 / mm.x_axis.x.sqrt(),
        1.0 / mm.y_axis.y.sqrt(),
        1.0 / mm.z_axis.z.sqrt(),
        1.0 / mm.w_axis.w.sqrt(),
    ));
    let a = inv_sqrt * k * inv_sqrt;
    let (vals, vecs) = jacobi(a);
    let mut out: Vec<Mode> = (0..4)
        .map(|j| {
            let v = inv_sqrt * vecs.col(j);
            let arr = v.to_array();
            let big = arr
                .iter()
                .copied()
                .fold(0.0_f64, |acc, x| if x.abs() > acc.abs() { x } else { acc });
            let shape = arr.map(|x| if big != 0.0 { x / big } else { x });
            Mode {
                frequency_hz: vals[j].max(0.0).sqrt() / std::f64::consts::TAU,
                shape,
            }
        })
        .collect();
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    out
}

/// Cyclic Jacobi for a symmetric 4×4: eigenvalues and eigenvectors (columns).
fn jacobi(mut a: DMat4) -> ([f64; 4], DMat4) {
    let mut v = DMat4::IDENTITY;
    for _sweep in 0..50 {
        let mut off = 0.0;
        for p in 0..4 {
            for q in p + 1..4 {
                off += a.col(q)[p].powi(2);
            }
        }
        if off < 1e-30 * (0..4).map(|i| a.col(i)[i].powi(2)).sum::<f64>() {
            break;
        }
        for p in 0..4 {
            for q in p + 1..4 {
                let apq = a.col(q)[p];
                if apq == 0.0 {
                    continue;
                }
                let app = a.col(p)[p];
                let aqq = a.col(q)[q];
                let theta: f64 = 0.5 * (aqq - app) / apq;
                let sgn = if theta >= 0.0 { 1.0 } else { -1.0 };
                let t = sgn / (theta.abs() + (theta * theta + 1.0).sqrt());
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                let mut r = DMat4::IDENTITY;
                r.col_mut(p)[p] = c;
                r.col_mut(q)[q] = c;
                r.col_mut(q)[p] = s;
                r.col_mut(p)[q] = -s;
                a = r.transpose() * a * r;
                v *= r;
            }
        }
    }
    ([a.x_axis.x, a.y_axis.y, a.z_axis.z, a.w_axis.w], v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::four_dof::V_EPS_DEFAULT;
    use crate::presets;

    #[test]
    fn modes_satisfy_the_eigenproblem() {
        let m = FourDof::new(&presets::table4_2_flat(), false, V_EPS_DEFAULT).unwrap();
        let k = stiffness_matrix(&m);
        let mm = mass_matrix(&m);
        for md in modes(&m) {
            let w2 = (md.frequency_hz * std::f64::consts::TAU).powi(2);
            let x = DVec4::from_array(md.shape);
            let r = k * x - mm * x * w2;
            assert!(r.length() < 1e-6 * (k * x).length().max(1e-9), "{md:?}");
        }
    }
}

/// Linearised modes of the 7-DOF model (11 coordinates: body, side frame bounce and
/// pitch, wheelset, rail, tie, ballast, four tie modes), lowest first. Shapes are over
/// those coordinates, largest component +1.
pub fn modes_7dof(m: &crate::model::seven_dof::SevenDof) -> Vec<ModeN> {
    use crate::model::seven_dof::NQ;
    let mass = [
        m.mc, m.ms, m.js, m.ma, m.mr, m.mt, m.mb, m.mt, m.mt, m.mt, m.mt,
    ];
    let mut k = vec![0.0; NQ * NQ];
    // a spring of stiffness s across the deflection u·q
    let mut spring = |s: f64, u: &[(usize, f64)]| {
        for &(i, a) in u {
            for &(j, b) in u {
                k[i * NQ + j] += s * a * b;
            }
        }
    };
    spring(m.k2, &[(1, 1.0), (0, -1.0)]);
    spring(m.kp, &[(3, 1.0), (1, -1.0), (2, -m.arm)]);
    spring(m.kp_far, &[(1, 1.0), (2, -m.arm)]);
    spring(m.kthe, &[(2, 1.0)]);
    spring(m.k_contact(), &[(4, 1.0), (3, -1.0)]);
    let w: Vec<(usize, f64)> = std::iter::once((5, 1.0))
        .chain((0..4).map(|n| (7 + n, m.phi[n])))
        .collect();
    let mut pad: Vec<(usize, f64)> = w.clone();
    pad.push((4, -1.0));
    spring(m.k_pad(), &pad);
    let mut tb: Vec<(usize, f64)> = w.iter().map(|&(i, a)| (i, -a)).collect();
    tb.push((6, 1.0));
    spring(m.ktt, &tb);
    spring(m.kb, &[(6, 1.0)]);
    for n in 0..4 {
        spring(m.omega[n] * m.omega[n] * m.mt, &[(7 + n, 1.0)]);
    }
    symmetric_modes(&mass, &k)
}

/// A mode of an n-coordinate model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeN {
    pub frequency_hz: f64,
    pub shape: Vec<f64>,
}

/// Modes of M q'' + K q = 0 for diagonal M and symmetric K (row-major n×n).
pub fn symmetric_modes(mass: &[f64], k: &[f64]) -> Vec<ModeN> {
    let n = mass.len();
    let s: Vec<f64> = mass.iter().map(|m| 1.0 / m.sqrt()).collect();
    let mut a: Vec<f64> = (0..n * n).map(|ij| k[ij] * s[ij / n] * s[ij % n]).collect();
    let mut v: Vec<f64> = (0..n * n)
        .map(|ij| if ij / n == ij % n { 1.0 } else { 0.0 })
        .collect();
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|p| (p + 1..n).map(move |q| (p, q)))
            .map(|(p, q)| a[p * n + q].powi(2))
            .sum();
        let diag: f64 = (0..n).map(|i| a[i * n + i].powi(2)).sum();
        if off <= 1e-30 * diag {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p * n + q];
                if apq == 0.0 {
                    continue;
                }
                let theta: f64 = 0.5 * (a[q * n + q] - a[p * n + p]) / apq;
                let sgn = if theta >= 0.0 { 1.0 } else { -1.0 };
                let t = sgn / (theta.abs() + (theta * theta + 1.0).sqrt());
                let c = 1.0 / (t * t + 1.0).sqrt();
                let sn = t * c;
                for r in 0..n {
                    let (arp, arq) = (a[r * n + p], a[r * n + q]);
                    a[r * n + p] = c * arp - sn * arq;
                    a[r * n + q] = sn * arp + c * arq;
                }
                for r in 0..n {
                    let (apr, aqr) = (a[p * n + r], a[q * n + r]);
                    a[p * n + r] = c * apr - sn * aqr;
                    a[q * n + r] = sn * apr + c * aqr;
                }
                for r in 0..n {
                    let (vrp, vrq) = (v[r * n + p], v[r * n + q]);
                    v[r * n + p] = c * vrp - sn * vrq;
                    v[r * n + q] = sn * vrp + c * vrq;
                }
            }
        }
    }
    let mut out: Vec<ModeN> = (0..n)
        .map(|j| {
            let shape: Vec<f64> = (0..n).map(|i| v[i * n + j] * s[i]).collect();
            let big =
                shape
                    .iter()
                    .copied()
                    .fold(0.0_f64, |acc, x| if x.abs() > acc.abs() { x } else { acc });
            ModeN {
                frequency_hz: a[j * n + j].max(0.0).sqrt() / std::f64::consts::TAU,
                shape: shape
                    .iter()
                    .map(|x| if big != 0.0 { x / big } else { *x })
                    .collect(),
            }
        })
        .collect();
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    out
}
