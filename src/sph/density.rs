//! How particle densities are obtained (`numerics.density`): the
//! continuity form, summation, or summation inside with continuity at free
//! surfaces and cracks (docs/numerics.md, "Density").

/// How particle densities are obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DensityModel {
    /// dρ_i/dt = 2ρ_i Σ_j (m_j/ρ_j)(u_i − U*)|W'| (docs/physics.md §1.3). No mass
    /// appears across free surfaces or cracks, but inside strong shocks it
    /// under-compresses by an amount that does not fall with resolution
    /// (docs/numerics.md, "Density").
    Continuity,
    /// ρ_i = Σ_j m_j W(r_ij, h_ij) (self term included), from the particle
    /// positions. Consistent with the particle volumes behind strong shocks,
    /// where the continuity form under-compresses (Noh: 3.25 instead of 4 in
    /// 1D), but it has a kernel deficit at free surfaces. For gases.
    Summation,
    /// Summation density where the kernel support is whole, continuity where
    /// it is not (docs/numerics.md, "Density"); what the strong-shock and
    /// near-vacuum verification cases need; the default. A particle whose support is
    /// complete at t = 0 (ρ^sum_i within [`WHOLE_SUPPORT`] of ρ_i) takes
    /// ρ_i = c_i ρ^sum_i with c_i = ρ_i(0)/ρ^sum_i(0) (which removes the
    /// lattice's partition-of-unity error), so shocks inside the material
    /// compress to the volumes the particles occupy. A particle switches to
    /// continuity for good, from its current density, when its support
    /// touches a free surface that was not there at t = 0, or a state
    /// outside the EOS: a broken pair, a particle past the spinodal, a
    /// guarded EOS state (compressed past the clamp), or a removed particle
    /// within its support or its neighbours'.
    InteriorSummation,
}

/// How far ρ^sum_i(0)/ρ_i(0) may lie from 1 for particle i's support to count
/// as whole (`DensityModel::InteriorSummation`). The cubic-spline lattices
/// at h = 1.2 dx sum to 1 within 1.8e-3 (1D), 2.4e-4 (2D) and 8.1e-4 (3D);
/// a particle 1.5 h below a free surface misses 2.6e-3 of its kernel (1D),
/// one at 1.0 h misses 4.2e-2.
pub const WHOLE_SUPPORT: f64 = 5e-3;

/// c_i = ρ_i(0)/ρ^sum_i(0) where the support is whole (within
/// [`WHOLE_SUPPORT`]), None elsewhere (`DensityModel::InteriorSummation`).
pub(crate) fn initial_summation_scale(density: &[f64], summed: &[f64]) -> Vec<Option<f64>> {
    density
        .iter()
        .zip(summed)
        .map(|(rho, sum)| {
            let ratio = sum / rho;
            ((ratio - 1.0).abs() <= WHOLE_SUPPORT).then(|| 1.0 / ratio)
        })
        .collect()
}
