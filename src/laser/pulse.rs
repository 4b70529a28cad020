//! From the laser pulse to the solver's heating (seed, "Experimental setup"
//! and "Similarity in droplet expansion").

/// Peak intensity of a Gaussian pulse as the seed defines it,
/// I_L = 4 E_L / (τ π D_L²) (W/m²), with E_L the pulse energy (J), τ the
/// duration (s) and D_L the focal FWHM diameter (m).
pub fn intensity_w_m2(energy_j: f64, duration_s: f64, focal_diameter_m: f64) -> f64 {
    4.0 * energy_j / (duration_s * std::f64::consts::PI * focal_diameter_m * focal_diameter_m)
}

/// Absorbed specific energy per droplet mass, E = A · 3 I_L τ / (4 ρ R)
/// (J/kg): the seed's E_exp = 3Iτ/(4ρR) times the absorption A (the seed's
/// estimate E_sim/E_exp ≈ 0.125).
pub fn absorbed_specific_energy(
    intensity_w_m2: f64,
    duration_s: f64,
    absorption: f64,
    density: f64,
    radius_m: f64,
) -> f64 {
    absorption * 3.0 * intensity_w_m2 * duration_s / (4.0 * density * radius_m)
}

/// Intensity that gives `specific` absorbed energy per mass (inverse of
/// [`absorbed_specific_energy`]).
pub fn intensity_for_specific_energy(
    specific: f64,
    duration_s: f64,
    absorption: f64,
    density: f64,
    radius_m: f64,
) -> f64 {
    specific * 4.0 * density * radius_m / (absorption * 3.0 * duration_s)
}

/// W/cm² → W/m².
pub const W_CM2: f64 = 1e4;

#[cfg(test)]
mod tests {
    use super::*;

    /// Seed: I = (0.4–8.0)e13 W/cm² corresponds to E_exp = 3Iτ/4ρR =
    /// (0.14–2.81)e6 J/kg for the 49 um droplet (τ = 800 fs), with the liquid
    /// density 6980 kg/m³ (see `materials::tin::LIQUID_DENSITY_KG_M3`).
    #[test]
    fn seed_intensity_range_maps_to_its_specific_energies() {
        let (tau, rho, r) = (
            800e-15,
            crate::materials::tin::LIQUID_DENSITY_KG_M3,
            24.5e-6,
        );
        let e = |i_w_cm2: f64| absorbed_specific_energy(i_w_cm2 * W_CM2, tau, 1.0, rho, r);
        assert!((e(0.4e13) - 0.14e6).abs() / 0.14e6 < 0.01, "{}", e(0.4e13));
        assert!((e(8.0e13) - 2.81e6).abs() / 2.81e6 < 0.01, "{}", e(8.0e13));
        let i = intensity_for_specific_energy(1.408e6, tau, 1.0, rho, r) / W_CM2;
        assert!((e(i) - 1.408e6).abs() < 1e-3);
    }

    /// I_L = 4E/(τπD²): 1.66 mJ, 800 fs, 60 um FWHM → 7.3e13 W/cm², the
    /// seed's highest intensity point.
    #[test]
    fn top_laser_energy_gives_the_seed_top_intensity() {
        let i = intensity_w_m2(1.66e-3, 800e-15, 60e-6) / W_CM2;
        assert!((i - 7.34e13).abs() / 7.34e13 < 0.01, "{i:e}");
    }
}
