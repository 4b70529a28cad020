//! The verification suite: solver runs scored against exact solutions.
//!
//! Each case is a folder `tests/verification/<case>/` holding the scene
//! (compiled in here with `include_str!`), `expected.yaml` (the reference
//! values and their sources) and a `NOTE.md`. Exact answers come from
//! `sph::exact`, never from the code under test. Scoring follows
//! docs/physics.md §4: L1 = (1/N) Σ|q_i − q_exact(x_i)| / max|q_exact|.

mod cases;

use serde::Serialize;

pub use cases::{
    breathing_rz, fracture_stretch, near_vacuum, noh, noh_cyl_rz, noh_rz, rest_rz, sod, sod_rz,
    strong_shock, tin_impact, two_rarefaction,
};

/// One line of the verification table.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// Case and measured quantity, e.g. `sod L1(rho)`.
    pub case: String,
    /// Particle count of the run.
    pub particles: usize,
    /// The measured error (relative unless the quantity says otherwise).
    pub error: f64,
    /// Observed convergence order, for resolution studies.
    pub order: Option<f64>,
    /// Pass threshold; `None` for rows reported for information.
    pub tolerance: Option<Tolerance>,
    /// Whether the row meets its tolerance (true for information rows).
    pub pass: bool,
}

/// A pass criterion.
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Tolerance {
    /// error ≤ value.
    ErrorAtMost(f64),
    /// observed order ≥ value.
    OrderAtLeast(f64),
}

impl Row {
    /// A row checked against `error ≤ tol`.
    pub fn error_at_most(case: impl Into<String>, particles: usize, error: f64, tol: f64) -> Row {
        Row {
            case: case.into(),
            particles,
            error,
            order: None,
            tolerance: Some(Tolerance::ErrorAtMost(tol)),
            pass: error <= tol,
        }
    }
    /// A row for information only.
    pub fn info(case: impl Into<String>, particles: usize, error: f64, order: Option<f64>) -> Row {
        Row {
            case: case.into(),
            particles,
            error,
            order,
            tolerance: None,
            pass: true,
        }
    }
}

/// Size of a verification run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Size {
    /// Reduced resolution, as run by the test suite.
    Quick,
    /// The resolution reported in docs/verification.md.
    Full,
}

/// Names of all cases, in table order.
pub const CASES: &[&str] = &[
    "sod",
    "strong_shock",
    "near_vacuum",
    "tin_impact",
    "noh_2d",
    "noh_3d",
    "two_rarefaction",
    "fracture_stretch",
    "rest_rz",
    "sod_rz",
    "noh_rz",
    "noh_cyl_rz",
    "breathing_rz",
];

/// Run one case by name.
pub fn run_case(name: &str, size: Size) -> anyhow::Result<Vec<Row>> {
    match name {
        "sod" => sod(size),
        "strong_shock" => strong_shock(size),
        "near_vacuum" => near_vacuum(size),
        "tin_impact" => tin_impact(size),
        "noh_2d" => noh(2, size),
        "noh_3d" => noh(3, size),
        "two_rarefaction" => two_rarefaction(size),
        "fracture_stretch" => fracture_stretch(size),
        "rest_rz" => rest_rz(size),
        "sod_rz" => sod_rz(size),
        "noh_rz" => noh_rz(size),
        "noh_cyl_rz" => noh_cyl_rz(size),
        "breathing_rz" => breathing_rz(size),
        _ => anyhow::bail!(
            "unknown verification case `{name}` (known: {})",
            CASES.join(", ")
        ),
    }
}

/// Least-squares slope of −log(error) against log(N): the observed order.
pub fn observed_order(n: &[f64], error: &[f64]) -> f64 {
    let xs: Vec<f64> = n.iter().map(|v| v.ln()).collect();
    let ys: Vec<f64> = error.iter().map(|v| -v.ln()).collect();
    let k = xs.len() as f64;
    let (mx, my) = (xs.iter().sum::<f64>() / k, ys.iter().sum::<f64>() / k);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// Format rows as the table printed by `droplet-rig verify`.
pub fn format_table(rows: &[Row]) -> String {
    let mut s = format!(
        "{:<44} {:>9} {:>12} {:>7} {:>14} {:>5}\n",
        "case", "N", "error", "order", "tolerance", "pass"
    );
    for r in rows {
        let order = r
            .order
            .map(|o| format!("{o:.2}"))
            .unwrap_or_else(|| "-".into());
        let tol = match r.tolerance {
            Some(Tolerance::ErrorAtMost(t)) => format!("<= {t:.1e}"),
            Some(Tolerance::OrderAtLeast(o)) => format!("order >= {o:.2}"),
            None => "info".into(),
        };
        let pass = if r.tolerance.is_none() {
            "-"
        } else if r.pass {
            "yes"
        } else {
            "NO"
        };
        s += &format!(
            "{:<44} {:>9} {:>12.4e} {:>7} {:>14} {:>5}\n",
            r.case, r.particles, r.error, order, tol, pass
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn observed_order_recovers_a_power_law() {
        let n = [100.0, 200.0, 400.0];
        let e: Vec<f64> = n.iter().map(|v: &f64| 3.0 * v.powf(-0.8)).collect();
        assert!((observed_order(&n, &e) - 0.8).abs() < 1e-12);
    }
}
