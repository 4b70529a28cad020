//! Material constants, each in one place with its source.
//!
//! Every number the solver uses for a real material lives here. Scenes may
//! override them, but the defaults come from these constants.

pub mod eos;

/// Liquid tin, from the seed paper, Table I ("Properties of liquid tin").
pub mod tin {
    /// Initial (reference) density ρ0 in kg/m³. Seed, Table I.
    pub const DENSITY_KG_M3: f64 = 6824.0;
    /// Bulk sound speed c0 (intercept of the linear Us–up Hugoniot) in m/s. Seed, Table I.
    pub const SOUND_SPEED_M_S: f64 = 2450.0;
    /// Slope s of the linear Us–up Hugoniot, dimensionless. Seed, Table I.
    pub const HUGONIOT_SLOPE: f64 = 1.45;
    /// Grüneisen parameter Γ0, dimensionless. Seed, Table I.
    pub const GRUNEISEN: f64 = 1.486;
    /// Specific heat at constant volume Cv in J/(kg·K). Seed, Table I.
    pub const SPECIFIC_HEAT_J_KG_K: f64 = 227.0;
    /// Compression modulus B in Pa. Seed, Table I (37.7 GPa). Note that
    /// ρ0·c0² = 40.96 GPa; the EOS uses c0, not B.
    pub const BULK_MODULUS_PA: f64 = 37.7e9;
    /// Surface tension σ in N/m. Seed, "Equation of state for liquid tin"
    /// (Kononenko 1972, 0.55 N/m for both Sn and In).
    pub const SURFACE_TENSION_N_M: f64 = 0.55;
    /// Density of liquid tin near the melting point, 6980 kg/m³ (Assael et
    /// al. 2010, cited in the seed's EOS section). The seed's conversion of
    /// intensity to specific energy, E_exp = 3Iτ/(4ρR), uses this value: it
    /// reproduces the seed's (0.14–2.81)e6 J/kg for (0.4–8.0)e13 W/cm², while
    /// Table I's ρ0 = 6824 would give (0.144–2.87)e6.
    pub const LIQUID_DENSITY_KG_M3: f64 = 6980.0;
    /// Melting temperature in K (docs/physics.md §2: T0 ≈ 505 K, the melting point).
    pub const MELTING_TEMPERATURE_K: f64 = 505.0;
    /// Boiling temperature at 1 atm in K (CRC Handbook of Chemistry and
    /// Physics: 2875 K).
    pub const BOILING_TEMPERATURE_K: f64 = 2875.0;
    /// Heat of vaporisation in J/kg (CRC Handbook: 296 kJ/mol over
    /// 118.71 g/mol = 2.49e6 J/kg).
    pub const VAPORISATION_HEAT_J_KG: f64 = 2.49e6;
    /// Ablation criterion: a particle leaves a shot when its specific
    /// internal energy exceeds this, it lies outside the initial radius and
    /// it moves away from the centre (`droplet::ablation`). 3.0e6 J/kg is
    /// the energy to heat tin from the melting point to the boiling point
    /// at Cv plus its heat of vaporisation.
    pub const ABLATION_ENERGY_J_KG: f64 = SPECIFIC_HEAT_J_KG_K
        * (BOILING_TEMPERATURE_K - MELTING_TEMPERATURE_K)
        + VAPORISATION_HEAT_J_KG;
}

/// Dry air is not used; the verification gases are ideal gases whose γ is
/// given by each benchmark's own definition (Sod: 1.4, Noh: 5/3).
pub mod verification_gas {
    /// Adiabatic index of the Sod shock tube (Sod 1978; docs/physics.md §4.1).
    pub const SOD_GAMMA: f64 = 1.4;
    /// Adiabatic index of the Noh implosion (Noh 1987; docs/physics.md §4.3).
    pub const NOH_GAMMA: f64 = 5.0 / 3.0;
}
