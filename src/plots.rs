//! PNG plots of shot and validation results (plotters, bitmap backend, an
//! embedded font so no system fonts are needed).

use crate::droplet::diagnostics::{AxialProfile, SliceMap};
use crate::validate::VelocityPoint;
use anyhow::{Result, anyhow};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::path::Path;

fn font() -> Result<()> {
    register_font(
        "sans-serif",
        FontStyle::Normal,
        epaint_default_fonts::UBUNTU_LIGHT,
    )
    .map_err(|_| anyhow!("font registration failed"))
}

fn err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("plotting: {e:?}")
}

/// Pressure (GPa) against x/R at each profile time (seed Fig. 6).
pub fn axial_profiles(profiles: &[AxialProfile], title: &str, path: &Path) -> Result<()> {
    font()?;
    let root = BitMapBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (lo, hi) = profiles
        .iter()
        .flat_map(|p| p.pressure_pa.iter())
        .fold((0.0f64, 0.0f64), |a, v| {
            (a.0.min(v / 1e9), a.1.max(v / 1e9))
        });
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(-1.2f64..1.2f64, (lo * 1.1 - 0.5)..(hi * 1.1 + 0.5))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("x / R (laser from the left)")
        .y_desc("pressure on the axis (GPa)")
        .draw()
        .map_err(err)?;
    for (k, p) in profiles.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        labelled_line(
            &mut chart,
            p.x_over_r
                .iter()
                .zip(&p.pressure_pa)
                .map(|(x, v)| (*x, v / 1e9)),
            color,
            format!("t* = {:.2}", p.t_star),
        )?;
    }
    legend(&mut chart)?;
    root.present().map_err(err)
}

type LineChart<'a, 'b> =
    ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// One 2-px line with a legend entry.
fn labelled_line<'a, 'b: 'a>(
    chart: &mut LineChart<'a, 'b>,
    points: impl IntoIterator<Item = (f64, f64)>,
    color: RGBAColor,
    label: String,
) -> Result<()> {
    chart
        .draw_series(LineSeries::new(points, color.stroke_width(2)))
        .map_err(err)?
        .label(label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2)));
    Ok(())
}

/// The legend box.
fn legend<'a, 'b: 'a>(chart: &mut LineChart<'a, 'b>) -> Result<()> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)
}

/// Pressure map through the axis (seed Fig. 5), blue = tension, red = compression.
pub fn slice(map: &SliceMap, title: &str, path: &Path) -> Result<()> {
    font()?;
    let root = BitMapBackend::new(path, (760, 460)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let scale = map.cells.iter().fold(1e-9f64, |m, c| m.max(c.2.abs()));
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "{title} (t* = {:.2}, |P| max {:.1} GPa)",
                map.t_star,
                scale / 1e9
            ),
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-1.6f64..1.6f64, 0f64..1.6f64)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("x / R")
        .y_desc("y / R")
        .draw()
        .map_err(err)?;
    let h = 0.5 * map.cell_over_r;
    chart
        .draw_series(map.cells.iter().map(|&(x, y, p)| {
            let f = (p / scale).clamp(-1.0, 1.0);
            let c = if f >= 0.0 {
                RGBColor(255, (255.0 * (1.0 - f)) as u8, (255.0 * (1.0 - f)) as u8)
            } else {
                RGBColor((255.0 * (1.0 + f)) as u8, (255.0 * (1.0 + f)) as u8, 255)
            };
            Rectangle::new([(x - h, y - h), (x + h, y + h)], c.filled())
        }))
        .map_err(err)?;
    root.present().map_err(err)
}

/// Shell velocities against intensity with the seed's reported points (Fig. 9).
pub fn fig9(points: &[VelocityPoint], path: &Path) -> Result<()> {
    font()?;
    let root = BitMapBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let vmax = points.iter().fold(550.0f64, |m, p| {
        m.max(p.rear_longitudinal_m_s).max(p.front_transverse_m_s)
    });
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Shell expansion velocities vs intensity (seed Fig. 9)",
            ("sans-serif", 22),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0f64..8.5f64, 0f64..vmax * 1.1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("intensity (1e13 W/cm^2)")
        .y_desc("velocity (m/s)")
        .draw()
        .map_err(err)?;
    let series = |f: fn(&VelocityPoint) -> f64| {
        points
            .iter()
            .map(move |p| (p.intensity_w_cm2 / 1e13, f(p)))
            .collect::<Vec<_>>()
    };
    let rear = series(|p| p.rear_longitudinal_m_s);
    let front = series(|p| p.front_transverse_m_s);
    chart
        .draw_series(LineSeries::new(rear.clone(), RED.stroke_width(2)))
        .map_err(err)?
        .label("emulator: rear longitudinal")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED.stroke_width(2)));
    chart
        .draw_series(rear.iter().map(|p| Circle::new(*p, 4, RED.filled())))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(front.clone(), BLUE.stroke_width(2)))
        .map_err(err)?
        .label("emulator: front transverse")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    chart
        .draw_series(front.iter().map(|p| Circle::new(*p, 4, BLUE.filled())))
        .map_err(err)?;
    // ± one standard deviation over the replicas (none for one replica).
    for p in points.iter().filter(|p| p.replicas > 1) {
        let x = p.intensity_w_cm2 / 1e13;
        for (v, s, colour) in [
            (p.rear_longitudinal_m_s, p.rear_std_m_s, RED),
            (p.front_transverse_m_s, p.front_std_m_s, BLUE),
        ] {
            chart
                .draw_series([PathElement::new(
                    vec![(x, v - s), (x, v + s)],
                    colour.stroke_width(2),
                )])
                .map_err(err)?;
        }
    }
    // The seed's stated points: rear ~500 m/s and front ~130 m/s at 7.3e13 W/cm^2.
    chart
        .draw_series([(7.3, 500.0)].map(|p| Cross::new(p, 8, RED.stroke_width(3))))
        .map_err(err)?
        .label("seed: rear 500 m/s at 7.3e13")
        .legend(|(x, y)| Cross::new((x + 10, y), 6, RED.stroke_width(3)));
    chart
        .draw_series([(7.3, 130.0)].map(|p| Cross::new(p, 8, BLUE.stroke_width(3))))
        .map_err(err)?
        .label("seed: front 130 m/s at 7.3e13")
        .legend(|(x, y)| Cross::new((x + 10, y), 6, BLUE.stroke_width(3)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
}

/// What the Rerun viewer shows for a shot, as one PNG (a GPU-less machine
/// cannot render the viewer itself): the droplet's particles in the slab
/// |z| < 1.5 particle radii at the end, coloured by the viewer's fixed
/// pressure scale (`viz::colour`); the pressure through the axis; the
/// axial pressure profiles; the shell velocities against t*.
pub fn viewer_panel(r: &crate::droplet::shot::ShotResult, path: &Path) -> Result<()> {
    use crate::viz::colour::pressure_rgb;
    font()?;
    let root = BitMapBackend::new(path, (1400, 900)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let cells = root.split_evenly((2, 2));
    let r_um = 0.5 * r.spec.droplet_diameter_m * 1e6;
    let span = r.final_state.iter().fold(r_um, |m, (x, _)| {
        m.max(x.x.abs() * 1e6).max(x.y.abs() * 1e6)
    }) * 1.05;
    let mut c = ChartBuilder::on(&cells[0])
        .caption(
            format!(
                "particles at t = {:.1} ns, |z| small; colour: P, -5 (blue) .. 0 (white) .. 35 GPa (dark red)",
                r.t_end_experiment_s * 1e9
            ),
            ("sans-serif", 16),
        )
        .margin(8)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(-span..span, -span..span)
        .map_err(err)?;
    c.configure_mesh()
        .x_desc("x (um), laser along +x")
        .y_desc("y (um)")
        .draw()
        .map_err(err)?;
    let slab = r
        .final_state
        .iter()
        .map(|(_, rad)| *rad)
        .fold(0.0, f64::max)
        * 1.5;
    c.draw_series(
        r.final_state
            .iter()
            .zip(&r.final_pressure_pa)
            .filter(|((x, _), _)| x.z.abs() < slab)
            .map(|((x, _), p)| {
                let [cr, cg, cb] = pressure_rgb(*p);
                Circle::new((x.x * 1e6, x.y * 1e6), 2, RGBColor(cr, cg, cb).filled())
            }),
    )
    .map_err(err)?;
    if let Some(m) = r.slices.last() {
        let mut c = ChartBuilder::on(&cells[1])
            .caption(
                format!("pressure through the axis, t* = {:.2}", m.t_star),
                ("sans-serif", 16),
            )
            .margin(8)
            .x_label_area_size(35)
            .y_label_area_size(45)
            .build_cartesian_2d(-2f64..2f64, -2f64..2f64)
            .map_err(err)?;
        c.configure_mesh()
            .x_desc("x / R")
            .y_desc("y / R")
            .draw()
            .map_err(err)?;
        let h = 0.5 * m.cell_over_r;
        c.draw_series(m.cells.iter().flat_map(|&(x, y, p)| {
            let [cr, cg, cb] = pressure_rgb(p);
            [y, -y].map(|yy| {
                Rectangle::new(
                    [(x - h, yy - h), (x + h, yy + h)],
                    RGBColor(cr, cg, cb).filled(),
                )
            })
        }))
        .map_err(err)?;
    }
    let (lo, hi) = r
        .profiles
        .iter()
        .flat_map(|p| p.pressure_pa.iter())
        .fold((0.0f64, 1.0f64), |(a, b), p| {
            (a.min(p * 1e-9), b.max(p * 1e-9))
        });
    let mut c = ChartBuilder::on(&cells[2])
        .caption(
            "axial pressure profiles (GPa) at each profile time",
            ("sans-serif", 16),
        )
        .margin(8)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(-2f64..2f64, lo * 1.1..hi * 1.1)
        .map_err(err)?;
    c.configure_mesh()
        .x_desc("x / R")
        .y_desc("P (GPa)")
        .draw()
        .map_err(err)?;
    for (k, p) in r.profiles.iter().enumerate() {
        let col = Palette99::pick(k).to_rgba();
        c.draw_series(LineSeries::new(
            p.x_over_r
                .iter()
                .zip(&p.pressure_pa)
                .map(|(x, y)| (*x, y * 1e-9)),
            col.stroke_width(2),
        ))
        .map_err(err)?
        .label(format!("t* = {:.2}", p.t_star))
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], col.stroke_width(2)));
    }
    c.configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    let vmax = r.shell_history.iter().fold(10.0f64, |m, h| {
        m.max(h.front_transverse_m_s.abs())
            .max(h.rear_longitudinal_m_s.abs())
    });
    let tmax = r.shell_history.iter().fold(0.1f64, |m, h| m.max(h.t_star));
    let mut c = ChartBuilder::on(&cells[3])
        .caption("shell velocities (m/s)", ("sans-serif", 16))
        .margin(8)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(0f64..tmax * 1.05, -0.05 * vmax..vmax * 1.1)
        .map_err(err)?;
    c.configure_mesh()
        .x_desc("t*")
        .y_desc("m/s")
        .draw()
        .map_err(err)?;
    for (label, colour, f) in [
        (
            "front transverse",
            BLUE,
            (|h: &crate::droplet::diagnostics::ShellVelocities| h.front_transverse_m_s)
                as fn(&_) -> f64,
        ),
        (
            "rear longitudinal",
            RED,
            |h: &crate::droplet::diagnostics::ShellVelocities| h.rear_longitudinal_m_s,
        ),
    ] {
        c.draw_series(LineSeries::new(
            r.shell_history.iter().map(|h| (h.t_star, f(h))),
            colour.stroke_width(2),
        ))
        .map_err(err)?
        .label(label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], colour.stroke_width(2)));
    }
    c.configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
}

/// T_e and T_i (and the local equilibrium temperature) against the initial
/// depth at the end of a two-temperature run (like the seed's Fig. 7), down
/// to `max_depth_m`.
pub fn two_temp_profiles(
    r: &crate::laser::two_temp::TwoTempResult,
    max_depth_m: f64,
    path: &Path,
) -> Result<()> {
    font()?;
    let p = &r.profiles;
    let root = BitMapBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let depth_nm = max_depth_m * 1e9;
    let t_max = p
        .te_k
        .iter()
        .chain(&p.ti_k)
        .zip(p.depth0_m.iter().chain(&p.depth0_m))
        .filter(|(_, d)| **d <= max_depth_m)
        .map(|(t, _)| *t)
        .fold(0.0f64, f64::max);
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "2T model at {:.1} ps: F_abs = {:.3} J/cm^2, dR = {:.1} nm",
                r.end_time_s * 1e12,
                r.fluence_j_m2 / 1e4,
                r.heating_depth_m * 1e9
            ),
            ("sans-serif", 22),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0f64..depth_nm, 0f64..(t_max * 1.05))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("initial depth below the surface (nm)")
        .y_desc("temperature (K)")
        .draw()
        .map_err(err)?;
    let series: [(&str, &Vec<f64>, RGBColor); 3] = [
        ("T_e", &p.te_k, RED),
        ("T_i", &p.ti_k, BLUE),
        ("T_eq", &p.teq_k, BLACK),
    ];
    for (name, values, color) in series {
        labelled_line(
            &mut chart,
            p.depth0_m
                .iter()
                .zip(values.iter())
                .filter(|(d, _)| **d <= max_depth_m)
                .map(|(d, t)| (d * 1e9, *t)),
            color.to_rgba(),
            name.to_string(),
        )?;
    }
    legend(&mut chart)?;
    root.present().map_err(err)
}

/// Every quantity of a convergence study against R/dx, one panel each
/// (`validate --resolutions`): the values (± the replicas' standard
/// deviation), the Richardson estimate (dashed) with its uncertainty band,
/// and the seed's value (green) where it gives one.
pub fn convergence(series: &[crate::convergence::Series], path: &Path) -> Result<()> {
    font()?;
    let cols = 4usize;
    let rows = series.len().div_ceil(cols).max(1);
    let root = BitMapBackend::new(path, (1600, 330 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    for (s, area) in series.iter().zip(root.split_evenly((rows, cols))) {
        convergence_panel(s, &area)?;
    }
    root.present().map_err(err)
}

fn convergence_panel(
    s: &crate::convergence::Series,
    area: &DrawingArea<BitMapBackend, plotters::coord::Shift>,
) -> Result<()> {
    let e = s.estimate;
    let mut ys: Vec<f64> = s
        .values
        .iter()
        .zip(&s.std)
        .flat_map(|(v, d)| [v - d, v + d])
        .collect();
    ys.extend([e.converged - e.uncertainty, e.converged + e.uncertainty]);
    if s.seed.is_finite() {
        ys.push(s.seed);
    }
    let (lo, hi) = ys
        .iter()
        .filter(|y| y.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(*y), b.max(*y))
        });
    let pad = 0.08 * (hi - lo).max(1e-9 * hi.abs().max(1.0));
    let xmax = s.particles_per_radius.iter().cloned().fold(0.0, f64::max) * 1.1;
    let title = format!("{}: {}", s.case, s.quantity);
    let short: String = title.chars().take(60).collect();
    let mut chart = ChartBuilder::on(area)
        .caption(short, ("sans-serif", 13))
        .margin(8)
        .x_label_area_size(28)
        .y_label_area_size(50)
        .build_cartesian_2d(0f64..xmax, (lo - pad)..(hi + pad))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("R/dx")
        .label_style(("sans-serif", 11))
        .draw()
        .map_err(err)?;
    let band = |y: f64| vec![(0.0, y), (xmax, y)];
    chart
        .draw_series([Rectangle::new(
            [
                (0.0, e.converged - e.uncertainty),
                (xmax, e.converged + e.uncertainty),
            ],
            RED.mix(0.12).filled(),
        )])
        .map_err(err)?;
    chart
        .draw_series(DashedLineSeries::new(
            band(e.converged),
            6,
            4,
            RED.stroke_width(1).into(),
        ))
        .map_err(err)?;
    if s.seed.is_finite() {
        chart
            .draw_series(LineSeries::new(band(s.seed), GREEN.stroke_width(2)))
            .map_err(err)?;
    }
    let pts: Vec<(f64, f64)> = s
        .particles_per_radius
        .iter()
        .cloned()
        .zip(s.values.iter().cloned())
        .collect();
    chart
        .draw_series(LineSeries::new(pts.clone(), BLUE.stroke_width(2)))
        .map_err(err)?;
    chart
        .draw_series(pts.iter().map(|p| Circle::new(*p, 3, BLUE.filled())))
        .map_err(err)?;
    for ((x, v), d) in pts.iter().zip(&s.std).filter(|(_, d)| **d > 0.0) {
        chart
            .draw_series([PathElement::new(
                vec![(*x, v - d), (*x, v + d)],
                BLUE.stroke_width(1),
            )])
            .map_err(err)?;
    }
    Ok(())
}

/// The trade study's error against cost (`study`): for each output of
/// continuous value, the largest error over the shots against each way's
/// mean wall time, one line per output (relative errors; the cap angle in
/// degrees and the spall depth in R as they are). Errors of 0 are drawn
/// at the floor 1e-4; the verdicts are in the table, not here.
pub fn study(s: &crate::study::Study, path: &Path) -> Result<()> {
    use crate::study::outputs::ErrorKind;
    font()?;
    let root = BitMapBackend::new(path, (1000, 620)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let floor = 1e-4;
    let mut ways: Vec<&crate::study::plan::TradeWay> = s.summary.iter().collect();
    ways.sort_by(|a, b| a.wall_s_mean.total_cmp(&b.wall_s_mean));
    let (t_lo, t_hi) = ways.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), w| {
        (lo.min(w.wall_s_mean), hi.max(w.wall_s_mean))
    });
    let (t_lo, t_hi) = (t_lo.max(1e-3) / 2.0, t_hi.max(1e-3) * 2.0);
    let kinds = s.rows.first().map(|r| {
        r.outputs
            .iter()
            .map(|o| (o.output, o.kind))
            .collect::<Vec<_>>()
    });
    let plotted: Vec<(&str, ErrorKind)> = kinds
        .unwrap_or_default()
        .into_iter()
        .filter(|(_, k)| *k != ErrorKind::Verdict)
        .collect();
    let e_hi = ways
        .iter()
        .flat_map(|w| w.max_error.iter().filter_map(|(_, e)| *e))
        .fold(1e-2, f64::max)
        * 2.0;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("Error against cost (reference {})", s.reference_way),
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d((t_lo..t_hi).log_scale(), (floor..e_hi).log_scale())
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("wall time per shot (s, mean over the shots)")
        .y_desc("largest error over the shots")
        .draw()
        .map_err(err)?;
    for (k, (name, kind)) in plotted.iter().enumerate() {
        let colour = Palette99::pick(k).to_rgba();
        let pts: Vec<(f64, f64)> = ways
            .iter()
            .filter_map(|w| {
                let e = w.max_error.iter().find(|(n, _)| n == name)?.1?;
                Some((w.wall_s_mean, e.max(floor)))
            })
            .collect();
        let unit = if *kind == ErrorKind::Relative {
            "relative"
        } else {
            "absolute"
        };
        chart
            .draw_series(LineSeries::new(pts.clone(), colour.stroke_width(2)))
            .map_err(err)?
            .label(format!("{name} ({unit})"))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        chart
            .draw_series(pts.iter().map(|p| Circle::new(*p, 4, colour.filled())))
            .map_err(err)?;
    }
    for w in &ways {
        chart
            .draw_series([Text::new(
                w.way.clone(),
                (w.wall_s_mean, e_hi / 1.6),
                ("sans-serif", 13),
            )])
            .map_err(err)?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
}
