//! Scenes are data: parse a YAML scene, validate it (errors name the field
//! and the allowed range), and build the particles and solver configuration.

pub mod extent;
pub mod schema;

pub use schema::Scene;
use schema::*;

use crate::field_error::FieldError;
use crate::laser::heating::{AngularAbsorption, SkinHeating};
use crate::materials::eos::{EquationOfState, IdealGas, Material, MieGruneisen};
use crate::sph::boundary::Boundary;
use crate::sph::kernel::Dimension;
use crate::sph::lattice::{self, Shape};
use crate::sph::particles::Particles;
use crate::sph::solver::SolverConfig;
use glam::DVec3;
use std::collections::BTreeMap;

/// A scene error: the dotted path of the offending field (e.g.
/// `regions[1].spacing_m`), what is allowed and what was given; said of
/// the `scene field`.
pub type SceneError = FieldError;

fn err(field: impl Into<String>, message: impl Into<String>) -> SceneError {
    FieldError::new(field, message).in_context("scene field")
}

impl Scene {
    /// Parse YAML text. Type errors and unknown fields name their path.
    pub fn from_yaml(text: &str) -> Result<Scene, SceneError> {
        // Enums are written as single-key maps (`mirror: {...}`), not YAML tags.
        let de = serde_norway::Deserializer::from_str(text);
        let mut track = serde_path_to_error::Track::new();
        let tracked = serde_path_to_error::Deserializer::new(de, &mut track);
        let parsed: Result<Scene, _> =
            serde_norway::with::singleton_map_recursive::deserialize(tracked);
        let scene = parsed.map_err(|e| {
            let path = track.path().to_string();
            err(
                if path == "." {
                    "(root)".to_string()
                } else {
                    path
                },
                e.to_string(),
            )
        })?;
        scene.validate()?;
        Ok(scene)
    }

    /// Check every range the schema cannot express.
    pub fn validate(&self) -> Result<(), SceneError> {
        let n = &self.numerics;
        in_range(
            "numerics.smoothing_length_factor",
            n.smoothing_length_factor,
            0.8,
            3.0,
        )?;
        in_range("numerics.cfl", n.cfl, 1e-6, 1.0)?;
        in_range("numerics.neighbour_skin", n.neighbour_skin, 0.0, 1.0)?;
        in_range(
            "numerics.smoothing_length_cap",
            n.smoothing_length_cap,
            1.0,
            100.0,
        )?;
        if !(n.dt_floor_s >= 0.0) {
            return Err(err(
                "numerics.dt_floor_s",
                format!("must be >= 0 s (got {})", n.dt_floor_s),
            ));
        }
        positive("end_time_s", self.end_time_s)?;
        for (k, t) in self.output_times_s.iter().enumerate() {
            if !(*t > 0.0 && *t <= self.end_time_s) {
                return Err(err(
                    format!("output_times_s[{k}]"),
                    format!(
                        "must be in (0, end_time_s = {}] s (got {t})",
                        self.end_time_s
                    ),
                ));
            }
        }
        if let Some(d) = &self.domain {
            for a in 0..3 {
                if !(d.min[a] <= d.max[a]) {
                    return Err(err(
                        format!("domain.max[{a}]"),
                        format!(
                            "must be >= domain.min[{a}] = {} (got {})",
                            d.min[a], d.max[a]
                        ),
                    ));
                }
            }
        }
        self.validate_boundaries()?;
        if let Some(f) = &self.fracture {
            f.tensile_strength
                .validate()
                .map_err(|m| err("fracture.tensile_strength", m))?;
        }
        if self.materials.is_empty() {
            return Err(err("materials", "at least one material is required"));
        }
        for (name, m) in &self.materials {
            validate_material(&format!("materials.{name}"), m)?;
        }
        if self.regions.is_empty() {
            return Err(err("regions", "at least one region is required"));
        }
        for (k, r) in self.regions.iter().enumerate() {
            self.validate_region(&format!("regions[{k}]"), r)?;
        }
        self.validate_layout()
    }

    fn validate_boundaries(&self) -> Result<(), SceneError> {
        for (k, b) in self.boundaries.iter().enumerate() {
            let f = format!("boundaries[{k}]");
            let axis = match b {
                BoundarySpec::Mirror { axis, position_m } => {
                    finite(&format!("{f}.mirror.position_m"), *position_m)?;
                    *axis
                }
                BoundarySpec::Periodic { axis, min_m, max_m } => {
                    if !(max_m > min_m) {
                        return Err(err(
                            format!("{f}.periodic.max_m"),
                            format!("must be > min_m = {min_m} (got {max_m})"),
                        ));
                    }
                    *axis
                }
            };
            if self.dimension.is_axisymmetric() && axis.index() == 1 {
                let at_axis =
                    matches!(b, BoundarySpec::Mirror { position_m, .. } if *position_m <= 0.0);
                if at_axis || matches!(b, BoundarySpec::Periodic { .. }) {
                    return Err(err(
                        format!("{f}"),
                        "in an axisymmetric scene y is the radius r: the axis r = 0 is a mirror \
                         already, and r is not periodic; a mirror along y must stand at r > 0",
                    ));
                }
            }
            if axis.index() >= self.dimension.count() {
                return Err(err(
                    format!("{f}.axis"),
                    format!(
                        "must be one of the scene's {} axes (got {axis:?})",
                        self.dimension.count()
                    ),
                ));
            }
        }
        Ok(())
    }

    fn validate_region(&self, f: &str, r: &Region) -> Result<(), SceneError> {
        let Some(material) = self.materials.get(&r.material) else {
            let names: Vec<_> = self.materials.keys().cloned().collect();
            return Err(err(
                format!("{f}.material"),
                format!(
                    "must name a material in `materials` ({}); got `{}`",
                    names.join(", "),
                    r.material
                ),
            ));
        };
        positive(&format!("{f}.spacing_m"), r.spacing_m)?;
        positive(&format!("{f}.density_kg_m3"), r.density_kg_m3)?;
        match r.shape {
            ShapeSpec::Box { min_m, max_m } => {
                for a in 0..self.dimension.count() {
                    if !(max_m[a] > min_m[a]) {
                        return Err(err(
                            format!("{f}.shape.box.max_m[{a}]"),
                            format!("must be > min_m[{a}] = {} (got {})", min_m[a], max_m[a]),
                        ));
                    }
                }
            }
            ShapeSpec::Sphere { radius_m, .. } => {
                positive(&format!("{f}.shape.sphere.radius_m"), radius_m)?
            }
        }
        match (r.pressure_pa, &r.specific_energy) {
            (Some(_), Some(_)) | (None, None) => {
                return Err(err(
                    format!("{f}.pressure_pa"),
                    "give exactly one of `pressure_pa` or `specific_energy`",
                ));
            }
            (Some(p), None) => {
                finite(&format!("{f}.pressure_pa"), p)?;
                let e = build_material(material).specific_energy(r.density_kg_m3, p);
                if !(e >= 0.0) {
                    return Err(err(
                        format!("{f}.pressure_pa"),
                        format!(
                            "gives a negative specific internal energy ({e:e} J/kg) at density {} kg/m^3",
                            r.density_kg_m3
                        ),
                    ));
                }
            }
            (None, Some(EnergyField::Uniform(e))) => {
                if !(*e >= 0.0) {
                    return Err(err(
                        format!("{f}.specific_energy.uniform"),
                        format!("must be >= 0 J/kg (got {e})"),
                    ));
                }
            }
            (
                None,
                Some(EnergyField::GaussianSkin {
                    amplitude_j_kg,
                    radius_m,
                    depth_m,
                    base_j_kg,
                    ..
                }),
            ) => {
                let g = format!("{f}.specific_energy.gaussian_skin");
                positive(&format!("{g}.radius_m"), *radius_m)?;
                positive(&format!("{g}.depth_m"), *depth_m)?;
                if !(*amplitude_j_kg >= 0.0) || !(*base_j_kg >= 0.0) {
                    return Err(err(
                        format!("{g}.amplitude_j_kg"),
                        "amplitude_j_kg and base_j_kg must be >= 0 J/kg",
                    ));
                }
            }
        }
        if let VelocityField::Stretch { axis, .. } = r.velocity
            && axis.index() >= self.dimension.count()
        {
            return Err(err(
                format!("{f}.velocity.stretch.axis"),
                format!("must be one of the scene's {} axes", self.dimension.count()),
            ));
        }
        Ok(())
    }

    /// Build the solver configuration and the initial particles.
    pub fn build(&self) -> Result<(SolverConfig, Particles), SceneError> {
        let names: Vec<&String> = self.materials.keys().collect();
        let materials: Vec<Material> = self.materials.values().map(build_material).collect();
        let index: BTreeMap<&String, u16> = names
            .iter()
            .enumerate()
            .map(|(i, n)| (*n, i as u16))
            .collect();
        let mut particles = Particles::default();
        for (k, r) in self.regions.iter().enumerate() {
            let mat = index[&r.material];
            let region = self.build_region(r, mat, &materials[mat as usize]);
            if region.is_empty() {
                return Err(err(
                    format!("regions[{k}].shape"),
                    "contains no lattice point at this spacing",
                ));
            }
            particles.extend(&region);
        }
        let config = SolverConfig {
            dimension: self.dimension.kernel(),
            axisymmetric: self.dimension.is_axisymmetric(),
            numerics: self.numerics.clone(),
            fracture: self.fracture.as_ref().map(|f| f.tensile_strength.clone()),
            boundaries: self.boundaries.iter().map(build_boundary).collect(),
            domain: self
                .domain
                .map(|d| (DVec3::from(d.min), DVec3::from(d.max))),
            materials,
        };
        Ok((config, particles))
    }

    fn build_region(&self, r: &Region, mat: u16, material: &Material) -> Particles {
        let d = self.dimension.kernel();
        let axisymmetric = self.dimension.is_axisymmetric();
        let shape = match r.shape {
            ShapeSpec::Box { min_m, max_m } => Shape::Box {
                min: min_m.into(),
                max: max_m.into(),
            },
            ShapeSpec::Sphere { centre_m, radius_m } => Shape::Sphere {
                centre: centre_m.into(),
                radius: radius_m,
            },
        };
        let clip = r.clip.unwrap_or_default();
        let keep = |p: DVec3| {
            (!axisymmetric || p.y > 0.0)
                && (0..d.count()).all(|a| {
                    clip.min_m[a].is_none_or(|lo| p[a] >= lo)
                        && clip.max_m[a].is_none_or(|hi| p[a] <= hi)
                })
        };
        let points = lattice::fill(shape, r.spacing_m, d, keep);
        // In r–z a lattice point is a ring of true mass 2π r ρ dx².
        let cell_mass = r.density_kg_m3 * d.power(r.spacing_m);
        let ring = |x: DVec3| {
            if axisymmetric {
                std::f64::consts::TAU * x.y
            } else {
                1.0
            }
        };
        let h = self.numerics.smoothing_length_factor * r.spacing_m;
        let mut out = Particles::default();
        for x in points {
            let e = match (r.pressure_pa, r.specific_energy) {
                (Some(p), _) => material.specific_energy(r.density_kg_m3, p),
                (None, Some(field)) => energy_at(&field, x),
                (None, None) => 0.0,
            };
            out.push(
                x,
                velocity_at(&r.velocity, x, d),
                r.density_kg_m3,
                e,
                cell_mass * ring(x),
                h,
                mat,
            );
        }
        out
    }
}

/// The energy field at x (see `EnergyField`).
pub fn energy_at(field: &EnergyField, x: DVec3) -> f64 {
    match *field {
        EnergyField::Uniform(e) => e,
        EnergyField::GaussianSkin {
            base_j_kg,
            amplitude_j_kg,
            centre_m,
            radius_m,
            depth_m,
            towards_laser,
            one_sided,
        } => {
            let heating = SkinHeating {
                amplitude_j_kg,
                centre: centre_m.into(),
                radius_m,
                depth_m,
                towards_laser: DVec3::from(towards_laser).normalize(),
                one_sided,
                absorption: AngularAbsorption::Cosine,
            };
            base_j_kg + heating.energy(x)
        }
    }
}

fn velocity_at(field: &VelocityField, x: DVec3, d: Dimension) -> DVec3 {
    let mut v = match *field {
        VelocityField::Uniform(v) => DVec3::from(v),
        VelocityField::Stretch {
            axis,
            rate_s,
            centre_m,
        } => {
            let mut v = DVec3::ZERO;
            v[axis.index()] = rate_s * (x[axis.index()] - centre_m);
            v
        }
        VelocityField::Radial {
            speed_m_s,
            centre_m,
        } => {
            let rel = x - DVec3::from(centre_m);
            if rel.length() > 0.0 {
                rel.normalize() * speed_m_s
            } else {
                DVec3::ZERO
            }
        }
    };
    for a in d.count()..3 {
        v[a] = 0.0;
    }
    v
}

fn build_material(m: &MaterialSpec) -> Material {
    match m {
        MaterialSpec::IdealGas { gamma } => Material::IdealGas(IdealGas { gamma: *gamma }),
        MaterialSpec::MieGruneisen(s) => {
            let t = MieGruneisen::tin();
            Material::MieGruneisen(MieGruneisen {
                rho0: s.density_kg_m3.unwrap_or(t.rho0),
                c0: s.sound_speed_m_s.unwrap_or(t.c0),
                s: s.hugoniot_slope.unwrap_or(t.s),
                gamma0: s.gruneisen.unwrap_or(t.gamma0),
                gruneisen_model: s.gruneisen_model.unwrap_or(t.gruneisen_model),
                tension_branch: s.tension_branch.unwrap_or(t.tension_branch),
                eta_max: s.eta_max.unwrap_or(t.eta_max),
                c_floor_fraction: t.c_floor_fraction,
                specific_heat: t.specific_heat,
                reference_temperature_k: t.reference_temperature_k,
            })
        }
    }
}

fn validate_material(f: &str, m: &MaterialSpec) -> Result<(), SceneError> {
    match m {
        MaterialSpec::IdealGas { gamma } => {
            in_range(&format!("{f}.ideal_gas.gamma"), *gamma, 1.0 + 1e-9, 10.0)
        }
        MaterialSpec::MieGruneisen(s) => {
            let g = format!("{f}.mie_gruneisen");
            if let Some(v) = s.density_kg_m3 {
                positive(&format!("{g}.density_kg_m3"), v)?;
            }
            if let Some(v) = s.sound_speed_m_s {
                positive(&format!("{g}.sound_speed_m_s"), v)?;
            }
            if let Some(v) = s.gruneisen {
                in_range(&format!("{g}.gruneisen"), v, 0.0, 10.0)?;
            }
            let slope = s.hugoniot_slope.unwrap_or(MieGruneisen::tin().s);
            in_range(&format!("{g}.hugoniot_slope"), slope, 0.0, 10.0)?;
            if let Some(v) = s.eta_max {
                let upper = if slope > 0.0 { 0.99 / slope } else { 0.99 };
                in_range(&format!("{g}.eta_max"), v, 1e-3, upper.min(0.99))?;
            }
            Ok(())
        }
    }
}

fn build_boundary(b: &BoundarySpec) -> Boundary {
    match *b {
        BoundarySpec::Mirror { axis, position_m } => Boundary::Mirror {
            axis,
            position: position_m,
        },
        BoundarySpec::Periodic { axis, min_m, max_m } => Boundary::Periodic {
            axis,
            min: min_m,
            max: max_m,
        },
    }
}

fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Result<(), SceneError> {
    if v >= lo && v <= hi {
        Ok(())
    } else {
        Err(err(field, format!("must be in [{lo}, {hi}] (got {v})")))
    }
}

fn positive(field: &str, v: f64) -> Result<(), SceneError> {
    if v > 0.0 && v.is_finite() {
        Ok(())
    } else {
        Err(err(field, format!("must be a finite number > 0 (got {v})")))
    }
}

fn finite(field: &str, v: f64) -> Result<(), SceneError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(err(field, format!("must be a finite number (got {v})")))
    }
}
