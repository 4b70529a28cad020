//! The 1D Lagrangian two-temperature scheme (seed, Appendix B).
//!
//! Grid: nodes j = 0..=N carry positions x_j (depth, m, increasing into the
//! metal; node 0 is the free, irradiated surface, node N a rigid wall) and
//! velocities u_j; cells c = 0..N−1 between nodes j = c and c+1 carry the
//! mass per area m_c (kg/m²), the specific electron energy ε_e and the ion
//! energy ε_i (J/kg). The Lagrangian mass coordinate is dm = ρ dx.
//!
//! One step of length dt, split (Lie) into
//! 1. **hydro** (explicit, compatible energy update, predictor–corrector):
//!    the pressure P = P_i(ρ, ε_i) + P_e(T_e) − P_e(T₀) + q at the half step
//!    drives the nodes, u^{n+1} = u^n + dt·(P_{c−1} − P_c)/m_j, x moves with
//!    ū = (u^n + u^{n+1})/2, and each cell loses P·ΔV (split into the ion
//!    part P_i + q and the electron part P_e). Σ kinetic + internal energy is
//!    then conserved to round-off (Caramana et al. 1998).
//! 2. **laser**: cell c gets the exact integral of J_L over its depth and over
//!    [t, t+dt]: (F_abs/2)[erf((t+dt)/τ_L) − erf(t/τ_L)]·
//!    [e^{−(x_c−x₀)/δ} − e^{−(x_{c+1}−x₀)/δ}] (J/m²).
//! 3. **conduction + exchange** (backward Euler, coefficients lagged): one
//!    tridiagonal solve for T_e^{n+1} with the exchange eliminated cell by
//!    cell (T_i^{n+1} = (C_i T_i + g' T_e^{n+1})/(C_i + g'), g' = α V dt);
//!    the fluxes and exchanges of that solution are then applied to the
//!    energies, so the energy moved is exactly what another cell receives.
//!    First order in dt; unconditionally stable.

use super::coefficients as co;
use super::{ElectronModel, TwoTempParams};
use crate::materials::eos::{EquationOfState, GruneisenModel, MieGruneisen};

/// Error function (Numerical Recipes' erfc Chebyshev fit, fractional error
/// below 1.2e−7). The deposited energy is summed from these values, so its
/// error does not enter the energy balance.
pub fn erf(x: f64) -> f64 {
    let z = x.abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    let ans = t
        * (-z * z - 1.26551223
            + t * (1.00002368
                + t * (0.37409196
                    + t * (0.09678418
                        + t * (-0.18628806
                            + t * (0.27886807
                                + t * (-1.13520398
                                    + t * (1.48851587 + t * (-0.82215223 + t * 0.17087277)))))))))
            .exp();
    if x >= 0.0 { 1.0 - ans } else { ans - 1.0 }
}

/// The state of the 1D column.
#[derive(Clone, Debug)]
pub struct Column {
    /// Node positions (m), node 0 the irradiated surface.
    pub x: Vec<f64>,
    /// Node velocities (m/s).
    pub u: Vec<f64>,
    /// Cell masses per area (kg/m²).
    pub m: Vec<f64>,
    /// Specific electron energy ε_e (J/kg).
    pub e_e: Vec<f64>,
    /// Specific ion energy ε_i (J/kg, Mie–Grüneisen's e).
    pub e_i: Vec<f64>,
    /// Electron temperature (K).
    pub te: Vec<f64>,
    /// Ion temperature (K).
    pub ti: Vec<f64>,
    /// Initial depth of each cell centre (m): the Lagrangian coordinate.
    pub depth0: Vec<f64>,
    /// Time (s), 0 at the pulse peak.
    pub t: f64,
    /// Laser energy deposited so far (J/m²).
    pub laser_in: f64,
    /// Steps taken.
    pub steps: u64,
    /// Highest electron temperature seen (K) and when (s).
    pub peak_te: (f64, f64),
    /// The ion EOS.
    pub eos: MieGruneisen,
    /// Electron model and the run's settings.
    pub model: ElectronModel,
    /// Density that converts the per-volume electron fits to per mass (kg/m³).
    pub electron_density_ref: f64,
    /// Initial temperature (K).
    pub t0: f64,
    p_e0: f64,
    hydro: bool,
}

impl Column {
    /// A column of cells with the given widths at density ρ₀ and
    /// temperatures (T_e, T_i) per cell.
    pub fn new(p: &TwoTempParams, widths: &[f64], te: &[f64], ti: &[f64]) -> Column {
        let eos = MieGruneisen {
            gruneisen_model: GruneisenModel::GammaConstant,
            ..MieGruneisen::tin()
        };
        let n = widths.len();
        let mut x = vec![0.0; n + 1];
        for c in 0..n {
            x[c + 1] = x[c] + widths[c];
        }
        let m: Vec<f64> = widths.iter().map(|w| w * eos.rho0).collect();
        let depth0 = (0..n).map(|c| 0.5 * (x[c] + x[c + 1])).collect();
        let mut col = Column {
            x,
            u: vec![0.0; n + 1],
            m,
            e_e: vec![0.0; n],
            e_i: vec![0.0; n],
            te: te.to_vec(),
            ti: ti.to_vec(),
            depth0,
            t: 0.0,
            laser_in: 0.0,
            steps: 0,
            peak_te: (0.0, 0.0),
            eos,
            model: p.electron_model,
            electron_density_ref: p.electron_reference_density_kg_m3,
            t0: p.initial_temperature_k,
            p_e0: 0.0,
            hydro: p.hydro,
        };
        col.p_e0 = match col.model {
            ElectronModel::Tin => co::p_e(col.t0),
            ElectronModel::Constant { .. } => 0.0,
        };
        for c in 0..n {
            col.e_e[c] = col.electron_energy(te[c]);
            col.e_i[c] = col.eos.specific_heat * (ti[c] - col.t0);
        }
        col.peak_te = (te.iter().cloned().fold(0.0, f64::max), 0.0);
        col
    }

    fn n(&self) -> usize {
        self.m.len()
    }

    /// Cell density (kg/m³).
    pub fn rho(&self, c: usize) -> f64 {
        self.m[c] / (self.x[c + 1] - self.x[c])
    }

    /// Specific electron energy at T (J/kg).
    pub fn electron_energy(&self, t: f64) -> f64 {
        match self.model {
            ElectronModel::Tin => co::electron_energy_density(t) / self.electron_density_ref,
            ElectronModel::Constant { c_e, .. } => c_e * t / self.electron_density_ref,
        }
    }

    /// Electron heat capacity per mass (J/(kg·K)).
    fn electron_cv(&self, t: f64) -> f64 {
        match self.model {
            ElectronModel::Tin => co::c_e(t) / self.electron_density_ref,
            ElectronModel::Constant { c_e, .. } => c_e / self.electron_density_ref,
        }
    }

    fn electron_temperature(&self, e: f64, guess: f64) -> f64 {
        match self.model {
            ElectronModel::Tin => co::electron_temperature(e * self.electron_density_ref, guess),
            ElectronModel::Constant { c_e, .. } => e * self.electron_density_ref / c_e,
        }
    }

    /// Electron pressure at density ρ and T_e, relative to T₀ (Pa):
    /// (ρ/ρ_ref)·(P_e(T_e) − P_e(T₀)) with P_e of eq (3a) — the fit per atom,
    /// so that an expanding hot cell's pressure falls with its density.
    fn p_e(&self, rho: f64, t: f64) -> f64 {
        match self.model {
            ElectronModel::Tin => (rho / self.electron_density_ref) * (co::p_e(t) - self.p_e0),
            ElectronModel::Constant { .. } => 0.0,
        }
    }

    fn kappa(&self, te: f64, ti: f64) -> f64 {
        match self.model {
            ElectronModel::Tin => co::kappa_e(te, ti),
            ElectronModel::Constant { kappa, .. } => kappa,
        }
    }

    fn alpha(&self, te: f64) -> f64 {
        match self.model {
            ElectronModel::Tin => co::alpha(te),
            ElectronModel::Constant { alpha, .. } => alpha,
        }
    }

    /// Ion temperature from ε_i at density ρ: T₀ + (ε_i − e_r(ρ))/C_v, with
    /// e_r the Mie–Grüneisen reference (cold) energy.
    pub fn ion_temperature(&self, rho: f64, e: f64) -> f64 {
        let (_, er) = self.eos.reference_curve(rho);
        self.t0 + (e - er) / self.eos.specific_heat
    }

    /// Ion pressure of cell c with specific energy e (Pa) and its sound speed.
    fn ion_state(&self, rho: f64, e: f64) -> (f64, f64) {
        let s = self.eos.state(rho, e);
        (s.pressure, s.sound_speed)
    }

    /// Total energy per area: electrons, ions, kinetic (J/m²).
    pub fn energies(&self) -> (f64, f64, f64) {
        let n = self.n();
        let (mut ee, mut ei) = (0.0, 0.0);
        for c in 0..n {
            ee += self.m[c] * self.e_e[c];
            ei += self.m[c] * self.e_i[c];
        }
        let mut ke = 0.0;
        for j in 0..=n {
            ke += 0.5 * self.node_mass(j) * self.u[j] * self.u[j];
        }
        (ee, ei, ke)
    }

    fn node_mass(&self, j: usize) -> f64 {
        let n = self.n();
        let left = if j > 0 { self.m[j - 1] } else { 0.0 };
        let right = if j < n { self.m[j] } else { 0.0 };
        0.5 * (left + right)
    }

    /// Artificial viscosity of a cell from the velocity jump (Pa).
    fn viscosity(rho: f64, du: f64, c: f64) -> f64 {
        if du < 0.0 {
            rho * (1.5 * du * du + 0.3 * c * (-du))
        } else {
            0.0
        }
    }

    /// The largest stable step (hydro Courant limit), s.
    pub fn stable_dt(&self, courant: f64) -> f64 {
        if !self.hydro {
            return f64::INFINITY;
        }
        let mut dt = f64::INFINITY;
        for c in 0..self.n() {
            let rho = self.rho(c);
            let (_, ci) = self.ion_state(rho, self.e_i[c]);
            let pe = self.p_e(rho, self.te[c]).max(0.0);
            let cs = (ci * ci + 2.0 * pe / rho).sqrt();
            let dx = self.x[c + 1] - self.x[c];
            let du = (self.u[c + 1] - self.u[c]).abs();
            dt = dt.min(courant * dx / (cs + 2.0 * du));
        }
        dt
    }

    /// Pressures (ion + q, electron) of every cell at positions x, velocities
    /// u and energies (e_i, e_e).
    fn pressures(&self, x: &[f64], u: &[f64], e_i: &[f64], e_e: &[f64]) -> Vec<(f64, f64)> {
        (0..self.n())
            .map(|c| {
                let rho = self.m[c] / (x[c + 1] - x[c]);
                let (pi, ci) = self.ion_state(rho, e_i[c]);
                let te = self.electron_temperature(e_e[c], self.te[c]);
                let q = Self::viscosity(rho, u[c + 1] - u[c], ci);
                (pi + q, self.p_e(rho, te))
            })
            .collect()
    }

    fn hydro_step(&mut self, dt: f64) {
        let n = self.n();
        let accel = |col: &Column, p: &[(f64, f64)], j: usize| -> f64 {
            if j == n {
                return 0.0; // rigid wall
            }
            let left = if j > 0 { p[j - 1].0 + p[j - 1].1 } else { 0.0 };
            let right = p[j].0 + p[j].1;
            (left - right) / col.node_mass(j)
        };
        // Predictor: the half-step state from P^n.
        let p0 = self.pressures(&self.x, &self.u, &self.e_i, &self.e_e);
        let mut xh = self.x.clone();
        let mut uh = self.u.clone();
        for j in 0..=n {
            uh[j] = self.u[j] + 0.5 * dt * accel(self, &p0, j);
            xh[j] = self.x[j] + 0.5 * dt * self.u[j];
        }
        let mut eih = self.e_i.clone();
        let mut eeh = self.e_e.clone();
        for c in 0..n {
            let dv = (xh[c + 1] - xh[c]) - (self.x[c + 1] - self.x[c]);
            eih[c] -= p0[c].0 * dv / self.m[c];
            eeh[c] -= p0[c].1 * dv / self.m[c];
        }
        let ph = self.pressures(&xh, &uh, &eih, &eeh);
        // Corrector with the half-step pressure, compatible energy update.
        let ubar: Vec<f64> = (0..=n)
            .map(|j| self.u[j] + 0.5 * dt * accel(self, &ph, j))
            .collect();
        for ((x, u), ub) in self.x.iter_mut().zip(self.u.iter_mut()).zip(&ubar) {
            *u = 2.0 * ub - *u;
            *x += dt * ub;
        }
        for c in 0..n {
            let dv = dt * (ubar[c + 1] - ubar[c]);
            self.e_i[c] -= ph[c].0 * dv / self.m[c];
            self.e_e[c] -= ph[c].1 * dv / self.m[c];
        }
        self.update_temperatures();
    }

    fn update_temperatures(&mut self) {
        for c in 0..self.n() {
            self.te[c] = self.electron_temperature(self.e_e[c], self.te[c]);
            let rho = self.rho(c);
            self.ti[c] = self.ion_temperature(rho, self.e_i[c]);
        }
    }

    /// Deposit the laser energy of [t, t+dt] (exact integral of J_L).
    fn laser_step(&mut self, dt: f64, fluence: f64, tau: f64, delta: f64) {
        if fluence <= 0.0 {
            return;
        }
        let w = 0.5 * fluence * (erf((self.t + dt) / tau) - erf(self.t / tau));
        let x0 = self.x[0];
        let mut upper = 1.0;
        for c in 0..self.n() {
            let lower = (-(self.x[c + 1] - x0) / delta).exp();
            let q = w * (upper - lower);
            upper = lower;
            self.e_e[c] += q / self.m[c];
            self.laser_in += q;
            if lower < 1e-300 {
                break;
            }
        }
    }

    /// Backward-Euler conduction and exchange, conservative update.
    fn heat_step(&mut self, dt: f64) {
        let n = self.n();
        for c in 0..n {
            self.te[c] = self.electron_temperature(self.e_e[c], self.te[c]);
        }
        let centre: Vec<f64> = (0..n).map(|c| 0.5 * (self.x[c] + self.x[c + 1])).collect();
        let kap: Vec<f64> = (0..n).map(|c| self.kappa(self.te[c], self.ti[c])).collect();
        // Conductance dt·κ̄/Δx between c and c+1 (J/(m²·K)).
        let g: Vec<f64> = (0..n.saturating_sub(1))
            .map(|c| dt * 0.5 * (kap[c] + kap[c + 1]) / (centre[c + 1] - centre[c]))
            .collect();
        let ce: Vec<f64> = (0..n)
            .map(|c| self.m[c] * self.electron_cv(self.te[c]))
            .collect();
        let ci: Vec<f64> = (0..n).map(|c| self.m[c] * self.eos.specific_heat).collect();
        let gx: Vec<f64> = (0..n)
            .map(|c| {
                let gv = self.alpha(self.te[c]) * (self.x[c + 1] - self.x[c]) * dt;
                gv * ci[c] / (ci[c] + gv)
            })
            .collect();
        // Tridiagonal: a_c T_{c−1} + b_c T_c + d_c T_{c+1} = r_c (Thomas).
        let mut cp = vec![0.0; n];
        let mut rp = vec![0.0; n];
        for c in 0..n {
            let gl = if c > 0 { g[c - 1] } else { 0.0 };
            let gr = if c + 1 < n { g[c] } else { 0.0 };
            let a = -gl;
            let b = ce[c] + gl + gr + gx[c];
            let d = -gr;
            let r = ce[c] * self.te[c] + gx[c] * self.ti[c];
            let (pc, pr) = if c > 0 {
                (cp[c - 1], rp[c - 1])
            } else {
                (0.0, 0.0)
            };
            let den = b - a * pc;
            cp[c] = d / den;
            rp[c] = (r - a * pr) / den;
        }
        let mut tn = vec![0.0; n];
        for c in (0..n).rev() {
            tn[c] = rp[c] - if c + 1 < n { cp[c] * tn[c + 1] } else { 0.0 };
        }
        // Conservative application of the fluxes and exchanges.
        for c in 0..n.saturating_sub(1) {
            let flux = g[c] * (tn[c] - tn[c + 1]);
            self.e_e[c] -= flux / self.m[c];
            self.e_e[c + 1] += flux / self.m[c + 1];
        }
        for c in 0..n {
            let q = gx[c] * (tn[c] - self.ti[c]);
            self.e_e[c] -= q / self.m[c];
            self.e_i[c] += q / self.m[c];
        }
        self.update_temperatures();
    }

    /// One step of length dt with the laser (F_abs, τ_L, δ).
    pub fn step(&mut self, dt: f64, laser: (f64, f64, f64)) {
        if self.hydro {
            self.hydro_step(dt);
        }
        self.laser_step(dt, laser.0, laser.1, laser.2);
        self.heat_step(dt);
        self.t += dt;
        self.steps += 1;
        let tmax = self.te.iter().cloned().fold(0.0, f64::max);
        if tmax > self.peak_te.0 {
            self.peak_te = (tmax, self.t);
        }
    }

    /// Total pressure of each cell (Pa, without the viscosity).
    pub fn pressure(&self) -> Vec<f64> {
        (0..self.n())
            .map(|c| {
                let rho = self.rho(c);
                let (pi, _) = self.ion_state(rho, self.e_i[c]);
                pi + self.p_e(rho, self.te[c])
            })
            .collect()
    }

    /// The temperature each cell reaches if its electrons and ions
    /// equilibrate at fixed density: ε_e(T) + C_v T = ε_e(T_e) + C_v T_i (K).
    pub fn equilibrium_temperature(&self, c: usize) -> f64 {
        let cv = self.eos.specific_heat;
        let target = self.e_e[c] + cv * self.ti[c];
        let mut t = 0.5 * (self.te[c] + self.ti[c]);
        for _ in 0..60 {
            let f = self.electron_energy(t) + cv * t - target;
            let d = f / (self.electron_cv(t) + cv);
            t -= d;
            if d.abs() < 1e-10 * t.abs().max(1.0) {
                break;
            }
        }
        t
    }
}

/// Cell widths from the surface: `first` growing by `growth` per cell until
/// the column is `depth` deep (the last cell is trimmed).
pub fn graded_widths(first: f64, growth: f64, depth: f64) -> Vec<f64> {
    let mut w = Vec::new();
    let (mut x, mut d) = (0.0, first);
    while x < depth * (1.0 - 1e-12) {
        let dd = d.min(depth - x);
        w.push(dd);
        x += dd;
        d *= growth;
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params_constant(c_e: f64, alpha: f64, kappa: f64) -> TwoTempParams {
        TwoTempParams {
            electron_model: ElectronModel::Constant { c_e, alpha, kappa },
            electron_reference_density_kg_m3: crate::materials::tin::DENSITY_KG_M3,
            hydro: false,
            ..TwoTempParams::default()
        }
    }

    #[test]
    fn two_temp_erf_matches_table_values() {
        for (x, v) in [
            (0.0, 0.0),
            (0.5, 0.520_499_877_8),
            (1.0, 0.842_700_792_9),
            (2.0, 0.995_322_265_0),
            (-1.0, -0.842_700_792_9),
        ] {
            assert!((erf(x) - v).abs() < 2e-7, "erf({x}) = {}", erf(x));
        }
    }

    /// Uniform column, constant C_e, C_i, α, no conduction, no hydro:
    /// T_e − T_i = ΔT₀ exp(−α (1/C_e + 1/C_i) t) and C_e T_e + C_i T_i
    /// constant (exact). Backward Euler is first order: the error at
    /// t = 2/rate halves with dt (observed order ≥ 0.95), and the energy is
    /// conserved to 1e−12.
    #[test]
    fn two_temp_uniform_exchange_matches_exact_relaxation() {
        let rho0 = crate::materials::tin::DENSITY_KG_M3;
        let (c_e, alpha) = (2.0e5, 0.5e17);
        let p = params_constant(c_e, alpha, 0.0);
        let c_i = rho0 * crate::materials::tin::SPECIFIC_HEAT_J_KG_K;
        let rate = alpha * (1.0 / c_e + 1.0 / c_i);
        let (te0, ti0) = (2.0e4, 505.0);
        let t_end = 2.0 / rate;
        let mean = (c_e * te0 + c_i * ti0) / (c_e + c_i);
        let exact_diff = (te0 - ti0) * (-rate * t_end).exp();
        let exact_te = mean + exact_diff * c_i / (c_e + c_i);
        let mut errs = Vec::new();
        for steps in [100usize, 200, 400] {
            let widths = vec![1e-9; 4];
            let mut col = Column::new(&p, &widths, &[te0; 4], &[ti0; 4]);
            let (e0e, e0i, _) = col.energies();
            let dt = t_end / steps as f64;
            for _ in 0..steps {
                col.step(dt, (0.0, 1.0, 1.0));
            }
            let (ee, ei, _) = col.energies();
            assert!(((ee + ei) - (e0e + e0i)).abs() / (e0e + e0i) < 1e-12);
            let err = (col.te[0] - exact_te).abs() / (te0 - ti0);
            let err_diff = ((col.te[2] - col.ti[2]) - exact_diff).abs() / exact_diff;
            assert!(
                err_diff < 2.0 * 2.0 / steps as f64,
                "steps {steps}: {err_diff}"
            );
            errs.push(err);
        }
        eprintln!("exchange: errors {errs:?}");
        for k in 1..errs.len() {
            let order = (errs[k - 1] / errs[k]).log2();
            eprintln!("exchange: order {order:.3}");
            assert!(
                order > 0.95 && order < 1.1,
                "order {order}, errors {errs:?}"
            );
        }
        assert!(errs[2] < 1e-3, "{errs:?}");
    }

    /// Constant κ and C on an insulated half-space, started from the exact
    /// instantaneous-surface-source solution at t₀:
    /// T − T₀ = E/(C √(π D t)) exp(−x²/(4 D t)), D = κ/C. At t₁ = 4 t₀ the
    /// max error relative to the peak is second order in the cell width
    /// (dt ∝ dx², so the backward-Euler error falls with it).
    #[test]
    fn two_temp_conduction_matches_gaussian_diffusion() {
        let rho0 = crate::materials::tin::DENSITY_KG_M3;
        let (c, kappa) = (1.0e6, 100.0);
        let p = params_constant(c, 0.0, kappa);
        let d = kappa / c;
        let (t0, t1) = (1e-12, 4e-12);
        let e_area = 1e3; // J/m²
        let exact = |x: f64, t: f64| {
            505.0
                + e_area / (c * (std::f64::consts::PI * d * t).sqrt())
                    * (-x * x / (4.0 * d * t)).exp()
        };
        let peak = exact(0.0, t1) - 505.0;
        let mut errs = Vec::new();
        for (dx, steps) in [(4e-9, 50usize), (2e-9, 200), (1e-9, 800)] {
            let n = (1.5e-6 / dx) as usize;
            let widths = vec![dx; n];
            let te: Vec<f64> = (0..n).map(|k| exact((k as f64 + 0.5) * dx, t0)).collect();
            let mut col = Column::new(&p, &widths, &te, &vec![505.0; n]);
            let (e0, _, _) = col.energies();
            let dt = (t1 - t0) / steps as f64;
            for _ in 0..steps {
                col.step(dt, (0.0, 1.0, 1.0));
            }
            let (e1, _, _) = col.energies();
            assert!((e1 - e0).abs() / e0 < 1e-12);
            let err = (0..n)
                .map(|k| (col.te[k] - exact((k as f64 + 0.5) * dx, t1)).abs())
                .fold(0.0, f64::max)
                / peak;
            errs.push(err);
            let _ = rho0;
        }
        eprintln!("conduction: errors {errs:?}");
        for k in 1..errs.len() {
            let order = (errs[k - 1] / errs[k]).log2();
            eprintln!("conduction: order {order:.3}");
            assert!(order > 1.8, "order {order}, errors {errs:?}");
        }
        assert!(errs[2] < 5e-4, "{errs:?}");
    }
}
