//! The validation table: every report figure the project reproduces.
