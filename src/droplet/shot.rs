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

use super::ablation::ablate;
pub use super::heating_depth::{
    HeatingDepth, HeatingDepthOrigin, HeatingDepthRequest, absorbed_fluence_j_m2,
};
use super::similarity::{full_droplet_state, mirrored, turned_about_x};
use crate::choice::Choice;
use crate::droplet::diagnostics::{
    self, AxialProfile, Cavitation, LitSkin, RimAzimuthal, ShellProbe, ShellVelocities, SliceMap,
    Spall,
};
use crate::droplet::setup::{DropletSpec, Heating, Symmetry};
use crate::field_error::FieldError;
use crate::laser::heating::specific_energy_of_field;
pub use crate::laser::polarization::Polarization;
use crate::laser::pulse::{
    W_CM2, absorbed_specific_energy, intensity_for_specific_energy, intensity_w_m2,
};
use crate::materials::eos::{GruneisenModel, MieGruneisen};
use crate::materials::tin;
use crate::sph::fracture::TensileStrength;
use crate::sph::{Simulation, SolverError};
use glam::DVec3;
use serde::Serialize;

/// Resolution levels: lattice particles per radius, by geometry. A level
/// is a cost class: the r–z meridian plane affords 3–5 times the 3D
/// quarter's R/dx at the same wall time (docs/shot.md, "Fidelity").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// r–z R/dx = 20 (~630 rings, ~1 s); 3D R/dx = 12 (~1.8e3 particles
    /// in the quarter, seconds).
    Preview,
    /// r–z R/dx = 64 (~6.4e3 rings, ~25 s on 2 cores); 3D R/dx = 20
    /// (~8.4e3 particles, ~15 s).
    Standard,
    /// r–z R/dx = 100 (~1.6e4 rings, ~1.5 min); 3D R/dx = 32 (~3.4e4
    /// particles, minutes).
    Fine,
    /// r–z R/dx = 200 (~6.3e4 rings, ~15 min); 3D R/dx = 48 (~1.2e5
    /// particles, ~11 min): for convergence studies, not for the rig's
    /// shot rate.
    Extra,
}

impl Choice for Fidelity {
    const ALL: &'static [Self] = &[
        Fidelity::Preview,
        Fidelity::Standard,
        Fidelity::Fine,
        Fidelity::Extra,
    ];
    fn name(self) -> &'static str {
        match self {
            Fidelity::Preview => "preview",
            Fidelity::Standard => "standard",
            Fidelity::Fine => "fine",
            Fidelity::Extra => "extra",
        }
    }
    fn help(self) -> &'static str {
        match self {
            Fidelity::Preview => "r-z R/dx = 20 (~1 s); 3D R/dx = 12",
            Fidelity::Standard => "r-z R/dx = 64 (~25 s on 2 cores); 3D R/dx = 20",
            Fidelity::Fine => "r-z R/dx = 100 (~1.5 min); 3D R/dx = 32",
            Fidelity::Extra => "r-z R/dx = 200 (~15 min); 3D R/dx = 48 (~11 min)",
        }
    }
}

impl Fidelity {
    /// Particles per radius in the given geometry.
    pub fn particles_per_radius(self, symmetry: Symmetry) -> f64 {
        let k = Fidelity::ALL
            .iter()
            .position(|f| *f == self)
            .expect("a level");
        match symmetry {
            Symmetry::Axisymmetric => [20.0, 64.0, 100.0, 200.0][k],
            Symmetry::Quarter | Symmetry::Full => [12.0, 20.0, 32.0, 48.0][k],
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
    /// Lattice particles per radius R/dx in place of the fidelity's
    /// (convergence studies; [`PARTICLES_PER_RADIUS_RANGE`]).
    pub particles_per_radius: Option<f64>,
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
    /// Simulated part of the sphere: by default the r–z meridian plane
    /// (`Symmetry::Axisymmetric`), which a linearly polarised pulse cannot
    /// use ([`ShotSpec::with_simplest_symmetry`] picks the quarter then).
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
    /// at 0.29999, 33.6 at 0.3; docs/validation.md). Replicas sample that
    /// spread (`shot --replicas`).
    pub replica: u32,
    /// At which droplet's strain rates the tensile strength is read.
    pub strength_scale: StrengthScale,
    /// The solver's density model (continuity by default, [`ShotDensity`]).
    pub density: ShotDensity,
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
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StrengthScale {
    /// σ(ε̇_sim): the simulated droplet's own rates, as the seed's runs.
    #[default]
    Simulated,
    /// σ(ε̇_sim · R_sim/R_exp): the experimental droplet's rates.
    Experimental,
}

impl Choice for StrengthScale {
    const ALL: &'static [Self] = &[StrengthScale::Simulated, StrengthScale::Experimental];
    fn name(self) -> &'static str {
        match self {
            StrengthScale::Simulated => "simulated",
            StrengthScale::Experimental => "experimental",
        }
    }
    fn help(self) -> &'static str {
        match self {
            StrengthScale::Simulated => {
                "σ(ε̇_sim): the simulated droplet's own rates, as the seed's runs"
            }
            StrengthScale::Experimental => {
                "σ(ε̇_sim · R_sim/R_exp): the experimental droplet's rates"
            }
        }
    }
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
            particles_per_radius: None,
            heating_depth_m: 70e-9,
            heating_depth: HeatingDepth::Given,
            end_t_star: 5.0,
            profile_t_star: vec![0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0],
            symmetry: Symmetry::Axisymmetric,
            allow_out_of_range: false,
            polarization: Polarization::Ignored,
            replica: 0,
            strength_scale: StrengthScale::Simulated,
            density: ShotDensity::Continuity,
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

/// Resolve `spec.heating_depth` at the fluence of intensity `intensity_w_m2`
/// (W/m²): the depth to use and its origin.
pub fn resolve_heating_depth(
    spec: &ShotSpec,
    intensity_w_m2: f64,
) -> Result<(f64, HeatingDepthOrigin), ShotError> {
    use crate::laser::two_temp::{TwoTempParams, run, table::DepthTable};
    let f = absorbed_fluence_j_m2(intensity_w_m2, spec.pulse_duration_s, spec.absorption);
    let fail = |e: crate::laser::two_temp::TwoTempError| {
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
    /// Bad input: the field, what is allowed and what was given.
    #[error("{0}")]
    Input(FieldError),
    /// The solver stopped.
    #[error("the solver stopped at t* = {t_star:.3}: {diagnostic}")]
    Solver {
        /// Reduced time of the failure.
        t_star: f64,
        /// The diagnostic (in the message, so not also an error source:
        /// printed once).
        diagnostic: SolverError,
        /// What the shot had measured by then (None when it stopped
        /// before its first step).
        stopped: Option<Box<StoppedShot>>,
    },
}

fn input(field: &'static str, message: String) -> ShotError {
    ShotError::Input(FieldError::new(field, message).in_context("shot"))
}

/// What a shot had measured when its solver stopped (`shot.json` of a
/// stopped shot, under `stopped`): why and where, and every profile and
/// shell velocity taken before.
#[derive(Clone, Debug, Serialize)]
pub struct StoppedShot {
    /// The specification.
    pub spec: ShotSpec,
    /// The solver's diagnostic.
    pub reason: String,
    /// Solver steps taken.
    pub step: u64,
    /// Reduced time t* = c0 t / R when it stopped.
    pub t_star: f64,
    /// That time scaled to the experimental droplet (s).
    pub t_experiment_s: f64,
    /// Particles still simulated.
    pub particles: usize,
    /// Ablated mass fraction by then.
    pub ablated_mass_fraction: f64,
    /// Shell velocities at each profile time reached.
    pub shell_history: Vec<ShellVelocities>,
    /// Axial profiles at each profile time reached.
    pub profiles: Vec<AxialProfile>,
    /// EOS evaluations with an active guard by then.
    pub eos_guard_hits: u64,
}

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
    /// the opposite sign to the front rim's (docs/shot.md, "Polarisation").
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
    /// EOS evaluations with an active guard (compression clamp or
    /// sound-speed floor) over the shot.
    pub eos_guard_hits: u64,
    /// The solver step at which a guard was first active (None: never).
    pub eos_guard_first_step: Option<u64>,
    /// Relative total-energy drift, including the ablated energy.
    pub energy_drift_rel: f64,
}

/// The range of an explicit R/dx ([`ShotSpec::particles_per_radius`]).
pub const PARTICLES_PER_RADIUS_RANGE: (f64, f64) = (4.0, 400.0);

impl ShotSpec {
    /// Lattice particles per radius R/dx: the explicit value, else the
    /// fidelity's.
    pub fn resolution(&self) -> f64 {
        self.particles_per_radius
            .unwrap_or(self.fidelity.particles_per_radius(self.symmetry))
    }

    /// The same shot in the cheapest geometry that represents it exactly
    /// ([`Symmetry::simplest_for`] its polarisation): r–z for the seed's
    /// cos θ, for circular polarisation and any pointing offset (which only
    /// lowers the intensity on the droplet), the quarter droplet for
    /// linear polarisation.
    pub fn with_simplest_symmetry(self) -> ShotSpec {
        ShotSpec {
            symmetry: Symmetry::simplest_for(self.polarization.simulated_absorption()),
            ..self
        }
    }

    /// The pulse energy on target (J) however the pulse is given (None if
    /// it is out of range).
    pub fn pulse_energy_j(&self) -> Option<f64> {
        self.laser().ok().map(|(e, _)| e)
    }

    /// Pulse energy and intensity (W/m²) after checking the laser's range.
    fn laser(&self) -> Result<(f64, f64), ShotError> {
        let area =
            self.pulse_duration_s * std::f64::consts::PI * self.focal_diameter_m.powi(2) / 4.0;
        let (e, i) = match self.laser {
            LaserInput::EnergyJ(e) => (
                e,
                intensity_w_m2(e, self.pulse_duration_s, self.focal_diameter_m),
            ),
            LaserInput::IntensityWCm2(i) => {
                if !(i > 0.0 && i.is_finite()) {
                    return Err(input(
                        "intensity_w_cm2",
                        format!("must be a finite number > 0 W/cm^2 (got {i})"),
                    ));
                }
                (i * W_CM2 * area, i * W_CM2)
            }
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

    /// Check the specification and the pulse against the laser's range
    /// without running it: the error a [`run_shot`] of it would stop with
    /// before the simulation.
    pub fn check(&self) -> Result<(), ShotError> {
        self.validate()?;
        self.laser().map(|_| ())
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
        if self.symmetry == Symmetry::Axisymmetric
            && matches!(self.polarization, Polarization::Linear { .. })
        {
            return Err(input(
                "symmetry",
                "a linearly polarised pulse is not symmetric about the laser axis: use quarter or full, not axisymmetric".into(),
            ));
        }
        if !(self.end_t_star > 0.0 && self.end_t_star <= 50.0) {
            return Err(input(
                "end_t_star",
                format!("must be in (0, 50] (got {})", self.end_t_star),
            ));
        }
        if let Some(n) = self.particles_per_radius {
            let (lo, hi) = PARTICLES_PER_RADIUS_RANGE;
            if !(lo..=hi).contains(&n) {
                return Err(input(
                    "particles_per_radius",
                    format!("must be in [{lo}, {hi}] (got {n})"),
                ));
            }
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
    let dx = r / spec.resolution();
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
    .map_err(|e| ShotError::Input(e.in_context("shot")))?;
    let n0 = droplet.particles.len();
    let total_mass: f64 = droplet.particles.mass.iter().sum();
    // Initial positions by persistent id; `initial` follows the particles
    // still simulated (re-read through their ids after an ablation).
    let initial_by_id: Vec<DVec3> = droplet.particles.position.clone();
    let mut initial: Vec<DVec3> = initial_by_id.clone();
    let heating = droplet.heating;
    let probe = ShellProbe {
        radius_m: r,
        spacing_m: dx,
        skin_depth_m: heating.depth_m,
    };
    let mut config = droplet.config;
    config.numerics.cfl *= 1.0 + REPLICA_CFL_STEP * spec.replica as f64;
    config.numerics.density = spec.density.model();
    let mut sim = Simulation::new(config, droplet.particles).map_err(|s| ShotError::Solver {
        t_star: 0.0,
        diagnostic: s,
        stopped: None,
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
            if let Err(s) = sim.step(target - sim.time_s) {
                let t_star = c0 * sim.time_s / r;
                let stopped = StoppedShot {
                    spec: spec.clone(),
                    reason: s.to_string(),
                    step: sim.steps,
                    t_star,
                    t_experiment_s: sim.time_s * r_exp / r,
                    particles: sim.particles.len(),
                    ablated_mass_fraction: ablated_mass / total_mass,
                    shell_history: history,
                    profiles,
                    eos_guard_hits: sim.eos_guard_hits,
                };
                return Err(ShotError::Solver {
                    t_star,
                    diagnostic: s,
                    stopped: Some(Box::new(stopped)),
                });
            }
            if sim.steps % 10 == 0 {
                let (m, e) = ablate(&mut sim, r);
                if sim.particles.len() != initial.len() {
                    initial = sim
                        .particles
                        .id
                        .iter()
                        .map(|&k| initial_by_id[k as usize])
                        .collect();
                }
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
        final_pressure_pa: mirrored(&sim.pressures(), &sim, spec.symmetry),
        slices,
        eos_guard_hits: sim.eos_guard_hits,
        eos_guard_first_step: sim.eos_guard_first_step,
        energy_drift_rel: (e_end - e0).abs() / e0,
    })
}

mod density;
pub use density::ShotDensity;

#[cfg(test)]
mod tests;
