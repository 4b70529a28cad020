//! The cached δR(F_abs) table (`heating_depth_table.csv`, embedded), so
//! that a shot does not rerun the 2T model. Rebuilt by
//! `droplet-rig two-temp --rebuild-table`; `tests` compare it with fresh runs.

use super::{TwoTempError, TwoTempParams, TwoTempResult, run};

/// The table as committed (CSV: `fluence_j_m2,heating_depth_m`, `#` comments).
pub const TABLE_CSV: &str = include_str!("heating_depth_table.csv");

/// Path of the table in the repository (for the rebuild command).
pub const TABLE_PATH: &str = "src/laser/two_temp/heating_depth_table.csv";

/// Absorbed fluences of the table (J/cm²). The seed's absorbed range is
/// A·I_L·τ_L = 0.125 × (0.4–8.0)e13 W/cm² × 800 fs = 0.4–8 J/cm²; the fits
/// hold (T_e ≤ 100 000 K) only up to [`super::MAX_FLUENCE_J_M2`] = 0.8
/// J/cm², so the table spans 0.05–0.8 J/cm².
pub const TABLE_FLUENCES_J_CM2: [f64; 10] = [0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8];

/// δR against absorbed fluence, sorted by fluence.
#[derive(Clone, Debug, PartialEq)]
pub struct DepthTable {
    /// (F_abs in J/m², δR in m).
    pub rows: Vec<(f64, f64)>,
}

impl DepthTable {
    /// Parse the CSV text (header line `fluence_j_m2,heating_depth_m`,
    /// comment lines starting with `#`).
    pub fn parse(text: &str) -> Result<DepthTable, String> {
        let mut rows = Vec::new();
        for (k, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') || line.starts_with("fluence") {
                continue;
            }
            let mut it = line.split(',').map(|s| s.trim().parse::<f64>());
            match (it.next(), it.next()) {
                (Some(Ok(f)), Some(Ok(d))) if f > 0.0 && d > 0.0 => rows.push((f, d)),
                _ => return Err(format!("heating-depth table line {}: `{line}`", k + 1)),
            }
        }
        if rows.len() < 2 || rows.windows(2).any(|w| w[1].0 <= w[0].0) {
            return Err("heating-depth table: needs >= 2 rows in increasing fluence".into());
        }
        Ok(DepthTable { rows })
    }

    /// The committed table.
    pub fn cached() -> DepthTable {
        DepthTable::parse(TABLE_CSV).expect("the committed heating-depth table parses")
    }

    /// Fluence range (J/m²).
    pub fn range(&self) -> (f64, f64) {
        (self.rows[0].0, self.rows[self.rows.len() - 1].0)
    }

    /// δR at F_abs (m), linear in log F between rows; refuses fluences
    /// outside the table with its range.
    pub fn depth_at(&self, fluence_j_m2: f64) -> Result<f64, TwoTempError> {
        let (lo, hi) = self.range();
        if !(fluence_j_m2 >= lo && fluence_j_m2 <= hi) {
            return Err(TwoTempError::Input(crate::field_error::FieldError::new(
                "fluence_j_m2",
                format!(
                    "the absorbed fluence {fluence_j_m2:.4e} J/m^2 is outside the heating-depth table's range [{lo:e}, {hi:e}] J/m^2 ({} to {} J/cm^2)",
                    lo / 1e4,
                    hi / 1e4
                ),
            )
            .in_context("two-temp")));
        }
        let k = self
            .rows
            .windows(2)
            .position(|w| fluence_j_m2 <= w[1].0)
            .expect("inside the range");
        let ((f0, d0), (f1, d1)) = (self.rows[k], self.rows[k + 1]);
        let s = (fluence_j_m2 / f0).ln() / (f1 / f0).ln();
        Ok(d0 + s * (d1 - d0))
    }
}

/// Fresh runs at the table's fluences with the default parameters.
pub fn build() -> Result<Vec<TwoTempResult>, TwoTempError> {
    TABLE_FLUENCES_J_CM2
        .iter()
        .map(|f| {
            run(&TwoTempParams {
                fluence_j_m2: f * 1e4,
                ..Default::default()
            })
        })
        .collect()
}

/// The CSV text of a table built from `results`.
pub fn to_csv(results: &[TwoTempResult]) -> String {
    let mut s = String::from(
        "# delta_R (m) against absorbed fluence (J/m^2): 2T model, default parameters\n# (800 fs, skin depth 10 nm, 10 ps). Rebuilt by: droplet-rig two-temp --rebuild-table\nfluence_j_m2,heating_depth_m\n",
    );
    for r in results {
        s.push_str(&format!("{:e},{:.6e}\n", r.fluence_j_m2, r.heating_depth_m));
    }
    s
}
