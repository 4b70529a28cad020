//! Smoothing kernels W(r, h) in 1, 2 and 3 dimensions.
//!
//! Convention: `h` is the smoothing length and both kernels have compact
//! support r < 2h (q = r/h < 2). Normalisation ∫W dV = 1 in the chosen
//! dimension (tested numerically).

use serde::{Deserialize, Serialize};

/// Number of spatial dimensions of a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "u8", into = "u8")]
pub enum Dimension {
    /// Planar 1D (x only).
    One,
    /// Planar 2D (x, y).
    Two,
    /// 3D.
    Three,
}

impl TryFrom<u8> for Dimension {
    type Error = String;
    fn try_from(d: u8) -> Result<Self, String> {
        Dimension::from_count(d as usize).ok_or_else(|| format!("must be 1, 2 or 3 (got {d})"))
    }
}

impl From<Dimension> for u8 {
    fn from(d: Dimension) -> u8 {
        d.count() as u8
    }
}

impl Dimension {
    /// The number of dimensions as an integer.
    pub fn count(self) -> usize {
        match self {
            Dimension::One => 1,
            Dimension::Two => 2,
            Dimension::Three => 3,
        }
    }
    /// From an integer 1..=3.
    pub fn from_count(d: usize) -> Option<Self> {
        match d {
            1 => Some(Dimension::One),
            2 => Some(Dimension::Two),
            3 => Some(Dimension::Three),
            _ => None,
        }
    }
    /// h^d.
    #[inline]
    pub fn power(self, h: f64) -> f64 {
        match self {
            Dimension::One => h,
            Dimension::Two => h * h,
            Dimension::Three => h * h * h,
        }
    }
    /// x^(1/d).
    #[inline]
    pub fn root(self, x: f64) -> f64 {
        match self {
            Dimension::One => x,
            Dimension::Two => x.sqrt(),
            Dimension::Three => x.cbrt(),
        }
    }
}

/// Kernel family.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KernelKind {
    /// M4 cubic B-spline (Monaghan & Lattanzio 1985). docs/physics.md §1.5.
    CubicSpline,
    /// Wendland C2 (Wendland 1995; Dehnen & Aly 2012): no pairing instability.
    WendlandC2,
}

/// A kernel bound to a dimension, with its normalisation constant.
#[derive(Clone, Copy, Debug)]
pub struct Kernel {
    kind: KernelKind,
    dim: Dimension,
    /// σ_d such that W = σ_d f(q) / h^d.
    sigma: f64,
}

/// Support radius in units of h: W = 0 for r ≥ 2h.
pub const SUPPORT: f64 = 2.0;

impl Kernel {
    /// The kernel `kind` in dimension `dim`.
    ///
    /// Cubic spline: σ1 = 2/3, σ2 = 10/(7π), σ3 = 1/π (Monaghan 1992, Eq. 2.6).
    /// Wendland C2: σ1 = 5/8 for (1−q/2)³(1.5q+1); σ2 = 7/(4π), σ3 = 21/(16π)
    /// for (1−q/2)⁴(2q+1) (Dehnen & Aly 2012, Table 1, rescaled to support 2h).
    pub fn new(kind: KernelKind, dim: Dimension) -> Self {
        use std::f64::consts::PI;
        let sigma = match (kind, dim) {
            (KernelKind::CubicSpline, Dimension::One) => 2.0 / 3.0,
            (KernelKind::CubicSpline, Dimension::Two) => 10.0 / (7.0 * PI),
            (KernelKind::CubicSpline, Dimension::Three) => 1.0 / PI,
            (KernelKind::WendlandC2, Dimension::One) => 5.0 / 8.0,
            (KernelKind::WendlandC2, Dimension::Two) => 7.0 / (4.0 * PI),
            (KernelKind::WendlandC2, Dimension::Three) => 21.0 / (16.0 * PI),
        };
        Kernel { kind, dim, sigma }
    }

    /// The kernel family.
    pub fn kind(&self) -> KernelKind {
        self.kind
    }

    /// W(r, h).
    #[inline]
    pub fn value(&self, r: f64, h: f64) -> f64 {
        let q = r / h;
        if q >= SUPPORT {
            return 0.0;
        }
        let f = match (self.kind, self.dim) {
            (KernelKind::CubicSpline, _) => {
                if q < 1.0 {
                    1.0 - 1.5 * q * q + 0.75 * q * q * q
                } else {
                    0.25 * (2.0 - q).powi(3)
                }
            }
            (KernelKind::WendlandC2, Dimension::One) => (1.0 - 0.5 * q).powi(3) * (1.5 * q + 1.0),
            (KernelKind::WendlandC2, _) => (1.0 - 0.5 * q).powi(4) * (2.0 * q + 1.0),
        };
        self.sigma * f / self.dim.power(h)
    }

    /// dW/dr at (r, h); ≤ 0 everywhere.
    #[inline]
    pub fn derivative(&self, r: f64, h: f64) -> f64 {
        let q = r / h;
        if q >= SUPPORT {
            return 0.0;
        }
        let df = match (self.kind, self.dim) {
            (KernelKind::CubicSpline, _) => {
                // Both branches evaluated and selected: q < 1 is unpredictable
                // across a neighbour list.
                let inner = -3.0 * q + 2.25 * q * q;
                let outer = -0.75 * (2.0 - q) * (2.0 - q);
                if q < 1.0 { inner } else { outer }
            }
            (KernelKind::WendlandC2, Dimension::One) => -3.0 * q * (1.0 - 0.5 * q).powi(2),
            (KernelKind::WendlandC2, _) => -5.0 * q * (1.0 - 0.5 * q).powi(3),
        };
        self.sigma * df / (self.dim.power(h) * h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ∫ W dV over the support with the radial measure of each dimension.
    fn integral(k: &Kernel, dim: Dimension, h: f64) -> f64 {
        let n = 200_000;
        let dr = SUPPORT * h / n as f64;
        let measure = |r: f64| match dim {
            Dimension::One => 2.0,
            Dimension::Two => 2.0 * std::f64::consts::PI * r,
            Dimension::Three => 4.0 * std::f64::consts::PI * r * r,
        };
        (0..n)
            .map(|i| {
                let r = (i as f64 + 0.5) * dr;
                k.value(r, h) * measure(r) * dr
            })
            .sum()
    }

    #[test]
    fn kernels_are_normalised_in_every_dimension() {
        for kind in [KernelKind::CubicSpline, KernelKind::WendlandC2] {
            for dim in [Dimension::One, Dimension::Two, Dimension::Three] {
                let k = Kernel::new(kind, dim);
                let s = integral(&k, dim, 0.37);
                assert!((s - 1.0).abs() < 1e-6, "{kind:?} {dim:?}: {s}");
            }
        }
    }

    #[test]
    fn derivative_matches_finite_difference() {
        for kind in [KernelKind::CubicSpline, KernelKind::WendlandC2] {
            for dim in [Dimension::One, Dimension::Two, Dimension::Three] {
                let k = Kernel::new(kind, dim);
                let h = 1.3;
                for i in 1..40 {
                    let r = i as f64 * 0.0649 * h;
                    let d = 1e-6;
                    let fd = (k.value(r + d, h) - k.value(r - d, h)) / (2.0 * d);
                    let an = k.derivative(r, h);
                    assert!(
                        (fd - an).abs() < 1e-7,
                        "{kind:?} {dim:?} r={r}: {an} vs {fd}"
                    );
                    assert!(an <= 0.0);
                }
                assert_eq!(k.value(2.0 * h, h), 0.0);
                assert_eq!(k.derivative(2.0 * h, h), 0.0);
            }
        }
    }
}
