//! Rate-dependent tensile (spall) strength of liquid tin and the pair
//! fracture criterion.
//!
//! Seed, "Tensile strength of liquid tin": each particle pair whose Riemann
//! contact pressure reaches the tensile strength at the current strain rate
//! loses its connection, with instant relaxation of the tensile stress.
//! Implementation (docs/physics.md §1.8): a pair breaks when
//! P*_ij ≤ −σ(ε̇_ij); a broken pair carries no tension (both sides see a
//! free surface) but still carries compression if its particles meet again.
//! Broken is for good: the same two particles never re-bond. Pairs that
//! first come within the kernel support later (after the crack opened) start
//! bonded.
//!
//! **Strain-rate estimator.** ε̇_ij = (ε̇_i + ε̇_j)/2, where ε̇_i is particle
//! i's loading rate: the peak volumetric expansion rate max(0, −ρ̇_i/ρ_i) of
//! its current tensile episode (reset to the instantaneous rate whenever
//! P_i ≥ 0). In uniaxial strain (the spall experiments behind the fit) the
//! volumetric rate equals the 1D strain rate; in isotropic expansion it is
//! three times the normal pair rate (u_j − u_i)/r. The peak, not the
//! instantaneous rate, is used because material being unloaded by a release
//! wave has a small instantaneous rate but was loaded fast: with the
//! instantaneous rate a uniformly stretched tin slab at 1e8 1/s broke at its
//! release fronts after 54 ps at σ(0) instead of in the interior at 214 ps.

use serde::{Deserialize, Serialize};

/// Tensile strength σ(ε̇) (Pa) as a function of the strain rate (1/s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum TensileStrength {
    /// σ = σ0 + A·ε̇ⁿ, capped at `cap_pa` (docs/physics.md §3 "recommended fit").
    PowerLaw {
        /// Quasi-static strength σ0 (Pa).
        sigma0_pa: f64,
        /// Coefficient A (Pa·sⁿ).
        coefficient_pa: f64,
        /// Exponent n.
        exponent: f64,
        /// Upper bound (Pa).
        cap_pa: f64,
    },
    /// Piecewise linear in (log ε̇, log σ) through the points, constant
    /// outside them, capped at `cap_pa`.
    Table {
        /// Strain rates (1/s), increasing.
        strain_rates_s: Vec<f64>,
        /// Strengths (Pa).
        strengths_pa: Vec<f64>,
        /// Upper bound (Pa).
        cap_pa: f64,
    },
}

/// 0.8 |P_min| of the same-formula tin EOS: 0.8 ρ0c0²/(4s) = 5.65 GPa
/// (docs/physics.md §3: the strength must not exceed the EOS spinodal).
pub const TIN_STRENGTH_CAP_PA: f64 = 0.8 * 6824.0 * 2450.0 * 2450.0 / (4.0 * 1.45);

impl Default for TensileStrength {
    /// Liquid tin: σ0 = 0.12 GPa (Kanel et al. 2015, via the seed) and
    /// 1.9 GPa at 1.3e9 1/s (Ashitkov et al. 2016, via the seed) with Grady's
    /// 1/3 exponent: A = (1.9 − 0.12) GPa / (1.3e9)^(1/3) = 1.631e-3 GPa s^(1/3).
    fn default() -> Self {
        let exponent = 1.0 / 3.0;
        TensileStrength::PowerLaw {
            sigma0_pa: 0.12e9,
            coefficient_pa: (1.9e9 - 0.12e9) / 1.3e9_f64.powf(exponent),
            exponent,
            cap_pa: TIN_STRENGTH_CAP_PA,
        }
    }
}

impl TensileStrength {
    /// σ(ε̇) in Pa; ε̇ < 0 counts as 0.
    pub fn at(&self, strain_rate: f64) -> f64 {
        let rate = strain_rate.max(0.0);
        match self {
            TensileStrength::PowerLaw {
                sigma0_pa,
                coefficient_pa,
                exponent,
                cap_pa,
            } => (sigma0_pa + coefficient_pa * rate.powf(*exponent)).min(*cap_pa),
            TensileStrength::Table {
                strain_rates_s: x,
                strengths_pa: y,
                cap_pa,
            } => {
                let s = if rate <= x[0] {
                    y[0]
                } else if rate >= x[x.len() - 1] {
                    y[y.len() - 1]
                } else {
                    let k = x.partition_point(|v| *v <= rate) - 1;
                    let f = (rate.ln() - x[k].ln()) / (x[k + 1].ln() - x[k].ln());
                    (y[k].ln() + f * (y[k + 1].ln() - y[k].ln())).exp()
                };
                s.min(*cap_pa)
            }
        }
    }

    /// Whether a tension `tension_pa` (Pa, > 0 pulling) reaches the strength
    /// at `strain_rate`: tension ≥ σ(ε̇), the pair-disconnection test. The
    /// power law is bounded by min(σ0, cap) ≤ σ ≤ cap, so a tension below
    /// the lower bound or at the cap decides without evaluating ε̇ⁿ (a `pow`
    /// per pair in the pair loop otherwise); the answer is that of
    /// `tension_pa >= self.at(strain_rate)` in every case.
    #[inline]
    pub fn is_reached_by(&self, tension_pa: f64, strain_rate: f64) -> bool {
        if let TensileStrength::PowerLaw {
            sigma0_pa, cap_pa, ..
        } = self
        {
            if tension_pa < sigma0_pa.min(*cap_pa) {
                return false;
            }
            if tension_pa >= *cap_pa {
                return true;
            }
        }
        tension_pa >= self.at(strain_rate)
    }

    /// The same law read at `rate_scale` times the strain rate:
    /// σ'(ε̇) = σ(s·ε̇). A scaled droplet (radius R_sim) runs its strain
    /// rates R_exp/R_sim times faster than the experimental droplet it
    /// stands for (seed, "Similarity": t_exp = t_sim R_exp/R_sim), so
    /// s = R_sim/R_exp gives each pair the strength the experimental
    /// droplet's tin has at its own, slower rate. For the power law
    /// A' = A·sⁿ; for the table the rates are divided by s.
    pub fn at_rate_scale(&self, rate_scale: f64) -> TensileStrength {
        match self {
            TensileStrength::PowerLaw {
                sigma0_pa,
                coefficient_pa,
                exponent,
                cap_pa,
            } => TensileStrength::PowerLaw {
                sigma0_pa: *sigma0_pa,
                coefficient_pa: coefficient_pa * rate_scale.powf(*exponent),
                exponent: *exponent,
                cap_pa: *cap_pa,
            },
            TensileStrength::Table {
                strain_rates_s,
                strengths_pa,
                cap_pa,
            } => TensileStrength::Table {
                strain_rates_s: strain_rates_s.iter().map(|x| x / rate_scale).collect(),
                strengths_pa: strengths_pa.clone(),
                cap_pa: *cap_pa,
            },
        }
    }

    /// Check the parameters; the error names the field and the range.
    pub fn validate(&self) -> Result<(), String> {
        match self {
            TensileStrength::PowerLaw {
                sigma0_pa,
                coefficient_pa,
                exponent,
                cap_pa,
            } => {
                if !(*sigma0_pa >= 0.0) || !(*coefficient_pa >= 0.0) {
                    return Err("power_law: sigma0_pa and coefficient_pa must be >= 0".into());
                }
                if !(*exponent > 0.0 && *exponent <= 1.0) {
                    return Err(format!(
                        "power_law.exponent must be in (0, 1] (got {exponent})"
                    ));
                }
                if !(*cap_pa > 0.0) {
                    return Err(format!("power_law.cap_pa must be > 0 (got {cap_pa})"));
                }
            }
            TensileStrength::Table {
                strain_rates_s: x,
                strengths_pa: y,
                cap_pa,
            } => {
                if x.len() < 2 || x.len() != y.len() {
                    return Err(
                        "table: strain_rates_s and strengths_pa need the same length, at least 2"
                            .into(),
                    );
                }
                if x.windows(2).any(|w| !(w[1] > w[0])) || !(x[0] > 0.0) {
                    return Err("table.strain_rates_s must be positive and increasing".into());
                }
                if y.iter().any(|v| !(*v > 0.0)) || !(*cap_pa > 0.0) {
                    return Err("table.strengths_pa and cap_pa must be > 0".into());
                }
            }
        }
        Ok(())
    }
}

/// Pair strain rate ε̇_ij = (ε̇_i + ε̇_j)/2 from the two loading rates (1/s).
#[inline]
pub fn pair_strain_rate(loading_rate_i: f64, loading_rate_j: f64) -> f64 {
    0.5 * (loading_rate_i + loading_rate_j)
}

/// Update of a particle's loading rate after a step: in tension (P < 0) the
/// running peak of max(0, −ρ̇/ρ); otherwise the instantaneous value.
#[inline]
pub fn updated_loading_rate(previous: f64, density_rate: f64, density: f64, pressure: f64) -> f64 {
    let now = (-density_rate / density).max(0.0);
    if pressure < 0.0 {
        previous.max(now)
    } else {
        now
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/physics.md §3 table for the n = 1/3 fit.
    #[test]
    fn default_fit_matches_the_documented_table() {
        let s = TensileStrength::default();
        for (rate, gpa) in [
            (1e4, 0.155),
            (1e6, 0.283),
            (1e8, 0.877),
            (1e9, 1.751),
            (1.3e9, 1.900),
            (1e10, 3.634),
        ] {
            assert!(
                (s.at(rate) / 1e9 - gpa).abs() < 2e-3,
                "rate {rate}: {}",
                s.at(rate) / 1e9
            );
        }
        assert!((s.at(0.0) - 0.12e9).abs() < 1.0);
        assert!((s.at(1e14) - TIN_STRENGTH_CAP_PA).abs() < 1.0);
        assert!((TIN_STRENGTH_CAP_PA - 5.65e9).abs() < 0.01e9);
    }

    /// The bounded test gives the answer of the full comparison for
    /// tensions below σ0, between σ0 and the cap and above it, for a cap
    /// below σ0, at rates across the law's range, and for the table.
    #[test]
    fn the_bounded_strength_test_agrees_with_the_strength() {
        let laws = [
            TensileStrength::default(),
            TensileStrength::PowerLaw {
                sigma0_pa: 2e9,
                coefficient_pa: 1e6,
                exponent: 0.5,
                cap_pa: 1e9,
            },
            TensileStrength::Table {
                strain_rates_s: vec![1e4, 1e9],
                strengths_pa: vec![1e8, 1e9],
                cap_pa: 5e8,
            },
        ];
        let (mut decided, mut total) = (0, 0);
        for law in &laws {
            for k in 0..=60 {
                let tension = -1e9 + k as f64 * 1e8 + 0.5e6;
                for e in 0..=14 {
                    let rate = 10f64.powi(e);
                    total += 1;
                    let full = tension >= law.at(rate);
                    assert_eq!(
                        law.is_reached_by(tension, rate),
                        full,
                        "{law:?} {tension} {rate}"
                    );
                    decided += full as usize;
                }
            }
            assert!(!law.is_reached_by(f64::NAN, 1e8));
        }
        assert!(decided > 0 && decided < total);
    }

    #[test]
    fn table_interpolates_in_log_log() {
        let t = TensileStrength::Table {
            strain_rates_s: vec![1e4, 1e9],
            strengths_pa: vec![1e8, 1e9],
            cap_pa: 1e10,
        };
        assert!(t.validate().is_ok());
        // Halfway in log rate is halfway in log strength.
        assert!((t.at(10f64.powf(6.5)) - 10f64.powf(8.5)).abs() / 10f64.powf(8.5) < 1e-12);
        assert_eq!(t.at(1.0), 1e8);
        assert_eq!(t.at(1e12), 1e9);
        let bad = TensileStrength::Table {
            strain_rates_s: vec![1e9, 1e4],
            strengths_pa: vec![1e8, 1e9],
            cap_pa: 1e10,
        };
        assert!(bad.validate().unwrap_err().contains("increasing"));
    }

    /// σ'(ε̇) = σ(s·ε̇) for both laws, so a law read at s = 1/24.5 gives
    /// the strength at 1/24.5 of the rate.
    #[test]
    fn a_rate_scaled_law_reads_the_law_at_the_scaled_rate() {
        let table = TensileStrength::Table {
            strain_rates_s: vec![1e4, 1e7, 1e9],
            strengths_pa: vec![1e8, 4e8, 2e9],
            cap_pa: 1e10,
        };
        for law in [TensileStrength::default(), table] {
            let s = 1.0 / 24.5;
            let scaled = law.at_rate_scale(s);
            assert!(scaled.validate().is_ok());
            for rate in [0.0, 3e5, 2e7, 2.45e9, 6e10, 1e14] {
                let (a, b) = (scaled.at(rate), law.at(s * rate));
                assert!((a - b).abs() <= 1e-9 * b, "rate {rate}: {a} vs {b}");
            }
            assert!(scaled.at(2.45e9) < 0.6 * law.at(2.45e9));
        }
    }

    #[test]
    fn loading_rate_keeps_its_peak_in_tension_only() {
        assert_eq!(pair_strain_rate(1e9, 3e9), 2e9);
        // Expanding at 1e9 1/s (ρ̇/ρ = −1e9) in tension: the peak is kept ...
        let r = updated_loading_rate(0.0, -1e9 * 7000.0, 7000.0, -1e8);
        assert!((r - 1e9).abs() < 1.0);
        // ... while a release recompresses it,
        assert!((updated_loading_rate(r, 1e8 * 7000.0, 7000.0, -5e7) - 1e9).abs() < 1.0);
        // and it resets once the pressure is back to P >= 0.
        assert_eq!(updated_loading_rate(r, 1e8 * 7000.0, 7000.0, 1e6), 0.0);
    }
}
