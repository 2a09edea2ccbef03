//! Dynamic models: the excitations (joint, flats, measured profiles), the 4-DOF
//! wheel/rail impact model of Tables 4-1 and 4-2, and its linearised modes.

pub mod excitation;
pub mod four_dof;
pub mod modes;
pub mod profile;
