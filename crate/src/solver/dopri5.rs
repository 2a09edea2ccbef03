//! Dormand-Prince 5(4) with FSAL, step-size control, 4th-order dense output and event
//! location. Coefficients: J. R. Dormand and P. J. Prince, "A family of embedded
//! Runge-Kutta formulae", J. Comp. Appl. Math. 6 (1980); dense output from E. Hairer,
//! S. P. Nørsett, G. Wanner, *Solving ODEs I*, 2nd ed., Sec. II.6 (routine DOPRI5).
//!
//! The integration runs segment by segment between breakpoints (times where the input
//! has a kink, e.g. the joint gap or profile knots), so no step straddles one. Event
//! functions (contact loss and regain) are located to round-off on the dense output
//! and the step is re-taken to end exactly at the event.

use super::events::{locate, sign_change};
use super::step_size::{growth, initial_step, shrink};
use super::{Control, LastStages, Ode, Settings, Stats};
use crate::error::{Error, Result};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// error coefficients b − b̂
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// dense output
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// One accepted step with its dense-output polynomial.
pub struct Step<const N: usize> {
    pub t0: f64,
    pub t1: f64,
    pub y0: [f64; N],
    pub y1: [f64; N],
    r: [[f64; N]; 5],
}

impl<const N: usize> Step<N> {
    /// The 4th-order continuous solution at `t` in [t0, t1].
    #[inline]
    pub fn dense(&self, t: f64) -> [f64; N] {
        let h = self.t1 - self.t0;
        if h <= 0.0 {
            return self.y1;
        }
        let th = ((t - self.t0) / h).clamp(0.0, 1.0);
        let th1 = 1.0 - th;
        let mut y = [0.0; N];
        for i in 0..N {
            y[i] = self.r[0][i]
                + th * (self.r[1][i]
                    + th1 * (self.r[2][i] + th * (self.r[3][i] + th1 * self.r[4][i])));
        }
        y
    }

    /// A step with linear interpolation only (used by rk4).
    pub fn linear(t0: f64, t1: f64, y0: [f64; N], y1: [f64; N]) -> Self {
        let mut r = [[0.0; N]; 5];
        for i in 0..N {
            r[0][i] = y0[i];
            r[1][i] = y1[i] - y0[i];
        }
        Step { t0, t1, y0, y1, r }
    }
}

/// The seven stage derivatives of one attempt (`k[0]` the FSAL stage at its start),
/// its 5th-order solution, the event functions and the model's report there and its
/// error norm; kept across steps so no attempt copies them.
struct Stages<const N: usize, E> {
    k: [[f64; N]; 7],
    y1: [f64; N],
    /// The event functions at the attempt's end (t + h, y1), from the same evaluation
    /// as `k[6]`.
    g: Vec<f64>,
    /// What the model reports there ([`Ode::End`]), from that evaluation too.
    end: E,
    err: f64,
}

/// y + h·Σ c_m k_m, the terms added in order.
#[inline]
fn axpy<const N: usize, const M: usize>(
    y: &[f64; N],
    h: f64,
    c: [f64; M],
    k: [&[f64; N]; M],
) -> [f64; N] {
    let hc: [f64; M] = std::array::from_fn(|m| h * c[m]);
    if N > 16 {
        // a long state (the 7-DOF's 27): built element by element, where a copy of `y`
        // to start from is a memcpy call and a stage's result another (−4.7 % of the
        // 7-DOF's instructions; the short 4-DOF state is 2 % slower so, its copies being
        // inline moves). The same sums in the same order either way.
        std::array::from_fn(|i| {
            let mut acc = y[i];
            for m in 0..M {
                acc += hc[m] * k[m][i];
            }
            acc
        })
    } else {
        let mut out = *y;
        for m in 0..M {
            for i in 0..N {
                out[i] += hc[m] * k[m][i];
            }
        }
        out
    }
}

/// One Dormand-Prince attempt of step `h` from (t, y) with `s.k[0]` = f(t, y): the
/// other six stages, the solution and the error norm into `s`.
#[allow(clippy::too_many_arguments)]
fn attempt<const N: usize, S: Ode<N>>(
    sys: &S,
    t: f64,
    y: &[f64; N],
    h: f64,
    rtol: f64,
    scales: &[f64; N],
    ne: usize,
    s: &mut Stages<N, S::End>,
) {
    let k = &mut s.k;
    k[1] = sys.rhs(t + C2 * h, &axpy(y, h, [A21], [&k[0]]));
    k[2] = sys.rhs(t + C3 * h, &axpy(y, h, [A31, A32], [&k[0], &k[1]]));
    k[3] = sys.rhs(
        t + C4 * h,
        &axpy(y, h, [A41, A42, A43], [&k[0], &k[1], &k[2]]),
    );
    k[4] = sys.rhs(
        t + C5 * h,
        &axpy(y, h, [A51, A52, A53, A54], [&k[0], &k[1], &k[2], &k[3]]),
    );
    // stages 6 and 7 (FSAL) both at t + h: the system may share their input
    let y6 = axpy(
        y,
        h,
        [A61, A62, A63, A64, A65],
        [&k[0], &k[1], &k[2], &k[3], &k[4]],
    );
    // k[0..5] are read by the solution's sum; k[5] and k[6] are written
    let (done, last) = k.split_at_mut(5);
    let (k5, k6) = last.split_at_mut(1);
    s.end = sys.rhs_then_end(
        t + h,
        &y6,
        |stage6| {
            axpy(
                y,
                h,
                [A71, A73, A74, A75, A76],
                [&done[0], &done[2], &done[3], &done[4], stage6],
            )
        },
        LastStages {
            k_a: &mut k5[0],
            y_b: &mut s.y1,
            k_b: &mut k6[0],
        },
        &mut s.g,
    );
    let mut sum = 0.0;
    for i in 0..ne {
        let e = h
            * (E1 * k[0][i]
                + E3 * k[2][i]
                + E4 * k[3][i]
                + E5 * k[4][i]
                + E6 * k[5][i]
                + E7 * k[6][i]);
        let sc = rtol * (scales[i] + y[i].abs().max(s.y1[i].abs()));
        let r = e / sc;
        sum += r * r;
    }
    let err = (sum / ne.max(1) as f64).sqrt();
    s.err = if err.is_nan() { f64::INFINITY } else { err };
}

/// The accepted step from (t, y) of size h with the stages `s`, written into `step`.
fn make_step<const N: usize, E>(
    t: f64,
    h: f64,
    y: &[f64; N],
    s: &Stages<N, E>,
    step: &mut Step<N>,
) {
    let k = &s.k;
    for i in 0..N {
        let dy = s.y1[i] - y[i];
        let bspl = h * k[0][i] - dy;
        step.r[0][i] = y[i];
        step.r[1][i] = dy;
        step.r[2][i] = bspl;
        step.r[3][i] = dy - h * k[6][i] - bspl;
        step.r[4][i] = h
            * (D1 * k[0][i]
                + D3 * k[2][i]
                + D4 * k[3][i]
                + D5 * k[4][i]
                + D6 * k[5][i]
                + D7 * k[6][i]);
    }
    step.t0 = t;
    step.t1 = t + h;
    step.y0 = *y;
    step.y1 = s.y1;
}

/// Integrates `sys` from (t0, y0) to `t_end`, never stepping across a breakpoint,
/// locating event sign changes, and calling `observe` after each accepted step with the
/// step and what the model reported at its end.
pub fn integrate<const N: usize, S: Ode<N>>(
    sys: &S,
    t0: f64,
    y0: [f64; N],
    t_end: f64,
    breakpoints: &[f64],
    set: &Settings,
    mut observe: impl FnMut(&Step<N>, &S::End) -> Control,
) -> Result<Stats> {
    let mut run = Run::new(sys, t0, y0, t_end, set);
    for &seg_end in &super::segment_ends(breakpoints, t0, t_end) {
        if seg_end <= run.t {
            continue;
        }
        if run.segment(seg_end, &mut observe)? == Control::Stop {
            break;
        }
        // a breakpoint: the input's slope jumps here, so restart the FSAL stage
        run.st.k[0] = sys.rhs(run.t, &run.y);
        run.stats.rhs_evals += 1;
    }
    run.stats.t_end = run.t;
    Ok(run.stats)
}

/// The state of one integration: where it is, the step size, the stages and the step
/// last accepted (both reused, never copied whole), the event signs.
struct Run<'a, const N: usize, S: Ode<N>> {
    sys: &'a S,
    set: &'a Settings,
    t_end: f64,
    scales: [f64; N],
    ne: usize,
    nev: usize,
    stats: Stats,
    t: f64,
    y: [f64; N],
    h: f64,
    first: bool,
    st: Stages<N, S::End>,
    step: Step<N>,
    /// Event values at the last step end (those at the current step's end are in
    /// `st.g`), and scratch.
    g_prev: Vec<f64>,
    scratch: Vec<f64>,
}

impl<'a, const N: usize, S: Ode<N>> Run<'a, N, S> {
    fn new(sys: &'a S, t0: f64, y0: [f64; N], t_end: f64, set: &'a Settings) -> Self {
        let nev = sys.event_count();
        let mut g_prev = vec![0.0; nev];
        sys.events(t0, &y0, &mut g_prev);
        let mut st = Stages {
            k: [[0.0; N]; 7],
            y1: [0.0; N],
            g: vec![0.0; nev],
            end: S::End::default(),
            err: 0.0,
        };
        st.k[0] = sys.rhs(t0, &y0);
        Run {
            sys,
            set,
            t_end,
            scales: sys.scales(),
            ne: sys.error_controlled().min(N),
            nev,
            stats: Stats {
                rhs_evals: 1,
                ..Stats::default()
            },
            t: t0,
            y: y0,
            h: (set.h_max).min((t_end - t0).abs()).max(1e-12) * 0.01,
            first: true,
            st,
            step: Step::linear(t0, t0, y0, y0),
            g_prev,
            scratch: vec![0.0; nev],
        }
    }

    /// Steps to `seg_end` (or until `observe` stops the run).
    fn segment(
        &mut self,
        seg_end: f64,
        observe: &mut impl FnMut(&Step<N>, &S::End) -> Control,
    ) -> Result<Control> {
        while self.t < seg_end {
            self.check_budget()?;
            if self.first {
                let k1 = &self.st.k[0];
                self.h = initial_step(
                    self.sys,
                    self.t,
                    &self.y,
                    k1,
                    self.set,
                    &self.scales,
                    self.ne,
                );
                self.stats.rhs_evals += 2;
                self.first = false;
            }
            let mut hh = self.h.min(self.set.h_max).min(seg_end - self.t);
            let last = hh >= seg_end - self.t;
            if last {
                hh = seg_end - self.t;
            }
            if hh <= 1e-15 * self.t.abs().max(1e-3) {
                if seg_end - self.t <= 1e-14 * self.t.abs().max(1e-3) {
                    self.t = seg_end;
                    break;
                }
                return Err(Error::StepUnderflow {
                    field: crate::error::SOLVER_FIELD.into(),
                    t_s: self.t,
                    h_s: hh,
                });
            }
            self.attempt(hh);
            let err = self.st.err;
            if err > 1.0 {
                self.stats.rejected += 1;
                self.h = hh * shrink(err);
                continue;
            }
            if !self.st.y1.iter().all(|v| v.is_finite()) {
                return Err(Error::Diverged {
                    field: crate::error::SOLVER_FIELD.into(),
                    t_s: self.t + hh,
                });
            }
            make_step(self.t, hh, &self.y, &self.st, &mut self.step);
            let landed = self.land_on_event(hh);
            self.stats.accepted += 1;
            let ctrl = observe(&self.step, &self.st.end);
            self.advance(landed);
            if ctrl == Control::Stop {
                return Ok(Control::Stop);
            }
            let fac = growth(err);
            self.h = if last || landed.is_some() {
                self.h.max(hh)
            } else {
                hh * fac
            };
            if last {
                break;
            }
        }
        Ok(Control::Continue)
    }

    fn check_budget(&self) -> Result<()> {
        if self.stats.accepted + self.stats.rejected >= self.set.max_steps {
            return Err(Error::StepBudget {
                field: crate::error::SOLVER_BUDGET_FIELD.into(),
                steps: self.set.max_steps,
                t_s: self.t,
                end_s: self.t_end,
            });
        }
        Ok(())
    }

    fn attempt(&mut self, h: f64) {
        let rtol = self.set.rtol;
        attempt(
            self.sys,
            self.t,
            &self.y,
            h,
            rtol,
            &self.scales,
            self.ne,
            &mut self.st,
        );
        self.stats.rhs_evals += 6;
    }

    /// Finds the earliest event sign change inside the step just made (of size `hh`)
    /// and re-takes the step to end exactly there; the event and its value before.
    fn land_on_event(&mut self, hh: f64) -> Option<(usize, f64)> {
        if self.nev == 0 {
            return None;
        }
        let mut best: Option<(f64, usize)> = None;
        // st.g: the events at the step's end, evaluated with its last stage
        for (k, gp) in self.g_prev.iter().enumerate() {
            if sign_change(*gp, self.st.g[k]) {
                let step = &self.step;
                let te = locate(
                    self.sys,
                    k,
                    (step.t0, step.t1),
                    |t| step.dense(t),
                    *gp,
                    self.st.g[k],
                    &mut self.scratch,
                );
                if best.is_none_or(|(tb, _)| te < tb) {
                    best = Some((te, k));
                }
            }
        }
        let (te, k) = best?;
        let hev = te - self.t;
        if !(hev > 1e-13 * self.t.abs().max(1e-3) && hev < hh) {
            return None;
        }
        // the first attempt's stages are not needed after a landing: overwrite them
        self.attempt(hev);
        make_step(self.t, hev, &self.y, &self.st, &mut self.step);
        self.stats.events += 1;
        Some((k, self.g_prev[k]))
    }

    /// Moves to the end of the accepted step: the event signs (after landing on an
    /// event, the side it crossed to) and the FSAL stage.
    fn advance(&mut self, landed: Option<(usize, f64)>) {
        self.t = self.step.t1;
        self.y = self.step.y1;
        if self.nev > 0 {
            // st.g: the events at the step's end (after a landing, those of the re-taken
            // step, which ends at the event)
            for (k, gp) in self.g_prev.iter_mut().enumerate() {
                let g = self.st.g[k];
                *gp = match landed {
                    Some((kk, before)) if kk == k => {
                        -before.signum() * g.abs().max(f64::MIN_POSITIVE)
                    }
                    _ => g,
                };
            }
        }
        if landed.is_some() {
            // the right-hand side may jump at the event: no FSAL reuse
            self.st.k[0] = self.sys.rhs(self.t, &self.y);
            self.stats.rhs_evals += 1;
        } else {
            self.st.k[0] = self.st.k[6];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x'' = −ω² x, x(0) = 1.
    struct Osc(f64);
    impl Ode<2> for Osc {
        fn rhs(&self, _t: f64, y: &[f64; 2]) -> [f64; 2] {
            [y[1], -self.0 * self.0 * y[0]]
        }
        fn scales(&self) -> [f64; 2] {
            [1.0, self.0]
        }
        fn event_count(&self) -> usize {
            1
        }
        fn events(&self, _t: f64, y: &[f64; 2], out: &mut [f64]) {
            out[0] = y[0];
        }
        type End = ();
        fn end(&self, _t: f64, _y: &[f64; 2]) {}
    }

    #[test]
    fn oscillator_matches_closed_form_and_finds_zero_crossings() {
        let w = 2.0 * std::f64::consts::PI * 100.0;
        let set = Settings {
            rtol: 1e-9,
            h_max: 1e-3,
            ..Default::default()
        };
        let mut crossings = Vec::new();
        let mut worst: f64 = 0.0;
        let stats = integrate(&Osc(w), 0.0, [1.0, 0.0], 0.05, &[], &set, |s, _| {
            for j in 0..=4 {
                let t = s.t0 + (s.t1 - s.t0) * j as f64 / 4.0;
                worst = worst.max((s.dense(t)[0] - (w * t).cos()).abs());
            }
            if s.y1[0].abs() < 1e-9 {
                crossings.push(s.t1);
            }
            Control::Continue
        })
        .unwrap();
        assert!(worst < 1e-6, "dense output error {worst}");
        // zero crossings at (2k+1)/(4·100 Hz)
        assert_eq!(crossings.len(), 10, "{crossings:?}");
        for (k, t) in crossings.iter().enumerate() {
            let exact = (2 * k + 1) as f64 / 400.0;
            assert!((t - exact).abs() < 1e-9, "{t} vs {exact}");
        }
        assert_eq!(stats.events, 10);
    }

    #[test]
    fn step_budget_is_a_typed_error() {
        let set = Settings {
            rtol: 1e-12,
            max_steps: 50,
            ..Default::default()
        };
        let e = integrate(&Osc(1e4), 0.0, [1.0, 0.0], 1.0, &[], &set, |_, _| {
            Control::Continue
        })
        .unwrap_err();
        assert!(matches!(e, Error::StepBudget { steps: 50, .. }));
    }
}
