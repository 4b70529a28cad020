//! Capillary physics of the late-time shell, each number once with its
//! source.
//!
//! - Rayleigh–Plateau instability of a liquid cylinder of radius a
//!   (Rayleigh 1878, "On the instability of jets", Proc. London Math. Soc.
//!   10, 4; inviscid): the fastest mode has k a = 0.697, wavelength
//!   λ = 2π a / 0.697 = 9.015 a (9.02 a as usually quoted, the value used
//!   here), and grows at s = 0.343 √(σ/(ρa³)). One
//!   wavelength of cylinder, π a² λ, makes one drop of radius
//!   (3 · 9.02 / 4)^{1/3} a = 1.89 a.
//! - Taylor–Culick speed of a hole's rim in a sheet of thickness h
//!   (Taylor 1959, Proc. R. Soc. A 253, 313; Culick 1960, J. Appl. Phys.
//!   31, 1128): v = √(2σ/(ρh)).

/// Growth rate of the fastest Rayleigh–Plateau mode over √(σ/(ρa³)).
pub const RP_GROWTH_COEFFICIENT: f64 = 0.343;

/// Wavelength of the fastest Rayleigh–Plateau mode over the radius, 2π/0.697.
pub const RP_WAVELENGTH_OVER_RADIUS: f64 = 9.02;

/// Radius of the drop one fastest wavelength makes, over the cylinder's radius.
pub const RP_DROP_RADIUS_OVER_RADIUS: f64 = 1.89;

/// Growth times from a ligament's or the ring's formation to its
/// break-up into drops: an initial corrugation of e⁻⁵ ≈ 0.7 % of the tube
/// radius grown to the radius (a choice: the seed does not give the
/// ring's lifetime).
pub const RP_EFOLDS: f64 = 5.0;

/// The late-time model's time grid for its event searches (break-up,
/// Rayleigh–Plateau e-folds): 1 ns, well under every capillary time of a
/// µm wall (s⁻¹ ≥ 20 ns for a ≤ 1 µm at σ = 0.55 N/m).
pub const TIME_STEP_S: f64 = 1e-9;

/// Rayleigh–Plateau growth rate of the fastest mode, 0.343 √(σ/(ρa³)) (1/s),
/// for a cylinder of radius `a` (m) of density `rho` and surface tension `sigma`.
pub fn rp_growth_rate(a: f64, rho: f64, sigma: f64) -> f64 {
    RP_GROWTH_COEFFICIENT * (sigma / (rho * a.powi(3))).sqrt()
}

/// Taylor–Culick speed √(2σ/(ρh)) of a hole's rim in a wall of thickness `h` (m/s).
pub fn taylor_culick_speed(h: f64, rho: f64, sigma: f64) -> f64 {
    (2.0 * sigma / (rho * h)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The three Rayleigh numbers are one mode: λ/a = 2π/0.697 = 9.015
    /// (9.02 as the literature rounds it; 0.697 has three figures, so the
    /// two agree to its ±0.07 %, checked here to 0.1 %), and one
    /// wavelength of cylinder holds one drop of radius 1.89 a.
    #[test]
    fn the_rayleigh_plateau_numbers_are_one_mode() {
        let ka = 0.697;
        let lambda = 2.0 * std::f64::consts::PI / ka;
        assert!(
            (RP_WAVELENGTH_OVER_RADIUS / lambda - 1.0).abs() < 1e-3,
            "{lambda}"
        );
        let drop = (3.0 * RP_WAVELENGTH_OVER_RADIUS / 4.0).cbrt();
        assert!((drop - RP_DROP_RADIUS_OVER_RADIUS).abs() < 5e-3, "{drop}");
    }

    /// A 1 µm tin sheet (σ = 0.55 N/m, ρ = 6824) opens at 12.7 m/s.
    #[test]
    fn a_micron_tin_sheet_opens_at_13_m_s() {
        let v = taylor_culick_speed(1e-6, 6824.0, 0.55);
        assert!((v - (1.1 / 6824e-6_f64).sqrt()).abs() < 1e-12);
        assert!((v - 12.70).abs() < 0.01, "{v}");
    }
}
