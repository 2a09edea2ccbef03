//! `railimpact bench`: speed figures printed, never asserted.
