//! Electron coefficients of liquid tin, exactly as printed in the seed's
//! Appendix A (eqs 1a–7a), converted to SI.
//!
//! Units in the seed: C_e in 10⁵ J/m³/K, u_e and P_e in GPa, ν in s⁻¹,
//! α in 10¹⁷ W/K/m³, T in K. The fits were made at the QMD density
//! 6.05 g/cm³ ([`FIT_DENSITY_KG_M3`]) and hold up to T_e = 100 000 K
//! ([`MAX_ELECTRON_TEMPERATURE_K`]).
//!
//! Readings of the printed formulas (where they are ambiguous):
//! - **V_s (below eq 6a).** "V_s = 3×10¹⁴ T_e (SI)" cannot be a velocity
//!   (3×10¹⁸ m/s at 10⁴ K). For a degenerate sp-electron gas
//!   C_s V_s² = π² n_s k_B² T_e / m*; with 4 sp electrons per atom,
//!   n_at = 3.5×10²⁸ m⁻³ and m* = 0.83 m_e (Appendix A) this is
//!   3.5×10¹⁴ T_e W/(m·K·s). So the printed number is the product
//!   C_s V_s² = 3×10¹⁴ T_e, and κ_e = 3×10¹⁴ T_e / (3(ν_si + ν_ss))
//!   ([`kappa_e`]). Check: T_e = T_i = 1000 K gives κ_e = 41.9 W/(m·K),
//!   near liquid tin's measured ≈ 30 W/(m·K).
//! - **u_e (eq 2a) against C_e (eq 1a).** du_e/dT_e from 2a is 5.55×10⁴
//!   J/m³/K at 1000 K while 1a gives 1.47×10⁵; they agree at 10⁴ K
//!   (5.96×10⁵ against 5.95×10⁵). The solver uses C_e (1a) as the heat
//!   capacity and the electron energy ∫C_e dT ([`electron_energy_density`],
//!   exact cubic), so that its energy balance is exact; eq 2a is kept
//!   ([`u_e_printed`]) for the comparison only.
//! - **κ_e units.** Printed "W m/K"; the Drude expression gives W/(m·K).

/// Density of the QMD cell the fits were made at (6.05 g/cm³), kg/m³.
pub const FIT_DENSITY_KG_M3: f64 = 6050.0;

/// Upper electron temperature of the fits' validity (100 000 K, Appendix A), K.
pub const MAX_ELECTRON_TEMPERATURE_K: f64 = 1.0e5;

/// Electron heat capacity, eq (1a): C_e = 1 + 4.64×10⁻⁴ T_e + 3.1×10⁻⁹ T_e²
/// in 10⁵ J/m³/K. Returns J/(m³·K).
pub fn c_e(te: f64) -> f64 {
    1e5 * (1.0 + 4.64e-4 * te + 3.1e-9 * te * te)
}

/// Electron thermal energy density ∫₀^T_e C_e dT (eq 1a integrated), J/m³.
pub fn electron_energy_density(te: f64) -> f64 {
    1e5 * te * (1.0 + te * (4.64e-4 / 2.0 + te * 3.1e-9 / 3.0))
}

/// Inverse of [`electron_energy_density`] (Newton on the monotone cubic), K.
pub fn electron_temperature(u: f64, guess: f64) -> f64 {
    let mut t = if guess > 0.0 { guess } else { u / 1e5 };
    for _ in 0..50 {
        let f = electron_energy_density(t) - u;
        let dt = f / c_e(t);
        t -= dt;
        if t < 0.0 {
            t = 0.0;
        }
        if dt.abs() <= 1e-12 * t.max(1.0) {
            break;
        }
    }
    t
}

/// Electron internal energy density, eq (2a) as printed:
/// u_e = 0.54 − 4.47×10⁻⁶ T_e + 3.0×10⁻⁸ T_e² in GPa. Returns Pa (J/m³).
/// Not used by the solver (see the module note).
pub fn u_e_printed(te: f64) -> f64 {
    1e9 * (0.54 - 4.47e-6 * te + 3.0e-8 * te * te)
}

/// d u_e/dT_e of eq (2a), J/(m³·K), for the comparison with eq (1a).
pub fn du_e_dt_printed(te: f64) -> f64 {
    1e9 * (-4.47e-6 + 2.0 * 3.0e-8 * te)
}

/// Electron pressure, eq (3a): P_e = 5.785×10⁻⁵ T_e + 2.462×10⁻⁸ T_e² in
/// GPa. Returns Pa.
pub fn p_e(te: f64) -> f64 {
    1e9 * (5.785e-5 * te + 2.462e-8 * te * te)
}

/// s–s electron collision frequency, eq (4a):
/// ν_ss = (√((8×10⁻⁵ T_e)² + 0.49) − 0.7)×10¹⁵, s⁻¹.
pub fn nu_ss(te: f64) -> f64 {
    let a = 8e-5 * te;
    ((a * a + 0.49).sqrt() - 0.7) * 1e15
}

/// Electron–ion collision frequency, eq (5a): ν_si = 3×10¹⁴ T_i/(36 + 0.09 T_i), s⁻¹.
pub fn nu_si(ti: f64) -> f64 {
    3e14 * ti / (36.0 + 0.09 * ti)
}

/// C_s V_s² of eq (6a), read as the printed "3×10¹⁴ T_e (SI)" (see the
/// module note), W/(m·K·s).
pub fn cs_vs2(te: f64) -> f64 {
    3e14 * te
}

/// Electron thermal conductivity, eq (6a): κ_e = C_s V_s² / (3(ν_si + ν_ss)),
/// W/(m·K).
pub fn kappa_e(te: f64, ti: f64) -> f64 {
    cs_vs2(te) / (3.0 * (nu_si(ti) + nu_ss(te)))
}

/// Electron–ion exchange coefficient, eq (7a):
/// α = 0.41 + 1.91×10⁻⁸ T_e + 3.64×10⁻¹¹ T_e² in 10¹⁷ W/K/m³. Returns W/(K·m³).
pub fn alpha(te: f64) -> f64 {
    1e17 * (0.41 + 1.91e-8 * te + 3.64e-11 * te * te)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The check numbers of the readings, computed by hand from the printed
    /// formulas.
    #[test]
    fn two_temp_coefficients_match_hand_values() {
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
        assert!(rel(nu_si(1000.0), 3e17 / 126.0) < 1e-12);
        assert!(rel(nu_ss(1000.0), (0.4964f64.sqrt() - 0.7) * 1e15) < 1e-12);
        // κ_e(1000 K, 1000 K) = 3e17 / (3 (2.381e15 + 4.56e12)) = 41.9 W/(m K).
        assert!((kappa_e(1000.0, 1000.0) - 41.9).abs() < 0.1);
        assert!(rel(c_e(1000.0), 1.4671e5) < 1e-4);
        assert!(rel(du_e_dt_printed(1e4), 5.953e5) < 1e-3);
        assert!(rel(alpha(0.0), 0.41e17) < 1e-12);
        assert!(rel(p_e(1e4), (0.5785 + 2.462) * 1e9) < 1e-12);
    }

    /// The degenerate-gas estimate π² n_s k_B² T / m* with 4 sp electrons per
    /// atom at 6.05–7 g/cm³ brackets the printed C_s V_s² = 3e14 T_e.
    #[test]
    fn two_temp_cs_vs2_reading_is_a_degenerate_gas_product() {
        let (kb, me, na) = (1.380649e-23, 9.1093837e-31, 6.02214076e23);
        let est = |rho: f64| {
            let n_s = 4.0 * rho * na / 0.11871;
            std::f64::consts::PI.powi(2) * n_s * kb * kb / (0.83 * me)
        };
        let (lo, hi) = (est(6050.0), est(7000.0));
        assert!(lo > 2.9e14 && hi < 3.6e14, "{lo:e} {hi:e}");
    }

    #[test]
    fn two_temp_electron_energy_inverts() {
        for t in [300.0, 505.0, 1e4, 5e4, 1e5] {
            let u = electron_energy_density(t);
            assert!((electron_temperature(u, 1000.0) - t).abs() < 1e-6 * t);
            // dU/dT = C_e (central difference).
            let h = 1e-3 * t;
            let d = (electron_energy_density(t + h) - electron_energy_density(t - h)) / (2.0 * h);
            assert!((d - c_e(t)).abs() / c_e(t) < 1e-6);
        }
    }
}
