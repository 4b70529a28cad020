//! Ablation: particles of the heated skin that boil off leave the
//! simulation, with their mass and energy counted.

use crate::materials::tin::ABLATION_ENERGY_J_KG;
use crate::sph::Simulation;

/// Remove ablated particles (see [`ABLATION_ENERGY_J_KG`]): specific
/// energy above it, outside the initial radius `radius_m` and moving away
/// from the centre. Returns their mass and energy; the survivors keep
/// their persistent ids (`Particles::id`).
pub fn ablate(sim: &mut Simulation, radius_m: f64) -> (f64, f64) {
    let p = &sim.particles;
    let keep: Vec<bool> = (0..p.len())
        .map(|i| {
            let x = p.position[i];
            !(p.specific_energy[i] > ABLATION_ENERGY_J_KG
                && x.length() > radius_m
                && p.velocity[i].dot(x) > 0.0)
        })
        .collect();
    if keep.iter().all(|k| *k) {
        return (0.0, 0.0);
    }
    sim.remove_particles(&keep)
}
