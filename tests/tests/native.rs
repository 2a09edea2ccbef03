//! The reference tests, natively.
railimpact_reference_tests::reference_tests!(test);
