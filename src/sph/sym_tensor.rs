//! Symmetric 3×3 tensors, stored as their six independent components.
//!
//! The pair loop needs only quadratic forms e·T·e of the symmetric part of
//! the velocity gradient (the strain rate) and of the correction matrix;
//! with the six monomials of e computed once per pair, each form is one
//! six-term dot product.

use glam::{DMat3, DVec3};

/// Components [xx, yy, zz, xy, xz, yz].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SymTensor(pub [f64; 6]);

/// The six monomials [x², y², z², 2xy, 2xz, 2yz] of a direction, so that
/// e·T·e = Σ_k T_k m_k.
#[inline]
pub fn monomials(e: DVec3) -> [f64; 6] {
    [
        e.x * e.x,
        e.y * e.y,
        e.z * e.z,
        2.0 * e.x * e.y,
        2.0 * e.x * e.z,
        2.0 * e.y * e.z,
    ]
}

impl SymTensor {
    /// All zero.
    pub const ZERO: SymTensor = SymTensor([0.0; 6]);
    /// The identity.
    pub const IDENTITY: SymTensor = SymTensor([1.0, 1.0, 1.0, 0.0, 0.0, 0.0]);

    /// Symmetric part (M + Mᵀ)/2 of a matrix.
    pub fn symmetric_part(m: DMat3) -> Self {
        let c = |row: usize, col: usize| 0.5 * (m.col(col)[row] + m.col(row)[col]);
        SymTensor([c(0, 0), c(1, 1), c(2, 2), c(0, 1), c(0, 2), c(1, 2)])
    }

    /// The full matrix.
    pub fn to_mat3(self) -> DMat3 {
        let [xx, yy, zz, xy, xz, yz] = self.0;
        DMat3::from_cols(
            DVec3::new(xx, xy, xz),
            DVec3::new(xy, yy, yz),
            DVec3::new(xz, yz, zz),
        )
    }

    /// e·T·e from the monomials of e.
    #[inline]
    pub fn quadratic(&self, m: &[f64; 6]) -> f64 {
        let t = &self.0;
        t[0] * m[0] + t[1] * m[1] + t[2] * m[2] + t[3] * m[3] + t[4] * m[4] + t[5] * m[5]
    }

    /// Image under the reflection diag(sign): T'_ab = s_a s_b T_ab.
    pub fn reflect(self, sign: DVec3) -> Self {
        let [xx, yy, zz, xy, xz, yz] = self.0;
        SymTensor([
            xx,
            yy,
            zz,
            xy * sign.x * sign.y,
            xz * sign.x * sign.z,
            yz * sign.y * sign.z,
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_form_matches_the_matrix() {
        let m = DMat3::from_cols_array(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.5]);
        let s = SymTensor::symmetric_part(m);
        let e = DVec3::new(0.3, -0.5, 0.81).normalize();
        assert!((s.quadratic(&monomials(e)) - e.dot(m * e)).abs() < 1e-12);
        assert_eq!(SymTensor::symmetric_part(s.to_mat3()), s);
    }

    #[test]
    fn reflection_is_conjugation() {
        let s = SymTensor([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let sign = DVec3::new(-1.0, 1.0, -1.0);
        let r = DMat3::from_diagonal(sign);
        assert_eq!(
            s.reflect(sign),
            SymTensor::symmetric_part(r * s.to_mat3() * r)
        );
    }
}
