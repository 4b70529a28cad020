//! droplet-rig: a virtual experiment rig around a contact-SPH solver of
//! femtosecond-laser-driven liquid-tin droplets.
//!
//! Layers (dependencies point downwards only):
//! - [`physics`]: the solver (no I/O);
//! - [`scene`]: YAML scene schema, validation, and building a simulation;
//! - [`output`]: CSV and JSON writers;
//! - [`verify`]: the verification suite against exact solutions;
//! - [`bench`]: throughput measurements.
#![warn(missing_docs)]

pub mod bench;
pub mod output;
pub mod physics;
pub mod scene;
pub mod verify;
