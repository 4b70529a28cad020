//! The droplet shot: the scene set-up on the lattice ([`setup`]), the
//! diagnostics read off the solver's state ([`diagnostics`]) and one
//! virtual shot from pulse to shell velocities ([`shot`]). No I/O, no ROS.

pub mod ablation;
pub mod diagnostics;
pub mod heating_depth;
pub mod setup;
pub mod shot;
pub mod similarity;
