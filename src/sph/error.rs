//! Why a run stopped: each error names the particle, the step and the
//! quantity.

/// Why a run stopped. Each names the particle, the step and the quantity.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolverError {
    /// A NaN or infinity appeared.
    #[error("step {step}: particle {particle} has non-finite {quantity} ({value})")]
    NonFinite {
        /// Step number.
        step: u64,
        /// Particle index.
        particle: usize,
        /// Which quantity.
        quantity: &'static str,
        /// Its value.
        value: f64,
    },
    /// ρ ≤ 0.
    #[error("step {step}: particle {particle} has non-positive density {value} kg/m^3")]
    NegativeDensity {
        /// Step number.
        step: u64,
        /// Particle index.
        particle: usize,
        /// ρ (kg/m³).
        value: f64,
    },
    /// e < 0 (beyond round-off).
    #[error(
        "step {step}: particle {particle} at ({:.4e}, {:.4e}, {:.4e}) m has negative specific internal energy {value} J/kg",
        position_m[0], position_m[1], position_m[2]
    )]
    NegativeEnergy {
        /// Step number.
        step: u64,
        /// Particle index.
        particle: usize,
        /// Its position (m).
        position_m: [f64; 3],
        /// e (J/kg).
        value: f64,
    },
    /// dt below the floor.
    #[error(
        "step {step}: time step {dt_s:e} s fell below the floor {floor_s:e} s (limited by particle {particle})"
    )]
    TimeStepCollapse {
        /// Step number.
        step: u64,
        /// The time step (s).
        dt_s: f64,
        /// The floor (s).
        floor_s: f64,
        /// The particle with the smallest limit.
        particle: usize,
    },
    /// A particle left the domain box.
    #[error("step {step}: particle {particle} left the domain at ({x}, {y}, {z}) m")]
    LeftDomain {
        /// Step number.
        step: u64,
        /// Particle index.
        particle: usize,
        /// x (m).
        x: f64,
        /// y (m).
        y: f64,
        /// z (m).
        z: f64,
    },
}
