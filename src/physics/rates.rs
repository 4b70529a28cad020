//! The pair loop: gradients, contact states and the rates of ρ, v and e.
//!
//! Contact SPH (Parshikov & Medin 2002; seed "Equations of material
//! motion"; PHYSICS.md §1.3), with |W'| = −dW/dr(r_ij, h_ij),
//! h_ij = (h_i + h_j)/2 and ∇_i W_ij = |W'| e_ij:
//!
//! ```text
//! dρ_i/dt = 2 ρ_i Σ_j (m_j/ρ_j) (u_i − U*_ij) |W'|
//! dv_i/dt = −2 Σ_j m_j P*_ij/(ρ_i ρ_j) |W'| e_ij
//! de_i/dt =  2 Σ_j m_j P*_ij/(ρ_i ρ_j) (u_i − U*_ij) |W'|
//! ```
//!
//! No artificial viscosity: the pair Riemann solution dissipates. Each
//! local particle gathers over its neighbour list (pairs are evaluated from
//! both sides, bitwise antisymmetric, see `riemann`), so the loop is
//! embarrassingly parallel and needs no atomics.

use super::kernel::Kernel;
use super::neighbors::NeighbourList;
use super::riemann::{self, Impedance, Side};
use glam::{DMat3, DVec3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Order of the states fed to the pair Riemann solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reconstruction {
    /// Particle values (robust, smears shocks over 3–4 h).
    FirstOrder,
    /// Limited linear extrapolation of P and u_n to the pair midpoint
    /// (MUSCL-type, minmod limiter, first-order fallback in strong
    /// compression; PHYSICS.md §1.4).
    Muscl,
}

/// Fields of local particles followed by ghosts, as the pair loop reads them.
pub struct PairFields<'a> {
    /// Number of local particles (the first entries of every slice).
    pub n_local: usize,
    /// Positions (m).
    pub position: &'a [DVec3],
    /// Velocities (m/s).
    pub velocity: &'a [DVec3],
    /// Densities (kg/m³).
    pub density: &'a [f64],
    /// Pressures (Pa).
    pub pressure: &'a [f64],
    /// Sound speeds (m/s).
    pub sound_speed: &'a [f64],
    /// Masses (kg).
    pub mass: &'a [f64],
    /// Smoothing lengths (m).
    pub smoothing_length: &'a [f64],
    /// Us–up slope of each particle's material.
    pub shock_slope: &'a [f64],
}

/// Pressure gradient, velocity gradient G_ab = ∂v_a/∂x_b, and the
/// kernel-gradient correction matrix of one particle.
#[derive(Clone, Copy, Debug)]
pub struct Gradients {
    /// ∇P (Pa/m).
    pub pressure: DVec3,
    /// ∇v (1/s).
    pub velocity: DMat3,
    /// L_i = [Σ_j (m_j/ρ_j) ∇_i W_ij ⊗ (x_j − x_i)]⁻¹ (identity where not
    /// invertible or not used).
    pub correction: DMat3,
}

impl Default for Gradients {
    fn default() -> Self {
        Gradients {
            pressure: DVec3::ZERO,
            velocity: DMat3::ZERO,
            correction: DMat3::IDENTITY,
        }
    }
}

/// Kernel-gradient correction of the pair sums.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GradientCorrection {
    /// Plain kernel gradients.
    None,
    /// Scale |W'| of each pair by κ_ij = e_ij·½(L_i + L_j)·e_ij, the
    /// corrected-gradient matrix (Rublev & Murzov, arXiv:2410.14646)
    /// projected on the pair line, so the Riemann problem stays 1D and P*, U*
    /// stay symmetric (momentum and energy conserved exactly). It removes the
    /// lattice error of Σ_j V_j |W'| r_ij ≠ 1 (2.2 % for the 1D cubic spline at
    /// h = 1.2 dx), which otherwise shows up as a 1–2 % fast shock. κ is
    /// clamped to [0.5, 2] at free surfaces and cracks.
    PairLine,
}

/// Range of the pair correction factor κ_ij.
pub const CORRECTION_CLAMP: (f64, f64) = (0.5, 2.0);

/// Invert M in the first `dim` dimensions; identity if singular.
fn invert_in_dims(m: DMat3, dim: usize) -> DMat3 {
    let mut full = m;
    for a in dim..3 {
        full.col_mut(a)[a] = 1.0;
    }
    let det = full.determinant();
    if det.abs() > 1e-12 {
        full.inverse()
    } else {
        DMat3::IDENTITY
    }
}

/// Time derivatives of one particle and its signal speed.
#[derive(Clone, Copy, Debug, Default)]
pub struct ParticleRates {
    /// dv/dt (m/s²).
    pub acceleration: DVec3,
    /// dρ/dt (kg/m³/s).
    pub density_rate: f64,
    /// de/dt (J/kg/s).
    pub energy_rate: f64,
    /// max_j (c_i + c_j − 3 min(0, w_ij)), w_ij = (v_j − v_i)·e_ij (m/s).
    pub signal_speed: f64,
}

/// Options of the pair loop.
#[derive(Clone, Copy, Debug)]
pub struct PairLoop {
    /// Smoothing kernel.
    pub kernel: Kernel,
    /// Reconstruction order.
    pub reconstruction: Reconstruction,
    /// Impedance model of the pair Riemann solver.
    pub impedance: Impedance,
    /// Kernel-gradient correction.
    pub correction: GradientCorrection,
    /// Fall back to first order in strong compression, min(c_i, c_j) <
    /// 3(u_i − u_j) (PySPH I02 switch).
    pub strong_compression_fallback: bool,
}

impl PairLoop {
    /// Whether the loop needs the gradient pass.
    pub fn needs_gradients(&self) -> bool {
        self.reconstruction == Reconstruction::Muscl
            || self.correction == GradientCorrection::PairLine
    }
}

/// SPH gradient estimates ∇f_i = L_i Σ_j (m_j/ρ_j)(f_j − f_i) ∇_i W_ij for P
/// and v, with the correction matrix L_i (identity in `dim` > used axes).
pub fn gradients(
    kernel: &Kernel,
    dim: usize,
    f: &PairFields,
    nl: &NeighbourList,
) -> Vec<Gradients> {
    (0..f.n_local)
        .into_par_iter()
        .map(|i| {
            let mut g = Gradients {
                correction: DMat3::ZERO,
                ..Default::default()
            };
            let (xi, hi) = (f.position[i], f.smoothing_length[i]);
            for &j in nl.of(i) {
                let j = j as usize;
                let rij = f.position[j] - xi;
                let r = rij.length();
                if r == 0.0 {
                    continue;
                }
                let dw = -kernel.derivative(r, 0.5 * (hi + f.smoothing_length[j]));
                let grad_w = rij * (dw / r);
                let vol = f.mass[j] / f.density[j];
                g.pressure += grad_w * (vol * (f.pressure[j] - f.pressure[i]));
                let dv = (f.velocity[j] - f.velocity[i]) * vol;
                g.velocity += DMat3::from_cols(dv * grad_w.x, dv * grad_w.y, dv * grad_w.z);
                let dx = rij * vol;
                g.correction += DMat3::from_cols(dx * grad_w.x, dx * grad_w.y, dx * grad_w.z);
            }
            g.correction = invert_in_dims(g.correction, dim);
            g.pressure = g.correction * g.pressure;
            g.velocity *= g.correction;
            g
        })
        .collect()
}

/// Summation density ρ_i = m_i W(0, h_i) + Σ_j m_j W(r_ij, h_ij) of the
/// locals (Monaghan 1992, Eq. 2.8, with the symmetrised h_ij).
pub fn summation_density(
    kernel: &Kernel,
    position: &[DVec3],
    mass: &[f64],
    h: &[f64],
    n_local: usize,
    nl: &NeighbourList,
) -> Vec<f64> {
    (0..n_local)
        .into_par_iter()
        .map(|i| {
            let own = mass[i] * kernel.value(0.0, h[i]);
            nl.of(i).iter().fold(own, |acc, &j| {
                let j = j as usize;
                acc + mass[j] * kernel.value((position[j] - position[i]).length(), 0.5 * (h[i] + h[j]))
            })
        })
        .collect()
}

/// minmod(a, b): the smaller in magnitude when signs agree, else 0.
#[inline]
fn minmod(a: f64, b: f64) -> f64 {
    if a * b <= 0.0 {
        0.0
    } else if a.abs() < b.abs() {
        a
    } else {
        b
    }
}

impl PairLoop {
    /// Rates of every local particle. `grad` holds the gradients of locals and
    /// ghosts (only read with `Reconstruction::Muscl`).
    pub fn rates(
        &self,
        f: &PairFields,
        nl: &NeighbourList,
        grad: &[Gradients],
    ) -> Vec<ParticleRates> {
        (0..f.n_local)
            .into_par_iter()
            .map(|i| self.particle_rates(i, f, nl, grad))
            .collect()
    }

    #[inline]
    fn particle_rates(
        &self,
        i: usize,
        f: &PairFields,
        nl: &NeighbourList,
        grad: &[Gradients],
    ) -> ParticleRates {
        let (xi, vi, rho_i, hi) = (
            f.position[i],
            f.velocity[i],
            f.density[i],
            f.smoothing_length[i],
        );
        let mut out = ParticleRates {
            signal_speed: 2.0 * f.sound_speed[i],
            ..Default::default()
        };
        let muscl = self.reconstruction == Reconstruction::Muscl;
        for &j in nl.of(i) {
            let j = j as usize;
            let rij = f.position[j] - xi;
            let r = rij.length();
            if r == 0.0 {
                continue; // coincident pair: no direction, no force
            }
            let e = rij / r;
            let mut dw = -self
                .kernel
                .derivative(r, 0.5 * (hi + f.smoothing_length[j]));
            if self.correction == GradientCorrection::PairLine {
                let kappa = 0.5 * (e.dot(grad[i].correction * e) + e.dot(grad[j].correction * e));
                dw *= kappa.clamp(CORRECTION_CLAMP.0, CORRECTION_CLAMP.1);
            }
            let (ui, uj) = (vi.dot(e), f.velocity[j].dot(e));
            let mut left = Side {
                pressure: f.pressure[i],
                velocity: ui,
                density: rho_i,
                sound_speed: f.sound_speed[i],
                shock_slope: f.shock_slope[i],
            };
            let mut right = Side {
                pressure: f.pressure[j],
                velocity: uj,
                density: f.density[j],
                sound_speed: f.sound_speed[j],
                shock_slope: f.shock_slope[j],
            };
            if muscl {
                reconstruct(&mut left, &mut right, &grad[i], &grad[j], rij, e, self.strong_compression_fallback);
            }
            let c = riemann::solve(&left, &right, self.impedance);
            let rel = ui - c.velocity;
            let pair = 2.0 * c.pressure * dw / (rho_i * f.density[j]);
            out.acceleration -= e * (f.mass[j] * pair);
            out.energy_rate += f.mass[j] * pair * rel;
            out.density_rate += 2.0 * rho_i * (f.mass[j] / f.density[j]) * rel * dw;
            let w = uj - ui;
            out.signal_speed = out
                .signal_speed
                .max(f.sound_speed[i] + f.sound_speed[j] - 3.0 * w.min(0.0));
        }
        out
    }
}

/// Limited extrapolation of P and u_n from both particles to the pair
/// midpoint: f_i^R = f_i + minmod((∇f)_i·r_ij, Δ)/2, f_j^L = f_j −
/// minmod((∇f)_j·r_ij, Δ)/2 with Δ = f_j − f_i; u_n stays first order when
/// the two slopes disagree in sign. With `fallback`, first order in strong
/// compression, min(c_i, c_j) < 3(u_i − u_j) (PySPH I02 switch). The switch
/// is off by default: in cold gas (c ≈ 0) it fires on every converging pair,
/// and the first-order pre-shock flow heats spuriously (Noh 3D post-shock ρ
/// 34 % low with it, 4.7 % without, quick size).
#[inline]
fn reconstruct(l: &mut Side, r: &mut Side, gi: &Gradients, gj: &Gradients, rij: DVec3, e: DVec3, fallback: bool) {
    if fallback && l.sound_speed.min(r.sound_speed) < 3.0 * (l.velocity - r.velocity) {
        return;
    }
    let dp = r.pressure - l.pressure;
    let (pl, pr) = (
        l.pressure + 0.5 * minmod(gi.pressure.dot(rij), dp),
        r.pressure - 0.5 * minmod(gj.pressure.dot(rij), dp),
    );
    l.pressure = pl;
    r.pressure = pr;
    let (si, sj) = (e.dot(gi.velocity * rij), e.dot(gj.velocity * rij));
    if si * sj > 0.0 {
        let du = r.velocity - l.velocity;
        let (ul, ur) = (
            l.velocity + 0.5 * minmod(si, du),
            r.velocity - 0.5 * minmod(sj, du),
        );
        l.velocity = ul;
        r.velocity = ur;
    }
}
