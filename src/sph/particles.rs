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
    /// Persistent id: the particle's index when it was added, kept through
    /// removals ([`Particles::retain`]), so a caller's per-particle data
    /// (initial positions, tags) stays attached by id, not by place.
    pub id: Vec<u32>,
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
        self.id.push(self.id.len() as u32);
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
        let first = self.id.len() as u32;
        self.id.extend((0..other.len() as u32).map(|k| first + k));
    }

    /// Keep the particles with `keep[i]`, in order: the one path by which
    /// every per-particle array (ids included) loses the same entries.
    pub fn retain(&mut self, keep: &[bool]) {
        retain_by(&mut self.position, keep);
        retain_by(&mut self.velocity, keep);
        retain_by(&mut self.density, keep);
        retain_by(&mut self.specific_energy, keep);
        retain_by(&mut self.mass, keep);
        retain_by(&mut self.smoothing_length, keep);
        retain_by(&mut self.initial_smoothing_length, keep);
        retain_by(&mut self.material, keep);
        retain_by(&mut self.loading_rate, keep);
        retain_by(&mut self.id, keep);
    }
}

/// Keep `v[i]` where `keep[i]` (any per-particle array of the solver's).
pub fn retain_by<T>(v: &mut Vec<T>, keep: &[bool]) {
    let mut k = 0;
    v.retain(|_| {
        k += 1;
        keep[k - 1]
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ids are the order of addition, survive a removal with the
    /// particles they name, and every array loses the same entries.
    #[test]
    fn ids_follow_their_particles_through_a_removal() {
        let mut p = Particles::default();
        for i in 0..5 {
            let x = i as f64;
            p.push(DVec3::new(x, 0.0, 0.0), DVec3::ZERO, 1.0, x, 1.0, 0.1, 0);
        }
        let mut q = Particles::default();
        q.push(
            DVec3::new(9.0, 0.0, 0.0),
            DVec3::ZERO,
            1.0,
            9.0,
            1.0,
            0.1,
            0,
        );
        p.extend(&q);
        assert_eq!(p.id, vec![0, 1, 2, 3, 4, 5]);
        p.retain(&[true, false, true, false, true, true]);
        assert_eq!(p.id, vec![0, 2, 4, 5]);
        for (i, &id) in p.id.iter().enumerate() {
            let x = if id == 5 { 9.0 } else { id as f64 };
            assert_eq!(p.position[i].x, x);
            assert_eq!(p.specific_energy[i], x);
        }
        assert_eq!(p.loading_rate.len(), 4);
        assert_eq!(p.material.len(), 4);
    }
}
