//! The late-time (µs) evolution of a cavitated droplet, a reduced model
//! taken from the SPH state once its pressures have relaxed
//! (PHYSICS.md §7, "Shell model" and "Reduced-order late-time model").
//!
//! - **Shell.** The mass m = (4/3)πρR0³ lies in a thin shell with two free
//!   surfaces; membrane tension 4σ/R on area 4πR² gives m R̈ = −16πσR, a
//!   harmonic oscillator with ω² = 12σ/(ρR0³):
//!   R(t) = R0 cos ωt + (v0/ω) sin ωt (exact for each semi-axis here).
//! - **Shape.** Two half-ellipsoids about the laser axis x, sharing the
//!   equatorial (transverse) semi-axis b(t): the front (laser side, x < 0)
//!   with longitudinal semi-axis a_f(t), the rear with a_r(t). b and a_f
//!   start with the front transverse velocity, a_r with the rear
//!   longitudinal one; each follows the oscillator with its own v0. A rear
//!   velocity below [`LateTimeParams::rear_shell_min_m_s`] (no spall layer
//!   leaving) gives no rear shell: the rear half then stays at R0.
//! - **Thinning.** Volume conservation, h = R0³/(3 R_eq²) with R_eq the
//!   radius of the sphere of the same area as the shell (§7, h(R)).
//! - **Break-up.** Each half breaks where its wall is thinnest (seed §4:
//!   at the poles), h_min = q·h with its q from the SPH cavity
//!   ([`super::shell_wall`]; 1 for a uniform wall): once the Taylor–Culick
//!   speed v_TC = √(2σ/(ρh_min)) there exceeds the expansion speed while
//!   h_min is under the hole gate ([`LateTimeParams::hole_gate_m`], 1 µm
//!   by default, a choice), or h_min falls below
//!   [`LateTimeParams::rupture_thickness_m`]. A half that breaks first
//!   (seed §3 at 4e13 W/cm²: "the rear shell fragments faster than the
//!   front shell") leaves its fragments (its half of the samples below)
//!   and the other half-shell open at x = 0; when that half breaks too,
//!   the shell turns into ballistic fragments of diameter d = 1.9 l_RT,
//!   l_RT = √(σ/(ρ|R̈|)) at break-up (Rayleigh–Taylor of the decelerating
//!   rim, Rayleigh–Plateau drops ≈ 1.89 d_l), each carrying the local shell
//!   velocity; their total volume is the shell's.
//! - **Uneven walls evolve** (seed §1: at low intensity "the shell
//!   finally breaks apart on internal nonuniformities"; §3: convexities
//!   from about 4 µs). The wall's mass per solid angle through the two
//!   poles' q, μ/μ̄ = 1 − D₁P₁(cos θ) − D₂P₂(cos θ)
//!   ([`HalfWalls::pole_modes`]), loads a nonlinear axially symmetric
//!   liquid membrane ([`super::membrane`]: Lagrangian nodes on the
//!   meridian, tension 2σ, no in-plane stiffness) that starts on the
//!   sphere R0 at the transverse speed. Surface tension pulls equally on
//!   thin and thick wall, so a thin pole decelerates faster, lags the
//!   uniform shell and its wall thickens (at first δ = −ω²(1/q −
//!   1)(R0t²/2 + v0t³/6)); as the shell falls back the pole thins
//!   again. Each half's thinnest wall is q(t)·h with q(t) the membrane's
//!   wall over a 6° cap about that pole over its mean wall
//!   ([`LateTimeModel::thinnest_wall_ratio`]). The semi-axes carry the
//!   membrane's displacement of each pole and of the equator from the
//!   uniform shell R(t) (the front and rear axes keep their own
//!   oscillators), and the fragments, the ring and the equatorial jets
//!   start with its rates. After one half has broken the other half goes
//!   on as on the closed membrane. [`LateTimeParams::walls_evolve`] false
//!   holds q as given. (A linear version, the ℓ = 1, 2 modes of
//!   [`super::shell_lobes`] started from D, was tried first: it agrees
//!   early, but past about 3 µs at D ≈ 0.4 it drains the poles to nothing
//!   while the membrane keeps them at 0.2–0.5 of the mean; README.)
//! - **Collapse.** The thin-shell solution reaches R = 0 at t_collapse =
//!   (π − atan(ωR0/v0))/ω (§7), but once R is back at R0 (at 2 t_max) the
//!   wall is R0/3 thick and the shell is no longer thin: the model ends the
//!   shell there and draws a drop of radius R0 at the centre of mass (of
//!   R0/∛2, half the volume, from a half-shell whose other half broke). (For
//!   v0 = 5 m/s that is 5.2 µs, against the thin-shell 8.75 µs; the seed
//!   sees the collapse after about 6 µs.) A droplet without an expanding
//!   shell (v0 ≤ 0) stays a drop.
//!
//! - **Rear shape: ellipsoid or cone** (seed §3, Figs. 3B–E: "the shape of
//!   the rear shell gradually changes from the elongated ellipsoid into the
//!   cone-like form" as the intensity falls). The rear half is the quadric
//!   y² + z² = b²(1 − u)(1 + κu), u = x/a_r ∈ [0, 1], through the rim
//!   (u = 0, radius b) and the tip (u = 1): κ = 1 is the half-ellipsoid,
//!   κ = −1 the cone. κ comes from where the spall layer drives the rear:
//!   a cap of half-angle θ_s about the rear pole (the SPH's
//!   `Spall::drive_half_angle_rad`, where the rear layer's radial speed is
//!   half-way between v_r and v_b; the cracked cap where v_r ≤ v_b). The rear
//!   surface moves radially at v(θ) = v_b + (v_r − v_b)·2^(−(θ/θ_s)²); that
//!   ballistic surface at t, scaled to unit tip and rim, fixes κ by its
//!   radius at mid-length, ρ̂(½)² = (1 + κ/2)/2 ([`rear_shape_kappa`]). A
//!   wide cap gives the ellipsoid, a narrow one with v_r > v_b the cone.
//!   The axes themselves still follow the oscillators.
//!
//! - **Ring.** At break-up the shell's thick equatorial band (mass fraction
//!   from the SPH cavity's shape) becomes a torus that expands on and
//!   breaks by Rayleigh–Plateau later ([`super::equatorial_ring`]).
//!
//! - **Polarisation: an elliptical cross-section.** A linearly polarised
//!   pulse drives the front rim at different speeds in the plane of its E
//!   field and across it (Fresnel p/s absorption,
//!   [`super::heating::AngularAbsorption`]; the SPH gives the rim slower in
//!   E's plane, where the skin's recoil is strongest: ε < 0). The SPH
//!   measures the contrast ε = (v_E − v_⊥)/(v_E + v_⊥),
//!   [`super::diagnostics::RimAzimuthal`]), on the front rim and, with the
//!   opposite sign, on the rear rim. With equal contrasts (or no rear
//!   one) the lobes are the ℓ = 2 shape
//!   mode Y = sin²θ cos 2φ (φ from E) of the membrane, started with
//!   δ̇ = ε v̄ at the equator and no flow along the shell, and integrated on
//!   the transverse oscillator ([`super::shell_lobes`]: the curvature
//!   restores the lobes and the tension draws mass into them). At first δ
//!   = ε v̄ sin(ωt)/ω, the limit in which every azimuth is its own
//!   oscillator; by 2 µs (50 m/s) δ is 13 % below that. The equatorial
//!   section r(φ, t) = b̄(t) + δ(t) cos 2φ is to first order the ellipse of
//!   semi-axes b̄(1 ± η), η = δ/b̄ ([`LateTimeModel::transverse_ellipticity`]).
//!   The shell keeps the axially symmetric area and thickness (the change
//!   is of order η²); the fragments carry r(φ) and its rate; the ring stays
//!   circular. When the lobes hold half again the mean mass per solid angle
//!   ([`LateTimeModel::lobe_nonlinear_s`]) the linear model ends; the
//!   lobes are the m = 2 mode that Grigoryev et al. 2022
//!   (arXiv:2204.05144) see grow into cruciform jets (the fast frontal ones
//!   across E).
//!
//! - **Two rims, two modes.** Different front and rear contrasts add the
//!   odd ℓ = 3 mode ([`super::lobe_modes`]: the rates δ̇₂ = (ε_f + ε_r)v̄/2,
//!   δ̇₃ = (ε_r − ε_f)v̄/(2·0.620)); each half of the shell is drawn with
//!   its own rim's stretch ([`LateTimeModel::rear_ellipticity`]).
//!
//! - **Jets.** At that onset the crests' liquid leaves as two jets along
//!   ±E (or ±E⊥ for ε < 0) if it outruns its own capillary retraction
//!   ([`super::lobe_jets`]); the ℓ = 3 lobes' onset throws four, 54.7°
//!   from the axis, the rear pair along ±E and the front pair across it
//!   for δ₃ > 0 (the cruciform). The shell is round from then on and its
//!   fragments keep the rest of the volume (its wall thickness still counts
//!   the jets' share, so that the break-up time does not depend on them).
//!   A crest that falls back at once leaves no jet and the lobes stay
//!   lobes.
//!
//! - **Jets on the ring** (the seed's rear views at 1.5e13 W/cm²): a
//!   shell just above its break-up threshold (thinnest wall h_min =
//!   qR0³/(3R_max²) below the 1 µm gate: v0 > ω√(qR0³/(3·1 µm) − R0²),
//!   16.82 m/s at R0 = 24.5 µm for a uniform wall, q = 1)
//!   can go nonlinear first; its jets then stand on the ring that forms
//!   under them. Below the threshold the jets leave a collapsing drop, and
//!   above the window a ring forms without jets.
//!
//! Not modelled: the lobes of the rear cap beyond the rear rim (the SPH's
//! sign turns back there), the inner cavities of "acorn" shapes, the spall
//! layer as a separate body, gas inside the cavity.

use super::equatorial_ring::EquatorialRing;
use super::lobe_jets::{LobeJet, jet_volume, jet_volume_l3};
use super::lobe_modes::{L3_CREST_COS, half_lobe, initial_rates};
use super::materials::tin;
use super::membrane::{Membrane, MembraneSetup};
use super::shell_lobes::ShellMode;
use super::shell_wall::HalfWalls;
use glam::DVec3;

/// The default rupture thickness ([`LateTimeParams::rupture_thickness_m`],
/// m; PHYSICS.md §7: 50–100 nm).
pub const DEFAULT_RUPTURE_THICKNESS_M: f64 = 75e-9;

/// The default hole gate ([`LateTimeParams::hole_gate_m`], m).
pub const DEFAULT_HOLE_GATE_M: f64 = 1e-6;

/// The thickest hole gate taken (m): the mean wall of a 49 µm droplet
/// that has not expanded is R0/3 = 8.2 µm.
pub const MAX_HOLE_GATE_M: f64 = 1e-5;

/// Parameters of the late-time model (SI).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LateTimeParams {
    /// Initial droplet radius R0 (m).
    pub radius_m: f64,
    /// Liquid density (kg/m³).
    pub density_kg_m3: f64,
    /// Surface tension σ (N/m).
    pub surface_tension_n_m: f64,
    /// Transverse (and front longitudinal) expansion velocity (m/s).
    pub front_velocity_m_s: f64,
    /// Rear longitudinal expansion velocity (m/s).
    pub rear_velocity_m_s: f64,
    /// Below this rear velocity no rear shell forms (m/s).
    pub rear_shell_min_m_s: f64,
    /// Sheets thinner than this rupture (m), §7: 50–100 nm.
    pub rupture_thickness_m: f64,
    /// The hole gate (m): holes open in a wall thinner than this once their
    /// Taylor–Culick speed exceeds the expansion speed (module doc,
    /// "Break-up"). A choice, 1 µm by default: PHYSICS.md §7 gives only
    /// "v_TC comparable to the expansion speed", which every shell meets
    /// at its maximum; the gate keeps a thick slow shell whole. It sets
    /// the break-up threshold (README "The hole gate").
    pub hole_gate_m: f64,
    /// Centre-of-mass velocity along x (recoil of the ablation, m/s).
    pub centre_velocity_m_s: f64,
    /// Half-angle θ_s of the spalled rear cap (rad, from the rear pole);
    /// `None`: the rear half is one half-ellipsoid (κ = 1).
    pub rear_cap_half_angle_rad: Option<f64>,
    /// Mass fraction in the thick equatorial band that becomes a ring when
    /// the shell breaks up ([`super::equatorial_ring`]); 0: no ring.
    pub ring_mass_fraction: f64,
    /// Each half's thinnest wall over the mean wall, q ∈ [0.01, 2]
    /// ([`super::shell_wall`]); 1 and 1: a uniform wall.
    pub thinnest_walls: HalfWalls,
    /// Whether the uneven wall's mass modes evolve under the tension
    /// (module doc, "Uneven walls evolve"; the default) or each half's q
    /// stays as given (the limit ωt ≪ 1), to measure what the evolution
    /// changes.
    pub walls_evolve: bool,
    /// Contrast ε = (v_E − v_⊥)/(v_E + v_⊥) of the transverse expansion
    /// along and across the E field (0: axially symmetric): the front
    /// rim's.
    pub transverse_contrast: f64,
    /// The rear rim's contrast (`None`: the front's, the ℓ = 2 lobes
    /// alone); with the front's it fixes the ℓ = 2 and ℓ = 3 lobes
    /// ([`super::lobe_modes`]).
    pub rear_transverse_contrast: Option<f64>,
    /// Angle of the E field from +y towards +z (rad).
    pub e_field_angle_rad: f64,
}

impl LateTimeParams {
    /// A tin droplet of radius `radius_m` (ρ0 = 6824 kg/m³ and σ = 0.55
    /// N/m from the seed's Table I), expanding at the given front and rear
    /// velocities.
    pub fn tin(radius_m: f64, front_velocity_m_s: f64, rear_velocity_m_s: f64) -> Self {
        LateTimeParams {
            radius_m,
            density_kg_m3: tin::DENSITY_KG_M3,
            surface_tension_n_m: tin::SURFACE_TENSION_N_M,
            front_velocity_m_s,
            rear_velocity_m_s,
            rear_shell_min_m_s: 5.0,
            rupture_thickness_m: DEFAULT_RUPTURE_THICKNESS_M,
            hole_gate_m: DEFAULT_HOLE_GATE_M,
            centre_velocity_m_s: 0.0,
            rear_cap_half_angle_rad: None,
            ring_mass_fraction: 0.0,
            thinnest_walls: HalfWalls::UNIFORM,
            walls_evolve: true,
            transverse_contrast: 0.0,
            rear_transverse_contrast: None,
            e_field_angle_rad: 0.0,
        }
    }

    /// The same with the rear rim's contrast (clamped to ±0.9; not
    /// finite: `None`, the front's).
    pub fn with_rear_transverse_contrast(self, contrast: Option<f64>) -> Self {
        LateTimeParams {
            rear_transverse_contrast: contrast
                .filter(|c| c.is_finite())
                .map(|c| c.clamp(-0.9, 0.9)),
            ..self
        }
    }

    /// The same with a transverse contrast ε along the E field at
    /// `e_field_angle_rad` (ε clamped to ±0.9; not finite: 0).
    pub fn with_transverse_contrast(self, contrast: f64, e_field_angle_rad: f64) -> Self {
        LateTimeParams {
            transverse_contrast: if contrast.is_finite() {
                contrast.clamp(-0.9, 0.9)
            } else {
                0.0
            },
            e_field_angle_rad: if e_field_angle_rad.is_finite() {
                e_field_angle_rad
            } else {
                0.0
            },
            ..self
        }
    }

    /// The E-field unit vector (across the laser axis x).
    pub fn e_field(&self) -> DVec3 {
        let (s, c) = self.e_field_angle_rad.sin_cos();
        DVec3::new(0.0, c, s)
    }

    /// The same with a ring mass fraction (clamped to 0–1; not finite: 0).
    pub fn with_ring(self, mass_fraction: f64) -> Self {
        LateTimeParams {
            ring_mass_fraction: if mass_fraction.is_finite() {
                mass_fraction.clamp(0.0, 1.0)
            } else {
                0.0
            },
            ..self
        }
    }

    /// The same with both halves' thinnest wall over the mean `ratio`
    /// ([`Self::with_thinnest_walls`]).
    pub fn with_thinnest_wall(self, ratio: f64) -> Self {
        self.with_thinnest_walls(HalfWalls {
            rear: ratio,
            front: ratio,
        })
    }

    /// The same with each half's thinnest wall over the mean (clamped to
    /// [[`MIN_RATIO`], [`MAX_RATIO`]]; not finite: 1, the mean).
    ///
    /// [`MIN_RATIO`]: super::shell_wall::MIN_RATIO
    /// [`MAX_RATIO`]: super::shell_wall::MAX_RATIO
    pub fn with_thinnest_walls(self, q: HalfWalls) -> Self {
        use super::shell_wall::{MAX_RATIO, MIN_RATIO};
        let clamp = |r: f64| {
            if r.is_finite() {
                r.clamp(MIN_RATIO, MAX_RATIO)
            } else {
                1.0
            }
        };
        LateTimeParams {
            thinnest_walls: HalfWalls {
                rear: clamp(q.rear),
                front: clamp(q.front),
            },
            ..self
        }
    }

    /// The same with the walls' q held as given ([`Self::walls_evolve`]
    /// false).
    pub fn with_frozen_walls(self) -> Self {
        LateTimeParams {
            walls_evolve: false,
            ..self
        }
    }

    /// The same with the hole gate `thickness_m` ([`Self::hole_gate_m`];
    /// clamped to [[`Self::rupture_thickness_m`], [`MAX_HOLE_GATE_M`]];
    /// not finite: [`DEFAULT_HOLE_GATE_M`]).
    pub fn with_hole_gate(self, thickness_m: f64) -> Self {
        LateTimeParams {
            hole_gate_m: if thickness_m.is_finite() {
                thickness_m
                    .max(self.rupture_thickness_m)
                    .min(MAX_HOLE_GATE_M)
            } else {
                DEFAULT_HOLE_GATE_M
            },
            ..self
        }
    }

    /// The same with the spalled rear cap's half-angle (rad).
    pub fn with_rear_cap(self, half_angle_rad: Option<f64>) -> Self {
        LateTimeParams {
            rear_cap_half_angle_rad: half_angle_rad,
            ..self
        }
    }

    /// ω = √(12σ/(ρR0³)) (1/s).
    pub fn omega(&self) -> f64 {
        (12.0 * self.surface_tension_n_m / (self.density_kg_m3 * self.radius_m.powi(3))).sqrt()
    }
}

/// One semi-axis on the oscillator: R(t) = R0 cos ωt + (v0/ω) sin ωt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Oscillator {
    /// R0 (m).
    pub r0_m: f64,
    /// v0 (m/s).
    pub v0_m_s: f64,
    /// ω (1/s).
    pub omega: f64,
}

impl Oscillator {
    /// R(t) (m).
    pub fn radius(&self, t: f64) -> f64 {
        self.r0_m * (self.omega * t).cos() + self.v0_m_s / self.omega * (self.omega * t).sin()
    }
    /// Ṙ(t) (m/s).
    pub fn velocity(&self, t: f64) -> f64 {
        -self.r0_m * self.omega * (self.omega * t).sin() + self.v0_m_s * (self.omega * t).cos()
    }
    /// R_max = √(R0² + (v0/ω)²).
    pub fn max_radius(&self) -> f64 {
        (self.r0_m.powi(2) + (self.v0_m_s / self.omega).powi(2)).sqrt()
    }
    /// t_max = atan(v0/(ωR0))/ω.
    pub fn time_of_max(&self) -> f64 {
        (self.v0_m_s / (self.omega * self.r0_m)).atan() / self.omega
    }
    /// The time R returns to R0 after its maximum, 2 t_max: the shell is
    /// as thick as a third of R0 again, no longer thin, and the model
    /// ends it there as a drop.
    pub fn return_time(&self) -> f64 {
        2.0 * self.time_of_max()
    }
    /// t_collapse = (π − atan(ωR0/v0))/ω, the time R returns to 0.
    pub fn collapse_time(&self) -> f64 {
        (std::f64::consts::PI - (self.omega * self.r0_m / self.v0_m_s.max(1e-12)).atan())
            / self.omega
    }
}

/// A ballistic fragment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    /// Position at break-up (m, droplet centre at the origin).
    pub position_m: DVec3,
    /// Velocity (m/s).
    pub velocity_m_s: DVec3,
    /// Radius (m).
    pub radius_m: f64,
}

/// What the droplet is at some time.
#[derive(Clone, Debug, PartialEq)]
pub enum LateTimeBody {
    /// An intact shell: half-ellipsoids about x sharing `transverse_m`.
    Shell {
        /// Centre (m).
        centre_m: DVec3,
        /// Front (x < 0) longitudinal semi-axis (m).
        front_m: f64,
        /// Rear (x > 0) longitudinal semi-axis (m).
        rear_m: f64,
        /// Transverse semi-axis (m).
        transverse_m: f64,
        /// Shape κ of the rear half (1 half-ellipsoid, −1 cone; see the
        /// module doc).
        rear_shape: f64,
        /// Wall thickness (m).
        thickness_m: f64,
        /// Ellipticity η of the front half's cross-section: semi-axes
        /// `transverse_m`·(1 ± η) along and across `e_field`.
        front_ellipticity: f64,
        /// The same for the rear half (η of opposite sign when the ℓ = 3
        /// lobes dominate, [`super::lobe_modes`]).
        rear_ellipticity: f64,
        /// The E-field direction (unit, across x).
        e_field: DVec3,
    },
    /// Fragments after break-up (positions at the time asked for).
    Fragments(Vec<Fragment>),
    /// The collapsed shell: a drop of radius R0.
    Collapsed {
        /// Centre (m).
        centre_m: DVec3,
        /// Radius (m).
        radius_m: f64,
    },
}

/// One half of the shell, split at x = 0 (the centre's plane across the
/// laser axis).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Half {
    /// x < 0, the laser side.
    Front,
    /// x > 0.
    Rear,
}

impl Half {
    /// The other half.
    pub fn other(self) -> Half {
        match self {
            Half::Front => Half::Rear,
            Half::Rear => Half::Front,
        }
    }
}

/// The late-time model: the three oscillators and the break-up.
#[derive(Clone, Debug)]
pub struct LateTimeModel {
    /// Parameters.
    pub params: LateTimeParams,
    transverse: Oscillator,
    front: Oscillator,
    rear: Oscillator,
    /// The (last) break-up: its time and the fragments of what was still
    /// shell then.
    breakup: Option<(f64, Vec<Fragment>)>,
    /// A half that broke before the other: when, which, its fragments.
    half_breakup: Option<(f64, Half, Vec<Fragment>)>,
    ring: Option<EquatorialRing>,
    collapse_s: f64,
    lobes: Option<ShellMode>,
    lobes_l3: Option<ShellMode>,
    /// The uneven wall's membrane (None for a uniform or frozen wall).
    membrane: Option<Membrane>,
    /// When the ℓ = 2 and the ℓ = 3 lobes left as jets (then that mode
    /// is gone from the shell).
    jet_onsets: [Option<f64>; 2],
    jets: Vec<LobeJet>,
}

/// Steps of θ of the uneven wall's membrane (its caps converge: a test in
/// [`super::membrane`]).
const MEMBRANE_SEGMENTS: usize = 400;

/// Time step of that membrane (s): well inside its capillary-wave limit,
/// node spacing over √(2σ/(ρh)), which is 12 ns for a 0.65 µm wall at
/// R0 (the thinnest pole the SPH gives).
const MEMBRANE_STEP_S: f64 = 5e-9;

/// Fragments sampled at most (their radii keep the shell's volume).
const MAX_FRAGMENTS: usize = 20_000;

/// How long after their onset the jets are followed (s): past the
/// cameras' 10 µs.
const JET_SPAN_S: f64 = 20e-6;

impl LateTimeModel {
    /// The model for `params`; finds the break-up time (if any) up to the
    /// collapse, on a 1 ns grid.
    pub fn new(params: LateTimeParams) -> Self {
        let w = params.omega();
        let r0 = params.radius_m;
        let osc = |v0: f64| Oscillator {
            r0_m: r0,
            v0_m_s: v0,
            omega: w,
        };
        let rear_v = if params.rear_velocity_m_s >= params.rear_shell_min_m_s {
            params.rear_velocity_m_s
        } else {
            0.0
        };
        let mut m = LateTimeModel {
            transverse: osc(params.front_velocity_m_s),
            front: osc(params.front_velocity_m_s),
            rear: osc(rear_v),
            breakup: None,
            half_breakup: None,
            ring: None,
            collapse_s: f64::INFINITY,
            lobes: None,
            lobes_l3: None,
            membrane: None,
            jet_onsets: [None, None],
            jets: Vec::new(),
            params,
        };
        // Without an expanding shell (v0 ≤ 0) the droplet stays a drop.
        m.collapse_s = if m.transverse.v0_m_s > 0.0 {
            m.transverse.return_time()
        } else {
            0.0
        };
        (m.lobes, m.lobes_l3) = m.integrate_lobes();
        m.membrane = m.integrate_membrane();
        let (first, last) = m.find_breakups();
        m.breakup = last.map(|t| (t, Vec::new()));
        m.half_breakup = first.map(|(t, half)| (t, half, Vec::new()));
        m.ring = m.form_ring();
        let (l2, l3) = (m.form_jets(), m.form_l3_jets());
        m.jet_onsets = [
            l2.first().map(|j| j.formed_s),
            l3.first().map(|j| j.formed_s),
        ];
        m.jets = l2.into_iter().chain(l3).collect();
        // Sampled after the jets: the lobes' excess left with them, and a
        // later break-up scatters a round shell.
        let first_half = m.half_breakup.as_ref().map(|h| h.1);
        m.half_breakup = m
            .half_breakup
            .take()
            .map(|(t, half, _)| (t, half, m.fragments_of(t, Some(half))));
        m.breakup = m
            .breakup
            .take()
            .map(|(tb, _)| (tb, m.fragments_of(tb, first_half.map(Half::other))));
        m
    }

    /// The equatorial ring, formed at the break-up from the shell's
    /// thick band at the shell's equator, moved by the uneven wall's membrane (none
    /// without break-up or without a band).
    fn form_ring(&self) -> Option<EquatorialRing> {
        let p = &self.params;
        let tb = self.breakup_time()?;
        let ([_, _, db], [_, _, ub]) = self.membrane_offsets(tb);
        (p.ring_mass_fraction > 0.0).then(|| EquatorialRing {
            centre_m: p.centre_velocity_m_s * tb,
            centre_velocity_m_s: p.centre_velocity_m_s,
            ..EquatorialRing::form(
                tb,
                self.transverse.radius(tb) + db,
                self.transverse.velocity(tb) + ub,
                p.ring_mass_fraction * self.volume(),
                p.density_kg_m3,
                p.surface_tension_n_m,
            )
        })
    }

    /// The two jets from the ℓ = 2 lobes' crests at their nonlinear onset
    /// ([`super::lobe_jets`]); none without it.
    fn form_jets(&self) -> Vec<LobeJet> {
        let (Some(tn), Some(mode)) = (self.lobe_nonlinear_s(), self.lobes.as_ref()) else {
            return Vec::new();
        };
        let p = &self.params;
        let [d, dd, big_d] = mode.at(tn);
        // δ > 0: crests along E; δ < 0: across it.
        let crest = if d >= 0.0 {
            p.e_field()
        } else {
            DVec3::X.cross(p.e_field())
        };
        let volume = jet_volume(self.volume(), big_d);
        let (b, vb) = (self.transverse.radius(tn), self.transverse.velocity(tn));
        let (tip, u) = (b + d.abs(), vb + d.signum() * dd);
        let jet = LobeJet::grow(
            tn,
            crest,
            volume,
            tip,
            u,
            |t| self.body_radius_across(t),
            p.density_kg_m3,
            p.surface_tension_n_m,
            tn + JET_SPAN_S,
        );
        // A crest that falls back at once is no jet: the lobes stay lobes.
        if jet.absorbed_s == Some(tn) {
            return Vec::new();
        }
        // The opposite crest is its mirror image through the axis.
        let opposite = jet.mirrored();
        vec![jet, opposite]
    }

    /// The four jets from the ℓ = 3 lobes' crests at their nonlinear onset
    /// (|D₃| = 1/2): at 54.7° from the axis, the rear pair along ±E and the
    /// front pair across it for δ₃ > 0 (the other way round for δ₃ < 0),
    /// each of [`jet_volume_l3`], launched at the body's speed along the
    /// crest plus |δ̇₃|. A pair whose crest falls back at once makes no jet;
    /// none at all without the onset.
    fn form_l3_jets(&self) -> Vec<LobeJet> {
        let (Some(tn), Some(mode)) = (self.l3_lobe_nonlinear_s(), self.lobes_l3.as_ref()) else {
            return Vec::new();
        };
        let p = &self.params;
        let [d, dd, big_d] = mode.at(tn);
        let (e, e_perp) = (p.e_field(), DVec3::X.cross(p.e_field()));
        let (rear_crest, front_crest) = if d >= 0.0 { (e, e_perp) } else { (e_perp, e) };
        let s = (1.0 - L3_CREST_COS * L3_CREST_COS).sqrt();
        let volume = jet_volume_l3(self.volume(), big_d);
        let mut jets = Vec::new();
        for dir in [
            DVec3::X * L3_CREST_COS + rear_crest * s,
            -DVec3::X * L3_CREST_COS + front_crest * s,
        ] {
            let base = |t: f64| self.body_radius_along(dir, t);
            let (rb, vb) = base(tn);
            let jet = LobeJet::grow(
                tn,
                dir,
                volume,
                rb + d.abs(),
                vb + d.signum() * dd,
                base,
                p.density_kg_m3,
                p.surface_tension_n_m,
                tn + JET_SPAN_S,
            );
            if jet.absorbed_s != Some(tn) {
                jets.push(jet.mirrored());
                jets.push(jet);
            }
        }
        jets
    }

    /// The body's radius and its rate at t, given the round shell's
    /// radius and rate `shell(t)` along some direction: the shell while it
    /// lasts, R0 once collapsed, moving on at its break-up speed after a
    /// break-up (m, m/s).
    fn body_radius(&self, shell: impl Fn(f64) -> (f64, f64), t: f64) -> (f64, f64) {
        match self.breakup_time() {
            Some(tb) if t >= tb => {
                let (r, v) = shell(tb);
                (r + v * (t - tb), v)
            }
            _ if t >= self.collapse_s => (self.params.radius_m, 0.0),
            _ => shell(t),
        }
    }

    /// The body's radius along the unit direction `dir` and its rate at t
    /// ([`Self::body_radius`]): the shell's quadric, its rate by a 1 ns
    /// central difference (m, m/s).
    fn body_radius_along(&self, dir: DVec3, t: f64) -> (f64, f64) {
        let shell = |t: f64| {
            let h = 1e-9;
            let t0 = (t - h).max(0.0);
            let r = |t: f64| self.shell_radius_along(dir, t);
            (r(t), (r(t + h) - r(t0)) / (t + h - t0))
        };
        self.body_radius(shell, t)
    }

    /// Where the ray from the centre along the unit `dir` leaves the
    /// round shell at t (m): the front half-ellipsoid for dir.x < 0, else
    /// the rear quadric ρ⊥² = b²(1 − X/a)(1 + κX/a), X = ρ dir.x.
    fn shell_radius_along(&self, dir: DVec3, t: f64) -> f64 {
        let (f, r, b) = self.axes(t);
        let (f, r, b) = (f.max(1e-12), r.max(1e-12), b.max(1e-12));
        let (dx, dp2) = (dir.x, dir.y * dir.y + dir.z * dir.z);
        if dx < 0.0 {
            return 1.0 / (dx * dx / (f * f) + dp2 / (b * b)).sqrt();
        }
        let k = self.rear_shape(t);
        let (qa, qb, qc) = (
            dp2 + b * b * k * dx * dx / (r * r),
            -b * b * dx * (k - 1.0) / r,
            -b * b,
        );
        let tip = if dx > 0.0 { r / dx } else { f64::INFINITY };
        let disc = qb * qb - 4.0 * qa * qc;
        if qa.abs() < 1e-300 || disc < 0.0 {
            return (-qc / qb.max(1e-300)).min(tip);
        }
        let sq = disc.sqrt();
        [(-qb + sq) / (2.0 * qa), (-qb - sq) / (2.0 * qa)]
            .into_iter()
            .filter(|x| *x > 0.0 && *x <= tip * (1.0 + 1e-9))
            .fold(f64::INFINITY, f64::min)
            .min(tip)
    }

    /// The body's radius across the laser axis and its rate at t
    /// ([`Self::body_radius`]): the transverse oscillator's exact b̄ and
    /// its rate, with the equator's offset by the uneven wall's membrane (m, m/s).
    fn body_radius_across(&self, t: f64) -> (f64, f64) {
        self.body_radius(
            |t| {
                let ([_, _, db], [_, _, ub]) = self.membrane_offsets(t);
                (
                    self.transverse.radius(t) + db,
                    self.transverse.velocity(t) + ub,
                )
            },
            t,
        )
    }

    /// The jets grown from the lobes (empty without them).
    pub fn jets(&self) -> &[LobeJet] {
        &self.jets
    }

    /// What has left the body by t, to draw with it: the jets' pieces
    /// ([`Self::jets_at`]) and the fragments of a half that broke first,
    /// moving ballistically from its break-up.
    pub fn detached_at(&self, t: f64) -> Vec<Fragment> {
        let mut pieces = self.jets_at(t);
        if let Some((th, _, frags)) = &self.half_breakup
            && t >= *th
        {
            pieces.extend(frags.iter().map(|f| Fragment {
                position_m: f.position_m + f.velocity_m_s * (t - th),
                ..*f
            }));
        }
        pieces
    }

    /// The jets at t as spheres (ligaments, then their drops), to draw
    /// with the body.
    pub fn jets_at(&self, t: f64) -> Vec<Fragment> {
        let v = DVec3::X * self.params.centre_velocity_m_s;
        self.jets
            .iter()
            .flat_map(|j| j.pieces(t, v * t, v))
            .collect()
    }

    /// The droplet's volume (4/3)πR0³ (m³).
    fn volume(&self) -> f64 {
        4.0 / 3.0 * std::f64::consts::PI * self.params.radius_m.powi(3)
    }

    /// The ring, if the shell formed one.
    pub fn ring(&self) -> Option<&EquatorialRing> {
        self.ring.as_ref()
    }

    /// The semi-axes (front, rear, transverse) at t (m), each moved by
    /// the uneven wall's membrane ([`Self::membrane_offsets`]); a rear half
    /// without its own shell keeps R0 (≥ the oscillator's value there).
    fn axes(&self, t: f64) -> (f64, f64, f64) {
        let ([df, dr, db], _) = self.membrane_offsets(t);
        let rear = if self.rear.v0_m_s > 0.0 {
            self.rear.radius(t) + dr
        } else {
            self.params.radius_m.min(self.transverse.radius(t).max(0.0))
        };
        (
            self.front.radius(t) + df,
            rear,
            self.transverse.radius(t) + db,
        )
    }

    /// How far the uneven wall's membrane ([`super::membrane`]) has moved
    /// the front pole, the rear pole and the equator from the uniform
    /// shell R(t) at t (m), and their rates (m/s); zero for a uniform or
    /// frozen wall.
    fn membrane_offsets(&self, t: f64) -> ([f64; 3], [f64; 3]) {
        let Some(m) = &self.membrane else {
            return ([0.0; 3], [0.0; 3]);
        };
        let p = m.at(t);
        let (r, v) = (self.transverse.radius(t), self.transverse.velocity(t));
        let [ur, uf, ub] = p.rates_m_s;
        (
            [p.front_pole_m - r, p.rear_pole_m - r, p.equator_m - r],
            [uf - v, ur - v, ub - v],
        )
    }

    /// Shell area (m²): the front half-spheroid and the rear half of shape
    /// κ ([`rear_half_area`]).
    fn area(&self, t: f64) -> f64 {
        let (f, r, b) = self.axes(t);
        half_spheroid_area(f.max(0.0), b.max(0.0))
            + rear_half_area(r.max(0.0), b.max(0.0), self.rear_shape(t))
    }

    /// Shape κ of the rear half at t (1 with no rear cap or no rear shell).
    pub fn rear_shape(&self, t: f64) -> f64 {
        match self.params.rear_cap_half_angle_rad {
            Some(cap) if self.rear.v0_m_s > 0.0 => rear_shape_kappa(
                self.params.radius_m,
                self.transverse.v0_m_s,
                self.rear.v0_m_s,
                cap,
                t,
            ),
            _ => 1.0,
        }
    }

    /// Wall thickness h = V / A, V = (4/3)πR0³ (m).
    pub fn thickness(&self, t: f64) -> f64 {
        4.0 / 3.0 * std::f64::consts::PI * self.params.radius_m.powi(3) / self.area(t).max(1e-30)
    }

    /// The thinnest wall of `half`, q(t)·h (m): where it breaks
    /// ([`super::shell_wall`], [`Self::thinnest_wall_ratio`]).
    pub fn thinnest_wall(&self, t: f64, half: Half) -> f64 {
        self.thinnest_wall_ratio(t, half) * self.thickness(t)
    }

    /// q(t) of `half`, its pole's wall over the mean wall at t: the given
    /// q for a uniform or frozen wall; else the membrane's cap wall there
    /// (module doc, "Uneven walls evolve"), clamped to [[`MIN_RATIO`],
    /// [`MAX_RATIO`]].
    ///
    /// [`MIN_RATIO`]: super::shell_wall::MIN_RATIO
    /// [`MAX_RATIO`]: super::shell_wall::MAX_RATIO
    pub fn thinnest_wall_ratio(&self, t: f64, half: Half) -> f64 {
        use super::shell_wall::{MAX_RATIO, MIN_RATIO};
        match self.pole_wall_state(t, half) {
            Some((ratio, _)) => ratio.clamp(MIN_RATIO, MAX_RATIO),
            None => {
                let q = &self.params.thinnest_walls;
                match half {
                    Half::Rear => q.rear,
                    Half::Front => q.front,
                }
            }
        }
    }

    /// The pole of `half` at t on the uneven wall's membrane: its cap's
    /// wall over the mean wall, and its displacement from the uniform
    /// shell over R (negative: the pole lags); None for a uniform or
    /// frozen wall.
    pub fn pole_wall_state(&self, t: f64, half: Half) -> Option<(f64, f64)> {
        let m = self.membrane.as_ref()?;
        let p = m.at(t);
        let r = self.transverse.radius(t).max(1e-12);
        Some(match half {
            Half::Rear => (p.wall_ratios[0], p.rear_pole_m / r - 1.0),
            Half::Front => (p.wall_ratios[1], p.front_pole_m / r - 1.0),
        })
    }

    /// The uneven wall's membrane ([`super::membrane`]): the wall w(cos
    /// θ) = 1 − D₁P₁ − D₂P₂ through both poles' q
    /// ([`HalfWalls::pole_modes`]), starting on the sphere R0 at the
    /// transverse speed, [`MEMBRANE_SEGMENTS`] steps of θ, steps of
    /// [`MEMBRANE_STEP_S`] sampled every 50 ns, up
    /// to the collapse or until the mean wall is under a tenth of the
    /// rupture thickness (every wall has broken by then); None for a
    /// uniform or frozen wall or without an expanding shell.
    fn integrate_membrane(&self) -> Option<Membrane> {
        let p = &self.params;
        let [d1, d2] = p.thinnest_walls.pole_modes();
        let v0 = self.transverse.v0_m_s;
        if !p.walls_evolve || v0 <= 0.0 || (d1 == 0.0 && d2 == 0.0) {
            return None;
        }
        let wall = |c: f64| (1.0 - d1 * c - d2 * 0.5 * (3.0 * c * c - 1.0)).max(1e-3);
        let setup = MembraneSetup {
            radius_m: p.radius_m,
            density_kg_m3: p.density_kg_m3,
            surface_tension_n_m: p.surface_tension_n_m,
            speed_m_s: v0,
        };
        let end = self
            .collapse_s
            .min(self.time_mean_wall_below(0.1 * p.rupture_thickness_m));
        Some(Membrane::integrate(
            setup,
            wall,
            MEMBRANE_SEGMENTS,
            MEMBRANE_STEP_S,
            end.min(100e-6),
            50e-9,
        ))
    }

    /// When the round shell's mean wall R0³/(3R²) first falls below `h`
    /// (s; infinite if it never does).
    fn time_mean_wall_below(&self, h: f64) -> f64 {
        let o = &self.transverse;
        let r_thin = (o.r0_m.powi(3) / (3.0 * h)).sqrt();
        if o.max_radius() <= r_thin {
            return f64::INFINITY;
        }
        // R = R_max sin(ωt + φ), φ = atan2(R0, v0/ω).
        let phi = o.r0_m.atan2(o.v0_m_s / o.omega);
        ((r_thin / o.max_radius()).asin() - phi).max(0.0) / o.omega
    }

    /// Taylor–Culick hole speed √(2σ/(ρh)) in a wall of thickness h (m/s).
    fn taylor_culick(&self, h: f64) -> f64 {
        (2.0 * self.params.surface_tension_n_m / (self.params.density_kg_m3 * h)).sqrt()
    }

    /// When `half` breaks: the first time (before collapse) holes in its
    /// thinnest wall outrun the expansion (any hole does while the shell
    /// falls back) or it is thinner than the rupture thickness.
    fn breakup_of(&self, half: Half) -> Option<f64> {
        let end = self.collapse_s.min(100e-6);
        let mut t = 1e-9;
        while t < end {
            let v_exp = self.transverse.velocity(t).max(0.0);
            let h = self.thinnest_wall(t, half);
            if h < self.params.rupture_thickness_m
                || (self.taylor_culick(h) > v_exp && h < self.params.hole_gate_m)
            {
                return Some(t);
            }
            t += 1e-9;
        }
        None
    }

    /// The halves' break-ups: a half that breaks strictly before the other
    /// (time, half), and the time the shell is gone (both broken); a half
    /// that breaks while the other never does is the first and there is no
    /// last.
    fn find_breakups(&self) -> (Option<(f64, Half)>, Option<f64>) {
        let q = &self.params.thinnest_walls;
        let front = self.breakup_of(Half::Front);
        // Equal walls break together: one search.
        let rear = if q.rear == q.front {
            front
        } else {
            self.breakup_of(Half::Rear)
        };
        match (front, rear) {
            (Some(f), Some(r)) if f == r => (None, Some(f)),
            (Some(f), Some(r)) if r < f => (Some((r, Half::Rear)), Some(f)),
            (Some(f), Some(r)) => (Some((f, Half::Front)), Some(r)),
            (Some(f), None) => (Some((f, Half::Front)), None),
            (None, Some(r)) => (Some((r, Half::Rear)), None),
            (None, None) => (None, None),
        }
    }

    /// The half that broke first, and when, if one did.
    pub fn half_breakup(&self) -> Option<(f64, Half)> {
        self.half_breakup.as_ref().map(|(t, h, _)| (*t, *h))
    }

    /// [`Self::fragments_at`] of `half` only (its samples: the rear's at
    /// x ≥ the centre, their radii scaled to hold half the volume), all
    /// with `None`.
    fn fragments_of(&self, t: f64, half: Option<Half>) -> Vec<Fragment> {
        let all = self.fragments_at(t);
        let Some(half) = half else {
            return all;
        };
        let centre = self.params.centre_velocity_m_s * t;
        let n = all.len();
        let mine: Vec<Fragment> = all
            .into_iter()
            .filter(|f| (f.position_m.x >= centre) == (half == Half::Rear))
            .collect();
        // An odd sample count puts the middle sample on the rear side.
        let scale = (0.5 * n as f64 / mine.len().max(1) as f64).cbrt();
        mine.into_iter()
            .map(|f| Fragment {
                radius_m: f.radius_m * scale,
                ..f
            })
            .collect()
    }

    /// Fragments from the shell at t: d = 1.9 l_RT, l_RT = √(σ/(ρ|R̈|)),
    /// placed on the shell on a Fibonacci lattice with the shell's local
    /// velocity (each point moves with its semi-axes).
    fn fragments_at(&self, t: f64) -> Vec<Fragment> {
        let p = &self.params;
        let accel = (self.transverse.omega.powi(2) * self.transverse.radius(t)).max(1e-9);
        let l_rt = (p.surface_tension_n_m / (p.density_kg_m3 * accel)).sqrt();
        let radius = 0.5 * 1.9 * l_rt;
        // What the ring and the jets take does not become cap fragments.
        let jets: f64 = self.jets.iter().map(|j| j.volume_m3).sum();
        let volume = self.volume() * (1.0 - p.ring_mass_fraction) - jets;
        let n_real = volume / (4.0 / 3.0 * std::f64::consts::PI * radius.powi(3));
        let n = (n_real.round() as usize).clamp(1, MAX_FRAGMENTS);
        // Fewer samples than real drops: each sample keeps its share of volume.
        let radius = (volume / n as f64 / (4.0 / 3.0 * std::f64::consts::PI)).cbrt();
        let (f, r, b) = self.axes(t);
        let kappa = self.rear_shape(t);
        let (_, [uf, ur, ub]) = self.membrane_offsets(t);
        let (vf, vr, vb) = (
            self.front.velocity(t) + uf,
            if self.rear.v0_m_s > 0.0 {
                self.rear.velocity(t) + ur
            } else {
                0.0
            },
            self.transverse.velocity(t) + ub,
        );
        let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        let halves = [self.lobe_half(t, false), self.lobe_half(t, true)];
        (0..n)
            .map(|k| {
                let c = 1.0 - 2.0 * (k as f64 + 0.5) / n as f64; // cos θ from +x
                let s = (1.0 - c * c).sqrt();
                let phi = golden * k as f64;
                let (a, va, s) = if c >= 0.0 {
                    (r, vr, rear_profile(c, kappa))
                } else {
                    (f, vf, s)
                };
                // The polarisation lobes: b̄ + δ cos 2(φ − α), and its rate,
                // δ the half's (front, rear).
                let (lobe, lobe_rate) = halves[usize::from(c >= 0.0)];
                let m2 = (2.0 * (phi - p.e_field_angle_rad)).cos();
                let (bk, vbk) = (b + lobe * m2, vb + lobe_rate * m2);
                let dir = DVec3::new(c * a, s * bk * phi.cos(), s * bk * phi.sin());
                let vel = DVec3::new(c * va, s * vbk * phi.cos(), s * vbk * phi.sin());
                Fragment {
                    position_m: dir + DVec3::X * p.centre_velocity_m_s * t,
                    velocity_m_s: vel + DVec3::X * p.centre_velocity_m_s,
                    radius_m: radius,
                }
            })
            .collect()
    }

    /// The break-up time, if the shell breaks up before collapsing.
    pub fn breakup_time(&self) -> Option<f64> {
        self.breakup.as_ref().map(|(t, _)| *t)
    }

    /// The time the shell ends as a drop (R back at R0), if it does not
    /// break up first.
    pub fn collapse_time(&self) -> f64 {
        self.collapse_s
    }

    /// When the transverse semi-axis is largest, t_max (s): the shell
    /// turns back after it.
    pub fn transverse_time_of_max(&self) -> f64 {
        self.transverse.time_of_max()
    }

    /// The droplet at time t after the pulse (s).
    pub fn body_at(&self, t: f64) -> LateTimeBody {
        let centre = DVec3::X * self.params.centre_velocity_m_s * t;
        if let Some((tb, frags)) = &self.breakup
            && t >= *tb
        {
            let mut pieces: Vec<Fragment> = frags
                .iter()
                .map(|f| Fragment {
                    position_m: f.position_m + f.velocity_m_s * (t - tb),
                    ..*f
                })
                .collect();
            if let Some(ring) = &self.ring {
                pieces.extend(ring.pieces(t));
            }
            return LateTimeBody::Fragments(pieces);
        }
        let broken = self
            .half_breakup
            .as_ref()
            .filter(|(th, _, _)| t >= *th)
            .map(|(_, h, _)| *h);
        if t >= self.collapse_s {
            // What is left of a shell that lost a half: half the volume.
            let left = if broken.is_some() { 0.5 } else { 1.0 };
            return LateTimeBody::Collapsed {
                centre_m: centre,
                radius_m: self.params.radius_m * f64::cbrt(left),
            };
        }
        let (f, r, b) = self.axes(t);
        // A half that broke first is gone from the shell (its fragments
        // are in `detached_at`); the other stays open at x = 0.
        let (f, r) = match broken {
            Some(Half::Front) => (0.0, r),
            Some(Half::Rear) => (f, 0.0),
            None => (f, r),
        };
        LateTimeBody::Shell {
            centre_m: centre,
            front_m: f.max(0.0),
            rear_m: r.max(0.0),
            transverse_m: b.max(0.0),
            rear_shape: self.rear_shape(t),
            thickness_m: self.thickness(t),
            front_ellipticity: self.transverse_ellipticity(t),
            rear_ellipticity: self.rear_ellipticity(t),
            e_field: self.params.e_field(),
        }
    }

    /// The polarisation lobes as the ℓ = 2 and ℓ = 3 membrane modes
    /// ([`ShellMode`]; [`super::lobe_modes`]) on the transverse oscillator,
    /// started at t = 0 with δ = 0, the rates of [`initial_rates`] (δ̇₂ =
    /// ε v̄ when the rear rim's contrast is the front's) and no flow along
    /// the shell; None for a mode without a rate, both without an
    /// expanding shell.
    fn integrate_lobes(&self) -> (Option<ShellMode>, Option<ShellMode>) {
        let p = &self.params;
        let (eps_f, v) = (p.transverse_contrast, self.transverse.v0_m_s);
        let eps_r = p.rear_transverse_contrast.unwrap_or(eps_f);
        if v <= 0.0 {
            return (None, None);
        }
        let (rate2, rate3) = initial_rates(eps_f, eps_r, v);
        let base = |t: f64| (self.transverse.radius(t), self.transverse.velocity(t));
        let end = self.collapse_s.min(100e-6);
        let mode = |degree: u32, rate: f64| {
            (rate != 0.0).then(|| {
                ShellMode::integrate(
                    degree,
                    self.transverse.omega,
                    base,
                    [0.0, rate, 0.0, 0.0],
                    end,
                    1e-9,
                )
            })
        };
        (mode(2, rate2), mode(3, rate3))
    }

    /// One half's lobe amplitude δ(t) (m) and its rate (m/s) (front, or
    /// `rear`): the half's transverse radius is b̄(t) + δ(t) cos 2φ at the
    /// equator (module doc); from the
    /// ℓ = 2 and ℓ = 3 modes ([`half_lobe`]). After a mode's jets have
    /// formed its crests are the jets: that mode is gone from the shell.
    fn lobe_half(&self, t: f64, rear: bool) -> (f64, f64) {
        let at = |mode: &Option<ShellMode>, onset: Option<f64>| match mode {
            Some(m) if !onset.is_some_and(|o| t >= o) => {
                let [d, dd, _] = m.at(t);
                (d, dd)
            }
            _ => (0.0, 0.0),
        };
        let (l2, l3) = (
            at(&self.lobes, self.jet_onsets[0]),
            at(&self.lobes_l3, self.jet_onsets[1]),
        );
        (half_lobe(l2.0, l3.0, rear), half_lobe(l2.1, l3.1, rear))
    }

    /// The lobes' fractional mass excess −D(t) at their crest (0 without
    /// lobes): the share of extra mass the tension has drawn along the
    /// shell into them.
    pub fn lobe_mass_excess(&self, t: f64) -> f64 {
        self.lobes.as_ref().map_or(0.0, |m| -m.at(t)[2])
    }

    /// The first time the lobes hold half again the mean mass per solid
    /// angle (|D| = 1/2), where the linear lobe model stops applying and
    /// the seed's "convexities" would begin; None if it does not happen
    /// before the shell ends.
    pub fn lobe_nonlinear_s(&self) -> Option<f64> {
        Self::nonlinear_onset(&self.lobes, self.breakup_time().unwrap_or(self.collapse_s))
    }

    /// The same for the ℓ = 3 lobes (|D₃| = 1/2, Y₃ being 1 at its
    /// crests); None without them.
    pub fn l3_lobe_nonlinear_s(&self) -> Option<f64> {
        Self::nonlinear_onset(
            &self.lobes_l3,
            self.breakup_time().unwrap_or(self.collapse_s),
        )
    }

    /// The first time `mode` reaches |D| = 1/2, if before `end`.
    fn nonlinear_onset(mode: &Option<ShellMode>, end: f64) -> Option<f64> {
        mode.as_ref()
            .and_then(|m| m.first_divergence_above(0.5))
            .filter(|t| *t < end)
    }

    /// Ellipticity η(t) = δ(t)/b̄(t) of the front half's cross-section
    /// (clamped to ±0.9); the whole shell's when the rear rim's contrast
    /// is the front's.
    pub fn transverse_ellipticity(&self, t: f64) -> f64 {
        self.half_ellipticity(t, false)
    }

    /// The same for the rear half.
    pub fn rear_ellipticity(&self, t: f64) -> f64 {
        self.half_ellipticity(t, true)
    }

    fn half_ellipticity(&self, t: f64, rear: bool) -> f64 {
        let b = self.transverse.radius(t);
        if b <= 0.0 {
            return 0.0;
        }
        (self.lobe_half(t, rear).0 / b).clamp(-0.9, 0.9)
    }

    /// Rear over front extent along the laser axis at t (the seed's
    /// morphology measure: elongated rear shells at high intensity).
    pub fn rear_to_front_ratio(&self, t: f64) -> f64 {
        let (f, r, _) = self.axes(t.min(self.breakup_time().unwrap_or(t)));
        r.max(0.0) / f.max(1e-12)
    }
}

/// The rear half's radius over b at u = x/a_r: √((1 − u)(1 + κu)).
pub fn rear_profile(u: f64, kappa: f64) -> f64 {
    ((1.0 - u) * (1.0 + kappa * u)).max(0.0).sqrt()
}

/// Area (m²) of half a spheroid with axial semi-axis a and equatorial b:
/// prolate (e² = 1 − b²/a²) πb² + πab·asin(e)/e, oblate (e² = 1 − a²/b²)
/// πb² + (πa²/2e)·ln((1 + e)/(1 − e)), 2πb² for the sphere.
pub fn half_spheroid_area(a: f64, b: f64) -> f64 {
    let pi = std::f64::consts::PI;
    if a <= 0.0 || b <= 0.0 {
        return pi * b.max(0.0).powi(2);
    }
    if a > b {
        let e = (1.0 - (b / a).powi(2)).sqrt();
        if e < 1e-6 {
            return 2.0 * pi * b * b;
        }
        pi * b * b + pi * a * b * e.asin() / e
    } else {
        let e = (1.0 - (a / b).powi(2)).sqrt();
        if e < 1e-6 {
            return 2.0 * pi * b * b;
        }
        pi * b * b + pi * a * a / (2.0 * e) * ((1.0 + e) / (1.0 - e)).ln()
    }
}

/// Area (m²) of the rear half of tip a and rim b with shape κ: the
/// half-spheroid for κ = 1, otherwise the surface of revolution of ρ =
/// b·[`rear_profile`] summed over 256 frusta with nodes clustered at the
/// tip (u = 1 − (1 − k/N)²), where ρ' diverges.
pub fn rear_half_area(a: f64, b: f64, kappa: f64) -> f64 {
    if kappa == 1.0 {
        return half_spheroid_area(a, b);
    }
    const N: usize = 256;
    let point = |k: usize| {
        let u = 1.0 - (1.0 - k as f64 / N as f64).powi(2);
        (u * a, b * rear_profile(u, kappa))
    };
    (0..N)
        .map(|k| {
            let ((x0, r0), (x1, r1)) = (point(k), point(k + 1));
            std::f64::consts::PI * (r0 + r1) * (x1 - x0).hypot(r1 - r0)
        })
        .sum()
}

/// κ of the rear half at t (module doc, "Rear shape"): the rear surface of
/// a droplet of radius `r0_m` moves radially at v(θ) = v_b + (v_r −
/// v_b)·2^(−(θ/θ_s)²) (θ from the rear pole, θ_s = `cap_half_angle_rad`);
/// its points at t, scaled by the tip (θ = 0) and rim (θ = 90°) radii,
/// give ρ̂ at x̂ = ½, and κ = 4ρ̂² − 2, clamped to [−1, 1].
pub fn rear_shape_kappa(r0_m: f64, v_b: f64, v_r: f64, cap_half_angle_rad: f64, t: f64) -> f64 {
    const N: usize = 128;
    let cap = cap_half_angle_rad.max(1e-3);
    let point = |k: usize| {
        let th = k as f64 / N as f64 * std::f64::consts::FRAC_PI_2;
        let r = r0_m + (v_b + (v_r - v_b) * 2f64.powf(-(th / cap).powi(2))) * t.max(0.0);
        (r * th.cos(), r * th.sin())
    };
    let (a, b) = (point(0).0, point(N).1);
    let mut rho = (0.75f64).sqrt();
    for k in 0..N {
        let ((x0, y0), (x1, y1)) = (point(k), point(k + 1));
        let (u0, u1) = (x0 / a, x1 / a);
        if u0 >= 0.5 && u1 <= 0.5 && u0 > u1 {
            let f = (u0 - 0.5) / (u0 - u1);
            rho = (y0 + f * (y1 - y0)) / b;
            break;
        }
    }
    (4.0 * rho * rho - 2.0).clamp(-1.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn osc(v0: f64) -> Oscillator {
        Oscillator {
            r0_m: 24.5e-6,
            v0_m_s: v0,
            omega: LateTimeParams::tin(24.5e-6, v0, 0.0).omega(),
        }
    }

    /// PHYSICS.md §7's table for R0 = 24.5 µm (σ = 0.55 N/m; its m = 4.20e-10
    /// kg is ρ = 6820, Table I's 6824):
    /// ω = 2.565e5 1/s; v0 = 10 m/s: R_max 46.1 µm, t_max 3.94 µs,
    /// t_collapse 10.06 µs; v0 = 50 m/s: 196.5 µm, 5.64 µs, 11.76 µs.
    #[test]
    fn the_oscillator_matches_the_tabulated_shell_times() {
        let o = osc(10.0);
        assert!((o.omega / 2.565e5 - 1.0).abs() < 1e-3, "{}", o.omega);
        for (v0, rmax, tmax, tc) in [
            (10.0, 46.1e-6, 3.94e-6, 10.06e-6),
            (50.0, 196.5e-6, 5.64e-6, 11.76e-6),
        ] {
            let o = osc(v0);
            assert!(
                (o.max_radius() / rmax - 1.0).abs() < 2e-3,
                "{v0}: {}",
                o.max_radius()
            );
            assert!(
                (o.time_of_max() / tmax - 1.0).abs() < 3e-3,
                "{v0}: {}",
                o.time_of_max()
            );
            assert!(
                (o.collapse_time() / tc - 1.0).abs() < 2e-3,
                "{v0}: {}",
                o.collapse_time()
            );
            // The closed forms agree with the motion itself.
            assert!((o.radius(o.time_of_max()) - o.max_radius()).abs() < 1e-12);
            assert!(o.velocity(o.time_of_max()).abs() < 1e-6);
            assert!(o.radius(o.collapse_time()).abs() < 1e-12);
        }
        // m R'' = -16 pi sigma R: the second derivative by finite differences.
        let o = osc(20.0);
        let (t, dt) = (2e-6, 1e-9);
        let acc = (o.radius(t + dt) - 2.0 * o.radius(t) + o.radius(t - dt)) / dt / dt;
        let m = 4.0 / 3.0 * std::f64::consts::PI * 6824.0 * 24.5e-6f64.powi(3);
        assert!((acc * m / (-16.0 * std::f64::consts::PI * 0.55 * o.radius(t)) - 1.0).abs() < 1e-4);
    }

    /// The section along E starts as the oscillator at v̄(1 + ε) and
    /// across it at v̄(1 − ε) (to 1e-4 at 0.1 µs), then stays between the
    /// round section and those oscillators (the ℓ = 2 curvature restores
    /// the lobes) while mass flows into the lobes; at break-up the
    /// fragments near E sit on the along-E radius b̄(1 + η) and move at
    /// ḃ̄ + δ̇.
    #[test]
    fn the_polarisation_lobes_are_the_membrane_mode() {
        let (v, eps, alpha) = (120.0, 0.25, 0.4);
        let m = LateTimeModel::new(
            LateTimeParams::tin(24.5e-6, v, 200.0).with_transverse_contrast(eps, alpha),
        );
        let (along, across, round) = (osc(v * (1.0 + eps)), osc(v * (1.0 - eps)), osc(v));
        for t in [0.1e-6, 0.5e-6, 1e-6] {
            let LateTimeBody::Shell {
                transverse_m: b,
                front_ellipticity: eta,
                rear_ellipticity,
                e_field,
                ..
            } = m.body_at(t)
            else {
                panic!("a shell at {t}");
            };
            // Without a rear contrast of its own, both halves are alike.
            assert_eq!(rear_ellipticity, eta);
            assert!((b / round.radius(t) - 1.0).abs() < 1e-12, "{t}");
            let (b_e, b_p) = (b * (1.0 + eta), b * (1.0 - eta));
            if t == 0.1e-6 {
                assert!((b_e / along.radius(t) - 1.0).abs() < 1e-4, "{t}: {b_e}");
                assert!((b_p / across.radius(t) - 1.0).abs() < 1e-4, "{t}: {b_p}");
            } else {
                assert!(b < b_e && b_e < along.radius(t), "{t}: {b_e}");
                assert!(b > b_p && b_p > across.radius(t), "{t}: {b_p}");
            }
            assert!(
                m.lobe_mass_excess(t) > 0.0,
                "{t}: mass flows into the lobes"
            );
            assert!((e_field - DVec3::new(0.0, alpha.cos(), alpha.sin())).length() < 1e-15);
        }
        let tb = m.breakup_time().expect("120 m/s breaks up");
        let (lobe, lobe_rate) = m.lobe_half(tb, false);
        let (want_r, want_v) = (round.radius(tb) + lobe, round.velocity(tb) + lobe_rate);
        let LateTimeBody::Fragments(frags) = m.body_at(tb) else {
            panic!()
        };
        let e = m.params.e_field();
        let near_e: Vec<_> = frags
            .iter()
            .filter(|f| {
                let t = DVec3::new(0.0, f.position_m.y, f.position_m.z);
                f.position_m.x.abs() < 0.05 * t.length() && t.normalize().dot(e).abs() > 0.999
            })
            .collect();
        assert!(!near_e.is_empty());
        for f in near_e {
            let t = DVec3::new(0.0, f.position_m.y, f.position_m.z).length();
            assert!((t / want_r - 1.0).abs() < 0.01, "{t} vs {want_r}");
            let vt = DVec3::new(0.0, f.velocity_m_s.y, f.velocity_m_s.z).length();
            assert!((vt / want_v - 1.0).abs() < 0.01, "{vt} vs {want_v}");
        }
        // No contrast: a round section.
        let plain = LateTimeModel::new(LateTimeParams::tin(24.5e-6, v, 200.0));
        assert_eq!(plain.transverse_ellipticity(1e-6), 0.0);
        assert_eq!(plain.lobe_nonlinear_s(), None);
    }

    /// A slow, collapsing shell (10 m/s, ε = 0.3): the tension draws half
    /// again the mean mass into the lobes after about 4 µs, before the
    /// shell is back at R0 (7.9 µs): the linear model ends where the seed
    /// sees convexities grow into jets at low intensity (from about 4 µs).
    #[test]
    fn a_collapsing_polarised_shell_gathers_its_mass_into_the_lobes() {
        let m = LateTimeModel::new(
            LateTimeParams::tin(24.5e-6, 10.0, 0.0).with_transverse_contrast(0.3, 0.0),
        );
        assert!(m.breakup_time().is_none());
        let t = m.lobe_nonlinear_s().expect("the lobes go nonlinear");
        assert!(
            t > 3e-6 && t < m.collapse_time(),
            "{t} (collapse {})",
            m.collapse_time()
        );
        assert!((m.lobe_mass_excess(t) - 0.5).abs() < 0.01);
    }

    /// A polarised shell whose lobes' crest still moves outwards at their
    /// nonlinear onset (18 m/s, ε = 0.7) throws two jets along ±E that
    /// stand out of the collapsed drop; a slow, weakly polarised one (10
    /// m/s, ε = 0.3) has its crest falling back faster than the shell (u <
    /// ḃ̄ at the onset) and throws none, nor does an unpolarised one.
    #[test]
    fn only_crests_that_outrun_the_collapse_become_jets() {
        let r0 = 24.5e-6;
        let angle = std::f64::consts::FRAC_PI_2; // E along z
        let m = LateTimeModel::new(
            LateTimeParams::tin(r0, 18.0, 0.0).with_transverse_contrast(0.7, angle),
        );
        let tn = m.lobe_nonlinear_s().expect("nonlinear lobes");
        assert_eq!(m.jets().len(), 2);
        for j in m.jets() {
            assert_eq!(j.formed_s, tn);
            assert!(
                j.direction.dot(DVec3::Z).abs() > 1.0 - 1e-12,
                "{}",
                j.direction
            );
            assert!(j.launch_speed_m_s > 0.0);
        }
        // After the collapse: a drop of R0 and the jets beyond it.
        let t = 10e-6;
        assert!(t > m.collapse_time());
        let pieces = m.jets_at(t);
        let reach = pieces
            .iter()
            .map(|f| f.position_m.z.abs() + f.radius_m)
            .fold(0.0, f64::max);
        assert!(reach > r0 + 20e-6, "{reach}");
        assert!(pieces.iter().all(|f| f.position_m.y.abs() < 1e-12));
        // The shell is round once its lobes are the jets.
        assert_eq!(m.transverse_ellipticity(tn + 1e-7), 0.0);
        assert!(m.transverse_ellipticity(tn - 1e-7).abs() > 0.05);

        let slow = LateTimeModel::new(
            LateTimeParams::tin(r0, 10.0, 0.0).with_transverse_contrast(0.3, 0.0),
        );
        assert!(slow.lobe_nonlinear_s().is_some());
        assert!(slow.jets().is_empty());
        assert!(slow.jets_at(7e-6).is_empty());
        let plain = LateTimeModel::new(LateTimeParams::tin(r0, 18.0, 0.0));
        assert!(plain.jets().is_empty());
    }

    /// Opposite rim contrasts (the SPH's cruciform signature) are the
    /// ℓ = 3 lobes alone: each half's section starts at its own rim's
    /// oscillators v̄(1 ± ε) (to 1e-4 at 0.1 µs), the front half stretched
    /// across E and the rear half along it.
    #[test]
    fn opposite_rim_contrasts_stretch_the_halves_opposite_ways() {
        let (v, eps) = (60.0, 0.3);
        let m = LateTimeModel::new(
            LateTimeParams::tin(24.5e-6, v, 0.0)
                .with_transverse_contrast(-eps, 0.0)
                .with_rear_transverse_contrast(Some(eps)),
        );
        assert!(m.lobes.is_none() && m.lobes_l3.is_some());
        let t = 0.1e-6;
        let b = m.transverse.radius(t);
        let (front, rear) = (m.transverse_ellipticity(t), m.rear_ellipticity(t));
        assert!((b * (1.0 + front) / osc(v * (1.0 - eps)).radius(t) - 1.0).abs() < 1e-4);
        assert!((b * (1.0 + rear) / osc(v * (1.0 + eps)).radius(t) - 1.0).abs() < 1e-4);
        assert!(
            front < -0.01 && (front + rear).abs() < 1e-12,
            "{front} {rear}"
        );
        // A rear contrast equal to the front's is the ℓ = 2 model.
        let same = LateTimeModel::new(
            LateTimeParams::tin(24.5e-6, v, 0.0)
                .with_transverse_contrast(eps, 0.0)
                .with_rear_transverse_contrast(Some(eps)),
        );
        let l2 = LateTimeModel::new(
            LateTimeParams::tin(24.5e-6, v, 0.0).with_transverse_contrast(eps, 0.0),
        );
        assert!(same.lobes_l3.is_none());
        for t in [0.5e-6, 2e-6] {
            assert_eq!(same.transverse_ellipticity(t), l2.transverse_ellipticity(t));
            assert_eq!(same.rear_ellipticity(t), l2.transverse_ellipticity(t));
        }
    }

    /// The ℓ = 3 lobes' four jets (Grigoryev et al.'s cruciform): at the
    /// onset |D₃| = 1/2, 54.7° from the axis, the front pair across E and
    /// the rear pair along it (δ₃ > 0), each of [`jet_volume_l3`]; the
    /// front pair outruns the collapse and reaches beyond R0 + 20 µm at
    /// 10 µs. The jets and the shell's fragments keep the droplet's volume.
    #[test]
    fn the_l3_lobes_throw_four_jets_across_and_along_e() {
        let r0 = 24.5e-6;
        let m = LateTimeModel::new(
            LateTimeParams::tin(r0, 15.0, 0.0)
                .with_transverse_contrast(-0.7, 0.0)
                .with_rear_transverse_contrast(Some(0.7)),
        );
        let tn = m.l3_lobe_nonlinear_s().expect("nonlinear ℓ = 3 lobes");
        assert!(m.lobe_nonlinear_s().is_none());
        assert_eq!(m.jets().len(), 4);
        let [_, _, d] = m.lobes_l3.as_ref().unwrap().at(tn);
        let c = 1.0 / 3f64.sqrt();
        for j in m.jets() {
            assert_eq!(j.formed_s, tn);
            assert!((j.volume_m3 / jet_volume_l3(m.volume(), d) - 1.0).abs() < 1e-12);
            let k = j.direction;
            assert!((k.x.abs() - c).abs() < 1e-12, "{k}");
            if k.x > 0.0 {
                assert!(k.z.abs() < 1e-12, "rear jets along E (y): {k}");
            } else {
                assert!(k.y.abs() < 1e-12, "front jets across E: {k}");
            }
        }
        let front_reach = m
            .jets_at(10e-6)
            .iter()
            .filter(|f| f.position_m.x < 0.0)
            .map(|f| f.position_m.length() + f.radius_m)
            .fold(0.0, f64::max);
        assert!(front_reach > r0 + 20e-6, "{front_reach}");
        // The section is round (both halves) once the lobes are jets.
        assert_eq!(m.rear_ellipticity(tn + 1e-7), 0.0);
        assert!(m.rear_ellipticity(tn - 1e-7).abs() > 0.05);
        // Volume: a faster shell that throws ℓ = 3 jets and breaks up.
        let fast = LateTimeModel::new(
            LateTimeParams::tin(r0, 85.0, 0.0)
                .with_transverse_contrast(-0.31, 0.0)
                .with_rear_transverse_contrast(Some(0.22)),
        );
        let tb = fast.breakup_time().expect("85 m/s breaks up");
        assert!(fast.jets().len() == 4 && fast.jets()[0].formed_s < tb);
        let LateTimeBody::Fragments(f) = fast.body_at(tb + 1e-7) else {
            panic!("fragments after break-up")
        };
        let ball = |r: f64| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        let shell: f64 = f.iter().map(|x| ball(x.radius_m)).sum();
        let jets: f64 = fast.jets().iter().map(|j| j.volume_m3).sum();
        assert!(((shell + jets) / ball(r0) - 1.0).abs() < 1e-9);
    }

    /// The base of a tilted jet is where its ray leaves the shell: the
    /// sphere's radius for a round shell, the prolate half-ellipsoid's
    /// closed form, and a point on the rear quadric ρ⊥² = b²(1 − u)(1 + κu)
    /// for a near-cone (κ < −0.9).
    #[test]
    fn a_ray_leaves_the_shell_on_its_quadric() {
        let t = 1e-6;
        let sphere = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 30.0, 30.0));
        let r = sphere.transverse.radius(t);
        for dir in [
            DVec3::new(0.6, 0.8, 0.0),
            DVec3::new(-0.6, 0.0, 0.8),
            DVec3::Y,
        ] {
            assert!((sphere.shell_radius_along(dir, t) / r - 1.0).abs() < 1e-12);
        }
        let d = DVec3::new(0.6, 0.8, 0.0);
        let long = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 30.0, 90.0));
        let (a, b) = (long.rear.radius(t), long.transverse.radius(t));
        let want = 1.0 / (d.x * d.x / (a * a) + d.y * d.y / (b * b)).sqrt();
        assert!((long.shell_radius_along(d, t) / want - 1.0).abs() < 1e-12);
        let t = 2e-6;
        let cone = LateTimeModel::new(
            LateTimeParams::tin(24.5e-6, 130.0, 500.0).with_rear_cap(Some(7.8f64.to_radians())),
        );
        let k = cone.rear_shape(t);
        assert!(k < -0.9, "{k}");
        let (a, b) = (cone.rear.radius(t), cone.transverse.radius(t));
        for d in [
            DVec3::new(0.6, 0.8, 0.0),
            DVec3::new(0.95, 0.0, 0.1).normalize(),
        ] {
            let rho = cone.shell_radius_along(d, t);
            let (u, perp) = (rho * d.x / a, rho * (d.y * d.y + d.z * d.z).sqrt());
            let on = b * b * (1.0 - u) * (1.0 + k * u);
            assert!((perp * perp / on - 1.0).abs() < 1e-9, "{d}: {perp} {on}");
            assert!((0.0..=1.0).contains(&u));
        }
    }

    /// The jets take their volume from the shell: a polarised shell that
    /// throws jets and later breaks up keeps the droplet's volume over its
    /// fragments and jets.
    #[test]
    fn jets_and_fragments_share_the_droplets_volume() {
        let m = LateTimeModel::new(
            LateTimeParams::tin(24.5e-6, 20.0, 0.0).with_transverse_contrast(0.9, 0.0),
        );
        let tb = m.breakup_time().expect("20 m/s breaks up");
        assert!(!m.jets().is_empty() && m.jets()[0].formed_s < tb);
        let LateTimeBody::Fragments(f) = m.body_at(tb + 1e-7) else {
            panic!("fragments after break-up")
        };
        let ball = |r: f64| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        let shell: f64 = f.iter().map(|x| ball(x.radius_m)).sum();
        let jets: f64 = m.jets().iter().map(|j| j.volume_m3).sum();
        assert!(((shell + jets) / ball(24.5e-6) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn a_spherical_shell_thins_as_r0_cubed_over_3r_squared() {
        let m = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 10.0, 10.0));
        let t = 1e-6;
        let r = m.transverse.radius(t);
        let h = m.thickness(t);
        // The spheroid's closed-form area is exact for a sphere.
        assert!(
            (h / (24.5e-6f64.powi(3) / (3.0 * r * r)) - 1.0).abs() < 1e-9,
            "{h}"
        );
    }

    #[test]
    fn slow_shells_collapse_and_fast_ones_break_up_keeping_volume() {
        let slow = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 5.0, 5.0));
        assert!(slow.breakup_time().is_none(), "5 m/s: the shell collapses");
        assert!(matches!(slow.body_at(9e-6), LateTimeBody::Collapsed { .. }));
        assert!(matches!(slow.body_at(2e-6), LateTimeBody::Shell { .. }));
        let fast = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 100.0, 200.0));
        let tb = fast.breakup_time().expect("100 m/s: the shell breaks up");
        assert!(tb < fast.collapse_time());
        let LateTimeBody::Fragments(f) = fast.body_at(tb + 1e-6) else {
            panic!("fragments after break-up")
        };
        let v: f64 = f
            .iter()
            .map(|x| 4.0 / 3.0 * std::f64::consts::PI * x.radius_m.powi(3))
            .sum();
        let v0 = 4.0 / 3.0 * std::f64::consts::PI * 24.5e-6f64.powi(3);
        assert!((v / v0 - 1.0).abs() < 1e-9);
    }

    /// The rear half's area against closed forms: the cone (κ = −1)
    /// π b √(a² + b²), the hemisphere (κ = 1, a = b) 2πb², and the prolate
    /// half-spheroid (κ = 1, a > b) π b² + π a b asin(e)/e, e² = 1 − b²/a².
    #[test]
    fn the_rear_half_area_matches_closed_forms() {
        let (a, b) = (3.0e-5, 2.0e-5);
        let pi = std::f64::consts::PI;
        let cone = pi * b * (a * a + b * b).sqrt();
        let e = (1.0 - b * b / (a * a)).sqrt();
        let spheroid = pi * b * b + pi * a * b * e.asin() / e;
        // Oblate half (axis b < equator a), from the prolate one's partner
        // formula written independently: π a² + π b² atanh(e)/e.
        let oblate = pi * a * a + pi * b * b * e.atanh() / e;
        // The frusta sum (κ just below 1) and the closed forms.
        let k1 = 1.0 - 1e-12;
        for (got, want, what) in [
            (rear_half_area(a, b, -1.0), cone, "cone"),
            (rear_half_area(b, b, k1), 2.0 * pi * b * b, "hemisphere"),
            (rear_half_area(a, b, k1), spheroid, "half-spheroid"),
            (half_spheroid_area(a, b), spheroid, "closed-form prolate"),
            (half_spheroid_area(b, a), oblate, "closed-form oblate"),
            (rear_half_area(b, a, k1), oblate, "oblate"),
        ] {
            assert!((got / want - 1.0).abs() < 2e-4, "{what}: {got} vs {want}");
        }
        // Between the two, the area falls monotonically with κ.
        let areas: Vec<f64> = [-1.0, -0.5, 0.0, 0.5, 1.0]
            .iter()
            .map(|&k| rear_half_area(a, b, k))
            .collect();
        assert!(areas.windows(2).all(|w| w[0] < w[1]), "{areas:?}");
    }

    /// κ of a ballistic rear surface: a uniform velocity keeps the sphere
    /// (κ = 1 at any cap); a wide cap gives the ellipsoid; a narrow cap
    /// driven faster than the rim a cone; t = 0 is the undisturbed sphere.
    #[test]
    fn the_rear_shape_goes_from_ellipsoid_to_cone_as_the_cap_narrows() {
        let r0 = 24.5e-6;
        let deg = |d: f64| d.to_radians();
        assert!((rear_shape_kappa(r0, 50.0, 50.0, deg(10.0), 2e-6) - 1.0).abs() < 1e-3);
        assert!((rear_shape_kappa(r0, 130.0, 500.0, deg(10.0), 0.0) - 1.0).abs() < 1e-3);
        // The seed's velocities at 7.3e13 W/cm^2 (front 130, rear 500 m/s)
        // with the cap half-angles the SPH gives at R/dx = 20: 37 deg at
        // 7.3e13, 7.8 deg at 4e13 W/cm^2 (README, "Shadowgraphs").
        let wide = rear_shape_kappa(r0, 130.0, 500.0, deg(37.0), 2e-6);
        let narrow = rear_shape_kappa(r0, 130.0, 500.0, deg(7.8), 2e-6);
        assert!(wide > 0.9, "wide cap: ellipsoid, kappa {wide}");
        assert!(narrow < -0.9, "narrow cap: cone, kappa {narrow}");
        let m =
            LateTimeModel::new(LateTimeParams::tin(r0, 130.0, 500.0).with_rear_cap(Some(deg(7.8))));
        let LateTimeBody::Shell { rear_shape, .. } = m.body_at(1e-6) else {
            panic!("a shell at 1 us")
        };
        assert!(rear_shape < 0.0, "{rear_shape}");
        // No cap given: the half-ellipsoid of before.
        let plain = LateTimeModel::new(LateTimeParams::tin(r0, 130.0, 500.0));
        assert_eq!(plain.rear_shape(1e-6), 1.0);
    }

    /// A shell that breaks up leaves its thick equatorial band as a ring
    /// in the transverse plane, expanding beyond the cap fragments' rim
    /// speed and later broken into drops that, with the caps' fragments,
    /// hold the droplet's volume; a slow shell collapses and leaves none
    /// (the seed's rear view: a ring at ≥ 1.8e13 W/cm², none at 1.1e13).
    #[test]
    fn a_breaking_shell_leaves_a_ring_and_a_collapsing_one_none() {
        let r0 = 24.5e-6;
        let m = LateTimeModel::new(LateTimeParams::tin(r0, 100.0, 200.0).with_ring(0.3));
        let tb = m.breakup_time().expect("100 m/s breaks up");
        let ring = m.ring().expect("a ring at break-up").clone();
        assert_eq!(ring.formed_s, tb);
        assert!((ring.radius_m - m.transverse.radius(tb)).abs() < 1e-15);
        let t = tb + 0.5 * (ring.breakup_s - tb);
        let LateTimeBody::Fragments(f) = m.body_at(t) else {
            panic!("fragments")
        };
        let (rr, _) = ring.motion(t);
        let on_ring = f
            .iter()
            .filter(|p| {
                p.position_m.x.abs() < 1e-12
                    && (p.position_m.y.hypot(p.position_m.z) - rr).abs() < 1e-12
            })
            .count();
        assert!(on_ring > 100, "{on_ring} ring pieces");
        let LateTimeBody::Fragments(after) = m.body_at(ring.breakup_s + 1e-6) else {
            panic!("fragments")
        };
        let pi = std::f64::consts::PI;
        let v: f64 = after
            .iter()
            .map(|x| 4.0 / 3.0 * pi * x.radius_m.powi(3))
            .sum();
        let v0 = 4.0 / 3.0 * pi * r0.powi(3);
        let drops = after.len() - m.breakup.as_ref().unwrap().1.len();
        // The caps' 70 % exactly, the ring's 30 % to one drop's share.
        assert!(
            (v / v0 - 1.0).abs() < 0.3 * 1.5 / drops as f64,
            "{v} of {v0}"
        );
        let slow = LateTimeModel::new(LateTimeParams::tin(r0, 5.0, 5.0).with_ring(0.3));
        assert!(slow.ring().is_none() && slow.breakup_time().is_none());
    }

    /// A wall thinner at the poles than on average (q < 1, held frozen)
    /// breaks there first: the round shell's threshold falls to v0 >
    /// ω√(qR0³/(3·1 µm) − R0²) (11.03 m/s at q = 1/2), while the mean
    /// wall it reports is the uniform one's.
    #[test]
    fn a_thin_pole_lowers_the_break_up_threshold() {
        let r0 = 24.5e-6;
        let w = LateTimeParams::tin(r0, 1.0, 1.0).omega();
        let v_crit = |q: f64| w * (q * r0.powi(3) / (3.0 * 1e-6) - r0 * r0).sqrt();
        let (q, v) = (0.5, v_crit(0.5));
        assert!((v - 11.03).abs() < 0.01, "{v}");
        let round = |v: f64, q: f64| {
            LateTimeModel::new(
                LateTimeParams::tin(r0, v, v)
                    .with_thinnest_wall(q)
                    .with_frozen_walls(),
            )
        };
        assert!(round(v - 0.02, q).breakup_time().is_none());
        assert!(round(v + 0.02, q).breakup_time().is_some());
        assert!(round(v + 0.02, 1.0).breakup_time().is_none());
        let (thin, uniform) = (round(v - 0.02, q), round(v - 0.02, 1.0));
        assert_eq!(thin.thickness(2e-6), uniform.thickness(2e-6));
        for half in [Half::Front, Half::Rear] {
            let ratio = thin.thinnest_wall(2e-6, half) / uniform.thickness(2e-6);
            assert!((ratio - q).abs() < 1e-12);
        }
        // Both halves break together: no half first.
        assert!(round(v + 0.02, q).half_breakup().is_none());
        // Out-of-range ratios are clamped, not taken.
        assert_eq!(
            LateTimeParams::tin(r0, v, v)
                .with_thinnest_wall(f64::NAN)
                .thinnest_walls
                .rear,
            1.0
        );
        assert_eq!(
            LateTimeParams::tin(r0, v, v)
                .with_thinnest_wall(0.0)
                .thinnest_walls
                .front,
            0.01
        );
        assert_eq!(
            LateTimeParams::tin(r0, v, v)
                .with_thinnest_wall(3.0)
                .thinnest_walls
                .rear,
            2.0
        );
    }

    /// The hole gate h_g sets the round shell's threshold: its thinnest
    /// wall qR0³/(3R_max²) falls under h_g if and only if v0 >
    /// ω√(qR0³/(3h_g) − R0²): 32.17 m/s at 0.3 µm, 16.82 m/s at the default
    /// 1 µm, 9.46 m/s at 2.5 µm for a uniform wall. The model breaks 0.02
    /// m/s above each and not 0.02 m/s below; out-of-range gates are
    /// clamped.
    #[test]
    fn the_hole_gate_sets_the_break_up_threshold() {
        let r0 = 24.5e-6;
        let w = LateTimeParams::tin(r0, 1.0, 1.0).omega();
        let v_crit = |h: f64| w * (r0.powi(3) / (3.0 * h) - r0 * r0).sqrt();
        let round =
            |v: f64, h: f64| LateTimeModel::new(LateTimeParams::tin(r0, v, v).with_hole_gate(h));
        for (h, want) in [(0.3e-6, 32.17), (1e-6, 16.82), (2.5e-6, 9.46)] {
            let v = v_crit(h);
            assert!((v - want).abs() < 0.01, "gate {h}: {v}");
            assert!(round(v - 0.02, h).breakup_time().is_none(), "gate {h}");
            let tb = round(v + 0.02, h).breakup_time().expect("breaks");
            // Near its maximum, where the expansion has almost stopped.
            let o = round(v + 0.02, h);
            assert!(
                tb < o.collapse_time() && o.transverse.velocity(tb) < 0.1 * v,
                "gate {h}: {tb}"
            );
        }
        assert_eq!(
            LateTimeParams::tin(r0, 1.0, 1.0).hole_gate_m,
            DEFAULT_HOLE_GATE_M
        );
        let p = LateTimeParams::tin(r0, 1.0, 1.0);
        assert_eq!(
            p.clone().with_hole_gate(1e-9).hole_gate_m,
            p.rupture_thickness_m
        );
        assert_eq!(p.clone().with_hole_gate(1.0).hole_gate_m, MAX_HOLE_GATE_M);
        assert_eq!(p.with_hole_gate(f64::NAN).hole_gate_m, DEFAULT_HOLE_GATE_M);
    }

    /// Uneven walls evolve (module doc) on the nonlinear membrane
    /// ([`super::membrane`]). At first each pole lags by the extra
    /// deceleration of its missing mass: the same tension on q of the
    /// mean mass per solid angle, δ ≈ −ω²(1/q − 1)(R0t²/2 + v0t³/6) (2 %
    /// at 0.3 µs), and its wall thickens. The drawn shell lags at the thin
    /// rear pole by that δ and widens at the equator (a 12 m/s shell at 2
    /// µs, rear 0.5 and front 0.9). So until the maximum a round shell's
    /// thin pole (q = 1/2) lies between q and the mean, and its break-up
    /// threshold between the frozen 11.03 m/s and the uniform 16.82 m/s;
    /// on the way back its pole thins below q. Its ring starts at the
    /// drawn equator.
    #[test]
    fn uneven_walls_lag_and_thicken_on_the_way_out_and_thin_on_the_way_back() {
        let r0 = 24.5e-6;
        let (v0, t) = (17.0, 0.3e-6);
        let walls = HalfWalls {
            rear: 0.4,
            front: 0.9,
        };
        let m = LateTimeModel::new(LateTimeParams::tin(r0, v0, v0).with_thinnest_walls(walls));
        let w = m.params.omega();
        let r = m.transverse.radius(t);
        for (half, q) in [(Half::Rear, 0.4), (Half::Front, 0.9)] {
            let (ratio, lag) = m.pole_wall_state(t, half).expect("an uneven wall");
            let expect = -w * w * (1.0 / q - 1.0) * (r0 * t * t / 2.0 + v0 * t.powi(3) / 6.0) / r;
            assert!(
                (lag / expect - 1.0).abs() < 0.02,
                "{half:?}: lag {lag} against {expect}"
            );
            let start = m.thinnest_wall_ratio(0.0, half);
            assert!(
                (start - q).abs() < 0.02 && ratio > start,
                "{half:?}: {start} {ratio}"
            );
        }
        // The drawn shell lags at the thin rear pole by the same δ and
        // widens at the thick equator.
        let m = LateTimeModel::new(LateTimeParams::tin(r0, 12.0, 12.0).with_thinnest_walls(
            HalfWalls {
                rear: 0.5,
                front: 0.9,
            },
        ));
        let frozen = LateTimeModel::new(m.params.clone().with_frozen_walls());
        let t3 = 2e-6;
        assert!(frozen.half_breakup().is_none_or(|(t, _)| t > t3));
        assert!(m.half_breakup().is_none_or(|(t, _)| t > t3));
        let shape = |m: &LateTimeModel| match m.body_at(t3) {
            LateTimeBody::Shell {
                rear_m,
                transverse_m,
                ..
            } => (rear_m, transverse_m),
            other => panic!("a shell at 2 us: {other:?}"),
        };
        let ((rear, across), (rear0, across0)) = (shape(&m), shape(&frozen));
        let (_, lag) = m.pole_wall_state(t3, Half::Rear).unwrap();
        let r3 = m.transverse.radius(t3);
        assert!(
            (rear - rear0 - lag * r3).abs() < 1e-12 * r0,
            "{rear} {rear0}"
        );
        assert!(lag < -0.03 && across > across0, "{lag} {across} {across0}");
        // A round shell at q = 1/2, above the frozen threshold (11.03 m/s)
        // and below the uniform one (16.82 m/s).
        let round = |v: f64| {
            LateTimeModel::new(
                LateTimeParams::tin(r0, v, v)
                    .with_thinnest_wall(0.5)
                    .with_ring(0.3),
            )
        };
        let slow = round(11.05);
        let t_max = slow.transverse_time_of_max();
        for k in 1..=20 {
            let q = slow.thinnest_wall_ratio(k as f64 / 20.0 * t_max, Half::Rear);
            assert!(q > 0.5 && q < 1.0, "{q} at {k}/20 of t_max");
        }
        let late = slow.thinnest_wall_ratio(0.95 * slow.collapse_time(), Half::Rear);
        assert!(late < 0.5, "{late} on the way back");
        assert!(
            slow.breakup_time().is_none(),
            "the lagging pole holds at 11.05 m/s"
        );
        let fast = round(16.8);
        let tb = fast
            .breakup_time()
            .expect("still thinner than a uniform wall");
        // Its ring starts at the drawn (widened) equator, with its rate.
        let ring = fast.ring().expect("a ring at the break-up");
        let LateTimeBody::Shell { transverse_m, .. } = fast.body_at(tb - 1e-9) else {
            panic!("a shell just before the break-up")
        };
        let (_, [_, _, ub]) = fast.membrane_offsets(tb);
        assert!(
            (ring.radius_m - transverse_m).abs() < 1e-3 * r0,
            "{} {transverse_m}",
            ring.radius_m
        );
        assert!(ub > 0.0 && ring.speed_m_s > fast.transverse.velocity(tb));
        eprintln!(
            "q = 1/2: 11.05 m/s holds (q {late} at 0.95 of the collapse), 16.8 m/s breaks at {tb} s"
        );
    }

    /// A rear half thinner than the front breaks first (seed §3: "the rear
    /// shell fragments faster than the front shell"): from its break-up
    /// the shell is the front half alone, open at x = 0, and the rear
    /// half's fragments, half the volume, all behind the centre, fly on
    /// ballistically beside it; when the front breaks too, its fragments
    /// hold the other half. A rear that breaks while the front never does
    /// leaves the front half to collapse into a drop of half the volume.
    #[test]
    fn a_thin_rear_half_breaks_first_and_leaves_the_front_half_shell() {
        let r0: f64 = 24.5e-6;
        let pi = std::f64::consts::PI;
        let ball = |f: &Fragment| 4.0 / 3.0 * pi * f.radius_m.powi(3);
        let v0 = 4.0 / 3.0 * pi * r0.powi(3);
        let walls = |rear: f64, front: f64| HalfWalls { rear, front };
        let m = LateTimeModel::new(
            LateTimeParams::tin(r0, 60.0, 120.0)
                .with_thinnest_walls(walls(0.3, 1.0))
                .with_frozen_walls(),
        );
        let (tr, half) = m.half_breakup().expect("the rear breaks first");
        let tb = m.breakup_time().expect("the front breaks later");
        assert_eq!(half, Half::Rear);
        assert!(tr < tb, "{tr} {tb}");
        let uniform = LateTimeModel::new(LateTimeParams::tin(r0, 60.0, 120.0));
        assert_eq!(
            uniform.breakup_time(),
            Some(tb),
            "the front breaks as a uniform wall does"
        );
        let t = 0.5 * (tr + tb);
        let LateTimeBody::Shell {
            front_m, rear_m, ..
        } = m.body_at(t)
        else {
            panic!("the front half-shell between the break-ups")
        };
        assert!(front_m > r0 && rear_m == 0.0, "{front_m} {rear_m}");
        let rear: Vec<Fragment> = m.detached_at(t);
        assert!(rear.iter().all(|f| f.position_m.x > 0.0));
        let vol: f64 = rear.iter().map(ball).sum();
        assert!((vol / v0 - 0.5).abs() < 1e-9, "{vol}");
        // Ballistic from the rear's break-up.
        let later = m.detached_at(t + 1e-7);
        for (a, b) in rear.iter().zip(&later) {
            assert!((b.position_m - a.position_m - a.velocity_m_s * 1e-7).length() < 1e-15);
        }
        let LateTimeBody::Fragments(front) = m.body_at(tb + 1e-7) else {
            panic!("fragments after the front's break-up")
        };
        assert!(front.iter().all(|f| f.position_m.x < 0.0));
        let vol: f64 = front.iter().map(ball).sum();
        assert!((vol / v0 - 0.5).abs() < 1e-9, "{vol}");
        // A slow shell: only the thin rear breaks; the front collapses.
        let slow = LateTimeModel::new(
            LateTimeParams::tin(r0, 12.0, 12.0)
                .with_thinnest_walls(walls(0.4, 1.0))
                .with_frozen_walls(),
        );
        assert!(slow.half_breakup().is_some() && slow.breakup_time().is_none());
        let LateTimeBody::Collapsed { radius_m, .. } = slow.body_at(slow.collapse_time() + 1e-7)
        else {
            panic!("a drop")
        };
        assert!((radius_m / (r0 * 0.5f64.cbrt()) - 1.0).abs() < 1e-12);
    }

    /// The seed's rear view across the shell's break-up threshold (§3: a
    /// ring at ≥ 1.8e13 W/cm², "jets are formed on the ring" at 1.5e13,
    /// only jets at 1.1e13). A round shell breaks up iff its thinnest wall,
    /// h = R0³/(3R_max²) at R_max² = R0² + (v0/ω)², is below the 1 µm gate
    /// of the Taylor–Culick criterion: v0 > ω√(R0³/(3·1 µm) − R0²) = 16.82
    /// m/s at R0 = 24.5 µm. With strong lobes (ε = 0.8, E along z) a shell
    /// below it throws jets and collapses without a ring (16 m/s); one just
    /// above throws jets at the lobes' onset, then breaks up into a ring the
    /// jets reach beyond (17.25 m/s); a faster one breaks up before its
    /// lobes go nonlinear, a ring without jets (19 m/s).
    #[test]
    fn at_the_break_up_threshold_the_ring_carries_jets() {
        let r0 = 24.5e-6;
        let w = LateTimeParams::tin(r0, 1.0, 1.0).omega();
        let v_crit = w * (r0.powi(3) / (3.0 * 1e-6) - r0 * r0).sqrt();
        assert!((v_crit - 16.82).abs() < 0.01, "{v_crit}");
        let round = |v: f64| LateTimeModel::new(LateTimeParams::tin(r0, v, v));
        assert!(round(v_crit - 0.02).breakup_time().is_none());
        assert!(round(v_crit + 0.02).breakup_time().is_some());
        let lobed = |v: f64| {
            LateTimeModel::new(
                LateTimeParams::tin(r0, v, v)
                    .with_ring(0.3)
                    .with_transverse_contrast(0.8, std::f64::consts::FRAC_PI_2),
            )
        };
        // The jets' reach along E (z) and the ring's outer radius at t (m).
        let reach = |m: &LateTimeModel, t: f64| {
            m.jets_at(t)
                .iter()
                .map(|f| f.position_m.z.abs() + f.radius_m)
                .fold(0.0, f64::max)
        };
        let ring_edge = |m: &LateTimeModel, t: f64| {
            let ring = m.ring().expect("a ring");
            ring.motion(t).0 + ring.tube_radius_at(t)
        };
        let jets_only = lobed(16.0);
        assert!(jets_only.breakup_time().is_none() && jets_only.ring().is_none());
        assert_eq!(jets_only.jets().len(), 2);
        assert!(reach(&jets_only, 6e-6) > r0 + 40e-6, "16 m/s: jets");
        let on_ring = lobed(17.25);
        let tb = on_ring.breakup_time().expect("17.25 m/s breaks up");
        let onset = on_ring.lobe_nonlinear_s().expect("onset");
        assert!(onset < tb, "onset {onset} break-up {tb}");
        assert_eq!(on_ring.jets().len(), 2);
        for t in [5e-6, 6e-6] {
            let (jets, edge) = (reach(&on_ring, t), ring_edge(&on_ring, t));
            assert!(
                jets > edge + 10e-6,
                "17.25 m/s at {t}: jets {jets} ring {edge}"
            );
        }
        let ring_only = lobed(19.0);
        assert!(ring_only.ring().is_some() && ring_only.jets().is_empty());
        assert!(ring_edge(&ring_only, 6e-6) > 3.0 * r0);
    }

    /// The seed's morphology trends, coarsely: with the rear velocity above
    /// the front one (high intensity) the rear shell is elongated; it
    /// shrinks as the rear velocity drops, and is gone without a spall
    /// layer; a slow front expands little and collapses.
    #[test]
    fn morphology_follows_the_shell_velocities() {
        let ratio = |vf: f64, vr: f64| {
            LateTimeModel::new(LateTimeParams::tin(24.5e-6, vf, vr)).rear_to_front_ratio(2e-6)
        };
        let high = ratio(130.0, 500.0);
        let mid = ratio(60.0, 60.0);
        let low = ratio(20.0, 2.0);
        assert!(high > 2.0, "elongated rear at high intensity: {high}");
        assert!((mid - 1.0).abs() < 1e-9);
        assert!(low < 0.5, "no rear shell without spall: {low}");
        let slow = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 2.0, 0.0));
        let fast = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 30.0, 0.0));
        let extent = |m: &LateTimeModel| m.transverse.max_radius();
        assert!(extent(&slow) < 1.1 * 24.5e-6, "{}", extent(&slow));
        assert!(extent(&fast) > 3.0 * 24.5e-6, "{}", extent(&fast));
        assert!(
            slow.breakup_time().is_none() && slow.collapse_time() < 10e-6,
            "a slow front collapses"
        );
    }
}
