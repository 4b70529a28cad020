//! Noh implosion (W. F. Noh, "Errors for calculations of strong shocks using
//! an artificial viscosity and an artificial heat flux", J. Comput. Phys. 72,
//! 78–120, 1987; docs/physics.md §4.3).
//!
//! Cold ideal gas (ρ0 = 1, p0 = 0) streams radially inward at unit speed onto
//! the origin in d = 1, 2, 3 dimensions (planar, cylindrical, spherical). An
//! outgoing shock at r_s = (γ − 1) t/2 leaves gas at rest behind it:
//!
//! ```text
//! r > r_s:  ρ = (1 + t/r)^(d−1),        u = −1, p = 0
//! r < r_s:  ρ = ((γ + 1)/(γ − 1))^d,    u = 0,  p = (γ − 1) ρ e,  e = 1/2
//! ```
//!
//! (For γ = 5/3: r_s = t/3, ρ = 4, 16, 64 and p = ρ/3.)

use super::ideal_gas_riemann::Primitive;

/// Shock radius r_s = (γ − 1) t/2 of the Noh problem with unit inflow speed
/// (Noh 1987; docs/physics.md §4.3: r_s = t/3 for γ = 5/3).
pub fn noh_shock_radius(gamma: f64, t: f64) -> f64 {
    0.5 * (gamma - 1.0) * t
}

/// Exact Noh solution (Noh 1987; docs/physics.md §4.3) with ρ0 = 1 at infinity,
/// inflow speed 1 and p0 = 0, in `dim` = 1, 2, 3 dimensions (planar,
/// cylindrical, spherical) for adiabatic index `gamma`, at time `t` and
/// radius `r` ≥ 0. Returns (ρ, radial velocity u, p):
///
/// - r < r_s = (γ − 1) t/2 (shocked, at rest): ρ = ((γ + 1)/(γ − 1))^dim,
///   u = 0, p = (γ − 1) ρ/2 (specific energy 1/2 = the inflow kinetic energy);
/// - r ≥ r_s (pre-shock): ρ = (1 + t/r)^(dim − 1), u = −1, p = 0.
///
/// At t ≤ 0 the initial state ρ = 1, u = −1, p = 0 is returned.
///
/// # Panics
/// If `dim` is not 1, 2 or 3.
pub fn noh_solution(dim: usize, gamma: f64, t: f64, r: f64) -> Primitive {
    assert!(
        (1..=3).contains(&dim),
        "Noh: dim must be 1, 2 or 3, got {dim}"
    );
    let d = dim as i32;
    if t <= 0.0 {
        return Primitive {
            rho: 1.0,
            u: -1.0,
            p: 0.0,
        };
    }
    if r < noh_shock_radius(gamma, t) {
        let rho = ((gamma + 1.0) / (gamma - 1.0)).powi(d);
        Primitive {
            rho,
            u: 0.0,
            p: 0.5 * (gamma - 1.0) * rho,
        }
    } else {
        Primitive {
            rho: (1.0 + t / r).powi(d - 1),
            u: -1.0,
            p: 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 5.0 / 3.0;

    #[test]
    fn post_shock_state_matches_physics_md() {
        let t = 0.6;
        for (dim, rho) in [(1, 4.0), (2, 16.0), (3, 64.0)] {
            let s = noh_solution(dim, G, t, 0.1);
            assert!((s.rho - rho).abs() < 1e-12, "dim={dim}: {s:?}");
            assert_eq!(s.u, 0.0);
            assert!((s.p - rho / 3.0).abs() < 1e-12, "dim={dim}: {s:?}");
        }
        assert!((noh_solution(2, G, t, 0.0).p - 16.0 / 3.0).abs() < 1e-12);
        assert!((noh_solution(3, G, t, 0.0).p - 64.0 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn pre_shock_state_matches_physics_md() {
        let t = 0.6;
        for dim in 1..=3 {
            for r in [0.25, 0.5, 1.0] {
                let s = noh_solution(dim, G, t, r);
                let rho = (1.0 + t / r).powi(dim as i32 - 1);
                assert!(
                    (s.rho - rho).abs() < 1e-12 && s.u == -1.0 && s.p == 0.0,
                    "{s:?}"
                );
            }
        }
        assert_eq!(
            noh_solution(3, G, 0.0, 0.5),
            Primitive {
                rho: 1.0,
                u: -1.0,
                p: 0.0
            }
        );
    }

    #[test]
    fn shock_radius_is_t_over_3() {
        assert!((noh_shock_radius(G, 0.6) - 0.2).abs() < 1e-15);
        let t = 0.6;
        let rs = noh_shock_radius(G, t);
        assert_eq!(noh_solution(2, G, t, rs - 1e-12).u, 0.0);
        assert_eq!(noh_solution(2, G, t, rs + 1e-12).u, -1.0);
    }

    /// Jump conditions at the shock: mass flux ρ(u − U) and momentum flux
    /// p + ρ(u − U)² are continuous for U = dr_s/dt.
    #[test]
    fn rankine_hugoniot_at_the_shock() {
        let (t, gamma) = (0.6, 1.4);
        let rs = noh_shock_radius(gamma, t);
        let us = noh_shock_radius(gamma, 1.0);
        for dim in 1..=3 {
            let a = noh_solution(dim, gamma, t, rs * (1.0 + 1e-12));
            let b = noh_solution(dim, gamma, t, rs * (1.0 - 1e-12));
            let (ma, mb) = (a.rho * (a.u - us), b.rho * (b.u - us));
            assert!((ma - mb).abs() < 1e-9 * ma.abs(), "dim={dim}: {ma} vs {mb}");
            let (pa, pb) = (a.p + ma * (a.u - us), b.p + mb * (b.u - us));
            assert!((pa - pb).abs() < 1e-9 * pa.abs(), "dim={dim}: {pa} vs {pb}");
        }
    }
}
