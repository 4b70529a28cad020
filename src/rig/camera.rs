//! Shadowgraph cameras (plain silhouettes until the shadowgraph issue).
//!
//! Geometry (seed, "Experimental setup"): droplet centre at the
//! origin, laser along +x (horizontal), fall along −z. The side camera looks
//! horizontally at 30° to the laser's horizontal projection; the rear camera
//! looks back along the laser from behind the droplet. Back-lit: a pixel is
//! dark (0) where any particle's disc covers it, bright (255) elsewhere — a
//! binary silhouette, labelled `frame_id = "<name>_silhouette"`, not yet the
//! Beer–Lambert, blur and noise model of the shadowgraph issue. It shows
//! the simulated state at its last time (the scaled SPH window), not yet the
//! requested delay.

use super::spec::{SettingSpec, check_ranges};
use super::{FieldError, in_range};
use glam::DVec3;

/// Which camera.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize, clap::ValueEnum,
)]
#[serde(rename_all = "snake_case")]
pub enum View {
    /// Horizontal, 30° to the laser's horizontal projection.
    Side,
    /// Along the laser, from behind.
    Rear,
}

impl View {
    /// Image-plane axes (u to the right, v up) and the viewing direction
    /// (from the camera towards the droplet): the side camera looks
    /// horizontally at 30° to the laser's horizontal projection (+x), the
    /// rear camera along −x; v is up (+z, against the droplet's fall).
    pub fn axes(self) -> (DVec3, DVec3, DVec3) {
        let up = DVec3::Z;
        let look = match self {
            View::Side => DVec3::new(30f64.to_radians().cos(), 30f64.to_radians().sin(), 0.0),
            View::Rear => DVec3::NEG_X,
        };
        (look.cross(up).normalize(), up, look)
    }
}

/// Camera settings (SI).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraSettings {
    /// Name (topic `<ns>/camera/<name>/image_raw`).
    pub name: String,
    /// View.
    pub view: View,
    /// Delay after the pulse (s).
    pub delay_s: f64,
    /// Exposure: the back-light pulse (s).
    pub exposure_s: f64,
    /// Pixel size at the object (m).
    pub pixel_m: f64,
    /// Sensor width and height (pixels).
    pub width: u32,
    /// Sensor height (pixels).
    pub height: u32,
}

impl CameraSettings {
    /// The rig's side camera: 30 ns exposure, 0.5 µm pixels at the object, 256×256.
    pub fn side() -> Self {
        CameraSettings {
            name: "side".into(),
            view: View::Side,
            delay_s: 1e-6,
            exposure_s: 30e-9,
            pixel_m: 0.5e-6,
            width: 256,
            height: 256,
        }
    }
    /// The rear camera, same optics.
    pub fn rear() -> Self {
        CameraSettings {
            name: "rear".into(),
            view: View::Rear,
            ..CameraSettings::side()
        }
    }
    /// Check the ranges.
    pub fn validate(&self) -> Result<(), FieldError> {
        in_range(
            "delay_s",
            self.delay_s,
            DELAY_RANGE_S.0,
            DELAY_RANGE_S.1,
            "s",
        )?;
        in_range(
            "exposure_s",
            self.exposure_s,
            EXPOSURE_RANGE_S.0,
            EXPOSURE_RANGE_S.1,
            "s",
        )?;
        in_range("pixel_m", self.pixel_m, 1e-8, 1e-4, "m")?;
        in_range("width", self.width as f64, 8.0, 8192.0, "px")?;
        in_range("height", self.height as f64, 8.0, 8192.0, "px")?;
        Ok(())
    }

    /// Pinhole intrinsics K (row-major) for the object-side pixel size:
    /// f = 1 px per pixel_m at unit distance, centre at the image centre.
    pub fn intrinsics(&self) -> [f64; 9] {
        let (cx, cy) = (0.5 * self.width as f64, 0.5 * self.height as f64);
        [
            1.0 / self.pixel_m,
            0.0,
            cx,
            0.0,
            1.0 / self.pixel_m,
            cy,
            0.0,
            0.0,
            1.0,
        ]
    }
}

/// The cameras' live settings: each camera's delay after the pulse and its
/// exposure (the node `cameras` declares them as ROS 2 parameters).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CameraTimings {
    /// Side camera delay after the pulse (s), 0 – 100 µs.
    pub side_delay_s: f64,
    /// Side camera exposure (s), 1 ps – 1 ms.
    pub side_exposure_s: f64,
    /// Rear camera delay after the pulse (s), 0 – 100 µs.
    pub rear_delay_s: f64,
    /// Rear camera exposure (s), 1 ps – 1 ms.
    pub rear_exposure_s: f64,
}

impl Default for CameraTimings {
    /// Both cameras at [`CameraSettings::side`]'s 1 µs delay, 30 ns exposure.
    fn default() -> Self {
        let s = CameraSettings::side();
        CameraTimings {
            side_delay_s: s.delay_s,
            side_exposure_s: s.exposure_s,
            rear_delay_s: s.delay_s,
            rear_exposure_s: s.exposure_s,
        }
    }
}

/// A camera's delay after the pulse (s): 0 – 100 µs.
pub const DELAY_RANGE_S: (f64, f64) = (0.0, 100e-6);
/// A camera's exposure (s): 1 ps – 1 ms.
pub const EXPOSURE_RANGE_S: (f64, f64) = (1e-12, 1e-3);

impl super::spec::Specified for CameraTimings {
    const SPECS: &'static [SettingSpec<CameraTimings>] = &[
        SettingSpec::number(
            "side_delay_s",
            "Side camera delay after the pulse",
            "s",
            |t| t.side_delay_s,
            |_| DELAY_RANGE_S,
        ),
        SettingSpec::number(
            "side_exposure_s",
            "Side camera exposure",
            "s",
            |t| t.side_exposure_s,
            |_| EXPOSURE_RANGE_S,
        ),
        SettingSpec::number(
            "rear_delay_s",
            "Rear camera delay after the pulse",
            "s",
            |t| t.rear_delay_s,
            |_| DELAY_RANGE_S,
        ),
        SettingSpec::number(
            "rear_exposure_s",
            "Rear camera exposure",
            "s",
            |t| t.rear_exposure_s,
            |_| EXPOSURE_RANGE_S,
        ),
    ];
}

impl CameraTimings {
    /// Check the ranges (the specs', those of [`CameraSettings::validate`]).
    pub fn validate(&self) -> Result<(), FieldError> {
        check_ranges(<Self as super::spec::Specified>::SPECS, self)
    }

    /// The side and rear cameras with these timings.
    pub fn cameras(&self) -> Vec<CameraSettings> {
        vec![
            CameraSettings {
                delay_s: self.side_delay_s,
                exposure_s: self.side_exposure_s,
                ..CameraSettings::side()
            },
            CameraSettings {
                delay_s: self.rear_delay_s,
                exposure_s: self.rear_exposure_s,
                ..CameraSettings::rear()
            },
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_view_sees_the_laser_axis_foreshortened() {
        // The laser axis x lies 30° off the side camera's line of sight,
        // so a length along it appears × sin 30° = 0.5 wide in the image;
        // the rear camera looks along it and sees it as a point.
        let (u, v, _) = View::Side.axes();
        assert!((DVec3::X.dot(u).abs() - 0.5).abs() < 1e-12 && DVec3::X.dot(v).abs() < 1e-12);
        let (u, v, _) = View::Rear.axes();
        assert!(DVec3::X.dot(u).abs() < 1e-12 && DVec3::X.dot(v).abs() < 1e-12);
        // Both image axes are orthonormal.
        for view in [View::Side, View::Rear] {
            let (u, v, _) = view.axes();
            assert!(
                (u.length() - 1.0).abs() < 1e-12
                    && (v.length() - 1.0).abs() < 1e-12
                    && u.dot(v).abs() < 1e-12
            );
        }
        assert!(
            CameraSettings {
                delay_s: -1.0,
                ..CameraSettings::side()
            }
            .validate()
            .is_err()
        );
    }
}
