//! The late-time (µs) droplet: a model of the expanding, thinning,
//! breaking shell that the SPH window leaves, built from a shot's
//! result and drawn by the cameras. Its specification is
//! `docs/late_time.md`. No I/O, no ROS.

pub mod body;
pub mod capillary;
pub mod equatorial_ring;
pub mod handoff;
pub mod lobe_jets;
pub mod lobe_modes;
pub mod membrane;
pub mod model;
pub mod params;
pub mod shape;
pub mod shell_lobes;
pub mod shell_wall;

pub use body::{Fragment, Half, LateTimeBody};
pub use handoff::{ShellState, late_time_model};
pub use model::LateTimeModel;
pub use params::{
    DEFAULT_HOLE_GATE_M, DEFAULT_RUPTURE_THICKNESS_M, LateTimeParams, MAX_HOLE_GATE_M,
};
pub use shape::{Oscillator, half_spheroid_area, rear_half_area, rear_profile, rear_shape_kappa};
