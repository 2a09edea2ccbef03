//! Measured profiles, as Program IMPWHL read them (Section 4.1): a wheel's
//! circumferential radius deviation (repeating every revolution) or a rail running
//! surface profile, versus distance, with linear or cubic-spline interpolation.

use crate::error::{Error, Result};

/// Interpolation between the measured points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interp {
    /// Piecewise linear, as IMPWHL (velocity jumps at every knot: each is a breakpoint).
    Linear,
    /// Natural cubic spline (C2; periodic data are wrapped before fitting).
    Spline,
}

/// A profile y(x), both m, x strictly increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    xs: Vec<f64>,
    ys: Vec<f64>,
    /// Second derivatives at the knots (spline only).
    m2: Vec<f64>,
    interp: Interp,
    /// The period for a wheel profile (its circumference), m.
    period: Option<f64>,
    /// Offset of the wrapped data for periodic splines.
    x0: f64,
}

/// Fewest points a profile needs.
pub const MIN_POINTS: usize = 2;
/// Most points accepted.
pub const MAX_POINTS: usize = 2_000_000;

impl Profile {
    /// Builds a profile from points (x m, y m). A periodic profile covers [x0, x0 + period)
    /// and wraps; a non-periodic one holds its end values outside the table.
    /// `field` names the input for errors.
    pub fn new(
        points: &[(f64, f64)],
        interp: Interp,
        period: Option<f64>,
        field: &str,
    ) -> Result<Profile> {
        if points.len() < MIN_POINTS || points.len() > MAX_POINTS {
            return Err(Error::invalid(
                field,
                format!(
                    "a profile needs {MIN_POINTS} to {MAX_POINTS} points; found {}",
                    points.len()
                ),
            ));
        }
        for (i, w) in points.windows(2).enumerate() {
            if w[1].0.partial_cmp(&w[0].0) != Some(std::cmp::Ordering::Greater) {
                return Err(Error::invalid(
                    format!("{field}[{}]", i + 1),
                    format!(
                        "distances must increase strictly; point {} is at {} m after {} m (sort the table and remove duplicates)",
                        i + 1,
                        w[1].0,
                        w[0].0
                    ),
                ));
            }
        }
        if let Some(p) = period {
            let span = points[points.len() - 1].0 - points[0].0;
            if span >= p {
                return Err(Error::invalid(
                    field,
                    format!(
                        "a wheel profile must span less than one circumference ({} m); it spans {} m",
                        p, span
                    ),
                ));
            }
        }
        let mut xs: Vec<f64> = points.iter().map(|p| p.0).collect();
        let mut ys: Vec<f64> = points.iter().map(|p| p.1).collect();
        let x0 = xs[0];
        if let Some(p) = period {
            // close the loop: the last segment runs back to the first point one period on
            xs.push(x0 + p);
            ys.push(ys[0]);
        }
        let m2 = match interp {
            Interp::Linear => Vec::new(),
            Interp::Spline => spline_second_derivatives(&xs, &ys, period.is_some()),
        };
        Ok(Profile {
            xs,
            ys,
            m2,
            interp,
            period,
            x0,
        })
    }

    /// Number of knots (after closing a periodic profile).
    pub fn len(&self) -> usize {
        self.xs.len()
    }

    /// Whether the profile is empty (never, once built).
    pub fn is_empty(&self) -> bool {
        self.xs.is_empty()
    }

    /// The period, if a wheel profile.
    pub fn period(&self) -> Option<f64> {
        self.period
    }

    /// The knots' positions within one period (or the table).
    pub fn knots(&self) -> &[f64] {
        &self.xs
    }

    /// Whether knots are slope discontinuities (linear interpolation).
    pub fn is_linear(&self) -> bool {
        self.interp == Interp::Linear
    }

    /// y (m) and dy/dx at `x` (m).
    pub fn at(&self, x: f64) -> (f64, f64) {
        let n = self.xs.len();
        let x = match self.period {
            Some(p) => self.x0 + (x - self.x0).rem_euclid(p),
            None => {
                if x <= self.xs[0] {
                    return (self.ys[0], 0.0);
                }
                if x >= self.xs[n - 1] {
                    return (self.ys[n - 1], 0.0);
                }
                x
            }
        };
        // segment i with xs[i] <= x < xs[i+1]
        let i = match self.xs.binary_search_by(|v| v.total_cmp(&x)) {
            Ok(i) => i.min(n - 2),
            Err(i) => i.saturating_sub(1).min(n - 2),
        };
        let (xa, xb) = (self.xs[i], self.xs[i + 1]);
        let (ya, yb) = (self.ys[i], self.ys[i + 1]);
        let h = xb - xa;
        match self.interp {
            Interp::Linear => {
                let s = (yb - ya) / h;
                (ya + s * (x - xa), s)
            }
            Interp::Spline => {
                let (ma, mb) = (self.m2[i], self.m2[i + 1]);
                let a = (xb - x) / h;
                let b = (x - xa) / h;
                let y =
                    a * ya + b * yb + ((a * a * a - a) * ma + (b * b * b - b) * mb) * h * h / 6.0;
                let dy = (yb - ya) / h - (3.0 * a * a - 1.0) / 6.0 * h * ma
                    + (3.0 * b * b - 1.0) / 6.0 * h * mb;
                (y, dy)
            }
        }
    }
}

/// Second derivatives of a natural (or, for periodic data, periodic) cubic spline.
fn spline_second_derivatives(xs: &[f64], ys: &[f64], periodic: bool) -> Vec<f64> {
    let n = xs.len();
    if n < 3 {
        return vec![0.0; n];
    }
    if periodic {
        return periodic_spline(xs, ys);
    }
    // tridiagonal system for natural end conditions (Thomas algorithm)
    let mut m = vec![0.0; n];
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    for i in 1..n - 1 {
        let h0 = xs[i] - xs[i - 1];
        let h1 = xs[i + 1] - xs[i];
        let a = h0 / 6.0;
        let b = (h0 + h1) / 3.0;
        let cc = h1 / 6.0;
        let r = (ys[i + 1] - ys[i]) / h1 - (ys[i] - ys[i - 1]) / h0;
        let denom = b - a * c[i - 1];
        c[i] = cc / denom;
        d[i] = (r - a * d[i - 1]) / denom;
    }
    for i in (1..n - 1).rev() {
        m[i] = d[i] - c[i] * m[i + 1];
    }
    m
}

/// Periodic spline: knots 0..n-1 with y[n-1] = y[0]; solved as a cyclic tridiagonal
/// system by the Sherman-Morrison correction.
fn periodic_spline(xs: &[f64], ys: &[f64]) -> Vec<f64> {
    let n = xs.len() - 1; // unknowns m[0..n), m[n] = m[0]
    if n < 3 {
        return vec![0.0; n + 1];
    }
    let h = |i: usize| xs[i + 1] - xs[i];
    let mut a = vec![0.0; n];
    let mut b = vec![0.0; n];
    let mut c = vec![0.0; n];
    let mut r = vec![0.0; n];
    for i in 0..n {
        let hp = if i == 0 { h(n - 1) } else { h(i - 1) };
        let hn = h(i);
        let yp = if i == 0 { ys[n - 1] } else { ys[i - 1] };
        a[i] = hp / 6.0;
        b[i] = (hp + hn) / 3.0;
        c[i] = hn / 6.0;
        r[i] = (ys[i + 1] - ys[i]) / hn - (ys[i] - yp) / hp;
    }
    let alpha = c[n - 1];
    let beta = a[0];
    let gamma = -b[0];
    let mut bb = b.clone();
    bb[0] -= gamma;
    bb[n - 1] -= alpha * beta / gamma;
    let x = thomas(&a, &bb, &c, &r);
    let mut u = vec![0.0; n];
    u[0] = gamma;
    u[n - 1] = alpha;
    let z = thomas(&a, &bb, &c, &u);
    let fact = (x[0] + beta * x[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
    let mut m: Vec<f64> = (0..n).map(|i| x[i] - fact * z[i]).collect();
    m.push(m[0]);
    m
}

fn thomas(a: &[f64], b: &[f64], c: &[f64], r: &[f64]) -> Vec<f64> {
    let n = b.len();
    let mut cp = vec![0.0; n];
    let mut dp = vec![0.0; n];
    cp[0] = c[0] / b[0];
    dp[0] = r[0] / b[0];
    for i in 1..n {
        let den = b[i] - a[i] * cp[i - 1];
        cp[i] = c[i] / den;
        dp[i] = (r[i] - a[i] * dp[i - 1]) / den;
    }
    let mut x = vec![0.0; n];
    x[n - 1] = dp[n - 1];
    for i in (0..n - 1).rev() {
        x[i] = dp[i] - cp[i] * x[i + 1];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_and_spline_reproduce_a_sine() {
        let p = 1.0;
        let pts: Vec<(f64, f64)> = (0..200)
            .map(|i| {
                let x = i as f64 / 200.0;
                (x, 1e-3 * (std::f64::consts::TAU * x).sin())
            })
            .collect();
        for interp in [Interp::Linear, Interp::Spline] {
            let prof = Profile::new(&pts, interp, Some(p), "p").unwrap();
            for x in [0.013, 0.5, 0.9971, 1.25, -0.3] {
                let (y, dy) = prof.at(x);
                let ex = 1e-3 * (std::f64::consts::TAU * x).sin();
                let edx = 1e-3 * std::f64::consts::TAU * (std::f64::consts::TAU * x).cos();
                let tol = if interp == Interp::Linear { 2e-7 } else { 1e-9 };
                assert!((y - ex).abs() < tol, "{interp:?} {x} {y} {ex}");
                assert!((dy - edx).abs() < 1e3 * tol, "{interp:?} {x} {dy} {edx}");
            }
        }
    }

    #[test]
    fn rejects_unsorted_and_duplicates() {
        let e = Profile::new(
            &[(0.0, 0.0), (0.1, 0.0), (0.1, 1e-4)],
            Interp::Linear,
            None,
            "inputs.profile",
        )
        .unwrap_err();
        assert_eq!(e.field(), "inputs.profile[2]");
        assert!(Profile::new(&[(0.0, 0.0)], Interp::Linear, None, "p").is_err());
    }
}
