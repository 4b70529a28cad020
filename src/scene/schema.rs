//! The YAML scene schema (serde). Field names carry their SI unit.
//! See docs/scene_schema.md for the documented schema and examples.

use crate::materials::eos::{GruneisenModel, TensionBranch};
use crate::sph::boundary::Axis;
use crate::sph::fracture::TensileStrength;
use crate::sph::kernel::Dimension;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The space of a scene: Cartesian in 1, 2 or 3 dimensions, or r–z.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "DimensionSpec", into = "DimensionSpec")]
pub enum SceneDimension {
    /// Planar 1D, 2D or 3D.
    Cartesian(Dimension),
    /// Rotational symmetry about the x axis.
    Axisymmetric,
}

/// How a dimension is written: a count or the word `axisymmetric`.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(untagged)]
pub enum DimensionSpec {
    /// 1, 2 or 3.
    Count(u8),
    /// `axisymmetric`.
    Name(String),
}

impl TryFrom<DimensionSpec> for SceneDimension {
    type Error = String;
    fn try_from(d: DimensionSpec) -> Result<Self, String> {
        match d {
            DimensionSpec::Count(n) => Dimension::try_from(n)
                .map(SceneDimension::Cartesian)
                .map_err(|_| format!("must be 1, 2, 3 or axisymmetric (got {n})")),
            DimensionSpec::Name(s) if s == "axisymmetric" => Ok(SceneDimension::Axisymmetric),
            DimensionSpec::Name(s) => Err(format!("must be 1, 2, 3 or axisymmetric (got {s})")),
        }
    }
}

impl From<SceneDimension> for DimensionSpec {
    fn from(d: SceneDimension) -> DimensionSpec {
        match d {
            SceneDimension::Cartesian(d) => DimensionSpec::Count(d.count() as u8),
            SceneDimension::Axisymmetric => DimensionSpec::Name("axisymmetric".into()),
        }
    }
}

impl SceneDimension {
    /// The dimension of the kernel (2 in r–z).
    pub fn kernel(self) -> Dimension {
        match self {
            SceneDimension::Cartesian(d) => d,
            SceneDimension::Axisymmetric => Dimension::Two,
        }
    }
    /// The number of coordinates in use (2 in r–z).
    pub fn count(self) -> usize {
        self.kernel().count()
    }
    /// Whether the scene is r–z.
    pub fn is_axisymmetric(self) -> bool {
        self == SceneDimension::Axisymmetric
    }
}

/// A solver scene.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Short identifier.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// 1, 2, 3 or `axisymmetric` (r–z about the x axis: x = z, y = r ≥ 0;
    /// each particle a ring).
    pub dimension: SceneDimension,
    /// Numerical options.
    #[serde(default)]
    pub numerics: Numerics,
    /// Optional domain box; a particle leaving it stops the run.
    #[serde(default)]
    pub domain: Option<DomainBox>,
    /// Mirror and periodic boundaries; free surface elsewhere.
    #[serde(default)]
    pub boundaries: Vec<BoundarySpec>,
    /// Pair fracture; absent means the material carries any tension.
    #[serde(default)]
    pub fracture: Option<FractureSpec>,
    /// Named materials.
    pub materials: BTreeMap<String, MaterialSpec>,
    /// Regions filled with particles.
    pub regions: Vec<Region>,
    /// End time (s).
    pub end_time_s: f64,
    /// Times at which particle CSVs are written, in addition to the end (s).
    #[serde(default)]
    pub output_times_s: Vec<f64>,
}

/// Solver numerics: the solver's own type, all fields optional in a scene.
pub use crate::sph::solver::Numerics;

/// Pair fracture at the rate-dependent tensile strength.
#[derive(Clone, Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct FractureSpec {
    /// σ(ε̇); omitted: liquid tin's default fit (0.12 GPa + 1.631e-3 GPa s^(1/3) ε̇^(1/3)).
    #[serde(default)]
    pub tensile_strength: TensileStrength,
}

/// Axis-aligned box.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DomainBox {
    /// Lower corner (m).
    pub min: [f64; 3],
    /// Upper corner (m).
    pub max: [f64; 3],
}

/// A boundary.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum BoundarySpec {
    /// Symmetry plane.
    Mirror {
        /// Normal axis.
        axis: Axis,
        /// Plane position (m).
        position_m: f64,
    },
    /// Periodic axis.
    Periodic {
        /// Axis.
        axis: Axis,
        /// Lower end (m).
        min_m: f64,
        /// Upper end (m).
        max_m: f64,
    },
}

/// A material (equation of state).
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum MaterialSpec {
    /// Ideal gas.
    IdealGas {
        /// Adiabatic index γ (> 1).
        gamma: f64,
    },
    /// Mie–Grüneisen; omitted fields take liquid tin's Table I values.
    MieGruneisen(MieGruneisenSpec),
}

/// Mie–Grüneisen parameters, defaulting to liquid tin (seed, Table I).
#[derive(Clone, Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct MieGruneisenSpec {
    /// ρ0 (kg/m³).
    pub density_kg_m3: Option<f64>,
    /// c0 (m/s).
    pub sound_speed_m_s: Option<f64>,
    /// Us–up slope s.
    pub hugoniot_slope: Option<f64>,
    /// Γ0.
    pub gruneisen: Option<f64>,
    /// Γ(ρ) model.
    pub gruneisen_model: Option<GruneisenModel>,
    /// Tension branch.
    pub tension_branch: Option<TensionBranch>,
    /// Compression clamp on η (0 < η_max < 1/s).
    pub eta_max: Option<f64>,
}

/// A region of particles with its initial state.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Region {
    /// Optional name.
    #[serde(default)]
    pub name: String,
    /// Key into `materials`.
    pub material: String,
    /// Shape to fill.
    pub shape: ShapeSpec,
    /// Keep only lattice points inside this box (e.g. a quarter domain).
    #[serde(default)]
    pub clip: Option<ClipBox>,
    /// Lattice spacing (m).
    pub spacing_m: f64,
    /// Initial density (kg/m³).
    pub density_kg_m3: f64,
    /// Initial pressure (Pa); give this or `specific_energy`.
    #[serde(default)]
    pub pressure_pa: Option<f64>,
    /// Initial specific internal energy field (J/kg); or `pressure_pa`.
    #[serde(default)]
    pub specific_energy: Option<EnergyField>,
    /// Initial velocity field.
    #[serde(default)]
    pub velocity: VelocityField,
}

/// Shapes.
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ShapeSpec {
    /// Axis-aligned box (a slab; an interval in 1D).
    Box {
        /// Lower corner (m).
        min_m: [f64; 3],
        /// Upper corner (m).
        max_m: [f64; 3],
    },
    /// Sphere (disc in 2D).
    Sphere {
        /// Centre (m).
        centre_m: [f64; 3],
        /// Radius (m).
        radius_m: f64,
    },
}

/// Bounds per axis; `null` means unbounded.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct ClipBox {
    /// Lower bounds (m).
    pub min_m: [Option<f64>; 3],
    /// Upper bounds (m).
    pub max_m: [Option<f64>; 3],
}

/// Specific internal energy fields (J/kg).
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum EnergyField {
    /// e = value.
    Uniform(f64),
    /// Seed, "Heating of surface layer", Eq. (energI-3D):
    /// e = base + E_in0 exp(−((r − R)/δR)²) H(π/2 − θ) cos θ, with θ the angle
    /// between `towards_laser` and x − centre. With `one_sided: false` the
    /// angular factor is 1 (symmetric heating).
    GaussianSkin {
        /// Background e (J/kg).
        #[serde(default)]
        base_j_kg: f64,
        /// E_in0 (J/kg).
        amplitude_j_kg: f64,
        /// Sphere centre (m).
        centre_m: [f64; 3],
        /// R (m).
        radius_m: f64,
        /// δR (m).
        depth_m: f64,
        /// Unit vector from the centre towards the laser.
        #[serde(default = "default_towards_laser")]
        towards_laser: [f64; 3],
        /// Apply H(π/2 − θ) cos θ.
        #[serde(default = "yes")]
        one_sided: bool,
    },
}

fn default_towards_laser() -> [f64; 3] {
    [-1.0, 0.0, 0.0]
}
fn yes() -> bool {
    true
}

/// Velocity fields (m/s).
#[derive(Clone, Copy, Debug, Deserialize, Serialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum VelocityField {
    /// v = value.
    Uniform([f64; 3]),
    /// Uniform stretch along one axis: v_axis = rate·(x_axis − centre).
    Stretch {
        /// Axis.
        axis: Axis,
        /// Stretch rate (1/s); positive is expansion.
        rate_s: f64,
        /// Centre of the stretch (m).
        #[serde(default)]
        centre_m: f64,
    },
    /// Radial: v = speed · (x − centre)/|x − centre| (negative speed = inflow).
    Radial {
        /// Radial speed (m/s).
        speed_m_s: f64,
        /// Centre (m).
        #[serde(default)]
        centre_m: [f64; 3],
    },
}

impl Default for VelocityField {
    fn default() -> Self {
        VelocityField::Uniform([0.0; 3])
    }
}
