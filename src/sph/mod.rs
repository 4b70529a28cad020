//! The contact-SPH core: pure computation, no I/O, no ROS, no
//! wall clock. A researcher can lift this module out and drive it from a
//! test: build `Particles`, a `SolverConfig`, then `Simulation::step`.

pub mod axisymmetric;
pub mod boundary;
pub mod density;
pub mod error;
pub mod exact;
pub mod fracture;
pub mod geometry;
pub mod kernel;
pub mod lattice;
pub mod neighbors;
pub mod numerics;
pub mod particles;
pub mod rates;
pub mod riemann;
pub mod solver;
pub mod sym_tensor;

pub use solver::{ConservedTotals, Numerics, Simulation, SolverConfig, SolverError};
