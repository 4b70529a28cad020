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
//!
//! The seed's cos θ "ignores light polarization". [`AngularAbsorption`]
//! can replace it by the Fresnel absorptance of the local surface
//! ([`super::fresnel`]): cos θ · A(θ, φ)/A(0), with φ the angle between the
//! E field and the plane of incidence, so the pole keeps the seed's value.

use super::fresnel::Metal;
use glam::DVec3;

/// How the absorbed fluence varies over the lit hemisphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AngularAbsorption {
    /// The seed's cos θ (polarisation ignored).
    Cosine,
    /// A linearly polarised pulse: cos θ · [A_p(θ) cos²φ + A_s(θ) sin²φ] / A(0),
    /// cos φ = E · t̂, t̂ the unit vector of the surface normal's part
    /// across the laser axis (p light where the plane of incidence holds E).
    Linear {
        /// The medium.
        metal: Metal,
        /// Unit E-field direction (across the laser axis).
        e_field: DVec3,
    },
    /// Circular polarisation: cos θ · [A_p(θ) + A_s(θ)] / (2 A(0)),
    /// axially symmetric.
    Circular {
        /// The medium.
        metal: Metal,
    },
}

impl AngularAbsorption {
    /// The angular factor at the unit surface normal `normal` for a laser
    /// coming from `towards_laser` (0 on the dark side).
    pub fn factor(&self, normal: DVec3, towards_laser: DVec3) -> f64 {
        let cos_theta = normal.dot(towards_laser);
        if cos_theta <= 0.0 {
            return 0.0;
        }
        let theta = cos_theta.min(1.0).acos();
        match *self {
            AngularAbsorption::Cosine => cos_theta,
            AngularAbsorption::Linear { metal, e_field } => {
                let across = normal - towards_laser * cos_theta;
                let cos2_phi = if across.length_squared() > 1e-24 {
                    across.normalize().dot(e_field).powi(2)
                } else {
                    0.5
                };
                cos_theta * metal.absorptance(theta, cos2_phi) / metal.absorptance_normal()
            }
            AngularAbsorption::Circular { metal } => {
                cos_theta * metal.absorptance(theta, 0.5) / metal.absorptance_normal()
            }
        }
    }
}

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
    /// Apply H(π/2 − θ) and the angular factor (false: heat the whole
    /// surface uniformly).
    pub one_sided: bool,
    /// The angular factor on the lit side (the seed's cos θ, or Fresnel).
    pub absorption: AngularAbsorption,
}

impl SkinHeating {
    /// exp(−((r − R)/δR)²) · H(π/2 − θ) · (cos θ or the Fresnel factor)
    /// (dimensionless).
    pub fn shape(&self, x: DVec3) -> f64 {
        let rel = x - self.centre;
        let r = rel.length();
        let radial = (-((r - self.radius_m) / self.depth_m).powi(2)).exp();
        let angular = if !self.one_sided {
            1.0
        } else if r > 0.0 {
            self.absorption.factor(rel / r, self.towards_laser)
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
    use crate::laser::fresnel::Metal;
    use crate::sph::kernel::Dimension;
    use crate::sph::lattice::{Shape, fill};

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
            absorption: AngularAbsorption::Cosine,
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

    /// The angular factor: the seed's cos θ; Fresnel p light in the plane
    /// of E and s light across it, normalised to 1 at the pole; circular the
    /// mean of the two; nothing on the dark side; rotating E by 90° swaps
    /// the planes, and mirroring across E's plane changes nothing.
    #[test]
    fn angular_factors_follow_the_polarisation() {
        let metal = Metal::liquid_tin_800nm();
        let to_laser = DVec3::NEG_X;
        let th = 60f64.to_radians();
        // Surface normals at 60° from the front pole in the y and z planes.
        let in_y = DVec3::new(-th.cos(), th.sin(), 0.0);
        let in_z = DVec3::new(-th.cos(), 0.0, th.sin());
        let lin_y = AngularAbsorption::Linear {
            metal,
            e_field: DVec3::Y,
        };
        let lin_z = AngularAbsorption::Linear {
            metal,
            e_field: DVec3::Z,
        };
        let circ = AngularAbsorption::Circular { metal };
        let a0 = metal.absorptance_normal();
        assert!((AngularAbsorption::Cosine.factor(in_y, to_laser) - 0.5).abs() < 1e-12);
        for a in [lin_y, lin_z, circ, AngularAbsorption::Cosine] {
            assert!((a.factor(to_laser, to_laser) - 1.0).abs() < 1e-12);
            assert_eq!(a.factor(-to_laser, to_laser), 0.0);
        }
        let p = 0.5 * metal.absorptance_p(th) / a0;
        let s = 0.5 * metal.absorptance_s(th) / a0;
        assert!((lin_y.factor(in_y, to_laser) - p).abs() < 1e-12);
        assert!((lin_y.factor(in_z, to_laser) - s).abs() < 1e-12);
        assert!((lin_z.factor(in_z, to_laser) - p).abs() < 1e-12);
        assert!((lin_z.factor(in_y, to_laser) - s).abs() < 1e-12);
        assert!((circ.factor(in_y, to_laser) - 0.5 * (p + s)).abs() < 1e-12);
        assert!((circ.factor(in_z, to_laser) - 0.5 * (p + s)).abs() < 1e-12);
        let n = DVec3::new(-0.6, 0.48, 0.64).normalize();
        let mirrored = DVec3::new(n.x, n.y, -n.z);
        assert!((lin_y.factor(n, to_laser) - lin_y.factor(mirrored, to_laser)).abs() < 1e-12);
        assert!(p > 3.0 * s, "p {p} s {s}");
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
            absorption: AngularAbsorption::Cosine,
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
