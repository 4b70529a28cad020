//! One virtual shot without ROS: laser → absorbed energy → scaled droplet
//! → contact SPH → diagnostics. Pure computation: the caller supplies
//! progress reporting and writes the files.
//!
//! Mapping (seed, "Similarity in droplet expansion"): the absorbed specific
//! energy per droplet mass of the experimental droplet (radius R_exp),
//! E = A·3 I_L τ/(4 ρ R_exp), is deposited per total mass in a small
//! simulated droplet (R_sim); lengths and times scale with R, velocities
//! and pressures do not (t_exp = t_sim R_exp/R_sim). The heating depth is
//! kept at δR (widened to 2 dx on the lattice), as the seed does.

use crate::physics::diagnostics::{
    self, AxialProfile, Cavitation, LitSkin, RimAzimuthal, ShellProbe, ShellVelocities, SliceMap,
    Spall,
};
use crate::physics::droplet::{DropletSpec, Heating, Symmetry};
use crate::physics::eos::{GruneisenModel, MieGruneisen};
use crate::physics::fracture::TensileStrength;
use crate::physics::fresnel::Metal;
use crate::physics::heating::{AngularAbsorption, specific_energy_of_field};
use crate::physics::laser::{
    W_CM2, absorbed_specific_energy, intensity_for_specific_energy, intensity_w_m2,
};
use crate::physics::materials::tin;
use crate::physics::{Simulation, SolverError};
use glam::DVec3;
use serde::Serialize;

/// Resolution levels: lattice particles per droplet radius.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// R/dx = 12 (~1.8e3 particles in the quarter droplet; seconds).
    Preview,
    /// R/dx = 20 (~8.4e3 particles; about a minute).
    Standard,
    /// R/dx = 32 (~3.4e4 particles; several minutes).
    Fine,
    /// R/dx = 48 (~1.2e5 particles; tens of minutes on 2 cores): for
    /// convergence studies, not for the rig's shot rate.
    Extra,
}

impl Fidelity {
    /// Particles per radius.
    pub fn particles_per_radius(self) -> f64 {
        match self {
            Fidelity::Preview => 12.0,
            Fidelity::Standard => 20.0,
            Fidelity::Fine => 32.0,
            Fidelity::Extra => 48.0,
        }
    }
}

/// How the pulse is given.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LaserInput {
    /// Pulse energy on target E_L (J).
    EnergyJ(f64),
    /// Peak intensity I_L (W/cm²).
    IntensityWCm2(f64),
    /// The skin heating amplitude E_in0 (J/kg) at the requested δR on the
    /// simulated droplet, as the seed specifies its runs; the equivalent
    /// intensity follows by similarity.
    SkinAmplitudeJKg(f64),
}

/// The laser's energy range (J): 0.08–1.66 mJ (seed, "Experimental setup").
pub const LASER_ENERGY_RANGE_J: (f64, f64) = (0.08e-3, 1.66e-3);

/// Everything that defines a shot.
#[derive(Clone, Debug, Serialize)]
pub struct ShotSpec {
    /// The pulse.
    pub laser: LaserInput,
    /// Pulse duration τ (s), 800 fs.
    pub pulse_duration_s: f64,
    /// Focal FWHM diameter D_L (m), 60 µm.
    pub focal_diameter_m: f64,
    /// Absorption A, 0.125 (seed's estimate E_sim/E_exp).
    pub absorption: f64,
    /// Experimental droplet diameter (m), 49 µm.
    pub droplet_diameter_m: f64,
    /// Simulated droplet radius (m), 1 µm (the seed's D = 2 µm).
    pub sim_radius_m: f64,
    /// Resolution.
    pub fidelity: Fidelity,
    /// Requested skin depth δR (m), 70 nm; with `heating_depth` computed,
    /// replaced by the 2T model's δR before the shot runs.
    pub heating_depth_m: f64,
    /// Where δR comes from: `heating_depth_m` as given, or the 2T model
    /// ([`HeatingDepth`]).
    pub heating_depth: HeatingDepth,
    /// Run until t* = c0 t / R.
    pub end_t_star: f64,
    /// Profiles and slices at these t*.
    pub profile_t_star: Vec<f64>,
    /// Simulated part of the sphere.
    pub symmetry: Symmetry,
    /// Accept pulse energies outside the laser's 0.08–1.66 mJ.
    pub allow_out_of_range: bool,
    /// The pulse's polarisation: how the absorbed fluence varies over the
    /// lit hemisphere at the same total absorbed energy.
    pub polarization: Polarization,
    /// Replica index k, 0–1000 (0: the shot itself). Replica k runs with
    /// the CFL number scaled by 1 + k·[`REPLICA_CFL_STEP`]: no change of
    /// accuracy (the shell velocities show no trend with the CFL number
    /// from 0.15 to 0.31), but a different sequence of time steps, and the
    /// pairs' breaking is sensitive to it: the rear velocity of the preview
    /// shot ranges over 21–44 m/s for CFL numbers within 0.297–0.303 (22.4
    /// at 0.29999, 33.6 at 0.3; README "Validation"). Replicas sample that
    /// spread (`shot --replicas`).
    pub replica: u32,
    /// At which droplet's strain rates the tensile strength is read.
    pub strength_scale: StrengthScale,
}

/// At which droplet's strain rates the rate-dependent tensile strength
/// σ(ε̇) is read (scene `strength_scale:`, `shot --strength-scale`).
///
/// The similarity map scales lengths and times with R and keeps velocities
/// and pressures, so the simulated droplet's strain rates are R_exp/R_sim
/// (24.5 for the seed's D = 2 µm standing for 49 µm) times the
/// experimental droplet's. σ(ε̇) does not scale: read at the simulated
/// rates it is the strength of a 2 µm droplet, 2.6 times that of the
/// 49 µm one at 2.45e9 1/s (2.32 against 0.88 GPa with the default fit).
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize, clap::ValueEnum,
)]
#[serde(rename_all = "snake_case")]
pub enum StrengthScale {
    /// σ(ε̇_sim): the simulated droplet's own rates, as the seed's runs.
    #[default]
    Simulated,
    /// σ(ε̇_sim · R_sim/R_exp): the experimental droplet's rates.
    Experimental,
}

impl StrengthScale {
    /// The tensile strength law of a shot simulating radius `r_sim` for an
    /// experimental droplet of radius `r_exp`.
    pub fn strength(self, r_sim: f64, r_exp: f64) -> TensileStrength {
        match self {
            StrengthScale::Simulated => TensileStrength::default(),
            StrengthScale::Experimental => TensileStrength::default().at_rate_scale(r_sim / r_exp),
        }
    }
}

/// The relative CFL change per replica index ([`ShotSpec::replica`]).
pub const REPLICA_CFL_STEP: f64 = 1e-4;

/// The largest replica index ([`ShotSpec::replica`]; CFL × 1.1 at most).
pub const MAX_REPLICA: u32 = 1000;

/// The laser's polarisation (scene `polarization:`, `shot --polarization`,
/// the laser node's `polarization` parameter). The total absorbed energy
/// stays the seed's A·I_L·τ calibration; the polarisation only
/// redistributes it over the lit hemisphere ([`AngularAbsorption`], Fresnel
/// absorptance of liquid tin at 800 nm). Written as text: `ignored`,
/// `circular`, `linear:<deg>`.
///
/// The droplet is symmetric about the laser axis, so a shot with E at α
/// is the shot with E along y turned by α about x: [`run_shot`] simulates E
/// along y (in the quarter droplet, whose mirror planes it keeps) and turns
/// the end state by α.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Polarization {
    /// The seed's cos θ deposition ("if one ignores light polarization").
    #[default]
    Ignored,
    /// Linear, the E field at `e_field_angle_deg` from +y towards +z
    /// (laser along +x).
    Linear {
        /// Angle of E from +y (degrees, [0, 180)).
        e_field_angle_deg: f64,
    },
    /// Circular: axially symmetric, (A_p + A_s)/2.
    Circular,
}

impl Polarization {
    /// The heating's angular factor, E along y for a linear polarisation
    /// (the simulated frame; the shot turns the result by the E angle).
    pub fn simulated_absorption(self) -> AngularAbsorption {
        let metal = Metal::liquid_tin_800nm();
        match self {
            Polarization::Linear { .. } => AngularAbsorption::Linear {
                metal,
                e_field: DVec3::Y,
            },
            Polarization::Circular => AngularAbsorption::Circular { metal },
            Polarization::Ignored => AngularAbsorption::Cosine,
        }
    }

    /// The angle α (rad) that turns the simulated frame (E along y) into
    /// the real one; 0 unless linear.
    pub fn frame_rotation_rad(self) -> f64 {
        match self {
            Polarization::Linear { e_field_angle_deg } => e_field_angle_deg.to_radians(),
            _ => 0.0,
        }
    }
}

impl std::str::FromStr for Polarization {
    type Err = String;
    /// `ignored`, `circular`, `linear` (E along +y) or `linear:<deg>`.
    fn from_str(s: &str) -> Result<Self, String> {
        let bad = || {
            format!(
                "polarization: `{s}` is not one of `ignored`, `circular`, `linear`, `linear:<deg>` (E-field angle from +y in [0, 180))"
            )
        };
        match s.trim() {
            "ignored" => Ok(Polarization::Ignored),
            "circular" => Ok(Polarization::Circular),
            "linear" => Ok(Polarization::Linear {
                e_field_angle_deg: 0.0,
            }),
            t => {
                let deg: f64 = t
                    .strip_prefix("linear:")
                    .ok_or_else(bad)?
                    .trim()
                    .parse()
                    .map_err(|_| bad())?;
                if !(0.0..180.0).contains(&deg) {
                    return Err(format!(
                        "polarization: the E-field angle must be in [0, 180) degrees (got {deg})"
                    ));
                }
                Ok(Polarization::Linear {
                    e_field_angle_deg: deg,
                })
            }
        }
    }
}

impl std::fmt::Display for Polarization {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Polarization::Ignored => write!(f, "ignored"),
            Polarization::Circular => write!(f, "circular"),
            Polarization::Linear { e_field_angle_deg } => write!(f, "linear:{e_field_angle_deg}"),
        }
    }
}

impl Serialize for Polarization {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> serde::Deserialize<'de> for Polarization {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

impl Default for ShotSpec {
    /// The seed's high-intensity setting: 1.66 mJ (7.3e13 W/cm²) on a 49 µm
    /// droplet, simulated as the seed's D = 2 µm droplet.
    fn default() -> Self {
        ShotSpec {
            laser: LaserInput::EnergyJ(1.66e-3),
            pulse_duration_s: 800e-15,
            focal_diameter_m: 60e-6,
            absorption: 0.125,
            droplet_diameter_m: 49e-6,
            sim_radius_m: 1e-6,
            fidelity: Fidelity::Standard,
            heating_depth_m: 70e-9,
            heating_depth: HeatingDepth::Given,
            end_t_star: 5.0,
            profile_t_star: vec![0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0],
            symmetry: Symmetry::Quarter,
            allow_out_of_range: false,
            polarization: Polarization::Ignored,
            replica: 0,
            strength_scale: StrengthScale::Simulated,
        }
    }
}

/// How a shot gets its heating depth δR (scene `heating_depth:`, `shot
/// --heating-depth`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HeatingDepth {
    /// `heating_depth_m` as given (the seed's fixed 70 nm by default).
    #[default]
    Given,
    /// δR(F_abs) from the cached 2T table
    /// (`physics::two_temp::table`), F_abs the fluence the laser absorbs at
    /// the droplet's pole.
    Computed,
    /// δR(F_abs) from a fresh 2T run (`physics::two_temp::run`).
    ComputedFresh,
}

/// A heating-depth request as a scene or the command line gives it: a
/// number (m), `computed` (the cached 2T table) or `computed_fresh` (also
/// `fresh`: a new 2T run). Parsed from text or YAML (number or word).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
#[serde(try_from = "HeatingDepthYaml")]
pub struct HeatingDepthRequest {
    /// The setting.
    pub setting: HeatingDepth,
    /// The depth when given (m).
    pub depth_m: f64,
}

impl Default for HeatingDepthRequest {
    /// The seed's fixed 70 nm.
    fn default() -> Self {
        HeatingDepthRequest {
            setting: HeatingDepth::Given,
            depth_m: 70e-9,
        }
    }
}

impl std::str::FromStr for HeatingDepthRequest {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let setting = match s.trim() {
            "computed" => HeatingDepth::Computed,
            "computed_fresh" | "fresh" => HeatingDepth::ComputedFresh,
            t => {
                let d: f64 = t.parse().map_err(|_| {
                    format!("heating_depth: `{t}` is neither a depth in m (e.g. 7e-8) nor `computed` / `computed_fresh`")
                })?;
                if !(d > 0.0 && d < 1e-5) {
                    return Err(format!("heating_depth: must be in (0, 1e-5) m (got {d:e})"));
                }
                return Ok(HeatingDepthRequest {
                    setting: HeatingDepth::Given,
                    depth_m: d,
                });
            }
        };
        Ok(HeatingDepthRequest {
            setting,
            ..Default::default()
        })
    }
}

/// YAML form of [`HeatingDepthRequest`]: a number or a word.
#[derive(serde::Deserialize)]
#[serde(untagged)]
enum HeatingDepthYaml {
    Number(f64),
    Word(String),
}

impl TryFrom<HeatingDepthYaml> for HeatingDepthRequest {
    type Error = String;
    fn try_from(v: HeatingDepthYaml) -> Result<Self, String> {
        match v {
            HeatingDepthYaml::Number(d) => d.to_string().parse(),
            HeatingDepthYaml::Word(w) => w.parse(),
        }
    }
}

impl HeatingDepthRequest {
    /// Put the request into a shot specification.
    pub fn apply(self, spec: ShotSpec) -> ShotSpec {
        ShotSpec {
            heating_depth: self.setting,
            heating_depth_m: self.depth_m,
            ..spec
        }
    }
}

/// The heating depth a shot used and where it came from (`shot.json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct HeatingDepthOrigin {
    /// The setting.
    pub setting: HeatingDepth,
    /// Absorbed fluence at the pole, F_abs = A·I_L·τ_L (J/m²).
    pub absorbed_fluence_j_m2: f64,
    /// δR used (m), before the lattice widening.
    pub depth_m: f64,
    /// `given`, `table` (with the table's fluence range) or `two_temp_run`.
    pub source: String,
}

/// The absorbed fluence at the droplet's pole, F_abs = A·I_L·τ_L (J/m²):
/// the fluence behind the seed's E = A·3I_Lτ_L/(4ρR) (the absorbed energy
/// A·I_L·τ_L·πR² over the droplet mass), I_L = 4E/(τπD²) the seed's peak
/// intensity.
pub fn absorbed_fluence_j_m2(intensity_w_m2: f64, duration_s: f64, absorption: f64) -> f64 {
    absorption * intensity_w_m2 * duration_s
}

/// Resolve `spec.heating_depth` at the fluence of intensity `intensity_w_m2`
/// (W/m²): the depth to use and its origin.
pub fn resolve_heating_depth(
    spec: &ShotSpec,
    intensity_w_m2: f64,
) -> Result<(f64, HeatingDepthOrigin), ShotError> {
    use crate::physics::two_temp::{TwoTempParams, run, table::DepthTable};
    let f = absorbed_fluence_j_m2(intensity_w_m2, spec.pulse_duration_s, spec.absorption);
    let fail = |e: crate::physics::two_temp::TwoTempError| {
        input(
            "heating_depth",
            format!("computed from the absorbed fluence A*I_L*tau_L = {f:.4e} J/m^2: {e}"),
        )
    };
    let (depth, source) = match spec.heating_depth {
        HeatingDepth::Given => (spec.heating_depth_m, "given".to_string()),
        HeatingDepth::Computed => {
            let t = DepthTable::cached();
            let (lo, hi) = t.range();
            (
                t.depth_at(f).map_err(fail)?,
                format!("table [{lo:e}, {hi:e}] J/m^2"),
            )
        }
        HeatingDepth::ComputedFresh => {
            let p = TwoTempParams {
                fluence_j_m2: f,
                pulse_duration_s: spec.pulse_duration_s,
                ..Default::default()
            };
            (
                run(&p).map_err(fail)?.heating_depth_m,
                "two_temp_run".to_string(),
            )
        }
    };
    if spec.heating_depth != HeatingDepth::Given
        && matches!(spec.laser, LaserInput::SkinAmplitudeJKg(_))
    {
        return Err(input(
            "heating_depth",
            "a computed depth needs the pulse as an energy or an intensity, not a skin amplitude (which depends on the depth)".into(),
        ));
    }
    Ok((
        depth,
        HeatingDepthOrigin {
            setting: spec.heating_depth,
            absorbed_fluence_j_m2: f,
            depth_m: depth,
            source,
        },
    ))
}

/// A shot that cannot run: the field and the allowed range, or the solver's
/// diagnostic.
#[derive(Debug, thiserror::Error)]
pub enum ShotError {
    /// Bad input.
    #[error("shot `{field}`: {message}")]
    Input {
        /// Field name.
        field: &'static str,
        /// What is allowed.
        message: String,
    },
    /// The solver stopped.
    #[error("the solver stopped at t* = {t_star:.3}: {diagnostic}")]
    Solver {
        /// Reduced time of the failure.
        t_star: f64,
        /// The diagnostic (in the message, so not also an error source:
        /// printed once).
        diagnostic: SolverError,
    },
}

fn input(field: &'static str, message: String) -> ShotError {
    ShotError::Input { field, message }
}

/// Ablation criterion: a particle leaves the simulation when its specific
/// internal energy exceeds `ABLATION_ENERGY_J_KG`, it lies outside the
/// initial radius and it moves away from the centre. 3.0e6 J/kg is the
/// energy to heat tin from 505 K to its boiling point (2875 K) at
/// Cv = 227 J/(kg K) plus its heat of vaporisation (2.49e6 J/kg, 296 kJ/mol).
pub const ABLATION_ENERGY_J_KG: f64 = 227.0 * (2875.0 - 505.0) + 2.49e6;

/// The result of a shot (`shot.json`).
#[derive(Clone, Debug, Serialize)]
pub struct ShotResult {
    /// The specification.
    pub spec: ShotSpec,
    /// Pulse energy (J).
    pub energy_j: f64,
    /// Peak intensity I_L (W/cm²).
    pub intensity_w_cm2: f64,
    /// Absorbed specific energy per droplet mass, A·3Iτ/(4ρR_exp) (J/kg).
    pub absorbed_specific_energy_j_kg: f64,
    /// E_in0 that deposits it in the simulated particles (J/kg).
    pub e_in0_j_kg: f64,
    /// Peak initial pressure (Pa).
    pub initial_peak_pressure_pa: f64,
    /// Requested and used heating depth (m).
    pub heating_depth_requested_m: f64,
    /// Heating depth used on the lattice (m).
    pub heating_depth_used_m: f64,
    /// Where the requested depth came from.
    pub heating_depth_origin: HeatingDepthOrigin,
    /// Simulated radius (m).
    pub sim_radius_m: f64,
    /// Lattice spacing (m).
    pub spacing_m: f64,
    /// Particles at the start.
    pub particles: usize,
    /// Solver steps.
    pub steps: u64,
    /// Simulated time (s) and its experimental equivalent (s).
    pub t_end_s: f64,
    /// t_end scaled to the experimental droplet (s).
    pub t_end_experiment_s: f64,
    /// Front-shell transverse expansion velocity at the end (m/s).
    pub front_transverse_m_s: f64,
    /// Rear-shell longitudinal expansion velocity at the end (m/s).
    pub rear_longitudinal_m_s: f64,
    /// The front rim's transverse expansion along and across the E field
    /// (along and across +y without a linear polarisation) at the end.
    pub front_azimuthal: RimAzimuthal,
    /// The rear rim's (just behind the equator,
    /// [`ShellProbe::in_rear_rim`]) at the end: under linear polarisation
    /// the opposite sign to the front rim's (README "Polarisation").
    pub rear_azimuthal: RimAzimuthal,
    /// Both velocities changed by less than 5 % over the last profile interval.
    pub velocities_converged: bool,
    /// Shell velocities at each profile time.
    pub shell_history: Vec<ShellVelocities>,
    /// Cavitation at the end.
    pub cavitation: Cavitation,
    /// Spall at the end.
    pub spall: Spall,
    /// Ablated mass fraction and energy (J, in the simulated droplet).
    pub ablated_mass_fraction: f64,
    /// Ablated total energy Σ m (e + v²/2) (J).
    pub ablated_energy_j: f64,
    /// The heated skin of the lit hemisphere (initial x < 0, depth < δR)
    /// still simulated at the end: its mass fraction of the droplet and its
    /// mass-weighted mean radial speed. It spalls and flies off (the seed's
    /// "skin layer ablation", which it neglects); the front shell
    /// velocities are read under it ([`ShellProbe::in_front_rim`]).
    pub lit_skin: LitSkin,
    /// Axial profiles at the profile times.
    pub profiles: Vec<AxialProfile>,
    /// Particle positions at the end, mirrored to the whole droplet and
    /// scaled to the experimental droplet (m, droplet centre at the origin,
    /// laser along +x), with each particle's scaled radius (m).
    #[serde(skip)]
    pub final_state: Vec<(DVec3, f64)>,
    /// Pressure of each entry of `final_state` (Pa).
    #[serde(skip)]
    pub final_pressure_pa: Vec<f64>,
    /// Pressure slices through the axis at the profile times.
    #[serde(skip)]
    pub slices: Vec<SliceMap>,
    /// Relative total-energy drift, including the ablated energy.
    pub energy_drift_rel: f64,
}

impl ShotSpec {
    /// Pulse energy and intensity (W/m²) after checking the laser's range.
    fn laser(&self) -> Result<(f64, f64), ShotError> {
        let area =
            self.pulse_duration_s * std::f64::consts::PI * self.focal_diameter_m.powi(2) / 4.0;
        let (e, i) = match self.laser {
            LaserInput::EnergyJ(e) => (
                e,
                intensity_w_m2(e, self.pulse_duration_s, self.focal_diameter_m),
            ),
            LaserInput::IntensityWCm2(i) => (i * W_CM2 * area, i * W_CM2),
            LaserInput::SkinAmplitudeJKg(a) => {
                let per_mass = specific_energy_of_field(a, self.heating_depth_m, self.sim_radius_m);
                let i = intensity_for_specific_energy(
                    per_mass,
                    self.pulse_duration_s,
                    self.absorption,
                    tin::LIQUID_DENSITY_KG_M3,
                    0.5 * self.droplet_diameter_m,
                );
                (i * area, i)
            }
        };
        let (lo, hi) = LASER_ENERGY_RANGE_J;
        if !(e > 0.0 && e.is_finite()) {
            return Err(input(
                "energy_j",
                format!("must be a finite number > 0 J (got {e})"),
            ));
        }
        if !self.allow_out_of_range && !(lo..=hi).contains(&e) {
            return Err(input(
                "energy_j",
                format!(
                    "{e:e} J is outside the laser's range [{lo:e}, {hi:e}] J (intensity {:.3e} W/cm^2); pass --allow-out-of-range to run it anyway",
                    i / W_CM2
                ),
            ));
        }
        Ok((e, i))
    }

    fn validate(&self) -> Result<(), ShotError> {
        let a = self.absorption;
        if !(a > 0.0 && a <= 1.0) {
            return Err(input("absorption", format!("must be in (0, 1] (got {a})")));
        }
        let d = self.droplet_diameter_m;
        if !(d > 1e-6 && d <= 1e-3) {
            return Err(input(
                "droplet_diameter_m",
                format!("must be in (1e-6, 1e-3] m (got {d})"),
            ));
        }
        let r = self.sim_radius_m;
        if !(r > 0.0 && r <= d / 2.0) {
            return Err(input(
                "sim_radius_m",
                format!("must be in (0, D/2 = {:e}] m (got {r})", d / 2.0),
            ));
        }
        if let Polarization::Linear {
            e_field_angle_deg: deg,
        } = self.polarization
            && !(0.0..180.0).contains(&deg)
        {
            return Err(input(
                "polarization",
                format!("the E-field angle must be in [0, 180) degrees (got {deg})"),
            ));
        }
        if !(self.end_t_star > 0.0 && self.end_t_star <= 50.0) {
            return Err(input(
                "end_t_star",
                format!("must be in (0, 50] (got {})", self.end_t_star),
            ));
        }
        if self.replica > MAX_REPLICA {
            return Err(input(
                "replica",
                format!("must be in [0, {MAX_REPLICA}] (got {})", self.replica),
            ));
        }
        Ok(())
    }
}

/// Run a shot. `progress(fraction)` is called as simulated time advances.
/// The state of a running shot, shown to a [`ShotObserver`]: the
/// simulated (scaled) droplet and what is needed to read it.
pub struct ShotSnapshot<'a> {
    /// t* = c0 t / R.
    pub t_star: f64,
    /// The real droplet's time since the pulse (s).
    pub time_experiment_s: f64,
    /// The simulation.
    pub sim: &'a Simulation,
    /// Initial positions of the particles still simulated (m).
    pub initial: &'a [DVec3],
    /// Reference sound speed c0 (m/s).
    pub c0_m_s: f64,
    /// Experimental over simulated length (R_exp / R).
    pub scale: f64,
    /// Quarter or full sphere.
    pub symmetry: Symmetry,
    /// Where the shell velocities are read: the simulated radius R
    /// (`probe.radius_m`), the lattice spacing (`probe.spacing_m`) and the δR used.
    pub probe: ShellProbe,
    /// Total energy at the start (J).
    pub initial_energy_j: f64,
    /// Energy carried away by ablated particles so far (J).
    pub ablated_energy_j: f64,
}

/// Watches a shot: progress, and on request the state after a step. The
/// solver does not know who watches; an observer that never asks for
/// snapshots costs one call per step.
pub trait ShotObserver {
    /// Fraction of the shot's simulated time done.
    fn progress(&mut self, _fraction: f64) {}
    /// Whether to be shown the state at `t_star` (asked after each step).
    fn wants_snapshot(&mut self, _t_star: f64) -> bool {
        false
    }
    /// The state, when asked for.
    fn snapshot(&mut self, _s: &ShotSnapshot) {}
}

/// A progress callback is an observer.
impl<F: FnMut(f64)> ShotObserver for F {
    fn progress(&mut self, fraction: f64) {
        self(fraction)
    }
}

/// The spall diagnostics at the end of a shot whose last shell velocities
/// are `last`: the cracked cap and the cap that drives the rear shell.
fn spall_of(
    sim: &Simulation,
    initial: &[DVec3],
    probe: &ShellProbe,
    last: &diagnostics::ShellVelocities,
) -> diagnostics::Spall {
    let spall = diagnostics::spall(sim, initial, probe.radius_m);
    let drive = || {
        diagnostics::half_width_at_half_excess(
            &diagnostics::rear_radial_profile(sim, initial, probe),
            last.front_transverse_m_s,
            last.rear_longitudinal_m_s,
        )
    };
    diagnostics::Spall {
        drive_half_angle_rad: spall.detected.then(drive).flatten(),
        ..spall
    }
}

/// Run a shot, reporting to `observer`.
pub fn run_shot(spec: &ShotSpec, observer: &mut dyn ShotObserver) -> Result<ShotResult, ShotError> {
    spec.validate()?;
    let (energy_j, intensity) = spec.laser()?;
    let (depth, heating_depth_origin) = resolve_heating_depth(spec, intensity)?;
    let spec = &ShotSpec {
        heating_depth_m: depth,
        ..spec.clone()
    };
    let r_exp = 0.5 * spec.droplet_diameter_m;
    let absorbed = absorbed_specific_energy(
        intensity,
        spec.pulse_duration_s,
        spec.absorption,
        tin::LIQUID_DENSITY_KG_M3,
        r_exp,
    );
    let r = spec.sim_radius_m;
    let dx = r / spec.fidelity.particles_per_radius();
    // Γ = const: the seed's P = P_r + Γρ(e − e_r) with Table I's Γ, and the
    // form whose thermal pressure falls with density in the expanding hot layer.
    let eos = MieGruneisen {
        gruneisen_model: GruneisenModel::GammaConstant,
        ..MieGruneisen::tin()
    };
    let droplet = DropletSpec {
        radius_m: r,
        spacing_m: dx,
        heating_depth_m: spec.heating_depth_m,
        heating: Heating::PerTotalMass(absorbed),
        symmetry: spec.symmetry,
        fracture: Some(spec.strength_scale.strength(r, r_exp)),
        eos,
        absorption: spec.polarization.simulated_absorption(),
    }
    .build()
    .map_err(|e| input(e.field, e.message))?;
    let n0 = droplet.particles.len();
    let total_mass: f64 = droplet.particles.mass.iter().sum();
    let mut initial: Vec<DVec3> = droplet.particles.position.clone();
    let heating = droplet.heating;
    let probe = ShellProbe {
        radius_m: r,
        spacing_m: dx,
        skin_depth_m: heating.depth_m,
    };
    let mut config = droplet.config;
    config.cfl *= 1.0 + REPLICA_CFL_STEP * spec.replica as f64;
    let mut sim = Simulation::new(config, droplet.particles).map_err(|s| ShotError::Solver {
        t_star: 0.0,
        diagnostic: s,
    })?;
    let initial_peak_pressure_pa = sim.pressures().iter().cloned().fold(f64::MIN, f64::max);
    let e0 = sim.totals().energy;
    let c0 = eos.c0;
    let t_of = |t_star: f64| t_star * r / c0;
    let mut times: Vec<f64> = spec
        .profile_t_star
        .iter()
        .cloned()
        .filter(|t| *t <= spec.end_t_star)
        .collect();
    times.push(spec.end_t_star);
    times.sort_by(f64::total_cmp);
    times.dedup();
    let (mut profiles, mut slices, mut history) = (Vec::new(), Vec::new(), Vec::new());
    let (mut ablated_mass, mut ablated_energy) = (0.0, 0.0);
    for &t_star in &times {
        let target = t_of(t_star);
        while sim.time_s < target {
            sim.step(target - sim.time_s)
                .map_err(|s| ShotError::Solver {
                    t_star: c0 * sim.time_s / r,
                    diagnostic: s,
                })?;
            if sim.steps % 10 == 0 {
                let (m, e) = ablate(&mut sim, &mut initial, r);
                ablated_mass += m;
                ablated_energy += e;
            }
            observer.progress((sim.time_s / t_of(spec.end_t_star)).min(1.0));
            let t_star_now = c0 * sim.time_s / r;
            if observer.wants_snapshot(t_star_now) {
                observer.snapshot(&ShotSnapshot {
                    t_star: t_star_now,
                    time_experiment_s: sim.time_s * r_exp / r,
                    sim: &sim,
                    initial: &initial,
                    c0_m_s: c0,
                    scale: r_exp / r,
                    symmetry: spec.symmetry,
                    probe,
                    initial_energy_j: e0,
                    ablated_energy_j: ablated_energy,
                });
            }
        }
        profiles.push(diagnostics::axial_profile(
            &sim,
            r,
            (0.15 * r).max(1.5 * dx),
            10,
            c0,
        ));
        slices.push(diagnostics::slice_map(&sim, r, 1.5 * dx, 20, c0));
        history.push(diagnostics::shell_velocities(&sim, &initial, &probe, c0));
    }
    let last = *history.last().expect("at least the end time");
    let converged = history.len() >= 2 && {
        let prev = history[history.len() - 2];
        let rel = |a: f64, b: f64| (a - b).abs() / a.abs().max(b.abs()).max(1.0);
        rel(last.front_transverse_m_s, prev.front_transverse_m_s) < 0.05
            && rel(last.rear_longitudinal_m_s, prev.rear_longitudinal_m_s) < 0.05
    };
    let e_end = sim.totals().energy + ablated_energy;
    Ok(ShotResult {
        spec: spec.clone(),
        energy_j,
        intensity_w_cm2: intensity / W_CM2,
        absorbed_specific_energy_j_kg: absorbed,
        e_in0_j_kg: heating.amplitude_j_kg,
        initial_peak_pressure_pa,
        heating_depth_requested_m: spec.heating_depth_m,
        heating_depth_used_m: heating.depth_m,
        heating_depth_origin,
        sim_radius_m: r,
        spacing_m: dx,
        particles: n0,
        steps: sim.steps,
        t_end_s: sim.time_s,
        t_end_experiment_s: sim.time_s * r_exp / r,
        front_transverse_m_s: last.front_transverse_m_s,
        rear_longitudinal_m_s: last.rear_longitudinal_m_s,
        velocities_converged: converged,
        front_azimuthal: diagnostics::front_azimuthal(&sim, &initial, &probe, DVec3::Y),
        rear_azimuthal: diagnostics::rear_azimuthal(&sim, &initial, &probe, DVec3::Y),
        shell_history: history,
        cavitation: diagnostics::cavitation(&sim, &initial, r),
        spall: spall_of(&sim, &initial, &probe, &last),
        ablated_mass_fraction: ablated_mass / total_mass,
        lit_skin: diagnostics::lit_skin(&sim, &initial, &probe, total_mass),
        ablated_energy_j: ablated_energy,
        profiles,
        final_state: turned_about_x(
            full_droplet_state(&sim, spec.symmetry, r_exp / r),
            spec.polarization.frame_rotation_rad(),
        ),
        final_pressure_pa: mirrored(&sim.pressures(), spec.symmetry),
        slices,
        energy_drift_rel: (e_end - e0).abs() / e0,
    })
}

/// Positions turned by `angle_rad` about the laser axis x (+y towards +z).
fn turned_about_x(mut state: Vec<(DVec3, f64)>, angle_rad: f64) -> Vec<(DVec3, f64)> {
    if angle_rad != 0.0 {
        let (s, c) = angle_rad.sin_cos();
        for (x, _) in &mut state {
            *x = DVec3::new(x.x, c * x.y - s * x.z, s * x.y + c * x.z);
        }
    }
    state
}

/// A per-particle field in the order of [`full_droplet_state`].
fn mirrored(field: &[f64], symmetry: Symmetry) -> Vec<f64> {
    let copies = match symmetry {
        Symmetry::Quarter => 4,
        Symmetry::Full => 1,
    };
    field
        .iter()
        .flat_map(|v| std::iter::repeat_n(*v, copies))
        .collect()
}

/// The end state as the whole droplet at the experimental scale: quarter
/// domains are mirrored across y = 0 and z = 0; each particle carries the
/// radius of a sphere of its volume, (3m/(4πρ))^(1/3).
pub fn full_droplet_state(sim: &Simulation, symmetry: Symmetry, scale: f64) -> Vec<(DVec3, f64)> {
    let p = &sim.particles;
    let signs: &[(f64, f64)] = match symmetry {
        Symmetry::Quarter => &[(1.0, 1.0), (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0)],
        Symmetry::Full => &[(1.0, 1.0)],
    };
    let mut out = Vec::with_capacity(p.len() * signs.len());
    for i in 0..p.len() {
        let radius = (3.0 * p.mass[i] / (4.0 * std::f64::consts::PI * p.density[i])).cbrt() * scale;
        let x = p.position[i] * scale;
        for (sy, sz) in signs {
            out.push((DVec3::new(x.x, sy * x.y, sz * x.z), radius));
        }
    }
    out
}

/// Remove ablated particles (see [`ABLATION_ENERGY_J_KG`]); returns their
/// mass and energy.
fn ablate(sim: &mut Simulation, initial: &mut Vec<DVec3>, radius_m: f64) -> (f64, f64) {
    let p = &sim.particles;
    let keep: Vec<bool> = (0..p.len())
        .map(|i| {
            let x = p.position[i];
            !(p.specific_energy[i] > ABLATION_ENERGY_J_KG
                && x.length() > radius_m
                && p.velocity[i].dot(x) > 0.0)
        })
        .collect();
    if keep.iter().all(|k| *k) {
        return (0.0, 0.0);
    }
    let mut k = 0;
    initial.retain(|_| {
        k += 1;
        keep[k - 1]
    });
    sim.remove_particles(&keep)
}

#[cfg(test)]
mod heating_depth_tests {
    use super::*;
    use crate::physics::two_temp::{TwoTempParams, run, table::DepthTable};

    /// Given, table and fresh depths at F_abs = A I τ = 0.125 × 4e16 W/m² ×
    /// 800 fs = 4000 J/m².
    #[test]
    fn two_temp_heating_depth_resolves_given_table_and_fresh() {
        let i = 4e16;
        let spec = ShotSpec::default();
        let (d, o) = resolve_heating_depth(&spec, i).unwrap();
        assert_eq!((d, o.source.as_str()), (70e-9, "given"));
        assert!((o.absorbed_fluence_j_m2 - 4000.0).abs() < 1e-9);
        let table = DepthTable::cached().depth_at(4000.0).unwrap();
        let spec = ShotSpec {
            heating_depth: HeatingDepth::Computed,
            ..ShotSpec::default()
        };
        assert_eq!(resolve_heating_depth(&spec, i).unwrap().0, table);
        let spec = ShotSpec {
            heating_depth: HeatingDepth::ComputedFresh,
            ..ShotSpec::default()
        };
        let (d, o) = resolve_heating_depth(&spec, i).unwrap();
        let fresh = run(&TwoTempParams {
            fluence_j_m2: 4000.0,
            ..Default::default()
        })
        .unwrap()
        .heating_depth_m;
        assert_eq!((d, o.source.as_str()), (fresh, "two_temp_run"));
        // Above the fits' range: refused, naming the field and the range.
        let e = resolve_heating_depth(&spec, 1e18).unwrap_err().to_string();
        assert!(
            e.contains("heating_depth") && e.contains("(0, 0.8] J/cm^2"),
            "{e}"
        );
        let spec = ShotSpec {
            laser: LaserInput::SkinAmplitudeJKg(1e6),
            heating_depth: HeatingDepth::Computed,
            ..ShotSpec::default()
        };
        assert!(resolve_heating_depth(&spec, i).is_err());
    }

    #[test]
    fn two_temp_heating_depth_request_parses() {
        let p = |s: &str| s.parse::<HeatingDepthRequest>();
        assert_eq!(p("computed").unwrap().setting, HeatingDepth::Computed);
        assert_eq!(p("fresh").unwrap().setting, HeatingDepth::ComputedFresh);
        assert_eq!(p("1.2e-7").unwrap().depth_m, 1.2e-7);
        assert!(p("0").is_err() && p("x").is_err());
    }
}

#[cfg(test)]
mod polarization_tests {
    use super::*;

    /// Text and YAML forms; bad words and angles are refused by name.
    #[test]
    fn polarization_parses_and_refuses_bad_input() {
        assert_eq!("ignored".parse(), Ok(Polarization::Ignored));
        assert_eq!("circular".parse(), Ok(Polarization::Circular));
        assert_eq!(
            "linear".parse(),
            Ok(Polarization::Linear {
                e_field_angle_deg: 0.0
            })
        );
        assert_eq!(
            "linear:90".parse(),
            Ok(Polarization::Linear {
                e_field_angle_deg: 90.0
            })
        );
        for bad in [
            "elliptic",
            "linear:",
            "linear:abc",
            "linear:180",
            "linear:-5",
        ] {
            let e = bad.parse::<Polarization>().unwrap_err();
            assert!(e.starts_with("polarization:"), "{bad}: {e}");
        }
        let y: Polarization = serde_norway::from_str("linear:90").unwrap();
        assert!((y.frame_rotation_rad() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(Polarization::Circular.frame_rotation_rad(), 0.0);
    }

    /// Any E angle in [0, 180) runs (simulated along y, then turned); an
    /// angle outside it is refused by name; the text form reads back.
    #[test]
    fn any_e_angle_runs_and_the_droplet_refuses_a_skewed_quarter() {
        let spec = |deg: f64| ShotSpec {
            polarization: Polarization::Linear {
                e_field_angle_deg: deg,
            },
            ..ShotSpec::default()
        };
        for deg in [0.0, 45.0, 90.0, 179.0] {
            assert!(spec(deg).validate().is_ok(), "{deg}");
            let p = spec(deg).polarization;
            assert_eq!(p.to_string().parse(), Ok(p));
            assert!((p.frame_rotation_rad() - deg.to_radians()).abs() < 1e-15);
            assert_eq!(
                p.simulated_absorption(),
                AngularAbsorption::Linear {
                    metal: Metal::liquid_tin_800nm(),
                    e_field: DVec3::Y
                }
            );
        }
        for deg in [-1.0, 180.0, f64::NAN] {
            let e = spec(deg).validate().unwrap_err();
            assert!(
                matches!(
                    e,
                    ShotError::Input {
                        field: "polarization",
                        ..
                    }
                ),
                "{deg}: {e}"
            );
        }
        // The droplet itself refuses a skewed E field in the quarter domain.
        let d = DropletSpec {
            radius_m: 1e-6,
            spacing_m: 1e-7,
            heating_depth_m: 70e-9,
            heating: Heating::PerTotalMass(3e5),
            symmetry: Symmetry::Quarter,
            fracture: None,
            eos: MieGruneisen::tin(),
            absorption: AngularAbsorption::Linear {
                metal: Metal::liquid_tin_800nm(),
                e_field: DVec3::new(0.0, 1.0, 1.0).normalize(),
            },
        };
        assert_eq!(d.validate().unwrap_err().field, "absorption");
    }
}

#[cfg(test)]
mod fidelity_tests {
    use super::*;
    use clap::ValueEnum;

    /// The levels are R/dx = 12, 20, 32 and 48 as documented, and the
    /// names the CLI and a launch file use parse to them.
    #[test]
    fn fidelity_levels_refine_in_order_and_parse_by_name() {
        let r: Vec<f64> = Fidelity::value_variants()
            .iter()
            .map(|f| f.particles_per_radius())
            .collect();
        assert_eq!(r, vec![12.0, 20.0, 32.0, 48.0]);
        for (name, want) in [("fine", Fidelity::Fine), ("extra", Fidelity::Extra)] {
            assert_eq!(Fidelity::from_str(name, false), Ok(want));
            let yaml: Fidelity = serde_json::from_str(&format!("\"{name}\"")).unwrap();
            assert_eq!(yaml, want);
        }
        assert!(Fidelity::from_str("ultra", false).is_err());
    }
}

#[cfg(test)]
mod strength_scale_tests {
    use super::*;

    /// Read at the experimental droplet's rates, the 1 µm droplet standing
    /// for a 24.5 µm one has at 2.45e9 1/s the default fit's strength at
    /// 1e8 1/s (0.877 GPa, PHYSICS.md §3 table); read at its own rates it
    /// keeps the fit (2.32 GPa). Both names parse as a launch file and the
    /// CLI write them.
    #[test]
    fn the_experimental_scale_reads_the_strength_at_the_slower_rate() {
        let (r_sim, r_exp) = (1e-6, 24.5e-6);
        let fit = TensileStrength::default();
        let exp = StrengthScale::Experimental.strength(r_sim, r_exp);
        let sim = StrengthScale::Simulated.strength(r_sim, r_exp);
        assert!(
            (exp.at(2.45e9) / 1e9 - 0.877).abs() < 2e-3,
            "{}",
            exp.at(2.45e9)
        );
        assert_eq!(sim.at(2.45e9), fit.at(2.45e9));
        assert!((sim.at(2.45e9) / 1e9 - 2.32).abs() < 0.01);
        assert_eq!(StrengthScale::default(), ShotSpec::default().strength_scale);
        for (name, want) in [
            ("simulated", StrengthScale::Simulated),
            ("experimental", StrengthScale::Experimental),
        ] {
            let yaml: StrengthScale = serde_json::from_str(&format!("\"{name}\"")).unwrap();
            assert_eq!(yaml, want);
            assert_eq!(
                <StrengthScale as clap::ValueEnum>::from_str(name, false),
                Ok(want)
            );
        }
        assert!(serde_json::from_str::<StrengthScale>("\"real\"").is_err());
    }
}
