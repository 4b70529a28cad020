//! The similarity map back to the experimental droplet (seed,
//! "Similarity in droplet expansion"): lengths scale with R_exp/R_sim,
//! velocities and pressures do not; and the quarter domain's state
//! mirrored to the whole droplet and turned into the real E-field frame.

use super::setup::Symmetry;
use crate::sph::Simulation;
use glam::DVec3;

/// Positions turned by `angle_rad` about the laser axis x (+y towards +z).
pub fn turned_about_x(mut state: Vec<(DVec3, f64)>, angle_rad: f64) -> Vec<(DVec3, f64)> {
    if angle_rad != 0.0 {
        let (s, c) = angle_rad.sin_cos();
        for (x, _) in &mut state {
            *x = DVec3::new(x.x, c * x.y - s * x.z, s * x.y + c * x.z);
        }
    }
    state
}

/// The copies of one simulated particle in the whole droplet, unscaled:
/// its position in each copy and the fraction of its mass each carries.
/// A quarter-domain particle stands for four mirror images (across y = 0
/// and z = 0), each a whole particle; a ring of the r–z plane
/// (`Symmetry::Axisymmetric`) at radius r = y for n_φ = max(1, round(2π r
/// / s)) points evenly spaced in azimuth about the laser axis, each with
/// 1/n_φ of the ring's mass, `s` the ring's own cell size √(m/(2π r ρ))
/// (so the revolved cloud is as dense as a 3D lattice of that spacing).
pub fn images(symmetry: Symmetry, position: DVec3, mass: f64, density: f64) -> Vec<(DVec3, f64)> {
    let x = position;
    match symmetry {
        Symmetry::Full => vec![(x, 1.0)],
        Symmetry::Quarter => [(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)]
            .map(|(sy, sz)| (DVec3::new(x.x, sy * x.y, sz * x.z), 1.0))
            .to_vec(),
        Symmetry::Axisymmetric => {
            let r = x.y.hypot(x.z);
            let n = image_count(symmetry, position, mass, density);
            (0..n)
                .map(|k| {
                    let (s, c) = (std::f64::consts::TAU * k as f64 / n as f64).sin_cos();
                    (DVec3::new(x.x, c * r, s * r), 1.0 / n as f64)
                })
                .collect()
        }
    }
}

/// How many [`images`] a particle has, without making them.
pub fn image_count(symmetry: Symmetry, position: DVec3, mass: f64, density: f64) -> usize {
    match symmetry {
        Symmetry::Full => 1,
        Symmetry::Quarter => 4,
        Symmetry::Axisymmetric => {
            let r = position.y.hypot(position.z);
            let ring = std::f64::consts::TAU * r;
            let cell = (mass / (ring * density)).sqrt();
            if r > 0.0 && cell.is_finite() {
                ((ring / cell).round() as usize).max(1)
            } else {
                1
            }
        }
    }
}

/// A per-particle field in the order of [`full_droplet_state`]: each
/// particle's value repeated for each of its [`images`].
pub fn mirrored(field: &[f64], sim: &Simulation, symmetry: Symmetry) -> Vec<f64> {
    let p = &sim.particles;
    field
        .iter()
        .enumerate()
        .flat_map(|(i, v)| {
            let n = image_count(symmetry, p.position[i], p.mass[i], p.density[i]);
            std::iter::repeat_n(*v, n)
        })
        .collect()
}

/// The end state as the whole droplet at the experimental scale: each
/// particle's [`images`] (a quarter domain mirrored across y = 0 and
/// z = 0, an r–z ring revolved about the laser axis); each point carries
/// the radius of a sphere of its volume, (3m/(4πρ))^(1/3), m its share of
/// the particle's mass.
pub fn full_droplet_state(sim: &Simulation, symmetry: Symmetry, scale: f64) -> Vec<(DVec3, f64)> {
    let p = &sim.particles;
    let mut out = Vec::with_capacity(p.len() * 4);
    for i in 0..p.len() {
        for (x, share) in images(symmetry, p.position[i], p.mass[i], p.density[i]) {
            let m = p.mass[i] * share;
            let radius = (3.0 * m / (4.0 * std::f64::consts::PI * p.density[i])).cbrt() * scale;
            out.push((x * scale, radius));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A revolved ring keeps its mass, its distance from the axis and its
    /// axial position, and is as dense in azimuth as the lattice is in the
    /// plane (2π r/dx points); a quarter particle has four mirror images.
    #[test]
    fn a_ring_revolves_into_points_that_carry_its_mass() {
        let (dx, rho) = (1e-7, 6824.0);
        let r = 10.5 * dx;
        let m = std::f64::consts::TAU * r * rho * dx * dx;
        let x = DVec3::new(-3.5 * dx, r, 0.0);
        let ring = images(Symmetry::Axisymmetric, x, m, rho);
        assert_eq!(ring.len(), (std::f64::consts::TAU * 10.5).round() as usize);
        assert!((ring.iter().map(|(_, s)| s).sum::<f64>() - 1.0).abs() < 1e-12);
        for (y, _) in &ring {
            assert_eq!(y.x, x.x);
            assert!((y.y.hypot(y.z) - r).abs() < 1e-18);
        }
        let centroid = ring.iter().fold(DVec3::ZERO, |a, (y, s)| a + *y * *s);
        assert!(centroid.y.abs() < 1e-18 && centroid.z.abs() < 1e-18);
        let q = images(Symmetry::Quarter, DVec3::new(1.0, 2.0, 3.0), m, rho);
        assert_eq!(q.len(), 4);
        assert!(q.contains(&(DVec3::new(1.0, -2.0, -3.0), 1.0)));
    }
}
