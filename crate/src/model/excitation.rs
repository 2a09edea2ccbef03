//! Excitations of the impact model: the wheel/rail geometry error e_z(t) and its rate,
//! plus the joint's rail/tie stiffness factor. Several sources superpose (errors and
//! rates add, stiffness factors multiply). Positions are x = V·t along the rail.

use crate::formulas::flat::{self, FlatShape};
use crate::formulas::joint::JointGeometry;
use crate::model::profile::Profile;

/// One excitation source.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// A rail joint (Eqs 29-35) whose long dip starts at `start_m`.
    Joint { geom: JointGeometry, start_m: f64 },
    /// A wheel flat (Eq 8 fresh or Eq 9 rounded) first touching at `start_m`,
    /// repeating every `period_m` (the wheel circumference) when set.
    Flat {
        shape: FlatShape,
        length_m: f64,
        depth_m: f64,
        radius_m: f64,
        start_m: f64,
        period_m: Option<f64>,
    },
    /// A measured profile: `offset_m` is the profile coordinate under the wheel at t = 0.
    Profile { profile: Profile, offset_m: f64 },
}

/// The excitation at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// Geometry error e_z, m (negative: the wheel drops).
    pub ez: f64,
    /// Its rate ė_z, m/s.
    pub ezd: f64,
    /// Rail/tie stiffness factor K_J/K_r (Eq 35), 1 away from joints.
    pub kfac: f64,
    /// Its rate, 1/s.
    pub kfac_d: f64,
}

/// The superposed excitation at speed `speed_m_s`.
#[derive(Debug, Clone, PartialEq)]
pub struct Excitation {
    pub speed_m_s: f64,
    pub sources: Vec<Source>,
}

impl Excitation {
    /// Whether any source is a joint (selects the joint's suspension geometry ρ, R_c).
    pub fn has_joint(&self) -> bool {
        self.sources
            .iter()
            .any(|s| matches!(s, Source::Joint { .. }))
    }

    /// The excitation at time `t` (s).
    #[inline]
    pub fn at(&self, t: f64) -> Point {
        let v = self.speed_m_s;
        let x = v * t;
        let mut p = Point {
            ez: 0.0,
            ezd: 0.0,
            kfac: 1.0,
            kfac_d: 0.0,
        };
        for s in &self.sources {
            match s {
                Source::Joint { geom, start_m } => {
                    let xr = x - start_m;
                    let j = geom.at(xr);
                    p.ez += j.ez_m;
                    p.ezd += v * j.slope;
                    if j.stiffness_factor != 1.0 {
                        let d = v * geom.stiffness_factor_slope(xr);
                        p.kfac_d = p.kfac_d * j.stiffness_factor + p.kfac * d;
                        p.kfac *= j.stiffness_factor;
                    }
                }
                Source::Flat {
                    shape,
                    length_m,
                    depth_m,
                    radius_m,
                    start_m,
                    period_m,
                } => {
                    let mut xr = x - start_m;
                    if let Some(per) = period_m {
                        if xr > 0.0 {
                            xr = xr.rem_euclid(*per);
                        }
                    }
                    let (e, slope) = match shape {
                        FlatShape::Fresh => flat::fresh_error(xr, *length_m, *radius_m),
                        FlatShape::Rounded => flat::rounded_error(xr, *length_m, *depth_m),
                    };
                    p.ez += e;
                    p.ezd += v * slope;
                }
                Source::Profile { profile, offset_m } => {
                    let (e, slope) = profile.at(offset_m + x);
                    p.ez += e;
                    p.ezd += v * slope;
                }
            }
        }
        p
    }

    /// Times in (0, t_end) where an input has a kink: the joint gap, the edges and
    /// centre of each flat passage, each knot of a linear profile. At most `cap`.
    pub fn breakpoints(&self, t_end: f64, cap: usize) -> Vec<f64> {
        let v = self.speed_m_s;
        let x_end = v * t_end;
        let mut out = Vec::new();
        let push = |x: f64, out: &mut Vec<f64>| {
            if x > 0.0 && x < x_end && out.len() < cap {
                out.push(x / v);
            }
        };
        for s in &self.sources {
            match s {
                Source::Joint { geom, start_m } => {
                    push(start_m + geom.gap_m(), &mut out);
                }
                Source::Flat {
                    shape,
                    length_m,
                    start_m,
                    period_m,
                    ..
                } => {
                    let mut base = *start_m;
                    loop {
                        push(base, &mut out);
                        if *shape == FlatShape::Fresh {
                            push(base + 0.5 * length_m, &mut out);
                        }
                        push(base + length_m, &mut out);
                        match period_m {
                            Some(p) if base + p < x_end && out.len() < cap => base += p,
                            _ => break,
                        }
                    }
                }
                Source::Profile { profile, offset_m } => {
                    if !profile.is_linear() {
                        continue;
                    }
                    let knots = profile.knots();
                    match profile.period() {
                        None => {
                            for k in knots {
                                push(k - offset_m, &mut out);
                            }
                        }
                        Some(p) => {
                            // knots of every revolution passed during the run
                            let mut rev = ((offset_m - knots[0]) / p).floor() - 1.0;
                            while out.len() < cap {
                                let base = rev * p;
                                if base + knots[0] - offset_m > x_end {
                                    break;
                                }
                                for k in knots {
                                    push(base + k - offset_m, &mut out);
                                }
                                rev += 1.0;
                            }
                        }
                    }
                }
            }
        }
        out.sort_by(f64::total_cmp);
        out.dedup_by(|a, b| (*a - *b).abs() <= 1e-15 * b.abs().max(1e-12));
        out
    }
}
