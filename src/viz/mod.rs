//! Rerun visualisation: a sink that observes shots (`sink`), fixed colour
//! scales (`colour`), the default viewer layout (`blueprint`) and the
//! conversion of MCAP recordings (`from_recording`). Nothing below
//! `physics` or `shot` depends on this module.

pub mod blueprint;
pub mod colour;
pub mod from_recording;
pub mod sink;

pub use sink::{ColourBy, RerunSink, SinkOptions, Target, WithProgress};
