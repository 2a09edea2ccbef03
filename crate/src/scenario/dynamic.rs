//! Scenario kinds for the time-domain model (filled in by the solver work).

use crate::error::{Error, Result};
use crate::input::Obj;
use crate::output::Output;
use crate::units::System;

use super::Progress;

/// A parsed impact scenario.
pub struct ImpactScenario;

/// Parses an impact scenario.
pub fn parse_impact(_o: &mut Obj<'_>) -> Result<ImpactScenario> {
    Err(Error::invalid("kind", "the time-domain model is not built yet"))
}

macro_rules! todo_kind {
    ($($name:ident),*) => {$(
        pub(super) fn $name(_o: Obj<'_>, _s: System) -> Result<Output> {
            Err(Error::invalid("kind", concat!(stringify!($name), ": the time-domain model is not built yet")))
        }
    )*};
}
macro_rules! todo_kind_p {
    ($($name:ident),*) => {$(
        pub(super) fn $name(_o: Obj<'_>, _s: System, _p: Progress<'_>) -> Result<Output> {
            Err(Error::invalid("kind", concat!(stringify!($name), ": the time-domain model is not built yet")))
        }
    )*};
}
todo_kind!(impact, modes);
todo_kind_p!(flat_sweep, liftoff, joint_speed_sweep, speed_limit, flat_from_reading);
