//! Particle initialisation on simple cubic (square, uniform) lattices.
//!
//! Points sit at half-integer multiples of the spacing from the shape's
//! reference point (the box corner, the sphere centre), so no particle lies
//! on a symmetry plane through it and no pair has r = 0 across a mirror.

use super::kernel::Dimension;
use glam::DVec3;

/// A region of space to fill.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// Axis-aligned box [min, max) (a slab or an interval in 1D).
    Box {
        /// Lower corner (m).
        min: DVec3,
        /// Upper corner (m).
        max: DVec3,
    },
    /// Ball |x − centre| ≤ radius (a disc in 2D, an interval in 1D).
    Sphere {
        /// Centre (m).
        centre: DVec3,
        /// Radius (m).
        radius: f64,
    },
}

/// Lattice points of spacing `dx` inside `shape`, in `dim` dimensions, kept
/// only if `keep` accepts them. Each point carries the volume dx^d.
pub fn fill(shape: Shape, dx: f64, dim: Dimension, keep: impl Fn(DVec3) -> bool) -> Vec<DVec3> {
    let d = dim.count();
    let (origin, lo, hi) = match shape {
        Shape::Box { min, max } => (min, min, max),
        Shape::Sphere { centre, radius } => (
            centre,
            centre - DVec3::splat(radius),
            centre + DVec3::splat(radius),
        ),
    };
    let mut range = [(0i64, 0i64); 3];
    for (a, r) in range.iter_mut().enumerate().take(d) {
        *r = (
            ((lo[a] - origin[a]) / dx - 0.5).floor() as i64,
            ((hi[a] - origin[a]) / dx - 0.5).ceil() as i64,
        );
    }
    let inside = |p: DVec3| match shape {
        // Half-open [min, max): a lattice that does not fit the box exactly
        // never puts a point on the upper face (a mirror plane there would
        // make the point its own image).
        Shape::Box { min, max } => (0..d).all(|a| p[a] >= min[a] && p[a] < max[a] - 1e-9 * dx),
        Shape::Sphere { centre, radius } => (p - centre).length() <= radius,
    };
    let mut out = Vec::new();
    for k in range[2].0..=range[2].1 {
        for j in range[1].0..=range[1].1 {
            for i in range[0].0..=range[0].1 {
                let idx = [i, j, k];
                let mut p = DVec3::ZERO;
                for a in 0..d {
                    p[a] = origin[a] + (idx[a] as f64 + 0.5) * dx;
                }
                if inside(p) && keep(p) {
                    out.push(p);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_fill_counts_and_bounds() {
        let pts = fill(
            Shape::Box {
                min: DVec3::ZERO,
                max: DVec3::new(1.0, 0.5, 0.25),
            },
            0.05,
            Dimension::Three,
            |_| true,
        );
        assert_eq!(pts.len(), 20 * 10 * 5);
        assert!(
            pts.iter()
                .all(|p| p.x > 0.0 && p.x < 1.0 && p.z > 0.0 && p.z < 0.25)
        );
    }

    #[test]
    fn sphere_volume_is_recovered() {
        let r = 1.0;
        let dx = 0.05;
        let pts = fill(
            Shape::Sphere {
                centre: DVec3::ZERO,
                radius: r,
            },
            dx,
            Dimension::Three,
            |_| true,
        );
        let vol = pts.len() as f64 * dx * dx * dx;
        let exact = 4.0 / 3.0 * std::f64::consts::PI;
        assert!((vol - exact).abs() / exact < 0.01, "{vol} vs {exact}");
        // No point on the planes through the centre.
        assert!(pts.iter().all(|p| p.x != 0.0 && p.y != 0.0 && p.z != 0.0));
        // A quarter selection is exactly a quarter by symmetry.
        let q = fill(
            Shape::Sphere {
                centre: DVec3::ZERO,
                radius: r,
            },
            dx,
            Dimension::Three,
            |p| p.x > 0.0 && p.y > 0.0,
        );
        assert_eq!(4 * q.len(), pts.len());
    }

    #[test]
    fn one_dimensional_interval() {
        let pts = fill(
            Shape::Box {
                min: DVec3::splat(-0.5),
                max: DVec3::splat(0.0),
            },
            0.1,
            Dimension::One,
            |_| true,
        );
        assert_eq!(pts.len(), 5);
        assert!(pts.iter().all(|p| p.y == 0.0 && p.z == 0.0));
    }
}
