//! Mie–Grüneisen EOS with the linear Us–up Hugoniot as reference curve.
//!
//! Seed paper, "Equation of state for liquid tin", Eqs. (mie-grun), (eos_ref):
//!
//! ```text
//! P(ρ, e) = P_r(ρ) + (Γρ)(e − e_r(ρ))
//! η = 1 − x,  x = ρ0/ρ
//! P_r = ρ0 c0² η / (1 − s η)²
//! e_r = P_r η / (2 ρ0)          (Rankine–Hugoniot energy, e0 = 0)
//! ```
//!
//! **Correction to the seed.** The seed prints `e_r = (P_r/ρ)(1 − x)/2`. The
//! Rankine–Hugoniot energy is `e_r = ½ P_r (1/ρ0 − 1/ρ) = P_r η/(2ρ0)`; the
//! printed form is this value multiplied by x (5 % low at η = 0.05, 20 % at
//! η = 0.2). We use ρ0 in the denominator (docs/physics.md §2).
//!
//! Sound speed (isentropic, de = P dρ/ρ²; docs/physics.md §2):
//!
//! ```text
//! c² = [P_r'(η) − (Γρ) e_r'(η)] ρ0/ρ² + (Γρ)'(e − e_r) + (Γρ) P/ρ²
//! ```
//!
//! Guards: in compression η is clamped at `eta_max` (default 0.6, below the
//! singularity 1 − sη = 0 at η = 1/s = 0.69) and P_r continues linearly; the
//! sound speed is floored at `c_floor_fraction · c0` so the pair impedance
//! stays positive (this also covers the spinodal of the same-formula tension
//! branch, where c² → 0 at η = −1/s).

use super::{EosState, EquationOfState};
use crate::materials::tin;

/// What the reference curve does in expansion (η < 0). docs/physics.md §2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TensionBranch {
    /// (A) The Hugoniot formula continued into tension: softens, with a
    /// minimum P_min = −ρ0c0²/(4s) at η = −1/s (a built-in spinodal).
    SameFormula,
    /// (B) Linear release P_r = ρ0 c0² η (LS-DYNA/IMPETUS style); never softens.
    Linear,
}

/// How the Grüneisen coefficient varies with density.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GruneisenModel {
    /// Γρ = Γ0 ρ0 (Γ/V constant; the usual choice).
    RhoGammaConstant,
    /// Γ = Γ0.
    GammaConstant,
}

/// Mie–Grüneisen parameters (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MieGruneisen {
    /// Reference density ρ0 (kg/m³).
    pub rho0: f64,
    /// Bulk sound speed c0 (m/s).
    pub c0: f64,
    /// Us–up slope s.
    pub s: f64,
    /// Grüneisen parameter Γ0.
    pub gamma0: f64,
    /// Γ(ρ) model.
    pub gruneisen_model: GruneisenModel,
    /// Reference curve in tension.
    pub tension_branch: TensionBranch,
    /// Compression clamp on η (must be < 1/s).
    pub eta_max: f64,
    /// Sound-speed floor as a fraction of c0.
    pub c_floor_fraction: f64,
    /// Specific heat Cv (J/(kg·K)).
    pub specific_heat: f64,
    /// Temperature of the reference state ρ0, e = 0 (K).
    pub reference_temperature_k: f64,
}

impl MieGruneisen {
    /// Lowest physical specific energy relative to the reference state:
    /// e_min = −Cv·T0, the energy removed in cooling the reference state to
    /// 0 K at constant volume (J/kg; −1.15e5 J/kg for tin at 505 K).
    pub fn minimum_specific_energy(&self) -> f64 {
        -self.specific_heat * self.reference_temperature_k
    }

    /// Density of the reference curve's spinodal (kg/m³), below which the
    /// liquid cannot carry tension (docs/physics.md §2, option A: "below it,
    /// dP/dρ < 0; … treat as failed"). The same-formula branch
    /// P_r = ρ0c0²η/(1 − sη)² has its minimum at η = −1/s, i.e.
    /// ρ_sp = ρ0 s/(1 + s) (4039 kg/m³ for tin); the linear branch never
    /// softens and has none (0).
    pub fn spinodal_density(&self) -> f64 {
        match self.tension_branch {
            TensionBranch::SameFormula => self.rho0 * self.s / (1.0 + self.s),
            TensionBranch::Linear => 0.0,
        }
    }
}

impl MieGruneisen {
    /// Liquid tin with the seed's Table I values and the recommended options:
    /// same-formula tension branch, Γρ constant, η_max = 0.6, c floor 0.05 c0,
    /// reference state at the melting point (505 K).
    pub fn tin() -> Self {
        MieGruneisen {
            rho0: tin::DENSITY_KG_M3,
            c0: tin::SOUND_SPEED_M_S,
            s: tin::HUGONIOT_SLOPE,
            gamma0: tin::GRUNEISEN,
            gruneisen_model: GruneisenModel::RhoGammaConstant,
            tension_branch: TensionBranch::SameFormula,
            eta_max: 0.6,
            c_floor_fraction: 0.05,
            specific_heat: tin::SPECIFIC_HEAT_J_KG_K,
            reference_temperature_k: tin::MELTING_TEMPERATURE_K,
        }
    }

    /// Reference pressure P_r(η) and its slope dP_r/dη, with the compression
    /// clamp. Returns (P_r, P_r', clamped).
    #[inline]
    fn reference_pressure(&self, eta: f64) -> (f64, f64, bool) {
        let k = self.rho0 * self.c0 * self.c0;
        if eta < 0.0 && self.tension_branch == TensionBranch::Linear {
            return (k * eta, k, false);
        }
        let hugoniot = |eta: f64| {
            let d = 1.0 - self.s * eta;
            (k * eta / (d * d), k * (1.0 + self.s * eta) / (d * d * d))
        };
        if eta > self.eta_max {
            let (p_max, slope) = hugoniot(self.eta_max);
            (p_max + slope * (eta - self.eta_max), slope, true)
        } else {
            let (p, dp) = hugoniot(eta);
            (p, dp, false)
        }
    }

    /// (Γρ)(ρ) and d(Γρ)/dρ.
    #[inline]
    fn gamma_rho(&self, rho: f64) -> (f64, f64) {
        match self.gruneisen_model {
            GruneisenModel::RhoGammaConstant => (self.gamma0 * self.rho0, 0.0),
            GruneisenModel::GammaConstant => (self.gamma0 * rho, self.gamma0),
        }
    }

    /// Reference (Hugoniot) pressure P_r and energy e_r at density ρ.
    pub fn reference_curve(&self, rho: f64) -> (f64, f64) {
        let eta = 1.0 - self.rho0 / rho;
        let (pr, _, _) = self.reference_pressure(eta);
        (pr, pr * eta / (2.0 * self.rho0))
    }
}

impl EquationOfState for MieGruneisen {
    #[inline]
    fn state(&self, rho: f64, e: f64) -> EosState {
        let eta = 1.0 - self.rho0 / rho;
        let (pr, dpr, clamped) = self.reference_pressure(eta);
        let er = pr * eta / (2.0 * self.rho0);
        let der = (pr + eta * dpr) / (2.0 * self.rho0);
        let (g, dg) = self.gamma_rho(rho);
        let p = pr + g * (e - er);
        let inv_rho2 = 1.0 / (rho * rho);
        let c2 = (dpr - g * der) * self.rho0 * inv_rho2 + dg * (e - er) + g * p * inv_rho2;
        let c_floor = self.c_floor_fraction * self.c0;
        let floored = c2.is_nan() || c2 < c_floor * c_floor;
        EosState {
            pressure: p,
            sound_speed: if floored { c_floor } else { c2.sqrt() },
            guarded: clamped || floored,
        }
    }

    fn specific_energy(&self, rho: f64, p: f64) -> f64 {
        let (pr, er) = self.reference_curve(rho);
        let (g, _) = self.gamma_rho(rho);
        er + (p - pr) / g
    }

    fn shock_slope(&self) -> f64 {
        self.s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::materials::eos::sound_speed_finite_difference;

    /// docs/physics.md §2 table (independent calculation, Γρ = const).
    #[test]
    fn tin_sound_speed_matches_table() {
        let eos = MieGruneisen::tin();
        for (rho, e, c) in [
            (6824.0, 0.0, 2450.0),
            (7500.0, 2e4, 2897.9),
            (8100.0, 1.25e5, 3301.1),
            (6500.0, 0.0, 2221.2),
            (6824.0, 1e6, 2865.4),
        ] {
            let got = eos.state(rho, e).sound_speed;
            assert!((got - c).abs() < 0.1, "rho={rho} e={e}: c={got}, table {c}");
        }
    }

    /// The spinodal density is where the same-formula reference pressure
    /// is lowest (a scan of P_r over ρ), 4039 kg/m³ for tin (docs/physics.md §2);
    /// the linear branch has none.
    #[test]
    fn spinodal_density_is_the_minimum_of_the_reference_pressure() {
        let eos = MieGruneisen::tin();
        let (rho_min, _) = (2000..6824)
            .map(|k| {
                let rho = k as f64;
                (rho, eos.reference_curve(rho).0)
            })
            .fold((0.0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
        assert!((eos.spinodal_density() - rho_min).abs() <= 1.0, "{rho_min}");
        assert!((eos.spinodal_density() - 4039.0).abs() < 1.0);
        let linear = MieGruneisen {
            tension_branch: TensionBranch::Linear,
            ..eos
        };
        assert_eq!(linear.spinodal_density(), 0.0);
    }

    #[test]
    fn sound_speed_equals_isentropic_finite_difference() {
        for branch in [TensionBranch::SameFormula, TensionBranch::Linear] {
            for model in [
                GruneisenModel::RhoGammaConstant,
                GruneisenModel::GammaConstant,
            ] {
                let eos = MieGruneisen {
                    tension_branch: branch,
                    gruneisen_model: model,
                    ..MieGruneisen::tin()
                };
                for (rho, e) in [
                    (6000.0, 1e4),
                    (6500.0, 3e5),
                    (7500.0, 2e4),
                    (9000.0, 5e5),
                    (12000.0, 1e6),
                ] {
                    let a = eos.state(rho, e).sound_speed;
                    let fd = sound_speed_finite_difference(&eos, rho, e);
                    assert!(
                        (a - fd).abs() / fd < 1e-6,
                        "{branch:?} {model:?} rho={rho}: {a} vs {fd}"
                    );
                }
            }
        }
    }

    /// Hugoniot state of a 500 m/s piston in tin (docs/physics.md §4.2): the EOS
    /// must return P_H at (ρ_H, e_H = up²/2) to round-off.
    #[test]
    fn hugoniot_state_is_on_the_reference_curve() {
        let eos = MieGruneisen::tin();
        let up = 500.0;
        let us = eos.c0 + eos.s * up;
        let p_h = eos.rho0 * us * up;
        let rho_h = eos.rho0 * us / (us - up);
        let st = eos.state(rho_h, 0.5 * up * up);
        assert!(
            (st.pressure - p_h).abs() / p_h < 1e-12,
            "{} vs {p_h}",
            st.pressure
        );
        assert!((p_h - 10.833e9).abs() < 1e6);
        assert!((st.sound_speed - 3300.8).abs() < 0.5, "{}", st.sound_speed);
    }

    #[test]
    fn tension_branches_differ_as_documented() {
        let a = MieGruneisen::tin();
        let b = MieGruneisen {
            tension_branch: TensionBranch::Linear,
            ..a
        };
        let rho = a.rho0 / 1.05; // eta = -0.05
        // On the reference curve (e = e_r) P = P_r: -1.780 vs -2.048 GPa.
        assert!((a.state(rho, a.reference_curve(rho).1).pressure + 1.780e9).abs() < 5e6);
        assert!((b.state(rho, b.reference_curve(rho).1).pressure + 2.048e9).abs() < 5e6);
        // Spinodal of the same-formula branch: P_min = -rho0 c0^2/(4 s) at eta = -1/s.
        let rho_sp = a.rho0 / (1.0 + 1.0 / a.s);
        let p_min = a.reference_curve(rho_sp).0;
        assert!((p_min + a.rho0 * a.c0 * a.c0 / (4.0 * a.s)).abs() < 1e3);
        assert!(
            a.state(rho_sp, 0.0).guarded,
            "c floor must be active at the spinodal"
        );
    }

    #[test]
    fn compression_guard_is_continuous_and_flagged() {
        let eos = MieGruneisen::tin();
        let rho_at = |eta: f64| eos.rho0 / (1.0 - eta);
        let below = eos.state(rho_at(0.6 - 1e-9), 0.0);
        let above = eos.state(rho_at(0.6 + 1e-9), 0.0);
        assert!(!below.guarded && above.guarded);
        assert!((below.pressure - above.pressure).abs() / below.pressure < 1e-6);
        // Beyond the true singularity eta = 1/s the clamped EOS stays finite.
        let far = eos.state(rho_at(0.75), 0.0);
        assert!(far.pressure.is_finite() && far.pressure > 0.0);
    }

    #[test]
    fn specific_energy_inverts_pressure() {
        let eos = MieGruneisen::tin();
        for (rho, p) in [(6824.0, 1e9), (6000.0, -5e8), (8000.0, 2e10)] {
            let e = eos.specific_energy(rho, p);
            assert!((eos.state(rho, e).pressure - p).abs() < 1e-3);
        }
    }
}
