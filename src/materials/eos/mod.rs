//! Equations of state: P(ρ, e) and the isentropic sound speed.
//!
//! All quantities are SI: ρ in kg/m³, specific internal energy e in J/kg,
//! pressure in Pa, sound speed in m/s.

mod ideal_gas;
mod mie_gruneisen;

pub use ideal_gas::IdealGas;
pub use mie_gruneisen::{GruneisenModel, MieGruneisen, TensionBranch};

/// The thermodynamic state the solver needs from an EOS at one particle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EosState {
    /// Pressure P in Pa.
    pub pressure: f64,
    /// Isentropic sound speed c in m/s (after any floor the EOS applies).
    pub sound_speed: f64,
    /// True when a guard of the EOS was active (compression clamp, sound-speed
    /// floor, spinodal). The solver counts these and reports them.
    pub guarded: bool,
}

/// An equation of state P(ρ, e).
pub trait EquationOfState {
    /// Pressure and sound speed at density `rho` (kg/m³) and specific internal
    /// energy `e` (J/kg).
    fn state(&self, rho: f64, e: f64) -> EosState;

    /// Inverse at fixed density: the specific internal energy (J/kg) that gives
    /// pressure `p` (Pa) at density `rho`. Used to set initial conditions given
    /// as (ρ, u, p).
    fn specific_energy(&self, rho: f64, p: f64) -> f64;

    /// Slope s of the linear shock-velocity law Us = C + s·up, used by the
    /// Lagrangian shock impedance of the pair Riemann solver.
    fn shock_slope(&self) -> f64;

    /// A scale of the sound speed (m/s) used for tolerances (for example, how
    /// negative an internal energy may round before it counts as negative).
    fn reference_sound_speed(&self, rho: f64, e: f64) -> f64 {
        self.state(rho, e).sound_speed
    }
}

/// The materials a scene can use, dispatched without virtual calls in the
/// pair loop.
#[derive(Clone, Debug, PartialEq)]
pub enum Material {
    /// Ideal gas (verification problems).
    IdealGas(IdealGas),
    /// Mie–Grüneisen with a linear Us–up Hugoniot reference (liquid tin).
    MieGruneisen(MieGruneisen),
}

impl Material {
    /// Density below which the material holds no tension (kg/m³): the
    /// Mie–Grüneisen spinodal ([`MieGruneisen::spinodal_density`]); 0 for a
    /// gas, which never pulls.
    pub fn spinodal_density(&self) -> f64 {
        match self {
            Material::IdealGas(_) => 0.0,
            Material::MieGruneisen(m) => m.spinodal_density(),
        }
    }
}

impl EquationOfState for Material {
    #[inline]
    fn state(&self, rho: f64, e: f64) -> EosState {
        match self {
            Material::IdealGas(g) => g.state(rho, e),
            Material::MieGruneisen(m) => m.state(rho, e),
        }
    }
    fn specific_energy(&self, rho: f64, p: f64) -> f64 {
        match self {
            Material::IdealGas(g) => g.specific_energy(rho, p),
            Material::MieGruneisen(m) => m.specific_energy(rho, p),
        }
    }
    #[inline]
    fn shock_slope(&self) -> f64 {
        match self {
            Material::IdealGas(g) => g.shock_slope(),
            Material::MieGruneisen(m) => m.shock_slope(),
        }
    }
    fn reference_sound_speed(&self, rho: f64, e: f64) -> f64 {
        match self {
            Material::IdealGas(g) => g.reference_sound_speed(rho, e),
            Material::MieGruneisen(m) => m.c0,
        }
    }
}

/// Isentropic sound speed by a central finite difference of P along the
/// isentrope de = (P/ρ²) dρ. Test oracle for the analytic sound speeds.
pub fn sound_speed_finite_difference<E: EquationOfState>(eos: &E, rho: f64, e: f64) -> f64 {
    let d = rho * 1e-5;
    // Second-order isentrope steps from (rho, e) to rho ± d (midpoint rule).
    let step = |sign: f64| {
        let p0 = eos.state(rho, e).pressure;
        let r1 = rho + sign * d;
        let e_half = e + p0 / (rho * rho) * sign * d / 2.0;
        let r_half = rho + sign * d / 2.0;
        let p_half = eos.state(r_half, e_half).pressure;
        let e1 = e + p_half / (r_half * r_half) * sign * d;
        eos.state(r1, e1).pressure
    };
    let c2 = (step(1.0) - step(-1.0)) / (2.0 * d);
    c2.sqrt()
}
