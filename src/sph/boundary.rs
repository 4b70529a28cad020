//! Boundaries and the halo (ghost) exchange stage.
//!
//! A free surface (vacuum) needs nothing: particles simply have no neighbours
//! there. Mirror planes and periodic axes are realised with ghost particles,
//! images of local particles within one kernel support of the boundary. The
//! exchange is an explicit stage of the step (`build_ghosts`, then
//! `GhostTransform::apply_*` to fill ghost fields), the same place a
//! distributed-memory version exchanges halos with neighbouring ranks.
//!
//! Mirror plane (docs/physics.md §5.3): x_a → 2q − x_a, v_a → −v_a, scalars
//! copied. For a particle and its own image the pair Riemann problem gives
//! U* = 0: a rigid, adiabatic wall.

use glam::{DMat3, DVec3};
use serde::{Deserialize, Serialize};

/// Coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// x
    X,
    /// y
    Y,
    /// z
    Z,
}

impl Axis {
    /// 0, 1 or 2.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// A boundary condition that needs ghosts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Boundary {
    /// Symmetry plane x_axis = position.
    Mirror {
        /// Normal axis of the plane.
        axis: Axis,
        /// Plane position (m).
        position: f64,
    },
    /// Periodic along `axis` with period max − min.
    Periodic {
        /// Periodic axis.
        axis: Axis,
        /// Lower end (m).
        min: f64,
        /// Upper end (m).
        max: f64,
    },
}

/// Affine map from a local particle to its image: x' = sign ∘ x + offset,
/// v' = sign ∘ v (componentwise), gradients transformed accordingly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GhostTransform {
    /// ±1 per component.
    pub sign: DVec3,
    /// Offset (m).
    pub offset: DVec3,
}

impl GhostTransform {
    /// The identity map.
    pub const IDENTITY: GhostTransform = GhostTransform {
        sign: DVec3::ONE,
        offset: DVec3::ZERO,
    };

    /// `outer ∘ self`.
    fn then(self, outer: GhostTransform) -> GhostTransform {
        GhostTransform {
            sign: outer.sign * self.sign,
            offset: outer.sign * self.offset + outer.offset,
        }
    }
    /// Image position.
    #[inline]
    pub fn position(&self, x: DVec3) -> DVec3 {
        self.sign * x + self.offset
    }
    /// Image of a vector (velocity, scalar gradient).
    #[inline]
    pub fn vector(&self, v: DVec3) -> DVec3 {
        self.sign * v
    }
    /// Image of a tensor G_ab = ∂v_a/∂x_b: G'_ab = s_a s_b G_ab.
    #[inline]
    pub fn tensor(&self, g: DMat3) -> DMat3 {
        // Columns are b, rows a: column b scaled by s_b, then rows by s_a.
        let s = self.sign;
        DMat3::from_cols(g.x_axis * s * s.x, g.y_axis * s * s.y, g.z_axis * s * s.z)
    }
}

/// The ghost set: ghost k is the image of local particle `source[k]` under
/// `transform[k]`.
#[derive(Clone, Debug, Default)]
pub struct Ghosts {
    /// Index of the local particle each ghost is an image of.
    pub source: Vec<u32>,
    /// The map from source to ghost.
    pub transform: Vec<GhostTransform>,
    /// Ghost positions.
    pub position: Vec<DVec3>,
}

impl Ghosts {
    /// Number of ghosts.
    pub fn len(&self) -> usize {
        self.source.len()
    }
    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.source.is_empty()
    }
}

/// Build the ghosts of `positions` for `boundaries`, applied in order so that
/// corner images (e.g. across two mirror planes) arise from composition.
/// `halo` is the width (m) within which a particle gets an image: one kernel
/// support, 2·h_max.
pub fn build_ghosts(positions: &[DVec3], boundaries: &[Boundary], halo: f64) -> Ghosts {
    let mut g = Ghosts::default();
    for b in boundaries {
        let images = positions.len() + g.len();
        for k in 0..images {
            let (src, t) = if k < positions.len() {
                (k as u32, GhostTransform::IDENTITY)
            } else {
                (
                    g.source[k - positions.len()],
                    g.transform[k - positions.len()],
                )
            };
            let x = t.position(positions[src as usize]);
            for outer in boundary_images(b, x, halo) {
                let tt = t.then(outer);
                g.source.push(src);
                g.transform.push(tt);
                g.position.push(tt.position(positions[src as usize]));
            }
        }
    }
    g
}

/// The images (0, 1 or 2) a point at `x` needs for boundary `b`.
fn boundary_images(b: &Boundary, x: DVec3, halo: f64) -> impl Iterator<Item = GhostTransform> {
    let mut out = [None, None];
    match *b {
        Boundary::Mirror { axis, position } => {
            let a = axis.index();
            if (x[a] - position).abs() < halo {
                let mut sign = DVec3::ONE;
                sign[a] = -1.0;
                let mut offset = DVec3::ZERO;
                offset[a] = 2.0 * position;
                out[0] = Some(GhostTransform { sign, offset });
            }
        }
        Boundary::Periodic { axis, min, max } => {
            let a = axis.index();
            let mut shift = |s: f64, slot: usize| {
                let mut offset = DVec3::ZERO;
                offset[a] = s;
                out[slot] = Some(GhostTransform {
                    sign: DVec3::ONE,
                    offset,
                });
            };
            if x[a] - min < halo {
                shift(max - min, 0);
            }
            if max - x[a] < halo {
                shift(min - max, 1);
            }
        }
    }
    out.into_iter().flatten()
}

/// Wrap positions back into the periodic interval after a drift.
pub fn wrap_periodic(positions: &mut [DVec3], boundaries: &[Boundary]) {
    for b in boundaries {
        if let Boundary::Periodic { axis, min, max } = *b {
            let a = axis.index();
            let l = max - min;
            for x in positions.iter_mut() {
                if x[a] < min {
                    x[a] += l;
                } else if x[a] >= max {
                    x[a] -= l;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_mirrors_make_corner_images() {
        let pts = vec![DVec3::new(0.1, 0.1, 0.0), DVec3::new(5.0, 0.1, 0.0)];
        let b = [
            Boundary::Mirror {
                axis: Axis::X,
                position: 0.0,
            },
            Boundary::Mirror {
                axis: Axis::Y,
                position: 0.0,
            },
        ];
        let g = build_ghosts(&pts, &b, 1.0);
        let mut got: Vec<_> = g.position.iter().map(|p| (p.x, p.y)).collect();
        got.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert_eq!(
            got,
            vec![(-0.1, -0.1), (-0.1, 0.1), (0.1, -0.1), (5.0, -0.1)]
        );
        // Velocity of the corner image is reversed in x and y.
        let k = g
            .position
            .iter()
            .position(|p| p.x < 0.0 && p.y < 0.0)
            .unwrap();
        assert_eq!(
            g.transform[k].vector(DVec3::new(1.0, 2.0, 3.0)),
            DVec3::new(-1.0, -2.0, 3.0)
        );
    }

    #[test]
    fn periodic_images_shift_by_the_period() {
        let pts = vec![
            DVec3::new(0.05, 0.0, 0.0),
            DVec3::new(0.5, 0.0, 0.0),
            DVec3::new(0.97, 0.0, 0.0),
        ];
        let b = [Boundary::Periodic {
            axis: Axis::X,
            min: 0.0,
            max: 1.0,
        }];
        let g = build_ghosts(&pts, &b, 0.1);
        let xs: Vec<f64> = g.position.iter().map(|p| p.x).collect();
        assert_eq!(g.source, vec![0, 2]);
        assert!((xs[0] - 1.05).abs() < 1e-15 && (xs[1] + 0.03).abs() < 1e-15);
    }

    #[test]
    fn tensor_image_is_reflection_conjugate() {
        let t = GhostTransform {
            sign: DVec3::new(-1.0, 1.0, 1.0),
            offset: DVec3::ZERO,
        };
        let g = DMat3::from_cols_array(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        let r = DMat3::from_diagonal(t.sign);
        assert_eq!(t.tensor(g), r * g * r);
    }
}
