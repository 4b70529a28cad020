//! `droplet-rig contact-sheet`: an intensity × delay grid of shadowgraphs
//! in one PNG, like the seed's Fig. 2 (side camera) or Fig. 4 (`--view
//! rear`). Each row is one shot (its SPH shell velocities feed the
//! late-time model); each column one delay.

use anyhow::{Context, Result};
use droplet_rig::droplet::shot::{
    Fidelity, LaserInput, Polarization, ShotSpec, StrengthScale, run_shot,
};
use droplet_rig::late_time::LateTimeModel;
use droplet_rig::render::{ShadowgraphCamera, render};
use droplet_rig::rig::camera::View;
use plotters::prelude::*;
use std::path::Path;

/// Options of `contact-sheet`.
#[derive(clap::Args)]
pub struct ContactSheetArgs {
    /// Rows: peak intensities I_L (W/cm^2).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "1.1e13,1.5e13,3e13,7.3e13"
    )]
    pub intensities_w_cm2: Vec<f64>,
    /// Columns: delays after the pulse (s).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "1e-8,1e-7,1e-6,3e-6,6e-6"
    )]
    pub delays_s: Vec<f64>,
    /// Resolution of each shot.
    #[arg(long, value_parser = crate::cli::choice::<droplet_rig::droplet::shot::Fidelity>(), default_value = "preview")]
    pub fidelity: Fidelity,
    /// Frame size (pixels, square) and object pixel (m).
    #[arg(long, default_value_t = 384)]
    pub frame_px: u32,
    /// Object-side pixel size (m).
    #[arg(long, default_value_t = 1.0e-6)]
    pub pixel_m: f64,
    /// Camera: `side` (seed Fig. 2) or `rear` (along the laser, Fig. 4).
    #[arg(long, value_enum, default_value = "side")]
    pub view: View,
    /// Polarisation of every shot (as `shot --polarization`).
    #[arg(long, default_value = "ignored")]
    pub polarization: Polarization,
    /// Strain rates of the tensile strength (as `shot --strength-scale`).
    #[arg(long, value_parser = crate::cli::choice::<droplet_rig::droplet::shot::StrengthScale>(), default_value = "simulated")]
    pub strength_scale: StrengthScale,
    /// The late-time model's hole gate (m, as `late-time --hole-gate-m`;
    /// docs/late_time.md, "The hole gate").
    #[arg(long, default_value_t = droplet_rig::late_time::DEFAULT_HOLE_GATE_M)]
    pub hole_gate_m: f64,
    /// Run rows outside the laser's 0.08–1.66 mJ on target (as `shot
    /// --allow-out-of-range`).
    #[arg(long)]
    pub allow_out_of_range: bool,
    /// Output PNG.
    #[arg(long, default_value = "recordings/contact_sheet.png")]
    pub out: std::path::PathBuf,
}

const GAP: u32 = 6;
const LEFT: u32 = 150;
const TOP: u32 = 40;

/// Run the shots, render the grid, write the PNG.
pub fn run(a: ContactSheetArgs) -> Result<()> {
    let cam = |d: f64| ShadowgraphCamera {
        width: a.frame_px,
        height: a.frame_px,
        magnification: ShadowgraphCamera::side(0.0).pixel_pitch_m / a.pixel_m,
        ..match a.view {
            View::Side => ShadowgraphCamera::side(d),
            View::Rear => ShadowgraphCamera::rear(d),
        }
    };
    super::late_time::check_hole_gate(a.hole_gate_m)?;
    super::out_path::writable_file(&a.out)?;
    // The object pixel sets the magnification of the 5 µm sensor pixel:
    // refused here by its own name, with the range the magnification's
    // [0.01, 1000] allows.
    let pitch = ShadowgraphCamera::side(0.0).pixel_pitch_m;
    droplet_rig::field_error::in_range("--pixel-m", a.pixel_m, pitch / 1000.0, pitch / 0.01, "m")
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    for &d in &a.delays_s {
        cam(d)
            .validate()
            .map_err(|e| anyhow::anyhow!("--delays-s / --frame-px / --pixel-m: {e}"))?;
    }
    let (n_r, n_c) = (a.intensities_w_cm2.len() as u32, a.delays_s.len() as u32);
    anyhow::ensure!(
        n_r >= 1 && n_c >= 1,
        "give at least one intensity and one delay"
    );
    let (w, h) = (
        LEFT + n_c * (a.frame_px + GAP),
        TOP + n_r * (a.frame_px + GAP),
    );
    let spec_of = |i: f64| {
        ShotSpec {
            laser: LaserInput::IntensityWCm2(i),
            fidelity: a.fidelity,
            allow_out_of_range: a.allow_out_of_range,
            polarization: a.polarization,
            strength_scale: a.strength_scale,
            ..ShotSpec::default()
        }
        .with_simplest_symmetry()
    };
    // Every row in the laser's range (the shot's own check) before any runs.
    for &i in &a.intensities_w_cm2 {
        spec_of(i)
            .check()
            .map_err(|e| anyhow::anyhow!("--intensities-w-cm2 {i:e}: {e}"))?;
    }
    let mut buf = vec![255u8; (w * h * 3) as usize];
    for (row, &i) in a.intensities_w_cm2.iter().enumerate() {
        let spec = spec_of(i);
        let r =
            run_shot(&spec, &mut |_: f64| {}).with_context(|| format!("shot at {i:e} W/cm^2"))?;
        eprintln!(
            "{i:.2e} W/cm^2: front {:.1} m/s, rear {:.1} m/s",
            r.front_transverse_m_s, r.rear_longitudinal_m_s
        );
        let model = droplet_rig::late_time::late_time_model(&r);
        let model = if a.hole_gate_m == model.params().hole_gate_m {
            model
        } else {
            LateTimeModel::new(model.params().clone().with_hole_gate(a.hole_gate_m))
        };
        eprintln!("{i:.2e} W/cm^2: late time: {}", late_time_events(&model));
        for (col, &d) in a.delays_s.iter().enumerate() {
            let f = render(&cam(d), &model)?;
            let (x0, y0) = (
                LEFT + col as u32 * (a.frame_px + GAP),
                TOP + row as u32 * (a.frame_px + GAP),
            );
            for y in 0..a.frame_px {
                for x in 0..a.frame_px {
                    let g = (f.value(x as usize, y as usize) * 255.0) as u8;
                    let k = (((y0 + y) * w + x0 + x) * 3) as usize;
                    buf[k..k + 3].copy_from_slice(&[g, g, g]);
                }
            }
        }
    }
    label(&mut buf, (w, h), &a)?;
    write_rgb(&buf, w, h, &a.out)?;
    println!("{}", a.out.display());
    Ok(())
}

/// What the late-time model of a row does, in words: the first half's
/// break-up, the whole shell's, or its collapse (µs).
fn late_time_events(m: &LateTimeModel) -> String {
    let mut words = Vec::new();
    if let Some((t, half)) = m.half_breakup() {
        words.push(format!("{half:?} half breaks at {:.2} us", t * 1e6));
    }
    match m.breakup_time() {
        Some(t) => words.push(format!("breaks up at {:.2} us", t * 1e6)),
        None => words.push(format!(
            "ends as a drop at {:.2} us",
            m.collapse_time() * 1e6
        )),
    }
    words.join(", ")
}

/// Row and column labels drawn over the grid.
fn label(buf: &mut [u8], (w, h): (u32, u32), a: &ContactSheetArgs) -> Result<()> {
    plotters::style::register_font(
        "sans-serif",
        plotters::style::FontStyle::Normal,
        epaint_default_fonts::UBUNTU_LIGHT,
    )
    .map_err(|_| anyhow::anyhow!("font registration failed"))?;
    let area = BitMapBackend::with_buffer(buf, (w, h)).into_drawing_area();
    let font = ("sans-serif", 18).into_font();
    let err = |e| anyhow::anyhow!("drawing labels: {e:?}");
    for (col, d) in a.delays_s.iter().enumerate() {
        let x = (LEFT + col as u32 * (a.frame_px + GAP) + 8) as i32;
        let text = if *d < 1e-6 {
            format!("{:.0} ns", d * 1e9)
        } else {
            format!("{:.1} us", d * 1e6)
        };
        area.draw(&Text::new(text, (x, 10), font.clone()))
            .map_err(err)?;
    }
    for (row, i) in a.intensities_w_cm2.iter().enumerate() {
        let y = (TOP + row as u32 * (a.frame_px + GAP) + a.frame_px / 2) as i32;
        area.draw(&Text::new(format!("{:.2e} W/cm2", i), (6, y), font.clone()))
            .map_err(err)?;
    }
    area.present().map_err(err)
}

fn write_rgb(buf: &[u8], w: u32, h: u32, path: &Path) -> Result<()> {
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d)?;
    }
    let mut enc = png::Encoder::new(std::io::BufWriter::new(std::fs::File::create(path)?), w, h);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header()?.write_image_data(buf)?;
    Ok(())
}
