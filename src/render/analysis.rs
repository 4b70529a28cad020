//! Image analysis as the experiment does it (docs/physics.md §8, "measure
//! silhouettes as the experiment does (50 % of I0)"): the dark region's
//! extents in a frame, and expansion velocities from a delay series by a
//! least-squares line through the half-extents.

use super::shadowgraph::Frame;

/// The silhouette's extents in one frame (pixels).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Extents {
    /// Columns spanned by pixels darker than half the background.
    pub horizontal_px: f64,
    /// Rows spanned.
    pub vertical_px: f64,
    /// The background level I0 (0..1), the median of the border pixels.
    pub background: f64,
}

/// Extents of the pixels below 50 % of the background (the median of the
/// frame's border); None if nothing is dark.
pub fn extents(f: &Frame) -> Option<Extents> {
    let (w, h) = (f.width as usize, f.height as usize);
    let mut border: Vec<f64> = (0..w)
        .flat_map(|c| [f.value(c, 0), f.value(c, h - 1)])
        .chain((0..h).flat_map(|r| [f.value(0, r), f.value(w - 1, r)]))
        .collect();
    border.sort_by(f64::total_cmp);
    let background = border[border.len() / 2];
    let threshold = 0.5 * background;
    let (mut c0, mut c1, mut r0, mut r1) = (usize::MAX, 0, usize::MAX, 0);
    for r in 0..h {
        for c in 0..w {
            if f.value(c, r) < threshold {
                (c0, c1, r0, r1) = (c0.min(c), c1.max(c), r0.min(r), r1.max(r));
            }
        }
    }
    (c0 != usize::MAX).then(|| Extents {
        horizontal_px: (c1 - c0 + 1) as f64,
        vertical_px: (r1 - r0 + 1) as f64,
        background,
    })
}

/// A velocity fitted to a delay series.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct FittedVelocity {
    /// Slope of the half-extent against the delay (m/s).
    pub velocity_m_s: f64,
    /// Its pixel-limited uncertainty: one pixel of extent (half a pixel of
    /// half-extent at each end) over the delay span, ±pixel/span (m/s).
    pub pixel_error_m_s: f64,
}

/// Least-squares slope of half-extents (pixels × `pixel_m` / 2) against
/// delays (s).
pub fn fit_velocity(delays_s: &[f64], extents_px: &[f64], pixel_m: f64) -> Option<FittedVelocity> {
    let n = delays_s.len();
    if n < 2 || n != extents_px.len() {
        return None;
    }
    let y: Vec<f64> = extents_px.iter().map(|e| 0.5 * e * pixel_m).collect();
    let (mt, my) = (
        delays_s.iter().sum::<f64>() / n as f64,
        y.iter().sum::<f64>() / n as f64,
    );
    let sxx: f64 = delays_s.iter().map(|t| (t - mt).powi(2)).sum();
    let sxy: f64 = delays_s
        .iter()
        .zip(&y)
        .map(|(t, y)| (t - mt) * (y - my))
        .sum();
    let span = delays_s.iter().cloned().fold(f64::MIN, f64::max)
        - delays_s.iter().cloned().fold(f64::MAX, f64::min);
    (sxx > 0.0).then(|| FittedVelocity {
        velocity_m_s: sxy / sxx,
        pixel_error_m_s: pixel_m / span,
    })
}

/// The rear shell's longitudinal semi-axis a_r from the side camera's
/// horizontal extent E (m) and the transverse semi-axis b (m), assuming a
/// front half with a_f = b (the late-time model's front).
///
/// The side camera's horizontal axis is u = (sin 30°, −cos 30°, 0) in the
/// droplet frame (laser along +x), so the extent along u of the two
/// half-ellipsoids is their support h(u) + h(−u), with
/// h_rear(u) = √((a_r u_x)² + (b u_y)²) and h_front(−u) = b. Solving for a_r:
/// a_r = √((E − b)² − (b u_y)²) / u_x.
pub fn rear_semi_axis_from_side(horizontal_m: f64, transverse_m: f64) -> f64 {
    let (ux, uy) = (30f64.to_radians().sin(), 30f64.to_radians().cos());
    let b = transverse_m;
    ((horizontal_m - b).powi(2) - (b * uy).powi(2))
        .max(0.0)
        .sqrt()
        / ux
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_through_exact_points_gives_its_slope() {
        let d = [1e-7, 2e-7, 4e-7];
        let px = 0.5e-6;
        // Half-extent 10 µm + 50 m/s t, as full extents in pixels.
        let e: Vec<f64> = d.iter().map(|t| 2.0 * (10e-6 + 50.0 * t) / px).collect();
        let v = fit_velocity(&d, &e, px).unwrap();
        assert!((v.velocity_m_s - 50.0).abs() < 1e-9);
        assert!((v.pixel_error_m_s - px / 3e-7).abs() < 1e-9);
        assert!(fit_velocity(&d[..1], &e[..1], px).is_none());
    }
}
