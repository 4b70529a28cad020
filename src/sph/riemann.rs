//! The pair (contact) Riemann solver of contact SPH.
//!
//! For a pair (i, j) on the line e_ij = (x_j − x_i)/|x_j − x_i|, with normal
//! velocities u = v·e_ij and impedances Z = ρC, the two-shock (acoustic)
//! linearisation P* − P_i = Z_i(u_i − U*), P* − P_j = Z_j(U* − u_j) gives
//! (Parshikov & Medin 2002, JCP 180, 358; docs/physics.md §1.2):
//!
//! ```text
//! U* = (Z_i u_i + Z_j u_j + (P_i − P_j)) / (Z_i + Z_j)
//! P* = (Z_j P_i + Z_i P_j + Z_i Z_j (u_i − u_j)) / (Z_i + Z_j)
//! ```
//!
//! The expressions are written so that solving from j's side (e_ji = −e_ij)
//! gives bitwise the same P* and −U*: pair forces are exactly antisymmetric.

use serde::{Deserialize, Serialize};

/// Choice of the wave impedance C in Z = ρC.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Impedance {
    /// C = c, the local sound speed.
    Acoustic,
    /// Lagrangian shock impedance C = c + s·max(0, compression speed),
    /// iterated twice from the acoustic U* (docs/physics.md §1.2 "Strong shocks").
    Shock,
}

/// One side of the pair problem, already projected on e_ij.
#[derive(Clone, Copy, Debug)]
pub struct Side {
    /// Pressure (Pa) at the contact (reconstructed or particle value).
    pub pressure: f64,
    /// Normal velocity u = v·e_ij (m/s).
    pub velocity: f64,
    /// Density ρ (kg/m³).
    pub density: f64,
    /// Sound speed c (m/s).
    pub sound_speed: f64,
    /// Us–up slope s of the material.
    pub shock_slope: f64,
}

/// The contact state (P*, U*), U* along e_ij.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Contact pressure P* (Pa).
    pub pressure: f64,
    /// Contact normal velocity U* (m/s).
    pub velocity: f64,
}

/// Acoustic solution for given impedances.
#[inline]
pub fn contact_for_impedances(l: &Side, r: &Side, zl: f64, zr: f64) -> Contact {
    let zs = zl + zr;
    if !(zs > 0.0) {
        // Both sides at zero impedance (e.g. cold gas): pair averages.
        return Contact {
            pressure: 0.5 * (l.pressure + r.pressure),
            velocity: 0.5 * (l.velocity + r.velocity),
        };
    }
    Contact {
        pressure: (zr * l.pressure + zl * r.pressure + zl * zr * (l.velocity - r.velocity))
            * (1.0 / zs),
        velocity: (zl * l.velocity + zr * r.velocity + (l.pressure - r.pressure)) * (1.0 / zs),
    }
}

/// Solve the pair problem with the chosen impedance.
#[inline]
pub fn solve(l: &Side, r: &Side, impedance: Impedance) -> Contact {
    let mut zl = l.density * l.sound_speed;
    let mut zr = r.density * r.sound_speed;
    let mut c = contact_for_impedances(l, r, zl, zr);
    if impedance == Impedance::Shock {
        for _ in 0..2 {
            zl = l.density * (l.sound_speed + l.shock_slope * (l.velocity - c.velocity).max(0.0));
            zr = r.density * (r.sound_speed + r.shock_slope * (c.velocity - r.velocity).max(0.0));
            c = contact_for_impedances(l, r, zl, zr);
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn side(p: f64, u: f64, rho: f64, c: f64) -> Side {
        Side {
            pressure: p,
            velocity: u,
            density: rho,
            sound_speed: c,
            shock_slope: 1.45,
        }
    }

    #[test]
    fn solution_satisfies_both_wave_relations() {
        let (l, r) = (
            side(3e9, 120.0, 7000.0, 2600.0),
            side(-1e8, -40.0, 6800.0, 2400.0),
        );
        let c = solve(&l, &r, Impedance::Acoustic);
        let (zl, zr) = (l.density * l.sound_speed, r.density * r.sound_speed);
        assert!((c.pressure - l.pressure - zl * (l.velocity - c.velocity)).abs() < 1e-3);
        assert!((c.pressure - r.pressure - zr * (c.velocity - r.velocity)).abs() < 1e-3);
    }

    #[test]
    fn mirrored_problem_gives_bitwise_symmetric_contact() {
        for imp in [Impedance::Acoustic, Impedance::Shock] {
            let (l, r) = (
                side(3.3e9, 417.1, 7100.0, 2900.0),
                side(1.7e8, -93.3, 6850.0, 2460.0),
            );
            let a = solve(&l, &r, imp);
            let flip = |s: &Side| Side {
                velocity: -s.velocity,
                ..*s
            };
            let b = solve(&flip(&r), &flip(&l), imp);
            assert_eq!(a.pressure, b.pressure);
            assert_eq!(a.velocity, -b.velocity);
        }
    }

    #[test]
    fn symmetric_impact_is_at_rest_with_impact_pressure() {
        // Two equal states colliding at ±up: U* = 0, P* = Z up (acoustic).
        let (l, r) = (
            side(0.0, 500.0, 6824.0, 2450.0),
            side(0.0, -500.0, 6824.0, 2450.0),
        );
        let a = solve(&l, &r, Impedance::Acoustic);
        assert_eq!(a.velocity, 0.0);
        assert!((a.pressure - 6824.0 * 2450.0 * 500.0).abs() < 1.0);
        // With the shock impedance the pair pressure approaches the Hugoniot
        // pressure ρ0 (c0 + s up) up = 10.83 GPa.
        let s = solve(&l, &r, Impedance::Shock);
        assert!((s.pressure - 6824.0 * (2450.0 + 1.45 * 500.0) * 500.0).abs() < 1.0);
    }
}
