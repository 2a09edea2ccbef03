//! Time integration. One file per method (ode-solvers style): `dopri5` (adaptive
//! Dormand-Prince 5(4) with dense output and event location) and `rk4` (classical
//! fixed step, for cross-checks); `events` holds the event location on the dense output,
//! `step_size` the adaptive step's selection.
//! Both run under a step budget and return a typed error instead of running unbounded.

// state arrays are indexed in parallel (y, k1..k7, scales): index loops read best
#![allow(clippy::needless_range_loop)]

pub mod dopri5;
mod events;
pub mod rk4;
mod step_size;

/// A first-order system y' = f(t, y) of `N` states, the first `ne` error-controlled
/// (the rest are quadratures such as dissipated energy).
pub trait Ode<const N: usize> {
    /// The derivative at (t, y).
    fn rhs(&self, t: f64, y: &[f64; N]) -> [f64; N];

    /// Absolute scale of each state for the error norm (units of that state).
    fn scales(&self) -> [f64; N];

    /// How many leading states enter the error norm.
    fn error_controlled(&self) -> usize {
        N
    }

    /// Number of event functions (sign changes located exactly, e.g. contact loss).
    fn event_count(&self) -> usize {
        0
    }

    /// The event functions at (t, y) into `out` (`event_count` of them); an event is
    /// a sign change of one of them.
    fn events(&self, _t: f64, _y: &[f64; N], _out: &mut [f64]) {}

    /// What the model reports at the end of each accepted step (its forces, say),
    /// handed to the observer with the step: from the evaluation that gives the step's
    /// last stage, so the observer need not evaluate the model there again. `()` for a
    /// system with nothing to report.
    type End: Copy + Default;

    /// [`Ode::End`] at (t, y) on its own.
    fn end(&self, t: f64, y: &[f64; N]) -> Self::End;

    /// The derivative at (t, y), the event functions there into `out` and
    /// [`Ode::End`]: what `rhs`, `events` and `end` give, from one evaluation of the
    /// model where it can share the work (its forces). The adaptive integrator asks for
    /// it at the end of every attempt, the point where it tests for events, whose
    /// derivative the next step reuses (FSAL) and which the observer is told of.
    fn rhs_end(&self, t: f64, y: &[f64; N], out: &mut [f64]) -> ([f64; N], Self::End) {
        self.events(t, y, out);
        (self.rhs(t, y), self.end(t, y))
    }

    /// The last two stages of an adaptive attempt, which share their time `t`: the
    /// derivative at `y_a` into `st.k_a`, the state `next(it)` into `st.y_b`, and
    /// [`Ode::rhs_end`] there (the derivative into `st.k_b`, the events into `out`,
    /// [`Ode::End`] returned). A system whose input depends on the time alone (an
    /// excitation) evaluates that input once for both. Written in place: a long state's
    /// arrays returned by value were copied by memcpy calls.
    #[inline]
    fn rhs_then_end(
        &self,
        t: f64,
        y_a: &[f64; N],
        next: impl FnOnce(&[f64; N]) -> [f64; N],
        st: LastStages<'_, N>,
        out: &mut [f64],
    ) -> Self::End {
        *st.k_a = self.rhs(t, y_a);
        *st.y_b = next(st.k_a);
        let (k_b, end) = self.rhs_end(t, st.y_b, out);
        *st.k_b = k_b;
        end
    }
}

/// Where [`Ode::rhs_then_end`] writes: the two derivatives and the state between them.
pub struct LastStages<'a, const N: usize> {
    pub k_a: &'a mut [f64; N],
    pub y_b: &'a mut [f64; N],
    pub k_b: &'a mut [f64; N],
}

/// What an observer asks the integrator to do after a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    Continue,
    Stop,
}

/// Integrator statistics.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    pub accepted: usize,
    pub rejected: usize,
    pub rhs_evals: usize,
    pub events: usize,
    /// Time reached (the end time unless an observer stopped early).
    pub t_end: f64,
}

/// Integration settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Relative tolerance (dopri5) — the accuracy knob.
    pub rtol: f64,
    /// Largest step, s.
    pub h_max: f64,
    /// Fixed step for rk4, s.
    pub h_fixed: f64,
    /// Step budget: accepted + rejected steps.
    pub max_steps: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            rtol: 1e-6,
            h_max: 1e-3,
            h_fixed: 2e-6,
            max_steps: 2_000_000,
        }
    }
}

/// The ends of the integration segments: the breakpoints strictly inside (t0, t_end),
/// sorted, then t_end.
pub(crate) fn segment_ends(breakpoints: &[f64], t0: f64, t_end: f64) -> Vec<f64> {
    let mut bps: Vec<f64> = breakpoints
        .iter()
        .copied()
        .filter(|b| *b > t0 && *b < t_end)
        .collect();
    bps.sort_by(f64::total_cmp);
    bps.push(t_end);
    bps
}
