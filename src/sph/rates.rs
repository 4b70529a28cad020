//! The pair loop: gradients, contact states and the rates of ρ, v and e.
//!
//! Contact SPH (Parshikov & Medin 2002; seed "Equations of material
//! motion"; docs/physics.md §1.3), with |W'| = −dW/dr(r_ij, h_ij),
//! h_ij = (h_i + h_j)/2 and ∇_i W_ij = |W'| e_ij:
//!
//! ```text
//! dρ_i/dt = 2 ρ_i Σ_j (m_j/ρ_j) (u_i − U*_ij) |W'|
//! dv_i/dt = −2 Σ_j m_j P*_ij/(ρ_i ρ_j) |W'| e_ij
//! de_i/dt =  2 Σ_j m_j P*_ij/(ρ_i ρ_j) (u_i − U*_ij) |W'|
//! ```
//!
//! No artificial viscosity: the pair Riemann solution dissipates. The
//! loops run over half lists: each local pair (i, j), j > i, is evaluated
//! once and written to both ends (the contact solution is bitwise
//! antisymmetric, see `riemann`). Each worker thread takes a contiguous
//! block of i and sums into its block of the result plus an overflow for
//! the j past it, added afterwards ([`accumulate`]), so the sums need no
//! atomics. The one shared write is the crack flag of a pair that breaks
//! (`AtomicBool`, one per list entry, set with relaxed ordering: each
//! entry belongs to one pair and is written by the one worker that visits
//! it). The gather versions over full lists (`*_gather`) are the tests'
//! references.

use super::boundary::GhostTransform;
use super::fracture::{TensileStrength, pair_strain_rate};
use super::kernel::{Kernel, SUPPORT};
use super::neighbors::NeighbourList;
use super::riemann::{self, Impedance, Side};
use super::sym_tensor::{SymTensor, monomials};
use glam::{DMat3, DVec3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, Ordering};

/// Order of the states fed to the pair Riemann solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Reconstruction {
    /// Particle values (robust, smears shocks over 3–4 h).
    FirstOrder,
    /// Limited linear extrapolation of P and u_n to the pair midpoint
    /// (MUSCL-type, minmod limiter, first-order fallback in strong
    /// compression; docs/physics.md §1.4).
    Muscl,
}

/// What the pair loop reads of one particle (local or ghost), packed in one
/// record so that a neighbour costs one or two cache lines, not eight.
#[derive(Clone, Copy, Debug, Default)]
pub struct PairParticle {
    /// Position (m).
    pub position: DVec3,
    /// Velocity (m/s).
    pub velocity: DVec3,
    /// Density ρ (kg/m³), what the pair Riemann problem and the EOS see.
    pub density: f64,
    /// The density of the SPH sums: ρ in Cartesian space, the areal density
    /// η = 2π r ρ in r–z (`Geometry::ring`); the particle's kernel-space
    /// volume is m / `sph_density`.
    pub sph_density: f64,
    /// 1/`sph_density`, kept beside it so the pair loop multiplies instead
    /// of dividing.
    pub inv_density: f64,
    /// `Geometry::ring` of the particle: 1 in Cartesian space, 2π r in r–z,
    /// where each pair's P* acts over the mean circumference 2π r̄_ij.
    pub ring: f64,
    /// Pressure (Pa).
    pub pressure: f64,
    /// Sound speed (m/s).
    pub sound_speed: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Smoothing length (m).
    pub smoothing_length: f64,
    /// Us–up slope of the particle's material.
    pub shock_slope: f64,
    /// Loading rate of the current tensile episode (1/s), for the fracture
    /// strength (see `fracture`).
    pub loading_rate: f64,
    /// Impedance for the release of a crack face, ρ·max(c, c_ref) (kg/m²/s)
    /// with c_ref the material's reference sound speed (c0 for Mie–Grüneisen,
    /// 0 for a gas): near the spinodal c → 0, and ρc would turn a tension P
    /// into an unbounded release velocity P/(ρc).
    pub release_impedance: f64,
    /// Expanded past its material's spinodal (ρ < ρ_sp): it holds no
    /// tension, so a pair with it breaks as soon as P* < 0.
    pub cavitated: bool,
    /// Its material can carry tension (a liquid; not a gas). A pair with a
    /// particle that cannot and P* < 0 opens a vacuum between them: each side
    /// releases to P = 0 as at a crack face, without breaking the pair.
    pub holds_tension: bool,
}

/// Local particles followed by ghosts, as the pair loop reads them.
pub struct PairFields<'a> {
    /// Number of local particles (the first records).
    pub n_local: usize,
    /// Locals, then ghosts.
    pub particles: &'a [PairParticle],
}

/// Pressure gradient, strain rate (symmetric part of G_ab = ∂v_a/∂x_b) and
/// kernel-gradient correction matrix of one particle. The pair loop reads
/// only quadratic forms of the two tensors (e·G·e = e·S·e), so only their
/// symmetric parts are kept.
#[derive(Clone, Copy, Debug)]
pub struct Gradients {
    /// ∇P (Pa/m).
    pub pressure: DVec3,
    /// S = sym(∇v) (1/s).
    pub strain_rate: SymTensor,
    /// L_i = [Σ_j (m_j/ρ_j) ∇_i W_ij ⊗ (x_j − x_i)]⁻¹ (symmetric because
    /// ∇_i W_ij ∥ x_j − x_i; identity where not invertible).
    pub correction: SymTensor,
}

impl Default for Gradients {
    fn default() -> Self {
        Gradients {
            pressure: DVec3::ZERO,
            strain_rate: SymTensor::ZERO,
            correction: SymTensor::IDENTITY,
        }
    }
}

impl Gradients {
    /// Image under a ghost transform.
    pub fn image(&self, t: &GhostTransform) -> Gradients {
        Gradients {
            pressure: t.vector(self.pressure),
            strain_rate: self.strain_rate.reflect(t.sign),
            correction: self.correction.reflect(t.sign),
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
    /// Neighbours within the kernel support.
    pub neighbours: u32,
    /// Of those, pairs whose tensile connection is broken.
    pub broken: u32,
}

/// Options of the pair loop.
#[derive(Clone, Debug)]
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
    /// Pair fracture at −σ(ε̇) (None: no fracture).
    pub fracture: Option<TensileStrength>,
}

impl PairLoop {
    /// Whether the loop needs the gradient pass.
    pub fn needs_gradients(&self) -> bool {
        self.reconstruction == Reconstruction::Muscl
            || self.correction == GradientCorrection::PairLine
    }
}

/// Sums of one particle in the gradient pass (before the correction).
#[derive(Clone, Copy, Debug)]
struct GradientSums {
    pressure: DVec3,
    velocity: DMat3,
    moment: DMat3,
}

impl Default for GradientSums {
    /// All zero (glam's matrix `Default` is the identity, not zero).
    fn default() -> Self {
        GradientSums {
            pressure: DVec3::ZERO,
            velocity: DMat3::ZERO,
            moment: DMat3::ZERO,
        }
    }
}

impl GradientSums {
    fn add(&mut self, o: &Self) {
        self.pressure += o.pressure;
        self.velocity += o.velocity;
        self.moment += o.moment;
    }
    /// ∇f = L Σ…, G = G_raw L, L = M⁻¹.
    fn finish(&self, dim: usize) -> Gradients {
        let l = invert_in_dims(self.moment, dim);
        Gradients {
            pressure: l * self.pressure,
            strain_rate: SymTensor::symmetric_part(self.velocity * l),
            correction: SymTensor::symmetric_part(l),
        }
    }
}

/// Per-pair gradient terms with ∇_i W_ij = |W'| e_ij, unweighted by volume:
/// (∇_i W_ij, (P_j − P_i) ∇_i W_ij, (v_j − v_i) ⊗ ∇_i W_ij, r_ij ⊗ ∇_i W_ij).
#[inline]
fn gradient_terms(
    kernel: &Kernel,
    pi: &PairParticle,
    pj: &PairParticle,
) -> Option<(DVec3, DMat3, DMat3)> {
    let rij = pj.position - pi.position;
    let h = 0.5 * (pi.smoothing_length + pj.smoothing_length);
    let r2 = rij.length_squared();
    if r2 == 0.0 || r2 >= (SUPPORT * h) * (SUPPORT * h) {
        return None; // coincident, or in the list's skin outside the support
    }
    let r = r2.sqrt();
    let dw = -kernel.derivative(r, h);
    let gw = rij * (dw / r);
    let dv = pj.velocity - pi.velocity;
    Some((
        gw * (pj.pressure - pi.pressure),
        DMat3::from_cols(dv * gw.x, dv * gw.y, dv * gw.z),
        DMat3::from_cols(rij * gw.x, rij * gw.y, rij * gw.z),
    ))
}

/// The per-particle sums one worker writes while it visits its block of
/// locals [lo, hi): the block's own slice of the result, in place, and an
/// overflow array for the writes past it. In a half list a local pair
/// (i, j) has j > i, so a block writes nowhere below `lo`; the overflow
/// runs from `hi` to the furthest local neighbour its lists name.
pub(crate) struct BlockSums<'a, A> {
    lo: usize,
    hi: usize,
    own: &'a mut [A],
    overflow: Vec<A>,
}

impl<A> std::ops::Index<usize> for BlockSums<'_, A> {
    type Output = A;
    #[inline]
    fn index(&self, k: usize) -> &A {
        if k < self.hi {
            &self.own[k - self.lo]
        } else {
            &self.overflow[k - self.hi]
        }
    }
}

impl<A> std::ops::IndexMut<usize> for BlockSums<'_, A> {
    #[inline]
    fn index_mut(&mut self, k: usize) -> &mut A {
        if k < self.hi {
            &mut self.own[k - self.lo]
        } else {
            &mut self.overflow[k - self.hi]
        }
    }
}

/// Run `visit(i, sums)` for every local i over the half list `nl`, in one
/// contiguous block of i per worker thread (pairs are visited once and
/// write to both ends). Each block sums into its own slice of the result
/// and into an overflow array for the neighbours past its end; the
/// overflows are then added in block order. The extra memory is the
/// overflows, O(N) in all (their reach past each block's end), not one
/// whole array per thread.
fn accumulate<A, F>(nl: &NeighbourList, n: usize, add: fn(&mut A, &A), visit: F) -> Vec<A>
where
    A: Copy + Default + Send + Sync,
    F: Fn(usize, &mut BlockSums<'_, A>) + Sync,
{
    let blocks = rayon::current_num_threads().clamp(1, n.max(1));
    let bound = |b: usize| b * n / blocks;
    let mut total = vec![A::default(); n];
    let mut slices = Vec::with_capacity(blocks);
    let mut rest = total.as_mut_slice();
    for b in 0..blocks {
        let (own, tail) = rest.split_at_mut(bound(b + 1) - bound(b));
        slices.push(own);
        rest = tail;
    }
    let overflows: Vec<(usize, Vec<A>)> = slices
        .into_par_iter()
        .enumerate()
        .map(|(b, own)| {
            let (lo, hi) = (bound(b), bound(b + 1));
            let reach = (lo..hi)
                .flat_map(|i| nl.of(i).iter().map(|&j| j as usize))
                .filter(|&j| j < n)
                .max()
                .map_or(hi, |j| (j + 1).max(hi));
            let mut sums = BlockSums {
                lo,
                hi,
                own,
                overflow: vec![A::default(); reach - hi],
            };
            for i in lo..hi {
                visit(i, &mut sums);
            }
            (hi, sums.overflow)
        })
        .collect();
    total.par_iter_mut().enumerate().for_each(|(k, t)| {
        for (start, o) in &overflows {
            if k >= *start && k < start + o.len() {
                add(t, &o[k - start]);
            }
        }
    });
    total
}

/// SPH gradient estimates ∇f_i = L_i Σ_j (m_j/ρ_j)(f_j − f_i) ∇_i W_ij for P
/// and v, with the correction matrix L_i (identity in `dim` > used axes).
/// `nl` is a half list (each local pair once, see `ListKind::Half`).
///
/// Broken pairs (`broken`, one flag per list entry, may be empty) are left
/// out: no gradient is reconstructed across a crack.
pub fn gradients(
    kernel: &Kernel,
    dim: usize,
    f: &PairFields,
    nl: &NeighbourList,
    broken: &[AtomicBool],
) -> Vec<Gradients> {
    let (ps, n) = (f.particles, f.n_local);
    let sums = accumulate(nl, n, GradientSums::add, |i, out| {
        let pi = &ps[i];
        let vol_i = pi.mass / pi.sph_density;
        let start = nl.offsets[i];
        for (k, &j) in nl.of(i).iter().enumerate() {
            if broken
                .get(start + k)
                .is_some_and(|b| b.load(Ordering::Relaxed))
            {
                continue;
            }
            let j = j as usize;
            let pj = &ps[j];
            let Some((gp, gv, gm)) = gradient_terms(kernel, pi, pj) else {
                continue;
            };
            let vol_j = pj.mass / pj.sph_density;
            out[i].add(&GradientSums {
                pressure: gp * vol_j,
                velocity: gv * vol_j,
                moment: gm * vol_j,
            });
            if j < n {
                // j's terms: Δf and ∇W both flip sign, r ⊗ ∇W is unchanged.
                out[j].add(&GradientSums {
                    pressure: gp * vol_i,
                    velocity: gv * vol_i,
                    moment: gm * vol_i,
                });
            }
        }
    });
    sums.par_iter().map(|s| s.finish(dim)).collect()
}

/// Reference for [`gradients`]: each local gathers over a full list.
pub fn gradients_gather(
    kernel: &Kernel,
    dim: usize,
    f: &PairFields,
    nl: &NeighbourList,
) -> Vec<Gradients> {
    let ps = f.particles;
    (0..f.n_local)
        .into_par_iter()
        .map(|i| {
            let mut s = GradientSums::default();
            for &j in nl.of(i) {
                let pj = &ps[j as usize];
                if let Some((gp, gv, gm)) = gradient_terms(kernel, &ps[i], pj) {
                    let vol = pj.mass / pj.sph_density;
                    s.add(&GradientSums {
                        pressure: gp * vol,
                        velocity: gv * vol,
                        moment: gm * vol,
                    });
                }
            }
            s.finish(dim)
        })
        .collect()
}

/// Summation density ρ_i = m_i W(0, h_i) + Σ_j m_j W(r_ij, h_ij) of the
/// locals (Monaghan 1992, Eq. 2.8, with the symmetrised h_ij), over a half
/// list. Reads only position, mass and smoothing length of the records.
pub fn summation_density(kernel: &Kernel, f: &PairFields, nl: &NeighbourList) -> Vec<f64> {
    let (ps, n) = (f.particles, f.n_local);
    accumulate(
        nl,
        n,
        |a: &mut f64, b: &f64| *a += b,
        |i, out| {
            let pi = &ps[i];
            out[i] += pi.mass * kernel.value(0.0, pi.smoothing_length);
            for &j in nl.of(i) {
                let j = j as usize;
                let pj = &ps[j];
                let w = kernel.value(
                    (pj.position - pi.position).length(),
                    0.5 * (pi.smoothing_length + pj.smoothing_length),
                );
                out[i] += pj.mass * w;
                if j < n {
                    out[j] += pi.mass * w;
                }
            }
        },
    )
}

/// The contact pressure of two sides at rest relative to each other,
/// (Z_r P_l + Z_l P_r)/(Z_l + Z_r) with the acoustic Z = ρc: the part of
/// P* that does not depend on the approach speed.
#[inline]
fn at_rest_contact_pressure(l: &Side, r: &Side) -> f64 {
    let (zl, zr) = (l.density * l.sound_speed, r.density * r.sound_speed);
    if zl + zr > 0.0 {
        (zr * l.pressure + zl * r.pressure) / (zl + zr)
    } else {
        0.5 * (l.pressure + r.pressure)
    }
}

/// minmod(a, b): the smaller in magnitude when signs agree, else 0.
/// Written without data-dependent branches (the signs are unpredictable).
#[inline]
fn minmod(a: f64, b: f64) -> f64 {
    let m = a.abs().min(b.abs()).copysign(a);
    if a * b > 0.0 { m } else { 0.0 }
}

/// The contact solution of one pair, in e_ij = (x_j − x_i)/r orientation.
#[derive(Clone, Copy, Debug)]
struct PairFlux {
    /// e_ij.
    e: DVec3,
    /// |W'| (after the pair correction).
    dw: f64,
    /// P* (Pa).
    pressure: f64,
    /// u_i − U*_i along e_ij (m/s): i's side of the contact.
    rel_i: f64,
    /// U*_j − u_j along e_ij (m/s): j's side (u_j' − U*' in j's orientation).
    rel_j: f64,
    /// w_ij = (v_j − v_i)·e_ij (m/s).
    w: f64,
    /// The pair's tensile connection is broken.
    broken: bool,
    /// Across the r–z axis (a ring and an image, rings of opposite sign):
    /// the dissipative part P* − P*(w = 0) of the contact pressure, 0
    /// elsewhere ([`PairParticle::ring`]; docs/numerics.md "Axisymmetric").
    axis_dissipation: f64,
}

impl ParticleRates {
    fn add(&mut self, o: &Self) {
        self.acceleration += o.acceleration;
        self.density_rate += o.density_rate;
        self.energy_rate += o.energy_rate;
        self.signal_speed = self.signal_speed.max(o.signal_speed);
        self.neighbours += o.neighbours;
        self.broken += o.broken;
    }

    /// Add pair flux `c` of (i, j) to this particle: `me` is i, or j when
    /// `as_j` (then e → −e, u → −u, U* → −U*).
    #[inline]
    fn add_pair(&mut self, me: &PairParticle, other: &PairParticle, c: &PairFlux, as_j: bool) {
        let (e, rel) = if as_j {
            (-c.e, c.rel_j)
        } else {
            (c.e, c.rel_i)
        };
        let weight = 2.0 * c.dw * (me.inv_density * other.inv_density);
        let pair = c.pressure * weight;
        let ring = 0.5 * (me.ring + other.ring);
        // Across the axis the signed r̄ keeps a uniform P at rest in
        // equilibrium, but it can be negative (a ring and the image of a
        // ring farther out), and then the pair's dissipative part
        // −Z w/2 would push the relative motion on instead of damping it.
        // That part, zero at rest, acts over the ring's own circumference.
        let force = c.pressure * ring + c.axis_dissipation * (me.ring - ring);
        self.acceleration -= e * (other.mass * weight * force);
        // Across the r–z axis (an image's signed ring is negative) the pair
        // is not antisymmetric and the work cannot be exact anyway; there
        // the energy takes the weight of the particle's own ring, so that
        // de = P*/ρ² dρ with the density rate below (with r̄ the ring's own
        // image pair, r̄ = 0, would compress it without work).
        let work_ring = if me.ring * other.ring < 0.0 {
            me.ring
        } else {
            ring
        };
        self.energy_rate += other.mass * pair * work_ring * rel;
        self.density_rate += 2.0 * me.density * (other.mass * other.inv_density) * rel * c.dw;
        self.signal_speed = self
            .signal_speed
            .max(me.sound_speed + other.sound_speed - 3.0 * c.w.min(0.0));
        self.neighbours += 1;
        self.broken += c.broken as u32;
    }
}

impl PairLoop {
    /// The contact solution of pair (i, j), or None outside the support.
    #[inline]
    fn flux(
        &self,
        ps: &[PairParticle],
        grad: &[Gradients],
        i: usize,
        j: usize,
        broken: Option<&AtomicBool>,
    ) -> Option<PairFlux> {
        let (pi, pj) = (&ps[i], &ps[j]);
        let rij = pj.position - pi.position;
        let h = 0.5 * (pi.smoothing_length + pj.smoothing_length);
        let r2 = rij.length_squared();
        if r2 == 0.0 || r2 >= (SUPPORT * h) * (SUPPORT * h) {
            return None; // coincident (no direction), or in the list's skin outside the support
        }
        let r = r2.sqrt();
        let mut dw = -self.kernel.derivative(r, h);
        let e = rij * (1.0 / r);
        let muscl = self.reconstruction == Reconstruction::Muscl;
        let corrected = self.correction == GradientCorrection::PairLine;
        let em = if corrected || muscl {
            monomials(e)
        } else {
            [0.0; 6]
        };
        if corrected {
            let kappa =
                0.5 * (grad[i].correction.quadratic(&em) + grad[j].correction.quadratic(&em));
            dw *= kappa.clamp(CORRECTION_CLAMP.0, CORRECTION_CLAMP.1);
        }
        let (ui, uj) = (pi.velocity.dot(e), pj.velocity.dot(e));
        let side = |p: &PairParticle, u: f64| Side {
            pressure: p.pressure,
            velocity: u,
            density: p.density,
            sound_speed: p.sound_speed,
            shock_slope: p.shock_slope,
        };
        let (mut left, mut right) = (side(pi, ui), side(pj, uj));
        let was_broken = broken.is_some_and(|b| b.load(Ordering::Relaxed));
        if muscl && !was_broken {
            reconstruct(
                &mut left,
                &mut right,
                &grad[i],
                &grad[j],
                rij,
                r,
                &em,
                self.strong_compression_fallback,
            );
        }
        let c = riemann::solve(&left, &right, self.impedance);
        let w = uj - ui;
        // A pair breaks at P* ≤ −σ(ε̇_ij), or at any tension once either
        // particle is past the spinodal (docs/physics.md §2: "treat as failed"):
        // the hot skin layer expands past ρ_sp while its strain rate keeps σ
        // near the cap, and the same-formula branch would let it pull at
        // −3 GPa at a tenth of ρ0.
        let breaks_now = !was_broken
            && self.fracture.as_ref().is_some_and(|s| {
                s.is_reached_by(
                    -c.pressure,
                    pair_strain_rate(pi.loading_rate, pj.loading_rate),
                ) || (c.pressure < 0.0 && (pi.cavitated || pj.cavitated))
            });
        if breaks_now && let Some(b) = broken {
            b.store(true, Ordering::Relaxed);
        }
        let is_broken = was_broken || breaks_now;
        let vacuum = !(pi.holds_tension && pj.holds_tension);
        if (is_broken || vacuum) && c.pressure < 0.0 {
            // No tension across a crack, nor in a gas whose pair would pull
            // (the exact Riemann solution opens a vacuum where the acoustic
            // one goes negative): each side sees a free surface, P* = 0,
            // U*_i = u_i + P_i/Z_i, U*_j = u_j − P_j/Z_j (docs/physics.md §1.8),
            // with the release impedance Z = ρ max(c, c_ref).
            return Some(PairFlux {
                e,
                dw,
                pressure: 0.0,
                rel_i: -pi.pressure / pi.release_impedance,
                rel_j: -pj.pressure / pj.release_impedance,
                w,
                broken: is_broken,
                axis_dissipation: 0.0,
            });
        }
        Some(PairFlux {
            e,
            dw,
            pressure: c.pressure,
            rel_i: ui - c.velocity,
            rel_j: c.velocity - uj,
            w,
            broken: is_broken,
            axis_dissipation: if pi.ring * pj.ring < 0.0 {
                c.pressure - at_rest_contact_pressure(&left, &right)
            } else {
                0.0
            },
        })
    }

    /// Rates of every local particle over a half list (each local pair
    /// visited once, both ends updated). `grad` holds the gradients of locals
    /// and ghosts (read when the loop `needs_gradients`).
    ///
    /// `broken` holds one flag per list entry (empty when fracture is off
    /// and nothing is broken); pairs that break in this evaluation are
    /// flagged in it.
    pub fn rates(
        &self,
        f: &PairFields,
        nl: &NeighbourList,
        grad: &[Gradients],
        broken: &[AtomicBool],
    ) -> Vec<ParticleRates> {
        let (ps, n) = (f.particles, f.n_local);
        let mut out = accumulate(nl, n, ParticleRates::add, |i, out| {
            let start = nl.offsets[i];
            for (k, &j) in nl.of(i).iter().enumerate() {
                let j = j as usize;
                let Some(c) = self.flux(ps, grad, i, j, broken.get(start + k)) else {
                    continue;
                };
                out[i].add_pair(&ps[i], &ps[j], &c, false);
                if j < n {
                    out[j].add_pair(&ps[j], &ps[i], &c, true);
                }
            }
        });
        out.par_iter_mut()
            .zip(&ps[..n])
            .for_each(|(r, p)| r.signal_speed = r.signal_speed.max(2.0 * p.sound_speed));
        out
    }

    /// Reference for [`PairLoop::rates`]: each local gathers over a full list.
    pub fn rates_gather(
        &self,
        f: &PairFields,
        nl: &NeighbourList,
        grad: &[Gradients],
    ) -> Vec<ParticleRates> {
        let ps = f.particles;
        (0..f.n_local)
            .into_par_iter()
            .map(|i| {
                let mut out = ParticleRates {
                    signal_speed: 2.0 * ps[i].sound_speed,
                    ..Default::default()
                };
                for &j in nl.of(i) {
                    let j = j as usize;
                    if let Some(c) = self.flux(ps, grad, i, j, None) {
                        out.add_pair(&ps[i], &ps[j], &c, false);
                    }
                }
                out
            })
            .collect()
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
#[allow(clippy::too_many_arguments)]
fn reconstruct(
    l: &mut Side,
    r: &mut Side,
    gi: &Gradients,
    gj: &Gradients,
    rij: DVec3,
    dist: f64,
    em: &[f64; 6],
    fallback: bool,
) {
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
    // e·G·r_ij = |r_ij| e·S·e.
    let (si, sj) = (
        dist * gi.strain_rate.quadratic(em),
        dist * gj.strain_rate.quadratic(em),
    );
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sph::kernel::{Dimension, KernelKind};
    use crate::sph::neighbors::{ListKind, build_neighbour_list};
    use rand::{RngExt, SeedableRng};

    /// A jittered 3D lattice with random states; the last quarter act as ghosts.
    fn records(n_side: usize) -> (Vec<PairParticle>, usize) {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut ps = Vec::new();
        for k in 0..n_side {
            for j in 0..n_side {
                for i in 0..n_side {
                    let jitter = DVec3::new(rng.random(), rng.random(), rng.random()) - 0.5;
                    let density = 1.0 + 0.2 * rng.random::<f64>();
                    ps.push(PairParticle {
                        inv_density: 1.0 / density,
                        position: DVec3::new(i as f64, j as f64, k as f64) + jitter * 0.2,
                        velocity: (DVec3::new(rng.random(), rng.random(), rng.random()) - 0.5)
                            * 0.3,
                        density,
                        pressure: 1.0 + rng.random::<f64>(),
                        sound_speed: 1.0 + 0.5 * rng.random::<f64>(),
                        mass: 1.0,
                        smoothing_length: 1.2 + 0.2 * rng.random::<f64>(),
                        shock_slope: 1.4,
                        loading_rate: 0.0,
                        release_impedance: 1.0,
                        cavitated: false,
                        holds_tension: true,
                        sph_density: density,
                        ring: 1.0,
                    });
                }
            }
        }
        let n_local = ps.len() * 3 / 4;
        (ps, n_local)
    }

    fn close(a: f64, b: f64, scale: f64) -> bool {
        (a - b).abs() <= 1e-12 * scale
    }

    /// The half-pair loops (each pair once, both ends updated) equal the
    /// gather references over full lists, for every option combination.
    #[test]
    fn half_pair_loops_equal_the_gather_references() {
        let (ps, n) = records(8);
        let pos: Vec<DVec3> = ps.iter().map(|p| p.position).collect();
        let h: Vec<f64> = ps.iter().map(|p| p.smoothing_length).collect();
        let full = build_neighbour_list(&pos, &h, n, Dimension::Three, 0.3, ListKind::Full);
        let half = build_neighbour_list(&pos, &h, n, Dimension::Three, 0.3, ListKind::Half);
        let f = PairFields {
            n_local: n,
            particles: &ps,
        };
        let kernel = Kernel::new(KernelKind::CubicSpline, Dimension::Three);
        let (ga, gb) = (
            gradients(&kernel, 3, &f, &half, &[]),
            gradients_gather(&kernel, 3, &f, &full),
        );
        for (i, (a, b)) in ga.iter().zip(&gb).enumerate() {
            assert!(
                (a.pressure - b.pressure).length() < 1e-12 * (1.0 + b.pressure.length()),
                "{i}: {:?} vs {:?}",
                a.pressure,
                b.pressure
            );
            for k in 0..6 {
                assert!(close(a.strain_rate.0[k], b.strain_rate.0[k], 1.0));
                assert!(close(a.correction.0[k], b.correction.0[k], 1.0));
            }
        }
        let (da, db) = (summation_density(&kernel, &f, &half), {
            (0..n)
                .map(|i| {
                    let own = ps[i].mass * kernel.value(0.0, ps[i].smoothing_length);
                    full.of(i).iter().fold(own, |s, &j| {
                        let pj = &ps[j as usize];
                        let hij = 0.5 * (ps[i].smoothing_length + pj.smoothing_length);
                        s + pj.mass * kernel.value((pj.position - ps[i].position).length(), hij)
                    })
                })
                .collect::<Vec<f64>>()
        });
        assert!(da.iter().zip(&db).all(|(a, b)| close(*a, *b, *b)));
        // Ghost gradients: use the locals' own values for the test's ghosts.
        let mut grad = ga.clone();
        grad.extend((n..ps.len()).map(|k| ga[k % n]));
        for reconstruction in [Reconstruction::FirstOrder, Reconstruction::Muscl] {
            for correction in [GradientCorrection::None, GradientCorrection::PairLine] {
                for impedance in [Impedance::Acoustic, Impedance::Shock] {
                    let pl = PairLoop {
                        kernel,
                        reconstruction,
                        impedance,
                        correction,
                        strong_compression_fallback: true,
                        fracture: None,
                    };
                    let (a, b) = (
                        pl.rates(&f, &half, &grad, &[]),
                        pl.rates_gather(&f, &full, &grad),
                    );
                    for (x, y) in a.iter().zip(&b) {
                        assert!(
                            (x.acceleration - y.acceleration).length()
                                < 1e-12 * (1.0 + y.acceleration.length())
                        );
                        assert!(close(
                            x.density_rate,
                            y.density_rate,
                            1.0 + y.density_rate.abs()
                        ));
                        assert!(close(
                            x.energy_rate,
                            y.energy_rate,
                            1.0 + y.energy_rate.abs()
                        ));
                        assert_eq!(x.signal_speed, y.signal_speed);
                        assert_eq!(x.neighbours, y.neighbours);
                    }
                    assert!(b.iter().map(|r| r.neighbours).sum::<u32>() > 40 * n as u32);
                }
            }
        }
    }
}
