//! PNG plots of shot and validation results (plotters, bitmap backend, an
//! embedded font so no system fonts are needed).

use crate::physics::diagnostics::{AxialProfile, SliceMap};
use crate::validate::VelocityPoint;
use anyhow::{Result, anyhow};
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
        chart
            .draw_series(LineSeries::new(
                p.x_over_r
                    .iter()
                    .zip(&p.pressure_pa)
                    .map(|(x, v)| (*x, v / 1e9)),
                color.stroke_width(2),
            ))
            .map_err(err)?
            .label(format!("t* = {:.2}", p.t_star))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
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
