//! Stress-wave speeds in the rail, Section 3.5, Eqs 13-15. SI throughout: E in Pa,
//! density in kg/m³, lengths in m, ω in rad/s, speeds in m/s.

/// Eq 13: longitudinal bar wave speed c = √(E/ρ), m/s.
pub fn bar_speed(e_pa: f64, density_kg_m3: f64) -> f64 {
    (e_pa / density_kg_m3).sqrt()
}

/// Eq 14: bending-wave speed of the rail head as a beam of thickness `h_m` at forcing
/// frequency `omega_rad_s`: c_b = [ω² E h² / (12 ρ)]^(1/4), m/s.
pub fn head_bending_speed(omega_rad_s: f64, e_pa: f64, h_m: f64, density_kg_m3: f64) -> f64 {
    (omega_rad_s * omega_rad_s * e_pa * h_m * h_m / (12.0 * density_kg_m3)).powf(0.25)
}

/// Eq 15: bending-wave speed of the whole rail of second moment `i_m4` and area
/// `a_m2`: c_b = [ω² E I / (ρ A)]^(1/4), m/s.
pub fn rail_bending_speed(
    omega_rad_s: f64,
    e_pa: f64,
    i_m4: f64,
    a_m2: f64,
    density_kg_m3: f64,
) -> f64 {
    (omega_rad_s * omega_rad_s * e_pa * i_m4 / (density_kg_m3 * a_m2)).powf(0.25)
}

/// The fundamental angular frequency (rad/s) of a half-sine pulse of the given
/// fundamental period, as the report uses for the hammer blow (600 µs → 10,470 rad/s).
pub fn omega_of_period(period_s: f64) -> f64 {
    std::f64::consts::TAU / period_s
}
