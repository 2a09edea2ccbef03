//! Peak extraction on the integrator's dense output: a running maximum refined by
//! a Brent search inside the best step (so a sharp peak between steps is not
//! missed), window maxima of a recorded series, the impact pulse width, and the
//! zero-phase low-pass applied before P2.

use crate::solver::dopri5::Step;

/// The maximum of a function of the state over a time window, tracked step by step on
/// the dense output and refined by a search ([`search_max`]) inside the best step. A maximum
/// whose best sample is a step's end is refined on both sides of it: in that step's last
/// part at once, and in the next step's first part when none of the next step's samples
/// is higher (a peak just after a step boundary, e.g. where a flat ends, was otherwise
/// kept at the boundary's value: up to 0.6 % low in the 100 × 100 flat sweep).
#[derive(Debug, Clone, Copy)]
pub(crate) struct PeakTracker {
    lo: f64,
    hi: f64,
    /// Largest value seen.
    pub best: f64,
    /// Its time, s (NaN before the first sample).
    pub t_best: f64,
    /// Whether `best` is the last step's end sample (its maximum may lie after it).
    at_step_end: bool,
    /// The last step's end sample (NaN before the first step).
    last_end: f64,
}

/// Samples of a step (with the last step's end) that agree to this fraction of the
/// largest are a flat function, not a peak to refine: the static load before an impact
/// differs from sample to sample by round-off alone, and without this test each ulp of
/// "rise" started a search (two in three of a flat sweep's searches). A peak between
/// samples that agree so closely would be a bump narrower than a third of a step that
/// the step's error control did not see.
const FLAT_RTOL: f64 = 1e-12;

/// Whether `vals` (with `before`, ignored if NaN: `f64::min` and `max` skip a NaN) agree
/// to [`FLAT_RTOL`] of their largest.
#[inline]
fn is_flat(vals: &[f64], before: f64) -> bool {
    let (lo, hi) = std::iter::once(before)
        .chain(vals.iter().copied())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    hi - lo <= FLAT_RTOL * hi.abs().max(lo.abs())
}

impl PeakTracker {
    /// A tracker over the window [lo, hi], s.
    pub fn new(lo: f64, hi: f64) -> Self {
        PeakTracker {
            lo,
            hi,
            best: f64::NEG_INFINITY,
            t_best: f64::NAN,
            at_step_end: false,
            last_end: f64::NAN,
        }
    }

    /// Keeps the maximum of a search of `f` over [x0, x1] inside `step`
    /// if it beats the best.
    #[inline]
    fn refine<const N: usize>(
        &mut self,
        step: &Step<N>,
        f: &impl Fn(f64, &[f64; N]) -> f64,
        x0: f64,
        x1: f64,
    ) {
        let (best, t) = search_max(step, f, x0, x1);
        if best > self.best {
            self.best = best;
            self.t_best = t;
        }
    }

    /// Updates from samples at θ = 1/K … 1 of a whole step, refining around the best.
    #[inline]
    pub fn update<const N: usize, const K: usize>(
        &mut self,
        step: &Step<N>,
        vals: &[f64; K],
        f: &impl Fn(f64, &[f64; N]) -> f64,
    ) {
        let h = step.t1 - step.t0;
        let at = |j: usize| step.t0 + h * j as f64 / K as f64;
        let mut imax = 0;
        for j in 1..K {
            if vals[j] > vals[imax] {
                imax = j;
            }
        }
        let before = std::mem::replace(&mut self.last_end, vals[K - 1]);
        if is_flat(vals, before) {
            // nothing to refine: at most the best sample, and the next step starts afresh
            self.at_step_end = false;
            if vals[imax] > self.best {
                self.best = vals[imax];
                self.t_best = at(imax + 1);
            }
            return;
        }
        if vals[imax] <= self.best {
            if self.at_step_end {
                // the best is this step's start: its peak may lie before the first sample
                self.at_step_end = false;
                self.refine(step, f, step.t0, at(1));
            }
            return;
        }
        self.best = vals[imax];
        self.t_best = at(imax + 1);
        // between the samples either side of the best (θ = 0 the last step's end)
        if imax + 1 < K {
            self.at_step_end = false;
            self.refine(step, f, at(imax), at(imax + 2));
            return;
        }
        // the best is the step's end: where the parabola through the last three samples
        // falls there, the peak lies inside the step's last part; where it rises, after
        // the end, and the next step looks (see above)
        let falls = K >= 3 && vals[K - 3] - 4.0 * vals[K - 2] + 3.0 * vals[K - 1] < 0.0;
        self.at_step_end = !falls;
        if falls {
            self.refine(step, f, at(K - 1), step.t1);
        }
    }

    /// Updates from samples without refinement.
    #[inline]
    pub fn update_coarse<const N: usize, const K: usize>(
        &mut self,
        step: &Step<N>,
        vals: &[f64; K],
    ) {
        for (j, v) in vals.iter().enumerate() {
            if *v > self.best {
                self.best = *v;
                self.t_best = step.t0 + (step.t1 - step.t0) * (j + 1) as f64 / K as f64;
            }
        }
    }

    /// Samples the part of the step inside the window at five points, refining around
    /// the best when `refine`.
    #[inline]
    pub fn observe<const N: usize>(
        &mut self,
        step: &Step<N>,
        f: &impl Fn(f64, &[f64; N]) -> f64,
        refine: bool,
    ) {
        let a = step.t0.max(self.lo);
        let b = step.t1.min(self.hi);
        if b < a {
            return;
        }
        const K: usize = 4;
        let mut vals = [0.0; K + 1];
        let mut imax = 0;
        for (j, v) in vals.iter_mut().enumerate() {
            let t = a + (b - a) * j as f64 / K as f64;
            let y = if j == K && b == step.t1 {
                step.y1
            } else {
                step.dense(t)
            };
            *v = f(t, &y);
        }
        for j in 1..=K {
            if vals[j] > vals[imax] {
                imax = j;
            }
        }
        let mut best = vals[imax];
        let mut t_best = a + (b - a) * imax as f64 / K as f64;
        // between the samples either side of the best; at either end of the part (a step
        // boundary or the window's edge) between the end and the sample next to it, so a
        // peak just either side of a step boundary is found from the step that holds it
        if refine && best >= self.best && !is_flat(&vals, f64::NAN) {
            let x0 = a + (b - a) * imax.saturating_sub(1) as f64 / K as f64;
            let x1 = a + (b - a) * (imax + 1).min(K) as f64 / K as f64;
            let (fm, tm) = search_max(step, f, x0, x1);
            if fm > best {
                best = fm;
                t_best = tm;
            }
        }
        if best > self.best {
            self.best = best;
            self.t_best = t_best;
        }
    }
}

/// Most evaluations of [`search_max`]: the 2 + 16 of a plain golden-section search, whose
/// bracket it never leaves with fewer.
const SEARCH_EVALS: usize = 18;

/// Relative change of the best value below which two successive parabolic steps end the
/// search: the peak is then known far beyond the solver's tolerance (rtol ≥ 1e-10).
const SEARCH_FTOL: f64 = 1e-12;

/// The maximum of `f` on the dense output in [x0, x1]: Brent's method (golden-section
/// steps safeguarding successive parabolic interpolation; R. P. Brent, *Algorithms for
/// Minimization without Derivatives*, 1973, ch. 5), stopped when two parabolic steps in a
/// row change the best value by less than [`SEARCH_FTOL`] of it. Near a smooth peak the
/// parabola converges superlinearly: a handful of evaluations where plain golden
/// section took 18; a kink or a maximum at an end falls back to golden steps, never more
/// than [`SEARCH_EVALS`]. (A stop on the bracket's width alone took 13-24 evaluations:
/// near the maximum the force is flat to round-off, and the bracket shrinks slowly.)
fn search_max<const N: usize>(
    step: &Step<N>,
    f: &impl Fn(f64, &[f64; N]) -> f64,
    x0: f64,
    x1: f64,
) -> (f64, f64) {
    let g = |t: f64| -f(t, &step.dense(t));
    let (fx, x) = brent_min(g, x0, x1);
    (-fx, x)
}

/// The state of Brent's search: the bracket [a, b]; x the best point, w the second
/// best, v the one before w, with their values.
struct Bracket {
    a: f64,
    b: f64,
    x: f64,
    fx: f64,
    w: f64,
    fw: f64,
    v: f64,
    fv: f64,
}

impl Bracket {
    /// The step from x to the vertex of the parabola through x, w and v, as p/q with
    /// q ≥ 0 (q = 0: no parabola).
    fn parabola(&self) -> (f64, f64) {
        let (x, w, v) = (self.x, self.w, self.v);
        let r = (x - w) * (self.fx - self.fv);
        let q = (x - v) * (self.fx - self.fw);
        let p = (x - v) * q - (x - w) * r;
        let q = 2.0 * (q - r);
        if q > 0.0 {
            (-p, q)
        } else {
            (p, -q)
        }
    }

    /// Takes the value `fu` at `u` in: the bracket shrinks to the side that holds the
    /// smallest value, and x, w, v move on.
    fn take(&mut self, u: f64, fu: f64) {
        if fu <= self.fx {
            if u < self.x {
                self.b = self.x;
            } else {
                self.a = self.x;
            }
            (self.v, self.fv) = (self.w, self.fw);
            (self.w, self.fw) = (self.x, self.fx);
            (self.x, self.fx) = (u, fu);
        } else {
            if u < self.x {
                self.a = u;
            } else {
                self.b = u;
            }
            if fu <= self.fw || self.w == self.x {
                (self.v, self.fv) = (self.w, self.fw);
                (self.w, self.fw) = (u, fu);
            } else if fu <= self.fv || self.v == self.x || self.v == self.w {
                (self.v, self.fv) = (u, fu);
            }
        }
    }
}

/// Brent's minimiser of `g` on [a, b] (see [`search_max`]): the smallest value found, and
/// where.
fn brent_min(g: impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    const CGOLD: f64 = 0.381_966_011_250_105_1;
    let (a, b) = (a.min(b), a.max(b));
    let xtol = 1e-12 * (b - a).max(1e-300);
    let x = a + CGOLD * (b - a);
    let fx = g(x);
    let mut br = Bracket {
        a,
        b,
        x,
        fx,
        w: x,
        fw: fx,
        v: x,
        fv: fx,
    };
    let mut evals = 1;
    // d: the last step; e: the step before it (the parabola's safeguard)
    let (mut d, mut e) = (0.0f64, 0.0f64);
    let mut small = 0;
    while evals < SEARCH_EVALS {
        let (a, b, x) = (br.a, br.b, br.x);
        let m = 0.5 * (a + b);
        if (x - m).abs() <= 2.0 * xtol - 0.5 * (b - a) {
            break;
        }
        let (p, q) = if e.abs() > xtol {
            br.parabola()
        } else {
            (0.0, 0.0)
        };
        let parabolic =
            e.abs() > xtol && p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x);
        if parabolic {
            e = d;
            d = p / q;
            if x + d - a < 2.0 * xtol || b - (x + d) < 2.0 * xtol {
                d = if x < m { xtol } else { -xtol };
            }
        } else {
            e = if x < m { b - x } else { a - x };
            d = CGOLD * e;
        }
        let u = x + if d.abs() >= xtol { d } else { xtol.copysign(d) };
        let fu = g(u);
        evals += 1;
        let change = (fu - br.fx).abs();
        br.take(u, fu);
        small = if parabolic && change <= SEARCH_FTOL * br.fx.abs() {
            small + 1
        } else {
            0
        };
        if small >= 2 {
            break;
        }
    }
    (br.fx, br.x)
}

// The pure window helpers live below the runner (models use them too).
pub use crate::peaks::{pulse_width, window_max, window_min};

/// Zero-phase low-pass: the 2nd-order Butterworth of [`crate::signal::filtfilt_lowpass`]
/// (today's P2 filter), run forwards then backwards. `dt` is the sampling interval (s),
/// `fc_hz` the cut-off (Hz).
pub fn filtfilt_lowpass(x: &[f64], dt: f64, fc_hz: f64) -> Vec<f64> {
    crate::signal::filtfilt_lowpass(x, dt, fc_hz, crate::signal::LowPassOrder::Two)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Steps of the linear dense output y = t over [a, b]: f(t, y) sees the time.
    fn step(a: f64, b: f64) -> Step<1> {
        Step::linear(a, b, [a], [b])
    }

    /// The search's resolution here: at worst that of 16 golden-section steps, which
    /// shrink a bracket of up to 2/3 of a step to 3.1e-4 of it, so a peak of curvature 2
    /// is found to (3.1e-4)² in value.
    const T_TOL: f64 = 3.1e-4;
    const F_TOL: f64 = 1e-7;

    /// (minimum found, where, evaluations) of `brent_min` on [a, b].
    fn minimise(g: impl Fn(f64) -> f64, a: f64, b: f64) -> (f64, f64, usize) {
        let n = std::cell::Cell::new(0);
        let (fx, x) = brent_min(
            |t| {
                n.set(n.get() + 1);
                g(t)
            },
            a,
            b,
        );
        (fx, x, n.get())
    }

    #[test]
    fn a_smooth_peak_takes_a_few_evaluations_to_round_off() {
        // a force-like peak: smooth, asymmetric, not a parabola
        for c in [0.13, 0.5, 0.77] {
            let g = |t: f64| -(1e5 * (-(t - c) * (t - c) * 40.0).exp() * (1.0 + 0.3 * (t - c)));
            let (fx, x, n) = minimise(g, 0.0, 1.0);
            // the maximum of the function, by a dense scan
            let best = (0..=100_000)
                .map(|i| g(i as f64 / 100_000.0))
                .fold(f64::INFINITY, f64::min);
            assert!(fx <= best + 1e-9 * best.abs(), "{fx} vs {best} at {x}");
            assert!(n <= 12, "{n} evaluations");
        }
    }

    #[test]
    fn a_kink_or_an_end_falls_back_to_golden_steps_within_the_budget() {
        // a tent (kink at the peak) and a ramp (peak at the bracket's end)
        let (fx, x, n) = minimise(|t: f64| (t - 0.3).abs(), 0.0, 1.0);
        assert!(fx < 1e-3 && (x - 0.3).abs() < 1e-3, "{fx} at {x}");
        assert!(n <= SEARCH_EVALS, "{n}");
        let (fx, x, n) = minimise(|t: f64| -t, 0.0, 1.0);
        assert!(fx < -0.999 && x > 0.999, "{fx} at {x}");
        assert!(n <= SEARCH_EVALS, "{n}");
        // a constant: any point, no more evaluations than the budget
        let (fx, _, n) = minimise(|_| 2.0, 0.0, 1.0);
        assert_eq!(fx, 2.0);
        assert!(n <= SEARCH_EVALS, "{n}");
    }

    /// The tracker over steps [0, 1], [1, 2] with K = 3 samples each of `f`.
    fn track(f: impl Fn(f64) -> f64) -> PeakTracker {
        let g = |_t: f64, y: &[f64; 1]| f(y[0]);
        let mut p = PeakTracker::new(0.0, 2.0);
        for (a, b) in [(0.0, 1.0), (1.0, 2.0)] {
            let s = step(a, b);
            let vals: [f64; 3] = std::array::from_fn(|j| f(a + (b - a) * (j + 1) as f64 / 3.0));
            p.update(&s, &vals, &g);
        }
        p
    }

    #[test]
    fn a_peak_inside_a_step_is_refined() {
        let p = track(|t| 1.0 - (t - 0.55) * (t - 0.55));
        assert!(
            (p.best - 1.0).abs() < F_TOL && (p.t_best - 0.55).abs() < T_TOL,
            "{} at {}",
            p.best,
            p.t_best
        );
    }

    #[test]
    fn a_peak_just_before_a_step_end_is_refined() {
        // the samples rise to the step's end, the force falls there: the peak is inside
        let p = track(|t| 1.0 - (t - 0.95) * (t - 0.95));
        assert!(
            (p.best - 1.0).abs() < F_TOL && (p.t_best - 0.95).abs() < T_TOL,
            "{} at {}",
            p.best,
            p.t_best
        );
    }

    #[test]
    fn a_peak_just_after_a_step_boundary_is_refined_in_the_next_step() {
        // the samples rise to the step's end and the force still rises there; every sample
        // of the next step is lower: the peak is in its first part
        let p = track(|t| 1.0 - (t - 1.05) * (t - 1.05));
        assert!(
            (p.best - 1.0).abs() < F_TOL && (p.t_best - 1.05).abs() < T_TOL,
            "{} at {}",
            p.best,
            p.t_best
        );
    }

    #[test]
    fn a_rising_force_keeps_the_window_end() {
        let p = track(|t| t);
        assert_eq!((p.best, p.t_best), (2.0, 2.0));
    }
}
