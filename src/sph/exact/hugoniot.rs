//! Steady planar shock in a Mie–Grüneisen material with a linear Us–up
//! Hugoniot (docs/physics.md §2 and §4.2). Oracle for the planar impact / piston
//! test in tin.
//!
//! Rankine–Hugoniot jump conditions into material at rest at (ρ0, e = 0,
//! P = 0), driven at particle velocity u_p:
//!
//! ```text
//! U_s = c0 + s u_p          (linear Us–up law)
//! P   = ρ0 U_s u_p          (momentum)
//! ρ   = ρ0 U_s/(U_s − u_p)  (mass; η = 1 − ρ0/ρ = u_p/U_s)
//! e   = u_p²/2              (energy, e0 = 0)
//! ```

use crate::materials::eos::MieGruneisen;

/// State behind a steady shock (SI), docs/physics.md §4.2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShockState {
    /// Particle velocity u_p behind the shock, in the frame of the unshocked
    /// material (m/s).
    pub particle_velocity: f64,
    /// Shock velocity U_s = c0 + s u_p in the same frame (m/s).
    pub shock_velocity: f64,
    /// Pressure P = ρ0 U_s u_p (Pa).
    pub pressure: f64,
    /// Density ρ = ρ0 U_s/(U_s − u_p) (kg/m³).
    pub density: f64,
    /// Specific internal energy e = u_p²/2 (J/kg), with e0 = 0.
    pub specific_energy: f64,
}

/// State behind a steady shock driven at particle velocity `up` (m/s, ≥ 0)
/// into material at rest at (ρ0, e = 0, P = 0): U_s = c0 + s u_p,
/// P = ρ0 U_s u_p, ρ = ρ0 U_s/(U_s − u_p), e = u_p²/2 (Rankine–Hugoniot with
/// the linear Us–up law; docs/physics.md §2, §4.2). This is the reference curve of
/// the EOS, so `eos.state(density, specific_energy).pressure == pressure`.
pub fn shock_state(eos: &MieGruneisen, up: f64) -> ShockState {
    let us = eos.c0 + eos.s * up;
    ShockState {
        particle_velocity: up,
        shock_velocity: us,
        pressure: eos.rho0 * us * up,
        density: eos.rho0 * us / (us - up),
        specific_energy: 0.5 * up * up,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::materials::eos::EquationOfState;

    /// docs/physics.md §4.2, u_p = 500 m/s.
    #[test]
    fn tin_500_m_s_matches_physics_md() {
        let st = shock_state(&MieGruneisen::tin(), 500.0);
        assert!((st.shock_velocity - 3175.0).abs() < 1e-9);
        assert!((st.pressure - 10.833e9).abs() < 1e6, "{}", st.pressure);
        assert!((st.density - 8099.5).abs() < 0.1, "{}", st.density);
        assert!((st.specific_energy - 1.25e5).abs() < 1e-9);
        assert!((1.0 - 6824.0 / st.density - 0.15748).abs() < 1e-5);
    }

    /// docs/physics.md §4.2 table of other drive velocities.
    #[test]
    fn tin_table_rows_match_physics_md() {
        let eos = MieGruneisen::tin();
        for (up, us, p_gpa, rho) in [
            (100.0, 2595.0, 1.771, 7097.5),
            (250.0, 2812.5, 4.798, 7489.8),
            (1000.0, 3900.0, 26.61, 9177.1),
        ] {
            let st = shock_state(&eos, up);
            assert!((st.shock_velocity - us).abs() < 1e-9, "up={up}");
            let p_tol = if p_gpa > 10.0 { 5e-3 } else { 5e-4 };
            assert!(
                (st.pressure / 1e9 - p_gpa).abs() < p_tol,
                "up={up}: P={}",
                st.pressure
            );
            assert!(
                (st.density - rho).abs() < 0.1,
                "up={up}: rho={}",
                st.density
            );
        }
    }

    /// The shocked state lies on the EOS reference curve.
    #[test]
    fn shock_state_is_consistent_with_eos() {
        let eos = MieGruneisen::tin();
        for up in [10.0, 100.0, 500.0, 1500.0] {
            let st = shock_state(&eos, up);
            let p = eos.state(st.density, st.specific_energy).pressure;
            assert!(
                (p - st.pressure).abs() < 1e-10 * st.pressure,
                "up={up}: {p} vs {}",
                st.pressure
            );
        }
    }
}
