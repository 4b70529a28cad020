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
// `!(x > 0.0)` is used on purpose: it rejects NaN as well as out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bench;
pub mod output;
pub mod physics;
pub mod plots;
pub mod record;
pub mod render;
pub mod rig;
pub mod ros;
pub mod scene;
pub mod shot;
pub mod stats;
pub mod validate;
pub mod verify;
pub mod viz;
