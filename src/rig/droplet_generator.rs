//! Droplet generator: a Plateau–Rayleigh jet broken up at a fixed frequency,
//! synchronised with the laser (seed, "Experimental setup").
//! Droplet k reaches the focus at t_k = phase + k/f; its diameter is drawn
//! from N(49.0, 1.6) µm, its velocity is about 10 m/s, and its centre lands
//! off the focus by a Gaussian jitter in the plane perpendicular to the beam.

use super::spec::{SettingSpec, check_ranges};
use super::{FieldError, normal};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Generator settings (SI).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DropletGeneratorSettings {
    /// Droplet frequency at the focus (Hz), 1 Hz – 1 MHz.
    pub frequency_hz: f64,
    /// Arrival time of droplet 0 (s), in [0, 1/f).
    pub phase_s: f64,
    /// Mean diameter (m).
    pub diameter_mean_m: f64,
    /// Standard deviation of the diameter (m).
    pub diameter_std_m: f64,
    /// Mean fall velocity (m/s).
    pub velocity_m_s: f64,
    /// Standard deviation of the velocity (m/s).
    pub velocity_std_m_s: f64,
    /// Standard deviation of the offset from the focus per axis (m).
    pub position_jitter_m: f64,
}

impl Default for DropletGeneratorSettings {
    /// The seed's droplets: 49.0 ± 1.6 µm at about 10 m/s; 10 Hz (the
    /// laser's repetition rate); 2 µm position jitter.
    fn default() -> Self {
        DropletGeneratorSettings {
            frequency_hz: 10.0,
            phase_s: 0.0,
            diameter_mean_m: 49.0e-6,
            diameter_std_m: 1.6e-6,
            velocity_m_s: 10.0,
            velocity_std_m_s: 0.1,
            position_jitter_m: 2.0e-6,
        }
    }
}

impl super::spec::Specified for DropletGeneratorSettings {
    const SPECS: &'static [SettingSpec<DropletGeneratorSettings>] = &[
        SettingSpec::number(
            "frequency_hz",
            "Droplet frequency at the focus",
            "Hz",
            |s| s.frequency_hz,
            |_| (1.0, 1e6),
        ),
        SettingSpec::<Self>::number(
            "phase_s",
            "Arrival time of droplet 0",
            "s",
            |s| s.phase_s,
            |s| (0.0, 1.0 / s.frequency_hz),
        )
        .constrained("at most one droplet period, 1/frequency_hz"),
        SettingSpec::number(
            "diameter_mean_m",
            "Mean droplet diameter",
            "m",
            |s| s.diameter_mean_m,
            |_| (1e-6, 1e-3),
        ),
        SettingSpec::<Self>::number(
            "diameter_std_m",
            "Standard deviation of the droplet diameter",
            "m",
            |s| s.diameter_std_m,
            |s| (0.0, 0.2 * s.diameter_mean_m),
        )
        .constrained("at most 0.2 diameter_mean_m"),
        SettingSpec::number(
            "velocity_m_s",
            "Mean fall velocity",
            "m/s",
            |s| s.velocity_m_s,
            |_| (0.1, 100.0),
        ),
        SettingSpec::<Self>::number(
            "velocity_std_m_s",
            "Standard deviation of the fall velocity",
            "m/s",
            |s| s.velocity_std_m_s,
            |s| (0.0, 0.5 * s.velocity_m_s),
        )
        .constrained("at most 0.5 velocity_m_s"),
        SettingSpec::number(
            "position_jitter_m",
            "Standard deviation of the droplet centre's offset from the focus, per axis",
            "m",
            |s| s.position_jitter_m,
            |_| (0.0, 1e-3),
        ),
    ];
}

impl DropletGeneratorSettings {
    /// Check every range (the specs', in their order).
    pub fn validate(&self) -> Result<(), FieldError> {
        check_ranges(<Self as super::spec::Specified>::SPECS, self)
    }
}

/// A droplet at the focus.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DropletEvent {
    /// Sequence number.
    pub droplet_id: u64,
    /// Arrival time at the focus (s).
    pub arrival_time_s: f64,
    /// Diameter (m).
    pub diameter_m: f64,
    /// Velocity (m/s).
    pub velocity_m_s: f64,
    /// Offset of the centre from the focus (m), perpendicular to the beam.
    pub offset_m: (f64, f64),
}

impl DropletEvent {
    /// A droplet of diameter `diameter_m` at 10 m/s, centred on the focus.
    pub fn centred(droplet_id: u64, arrival_time_s: f64, diameter_m: f64) -> Self {
        DropletEvent {
            droplet_id,
            arrival_time_s,
            diameter_m,
            velocity_m_s: 10.0,
            offset_m: (0.0, 0.0),
        }
    }
}

/// The generator: settings plus a seeded random stream.
pub struct DropletGenerator {
    settings: DropletGeneratorSettings,
    rng: ChaCha8Rng,
    next_id: u64,
}

impl DropletGenerator {
    /// A generator with validated settings and a seed.
    pub fn new(settings: DropletGeneratorSettings, seed: u64) -> Result<Self, FieldError> {
        settings.validate()?;
        Ok(DropletGenerator {
            settings,
            rng: ChaCha8Rng::seed_from_u64(seed),
            next_id: 0,
        })
    }

    /// The settings.
    pub fn settings(&self) -> &DropletGeneratorSettings {
        &self.settings
    }

    /// Replace the settings (validated); the stream keeps its position.
    pub fn set_settings(&mut self, settings: DropletGeneratorSettings) -> Result<(), FieldError> {
        settings.validate()?;
        self.settings = settings;
        Ok(())
    }

    /// Time of the sync pulse of droplet k (s): its arrival at the focus.
    pub fn sync_time_s(&self, k: u64) -> f64 {
        self.settings.phase_s + k as f64 / self.settings.frequency_hz
    }

    /// The next droplet of the stream.
    pub fn next_droplet(&mut self) -> DropletEvent {
        let s = &self.settings;
        let k = self.next_id;
        self.next_id += 1;
        let diameter = (s.diameter_mean_m + s.diameter_std_m * normal(&mut self.rng))
            .max(0.1 * s.diameter_mean_m);
        let velocity = (s.velocity_m_s + s.velocity_std_m_s * normal(&mut self.rng)).max(0.0);
        let offset = (
            s.position_jitter_m * normal(&mut self.rng),
            s.position_jitter_m * normal(&mut self.rng),
        );
        DropletEvent {
            droplet_id: k,
            arrival_time_s: self.sync_time_s(k),
            diameter_m: diameter,
            velocity_m_s: velocity,
            offset_m: offset,
        }
    }

    /// The first droplet arriving at or after `t_s`, skipping earlier ones.
    pub fn next_droplet_after(&mut self, t_s: f64) -> DropletEvent {
        let first = ((t_s - self.settings.phase_s) * self.settings.frequency_hz)
            .ceil()
            .max(0.0) as u64;
        while self.next_id < first {
            self.next_droplet();
        }
        self.next_droplet()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stream_statistics_and_timing() {
        let mut g = DropletGenerator::new(DropletGeneratorSettings::default(), 42).unwrap();
        let drops: Vec<_> = (0..20_000).map(|_| g.next_droplet()).collect();
        let n = drops.len() as f64;
        let mean = drops.iter().map(|d| d.diameter_m).sum::<f64>() / n;
        let std = (drops
            .iter()
            .map(|d| (d.diameter_m - mean).powi(2))
            .sum::<f64>()
            / n)
            .sqrt();
        assert!((mean - 49.0e-6).abs() < 0.05e-6, "{mean}");
        assert!((std - 1.6e-6).abs() < 0.05e-6, "{std}");
        let off = drops.iter().map(|d| d.offset_m.0.powi(2)).sum::<f64>() / n;
        assert!((off.sqrt() - 2e-6).abs() < 0.1e-6);
        assert_eq!(drops[10].arrival_time_s, 1.0);
        // Same seed, same stream.
        let mut h = DropletGenerator::new(DropletGeneratorSettings::default(), 42).unwrap();
        assert_eq!(h.next_droplet(), drops[0]);
    }

    #[test]
    fn next_droplet_after_a_time() {
        let mut g = DropletGenerator::new(
            DropletGeneratorSettings {
                phase_s: 0.02,
                ..Default::default()
            },
            1,
        )
        .unwrap();
        let d = g.next_droplet_after(0.25);
        assert_eq!(d.droplet_id, 3);
        assert!((d.arrival_time_s - 0.32).abs() < 1e-12);
    }

    #[test]
    fn bad_settings_name_the_field_and_range() {
        let e = DropletGenerator::new(
            DropletGeneratorSettings {
                frequency_hz: 0.0,
                ..Default::default()
            },
            0,
        )
        .err()
        .unwrap();
        assert_eq!(e.field, "frequency_hz");
        assert!(e.to_string().contains("[1e0, 1e6] Hz"), "{e}");
    }
}
