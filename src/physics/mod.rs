//! The embedded contact-SPH solver: pure computation, no I/O, no ROS, no
//! wall clock. A researcher can lift this module out and drive it from a
//! test: build `Particles`, a `SolverConfig`, then `Simulation::step`.

pub mod boundary;
pub mod diagnostics;
pub mod droplet;
pub mod eos;
pub mod equatorial_ring;
pub mod exact;
pub mod fracture;
pub mod fresnel;
pub mod heating;
pub mod kernel;
pub mod laser;
pub mod late_time;
pub mod lattice;
pub mod lobe_jets;
pub mod lobe_modes;
pub mod materials;
pub mod membrane;
pub mod neighbors;
pub mod particles;
pub mod rates;
pub mod riemann;
pub mod shell_lobes;
pub mod shell_wall;
pub mod solver;
pub mod sym_tensor;
pub mod two_temp;

pub use solver::{ConservedTotals, Simulation, SolverConfig, SolverError};
