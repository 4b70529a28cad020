//! The ring terms of the axisymmetric (r–z) geometry that the pair loop
//! does not give: the hoop strain, force and work of each ring, the hoop
//! fracture, and the reflection of a ring that crossed the axis
//! (docs/numerics.md, "Axisymmetric geometry"; `Geometry::Axisymmetric`).

use super::fracture::TensileStrength;
use super::particles::Particles;
use super::rates::{PairParticle, ParticleRates};
use rayon::prelude::*;

/// A ring in hoop tension breaks as a pair does (docs/physics.md §1.8): at
/// P ≤ −σ(ε̇) with its own loading rate, or at any tension once past the
/// spinodal. In r–z the hoop is not a pair of the meridian plane, so this
/// is the only way a ring stretched around its circumference can fail
/// (an expanding shell's rings); from then on its hoop term carries no
/// tension (`add_hoop_terms`).
pub(crate) fn break_hoops(sigma: &TensileStrength, locals: &[PairParticle], broken: &mut [bool]) {
    broken.par_iter_mut().zip(locals).for_each(|(b, p)| {
        if !*b && p.pressure < 0.0 {
            let strength = sigma.at(super::fracture::pair_strain_rate(
                p.loading_rate,
                p.loading_rate,
            ));
            *b = p.cavitated || p.pressure <= -strength;
        }
    });
}

/// A ring that drifted past the axis (y < 0) is put back at −y with its
/// radial velocity reversed, as Spheral's r–z hydro does; the axis ghosts
/// make this rare.
pub(crate) fn reflect_across_the_axis(p: &mut Particles) {
    p.position
        .par_iter_mut()
        .zip(&mut p.velocity)
        .filter(|(x, _)| x.y < 0.0)
        .for_each(|(x, v)| {
            x.y = -x.y;
            v.y = -v.y;
        });
}

/// The hoop terms of each ring in r–z (after García-Senz et al. 2009,
/// Eqs. 7, 9 and 12, with the pair averages replaced by P*, U*;
/// docs/numerics.md "Axisymmetric"). The pair sums over the meridian plane
/// give the meridian divergence and pressure force; the ring's own
/// stretching adds
///
/// ```text
/// dρ/dt −= ρ v_r / r,   dv_r/dt += P / (ρ r),   de/dt −= P v_r / (ρ r)
/// ```
///
/// The last two cancel in the total energy. Under a uniform P the hoop
/// force balances the pair sum (2 Σ_j A_j r̄_ij ∇_i W_ij = ê_r, with the
/// axis ghosts' r̄ signed).
pub(crate) fn add_hoop_terms(
    rates: &mut [ParticleRates],
    locals: &[PairParticle],
    broken: &[bool],
) {
    rates
        .par_iter_mut()
        .zip(locals)
        .zip(broken)
        .for_each(|((r, p), &broken)| {
            let (radius, v_r) = (p.position.y, p.velocity.y);
            r.density_rate -= p.density * v_r / radius;
            // A ring whose hoop has broken carries no hoop tension (P^h = max(P, 0)).
            let hoop_pressure = if broken {
                p.pressure.max(0.0)
            } else {
                p.pressure
            };
            let hoop = hoop_pressure / (p.density * radius);
            r.acceleration.y += hoop;
            r.energy_rate -= hoop * v_r;
        });
}
