//! The run trait: what the generic runner ([`crate::sim`]) needs from an impact model
//! beyond its equations of motion. Each model implements it in its own file; the runner
//! names no model.

use crate::model::excitation::{Excitation, Point};
use crate::solver::{LastStages, Ode};

/// The state length of a run of peaks only, for a model of `all` states whose first
/// `motion` are its motion: the motion alone, or (the crate's feature `compact`, the
/// page's small wasm) all of them, so the runner is compiled once per model. Where that
/// feature is read for the state; the 7-DOF forces' inlining reads it too.
pub const fn peaks_only_states(all: usize, motion: usize) -> usize {
    if cfg!(feature = "compact") {
        all
    } else {
        motion
    }
}

/// What the run needs from an impact model beyond its equations of motion. With its
/// energy account ([`ImpactSystem::ENERGY_ACCOUNT`]) the last five states of a model are
/// the quadratures [vehicle, contact, pad, foundation dissipation, excitation work] (J);
/// without it (a run of peaks only) the state is the motion alone. At each step's end
/// the model reports its [`Sample`] (`Ode::End`), computed with the step's last stage.
pub trait ImpactSystem<const N: usize>: Ode<N, End = Sample> {
    /// Whether the state ends with the five energy quadratures.
    const ENERGY_ACCOUNT: bool;
    /// Forces and displacements at (t, y): the model's step-end report, on its own.
    fn sample(&self, t: f64, y: &[f64; N]) -> Sample {
        self.end(t, y)
    }
    /// Mechanical energy at (t, y), J.
    fn energy(&self, t: f64, y: &[f64; N]) -> f64;
    /// Static wheel load, N.
    fn static_load(&self) -> f64;
    /// Highest linearised angular frequency, rad/s (bounds explicit steps).
    fn omega_max(&self) -> f64;
}

/// One instant of an impact run (SI).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Wheel/rail contact force, N.
    pub wheel_rail_n: f64,
    /// Rail/tie (tie-plate) force, N.
    pub rail_tie_n: f64,
    /// Force into the foundation (tie/ballast for the 4-DOF, ballast/subgrade for the
    /// 7-DOF), N.
    pub foundation_n: f64,
    /// Suspension force at the wheel (spring group, or primary), N.
    pub suspension_n: f64,
    /// Wheel/rail geometry error (flat, dip, profile), m.
    pub geometry_error_m: f64,
    /// Car body, wheelset, rail and tie displacements, m.
    pub displacements_m: [f64; 4],
}

/// A lumped impact model under its excitation, evaluated through its element forces:
/// one evaluation of the excitation and the forces at (t, y) gives the derivative, the
/// event functions and the run's [`Sample`]. The 4-DOF and 7-DOF models implement it;
/// their [`Ode`] follows (below), so the integrator's last stage of an attempt, the
/// event test there and the observer's sample come from the same forces.
pub trait Lumped<const N: usize> {
    /// The element forces of one instant, with what the derivative needs besides.
    type Forces;
    /// The excitation the model runs under.
    fn excitation(&self) -> &Excitation;
    /// The element forces at state `y` under the excitation point `e`.
    fn forces(&self, y: &[f64; N], e: &Point) -> Self::Forces;
    /// The equations of motion and the energy quadratures at `y` with `e` and `f`.
    fn derivative(&self, y: &[f64; N], e: &Point, f: &Self::Forces) -> [f64; N];
    /// What a run reports at `y` with `e` and `f`.
    fn sample_of(&self, y: &[f64; N], e: &Point, f: &Self::Forces) -> Sample;
    /// The event functions (contact, pad) from the forces into `out`.
    fn event_values(f: &Self::Forces, out: &mut [f64]);
    /// Absolute scale of each state for the error norm ([`Ode::scales`]).
    fn scales(&self) -> [f64; N];
    /// How many leading states enter the error norm ([`Ode::error_controlled`]).
    fn error_controlled(&self) -> usize;
    /// Number of event functions ([`Ode::event_count`]).
    fn event_count(&self) -> usize;
}

impl<const N: usize, M: Lumped<N>> Ode<N> for M {
    type End = Sample;

    #[inline]
    fn rhs(&self, t: f64, y: &[f64; N]) -> [f64; N] {
        let e = self.excitation().at(t);
        self.derivative(y, &e, &self.forces(y, &e))
    }

    #[inline]
    fn end(&self, t: f64, y: &[f64; N]) -> Sample {
        let e = self.excitation().at(t);
        self.sample_of(y, &e, &self.forces(y, &e))
    }

    #[inline]
    fn rhs_end(&self, t: f64, y: &[f64; N], out: &mut [f64]) -> ([f64; N], Sample) {
        let e = self.excitation().at(t);
        let f = self.forces(y, &e);
        M::event_values(&f, out);
        (self.derivative(y, &e, &f), self.sample_of(y, &e, &f))
    }

    #[inline]
    fn rhs_then_end(
        &self,
        t: f64,
        y_a: &[f64; N],
        next: impl FnOnce(&[f64; N]) -> [f64; N],
        st: LastStages<'_, N>,
        out: &mut [f64],
    ) -> Sample {
        let e = self.excitation().at(t);
        *st.k_a = self.derivative(y_a, &e, &self.forces(y_a, &e));
        *st.y_b = next(st.k_a);
        let f = self.forces(st.y_b, &e);
        M::event_values(&f, out);
        *st.k_b = self.derivative(st.y_b, &e, &f);
        self.sample_of(st.y_b, &e, &f)
    }

    fn scales(&self) -> [f64; N] {
        Lumped::scales(self)
    }

    fn error_controlled(&self) -> usize {
        Lumped::error_controlled(self)
    }

    fn event_count(&self) -> usize {
        Lumped::event_count(self)
    }

    #[inline]
    fn events(&self, t: f64, y: &[f64; N], out: &mut [f64]) {
        M::event_values(&self.forces(y, &self.excitation().at(t)), out);
    }
}
