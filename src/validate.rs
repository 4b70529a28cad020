//! Validation of the shot physics against the numbers the seed reports
//! (seed, "Simulation results", "Similarity", Fig. 9). Pure computation;
//! the CLI prints and writes the results.

use crate::droplet::diagnostics::AxialProfile;
use crate::droplet::shot::{
    LaserInput, ShotDensity, ShotError, ShotResult, ShotSpec, StrengthScale, run_shot,
};
use serde::Serialize;

/// One compared quantity.
#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    /// Case.
    pub case: String,
    /// Quantity.
    pub quantity: String,
    /// The seed's value, in the unit of the quantity.
    pub seed: f64,
    /// This emulator's value (the replicas' mean for the velocities).
    pub simulated: f64,
    /// Sample standard deviation of `simulated` over the replicas (0 for
    /// one, and for the quantities not replicated).
    pub simulated_std: f64,
    /// Replicas behind `simulated` ([`ShotSpec::replica`]).
    pub replicas: u32,
    /// Lattice particles per radius of the run.
    pub particles_per_radius: f64,
}

/// A Fig. 9 point.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct VelocityPoint {
    /// Intensity (W/cm²).
    pub intensity_w_cm2: f64,
    /// Front transverse (m/s; the replicas' mean).
    pub front_transverse_m_s: f64,
    /// Rear longitudinal (m/s; the replicas' mean).
    pub rear_longitudinal_m_s: f64,
    /// Sample standard deviation of the front velocity over the replicas.
    pub front_std_m_s: f64,
    /// The same for the rear velocity.
    pub rear_std_m_s: f64,
    /// Replicas behind the means.
    pub replicas: u32,
    /// Whether the velocities had converged in time (in replica 0).
    pub converged: bool,
    /// Whether the rear spalled (in replica 0): the seed puts the threshold
    /// between 1.1 and 1.5e13 W/cm².
    pub spall: bool,
}

/// Mean and sample standard deviation (0 for one value).
fn mean_std(xs: &[f64]) -> (f64, f64) {
    let mut r = crate::stats::Running::default();
    xs.iter().for_each(|x| r.push(*x));
    (r.mean(), r.std())
}

/// Replicas 0..n of `spec` (n ≥ 1).
pub(crate) fn replicated(spec: &ShotSpec, n: u32) -> Result<Vec<ShotResult>, ShotError> {
    (0..n.max(1))
        .map(|replica| {
            run_shot(
                &ShotSpec {
                    replica,
                    ..spec.clone()
                },
                &mut |_: f64| {},
            )
        })
        .collect()
}

/// The validation report.
#[derive(Clone, Debug, Serialize)]
pub struct Validation {
    /// Scalar comparisons.
    pub comparisons: Vec<Comparison>,
    /// Velocities against intensity (seed Fig. 9).
    pub fig9: Vec<VelocityPoint>,
    /// Axial profiles of the D = 2 µm high-intensity run.
    pub profiles_high: Vec<AxialProfile>,
    /// Whose strain rates the Fig. 9 shots read the tensile strength at.
    pub fig9_strength_scale: StrengthScale,
    /// The density model of every shot.
    pub density: ShotDensity,
}

/// The front and rear velocities of `runs`.
fn velocities(runs: &[ShotResult]) -> (Vec<f64>, Vec<f64>) {
    runs.iter()
        .map(|r| (r.front_transverse_m_s, r.rear_longitudinal_m_s))
        .unzip()
}

/// Max over the profiles of the pressure at bins with x/R in [lo, hi] (Pa).
pub fn peak_pressure(profiles: &[AxialProfile], lo: f64, hi: f64) -> f64 {
    profiles
        .iter()
        .flat_map(|p| {
            p.x_over_r
                .iter()
                .zip(&p.pressure_pa)
                .filter(|(x, _)| **x >= lo && **x <= hi)
                .map(|(_, v)| *v)
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

fn dense_times(end: f64) -> Vec<f64> {
    (1..=(end * 10.0) as usize)
        .map(|k| k as f64 * 0.1)
        .collect()
}

/// A shot with E_in0 given on a simulated droplet of diameter `d_sim`, at
/// `n` particles per radius.
fn seed_shot(d_sim: f64, e_in0: f64, n: f64, end_t_star: f64, density: ShotDensity) -> ShotSpec {
    ShotSpec {
        density,
        laser: LaserInput::SkinAmplitudeJKg(e_in0),
        sim_radius_m: 0.5 * d_sim,
        particles_per_radius: Some(n),
        end_t_star,
        profile_t_star: dense_times(end_t_star),
        allow_out_of_range: true,
        ..ShotSpec::default()
    }
}

/// Run the comparison at `n` particles per radius (R/dx; a fidelity's
/// [`crate::droplet::shot::Fidelity::particles_per_radius`] or any other in
/// [`crate::droplet::shot::PARTICLES_PER_RADIUS_RANGE`]), in each shot's
/// default geometry (r–z); `progress(case)` names each run. The
/// velocities (the D = 4 µm rear surface and the Fig. 9 points) are the
/// means over `replicas` replicas (≥ 1), with their standard deviations:
/// the rear velocity's standard deviation between replicas is 18, 12 and
/// 4.5 % of its mean at R/dx = 12, 20 and 32 (docs/validation.md).
/// `strength_scale` applies to the Fig. 9 points, the experiment's 49 µm
/// droplets; the D = 2 and 4 µm cases are the seed's own simulations and
/// keep the simulated droplet's strength. Every shot runs with `density`.
pub fn validate(
    n: f64,
    fig9_intensities_w_cm2: &[f64],
    replicas: u32,
    strength_scale: StrengthScale,
    density: ShotDensity,
    progress: &mut dyn FnMut(&str),
) -> Result<Validation, ShotError> {
    let replicas = replicas.max(1);
    let row = |case: &str, q: &str, seed: f64, sim: f64| Comparison {
        case: case.into(),
        quantity: q.into(),
        seed,
        simulated: sim,
        simulated_std: 0.0,
        replicas: 1,
        particles_per_radius: n,
    };
    let mut rows = Vec::new();
    // D = 2 um, high intensity: the seed's similarity reading E_in0 = 3.75e6 J/kg.
    progress("D = 2 um, E_in0 = 3.75e6 J/kg");
    let high: ShotResult = run_shot(&seed_shot(2e-6, 3.75e6, n, 4.0, density), &mut |_: f64| {})?;
    let c = "D = 2 um high intensity (E_in0 = 3.75e6 J/kg)";
    rows.push(row(
        c,
        "initial peak pressure (GPa)",
        30.0,
        high.initial_peak_pressure_pa / 1e9,
    ));
    rows.push(row(
        c,
        "peak pressure at x/R = -0.5 (GPa)",
        12.0,
        peak_pressure(&high.profiles, -0.6, -0.4) / 1e9,
    ));
    rows.push(row(
        c,
        "peak pressure near the centre, |x/R| < 0.1 (GPa)",
        20.0,
        peak_pressure(&high.profiles, -0.1, 0.1) / 1e9,
    ));
    rows.push(row(
        c,
        "peak pressure at the rear pole, x/R > 0.8 (GPa)",
        3.0,
        peak_pressure(&high.profiles, 0.8, 1.0) / 1e9,
    ));
    rows.push(row(
        c,
        "central cavitation (1 = yes)",
        1.0,
        high.cavitation.present as u8 as f64,
    ));
    rows.push(row(
        c,
        "rear spall (1 = yes)",
        1.0,
        high.spall.detected as u8 as f64,
    ));
    progress("D = 2 um, E_in0 = 1.875e6 J/kg");
    let half = run_shot(&seed_shot(2e-6, 1.875e6, n, 4.0, density), &mut |_: f64| {})?;
    let c = "D = 2 um half intensity (E_in0 = 1.875e6 J/kg)";
    rows.push(row(
        c,
        "peak pressure at the rear pole, x/R > 0.8 (GPa)",
        0.8,
        peak_pressure(&half.profiles, 0.8, 1.0) / 1e9,
    ));
    rows.push(row(
        c,
        "rear spall (1 = yes)",
        0.0,
        half.spall.detected as u8 as f64,
    ));
    progress("D = 4 um, E_in0 = 7.5e6 J/kg");
    let d4 = replicated(&seed_shot(4e-6, 7.5e6, n, 5.0, density), replicas)?;
    let (rear, rear_std) = mean_std(&velocities(&d4).1);
    rows.push(Comparison {
        simulated_std: rear_std,
        replicas,
        ..row(
            "D = 4 um (E_in0 = 7.5e6 J/kg)",
            "rear surface velocity (m/s)",
            300.0,
            rear,
        )
    });
    let mut fig9 = Vec::new();
    for &i in fig9_intensities_w_cm2 {
        progress(&format!("Fig. 9 point {i:.2e} W/cm^2"));
        let spec = ShotSpec {
            laser: LaserInput::IntensityWCm2(i),
            particles_per_radius: Some(n),
            allow_out_of_range: true,
            strength_scale,
            density,
            ..ShotSpec::default()
        };
        let runs = replicated(&spec, replicas)?;
        let (front, rear) = velocities(&runs);
        let ((f, f_std), (r, r_std)) = (mean_std(&front), mean_std(&rear));
        fig9.push(VelocityPoint {
            intensity_w_cm2: i,
            front_transverse_m_s: f,
            rear_longitudinal_m_s: r,
            front_std_m_s: f_std,
            rear_std_m_s: r_std,
            replicas,
            converged: runs[0].velocities_converged,
            spall: runs[0].spall.detected,
        });
    }
    if let Some(top) = fig9
        .iter()
        .find(|p| (p.intensity_w_cm2 - 7.3e13).abs() < 1e12)
    {
        rows.push(Comparison {
            simulated_std: top.rear_std_m_s,
            replicas,
            ..row(
                "Fig. 9 at 7.3e13 W/cm^2",
                "rear longitudinal (m/s)",
                500.0,
                top.rear_longitudinal_m_s,
            )
        });
        rows.push(Comparison {
            simulated_std: top.front_std_m_s,
            replicas,
            ..row(
                "Fig. 9 at 7.3e13 W/cm^2",
                "front transverse (m/s)",
                130.0,
                top.front_transverse_m_s,
            )
        });
    }
    Ok(Validation {
        comparisons: rows,
        fig9,
        profiles_high: high.profiles,
        fig9_strength_scale: strength_scale,
        density,
    })
}
