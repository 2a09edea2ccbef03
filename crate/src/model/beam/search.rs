//! Searches over beam-model runs: the lowest speed at which a wheel flat makes the
//! wheel lose contact (Section 4.3's zero-load speeds).

use crate::error::{Error, Result};
use crate::formulas::flat::{self, FlatShape};
use crate::model::beam::run::{run_assembled, BeamSettings};
use crate::model::beam::system::Assembled;
use crate::model::excitation::{Excitation, Source};

/// One flat passage first touching 1 ms after the start: the excitation and the run
/// length (the passage plus `post_s`), for a `shape` flat of length `length_m` (m) on a
/// wheel of radius `radius_m` (m) at `speed_m_s` (m/s).
pub fn flat_passage(
    shape: FlatShape,
    length_m: f64,
    radius_m: f64,
    speed_m_s: f64,
    post_s: f64,
) -> (Excitation, f64) {
    let exc = Excitation::new(
        speed_m_s,
        vec![Source::Flat {
            shape,
            length_m,
            depth_m: flat::depth(shape, length_m, radius_m),
            radius_m,
            start_m: speed_m_s * 1e-3,
            period_m: None,
        }],
    );
    (exc, 1e-3 + length_m / speed_m_s + post_s)
}

/// The lowest speed (m/s) in [`lo`, `hi`] with a zero-load interval: scanned in `n`
/// equal steps, then bisected to `tol` (m/s). `None` when no speed of the scan lifts
/// the wheel. 5 ms after the passage are simulated (the wheel lands within it).
#[allow(clippy::too_many_arguments)]
pub fn liftoff_speed(
    m: &Assembled,
    shape: FlatShape,
    length_m: f64,
    radius_m: f64,
    lo: f64,
    hi: f64,
    n: usize,
    tol: f64,
    set: &BeamSettings,
) -> Result<Option<f64>> {
    if !(lo > 0.0 && hi > lo && hi.is_finite() && n >= 1 && tol > 0.0) {
        return Err(Error::invalid(
            "speed_range",
            "needs 0 < speed_min < speed_max, at least one step and a positive tolerance",
        ));
    }
    let lifts = |v: f64| -> Result<bool> {
        let (exc, dur) = flat_passage(shape, length_m, radius_m, v, 5e-3);
        Ok(!run_assembled(m, &exc, dur, set, &mut |_| true)?
            .zero_load
            .is_empty())
    };
    let mut prev = lo;
    if lifts(lo)? {
        return Ok(Some(lo));
    }
    for i in 1..=n {
        let v = lo + (hi - lo) * i as f64 / n as f64;
        if lifts(v)? {
            let (mut a, mut b) = (prev, v);
            while b - a > tol {
                let c = 0.5 * (a + b);
                if lifts(c)? {
                    b = c;
                } else {
                    a = c;
                }
            }
            return Ok(Some(b));
        }
        prev = v;
    }
    Ok(None)
}
