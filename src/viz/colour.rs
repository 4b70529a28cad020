//! Fixed colour scales of the viewer, so that two recordings compare by
//! eye: pressure in GPa on a diverging map, density and speed on a
//! sequential one.

/// Pressure scale (GPa): tension to [`PRESSURE_MIN_GPA`] is blue,
/// compression to [`PRESSURE_MAX_GPA`] white → red → dark red; beyond, the
/// end colours.
pub const PRESSURE_MIN_GPA: f64 = -5.0;
/// Upper end of the pressure scale (GPa): the seed's initial peak is 30.
pub const PRESSURE_MAX_GPA: f64 = 35.0;
/// Density scale (kg/m³): 0.5 to 1.5 times liquid tin's 6980.
pub const DENSITY_RANGE_KG_M3: (f64, f64) = (3490.0, 10470.0);
/// Speed scale (m/s).
pub const SPEED_RANGE_M_S: (f64, f64) = (0.0, 1000.0);

/// Linear interpolation between two RGB colours.
fn mix(a: [u8; 3], b: [u8; 3], t: f64) -> [u8; 3] {
    let t = t.clamp(0.0, 1.0);
    std::array::from_fn(|k| (a[k] as f64 + (b[k] as f64 - a[k] as f64) * t).round() as u8)
}

/// The colour of pressure `p_pa`: 0 is white; −5 GPa blue (40, 80, 220);
/// +17.5 GPa red (220, 40, 30); +35 GPa dark red (100, 0, 0).
pub fn pressure_rgb(p_pa: f64) -> [u8; 3] {
    let g = p_pa * 1e-9;
    if !g.is_finite() {
        return [128, 128, 128];
    }
    if g < 0.0 {
        mix([255, 255, 255], [40, 80, 220], g / PRESSURE_MIN_GPA)
    } else {
        let t = g / PRESSURE_MAX_GPA;
        if t < 0.5 {
            mix([255, 255, 255], [220, 40, 30], 2.0 * t)
        } else {
            mix([220, 40, 30], [100, 0, 0], 2.0 * t - 1.0)
        }
    }
}

/// A sequential map (dark blue → teal → yellow) over `range`.
pub fn sequential_rgb(x: f64, range: (f64, f64)) -> [u8; 3] {
    let t = ((x - range.0) / (range.1 - range.0)).clamp(0.0, 1.0);
    if !t.is_finite() {
        return [128, 128, 128];
    }
    if t < 0.5 {
        mix([30, 30, 110], [30, 150, 140], 2.0 * t)
    } else {
        mix([30, 150, 140], [250, 230, 40], 2.0 * t - 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pressure_scale_has_its_documented_anchors() {
        assert_eq!(pressure_rgb(0.0), [255, 255, 255]);
        assert_eq!(pressure_rgb(-5e9), [40, 80, 220]);
        assert_eq!(pressure_rgb(-50e9), [40, 80, 220], "clamped");
        assert_eq!(pressure_rgb(17.5e9), [220, 40, 30]);
        assert_eq!(pressure_rgb(35e9), [100, 0, 0]);
        assert_eq!(pressure_rgb(f64::NAN), [128, 128, 128]);
        // Monotone redness over compression.
        let g = |p: f64| pressure_rgb(p)[1];
        assert!(g(1e9) > g(5e9) && g(5e9) > g(15e9));
        assert_eq!(sequential_rgb(0.0, (0.0, 1.0)), [30, 30, 110]);
        assert_eq!(sequential_rgb(2.0, (0.0, 1.0)), [250, 230, 40]);
    }
}
