//! Reference tests of the railimpact core against the report.
