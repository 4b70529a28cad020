//! The sequencer: scans energies × delays × repetitions, like the seed's
//! 100-sample measurements per setting, and keeps per-setting statistics
//! (Welford's running mean and variance).

use super::{FieldError, in_range};
use crate::rig::laser::ENERGY_RANGE_J;

/// A scan.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScanPlan {
    /// Pulse energies on target (J).
    pub energies_j: Vec<f64>,
    /// Camera delays after the pulse (s).
    pub delays_s: Vec<f64>,
    /// Shots per setting.
    pub repetitions: u32,
}

/// One shot of a scan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScanShot {
    /// Index of the setting (energy-major).
    pub setting: usize,
    /// Energy (J).
    pub energy_j: f64,
    /// Delay (s).
    pub delay_s: f64,
    /// Repetition 0..N.
    pub repetition: u32,
}

impl ScanPlan {
    /// What the scan will do, in one line (said when it starts).
    pub fn describe(&self) -> String {
        let shots = self.energies_j.len() * self.delays_s.len() * self.repetitions as usize;
        format!(
            "{shots} shots: {} energies × {} delays × {} repetitions",
            self.energies_j.len(),
            self.delays_s.len(),
            self.repetitions
        )
    }

    /// Check the ranges: energies within the laser's, delays 0–100 µs,
    /// 1–10000 repetitions.
    pub fn validate(&self) -> Result<(), FieldError> {
        if self.energies_j.is_empty() || self.delays_s.is_empty() {
            return Err(FieldError::out_of_range(
                "energies_j/delays_s",
                0.0,
                1.0,
                1e4,
                "entries",
            ));
        }
        for e in &self.energies_j {
            in_range("energies_j", *e, ENERGY_RANGE_J.0, ENERGY_RANGE_J.1, "J")?;
        }
        for d in &self.delays_s {
            in_range("delays_s", *d, 0.0, 100e-6, "s")?;
        }
        in_range("repetitions", self.repetitions as f64, 1.0, 1e4, "")?;
        Ok(())
    }

    /// Settings in scan order: (energy, delay).
    pub fn settings(&self) -> Vec<(f64, f64)> {
        self.energies_j
            .iter()
            .flat_map(|e| self.delays_s.iter().map(move |d| (*e, *d)))
            .collect()
    }

    /// Every shot of the scan, setting by setting.
    pub fn shots(&self) -> Vec<ScanShot> {
        self.settings()
            .into_iter()
            .enumerate()
            .flat_map(|(k, (e, d))| {
                (0..self.repetitions).map(move |r| ScanShot {
                    setting: k,
                    energy_j: e,
                    delay_s: d,
                    repetition: r,
                })
            })
            .collect()
    }
}

pub use crate::stats::Running;

/// Statistics of one setting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettingStats {
    /// Energy (J).
    pub energy_j: f64,
    /// Delay (s).
    pub delay_s: f64,
    /// Front transverse velocity (m/s).
    pub front: Running,
    /// Rear longitudinal velocity (m/s).
    pub rear: Running,
}

/// The sequencer: a validated plan and its statistics.
pub struct Sequencer {
    plan: ScanPlan,
    stats: Vec<SettingStats>,
}

impl Sequencer {
    /// A sequencer for `plan`.
    pub fn new(plan: ScanPlan) -> Result<Self, FieldError> {
        plan.validate()?;
        let stats = plan
            .settings()
            .into_iter()
            .map(|(e, d)| SettingStats {
                energy_j: e,
                delay_s: d,
                front: Running::default(),
                rear: Running::default(),
            })
            .collect();
        Ok(Sequencer { plan, stats })
    }
    /// The plan.
    pub fn plan(&self) -> &ScanPlan {
        &self.plan
    }
    /// Record the result of a shot; returns the updated statistics.
    pub fn record(&mut self, shot: &ScanShot, front_m_s: f64, rear_m_s: f64) -> SettingStats {
        let s = &mut self.stats[shot.setting];
        s.front.push(front_m_s);
        s.rear.push(rear_m_s);
        *s
    }
    /// All statistics.
    pub fn stats(&self) -> &[SettingStats] {
        &self.stats
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The start-up line counts the plan's shots.
    #[test]
    fn a_plan_describes_its_shots() {
        let plan = ScanPlan {
            energies_j: vec![0.6e-3, 1.2e-3],
            delays_s: vec![1e-6, 2e-6, 3e-6],
            repetitions: 4,
        };
        assert_eq!(
            plan.describe(),
            "24 shots: 2 energies × 3 delays × 4 repetitions"
        );
        assert_eq!(plan.shots().len(), 24);
    }

    #[test]
    fn plan_order_and_statistics() {
        let plan = ScanPlan {
            energies_j: vec![0.3e-3, 0.4e-3],
            delays_s: vec![1e-6, 2e-6, 3e-6],
            repetitions: 4,
        };
        let mut seq = Sequencer::new(plan).unwrap();
        let shots = seq.plan().shots();
        assert_eq!(shots.len(), 24);
        assert_eq!(
            (shots[5].setting, shots[5].delay_s, shots[5].repetition),
            (1, 2e-6, 1)
        );
        for (k, s) in shots.iter().enumerate() {
            seq.record(s, 100.0 + k as f64, 200.0);
        }
        let st = seq.stats()[0];
        // Samples 100, 101, 102, 103: mean 101.5, sample std sqrt(5/3).
        assert_eq!(st.front.count(), 4);
        assert!(
            (st.front.mean() - 101.5).abs() < 1e-12
                && (st.front.std() - (5.0f64 / 3.0).sqrt()).abs() < 1e-12
        );
        assert_eq!(st.rear.std(), 0.0);
    }

    #[test]
    fn bad_plans_name_the_field() {
        let e = Sequencer::new(ScanPlan {
            energies_j: vec![3e-3],
            delays_s: vec![1e-6],
            repetitions: 1,
        })
        .err()
        .unwrap();
        assert_eq!(e.field, "energies_j");
        let e = Sequencer::new(ScanPlan {
            energies_j: vec![1e-3],
            delays_s: vec![1e-6],
            repetitions: 0,
        })
        .err()
        .unwrap();
        assert_eq!(e.field, "repetitions");
    }
}
