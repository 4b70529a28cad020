//! The geometry the particles live in: the seam where a reduced geometry
//! plugs into the solver. It answers what the solver needs to know of the
//! space: the dimension of the kernel, the volume a particle of mass m and
//! density ρ stands for, and its smoothing length. (Ghosts across a
//! symmetry axis come with the geometry that has one.)
//!
//! Today the one geometry is Cartesian in 1, 2 or 3 dimensions: V = m/ρ,
//! h = η (m/ρ)^(1/d) (Monaghan 2005, Rep. Prog. Phys. 68, 1703, §2.5;
//! docs/physics.md §1.5). An axisymmetric (r–z) geometry
//! (docs/physics.md §5.1; García-Senz et al. 2009, MNRAS 392, 346) is a
//! second variant: a 2D kernel, V = m/(2π r ρ), h = η (m/(2π r ρ))^(1/2),
//! and reflected ghosts across r = 0. The solver calls these functions for
//! h and the kernel; the pair loops read the volume as m/ρ from their
//! particle records (`rates::PairParticle::inv_density`), which is where
//! an r–z geometry's volume enters.

use super::kernel::Dimension;

/// The geometry of a simulation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Geometry {
    /// Planar 1D, 2D or full 3D space: each particle is a volume m/ρ.
    Cartesian(Dimension),
}

impl Geometry {
    /// The dimension of the kernel and of the neighbour search.
    pub fn kernel_dimension(self) -> Dimension {
        match self {
            Geometry::Cartesian(d) => d,
        }
    }

    /// The volume a particle of mass `m` and density `rho` stands for
    /// (m³; per unit area in 1D, per unit length in 2D).
    pub fn volume(self, m: f64, rho: f64) -> f64 {
        match self {
            Geometry::Cartesian(_) => m / rho,
        }
    }

    /// The smoothing length h = η V^(1/d) of a particle (m), `eta` the
    /// smoothing-length factor (`SolverConfig::smoothing_length_factor`).
    pub fn smoothing_length(self, eta: f64, m: f64, rho: f64) -> f64 {
        eta * self.kernel_dimension().root(self.volume(m, rho))
    }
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
            assert_eq!(g.volume(m, rho), v);
            assert!((g.smoothing_length(eta, m, rho) - eta * root).abs() < 1e-15);
        }
        // 3D: a 2 mm cube of water-density matter has h = 1.2 × 2 mm.
        assert!(
            (Geometry::Cartesian(Dimension::Three).smoothing_length(eta, m, rho) - 2.4e-2).abs()
                < 1e-12
        );
    }
}
