//! The femtosecond laser (seed, "Experimental setup"): Ti:sapphire,
//! λ 780–820 nm, τ = 800 fs, focused to D_L = 60 µm FWHM, pulse energy on
//! target 0.08–1.66 mJ set with the attenuator. A trigger arms it; it fires
//! on the next droplet, with shot-to-shot energy and pointing jitter.
//!
//! Per pulse it reports the seed's intensity I_L = 4E/(τπD_L²) and the peak
//! fluence at the droplet centre for a Gaussian focus,
//! F = (4 ln2 E/(π D_L²)) · exp(−4 ln2 r²/D_L²), r the beam–droplet offset.

use super::attenuator::Attenuator;
use super::droplet_generator::DropletEvent;
use super::spec::{SettingSpec, check_ranges};
use super::{FieldError, in_range, normal};
use crate::droplet::shot::Polarization;
use crate::laser::pulse::intensity_w_m2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Pulse energy on target the laser can deliver (J).
pub const ENERGY_RANGE_J: (f64, f64) = (0.08e-3, 1.66e-3);

/// Laser settings (SI).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LaserSettings {
    /// Energy into the attenuator (J): the top of the range.
    pub head_energy_j: f64,
    /// Wavelength (m), 780–820 nm.
    pub wavelength_m: f64,
    /// Pulse duration (s).
    pub duration_s: f64,
    /// Focal FWHM diameter (m).
    pub focal_diameter_m: f64,
    /// Relative shot-to-shot energy jitter (1σ).
    pub energy_jitter_rel: f64,
    /// Pointing jitter of the beam axis at the focus (m, 1σ per axis).
    pub pointing_jitter_m: f64,
    /// Polarisation (`ignored`: the seed's cos θ deposition; `circular`;
    /// `linear:<deg>`, E at deg from +y towards +z).
    pub polarization: Polarization,
}

impl Default for LaserSettings {
    fn default() -> Self {
        LaserSettings {
            head_energy_j: ENERGY_RANGE_J.1,
            wavelength_m: 800e-9,
            duration_s: 800e-15,
            focal_diameter_m: 60e-6,
            energy_jitter_rel: 0.03,
            pointing_jitter_m: 2e-6,
            polarization: Polarization::Ignored,
        }
    }
}

impl super::spec::Specified for LaserSettings {
    const SPECS: &'static [SettingSpec<LaserSettings>] = &[
        SettingSpec::number(
            "head_energy_j",
            "Energy into the attenuator: the top of the pulse-energy range on target",
            "J",
            |s| s.head_energy_j,
            |_| (ENERGY_RANGE_J.0, 10e-3),
        ),
        SettingSpec::number(
            "wavelength_m",
            "Wavelength",
            "m",
            |s| s.wavelength_m,
            |_| (780e-9, 820e-9),
        ),
        SettingSpec::number(
            "duration_s",
            "Pulse duration",
            "s",
            |s| s.duration_s,
            |_| (10e-15, 100e-12),
        ),
        SettingSpec::number(
            "focal_diameter_m",
            "Focal FWHM diameter",
            "m",
            |s| s.focal_diameter_m,
            |_| (1e-6, 1e-3),
        ),
        SettingSpec::number(
            "energy_jitter_rel",
            "Shot-to-shot energy jitter, 1 sigma, as a fraction of the pulse energy (no unit)",
            "",
            |s| s.energy_jitter_rel,
            |_| (0.0, 0.5),
        ),
        SettingSpec::number(
            "pointing_jitter_m",
            "Pointing jitter of the beam axis at the focus, 1 sigma per axis",
            "m",
            |s| s.pointing_jitter_m,
            |_| (0.0, 1e-3),
        ),
        SettingSpec::text(
            "polarization",
            "Polarisation of the pulse",
            "one of `ignored` (the cos theta deposition), `circular`, `linear` (E along +y) \
             or `linear:<deg>` (E at deg from +y towards +z, deg in [0, 180))",
        ),
    ];
}

impl LaserSettings {
    /// Check every range: the specs' ranges, then the polarisation angle.
    pub fn validate(&self) -> Result<(), FieldError> {
        check_ranges(<Self as super::spec::Specified>::SPECS, self)?;
        if let Polarization::Linear { e_field_angle_deg } = self.polarization {
            in_range("polarization", e_field_angle_deg, 0.0, 179.999_999, "deg")?;
        }
        Ok(())
    }
}

/// One pulse fired on a droplet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PulseEvent {
    /// Shot number.
    pub shot_id: u64,
    /// The droplet.
    pub droplet_id: u64,
    /// Time (s): the droplet's arrival.
    pub time_s: f64,
    /// Energy on target (J), with jitter.
    pub energy_j: f64,
    /// I_L = 4E/(τπD_L²) (W/m²).
    pub intensity_w_m2: f64,
    /// Peak fluence at the droplet centre (J/m²).
    pub fluence_on_droplet_j_m2: f64,
    /// Beam-axis offset from the droplet centre (m).
    pub pointing_offset_m: f64,
    /// I_L reduced by the Gaussian profile at the offset (W/m²): what the
    /// droplet's pole receives, used by the target.
    pub intensity_on_droplet_w_m2: f64,
    /// The laser's polarisation.
    pub polarization: Polarization,
}

/// The Gaussian focus at `offset_m` from the beam axis, relative to the
/// peak: exp(−4 ln 2 (r/D_L)²), D_L the FWHM diameter.
pub fn beam_profile(offset_m: f64, focal_diameter_m: f64) -> f64 {
    (-4.0 * std::f64::consts::LN_2 * (offset_m / focal_diameter_m).powi(2)).exp()
}

/// Peak fluence of a Gaussian focus of FWHM diameter D_L carrying energy
/// E: F0 = 4 ln 2 E / (π D_L²) (J/m²).
pub fn peak_fluence_j_m2(energy_j: f64, focal_diameter_m: f64) -> f64 {
    4.0 * std::f64::consts::LN_2 * energy_j / (std::f64::consts::PI * focal_diameter_m.powi(2))
}

/// The laser.
pub struct Laser {
    settings: LaserSettings,
    attenuator: Attenuator,
    armed: Option<u64>,
    rng: ChaCha8Rng,
}

impl Laser {
    /// A laser with validated settings, attenuator fully open, disarmed.
    pub fn new(settings: LaserSettings, seed: u64) -> Result<Self, FieldError> {
        settings.validate()?;
        Ok(Laser {
            settings,
            attenuator: Attenuator {
                plate_angle_rad: 0.0,
            },
            armed: None,
            rng: ChaCha8Rng::seed_from_u64(seed),
        })
    }

    /// The settings.
    pub fn settings(&self) -> &LaserSettings {
        &self.settings
    }

    /// Replace the settings (validated); the attenuator keeps its angle.
    pub fn set_settings(&mut self, settings: LaserSettings) -> Result<(), FieldError> {
        settings.validate()?;
        self.settings = settings;
        Ok(())
    }

    /// The attenuator.
    pub fn attenuator(&self) -> Attenuator {
        self.attenuator
    }

    /// Nominal energy on target (J) for the current attenuator.
    pub fn energy_setting_j(&self) -> f64 {
        self.settings.head_energy_j * self.attenuator.transmission()
    }

    /// Whether the laser, as set now, can put `energy_j` on target: within
    /// 0.08–1.66 mJ and at most `head_energy_j` (the attenuator only
    /// takes energy away). The error names the range of the live settings.
    pub fn check_energy(&self, energy_j: f64) -> Result<f64, FieldError> {
        in_range(
            "energy_j",
            energy_j,
            ENERGY_RANGE_J.0,
            ENERGY_RANGE_J.1.min(self.settings.head_energy_j),
            "J",
        )
    }

    /// Set the energy on target (0.08–1.66 mJ) by turning the attenuator.
    pub fn set_energy(&mut self, energy_j: f64) -> Result<(), FieldError> {
        let e = self.check_energy(energy_j)?;
        self.attenuator = Attenuator::for_transmission(e / self.settings.head_energy_j)?;
        Ok(())
    }

    /// Trigger shot `shot_id` (given when the trigger was accepted,
    /// `rig::shots::ShotBook`): set the energy and arm; the laser fires on
    /// the next droplet.
    pub fn arm(&mut self, shot_id: u64, energy_j: f64) -> Result<(), FieldError> {
        self.set_energy(energy_j)?;
        self.armed = Some(shot_id);
        Ok(())
    }

    /// Whether a trigger is waiting for a droplet.
    pub fn is_armed(&self) -> bool {
        self.armed.is_some()
    }

    /// Fire on `droplet` if armed.
    pub fn fire_on(&mut self, droplet: &DropletEvent) -> Option<PulseEvent> {
        let shot_id = self.armed.take()?;
        let s = &self.settings;
        let energy = (self.energy_setting_j()
            * (1.0 + s.energy_jitter_rel * normal(&mut self.rng)))
        .max(0.0);
        let beam = (
            s.pointing_jitter_m * normal(&mut self.rng),
            s.pointing_jitter_m * normal(&mut self.rng),
        );
        let offset =
            ((droplet.offset_m.0 - beam.0).powi(2) + (droplet.offset_m.1 - beam.1).powi(2)).sqrt();
        let d = s.focal_diameter_m;
        let profile = beam_profile(offset, d);
        let intensity = intensity_w_m2(energy, s.duration_s, d);
        Some(PulseEvent {
            shot_id,
            droplet_id: droplet.droplet_id,
            time_s: droplet.arrival_time_s,
            energy_j: energy,
            intensity_w_m2: intensity,
            fluence_on_droplet_j_m2: peak_fluence_j_m2(energy, d) * profile,
            pointing_offset_m: offset,
            intensity_on_droplet_w_m2: intensity * profile,
            polarization: s.polarization,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::droplet_generator::{DropletGenerator, DropletGeneratorSettings};

    fn still() -> LaserSettings {
        LaserSettings {
            energy_jitter_rel: 0.0,
            pointing_jitter_m: 0.0,
            ..Default::default()
        }
    }

    #[test]
    fn fires_once_on_the_next_droplet_after_a_trigger() {
        let mut laser = Laser::new(still(), 1).unwrap();
        let mut droplets = DropletGenerator::new(
            DropletGeneratorSettings {
                position_jitter_m: 0.0,
                ..Default::default()
            },
            2,
        )
        .unwrap();
        let d0 = droplets.next_droplet();
        assert!(laser.fire_on(&d0).is_none(), "not armed: no pulse");
        let id = 7;
        laser.arm(id, 1.66e-3).unwrap();
        let d1 = droplets.next_droplet();
        let p = laser.fire_on(&d1).unwrap();
        assert_eq!((p.shot_id, p.droplet_id), (id, d1.droplet_id));
        // The seed's top setting: 7.34e13 W/cm^2 on axis.
        assert!((p.intensity_w_m2 / 1e4 - 7.34e13).abs() < 0.01e13);
        assert_eq!(p.intensity_on_droplet_w_m2, p.intensity_w_m2);
        assert!(
            laser.fire_on(&droplets.next_droplet()).is_none(),
            "one trigger, one pulse"
        );
    }

    #[test]
    fn attenuator_sets_the_energy_and_the_offset_lowers_the_fluence() {
        let mut laser = Laser::new(still(), 1).unwrap();
        laser.set_energy(0.4e-3).unwrap();
        assert!((laser.energy_setting_j() - 0.4e-3).abs() < 1e-15);
        assert!((laser.attenuator().transmission() - 0.4 / 1.66).abs() < 1e-12);
        laser.arm(1, 0.4e-3).unwrap();
        let d = DropletEvent {
            droplet_id: 0,
            arrival_time_s: 0.0,
            diameter_m: 49e-6,
            velocity_m_s: 10.0,
            offset_m: (30e-6, 0.0),
        };
        let p = laser.fire_on(&d).unwrap();
        // 30 um off a 60 um FWHM focus: half the peak (the FWHM definition).
        assert!((p.intensity_on_droplet_w_m2 / p.intensity_w_m2 - 0.5).abs() < 1e-12);
        let f0 = 4.0 * std::f64::consts::LN_2 * 0.4e-3 / (std::f64::consts::PI * 60e-6 * 60e-6);
        assert!((p.fluence_on_droplet_j_m2 - 0.5 * f0).abs() < 1e-9 * f0);
    }

    #[test]
    fn jitter_has_the_set_spread_and_is_seeded() {
        let mut a = Laser::new(LaserSettings::default(), 7).unwrap();
        let d = DropletEvent::centred(0, 0.0, 49e-6);
        let energies: Vec<f64> = (0..4000)
            .map(|_| {
                a.arm(1, 1e-3).unwrap();
                a.fire_on(&d).unwrap().energy_j
            })
            .collect();
        let mean = energies.iter().sum::<f64>() / 4000.0;
        let std = (energies.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / 4000.0).sqrt();
        assert!(
            (mean - 1e-3).abs() < 2e-6 && (std / 1e-3 - 0.03).abs() < 0.002,
            "{mean} {std}"
        );
        let mut b = Laser::new(LaserSettings::default(), 7).unwrap();
        b.arm(1, 1e-3).unwrap();
        assert_eq!(b.fire_on(&d).unwrap().energy_j, energies[0]);
    }

    #[test]
    fn out_of_range_energy_is_refused_with_the_range() {
        let mut laser = Laser::new(LaserSettings::default(), 0).unwrap();
        let e = laser.arm(1, 5e-3).unwrap_err();
        assert_eq!(e.field, "energy_j");
        assert!(e.to_string().contains("[8e-5, 1.66e-3] J"), "{e}");
        assert!(!laser.is_armed());
        let e = Laser::new(
            LaserSettings {
                wavelength_m: 1064e-9,
                ..Default::default()
            },
            0,
        )
        .err()
        .unwrap();
        assert_eq!(e.field, "wavelength_m");
    }
}
