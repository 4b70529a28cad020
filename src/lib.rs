//! droplet-rig: a virtual experiment rig around a contact-SPH solver of
//! femtosecond-laser-driven liquid-tin droplets.
//!
//! Layers, top to bottom (dependencies point downwards only; a test,
//! `tests/layering.rs`, keeps it so; ARCHITECTURE.md draws the graph):
//! - [`ros`]: ROS 2 on the wire (the one-process rig, standalone nodes,
//!   parameters, launch configs, record/replay over DDS);
//! - [`viz`]: the Rerun sink and MCAP → Rerun;
//! - [`record`]: MCAP recordings (rosbag2 layout);
//! - [`interface`]: the message mirrors, their schemas and CDR bytes, and
//!   the conversions between the rig's events and its messages;
//! - [`render`] (shadowgraphs), [`rig`] (instruments as plain Rust),
//!   [`scene`] (YAML scenes), [`verify`] (against exact solutions),
//!   [`validate`] (against the seed), [`convergence`], [`study`] (the
//!   speed–accuracy trade), [`bench`], [`output`], [`plots`];
//! - the physics, free of I/O: [`late_time`] (the µs model) →
//!   [`droplet`] (scene set-up, diagnostics, the shot) → [`laser`]
//!   (pulse, absorption, heating, two-temperature model) → [`sph`] (the
//!   contact-SPH core) → [`materials`] (tin, equations of state);
//! - [`choice`], [`field_error`] and [`stats`] at the bottom.
#![warn(missing_docs)]
// `!(x > 0.0)` is used on purpose: it rejects NaN as well as out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bench;
pub mod choice;
pub mod convergence;
pub mod droplet;
pub mod field_error;
pub mod interface;
pub mod laser;
pub mod late_time;
pub mod materials;
pub mod output;
pub mod plots;
pub mod record;
pub mod render;
pub mod rig;
pub mod ros;
pub mod scene;
pub mod sph;
pub mod stats;
pub mod study;
pub mod validate;
pub mod verify;
pub mod viz;
