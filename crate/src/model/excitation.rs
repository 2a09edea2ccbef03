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
    speed_m_s: f64,
    sources: Vec<Source>,
    /// Positions x = V·t (m) at or outside which no source gives anything (e_z = ė_z = 0,
    /// stiffness factor 1): [`Excitation::at`] answers there without reading the sources.
    quiet: (f64, f64),
}

/// No excitation: no geometry error, the rail/tie stiffness unchanged.
const NOTHING: Point = Point {
    ez: 0.0,
    ezd: 0.0,
    kfac: 1.0,
    kfac_d: 0.0,
};

impl Excitation {
    /// The sources superposed at speed `speed_m_s` (m/s).
    pub fn new(speed_m_s: f64, sources: Vec<Source>) -> Self {
        let quiet = quiet_window(&sources);
        Excitation {
            speed_m_s,
            sources,
            quiet,
        }
    }

    /// The speed, m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_m_s
    }

    /// The sources.
    pub fn sources(&self) -> &[Source] {
        &self.sources
    }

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
        if x <= self.quiet.0 || x >= self.quiet.1 {
            // before every source or after them all: exactly what the sum below gives
            // there (each flat's 0 and V·0, no joint's factor), without the loop
            return NOTHING;
        }
        self.sum(x)
    }

    /// The sources' sum at position `x` = V·t (m).
    fn sum(&self, x: f64) -> Point {
        let v = self.speed_m_s;
        let mut p = NOTHING;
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

/// The positions (m) at or outside which every source gives exactly nothing: a flat
/// without a period acts only inside (start, start + length), a periodic one from its
/// start on; a joint or a profile may act anywhere, and then nothing is quiet. Each
/// flat's interval is widened by 1e-12 of its extent, so that outside the window the
/// flat's own test (x − start ≤ 0 or ≥ length, in rounded arithmetic) is certain to hold
/// and the early answer is the sum's to the bit. No source: everything is quiet.
fn quiet_window(sources: &[Source]) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in sources {
        let (a, b) = match s {
            Source::Flat {
                length_m,
                start_m,
                period_m,
                ..
            } => {
                let m = 1e-12 * (start_m.abs() + length_m.abs());
                let end = match period_m {
                    None => start_m + length_m + m,
                    Some(_) => f64::INFINITY,
                };
                (start_m - m, end)
            }
            Source::Joint { .. } | Source::Profile { .. } => (f64::NEG_INFINITY, f64::INFINITY),
        };
        lo = lo.min(a);
        hi = hi.max(b);
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::profile::Interp;
    use crate::presets::joint50;

    fn flat(shape: FlatShape, length_m: f64, start_m: f64, period_m: Option<f64>) -> Source {
        Source::Flat {
            shape,
            length_m,
            depth_m: flat::depth(shape, length_m, 0.4572),
            radius_m: 0.4572,
            start_m,
            period_m,
        }
    }

    fn bits(p: Point) -> [u64; 4] {
        [p.ez, p.ezd, p.kfac, p.kfac_d].map(f64::to_bits)
    }

    /// Times around every edge of the window (the edge itself, ulps and margins either
    /// side) and across the run.
    fn probe_times(e: &Excitation) -> Vec<f64> {
        let v = e.speed_m_s;
        let mut ts: Vec<f64> = (0..=4000).map(|i| i as f64 * 1e-5 / v.min(1.0)).collect();
        for s in &e.sources {
            if let Source::Flat {
                length_m, start_m, ..
            } = s
            {
                for x in [*start_m, start_m + length_m] {
                    let t = x / v;
                    let mut lo = t;
                    let mut hi = t;
                    for _ in 0..8 {
                        lo = lo.next_down();
                        hi = hi.next_up();
                        ts.extend([lo, hi]);
                    }
                    for r in [1e-13, 1e-12, 2e-12, 1e-9] {
                        ts.extend([t * (1.0 - r), t * (1.0 + r)]);
                    }
                    ts.push(t);
                }
            }
        }
        ts
    }

    #[test]
    fn the_quiet_answer_is_the_sum_to_the_bit() {
        let inch = 0.0254;
        let v = 30.0;
        let prof = Profile::new(
            &[(0.0, 0.0), (0.1, -1e-4), (0.2, 0.0)],
            Interp::Linear,
            None,
            "p",
        )
        .unwrap();
        let cases = [
            vec![flat(FlatShape::Rounded, 2.0 * inch, v * 1e-3, None)],
            vec![flat(FlatShape::Fresh, 0.5 * inch, v * 1e-3, None)],
            vec![flat(FlatShape::Rounded, 4.0 * inch, 0.0, None)],
            vec![flat(FlatShape::Rounded, 1.0 * inch, -0.01, None)],
            // start + length rounds up: (start + length) − start < length
            vec![flat(
                FlatShape::Rounded,
                0.14719504947282697,
                1.1100435532452915,
                None,
            )],
            vec![
                flat(FlatShape::Rounded, 1.0 * inch, 0.05, None),
                flat(FlatShape::Fresh, 3.0 * inch, 0.4, None),
            ],
            vec![flat(FlatShape::Rounded, 2.0 * inch, 0.03, Some(2.87))],
            vec![Source::Joint {
                geom: joint50(),
                start_m: 0.0,
            }],
            vec![Source::Profile {
                profile: prof,
                offset_m: 0.0,
            }],
            vec![],
        ];
        let mut quiet = 0;
        // at 1 m/s x = t exactly, so the probes sit on the rounded edges themselves
        for (sources, v) in cases.iter().flat_map(|c| [(c, v), (c, 1.0)]) {
            let e = Excitation::new(v, sources.clone());
            for t in probe_times(&e) {
                let x = v * t;
                let early = x <= e.quiet.0 || x >= e.quiet.1;
                quiet += early as usize;
                assert_eq!(bits(e.at(t)), bits(e.sum(x)), "t = {t:e} s, {e:?}");
                if early {
                    assert_eq!(bits(e.at(t)), bits(NOTHING));
                }
            }
        }
        assert!(quiet > 10_000, "the quiet answer was taken {quiet} times");
    }

    #[test]
    fn only_flats_without_a_period_end_the_window() {
        let f = flat(FlatShape::Rounded, 0.05, 0.1, None);
        let w = Excitation::new(10.0, vec![f.clone()]).quiet;
        assert!(
            w.0 < 0.1 && w.0 > 0.1 - 1e-12 && w.1 > 0.15 && w.1 < 0.15 + 1e-12,
            "{w:?}"
        );
        let periodic = flat(FlatShape::Rounded, 0.05, 0.1, Some(2.87));
        assert_eq!(Excitation::new(10.0, vec![periodic]).quiet.1, f64::INFINITY);
        let joint = Source::Joint {
            geom: joint50(),
            start_m: 0.0,
        };
        assert_eq!(
            Excitation::new(10.0, vec![f, joint]).quiet,
            (f64::NEG_INFINITY, f64::INFINITY)
        );
        let none = Excitation::new(10.0, vec![]);
        assert!(none.quiet.0 > none.quiet.1);
    }
}
