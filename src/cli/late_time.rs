//! `droplet-rig late-time`: shadowgraphs of the late-time (µs) model from
//! given shell velocities, without a shot (the same inputs as a
//! `ShellVelocities` message to the cameras node).

use anyhow::{Result, bail};
use droplet_rig::late_time::{LateTimeModel, ShellState};

/// Command-line options of `late-time`.
#[derive(clap::Args)]
pub struct LateTimeArgs {
    /// Droplet diameter (m, 1e-6 to 1e-3).
    #[arg(long, default_value_t = 49e-6)]
    pub diameter_m: f64,
    /// Front shell's transverse expansion velocity (m/s, 0 to 1e4).
    #[arg(long, allow_negative_numbers = true)]
    pub front_transverse_m_s: f64,
    /// Rear shell's longitudinal expansion velocity (m/s, 0 to 1e4); below
    /// 5 m/s no rear shell forms.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub rear_longitudinal_m_s: f64,
    /// Half-angle of the spalled rear cap (deg, 0–90); omitted: no spall,
    /// the rear half is an ellipsoid.
    #[arg(long)]
    pub rear_cap_half_angle_deg: Option<f64>,
    /// Mass fraction in the thick equatorial band that becomes a ring at
    /// the break-up (0–1).
    #[arg(long, default_value_t = 0.0)]
    pub ring_mass_fraction: f64,
    /// The rear half's thinnest wall over the mean wall, where it breaks
    /// ((0, 2]; 1 or 0: the mean; a shot's
    /// `late_time.thinnest_walls.rear`).
    #[arg(long, default_value_t = 1.0)]
    pub rear_thinnest_wall_ratio: f64,
    /// The same for the front half.
    #[arg(long, default_value_t = 1.0)]
    pub front_thinnest_wall_ratio: f64,
    /// Hold each half's thinnest wall ratio as given instead of evolving
    /// the uneven wall's mass modes (docs/late_time.md, "Uneven walls evolve"): the
    /// fidelity comparison.
    #[arg(long)]
    pub frozen_walls: bool,
    /// The hole gate (m, 75e-9 to 1e-5): holes open in a wall thinner
    /// than this once they outrun the expansion (docs/late_time.md, "The hole gate").
    #[arg(long, default_value_t = droplet_rig::late_time::DEFAULT_HOLE_GATE_M)]
    pub hole_gate_m: f64,
    /// Contrast (v_E − v_perp)/(v_E + v_perp) of the front rim's speed
    /// along and across the E field ([−1, 1]; 0 unless linearly polarised).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub front_azimuthal_contrast: f64,
    /// The same for the rear rim, just behind the equator ([−1, 1]);
    /// omitted: the front's (the ℓ = 2 lobes alone). Opposite signs make
    /// the ℓ = 3 lobes and their four jets (docs/shot.md, "Polarisation").
    #[arg(long, allow_hyphen_values = true)]
    pub rear_azimuthal_contrast: Option<f64>,
    /// E-field angle from +y towards +z (deg, [0, 180)).
    #[arg(long, default_value_t = 0.0)]
    pub e_field_angle_deg: f64,
    /// Delays after the pulse (s, 0–100 µs), e.g. 2e-6,6e-6,1e-5.
    #[arg(long, value_delimiter = ',', required = true)]
    pub camera_delays_s: Vec<f64>,
    /// Bits per shadowgraph pixel: 8 or 16.
    #[arg(long, default_value_t = 8)]
    pub camera_bit_depth: u8,
    /// Output directory: OUT/camera/<view>/*.png and OUT/late_time.json.
    #[arg(long, default_value = "recordings/late-time")]
    pub out: std::path::PathBuf,
}

impl LateTimeArgs {
    /// The shell state (as a `ShellVelocities` message carries it) these options stand for, range-checked (the
    /// error names the option and its range).
    fn shells(&self) -> Result<ShellState> {
        if !(self.diameter_m >= 1e-6 && self.diameter_m <= 1e-3) {
            bail!(
                "--diameter-m must be in [1e-6, 1e-3] m (got {})",
                self.diameter_m
            );
        }
        // An expansion speed below 0 is not a shell of this model: refused,
        // not clamped (a message from the SPH may carry one; the model
        // then starts that shell at rest).
        for (option, v) in [
            ("--front-transverse-m-s", self.front_transverse_m_s),
            ("--rear-longitudinal-m-s", self.rear_longitudinal_m_s),
        ] {
            if !(0.0..=1e4).contains(&v) {
                bail!(
                    "{option} must be in [0, 1e4] m/s (got {v}); a shell that does not expand is 0"
                );
            }
        }
        let cap_deg = self.rear_cap_half_angle_deg.unwrap_or(0.0);
        if !(0.0..=90.0).contains(&cap_deg) {
            bail!("--rear-cap-half-angle-deg must be in [0, 90] deg (got {cap_deg})");
        }
        if !(0.0..180.0).contains(&self.e_field_angle_deg) {
            bail!(
                "--e-field-angle-deg must be in [0, 180) deg (got {})",
                self.e_field_angle_deg
            );
        }
        let sv = ShellState {
            front_transverse_m_s: self.front_transverse_m_s,
            rear_longitudinal_m_s: self.rear_longitudinal_m_s,
            spall: self.rear_cap_half_angle_deg.is_some(),
            rear_cap_half_angle_rad: cap_deg.to_radians(),
            ring_mass_fraction: self.ring_mass_fraction,
            rear_thinnest_wall_ratio: self.rear_thinnest_wall_ratio,
            front_thinnest_wall_ratio: self.front_thinnest_wall_ratio,
            front_azimuthal_contrast: self.front_azimuthal_contrast,
            rear_azimuthal_contrast: self
                .rear_azimuthal_contrast
                .unwrap_or(self.front_azimuthal_contrast),
            e_field_angle_rad: self.e_field_angle_deg.to_radians(),
            ..Default::default()
        };
        check_hole_gate(self.hole_gate_m)?;
        // The remaining fields are in m/s or unitless: name the option.
        sv.check().map_err(|e| {
            let option = e.field.replace('_', "-");
            anyhow::anyhow!("--{option}: {e}")
        })?;
        Ok(sv)
    }
}

/// Refuse a `--hole-gate-m` outside [the rupture thickness,
/// [`MAX_HOLE_GATE_M`]], naming the option and the range.
///
/// [`MAX_HOLE_GATE_M`]: droplet_rig::late_time::MAX_HOLE_GATE_M
pub(crate) fn check_hole_gate(gate_m: f64) -> Result<()> {
    use droplet_rig::late_time::{DEFAULT_RUPTURE_THICKNESS_M as lo, MAX_HOLE_GATE_M};
    if !(lo..=MAX_HOLE_GATE_M).contains(&gate_m) {
        bail!("--hole-gate-m must be in [{lo:e}, {MAX_HOLE_GATE_M:e}] m (got {gate_m})");
    }
    Ok(())
}

/// Render the model at each delay, write late_time.json and print it.
pub fn run(a: LateTimeArgs) -> Result<()> {
    let sv = a.shells()?;
    super::out_path::writable_files_in(&a.out, &["late_time.json"])?;
    let mut model = LateTimeModel::new(sv.params(a.diameter_m));
    if a.frozen_walls || a.hole_gate_m != model.params().hole_gate_m {
        let mut params = model.params().clone().with_hole_gate(a.hole_gate_m);
        if a.frozen_walls {
            params = params.with_frozen_walls();
        }
        model = LateTimeModel::new(params);
    }
    std::fs::create_dir_all(&a.out)?;
    let json = super::shot::write_model_shadowgraphs(
        &model,
        &a.camera_delays_s,
        a.camera_bit_depth,
        &a.out,
    )?;
    let text = serde_json::to_string_pretty(&json)?;
    std::fs::write(a.out.join("late_time.json"), &text)?;
    println!("{text}");
    Ok(())
}
