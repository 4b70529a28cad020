//! The droplet scene: a liquid-tin sphere heated in its laser-facing skin
//! layer (seed, "Simulation setup").
//!
//! Frame: droplet centre at the origin, the laser travels along +x, so the
//! front (heated) pole is at x = −R and the rear pole at x = +R. With
//! `Symmetry::Quarter` only y ≥ 0, z ≥ 0 is simulated, with mirror planes
//! y = 0 and z = 0 through the laser axis (docs/physics.md §5.3); the heating is
//! axisymmetric about x, so this is exact and 4× cheaper. A linearly
//! polarised pulse ([`AngularAbsorption::Linear`]) keeps both mirror planes
//! only with its E field along y or z, which the quarter domain requires.
//!
//! With `Symmetry::Axisymmetric` the droplet is its half meridian plane
//! (x = z axial, y = r > 0, z = 0): each lattice point of the half disc is
//! a ring of mass 2π r ρ0 dx² (docs/numerics.md, "Axisymmetric"). The
//! seed's cos θ heating, a circularly polarised pulse and a centred beam
//! are all symmetric about the laser axis; only linear polarisation is not,
//! and it is refused here.

use crate::field_error::FieldError;
use crate::laser::heating::{AngularAbsorption, SkinHeating, resolvable_depth};
use crate::materials::eos::{Material, MieGruneisen};
use crate::sph::boundary::{Axis, Boundary};
use crate::sph::fracture::TensileStrength;
use crate::sph::kernel::Dimension;
use crate::sph::lattice::{Shape, fill};
use crate::sph::particles::Particles;
use crate::sph::solver::SolverConfig;
use glam::DVec3;

/// A droplet run stops when its time step falls below this fraction of
/// the cold lattice's C·h/c0: the time step of a shot at the laser's
/// highest energy stays within a factor 10 of it, so a fall by 10⁴ is a
/// collapse (before the r–z axis work weight, a ring crushed onto the axis
/// at 60 times the laser's energy crawled on at 1e-7 of it instead of
/// stopping; docs/numerics.md).
pub const DT_COLLAPSE: f64 = 1e-4;

/// Which part of the sphere is simulated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Symmetry {
    /// y ≥ 0, z ≥ 0 with two mirror planes through the laser axis.
    Quarter,
    /// The whole sphere.
    Full,
    /// The half meridian plane y = r > 0, z = 0 of an r–z geometry about
    /// the laser axis: each particle a ring (`SolverConfig::axisymmetric`).
    Axisymmetric,
}

impl Symmetry {
    /// The cheapest symmetry that represents a shot whose absorption is
    /// `absorption` exactly: r–z unless the absorbed fluence depends on the
    /// azimuth about the laser axis (linear polarisation), then the quarter
    /// domain.
    pub fn simplest_for(absorption: AngularAbsorption) -> Symmetry {
        match absorption {
            AngularAbsorption::Linear { .. } => Symmetry::Quarter,
            _ => Symmetry::Axisymmetric,
        }
    }
}

impl crate::choice::Choice for Symmetry {
    const ALL: &'static [Self] = &[Symmetry::Axisymmetric, Symmetry::Quarter, Symmetry::Full];
    fn name(self) -> &'static str {
        match self {
            Symmetry::Quarter => "quarter",
            Symmetry::Full => "full",
            Symmetry::Axisymmetric => "axisymmetric",
        }
    }
    fn help(self) -> &'static str {
        match self {
            Symmetry::Axisymmetric => {
                "the r-z meridian plane, each particle a ring (not for linear polarisation)"
            }
            Symmetry::Quarter => "the 3D quarter droplet with mirror planes y = 0 and z = 0",
            Symmetry::Full => "the whole 3D sphere",
        }
    }
}

/// How strongly the skin layer is heated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Heating {
    /// Energy per total droplet mass (J/kg); E_in0 follows by integration
    /// over the particles.
    PerTotalMass(f64),
    /// E_in0 itself (J/kg).
    Amplitude(f64),
}

/// Everything that defines a droplet scene.
#[derive(Clone, Debug)]
pub struct DropletSpec {
    /// Droplet radius R (m).
    pub radius_m: f64,
    /// Lattice spacing dx (m).
    pub spacing_m: f64,
    /// Requested heating depth δR (m); widened to 2 dx if thinner.
    pub heating_depth_m: f64,
    /// Heating strength.
    pub heating: Heating,
    /// Simulated part of the sphere.
    pub symmetry: Symmetry,
    /// Pair fracture (None: tension is carried without limit).
    pub fracture: Option<TensileStrength>,
    /// Equation of state.
    pub eos: MieGruneisen,
    /// Angular factor of the heating (the seed's cos θ, or Fresnel).
    pub absorption: AngularAbsorption,
}

/// A built droplet scene.
#[derive(Clone, Debug)]
pub struct Droplet {
    /// Solver configuration.
    pub config: SolverConfig,
    /// Initial particles (ρ = ρ0, e = Q, at rest).
    pub particles: Particles,
    /// The heating field actually applied (with the used depth and E_in0).
    pub heating: SkinHeating,
    /// The requested heating depth (m).
    pub requested_depth_m: f64,
    /// Energy per total mass deposited in the particles (J/kg).
    pub deposited_specific_energy: f64,
}

fn check(ok: bool, field: &'static str, message: String) -> Result<(), FieldError> {
    if ok {
        Ok(())
    } else {
        Err(FieldError::new(field, message).in_context("droplet"))
    }
}

impl DropletSpec {
    /// Validate the ranges.
    pub fn validate(&self) -> Result<(), FieldError> {
        let (r, dx, d) = (self.radius_m, self.spacing_m, self.heating_depth_m);
        check(
            r > 0.0 && r <= 1e-3,
            "radius_m",
            format!("must be in (0, 1e-3] m (got {r})"),
        )?;
        check(
            dx > 0.0 && dx <= r / 4.0,
            "spacing_m",
            format!("must be in (0, R/4 = {:e}] m (got {dx})", r / 4.0),
        )?;
        check(
            d > 0.0 && d <= r / 2.0,
            "heating_depth_m",
            format!("must be in (0, R/2 = {:e}] m (got {d})", r / 2.0),
        )?;
        let e = match self.heating {
            Heating::PerTotalMass(e) | Heating::Amplitude(e) => e,
        };
        check(
            (0.0..=1e9).contains(&e),
            "heating",
            format!("specific energy must be in [0, 1e9] J/kg (got {e})"),
        )?;
        check(
            !(self.symmetry == Symmetry::Axisymmetric
                && matches!(self.absorption, AngularAbsorption::Linear { .. })),
            "symmetry",
            "a linearly polarised pulse heats the droplet unevenly about the laser axis: \
             it needs the quarter or the full sphere, not axisymmetric"
                .into(),
        )?;
        if let (Symmetry::Quarter, AngularAbsorption::Linear { e_field, .. }) =
            (self.symmetry, self.absorption)
        {
            check(
                (e_field.length() - 1.0).abs() < 1e-9
                    && e_field.x.abs() < 1e-9
                    && (e_field.y.abs() < 1e-9 || e_field.z.abs() < 1e-9),
                "absorption",
                format!(
                    "a linearly polarised pulse in the quarter droplet needs a unit E field along y or z \
                     (mirror planes y = 0, z = 0; got {e_field:?}); use the full sphere for other angles"
                ),
            )?;
        }
        if let Some(f) = &self.fracture {
            f.validate()
                .map_err(|m| FieldError::new("fracture", m).in_context("droplet"))?;
        }
        Ok(())
    }

    /// Build the particles and the solver configuration.
    pub fn build(&self) -> Result<Droplet, FieldError> {
        self.validate()?;
        let (r, dx) = (self.radius_m, self.spacing_m);
        let rho0 = self.eos.rho0;
        let (pts, masses) = self.lattice();
        let mut heating = SkinHeating {
            amplitude_j_kg: 1.0,
            centre: DVec3::ZERO,
            radius_m: r,
            depth_m: resolvable_depth(self.heating_depth_m, dx),
            towards_laser: DVec3::NEG_X,
            one_sided: true,
            absorption: self.absorption,
        };
        heating.amplitude_j_kg = match self.heating {
            Heating::Amplitude(a) => a,
            Heating::PerTotalMass(e) => heating.amplitude_for(e, &pts, &masses),
        };
        let mut particles = Particles::default();
        for (x, m) in pts.iter().zip(&masses) {
            particles.push(*x, DVec3::ZERO, rho0, heating.energy(*x), *m, 1.2 * dx, 0);
        }
        let mut config = SolverConfig {
            boundaries: self.mirrors(),
            domain: Some((DVec3::splat(-100.0 * r), DVec3::splat(100.0 * r))),
            fracture: self.fracture.clone(),
            axisymmetric: self.symmetry == Symmetry::Axisymmetric,
            ..SolverConfig::new(
                self.kernel_dimension(),
                vec![Material::MieGruneisen(self.eos)],
            )
        };
        config.numerics.dt_floor_s = DT_COLLAPSE * config.numerics.cfl * 1.2 * dx / self.eos.c0;
        Ok(Droplet {
            deposited_specific_energy: heating.deposited_specific_energy(&pts, &masses),
            config,
            particles,
            heating,
            requested_depth_m: self.heating_depth_m,
        })
    }

    /// The kernel's dimension: 2 for the meridian plane of r–z, else 3.
    fn kernel_dimension(&self) -> Dimension {
        match self.symmetry {
            Symmetry::Axisymmetric => Dimension::Two,
            Symmetry::Quarter | Symmetry::Full => Dimension::Three,
        }
    }

    /// The lattice points and their masses: ρ0 dx³ in 3D, the ring's
    /// 2π r ρ0 dx² in r–z (r = y > 0; the axis is the solver's mirror).
    fn lattice(&self) -> (Vec<DVec3>, Vec<f64>) {
        let (r, dx, rho0) = (self.radius_m, self.spacing_m, self.eos.rho0);
        let sphere = Shape::Sphere {
            centre: DVec3::ZERO,
            radius: r,
        };
        let pts = match self.symmetry {
            Symmetry::Quarter => fill(sphere, dx, Dimension::Three, |p| p.y > 0.0 && p.z > 0.0),
            Symmetry::Full => fill(sphere, dx, Dimension::Three, |_| true),
            Symmetry::Axisymmetric => fill(sphere, dx, Dimension::Two, |p| p.y > 0.0),
        };
        let masses = match self.symmetry {
            Symmetry::Axisymmetric => pts
                .iter()
                .map(|p| std::f64::consts::TAU * p.y * rho0 * dx * dx)
                .collect(),
            Symmetry::Quarter | Symmetry::Full => vec![rho0 * dx * dx * dx; pts.len()],
        };
        (pts, masses)
    }

    /// The quarter's mirror planes y = 0 and z = 0 (r–z adds its axis in
    /// the solver, `SolverConfig::ghost_boundaries`).
    fn mirrors(&self) -> Vec<Boundary> {
        match self.symmetry {
            Symmetry::Quarter => [Axis::Y, Axis::Z]
                .map(|axis| Boundary::Mirror {
                    axis,
                    position: 0.0,
                })
                .to_vec(),
            Symmetry::Full | Symmetry::Axisymmetric => Vec::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> DropletSpec {
        DropletSpec {
            radius_m: 1e-6,
            spacing_m: 1e-7,
            heating_depth_m: 70e-9,
            heating: Heating::PerTotalMass(3e5),
            symmetry: Symmetry::Quarter,
            fracture: Some(TensileStrength::default()),
            eos: MieGruneisen::tin(),
            absorption: AngularAbsorption::Cosine,
        }
    }

    #[test]
    fn quarter_droplet_is_a_quarter_with_the_target_energy() {
        let q = spec().build().unwrap();
        let f = DropletSpec {
            symmetry: Symmetry::Full,
            ..spec()
        }
        .build()
        .unwrap();
        assert_eq!(4 * q.particles.len(), f.particles.len());
        assert_eq!(q.config.boundaries.len(), 2);
        assert!((q.deposited_specific_energy - 3e5).abs() < 1e-6);
        // δR = 70 nm is below 2 dx = 200 nm and is widened.
        assert_eq!(q.heating.depth_m, 2e-7);
        assert_eq!(q.requested_depth_m, 70e-9);
        // The heated pole is at x = -R.
        let hot = (0..q.particles.len())
            .max_by(|&a, &b| {
                q.particles.specific_energy[a].total_cmp(&q.particles.specific_energy[b])
            })
            .unwrap();
        assert!(q.particles.position[hot].x < -0.8e-6);
    }

    /// The half disc of rings weighs what the sphere weighs (to the
    /// lattice's surface error, which shrinks with R/dx), takes the target
    /// energy, and its hottest ring is the front pole's; a linearly
    /// polarised pulse is refused.
    #[test]
    fn the_axisymmetric_droplet_is_a_sphere_of_rings() {
        let a = DropletSpec {
            symmetry: Symmetry::Axisymmetric,
            ..spec()
        }
        .build()
        .unwrap();
        let sphere = 4.0 / 3.0 * std::f64::consts::PI * 1e-18 * MieGruneisen::tin().rho0;
        let mass: f64 = a.particles.mass.iter().sum();
        assert!((mass / sphere - 1.0).abs() < 0.02, "{}", mass / sphere);
        assert!(a.config.axisymmetric && a.config.boundaries.is_empty());
        assert_eq!(a.config.dimension, Dimension::Two);
        assert!(a.particles.position.iter().all(|x| x.y > 0.0 && x.z == 0.0));
        assert!((a.deposited_specific_energy - 3e5).abs() < 1e-6);
        let hot = (0..a.particles.len())
            .max_by(|&i, &j| {
                a.particles.specific_energy[i].total_cmp(&a.particles.specific_energy[j])
            })
            .unwrap();
        let x = a.particles.position[hot];
        assert!(x.x < -0.8e-6 && x.y < 0.5 * x.x.abs(), "{x:?}");
        let e = DropletSpec {
            symmetry: Symmetry::Axisymmetric,
            absorption: AngularAbsorption::Linear {
                metal: crate::laser::fresnel::Metal::liquid_tin_800nm(),
                e_field: DVec3::Y,
            },
            ..spec()
        }
        .build()
        .unwrap_err();
        assert_eq!(e.field, "symmetry");
    }

    #[test]
    fn bad_specs_name_the_field() {
        let e = DropletSpec {
            spacing_m: 5e-7,
            ..spec()
        }
        .build()
        .unwrap_err();
        assert_eq!(e.field, "spacing_m");
        let e = DropletSpec {
            heating_depth_m: -1.0,
            ..spec()
        }
        .build()
        .unwrap_err();
        assert_eq!(e.field, "heating_depth_m");
        let e = DropletSpec {
            heating: Heating::Amplitude(f64::NAN),
            ..spec()
        }
        .build()
        .unwrap_err();
        assert_eq!(e.field, "heating");
        let e = DropletSpec {
            radius_m: 0.0,
            ..spec()
        }
        .build()
        .unwrap_err();
        assert!(e.to_string().contains("radius_m") && e.to_string().contains("(0, 1e-3]"));
    }
}
