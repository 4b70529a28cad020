use super::{EosState, EquationOfState};

/// Ideal gas, P = (γ − 1) ρ e, c² = γ P / ρ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdealGas {
    /// Adiabatic index γ (> 1).
    pub gamma: f64,
}

impl EquationOfState for IdealGas {
    #[inline]
    fn state(&self, rho: f64, e: f64) -> EosState {
        let p = (self.gamma - 1.0) * rho * e;
        let c2 = self.gamma * p / rho;
        EosState {
            pressure: p,
            sound_speed: c2.max(0.0).sqrt(),
            guarded: c2 < 0.0,
        }
    }
    fn specific_energy(&self, rho: f64, p: f64) -> f64 {
        p / ((self.gamma - 1.0) * rho)
    }
    /// Strong-shock limit of the Us–up slope of an ideal gas, (γ + 1)/2.
    fn shock_slope(&self) -> f64 {
        (self.gamma + 1.0) / 2.0
    }
}
