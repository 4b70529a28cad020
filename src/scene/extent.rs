//! Where a scene's regions lie and how many particles they imply, known
//! before a particle is made: regions that overlap (superposed particles
//! are no physical state) or reach outside the domain are scene errors,
//! and a scene that would not fit in memory is refused with its count.

use super::schema::{Region, ShapeSpec};
use super::{Scene, SceneError, err};

/// Peak bytes a particle of a run takes (state, pair records, neighbour
/// list of ~55 neighbours, rates, scratch): 1.3 kB measured at 1e6
/// particles (`bench`, peak RSS 1295 MB, benches/RESULTS.md 2026-12-18),
/// rounded up.
pub const BYTES_PER_PARTICLE: f64 = 1400.0;

/// The most `output_times_s` a scene may list (each writes a CSV of every
/// particle).
pub const MAX_OUTPUT_TIMES: usize = 10_000;

/// A region's box in the scene's axes: its shape's bounding box cut by
/// its clip (m).
#[derive(Clone, Copy, Debug)]
pub(super) struct Extent {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
}

impl Region {
    /// The bounding box of the region's shape, cut by its clip.
    pub(super) fn extent(&self) -> Extent {
        let (mut lo, mut hi) = match self.shape {
            ShapeSpec::Box { min_m, max_m } => (min_m, max_m),
            ShapeSpec::Sphere { centre_m, radius_m } => (
                centre_m.map(|c| c - radius_m),
                centre_m.map(|c| c + radius_m),
            ),
        };
        if let Some(clip) = &self.clip {
            for a in 0..3 {
                if let Some(m) = clip.min_m[a] {
                    lo[a] = lo[a].max(m);
                }
                if let Some(m) = clip.max_m[a] {
                    hi[a] = hi[a].min(m);
                }
            }
        }
        Extent { lo, hi }
    }

    /// About how many lattice points the region holds in `dims` axes: the
    /// clipped box's point count, and for a sphere at most its volume over
    /// dx^d.
    pub(super) fn particle_estimate(&self, dims: usize) -> f64 {
        let e = self.extent();
        let dx = self.spacing_m;
        let in_box: f64 = (0..dims)
            .map(|a| ((e.hi[a] - e.lo[a]).max(0.0) / dx).floor() + 1.0)
            .product();
        match self.shape {
            ShapeSpec::Box { .. } => in_box,
            ShapeSpec::Sphere { radius_m, .. } => {
                let r = radius_m / dx;
                let ball = match dims {
                    1 => 2.0 * r,
                    2 => std::f64::consts::PI * r * r,
                    _ => 4.0 / 3.0 * std::f64::consts::PI * r.powi(3),
                };
                in_box.min(ball + 1.0)
            }
        }
    }
}

/// Whether two regions share volume in `dims` axes (touching faces do
/// not): their clipped boxes overlap on every axis, and for spheres the
/// shapes themselves come closer than their radii.
fn overlap(a: &Region, b: &Region, dims: usize) -> bool {
    let (ea, eb) = (a.extent(), b.extent());
    let boxes = (0..dims).all(|k| ea.lo[k].max(eb.lo[k]) < ea.hi[k].min(eb.hi[k]));
    if !boxes {
        return false;
    }
    // Distance in `dims` axes from the point `c` to the box of `e`.
    let to_box = |c: [f64; 3], e: &Extent| {
        (0..dims)
            .map(|k| (e.lo[k] - c[k]).max(c[k] - e.hi[k]).max(0.0).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    match (a.shape, b.shape) {
        (ShapeSpec::Box { .. }, ShapeSpec::Box { .. }) => true,
        (ShapeSpec::Sphere { centre_m, radius_m }, ShapeSpec::Box { .. }) => {
            to_box(centre_m, &eb) < radius_m
        }
        (ShapeSpec::Box { .. }, ShapeSpec::Sphere { centre_m, radius_m }) => {
            to_box(centre_m, &ea) < radius_m
        }
        (
            ShapeSpec::Sphere {
                centre_m: c1,
                radius_m: r1,
            },
            ShapeSpec::Sphere {
                centre_m: c2,
                radius_m: r2,
            },
        ) => {
            let d2: f64 = (0..dims).map(|k| (c1[k] - c2[k]).powi(2)).sum();
            d2.sqrt() < r1 + r2
        }
    }
}

/// `regions[k]` with its name, for messages.
fn label(k: usize, r: &Region) -> String {
    if r.name.is_empty() {
        format!("regions[{k}]")
    } else {
        format!("regions[{k}] ({})", r.name)
    }
}

impl Scene {
    /// Refuse regions that overlap one another or reach outside `domain`,
    /// and more than [`MAX_OUTPUT_TIMES`] output times.
    pub(super) fn validate_layout(&self) -> Result<(), SceneError> {
        let dims = self.dimension.count();
        for (i, a) in self.regions.iter().enumerate() {
            for (j, b) in self.regions.iter().enumerate().skip(i + 1) {
                if overlap(a, b, dims) {
                    return Err(err(
                        format!("regions[{j}]"),
                        format!(
                            "{} overlaps {}: superposed particles are no physical state (regions may touch, not overlap)",
                            label(j, b),
                            label(i, a)
                        ),
                    ));
                }
            }
            if let Some(d) = &self.domain {
                let e = a.extent();
                for k in 0..dims {
                    if e.lo[k] < d.min[k] || e.hi[k] > d.max[k] {
                        return Err(err(
                            format!("regions[{i}]"),
                            format!(
                                "{} reaches outside `domain` on axis {k}: [{:e}, {:e}] m against [{:e}, {:e}] m",
                                label(i, a),
                                e.lo[k],
                                e.hi[k],
                                d.min[k],
                                d.max[k]
                            ),
                        ));
                    }
                }
            }
        }
        if self.output_times_s.len() > MAX_OUTPUT_TIMES {
            return Err(err(
                "output_times_s",
                format!(
                    "at most {MAX_OUTPUT_TIMES} output times (each writes every particle; got {})",
                    self.output_times_s.len()
                ),
            ));
        }
        Ok(())
    }

    /// About how many particles the scene makes, before making any.
    pub fn particle_estimate(&self) -> f64 {
        let dims = self.dimension.count();
        self.regions.iter().map(|r| r.particle_estimate(dims)).sum()
    }

    /// Refuse a scene of more than `max_particles` particles, naming the
    /// count, the memory it would take and the largest region.
    pub fn check_budget(&self, max_particles: f64) -> Result<(), SceneError> {
        let dims = self.dimension.count();
        let n = self.particle_estimate();
        if n <= max_particles {
            return Ok(());
        }
        let (k, big) = self
            .regions
            .iter()
            .enumerate()
            .max_by(|a, b| {
                a.1.particle_estimate(dims)
                    .total_cmp(&b.1.particle_estimate(dims))
            })
            .expect("a scene has regions");
        Err(err(
            format!("regions[{k}].spacing_m"),
            format!(
                "the scene makes about {n:.3e} particles ({:.3e} in {}), about {:.1} GB at {BYTES_PER_PARTICLE} bytes each, above the budget of {max_particles:.3e} particles (sim --max-particles; by default what this machine's available memory holds)",
                big.particle_estimate(dims),
                label(k, big),
                n * BYTES_PER_PARTICLE / 1e9
            ),
        ))
    }
}

#[cfg(test)]
mod tests {
    use crate::scene::Scene;

    fn scene(regions: &str, domain: &str) -> Result<Scene, crate::scene::SceneError> {
        Scene::from_yaml(&format!(
            "name: t\ndimension: 1\n{domain}materials:\n  gas: {{ideal_gas: {{gamma: 1.4}}}}\nregions:\n{regions}\nend_time_s: 1.0e-3\n"
        ))
    }

    fn slab(name: &str, lo: f64, hi: f64) -> String {
        format!(
            "  - name: {name}\n    material: gas\n    shape: {{box: {{min_m: [{lo}, 0, 0], max_m: [{hi}, 0, 0]}}}}\n    spacing_m: 1.0e-3\n    density_kg_m3: 1.0\n    pressure_pa: 1.0e5\n"
        )
    }

    /// Slabs that touch are one scene; slabs that overlap, or one that
    /// reaches past the domain, are refused naming the regions.
    #[test]
    fn overlapping_regions_and_regions_outside_the_domain_are_refused() {
        let touching = format!("{}{}", slab("left", -0.5, 0.0), slab("right", 0.0, 0.5));
        assert!(scene(&touching, "").is_ok());
        let over = format!("{}{}", slab("left", -0.5, 0.1), slab("right", 0.0, 0.5));
        let e = scene(&over, "").unwrap_err();
        assert_eq!(e.field, "regions[1]");
        assert!(
            e.message.contains("(right) overlaps regions[0] (left)"),
            "{e}"
        );
        let same = format!("{}{}", slab("a", 0.0, 0.5), slab("b", 0.0, 0.5));
        assert!(scene(&same, "").is_err());
        let domain = "domain: {min: [-1.0, 0, 0], max: [0.4, 0, 0]}\n";
        let e = scene(&touching, domain).unwrap_err();
        assert!(
            e.message
                .contains("(right) reaches outside `domain` on axis 0"),
            "{e}"
        );
    }

    /// The estimate counts the lattice points of a slab and of a 3D ball
    /// without making them, and the budget refuses past it with the count.
    #[test]
    fn the_particle_budget_is_checked_before_allocating() {
        let s = scene(&slab("s", 0.0, 1.0), "").unwrap();
        assert_eq!(s.particle_estimate(), 1001.0);
        assert!(s.check_budget(1001.0).is_ok());
        let e = s.check_budget(1000.0).unwrap_err();
        assert_eq!(e.field, "regions[0].spacing_m");
        assert!(e.message.contains("1.001e3 particles"), "{e}");
        let big = Scene::from_yaml(
            "name: b\ndimension: 3\nmaterials:\n  gas: {ideal_gas: {gamma: 1.4}}\nregions:\n  - material: gas\n    shape: {sphere: {centre_m: [0, 0, 0], radius_m: 1.0}}\n    spacing_m: 1.0e-5\n    density_kg_m3: 1.0\n    pressure_pa: 1.0e5\nend_time_s: 1.0e-3\n",
        )
        .unwrap();
        let n = big.particle_estimate();
        assert!(
            (n / (4.0 / 3.0 * std::f64::consts::PI * 1e15) - 1.0).abs() < 1e-6,
            "{n}"
        );
        assert!(big.check_budget(1e7).unwrap_err().message.contains("GB"));
    }
}
