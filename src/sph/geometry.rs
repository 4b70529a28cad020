//! The geometry the particles live in: the seam where a reduced geometry
//! plugs into the solver. It answers what the solver needs to know of the
//! space: the dimension of the kernel, the volume a particle of mass m and
//! density ρ stands for, its smoothing length, and the ring factor that
//! turns the pair sums of a meridian plane into those of rings.
//!
//! - Cartesian in 1, 2 or 3 dimensions: V = m/ρ, h = η (m/ρ)^(1/d)
//!   (Monaghan 2005, Rep. Prog. Phys. 68, 1703, §2.5; docs/physics.md §1.5).
//! - Axisymmetric (r–z) about the x axis: a particle at (x, y) = (z, r) is
//!   a ring of true mass m; it occupies the area A = m/(2π r ρ) of the meridian plane, the
//!   kernel is the 2D one and h = η √A (García-Senz, Relaño, Cabezón &
//!   Bravo 2009, MNRAS 392, 346, §2; docs/numerics.md "Axisymmetric").
//!   The pair loop sums over the plane with the areal density η = 2π r ρ
//!   in place of ρ, weighs each pair's P* by the mean ring circumference
//!   2π r̄_ij, and the solver adds the hoop terms of each ring.

use super::axisymmetric::ring_radius;
use super::kernel::Dimension;
use super::numerics::Numerics;
use super::particles::Particles;
use glam::DVec3;
use rayon::prelude::*;

/// The geometry of a simulation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Geometry {
    /// Planar 1D, 2D or full 3D space: each particle is a volume m/ρ.
    Cartesian(Dimension),
    /// Rotational symmetry about the x axis: x = z (axial), y = r ≥ 0;
    /// each particle is a ring. The droplet's frame has the laser along x,
    /// so an r–z state is the meridian plane z = 0 of the 3D frame.
    Axisymmetric,
}

impl Geometry {
    /// The dimension of the kernel and of the neighbour search.
    pub fn kernel_dimension(self) -> Dimension {
        match self {
            Geometry::Cartesian(d) => d,
            Geometry::Axisymmetric => Dimension::Two,
        }
    }

    /// The factor between a particle's SPH density and its physical one:
    /// 1 in Cartesian space, the ring circumference 2π r in r–z
    /// (η = 2π r ρ, García-Senz et al. 2009, Eq. 4).
    pub fn ring(self, position: DVec3) -> f64 {
        match self {
            Geometry::Cartesian(_) => 1.0,
            Geometry::Axisymmetric => std::f64::consts::TAU * position.y,
        }
    }

    /// The volume a particle of mass `m` and density `rho` at `position`
    /// stands for in the kernel's space (m³; per unit area in 1D, per unit
    /// length in 2D; the meridian-plane area m/(2π r ρ) in r–z).
    pub fn volume(self, m: f64, rho: f64, position: DVec3) -> f64 {
        match self {
            Geometry::Cartesian(_) => m / rho,
            Geometry::Axisymmetric => m / (rho * self.ring(position)),
        }
    }

    /// The smoothing length h = η V^(1/d) of a particle (m), `eta` the
    /// smoothing-length factor (`SolverConfig::smoothing_length_factor`).
    pub fn smoothing_length(self, eta: f64, m: f64, rho: f64, position: DVec3) -> f64 {
        eta * self.kernel_dimension().root(self.volume(m, rho, position))
    }
}

/// h_i = η_h V_i^(1/d) (V = m/ρ in Cartesian space, [`Geometry`]; in r–z
/// at the ring radius of `axisymmetric::ring_radius`), capped at
/// `smoothing_length_cap` · h_i(0) in materials that hold tension
/// (`holds_tension[material]`; docs/physics.md §1.5): a cavitated liquid
/// expands without bound inside a droplet, while a gas's h follows its
/// density into a near-vacuum, where a capped h would lose its neighbours
/// and freeze ρ at the kernel's self term.
pub(crate) fn set_smoothing_lengths(
    p: &mut Particles,
    geometry: Geometry,
    numerics: &Numerics,
    holds_tension: &[bool],
    hoop_break_radius: &[f64],
) {
    let (eta, cap) = (
        numerics.smoothing_length_factor,
        numerics.smoothing_length_cap,
    );
    p.smoothing_length
        .par_iter_mut()
        .zip(&p.initial_smoothing_length)
        .zip(&p.mass)
        .zip(&p.density)
        .zip(&p.material)
        .zip(&p.position)
        .enumerate()
        .for_each(|(i, (((((h, h0), m), rho), mat), x))| {
            let at = ring_radius(*x, hoop_break_radius.get(i));
            let free = geometry.smoothing_length(eta, *m, *rho, at);
            *h = if holds_tension[*mat as usize] {
                free.min(cap * h0)
            } else {
                free
            };
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Cartesian h is η (m/ρ)^(1/d) in each dimension.
    #[test]
    fn cartesian_smoothing_length_is_eta_times_the_dth_root_of_the_volume() {
        let (eta, m, rho) = (1.2, 8e-3, 1000.0);
        let v: f64 = m / rho;
        for (d, root) in [
            (Dimension::One, v),
            (Dimension::Two, v.sqrt()),
            (Dimension::Three, v.cbrt()),
        ] {
            let g = Geometry::Cartesian(d);
            assert_eq!(g.kernel_dimension(), d);
            assert_eq!(g.volume(m, rho, DVec3::ONE), v);
            assert!((g.smoothing_length(eta, m, rho, DVec3::ONE) - eta * root).abs() < 1e-15);
        }
        // 3D: a 2 mm cube of water-density matter has h = 1.2 × 2 mm.
        assert!(
            (Geometry::Cartesian(Dimension::Three).smoothing_length(eta, m, rho, DVec3::ONE)
                - 2.4e-2)
                .abs()
                < 1e-12
        );
    }

    /// A ring of a lattice with spacing dx at radius r has mass
    /// 2π r ρ dx² and so area dx² and h = η dx, as the planar lattice.
    #[test]
    fn a_ring_of_the_r_z_lattice_occupies_its_cell() {
        let (dx, rho, eta) = (1e-7, 6824.0, 1.2);
        for r in [0.5 * dx, 7.5 * dx, 40.5 * dx] {
            let at = DVec3::new(3.0 * dx, r, 0.0);
            let m = std::f64::consts::TAU * r * rho * dx * dx;
            let g = Geometry::Axisymmetric;
            assert_eq!(g.kernel_dimension(), Dimension::Two);
            assert!((g.volume(m, rho, at) / (dx * dx) - 1.0).abs() < 1e-12);
            assert!((g.smoothing_length(eta, m, rho, at) / (eta * dx) - 1.0).abs() < 1e-12);
            assert!((g.ring(at) - std::f64::consts::TAU * r).abs() < 1e-20);
        }
    }
}
