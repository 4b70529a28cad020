//! Skin-layer heating of the droplet by the laser (seed, "Heating of
//! surface layer", Eq. energI-3D):
//!
//! ```text
//! Q(r, θ) = E_in0 · exp(−((r − R)/δR)²) · H(π/2 − θ) · cos θ
//! ```
//!
//! with r the distance from the droplet centre, R its radius, δR the skin
//! (heating) depth and θ the angle between the direction towards the laser
//! and x − centre. Q is an initial specific internal energy (J/kg).

use glam::DVec3;

/// The heating field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkinHeating {
    /// E_in0 (J/kg).
    pub amplitude_j_kg: f64,
    /// Droplet centre (m).
    pub centre: DVec3,
    /// R (m).
    pub radius_m: f64,
    /// δR (m).
    pub depth_m: f64,
    /// Unit vector from the centre towards the laser.
    pub towards_laser: DVec3,
    /// Apply H(π/2 − θ) cos θ (false: heat the whole surface uniformly).
    pub one_sided: bool,
}

impl SkinHeating {
    /// exp(−((r − R)/δR)²) · H(π/2 − θ) cos θ (dimensionless).
    pub fn shape(&self, x: DVec3) -> f64 {
        let rel = x - self.centre;
        let r = rel.length();
        let radial = (-((r - self.radius_m) / self.depth_m).powi(2)).exp();
        let angular = if !self.one_sided {
            1.0
        } else if r > 0.0 {
            (rel.dot(self.towards_laser) / r).max(0.0)
        } else {
            0.0
        };
        radial * angular
    }

    /// Q(x) (J/kg).
    pub fn energy(&self, x: DVec3) -> f64 {
        self.amplitude_j_kg * self.shape(x)
    }

    /// The amplitude E_in0 that deposits `specific_energy_j_kg` per total
    /// mass in the given particles: E_in0 = e_target Σm_i / Σ m_i shape(x_i),
    /// a numerical integration over the actual particles.
    pub fn amplitude_for(
        &self,
        specific_energy_j_kg: f64,
        positions: &[DVec3],
        masses: &[f64],
    ) -> f64 {
        let total: f64 = masses.iter().sum();
        let weighted: f64 = positions
            .iter()
            .zip(masses)
            .map(|(x, m)| m * self.shape(*x))
            .sum();
        specific_energy_j_kg * total / weighted
    }

    /// Energy per total mass this field deposits in the particles (J/kg).
    pub fn deposited_specific_energy(&self, positions: &[DVec3], masses: &[f64]) -> f64 {
        let total: f64 = masses.iter().sum();
        positions
            .iter()
            .zip(masses)
            .map(|(x, m)| m * self.energy(*x))
            .sum::<f64>()
            / total
    }
}

/// Thin-layer estimate of the energy per total mass for a one-sided field:
/// ∫Q dV / V = E_in0 · δR · (3√π/8) / R (for δR ≪ R).
pub fn thin_layer_specific_energy(amplitude_j_kg: f64, depth_m: f64, radius_m: f64) -> f64 {
    amplitude_j_kg * depth_m * 3.0 * std::f64::consts::PI.sqrt() / (8.0 * radius_m)
}

/// Exact energy per total mass of the one-sided field on a sphere (J/kg):
/// E_in0 · π ∫₀^R exp(−((r − R)/δR)²) r² dr / (4πR³/3), by the midpoint rule.
/// Below the thin-layer value by the curvature term ≈ 2δR/(√π R).
pub fn specific_energy_of_field(amplitude_j_kg: f64, depth_m: f64, radius_m: f64) -> f64 {
    let n = 100_000;
    let dr = radius_m / n as f64;
    let radial: f64 = (0..n)
        .map(|k| {
            let r = (k as f64 + 0.5) * dr;
            (-((r - radius_m) / depth_m).powi(2)).exp() * r * r * dr
        })
        .sum();
    amplitude_j_kg * radial * std::f64::consts::PI
        / (4.0 / 3.0 * std::f64::consts::PI * radius_m.powi(3))
}

/// The heating depth the lattice can carry: δR widened to two particle
/// spacings when it is thinner (the deposited energy is kept by choosing
/// E_in0 with `amplitude_for`).
pub fn resolvable_depth(requested_m: f64, spacing_m: f64) -> f64 {
    requested_m.max(2.0 * spacing_m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::kernel::Dimension;
    use crate::physics::lattice::{Shape, fill};

    /// Seed, "Similarity": D = 4 um with E_in0 = 7.5e6 J/kg (δR = 70 nm)
    /// gives "0.176e6 J/kg" per total mass. The exact integral of the seed's
    /// Q over the sphere is 0.1676e6 (4.8 % lower): the seed's number matches
    /// the thin-layer formula E_in0 δR (3√π/8)/R = 0.1745e6, which ignores the
    /// curvature term −2δR/(√π R) = −4 %. The particle sum reproduces the
    /// exact integral.
    #[test]
    fn seed_d4um_case_deposits_about_0_176_mj_per_kg() {
        let r = 2e-6;
        let heat = SkinHeating {
            amplitude_j_kg: 7.5e6,
            centre: DVec3::ZERO,
            radius_m: r,
            depth_m: 70e-9,
            towards_laser: DVec3::NEG_X,
            one_sided: true,
        };
        let exact = specific_energy_of_field(7.5e6, 70e-9, r);
        let thin = thin_layer_specific_energy(7.5e6, 70e-9, r);
        assert!((thin - 0.176e6).abs() / 0.176e6 < 0.01, "thin layer {thin}");
        assert!((exact - 0.176e6).abs() / 0.176e6 < 0.05, "exact {exact}");
        let pts = fill(
            Shape::Sphere {
                centre: DVec3::ZERO,
                radius: r,
            },
            20e-9,
            Dimension::Three,
            |p| p.y > 0.0 && p.z > 0.0,
        );
        let on_lattice = heat.deposited_specific_energy(&pts, &vec![1.0; pts.len()]);
        assert!(
            (on_lattice - exact).abs() / exact < 0.01,
            "lattice {on_lattice} vs exact {exact}"
        );
    }

    #[test]
    fn widening_keeps_the_deposited_energy() {
        let r = 1e-6;
        let dx = 50e-9;
        let pts = fill(
            Shape::Sphere {
                centre: DVec3::ZERO,
                radius: r,
            },
            dx,
            Dimension::Three,
            |p| p.y > 0.0 && p.z > 0.0,
        );
        let m = vec![2.0; pts.len()];
        let depth = resolvable_depth(70e-9, dx);
        assert_eq!(depth, 100e-9);
        let mut heat = SkinHeating {
            amplitude_j_kg: 1.0,
            centre: DVec3::ZERO,
            radius_m: r,
            depth_m: depth,
            towards_laser: DVec3::NEG_X,
            one_sided: true,
        };
        heat.amplitude_j_kg = heat.amplitude_for(3e5, &pts, &m);
        assert!((heat.deposited_specific_energy(&pts, &m) - 3e5).abs() < 1e-6);
        // Only the laser-facing half is heated.
        assert!(
            heat.energy(DVec3::new(1e-6, 0.0, 0.0)) == 0.0
                && heat.energy(DVec3::new(-1e-6, 0.0, 0.0)) > 0.0
        );
    }
}
