//! The Rerun sink: watches a shot ([`ShotObserver`]) and logs what a
//! physicist looks at, on one timeline. The solver does not know about
//! it; a shot without a sink does not pay for it.
//!
//! Entities (positions in µm at the real droplet's scale, laser along +x):
//! - `droplet/particles` (Points3D): coloured by pressure, density or speed
//!   (fixed scales, `colour`), radius half the smoothing length;
//! - `droplet/cavitated` (Points3D, yellow): particles with ≥ 30 % of
//!   their pairs broken;
//! - `droplet/pressure_slice` (Image, RGB): pressure through the laser axis
//!   (|z| < 1.5 dx), the seed's Fig. 5, x/R right, y/R up;
//! - `profiles/{pressure_gpa, velocity_m_s, density_g_cm3}` (LineStrips2D):
//!   axial profiles against x/R, the seed's Fig. 6;
//! - `shells/{front_transverse_m_s, rear_longitudinal_m_s}`,
//!   `energy/drift_rel` (Scalars);
//! - `rig/events` (TextLog), `rig/laser/{energy_j, intensity_w_cm2}` (Scalars);
//! - `camera/<side|rear>/image` (Image, mono8).
//!
//! Timelines: `sim_time` (the real droplet's time since the pulse, ns),
//! `t_star_milli` (1000 t*, t* = c0 t / R), `shot` (shot number) and
//! `wall_time`.

use super::colour::{DENSITY_RANGE_KG_M3, SPEED_RANGE_M_S, pressure_rgb, sequential_rgb};
use crate::droplet::diagnostics::{self, AxialProfile, SliceMap};
use crate::droplet::shot::{ShotObserver, ShotResult, ShotSnapshot};
use crate::droplet::similarity::images;
use crate::late_time::LateTimeModel;
use crate::record::writer::now_ns;
use crate::rig::camera::CameraSettings;
use glam::DVec3;
use rerun::{RecordingStream, TimeCell};

/// What colours the particles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, clap::ValueEnum)]
pub enum ColourBy {
    /// Pressure, −5 (blue) … 0 (white) … +35 GPa (dark red).
    Pressure,
    /// Density, 3490 … 10470 kg/m³.
    Density,
    /// Speed, 0 … 1000 m/s.
    Speed,
}

/// How much the sink logs.
#[derive(Clone, Debug)]
pub struct SinkOptions {
    /// Most particles per snapshot (the whole droplet after mirroring);
    /// beyond it every k-th particle is logged.
    pub max_points: usize,
    /// Particle colours.
    pub colour_by: ColourBy,
    /// A snapshot every this much t*.
    pub every_t_star: f64,
}

impl Default for SinkOptions {
    fn default() -> Self {
        SinkOptions {
            max_points: 10_000,
            colour_by: ColourBy::Pressure,
            every_t_star: 0.25,
        }
    }
}

/// Where the sink sends its data.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// An `.rrd` file.
    File(std::path::PathBuf),
    /// A running viewer or server (`rerun+http://127.0.0.1:9876/proxy`).
    Connect(String),
    /// A viewer started for the purpose (`rerun` on PATH).
    Spawn,
}

/// The default viewer address.
pub const DEFAULT_URL: &str = "rerun+http://127.0.0.1:9876/proxy";

/// Logs shots to Rerun.
pub struct RerunSink {
    rec: RecordingStream,
    opts: SinkOptions,
    shot: i64,
    next_t_star: f64,
    snapshots: usize,
}

/// Progress for the caller and snapshots for the sink, as one observer.
pub struct WithProgress<'a> {
    /// The sink.
    pub sink: &'a mut RerunSink,
    /// The caller's progress callback.
    pub progress: &'a mut dyn FnMut(f64),
}

impl ShotObserver for WithProgress<'_> {
    fn progress(&mut self, f: f64) {
        (self.progress)(f)
    }
    fn wants_snapshot(&mut self, t: f64) -> bool {
        self.sink.wants_snapshot(t)
    }
    fn snapshot(&mut self, s: &ShotSnapshot) {
        self.sink.snapshot(s)
    }
}

impl RerunSink {
    /// A sink streaming to every target (at least one).
    pub fn new(targets: &[Target], opts: SinkOptions) -> anyhow::Result<Self> {
        anyhow::ensure!(!targets.is_empty(), "a Rerun sink needs a target");
        anyhow::ensure!(
            opts.max_points >= 1 && opts.every_t_star > 0.0,
            "--rerun-max-points must be ≥ 1 and --rerun-every-t-star > 0 (got {}, {})",
            opts.max_points,
            opts.every_t_star
        );
        let builder = rerun::RecordingStreamBuilder::new("droplet_rig");
        let rec = match targets {
            [Target::File(p)] => builder.save(p)?,
            [Target::Connect(url)] => builder.connect_grpc_opts(url.clone())?,
            [Target::Spawn] => builder.spawn()?,
            many => {
                let rec = builder.buffered()?;
                let mut sinks: Vec<Box<dyn rerun::sink::LogSink>> = Vec::new();
                for t in many {
                    sinks.push(match t {
                        Target::File(p) => Box::new(rerun::sink::FileSink::new(p)?),
                        Target::Connect(url) => Box::new(rerun::sink::GrpcSink::new(
                            url.parse::<rerun::external::re_uri::ProxyUri>()?,
                        )),
                        Target::Spawn => anyhow::bail!("spawn a viewer alone, or connect to one"),
                    });
                }
                rec.set_sinks(sinks);
                rec
            }
        };
        let sink = RerunSink {
            rec,
            opts,
            shot: 0,
            next_t_star: 0.0,
            snapshots: 0,
        };
        super::blueprint::send(&sink.rec)?;
        Ok(sink)
    }

    /// Snapshots logged so far.
    pub fn snapshots(&self) -> usize {
        self.snapshots
    }

    fn set_times(&self, time_experiment_s: f64, t_star: Option<f64>) {
        self.rec.set_time(
            "sim_time",
            TimeCell::from_duration_nanos((time_experiment_s * 1e9).round() as i64),
        );
        if let Some(t) = t_star {
            self.rec
                .set_time_sequence("t_star_milli", (t * 1000.0).round() as i64);
        }
        self.rec.set_time_sequence("shot", self.shot);
        self.rec
            .set_timestamp_nanos_since_epoch("wall_time", now_ns() as i64);
    }

    /// Start shot `shot_id`: the pulse and droplet as rig events at t = 0.
    pub fn begin_shot(
        &mut self,
        shot_id: u64,
        energy_j: f64,
        intensity_w_cm2: f64,
        diameter_m: f64,
    ) {
        self.shot = shot_id as i64;
        self.next_t_star = 0.0;
        self.set_times(0.0, Some(0.0));
        let log = |path: &str, a: &dyn rerun::AsComponents| {
            if let Err(e) = self.rec.log(path, a) {
                log::warn!("rerun {path}: {e}");
            }
        };
        log(
            "rig/events",
            &rerun::TextLog::new(format!(
                "shot {shot_id}: pulse {:.3} mJ, I_L = {intensity_w_cm2:.3e} W/cm^2, on a {:.1} um droplet",
                energy_j * 1e3,
                diameter_m * 1e6
            )),
        );
        log("rig/laser/energy_j", &rerun::Scalars::single(energy_j));
        log(
            "rig/laser/intensity_w_cm2",
            &rerun::Scalars::single(intensity_w_cm2),
        );
    }

    fn log(&self, path: &str, a: &dyn rerun::AsComponents) {
        if let Err(e) = self.rec.log(path, a) {
            log::warn!("rerun {path}: {e}");
        }
    }

    /// The end of a shot: its final shell velocities, energy drift and
    /// status at the end of the simulated window, and each camera's
    /// shadowgraph of the late-time droplet at the pulse plus its delay.
    pub fn end_shot(&mut self, r: &ShotResult, model: &LateTimeModel, cameras: &[CameraSettings]) {
        self.set_times(r.t_end_experiment_s, Some(r.spec.end_t_star));
        self.log_shells(r.front_transverse_m_s, r.rear_longitudinal_m_s);
        self.log(
            "energy/drift_rel",
            &rerun::Scalars::single(r.energy_drift_rel),
        );
        self.log_shadowgraphs(model, cameras);
        self.set_times(r.t_end_experiment_s, Some(r.spec.end_t_star));
        self.log(
            "rig/events",
            &rerun::TextLog::new(format!(
                "shot {} done: front {:.1} m/s, rear {:.1} m/s{}{}",
                self.shot,
                r.front_transverse_m_s,
                r.rear_longitudinal_m_s,
                if r.cavitation.present {
                    ", cavitation"
                } else {
                    ""
                },
                if r.spall.detected { ", spall" } else { "" }
            )),
        );
    }

    /// The shell velocities (m/s) as the two `shells/*` scalars.
    fn log_shells(&self, front_transverse_m_s: f64, rear_longitudinal_m_s: f64) {
        self.log(
            "shells/front_transverse_m_s",
            &rerun::Scalars::single(front_transverse_m_s),
        );
        self.log(
            "shells/rear_longitudinal_m_s",
            &rerun::Scalars::single(rear_longitudinal_m_s),
        );
    }

    /// Each camera's shadowgraph (`render::render` of the late-time model)
    /// on `sim_time` = the camera's delay; 16-bit frames are logged as L16.
    fn log_shadowgraphs(&mut self, model: &LateTimeModel, cameras: &[CameraSettings]) {
        for cam in cameras {
            let sg = crate::interface::convert::shadowgraph_camera(cam);
            let frame = match crate::render::render(&sg, model) {
                Ok(f) => f,
                Err(e) => {
                    log::warn!("rerun camera {}: {e}", cam.name);
                    continue;
                }
            };
            self.set_times(cam.delay_s, None);
            let size = [frame.width, frame.height];
            let image = if frame.bit_depth == 8 {
                rerun::Image::from_l8(frame.data, size)
            } else {
                rerun::Image::from_elements(
                    &frame
                        .data
                        .chunks_exact(2)
                        .map(|b| u16::from_le_bytes([b[0], b[1]]))
                        .collect::<Vec<u16>>(),
                    size,
                    rerun::ColorModel::L,
                )
            };
            self.log(&format!("camera/{}/image", cam.name), &image);
        }
    }

    /// The recording stream (for loggers of recorded messages).
    pub fn stream(&self) -> &RecordingStream {
        &self.rec
    }

    /// Set the shot number of what follows.
    pub fn set_shot(&mut self, shot: u64) {
        self.shot = shot as i64;
        self.rec.set_time_sequence("shot", self.shot);
    }

    /// Set the timelines of what follows (for loggers of recorded messages).
    pub fn set_time(&self, time_experiment_s: f64, t_star: Option<f64>) {
        self.set_times(time_experiment_s, t_star);
    }

    /// Flush everything to the targets.
    pub fn finish(&self) -> anyhow::Result<()> {
        self.rec.flush_blocking()?;
        Ok(())
    }

    fn colour(&self, s: &ShotSnapshot, pressure: &[f64], i: usize) -> [u8; 3] {
        let p = &s.sim.particles;
        match self.opts.colour_by {
            ColourBy::Pressure => pressure_rgb(pressure[i]),
            ColourBy::Density => sequential_rgb(p.density[i], DENSITY_RANGE_KG_M3),
            ColourBy::Speed => sequential_rgb(p.velocity[i].length(), SPEED_RANGE_M_S),
        }
    }

    /// Particles (mirrored to the whole droplet, decimated to the cap) and
    /// the cavitated ones.
    fn log_particles(&self, s: &ShotSnapshot, pressure: &[f64]) {
        let p = &s.sim.particles;
        let copies: Vec<(usize, DVec3)> = (0..p.len())
            .flat_map(|i| {
                images(s.symmetry, p.position[i], p.mass[i], p.density[i])
                    .into_iter()
                    .map(move |(x, _)| (i, x))
            })
            .collect();
        let stride = copies.len().div_ceil(self.opts.max_points).max(1);
        let um = s.scale * 1e6;
        let (mut pos, mut col, mut rad) = (Vec::new(), Vec::new(), Vec::new());
        let mut cav = Vec::new();
        for &(i, x) in copies.iter().step_by(stride) {
            let at = [(x.x * um) as f32, (x.y * um) as f32, (x.z * um) as f32];
            pos.push(at);
            let [r, g, b] = self.colour(s, pressure, i);
            col.push(rerun::Color::from_rgb(r, g, b));
            rad.push((0.5 * p.smoothing_length[i] * um) as f32);
            if diagnostics::broken_fraction(s.sim, i) >= 0.3 {
                cav.push(at);
            }
        }
        self.log(
            "droplet/particles",
            &rerun::Points3D::new(pos).with_colors(col).with_radii(rad),
        );
        let r_cav = (0.6 * s.probe.spacing_m * um) as f32;
        self.log(
            "droplet/cavitated",
            &rerun::Points3D::new(cav)
                .with_colors([rerun::Color::from_rgb(250, 220, 0)])
                .with_radii([r_cav]),
        );
    }

    fn log_profile(&self, a: &AxialProfile) {
        log_profiles(
            &self.rec,
            &a.x_over_r,
            &a.pressure_pa,
            &a.velocity_m_s,
            &a.density_kg_m3,
        );
    }

    fn log_slice(&self, m: &SliceMap) {
        let (w, h, rgb) = slice_image(m);
        self.log(
            "droplet/pressure_slice",
            &rerun::Image::from_rgb24(rgb, [w, h]),
        );
    }

    fn wants_snapshot(&mut self, t_star: f64) -> bool {
        t_star >= self.next_t_star
    }

    fn snapshot(&mut self, s: &ShotSnapshot) {
        self.next_t_star = s.t_star + self.opts.every_t_star;
        self.snapshots += 1;
        self.set_times(s.time_experiment_s, Some(s.t_star));
        let pressure = s.sim.pressures();
        self.log_particles(s, &pressure);
        let r = s.probe.radius_m;
        let profile = diagnostics::axial_profile(
            s.sim,
            r,
            (0.15 * r).max(1.5 * s.probe.spacing_m),
            10,
            s.c0_m_s,
        );
        self.log_profile(&profile);
        self.log_slice(&diagnostics::slice_map(
            s.sim,
            r,
            1.5 * s.probe.spacing_m,
            20,
            s.c0_m_s,
        ));
        let v = diagnostics::shell_velocities(s.sim, s.initial, &s.probe, s.c0_m_s);
        self.log_shells(v.front_transverse_m_s, v.rear_longitudinal_m_s);
        let e = s.sim.totals().energy + s.ablated_energy_j;
        self.log(
            "energy/drift_rel",
            &rerun::Scalars::single((e - s.initial_energy_j) / s.initial_energy_j),
        );
    }
}

impl ShotObserver for RerunSink {
    fn wants_snapshot(&mut self, t_star: f64) -> bool {
        RerunSink::wants_snapshot(self, t_star)
    }
    fn snapshot(&mut self, s: &ShotSnapshot) {
        RerunSink::snapshot(self, s)
    }
}

/// Log axial profiles (SI values at `x_over_r`) as the three
/// `profiles/...` line strips: pressure in GPa, velocity in m/s, density in
/// g/cm³.
pub fn log_profiles(
    rec: &RecordingStream,
    x_over_r: &[f64],
    pressure_pa: &[f64],
    velocity_m_s: &[f64],
    density_kg_m3: &[f64],
) {
    let strip = |ys: &[f64], k: f64| -> Vec<[f32; 2]> {
        x_over_r
            .iter()
            .zip(ys)
            .map(|(x, y)| [*x as f32, (y * k) as f32])
            .collect()
    };
    for (path, ys, k) in [
        ("profiles/pressure_gpa", pressure_pa, 1e-9),
        ("profiles/velocity_m_s", velocity_m_s, 1.0),
        ("profiles/density_g_cm3", density_kg_m3, 1e-3),
    ] {
        if let Err(e) = rec.log(path, &rerun::LineStrips2D::new([strip(ys, k)])) {
            log::warn!("rerun {path}: {e}");
        }
    }
}

/// The slice map as an RGB image (width, height, bytes): cells of the
/// map, mirrored to y < 0, on a square grid around the droplet centre;
/// empty cells dark grey.
pub fn slice_image(m: &SliceMap) -> (u32, u32, Vec<u8>) {
    let c = m.cell_over_r;
    let extent = m
        .cells
        .iter()
        .map(|(x, y, _)| x.abs().max(y.abs()))
        .fold(1.0f64, f64::max)
        + c;
    let n = ((2.0 * extent / c).ceil() as usize).clamp(2, 2048);
    let mut rgb = vec![40u8; n * n * 3];
    let to_px = |v: f64| (((v + extent) / c).floor() as isize).clamp(0, n as isize - 1) as usize;
    for &(x, y, p) in &m.cells {
        for yy in [y, -y] {
            let (col, row) = (to_px(x), n - 1 - to_px(yy));
            rgb[3 * (row * n + col)..3 * (row * n + col) + 3].copy_from_slice(&pressure_rgb(p));
        }
    }
    (n as u32, n as u32, rgb)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slice_image_puts_cells_where_they_are() {
        let m = SliceMap {
            t_star: 1.0,
            cell_over_r: 0.5,
            cells: vec![(0.75, 0.25, 20e9), (-0.75, 0.25, -5e9)],
        };
        let (w, h, rgb) = slice_image(&m);
        assert_eq!((w, h), (6, 6), "extent 1 R plus a cell each side");
        let px = |col: usize, row: usize| &rgb[3 * (row * 6 + col)..3 * (row * 6 + col) + 3];
        // x = +0.75 R → column 4 (of 0..6 over −1.5..1.5); y = ±0.25 → rows 2 and 3.
        assert_eq!(px(4, 2), pressure_rgb(20e9));
        assert_eq!(px(4, 3), pressure_rgb(20e9), "mirrored to y < 0");
        assert_eq!(px(1, 2), pressure_rgb(-5e9));
        assert_eq!(px(0, 0), [40, 40, 40]);
    }
}
