//! The ring terms of the axisymmetric (r–z) geometry that the pair loop
//! does not give: the hoop strain, force and work of each ring, the hoop
//! fracture, and the reflection of a ring that crossed the axis
//! (docs/numerics.md, "Axisymmetric geometry"; `Geometry::Axisymmetric`).

use super::fracture::TensileStrength;
use super::particles::Particles;
use super::rates::{PairParticle, ParticleRates};
use glam::DVec3;
use rayon::prelude::*;

/// A ring in hoop tension breaks as a pair does (docs/physics.md §1.8): at
/// P ≤ −σ(ε̇) with its own loading rate, or at any tension once past the
/// spinodal. In r–z the hoop is not a pair of the meridian plane, so this
/// is the only way a ring stretched around its circumference can fail
/// (an expanding shell's rings). `break_radius[i]` is infinite while ring
/// i is whole and becomes its radius r_b when it breaks ([`ring_radius`],
/// [`add_hoop_terms`]).
pub(crate) fn break_hoops(
    sigma: &TensileStrength,
    locals: &[PairParticle],
    break_radius: &mut [f64],
) {
    break_radius.par_iter_mut().zip(locals).for_each(|(b, p)| {
        if b.is_infinite() && p.pressure < 0.0 {
            let rate = super::fracture::pair_strain_rate(p.loading_rate, p.loading_rate);
            if p.cavitated || sigma.is_reached_by(-p.pressure, rate) {
                *b = p.position.y;
            }
        }
    });
}

/// The position whose radius gives a ring's circumference in the ring
/// factor 2π r of its SPH density, its pair weight and its smoothing
/// length: its own while whole, min(r, r_b) once its hoop broke at r_b.
/// A broken ring is a circle of fragments; opened out to r > r_b they
/// cover only r_b/r of the circumference, so the material per unit
/// meridian area is that of the ring at r_b, the fragments' own density ρ
/// is not stretched, and their contact with a neighbour in the meridian
/// plane spans 2π r_b, not 2π r. With that, a fragment keeps its h and its
/// density in free flight as a 3D fragment does (before, its h shrank as
/// r^(−1/2) and limited the time step).
pub(crate) fn ring_radius(position: DVec3, break_radius: Option<&f64>) -> DVec3 {
    match break_radius {
        Some(&rb) if position.y > rb => DVec3::new(position.x, rb, position.z),
        _ => position,
    }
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
///
/// A ring whose hoop broke at r_b ([`ring_radius`]) is a circle of
/// fragments: opened out past r_b it has no hoop terms at all (the gaps
/// widen, the fragments are not stretched); inside r_b, closed again, it
/// takes them with P^h = max(P, 0), compression only. Both branches keep
/// the force's power equal to minus the work, so the total energy is
/// still exact.
pub(crate) fn add_hoop_terms(
    rates: &mut [ParticleRates],
    locals: &[PairParticle],
    break_radius: &[f64],
) {
    rates
        .par_iter_mut()
        .zip(locals)
        .zip(break_radius)
        .for_each(|((r, p), &rb)| {
            let (radius, v_r) = (p.position.y, p.velocity.y);
            if radius > rb {
                return;
            }
            r.density_rate -= p.density * v_r / radius;
            let hoop_pressure = if rb.is_finite() {
                p.pressure.max(0.0)
            } else {
                p.pressure
            };
            let hoop = hoop_pressure / (p.density * radius);
            r.acceleration.y += hoop;
            r.energy_rate -= hoop * v_r;
        });
}
