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

/// A per-particle field in the order of [`full_droplet_state`].
pub fn mirrored(field: &[f64], symmetry: Symmetry) -> Vec<f64> {
    let copies = match symmetry {
        Symmetry::Quarter => 4,
        Symmetry::Full => 1,
    };
    field
        .iter()
        .flat_map(|v| std::iter::repeat_n(*v, copies))
        .collect()
}

/// The end state as the whole droplet at the experimental scale: quarter
/// domains are mirrored across y = 0 and z = 0; each particle carries the
/// radius of a sphere of its volume, (3m/(4πρ))^(1/3).
pub fn full_droplet_state(sim: &Simulation, symmetry: Symmetry, scale: f64) -> Vec<(DVec3, f64)> {
    let p = &sim.particles;
    let signs: &[(f64, f64)] = match symmetry {
        Symmetry::Quarter => &[(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)],
        Symmetry::Full => &[(1.0, 1.0)],
    };
    let mut out = Vec::with_capacity(p.len() * signs.len());
    for i in 0..p.len() {
        let radius = (3.0 * p.mass[i] / (4.0 * std::f64::consts::PI * p.density[i])).cbrt() * scale;
        let x = p.position[i] * scale;
        for (sy, sz) in signs {
            out.push((DVec3::new(x.x, sy * x.y, sz * x.z), radius));
        }
    }
    out
}
