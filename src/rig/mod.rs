//! The rig's instruments as plain Rust: deterministic given a seed, no ROS,
//! no clock (times are the caller's simulated or wall times, in seconds).
//! The ROS 2 nodes (`ros`) are thin adapters over these.

pub mod attenuator;
pub mod camera;
pub mod droplet_generator;
pub mod laser;
pub mod sequencer;
pub mod shots;
pub mod spec;
pub mod target;

pub use crate::field_error::{FieldError, in_range};

/// A standard normal deviate from a ChaCha stream (Box–Muller).
pub(crate) fn normal(rng: &mut rand_chacha::ChaCha8Rng) -> f64 {
    use rand::RngExt;
    let u1: f64 = rng.random::<f64>().max(f64::MIN_POSITIVE);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}
