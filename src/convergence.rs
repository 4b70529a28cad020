//! The convergence study: every validation quantity
//! ([`crate::validate::validate`]) at a ladder of resolutions R/dx, with
//! the observed order of convergence and a Richardson estimate of the
//! converged value and its uncertainty. Pure computation; the CLI prints
//! the table and writes the files (`validate --resolutions`).
//!
//! The estimate follows the grid-convergence procedure of Celik, Ghia,
//! Roache, Freitas, Coleman & Raad (2008), "Procedure for estimation and
//! reporting of uncertainty due to discretization in CFD applications",
//! J. Fluids Eng. 130, 078001, for the three finest resolutions, with the
//! grid size h ∝ dx = R/n:
//!
//! ```text
//! r21 = n1/n2, r32 = n2/n3            (n1 finest)
//! ε21 = φ2 − φ1, ε32 = φ3 − φ2,  s = sign(ε32/ε21)
//! p = |ln|ε32/ε21| + q(p)| / ln r21,  q(p) = ln((r21^p − s)/(r32^p − s))
//! φ_ext = (r21^p φ1 − φ2)/(r21^p − 1)
//! GCI = 1.25 |φ1 − φ2| / (r21^p − 1)   (the uncertainty of φ1, absolute)
//! ```
//!
//! Where the three values do not converge monotonically (s < 0: they
//! oscillate, as fracture-driven quantities often do; or their increments
//! grow, ln|ε32/ε21| + q(p) ≤ 0, which the outer |·| would otherwise turn
//! into a positive order), or ε21 = 0, there
//! is no order; the estimate is then the finest value and its uncertainty
//! the largest distance of the three finest from it, which is what a
//! reader can say of such data.

use crate::droplet::shot::{ShotDensity, ShotError, StrengthScale};
use crate::validate::{Validation, validate};
use serde::Serialize;

/// The observed order and the Richardson estimate of one quantity.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Estimate {
    /// Observed order p of the three finest resolutions (None: they do
    /// not converge monotonically, or fewer than three).
    pub order: Option<f64>,
    /// The estimated converged value φ_ext (the finest value without an
    /// order).
    pub converged: f64,
    /// Its uncertainty (absolute, in the quantity's unit): the GCI of the
    /// finest value with an order, else the largest distance of the three
    /// finest from the finest.
    pub uncertainty: f64,
}

/// Richardson extrapolation of `values` at resolutions `n` (R/dx, any
/// order, at least one). See the module documentation for the equations.
pub fn richardson(n: &[f64], values: &[f64]) -> Estimate {
    let mut pts: Vec<(f64, f64)> = n.iter().cloned().zip(values.iter().cloned()).collect();
    pts.sort_by(|a, b| b.0.total_cmp(&a.0));
    let finest = pts[0].1;
    let spread = |k: usize| {
        pts.iter()
            .take(k)
            .map(|p| (p.1 - finest).abs())
            .fold(0.0, f64::max)
    };
    let none = Estimate {
        order: None,
        converged: finest,
        uncertainty: spread(3),
    };
    if pts.len() < 3 {
        return none;
    }
    let ((n1, f1), (n2, f2), (n3, f3)) = (pts[0], pts[1], pts[2]);
    let (e21, e32) = (f2 - f1, f3 - f2);
    if e21 == 0.0 || e32 == 0.0 || e32 / e21 < 0.0 {
        return none;
    }
    let (r21, r32) = (n1 / n2, n2 / n3);
    // p ln r21 = ln|ε32/ε21| + q(p): positive only where the increments shrink.
    let rhs = |p: f64| (e32 / e21).abs().ln() + ((r21.powf(p) - 1.0) / (r32.powf(p) - 1.0)).ln();
    let mut p = (e32 / e21).abs().ln() / r21.ln();
    for _ in 0..200 {
        let next = rhs(p).abs() / r21.ln();
        if !next.is_finite() {
            return none;
        }
        if (next - p).abs() < 1e-12 {
            p = next;
            break;
        }
        p = next;
    }
    // Celik's outer |·| also solves the equation of a sequence whose
    // increments grow (p ln r21 = −rhs(p)); only a positive rhs is convergence.
    if !(p.is_finite() && p > 0.0 && rhs(p) > 0.0) {
        return none;
    }
    let rp = r21.powf(p);
    Estimate {
        order: Some(p),
        converged: (rp * f1 - f2) / (rp - 1.0),
        uncertainty: 1.25 * (f1 - f2).abs() / (rp - 1.0),
    }
}

/// One quantity against resolution.
#[derive(Clone, Debug, Serialize)]
pub struct Series {
    /// Case (as in [`crate::validate::Comparison::case`]).
    pub case: String,
    /// Quantity, with its unit.
    pub quantity: String,
    /// The seed's value (NaN where the seed gives none).
    pub seed: f64,
    /// Resolutions R/dx, coarse to fine.
    pub particles_per_radius: Vec<f64>,
    /// The value at each (the replicas' mean where replicated).
    pub values: Vec<f64>,
    /// The replicas' standard deviation at each (0 for one replica).
    pub std: Vec<f64>,
    /// Order and converged value.
    pub estimate: Estimate,
}

/// The convergence study.
#[derive(Clone, Debug, Serialize)]
pub struct Convergence {
    /// Every quantity against resolution.
    pub series: Vec<Series>,
    /// The validation at each resolution, coarse to fine.
    pub runs: Vec<Validation>,
    /// Where the study stopped, if a shot of a finer resolution failed
    /// (`R/dx = N: <the shot's error>`): `series` and `runs` hold the
    /// resolutions before it.
    pub stopped: Option<String>,
}

/// The series of `runs` (validations at increasing resolution): the scalar
/// comparisons and, for each Fig. 9 intensity, the front and rear
/// velocities.
pub fn series_of(runs: &[Validation]) -> Vec<Series> {
    let Some(first) = runs.first() else {
        return Vec::new();
    };
    let n: Vec<f64> = runs
        .iter()
        .map(|v| {
            v.comparisons
                .first()
                .map_or(f64::NAN, |c| c.particles_per_radius)
        })
        .collect();
    let make =
        |case: String, quantity: String, seed: f64, at: &dyn Fn(&Validation) -> (f64, f64)| {
            let (values, std): (Vec<f64>, Vec<f64>) = runs.iter().map(at).unzip();
            Series {
                estimate: richardson(&n, &values),
                case,
                quantity,
                seed,
                particles_per_radius: n.clone(),
                values,
                std,
            }
        };
    let mut out = Vec::new();
    for (k, c) in first.comparisons.iter().enumerate() {
        out.push(make(c.case.clone(), c.quantity.clone(), c.seed, &|v| {
            let c = &v.comparisons[k];
            (c.simulated, c.simulated_std)
        }));
    }
    for (k, p) in first.fig9.iter().enumerate() {
        let i = p.intensity_w_cm2;
        let case = format!("Fig. 9 at {i:.2e} W/cm^2");
        // The seed's spall threshold lies between 1.1 and 1.5e13 W/cm².
        let spall_seed = if i <= 1.1e13 {
            0.0
        } else if i >= 1.5e13 {
            1.0
        } else {
            f64::NAN
        };
        out.push(make(
            case.clone(),
            "rear spall (1 = yes)".into(),
            spall_seed,
            &|v| (v.fig9[k].spall as u8 as f64, 0.0),
        ));
        // 7.3e13 W/cm²'s velocities are already comparisons with the seed's values.
        if (i - 7.3e13).abs() < 1e12 {
            continue;
        }
        out.push(make(
            case.clone(),
            "front transverse (m/s)".into(),
            f64::NAN,
            &|v| (v.fig9[k].front_transverse_m_s, v.fig9[k].front_std_m_s),
        ));
        out.push(make(
            case,
            "rear longitudinal (m/s)".into(),
            f64::NAN,
            &|v| (v.fig9[k].rear_longitudinal_m_s, v.fig9[k].rear_std_m_s),
        ));
    }
    out
}

/// Run the validation at each of `resolutions` (R/dx, sorted coarse to
/// fine here) and estimate every quantity's converged value. A shot that
/// fails at a finer resolution ends the study there with what the coarser
/// ones measured ([`Convergence::stopped`]); one that fails at the
/// coarsest is the error.
pub fn convergence(
    resolutions: &[f64],
    fig9_intensities_w_cm2: &[f64],
    replicas: u32,
    strength_scale: StrengthScale,
    density: ShotDensity,
    progress: &mut dyn FnMut(&str),
) -> Result<Convergence, ShotError> {
    let mut n = resolutions.to_vec();
    n.sort_by(f64::total_cmp);
    n.dedup();
    let (mut runs, mut stopped) = (Vec::new(), None);
    for &k in &n {
        match validate(
            k,
            fig9_intensities_w_cm2,
            replicas,
            strength_scale,
            density,
            &mut |case| progress(&format!("R/dx = {k}: {case}")),
        ) {
            Ok(v) => runs.push(v),
            Err(e) if runs.is_empty() => return Err(e),
            Err(e) => {
                stopped = Some(format!("R/dx = {k}: {e}"));
                break;
            }
        }
    }
    Ok(Convergence {
        series: series_of(&runs),
        runs,
        stopped,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// φ(n) = φ∞ + C n^(−p) sampled at a non-uniform ladder gives back p
    /// and φ∞ to the iteration's tolerance, and the GCI bounds the finest
    /// value's true error.
    #[test]
    fn richardson_recovers_the_order_and_the_limit_of_a_power_law() {
        for (p, c) in [(1.0, -300.0), (2.0, 5e4), (0.7, 40.0)] {
            let n = [32.0, 48.0, 64.0, 96.0, 128.0];
            let f: Vec<f64> = n.iter().map(|k: &f64| 500.0 + c * k.powf(-p)).collect();
            let e = richardson(&n, &f);
            let got = e.order.expect("an order");
            assert!((got - p).abs() < 1e-6, "p = {p}: {got}");
            assert!((e.converged - 500.0).abs() < 1e-6, "{}", e.converged);
            let err_finest = (f[4] - 500.0).abs();
            assert!(
                e.uncertainty >= err_finest,
                "{} < {err_finest}",
                e.uncertainty
            );
        }
    }

    /// Values whose increments grow (10 then 20 as R/dx doubles) are not
    /// converging: no order, although |ln|ε32/ε21|| / ln 2 = 1.
    #[test]
    fn growing_increments_have_no_order() {
        let e = richardson(&[48.0, 96.0, 192.0], &[100.0, 110.0, 130.0]);
        assert_eq!(e.order, None);
        assert_eq!((e.converged, e.uncertainty), (130.0, 30.0));
        let shrinking = richardson(&[48.0, 96.0, 192.0], &[100.0, 120.0, 130.0]);
        let p = shrinking.order.expect("an order");
        assert!((p - 1.0).abs() < 1e-9, "{p}");
        assert!((shrinking.converged - 140.0).abs() < 1e-9);
    }

    /// A shot that fails at a finer resolution (here R/dx = 500, past the
    /// range every shot checks) ends the study with the coarser one's
    /// series and says where and why; one that fails at the coarsest is
    /// the error itself.
    #[test]
    fn a_failed_finer_resolution_keeps_what_the_coarser_measured() {
        let c = convergence(
            &[500.0, 12.0],
            &[7.3e13],
            1,
            StrengthScale::Simulated,
            ShotDensity::Continuity,
            &mut |_| {},
        )
        .unwrap();
        assert_eq!(c.runs.len(), 1);
        let stopped = c.stopped.expect("stopped");
        assert!(
            stopped.starts_with("R/dx = 500: ") && stopped.contains("particles_per_radius"),
            "{stopped}"
        );
        assert!(!c.series.is_empty());
        assert!(
            c.series
                .iter()
                .all(|s| s.particles_per_radius == vec![12.0])
        );
        assert!(
            convergence(
                &[500.0],
                &[7.3e13],
                1,
                StrengthScale::Simulated,
                ShotDensity::Continuity,
                &mut |_| {}
            )
            .is_err()
        );
    }

    /// Oscillating values have no order; their estimate is the finest
    /// value with the three finest's spread as its uncertainty. Fewer than
    /// three values give the same.
    #[test]
    fn oscillating_values_have_no_order() {
        let e = richardson(&[20.0, 32.0, 48.0, 64.0], &[200.0, 300.0, 280.0, 310.0]);
        assert_eq!(e.order, None);
        assert_eq!(e.converged, 310.0);
        assert_eq!(e.uncertainty, 30.0);
        let two = richardson(&[32.0, 64.0], &[1.0, 2.0]);
        assert_eq!(
            (two.order, two.converged, two.uncertainty),
            (None, 2.0, 1.0)
        );
    }
}
