//! The rig's instruments as plain Rust: deterministic given a seed, no ROS,
//! no clock (times are the caller's simulated or wall times, in seconds).
//! The ROS 2 nodes (`ros`) are thin adapters over these.

pub mod attenuator;
pub mod camera;
pub mod droplet_generator;
pub mod laser;
pub mod sequencer;
pub mod target;

/// A setting outside its allowed range: the field and the range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("`{field}` must be in [{min:e}, {max:e}] {unit} (got {value:e})")]
pub struct RangeError {
    /// Setting name.
    pub field: &'static str,
    /// The value given.
    pub value: f64,
    /// Lower bound.
    pub min: f64,
    /// Upper bound.
    pub max: f64,
    /// Unit.
    pub unit: &'static str,
}

/// Check `value` against [min, max] (NaN fails).
pub fn in_range(
    field: &'static str,
    value: f64,
    min: f64,
    max: f64,
    unit: &'static str,
) -> Result<f64, RangeError> {
    if value >= min && value <= max {
        Ok(value)
    } else {
        Err(RangeError {
            field,
            value,
            min,
            max,
            unit,
        })
    }
}

/// A standard normal deviate from a ChaCha stream (Box–Muller).
pub(crate) fn normal(rng: &mut rand_chacha::ChaCha8Rng) -> f64 {
    use rand::RngExt;
    let u1: f64 = rng.random::<f64>().max(f64::MIN_POSITIVE);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}
