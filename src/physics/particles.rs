//! The particle set: struct-of-arrays state owned by the caller.

use glam::DVec3;

/// State of the local particles (SI units). Unused coordinates are 0.
#[derive(Clone, Debug, Default)]
pub struct Particles {
    /// Position x (m).
    pub position: Vec<DVec3>,
    /// Velocity v (m/s).
    pub velocity: Vec<DVec3>,
    /// Density ρ (kg/m³), evolved by the continuity equation.
    pub density: Vec<f64>,
    /// Specific internal energy e (J/kg).
    pub specific_energy: Vec<f64>,
    /// Mass m (kg; per unit area in 1D, per unit length in 2D).
    pub mass: Vec<f64>,
    /// Smoothing length h (m).
    pub smoothing_length: Vec<f64>,
    /// Smoothing length at t = 0 (m), for the growth cap.
    pub initial_smoothing_length: Vec<f64>,
    /// Index into the scene's material table.
    pub material: Vec<u16>,
    /// Loading rate of the current tensile episode (1/s): the peak
    /// volumetric expansion rate max(0, −ρ̇/ρ) since the particle last had
    /// P ≥ 0. The tensile strength is taken at this rate (`fracture`).
    pub loading_rate: Vec<f64>,
}

impl Particles {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.position.len()
    }
    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.position.is_empty()
    }
    /// Append one particle.
    #[allow(clippy::too_many_arguments)]
    pub fn push(&mut self, x: DVec3, v: DVec3, rho: f64, e: f64, m: f64, h: f64, material: u16) {
        self.position.push(x);
        self.velocity.push(v);
        self.density.push(rho);
        self.specific_energy.push(e);
        self.mass.push(m);
        self.smoothing_length.push(h);
        self.initial_smoothing_length.push(h);
        self.material.push(material);
        self.loading_rate.push(0.0);
    }
    /// Append all particles of `other`.
    pub fn extend(&mut self, other: &Particles) {
        self.position.extend_from_slice(&other.position);
        self.velocity.extend_from_slice(&other.velocity);
        self.density.extend_from_slice(&other.density);
        self.specific_energy
            .extend_from_slice(&other.specific_energy);
        self.mass.extend_from_slice(&other.mass);
        self.smoothing_length
            .extend_from_slice(&other.smoothing_length);
        self.initial_smoothing_length
            .extend_from_slice(&other.initial_smoothing_length);
        self.material.extend_from_slice(&other.material);
        self.loading_rate.extend_from_slice(&other.loading_rate);
    }
}
