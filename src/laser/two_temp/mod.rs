//! Two-temperature (2T) model of the skin layer: the heating depth δR from
//! the absorbed fluence (seed, Appendices A and B). No I/O.
//!
//! A 1D Lagrangian column of liquid tin (Mie–Grüneisen ions, the seed's
//! Appendix A electrons) is heated by a Gaussian pulse
//! J_L = F_abs/(τ_L δ √π ρ) · exp(−t²/τ_L²) · exp(−(x − x₀)/δ) (seed,
//! Appendix B), from t = −4τ_L to [`TwoTempParams::end_time_s`] after the
//! pulse peak. The electron energy equation (seed eq 2T-Te) has the
//! conduction ∂/∂m(κ_e ρ ∂T_e/∂m), the exchange −α(T_e − T_i)/ρ and J_L;
//! the ion equation (2T-Ti) the exchange; both lose their P dV work.
//! See [`solver`] for the scheme and [`coefficients`] for the fits.
//!
//! **δR** ([`TwoTempResult::heating_depth_m`]): the seed's δR is the depth at
//! which the heating falls by e (its Q ∝ exp(−((r−R)/δR)²)), taken from the
//! "equilibrium temperature profile" after ~10 ps. Here: the local
//! equilibrium temperature T_eq of each cell (electrons and ions sharing
//! their energy at fixed density), its rise ΔT = T_eq − T₀, and the first
//! depth beyond the maximum of ΔT where ΔT falls to max/e (log-linear
//! interpolation between cells). The maximum is taken over the condensed
//! cells (ρ ≥ [`CONDENSED_FRACTION`]·ρ₀ at the end): the blown-off surface
//! layer, which the seed's SPH removes as ablated, is left out (its depth is
//! [`TwoTempResult::blown_off_depth_m`]). Depth is the Lagrangian (initial) depth of
//! the material from the surface: the depth at which the SPH droplet's
//! particles sit before heating. The Eulerian depth at the end time is
//! reported too.
//!
//! Densities: the fits are per volume at 6.05 g/cm³; the electron energy
//! and heat capacity per mass are the fits divided by that density (per
//! atom, independent of compression: the degenerate-gas C_e per atom
//! changes as ρ^{−2/3}, a few % over the densities reached, neglected).
//! α and κ_e are used per volume as printed. The electron pressure is
//! P_e(T_e) − P_e(T₀): the cold liquid at T₀ is in equilibrium at P = 0 with
//! the Mie–Grüneisen ions alone.

use crate::field_error::FieldError;
pub mod coefficients;
pub mod solver;
pub mod table;

use solver::{Column, graded_widths};

/// The electron coefficients.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ElectronModel {
    /// The seed's Appendix A fits of liquid tin.
    Tin,
    /// Constant C_e (J/(m³·K)), α (W/(m³·K)) and κ (W/(m·K)), no electron
    /// pressure (test problems).
    Constant {
        /// Heat capacity per volume at the reference density.
        c_e: f64,
        /// Exchange coefficient.
        alpha: f64,
        /// Conductivity.
        kappa: f64,
    },
}

/// Optical absorption depth δ of liquid tin at the seed's 800 nm
/// (Ti:sapphire, 780–820 nm): δ = λ/(4πk) with the extinction coefficient
/// k ≈ 6.4 (an estimate: a Drude metal with the reflectance 0.8 that the
/// seed's ≈20 % absorption implies; docs/physics.md §8 gives ≈10 nm in the visible
/// for k ≈ 4–5). 10 nm, m.
pub const SKIN_DEPTH_800NM_M: f64 = 10e-9;

/// Highest absorbed fluence (J/m²) whose run stays below the fits' 100 000 K
/// electron temperature with the default parameters (800 fs, δ = 10 nm,
/// 1 nm surface cell): 0.80 J/cm² peaks at 99 400 K, 0.82 J/cm² passes
/// 100 000 K (the peak is in the surface cell during the pulse).
pub const MAX_FLUENCE_J_M2: f64 = 8.0e3;

/// The hard limit with [`TwoTempParams::allow_beyond_fits`] (J/m²): 10 J/cm².
pub const MAX_FLUENCE_BEYOND_FITS_J_M2: f64 = 1.0e5;

/// Lowest absorbed fluence (J/m²): 1e-4 J/cm², far below any shot of the
/// rig (0.35 J/cm² absorbed at its 0.08 mJ minimum). Down to it the energy
/// balance of a run holds to 3e-13; far below it the heat is lost in the
/// ions' round-off (a relative energy error of 4.5e11 at 1e-30 J/cm²).
pub const MIN_FLUENCE_J_M2: f64 = 1.0;

/// Cells expanded below this fraction of ρ₀ at the end count as blown off
/// (not used for δR's reference maximum).
pub const CONDENSED_FRACTION: f64 = 0.5;

/// Settings of one 2T run (SI).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TwoTempParams {
    /// Absorbed fluence F_abs (J/m²).
    pub fluence_j_m2: f64,
    /// τ_L of the seed's J_L ∝ exp(−t²/τ_L²) (s); 800 fs.
    pub pulse_duration_s: f64,
    /// Optical skin depth δ (m); [`SKIN_DEPTH_800NM_M`].
    pub skin_depth_m: f64,
    /// End time after the pulse peak (s); 10 ps.
    pub end_time_s: f64,
    /// Initial temperature of the liquid (K); the melting point, 505 K.
    pub initial_temperature_k: f64,
    /// Depth of the column (m); its rear is a rigid, insulated wall.
    pub depth_m: f64,
    /// Width of the surface cell (m).
    pub surface_cell_m: f64,
    /// Growth factor of the cell widths with depth.
    pub cell_growth: f64,
    /// Largest time step (s).
    pub max_dt_s: f64,
    /// Courant number of the hydro step.
    pub courant: f64,
    /// Move the material (false: heat conduction and exchange only).
    pub hydro: bool,
    /// Electron coefficients.
    pub electron_model: ElectronModel,
    /// Density that turns the per-volume electron fits into per-mass ones
    /// (kg/m³); the fits' 6050.
    pub electron_reference_density_kg_m3: f64,
    /// Extrapolate the fits beyond T_e = 100 000 K instead of refusing
    /// (the result says so in `fits_exceeded`); fluence up to
    /// [`MAX_FLUENCE_BEYOND_FITS_J_M2`].
    pub allow_beyond_fits: bool,
}

impl Default for TwoTempParams {
    /// The seed's Fig. 7 case: 1 J/cm² absorbed, 800 fs, 10 ps.
    fn default() -> Self {
        TwoTempParams {
            fluence_j_m2: 1e4,
            pulse_duration_s: 800e-15,
            skin_depth_m: SKIN_DEPTH_800NM_M,
            end_time_s: 10e-12,
            initial_temperature_k: crate::materials::tin::MELTING_TEMPERATURE_K,
            depth_m: 2e-6,
            surface_cell_m: 1e-9,
            cell_growth: 1.02,
            max_dt_s: 2e-15,
            courant: 0.4,
            hydro: true,
            electron_model: ElectronModel::Tin,
            electron_reference_density_kg_m3: coefficients::FIT_DENSITY_KG_M3,
            allow_beyond_fits: false,
        }
    }
}

/// A run that cannot be done: the field and its allowed range, or the fits'
/// temperature limit.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TwoTempError {
    /// A setting out of range: the field, what is allowed and what was given.
    #[error("{0}")]
    Input(FieldError),
    /// T_e passed the fits' 100 000 K.
    #[error(
        "two-temp `fluence_j_m2`: T_e reached {te_k:.0} K at t = {time_s:.3e} s, above the 100000 K where the seed's fits hold; the valid absorbed fluence range is (0, {max_j_m2:e}] J/m^2 for 800 fs and a 10 nm skin depth (allow_beyond_fits extrapolates)"
    )]
    TooHot {
        /// The electron temperature reached (K).
        te_k: f64,
        /// When (s).
        time_s: f64,
        /// The default-parameter limit (J/m²).
        max_j_m2: f64,
    },
    /// The profile did not fall to 1/e inside the column.
    #[error("two-temp: the temperature rise does not fall to 1/e inside the {depth_m:e} m column")]
    Shallow {
        /// Column depth (m).
        depth_m: f64,
    },
}

fn input(field: &'static str, message: String) -> TwoTempError {
    TwoTempError::Input(FieldError::new(field, message).in_context("two-temp"))
}

fn check(field: &'static str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<(), TwoTempError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(input(
            field,
            format!("must be in [{lo:e}, {hi:e}] {unit} (got {v:e})"),
        ))
    }
}

impl TwoTempParams {
    /// Check every setting; the error names the field and its range.
    pub fn validate(&self) -> Result<(), TwoTempError> {
        let f = self.fluence_j_m2;
        let max = if self.allow_beyond_fits {
            MAX_FLUENCE_BEYOND_FITS_J_M2
        } else {
            MAX_FLUENCE_J_M2
        };
        if !(f.is_finite() && f >= MIN_FLUENCE_J_M2 && f <= max) {
            let why = if self.allow_beyond_fits {
                "the hard limit with the fits extrapolated"
            } else {
                "where the seed's fits hold (T_e <= 1e5 K, 800 fs, 10 nm skin depth)"
            };
            return Err(input(
                "fluence_j_m2",
                format!(
                    "the absorbed fluence must be in [{MIN_FLUENCE_J_M2:e}, {max:e}] J/m^2 = [{:e}, {}] J/cm^2, {why} (got {f:e} J/m^2)",
                    MIN_FLUENCE_J_M2 / 1e4,
                    max / 1e4
                ),
            ));
        }
        check(
            "pulse_duration_s",
            self.pulse_duration_s,
            10e-15,
            10e-12,
            "s",
        )?;
        check("skin_depth_m", self.skin_depth_m, 1e-9, 100e-9, "m")?;
        check("end_time_s", self.end_time_s, 1e-13, 100e-12, "s")?;
        check(
            "initial_temperature_k",
            self.initial_temperature_k,
            300.0,
            3000.0,
            "K",
        )?;
        check("depth_m", self.depth_m, 0.2e-6, 20e-6, "m")?;
        check(
            "surface_cell_m",
            self.surface_cell_m,
            0.05e-9,
            0.5 * self.skin_depth_m,
            "m",
        )?;
        check("cell_growth", self.cell_growth, 1.0, 1.1, "")?;
        check("max_dt_s", self.max_dt_s, 1e-18, 50e-15, "s")?;
        check("courant", self.courant, 1e-3, 0.9, "")?;
        check(
            "electron_reference_density_kg_m3",
            self.electron_reference_density_kg_m3,
            1e3,
            2e4,
            "kg/m^3",
        )?;
        Ok(())
    }
}

/// Profiles at the end time, from the surface inwards (one entry per cell).
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct Profiles {
    /// Depth of the cell centre below the current surface (m).
    pub x_m: Vec<f64>,
    /// Initial (Lagrangian) depth of the cell centre (m).
    pub depth0_m: Vec<f64>,
    /// Electron temperature (K).
    pub te_k: Vec<f64>,
    /// Ion temperature (K).
    pub ti_k: Vec<f64>,
    /// Local equilibrium temperature (K).
    pub teq_k: Vec<f64>,
    /// Density (kg/m³).
    pub rho_kg_m3: Vec<f64>,
    /// Pressure, ions + electrons (Pa).
    pub pressure_pa: Vec<f64>,
    /// Velocity of the cell centre (m/s, + into the metal).
    pub velocity_m_s: Vec<f64>,
}

/// Energy budget per area (J/m²).
#[derive(Clone, Copy, Debug, Default, serde::Serialize)]
pub struct EnergyBudget {
    /// Laser energy deposited.
    pub laser_j_m2: f64,
    /// Change of the electron energy.
    pub electrons_j_m2: f64,
    /// Change of the ion energy.
    pub ions_j_m2: f64,
    /// Kinetic energy.
    pub kinetic_j_m2: f64,
}

/// The outcome of a run.
#[derive(Clone, Debug, serde::Serialize)]
pub struct TwoTempResult {
    /// Absorbed fluence (J/m²).
    pub fluence_j_m2: f64,
    /// δR: Lagrangian e-fold depth of the equilibrium temperature rise (m).
    pub heating_depth_m: f64,
    /// The same e-fold depth measured below the surface at the end (m).
    pub heating_depth_eulerian_m: f64,
    /// The Gaussian-equivalent depth from the second moment of the same
    /// rise over the condensed cells, √(2 ΣΔT·x² m / ΣΔT·m) with x the
    /// initial depth (m): δR exactly for ΔT ∝ exp(−x²/δR²), insensitive to a
    /// thin hot surface skin that sets the maximum.
    pub heating_depth_gaussian_m: f64,
    /// Initial depth of the blown-off layer (cells with ρ < 0.5 ρ₀ from
    /// the surface at the end), m.
    pub blown_off_depth_m: f64,
    /// |ΔE_e + ΔE_i + E_kin − W_laser| / W_laser.
    pub energy_error_rel: f64,
    /// The budget.
    pub energy: EnergyBudget,
    /// Highest electron temperature (K) and its time after the pulse peak (s).
    pub peak_te_k: f64,
    /// When T_e peaked (s).
    pub peak_te_time_s: f64,
    /// T_e passed the fits' 100 000 K (only with `allow_beyond_fits`).
    pub fits_exceeded: bool,
    /// Highest equilibrium temperature rise at the end (K).
    pub max_rise_k: f64,
    /// End time after the pulse peak (s).
    pub end_time_s: f64,
    /// Time steps.
    pub steps: u64,
    /// Cells.
    pub cells: usize,
    /// The settings.
    pub params: TwoTempParams,
    /// Profiles at the end time.
    pub profiles: Profiles,
}

/// Run the 2T model.
pub fn run(p: &TwoTempParams) -> Result<TwoTempResult, TwoTempError> {
    p.validate()?;
    let widths = graded_widths(p.surface_cell_m, p.cell_growth, p.depth_m);
    let n = widths.len();
    let t0 = p.initial_temperature_k;
    let mut col = Column::new(p, &widths, &vec![t0; n], &vec![t0; n]);
    let (e0e, e0i, _) = col.energies();
    col.t = -4.0 * p.pulse_duration_s;
    let laser = (p.fluence_j_m2, p.pulse_duration_s, p.skin_depth_m);
    while col.t < p.end_time_s * (1.0 - 1e-12) {
        let dt = p
            .max_dt_s
            .min(col.stable_dt(p.courant))
            .min(p.end_time_s - col.t);
        col.step(dt, laser);
        if !p.allow_beyond_fits && col.peak_te.0 > coefficients::MAX_ELECTRON_TEMPERATURE_K {
            return Err(TwoTempError::TooHot {
                te_k: col.peak_te.0,
                time_s: col.peak_te.1,
                max_j_m2: MAX_FLUENCE_J_M2,
            });
        }
    }
    let (ee, ei, ke) = col.energies();
    let energy = EnergyBudget {
        laser_j_m2: col.laser_in,
        electrons_j_m2: ee - e0e,
        ions_j_m2: ei - e0i,
        kinetic_j_m2: ke,
    };
    let energy_error_rel =
        (energy.electrons_j_m2 + energy.ions_j_m2 + energy.kinetic_j_m2 - energy.laser_j_m2).abs()
            / energy.laser_j_m2;
    let pressure = col.pressure();
    let mut prof = Profiles::default();
    for (c, p_c) in pressure.iter().enumerate() {
        let centre = 0.5 * (col.x[c] + col.x[c + 1]);
        prof.x_m.push(centre - col.x[0]);
        prof.depth0_m.push(col.depth0[c]);
        prof.te_k.push(col.te[c]);
        prof.ti_k.push(col.ti[c]);
        prof.teq_k.push(col.equilibrium_temperature(c));
        prof.rho_kg_m3.push(col.rho(c));
        prof.pressure_pa.push(*p_c);
        prof.velocity_m_s.push(0.5 * (col.u[c] + col.u[c + 1]));
    }
    let rise: Vec<f64> = prof.teq_k.iter().map(|t| t - t0).collect();
    let rho0 = col.eos.rho0;
    let first = prof
        .rho_kg_m3
        .iter()
        .position(|r| *r >= CONDENSED_FRACTION * rho0)
        .unwrap_or(n);
    let blown_off_depth_m: f64 = col.m[..first].iter().map(|m| m / rho0).sum();
    let shallow = TwoTempError::Shallow { depth_m: p.depth_m };
    let (d_lag, max_rise) =
        e_fold_depth(&prof.depth0_m[first..], &rise[first..]).ok_or(shallow.clone())?;
    let (d_eul, _) = e_fold_depth(&prof.x_m[first..], &rise[first..]).ok_or(shallow)?;
    let (mut w, mut w2) = (0.0, 0.0);
    for ((r, m), x) in rise.iter().zip(&col.m).zip(&prof.depth0_m).skip(first) {
        let r = r.max(0.0) * m;
        w += r;
        w2 += r * x * x;
    }
    let heating_depth_gaussian_m = (2.0 * w2 / w).sqrt();
    Ok(TwoTempResult {
        fluence_j_m2: p.fluence_j_m2,
        heating_depth_m: d_lag,
        heating_depth_eulerian_m: d_eul,
        heating_depth_gaussian_m,
        blown_off_depth_m,
        energy_error_rel,
        energy,
        peak_te_k: col.peak_te.0,
        peak_te_time_s: col.peak_te.1,
        fits_exceeded: col.peak_te.0 > coefficients::MAX_ELECTRON_TEMPERATURE_K,
        max_rise_k: max_rise,
        end_time_s: col.t,
        steps: col.steps,
        cells: n,
        params: p.clone(),
        profiles: prof,
    })
}

/// The first depth beyond the maximum of `rise` where it falls to max/e
/// (log-linear interpolation), and the maximum. None if it never does.
pub fn e_fold_depth(depth: &[f64], rise: &[f64]) -> Option<(f64, f64)> {
    let (k, &max) = rise.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))?;
    if max <= 0.0 {
        return None;
    }
    let level = max / std::f64::consts::E;
    for c in k + 1..rise.len() {
        if rise[c] <= level {
            let (a, b) = (rise[c - 1], rise[c]);
            let f = if b > 0.0 {
                (a / level).ln() / (a / b).ln()
            } else {
                (a - level) / (a - b)
            };
            return Some((depth[c - 1] + f * (depth[c] - depth[c - 1]), max));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The moment depth √(2⟨x²⟩) of a half-Gaussian exp(−x²/δR²) on a fine
    /// uniform grid is δR (midpoint rule, error < 1e−4).
    #[test]
    fn two_temp_gaussian_moment_depth_of_a_gaussian() {
        let d = 70e-9;
        let (mut w, mut w2) = (0.0, 0.0);
        for k in 0..4000 {
            let x = (k as f64 + 0.5) * 0.1e-9;
            let f = (-(x / d).powi(2)).exp();
            w += f;
            w2 += f * x * x;
        }
        assert!(((2.0 * w2 / w).sqrt() - d).abs() / d < 1e-4);
    }

    #[test]
    fn two_temp_e_fold_depth_of_an_exponential() {
        let x: Vec<f64> = (0..200).map(|k| k as f64 * 1e-9).collect();
        let r: Vec<f64> = x.iter().map(|x| 100.0 * (-x / 37e-9).exp()).collect();
        let (d, m) = e_fold_depth(&x, &r).unwrap();
        assert!((d - 37e-9).abs() < 1e-13, "{d:e}");
        assert!((m - 100.0).abs() < 1e-12);
    }

    #[test]
    fn two_temp_refuses_bad_fluences_naming_the_range() {
        for f in [
            0.0,
            -1.0,
            f64::NAN,
            1e-26,
            0.99 * MIN_FLUENCE_J_M2,
            1.01 * MAX_FLUENCE_J_M2,
        ] {
            let e = run(&TwoTempParams {
                fluence_j_m2: f,
                ..Default::default()
            })
            .unwrap_err();
            let s = e.to_string();
            assert!(
                s.contains("fluence_j_m2") && s.contains("[1e0, 8e3] J/m^2"),
                "{s}"
            );
        }
        // At the lowest fluence taken the energy balance still holds.
        let r = run(&TwoTempParams {
            fluence_j_m2: MIN_FLUENCE_J_M2,
            ..Default::default()
        })
        .unwrap();
        assert!(r.energy_error_rel < 1e-9, "{}", r.energy_error_rel);
    }

    /// A run that passes the fits' 100 000 K although its fluence is inside
    /// the default range (a thinner skin depth concentrates the source) is
    /// refused while it runs, with the range; `allow_beyond_fits` runs it.
    #[test]
    fn two_temp_refuses_runs_above_the_fits_temperature() {
        let p = TwoTempParams {
            fluence_j_m2: MAX_FLUENCE_J_M2,
            skin_depth_m: 5e-9,
            surface_cell_m: 0.5e-9,
            ..Default::default()
        };
        match run(&p) {
            Err(e @ TwoTempError::TooHot { te_k, .. }) => {
                assert!(te_k > 1e5);
                assert!(e.to_string().contains("(0, 8e3] J/m^2"), "{e}");
            }
            other => panic!("{other:?}"),
        }
        let r = run(&TwoTempParams {
            allow_beyond_fits: true,
            ..p
        })
        .unwrap();
        assert!(r.fits_exceeded && r.peak_te_k > 1e5);
    }

    /// Full model (hydro, Appendix A coefficients, laser) at 0.4 J/cm²:
    /// laser input = ΔE_e + ΔE_i + E_kin to 1e−10 relative (the scheme is
    /// conservative; measured ≈ 2e−13), and the deposited energy is F_abs to
    /// 1e−6 (erf fit 1.2e−7, pulse tail before −4τ 8e−9, e^{−L/δ} ≈ 0).
    #[test]
    fn two_temp_full_model_conserves_energy() {
        let r = run(&TwoTempParams {
            fluence_j_m2: 4e3,
            ..Default::default()
        })
        .unwrap();
        assert!(r.energy_error_rel < 1e-10, "{:e}", r.energy_error_rel);
        assert!(
            (r.energy.laser_j_m2 - 4e3).abs() / 4e3 < 1e-6,
            "{:?}",
            r.energy
        );
        assert!(r.energy.kinetic_j_m2 > 0.0 && r.energy.ions_j_m2 > 0.0);
        assert!((r.end_time_s - 10e-12).abs() < 1e-18);
    }

    /// δR across the fluences of the table against bounds that do not come
    /// from the solver: above the optical skin depth δ and below the
    /// diffusion length of a surface source, 2√(D_max t) with
    /// D_max = max κ_e(T_e, T₀)/C_e(T_e) per mass-consistent volume (ν_si
    /// grows with T_i, so T_i = T₀ bounds κ_e from above) and t the time from
    /// the pulse start to the end. And the seed's qualitative claim that δR
    /// hardly depends on fluence: max/min < 1.3 between 0.1 and 0.8 J/cm².
    /// (The seed's 60–80 nm is not reproduced: see docs/two_temp.md.)
    #[test]
    fn two_temp_heating_depth_bounds_and_fluence_insensitivity() {
        let p = TwoTempParams::default();
        let rho0 = crate::materials::tin::DENSITY_KG_M3;
        let d_max = (1..=200)
            .map(|k| {
                let te = 500.0 * k as f64;
                coefficients::kappa_e(te, p.initial_temperature_k)
                    / (coefficients::c_e(te) * rho0 / p.electron_reference_density_kg_m3)
            })
            .fold(0.0, f64::max);
        let t = p.end_time_s + 4.0 * p.pulse_duration_s;
        let bound = 2.0 * (d_max * t).sqrt();
        let depths: Vec<f64> = [0.1, 0.2, 0.4, 0.8]
            .iter()
            .map(|f| {
                run(&TwoTempParams {
                    fluence_j_m2: f * 1e4,
                    ..Default::default()
                })
                .unwrap()
                .heating_depth_m
            })
            .collect();
        for d in &depths {
            assert!(
                *d > p.skin_depth_m && *d < bound,
                "{d:e} not in ({:e}, {bound:e})",
                p.skin_depth_m
            );
        }
        let (lo, hi) = (
            depths.iter().cloned().fold(f64::MAX, f64::min),
            depths.iter().cloned().fold(0.0, f64::max),
        );
        assert!(hi / lo < 1.3, "{depths:?}");
    }

    /// The committed table agrees with fresh runs at two of its fluences to
    /// 1e−5 relative (the CSV keeps 7 digits): a stale table fails here.
    #[test]
    fn two_temp_cached_table_matches_fresh_runs() {
        let t = table::DepthTable::cached();
        assert_eq!(t.rows.len(), table::TABLE_FLUENCES_J_CM2.len());
        for f in [0.1e4, 0.8e4] {
            let fresh = run(&TwoTempParams {
                fluence_j_m2: f,
                ..Default::default()
            })
            .unwrap()
            .heating_depth_m;
            let cached = t.depth_at(f).unwrap();
            assert!(
                (cached - fresh).abs() / fresh < 1e-5,
                "F = {f}: table {cached:e}, fresh {fresh:e}"
            );
        }
        let (lo, hi) = t.range();
        let e = t.depth_at(2.0 * hi).unwrap_err().to_string();
        assert!(
            e.contains("fluence_j_m2") && e.contains(&format!("{lo:e}")),
            "{e}"
        );
    }

    /// Log-linear interpolation between two rows.
    #[test]
    fn two_temp_table_interpolates_in_log_fluence() {
        let t = table::DepthTable::parse("# c\nfluence_j_m2,heating_depth_m\n1e3,1e-7\n1e5,2e-7\n")
            .unwrap();
        assert!((t.depth_at(1e4).unwrap() - 1.5e-7).abs() < 1e-15);
        assert!(t.depth_at(999.0).is_err());
        assert!(table::DepthTable::parse("fluence_j_m2,heating_depth_m\n1e3,x\n").is_err());
    }
}
