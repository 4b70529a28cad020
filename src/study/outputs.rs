//! The outputs a shot publishes, as the trade study compares them: each a
//! named number with how its error is counted.

use crate::droplet::shot::ShotResult;
use crate::validate::peak_pressure;
use serde::Serialize;

/// How an output's error against the reference is counted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// |value − reference| / |reference| (a velocity, a pressure).
    Relative,
    /// |value − reference| in the output's own unit (an angle, a depth).
    Absolute,
    /// 0 when the yes/no verdict agrees with the reference's, 1 when not.
    Verdict,
}

/// One published output, named as in the rig's messages, with its unit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Output {
    /// Name, with the unit in it (`rear_longitudinal_m_s`).
    pub name: &'static str,
    /// How its error is counted.
    pub kind: ErrorKind,
    /// The value; NaN where the shot has none (no spall: no cap angle).
    pub value: f64,
}

/// The outputs of a shot that the study compares, in a fixed order: the
/// shell velocities (`ShellVelocities`), the initial and axial peak
/// pressures at the seed's stations (|x/R| < 0.1 and x/R > 0.8, over the
/// profile times), the cavitation and spall verdicts, and the spalled
/// cap's half-angle and depth (where it spalled).
pub fn outputs(r: &ShotResult) -> Vec<Output> {
    let o = |name, kind, value| Output { name, kind, value };
    let verdict = |b: bool| b as u8 as f64;
    vec![
        o(
            "front_transverse_m_s",
            ErrorKind::Relative,
            r.front_transverse_m_s,
        ),
        o(
            "rear_longitudinal_m_s",
            ErrorKind::Relative,
            r.rear_longitudinal_m_s,
        ),
        o(
            "initial_peak_pressure_gpa",
            ErrorKind::Relative,
            r.initial_peak_pressure_pa / 1e9,
        ),
        o(
            "centre_peak_pressure_gpa",
            ErrorKind::Relative,
            peak_pressure(&r.profiles, -0.1, 0.1) / 1e9,
        ),
        o(
            "rear_pole_peak_pressure_gpa",
            ErrorKind::Relative,
            peak_pressure(&r.profiles, 0.8, 1.0) / 1e9,
        ),
        o(
            "cavitation",
            ErrorKind::Verdict,
            verdict(r.cavitation.present),
        ),
        o("spall", ErrorKind::Verdict, verdict(r.spall.detected)),
        o(
            "cap_half_angle_deg",
            ErrorKind::Absolute,
            r.spall.cap_half_angle_rad.map_or(f64::NAN, f64::to_degrees),
        ),
        o(
            "spall_depth_over_r",
            ErrorKind::Absolute,
            r.spall.depth_over_r.unwrap_or(f64::NAN),
        ),
    ]
}

/// The error of `value` against `reference` counted as `kind`; NaN where
/// either is missing (a cap angle where one of the two did not spall: the
/// spall verdict's error carries that disagreement).
pub fn error(kind: ErrorKind, value: f64, reference: f64) -> f64 {
    if !value.is_finite() || !reference.is_finite() {
        return f64::NAN;
    }
    match kind {
        ErrorKind::Relative if reference != 0.0 => (value - reference).abs() / reference.abs(),
        ErrorKind::Relative => f64::NAN,
        ErrorKind::Absolute => (value - reference).abs(),
        ErrorKind::Verdict => ((value > 0.5) != (reference > 0.5)) as u8 as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each kind counts its error as documented, and a missing value or a
    /// zero reference of a relative output gives no number.
    #[test]
    fn errors_count_as_their_kind() {
        assert!((error(ErrorKind::Relative, 450.0, 500.0) - 0.1).abs() < 1e-15);
        assert!((error(ErrorKind::Relative, 550.0, -500.0) - 2.1).abs() < 1e-15);
        assert_eq!(error(ErrorKind::Absolute, 30.0, 42.5), 12.5);
        assert_eq!(error(ErrorKind::Verdict, 1.0, 1.0), 0.0);
        assert_eq!(error(ErrorKind::Verdict, 0.0, 1.0), 1.0);
        assert!(error(ErrorKind::Absolute, f64::NAN, 1.0).is_nan());
        assert!(error(ErrorKind::Relative, 1.0, 0.0).is_nan());
    }
}
