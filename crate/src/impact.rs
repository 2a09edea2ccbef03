//! The model catalogue: the impact models a scenario can choose, and the one way to run
//! one. The generic runner ([`crate::sim::run`]) names no model; this is the only place
//! that lists them. A new model adds a variant here and its arms.

mod beam;

pub use beam::BeamModel;

use crate::error::Result;
use crate::model::eigen::ModeN;
use crate::model::excitation::Excitation;
use crate::model::{four_dof, seven_dof};
use crate::sim::{self, History, RunSettings, Summary};

/// A built impact model: the 4-DOF wood-tie model, the 7-DOF concrete-tie model, or the
/// beam model (a Timoshenko rail on discrete supports under the 4-DOF vehicle).
#[derive(Debug, Clone, PartialEq)]
pub enum Model {
    Four(four_dof::FourDof),
    Seven(seven_dof::SevenDof),
    Beam(Box<BeamModel>),
}

impl Model {
    /// One run from static equilibrium under `exc` to `t_end_s` (s), with the joint
    /// gap passage at `gap_s` (s) if any, reporting progress (fraction of simulated
    /// time; `false` cancels). See [`sim::run`]; the beam model takes the joint gap from
    /// the excitation's first joint and its step budget from `rs.solver.max_steps`
    /// ([`BeamModel::run_full`]).
    pub fn run(
        &self,
        exc: &Excitation,
        t_end_s: f64,
        gap_s: Option<f64>,
        rs: &RunSettings,
        progress: &mut dyn FnMut(f64) -> bool,
    ) -> Result<(Summary, Option<History>)> {
        // the caller's wall-clock budget, if any, at the start and at each report
        crate::budget::guarded(progress, |progress| {
            // a lumped model's system; for a run of peaks only (`rs.energy_account` off)
            // without the energy quadratures
            macro_rules! lumped {
                ($sys:expr) => {
                    sim::run(&$sys, exc, t_end_s, gap_s, rs, progress)
                };
            }
            let peaks_only = !rs.energy_account;
            match self {
                Model::Four(m) if peaks_only => lumped!(four_dof::Impact::peaks_only(m, exc)),
                Model::Four(m) => lumped!(four_dof::Impact::new(m, exc)),
                Model::Seven(m) if peaks_only => lumped!(seven_dof::Impact7::peaks_only(m, exc)),
                Model::Seven(m) => lumped!(seven_dof::Impact7::new(m, exc)),
                Model::Beam(m) => m
                    .run_full(exc, t_end_s, rs, progress)
                    .map(|(s, h, _)| (s, h)),
            }
        })
    }

    /// Static wheel load, N.
    pub fn fst(&self) -> f64 {
        match self {
            Model::Four(m) => m.fst,
            Model::Seven(m) => m.fst,
            Model::Beam(m) => m.fst(),
        }
    }

    /// Scenario name of the model.
    pub fn name(&self) -> &'static str {
        match self {
            Model::Four(_) => "4dof",
            Model::Seven(_) => "7dof",
            Model::Beam(_) => "beam",
        }
    }

    /// Linearised modes with the names of their coordinates (none for the beam model,
    /// whose rail modes are described by its receptance instead).
    pub fn modes(&self) -> (Vec<&'static str>, Vec<ModeN>) {
        match self {
            Model::Four(m) => (
                vec!["car body", "wheelset", "rail", "tie/ballast"],
                four_dof::modes(m)
                    .into_iter()
                    .map(|x| ModeN {
                        frequency_hz: x.frequency_hz,
                        shape: x.shape.to_vec(),
                    })
                    .collect(),
            ),
            Model::Seven(m) => (
                vec![
                    "car body",
                    "side frame",
                    "side frame pitch",
                    "wheelset",
                    "rail",
                    "tie",
                    "ballast",
                    "tie mode 1",
                    "tie mode 2",
                    "tie mode 3",
                    "tie mode 4",
                ],
                seven_dof::modes(m),
            ),
            Model::Beam(_) => (Vec::new(), Vec::new()),
        }
    }
}

impl From<four_dof::FourDof> for Model {
    fn from(m: four_dof::FourDof) -> Self {
        Model::Four(m)
    }
}

impl From<seven_dof::SevenDof> for Model {
    fn from(m: seven_dof::SevenDof) -> Self {
        Model::Seven(m)
    }
}
