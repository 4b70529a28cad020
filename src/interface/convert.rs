//! Instrument events ↔ ROS 2 messages. Both the one-process rig and the
//! standalone nodes publish through these, so a topic carries the same
//! fields whichever way the rig runs.

use super::msgs::header;
use super::msgs::*;
use crate::droplet::shot::{Polarization, ShotResult};
use crate::late_time::ShellState;
use crate::rig::camera::CameraSettings;
use crate::rig::droplet_generator::DropletEvent;
use crate::rig::laser::{LaserSettings, PulseEvent, beam_profile};
use crate::rig::sequencer::{ScanShot, Sequencer, SettingStats};
use glam::DVec3;

/// `Droplet` for a droplet at the focus, stamped at its arrival.
pub fn droplet_msg(d: &DropletEvent) -> Droplet {
    Droplet {
        header: header(d.arrival_time_s, "focus"),
        droplet_id: d.droplet_id,
        diameter_m: d.diameter_m,
        velocity_m_s: d.velocity_m_s,
        offset_x_m: d.offset_m.0,
        offset_y_m: d.offset_m.1,
    }
}

/// The droplet a `Droplet` message describes.
pub fn droplet_event(m: &Droplet) -> DropletEvent {
    DropletEvent {
        droplet_id: m.droplet_id,
        arrival_time_s: m.header.stamp.as_secs_f64(),
        diameter_m: m.diameter_m,
        velocity_m_s: m.velocity_m_s,
        offset_m: (m.offset_x_m, m.offset_y_m),
    }
}

/// `LaserPulse` for a pulse fired with laser settings `s`.
pub fn pulse_msg(p: &PulseEvent, s: &LaserSettings) -> LaserPulse {
    LaserPulse {
        header: header(p.time_s, "focus"),
        shot_id: p.shot_id,
        droplet_id: p.droplet_id,
        energy_j: p.energy_j,
        wavelength_m: s.wavelength_m,
        duration_s: s.duration_s,
        focal_diameter_m: s.focal_diameter_m,
        intensity_w_m2: p.intensity_w_m2,
        fluence_on_droplet_j_m2: p.fluence_on_droplet_j_m2,
        pointing_offset_m: p.pointing_offset_m,
        polarization: match p.polarization {
            Polarization::Ignored => LaserPulse::POLARIZATION_IGNORED,
            Polarization::Linear { .. } => LaserPulse::POLARIZATION_LINEAR,
            Polarization::Circular => LaserPulse::POLARIZATION_CIRCULAR,
        },
        e_field_angle_rad: p.polarization.frame_rotation_rad(),
    }
}

/// The polarisation a `LaserPulse` names; an unknown code or an angle
/// outside [0, π) is refused by field.
pub fn pulse_polarization(m: &LaserPulse) -> Result<Polarization, String> {
    match m.polarization {
        LaserPulse::POLARIZATION_IGNORED => Ok(Polarization::Ignored),
        LaserPulse::POLARIZATION_CIRCULAR => Ok(Polarization::Circular),
        LaserPulse::POLARIZATION_LINEAR => {
            let a = m.e_field_angle_rad;
            if (0.0..std::f64::consts::PI).contains(&a) {
                Ok(Polarization::Linear {
                    e_field_angle_deg: a.to_degrees(),
                })
            } else {
                Err(format!(
                    "e_field_angle_rad must be in [0, pi) rad (got {a})"
                ))
            }
        }
        c => Err(format!(
            "polarization must be 0 (IGNORED), 1 (LINEAR) or 2 (CIRCULAR) (got {c})"
        )),
    }
}

/// The pulse a `LaserPulse` describes; the intensity on the droplet is
/// I_L times the Gaussian focus at the recorded offset, as the laser
/// computed it. A bad polarisation is refused ([`pulse_polarization`]).
pub fn pulse_event(m: &LaserPulse) -> Result<PulseEvent, String> {
    Ok(PulseEvent {
        shot_id: m.shot_id,
        droplet_id: m.droplet_id,
        time_s: m.header.stamp.as_secs_f64(),
        energy_j: m.energy_j,
        intensity_w_m2: m.intensity_w_m2,
        fluence_on_droplet_j_m2: m.fluence_on_droplet_j_m2,
        pointing_offset_m: m.pointing_offset_m,
        intensity_on_droplet_w_m2: m.intensity_w_m2
            * beam_profile(m.pointing_offset_m, m.focal_diameter_m),
        polarization: pulse_polarization(m)?,
    })
}

/// `ShellVelocities` of a finished shot ([`ShellState::of_shot`]), with
/// the geometry it ran in.
pub fn shells_msg(t_pulse_s: f64, shot_id: u64, r: &ShotResult) -> ShellVelocities {
    shells_msg_of(
        t_pulse_s,
        shot_id,
        &ShellState::of_shot(r),
        crate::choice::Choice::name(r.spec.symmetry),
    )
}

/// The `ShellVelocities` message of a shell state from a shot that ran in
/// `geometry` (`axisymmetric`, `quarter` or `full`).
pub fn shells_msg_of(
    t_pulse_s: f64,
    shot_id: u64,
    s: &ShellState,
    geometry: &str,
) -> ShellVelocities {
    ShellVelocities {
        header: header(t_pulse_s, "droplet"),
        shot_id,
        front_transverse_m_s: s.front_transverse_m_s,
        rear_longitudinal_m_s: s.rear_longitudinal_m_s,
        converged: s.converged,
        cavitation: s.cavitation,
        spall: s.spall,
        rear_cap_half_angle_rad: s.rear_cap_half_angle_rad,
        ring_mass_fraction: s.ring_mass_fraction,
        rear_thinnest_wall_ratio: s.rear_thinnest_wall_ratio,
        front_thinnest_wall_ratio: s.front_thinnest_wall_ratio,
        front_azimuthal_contrast: s.front_azimuthal_contrast,
        rear_azimuthal_contrast: s.rear_azimuthal_contrast,
        e_field_angle_rad: s.e_field_angle_rad,
        geometry: geometry.into(),
    }
}

/// `AxialProfile` of profile `p`, stamped `t_s`.
pub fn axial_profile_msg(
    t_s: f64,
    shot_id: u64,
    p: &crate::droplet::diagnostics::AxialProfile,
) -> AxialProfile {
    AxialProfile {
        header: header(t_s, "droplet"),
        shot_id,
        t_star: p.t_star,
        x_over_r: p.x_over_r.clone(),
        pressure_pa: p.pressure_pa.clone(),
        velocity_m_s: p.velocity_m_s.clone(),
        density_kg_m3: p.density_kg_m3.clone(),
    }
}

/// `AxialProfile` at the shot's last profile time, if any.
pub fn profile_msg(t_pulse_s: f64, shot_id: u64, r: &ShotResult) -> Option<AxialProfile> {
    r.profiles
        .last()
        .map(|p| axial_profile_msg(t_pulse_s, shot_id, p))
}

/// PointField datatype FLOAT32.
const FLOAT32: u8 = 7;
const POINT_FIELDS: [&str; 4] = ["x", "y", "z", "radius"];

/// The droplet's particles (centre at the origin, laser along +x) as a
/// `PointCloud2` of float32 x, y, z, radius (m), stamped `t_s`.
pub fn particles_msg(t_s: f64, particles: &[(DVec3, f64)]) -> PointCloud2 {
    let mut data = Vec::with_capacity(16 * particles.len());
    for (x, r) in particles {
        for v in [x.x, x.y, x.z, *r] {
            data.extend_from_slice(&(v as f32).to_le_bytes());
        }
    }
    PointCloud2 {
        header: header(t_s, "droplet"),
        height: 1,
        width: particles.len() as u32,
        fields: POINT_FIELDS
            .iter()
            .enumerate()
            .map(|(k, n)| PointField {
                name: (*n).into(),
                offset: 4 * k as u32,
                datatype: FLOAT32,
                count: 1,
            })
            .collect(),
        is_bigendian: false,
        point_step: 16,
        row_step: 16 * particles.len() as u32,
        data,
        is_dense: true,
    }
}

/// The particles of a cloud written by [`particles_msg`]; any other layout
/// is refused with what was expected.
pub fn particles_from_msg(m: &PointCloud2) -> Result<Vec<(DVec3, f64)>, String> {
    let layout_ok = !m.is_bigendian
        && m.point_step == 16
        && m.fields.len() == 4
        && m.fields
            .iter()
            .zip(POINT_FIELDS)
            .enumerate()
            .all(|(k, (f, n))| {
                f.name == n && f.offset == 4 * k as u32 && f.datatype == FLOAT32 && f.count == 1
            });
    let n = m.width as usize * m.height as usize;
    if !layout_ok || m.data.len() != 16 * n {
        return Err(format!(
            "PointCloud2 must hold little-endian float32 x, y, z, radius at offsets 0, 4, 8, 12 \
             (point_step 16, data 16 bytes per point); got fields {:?}, point_step {}, {} bytes for {n} points",
            m.fields.iter().map(|f| f.name.as_str()).collect::<Vec<_>>(),
            m.point_step,
            m.data.len()
        ));
    }
    Ok(m.data
        .chunks_exact(16)
        .map(|c| {
            let f = |k: usize| f32::from_le_bytes(c[4 * k..4 * k + 4].try_into().unwrap()) as f64;
            (DVec3::new(f(0), f(1), f(2)), f(3))
        })
        .collect())
}

/// The `CameraInfo` of camera `cam` (pinhole intrinsics, no
/// distortion), stamped `stamp_s` in frame `frame_id`.
pub fn camera_info(cam: &CameraSettings, stamp_s: f64, frame_id: &str) -> CameraInfo {
    let k = cam.intrinsics();
    CameraInfo {
        header: header(stamp_s, frame_id),
        height: cam.height,
        width: cam.width,
        distortion_model: "plumb_bob".into(),
        d: vec![0.0; 5],
        k,
        r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        p: [
            k[0], 0.0, k[2], 0.0, 0.0, k[4], k[5], 0.0, 0.0, 0.0, 1.0, 0.0,
        ],
        binning_x: 0,
        binning_y: 0,
        roi: RegionOfInterest::default(),
    }
}

/// The shadowgraph camera of the rig's camera `cam` (its view, delay and
/// exposure; the shadowgraph optics' defaults otherwise).
pub fn shadowgraph_camera(cam: &CameraSettings) -> crate::render::ShadowgraphCamera {
    use crate::rig::camera::View;
    let base = match cam.view {
        View::Side => crate::render::ShadowgraphCamera::side(cam.delay_s),
        View::Rear => crate::render::ShadowgraphCamera::rear(cam.delay_s),
    };
    crate::render::ShadowgraphCamera {
        name: cam.name.clone(),
        exposure_s: cam.exposure_s,
        ..base
    }
}

/// A shadowgraph `Image` of the late-time droplet `model` seen by `cam`
/// at its delay, with its `CameraInfo`, stamped at the pulse plus the delay.
pub fn shadowgraph_frame(
    cam: &crate::render::ShadowgraphCamera,
    t_pulse_s: f64,
    model: &crate::late_time::LateTimeModel,
) -> Result<(Image, CameraInfo), crate::field_error::FieldError> {
    let f = crate::render::render(cam, model)?;
    let stamp = t_pulse_s + cam.delay_s;
    let frame_id = format!("{}_shadowgraph", cam.name);
    let pinhole = CameraSettings {
        name: cam.name.clone(),
        view: cam.view,
        delay_s: cam.delay_s,
        exposure_s: cam.exposure_s,
        pixel_m: cam.object_pixel_m(),
        width: cam.width,
        height: cam.height,
    };
    let info = camera_info(&pinhole, stamp, &frame_id);
    let bytes_per_px = u32::from(f.bit_depth / 8);
    let image = Image {
        header: header(stamp, &frame_id),
        height: f.height,
        width: f.width,
        encoding: f.encoding().into(),
        is_bigendian: 0,
        step: f.width * bytes_per_px,
        data: f.data,
    };
    Ok((image, info))
}

/// The physics state a `ShellVelocities` message carries (the fields
/// past its header and shot id, one to one).
pub fn shell_state(sv: &ShellVelocities) -> ShellState {
    ShellState {
        front_transverse_m_s: sv.front_transverse_m_s,
        rear_longitudinal_m_s: sv.rear_longitudinal_m_s,
        converged: sv.converged,
        cavitation: sv.cavitation,
        spall: sv.spall,
        rear_cap_half_angle_rad: sv.rear_cap_half_angle_rad,
        ring_mass_fraction: sv.ring_mass_fraction,
        rear_thinnest_wall_ratio: sv.rear_thinnest_wall_ratio,
        front_thinnest_wall_ratio: sv.front_thinnest_wall_ratio,
        front_azimuthal_contrast: sv.front_azimuthal_contrast,
        rear_azimuthal_contrast: sv.rear_azimuthal_contrast,
        e_field_angle_rad: sv.e_field_angle_rad,
    }
}

/// Whether `sv` can drive the late-time model ([`ShellState::check`]);
/// the error names the field and its range.
pub fn check_shells(sv: &ShellVelocities) -> Result<(), crate::field_error::FieldError> {
    use crate::choice::Choice;
    use crate::droplet::setup::Symmetry;
    let names: Vec<&str> = Symmetry::ALL.iter().map(|s| s.name()).collect();
    if !sv.geometry.is_empty() && !names.contains(&sv.geometry.as_str()) {
        return Err(crate::field_error::FieldError::new(
            "geometry",
            format!(
                "must be one of {} or empty (got {:?})",
                names.join(", "),
                sv.geometry
            ),
        ));
    }
    shell_state(sv).check()
}

/// `SettingStatistics` of one scan setting.
pub fn statistics_msg(t_s: f64, st: &SettingStats) -> SettingStatistics {
    SettingStatistics {
        header: header(t_s, "sequencer"),
        energy_j: st.energy_j,
        delay_s: st.delay_s,
        samples: st.front.count(),
        front_transverse_mean_m_s: st.front.mean(),
        front_transverse_std_m_s: st.front.std(),
        rear_longitudinal_mean_m_s: st.rear.mean(),
        rear_longitudinal_std_m_s: st.rear.std(),
    }
}

/// Record a scan shot's velocities; the setting's statistics once all its
/// repetitions are in.
pub fn record_scan_shot(
    seq: &mut Sequencer,
    shot: &ScanShot,
    front_m_s: f64,
    rear_m_s: f64,
) -> Option<SettingStats> {
    let st = seq.record(shot, front_m_s, rear_m_s);
    (st.front.count() == seq.plan().repetitions).then_some(st)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pulse_and_droplet_survive_the_round_trip() {
        let s = LaserSettings::default();
        let p = PulseEvent {
            shot_id: 4,
            droplet_id: 9,
            time_s: 0.5,
            energy_j: 1e-3,
            intensity_w_m2: 4e17,
            fluence_on_droplet_j_m2: 2.0e4,
            // Half the FWHM off axis: half the peak intensity.
            pointing_offset_m: 30e-6,
            intensity_on_droplet_w_m2: 2e17,
            polarization: Polarization::Linear {
                e_field_angle_deg: 30.0,
            },
        };
        let back = pulse_event(&pulse_msg(&p, &s)).unwrap();
        assert_eq!(
            pulse_msg(&p, &s).polarization,
            LaserPulse::POLARIZATION_LINEAR
        );
        match back.polarization {
            Polarization::Linear { e_field_angle_deg } => {
                assert!((e_field_angle_deg - 30.0).abs() < 1e-12)
            }
            other => panic!("{other:?}"),
        }
        // Unknown codes and angles outside [0, π) are refused by name.
        for (code, angle, field) in [
            (3u8, 0.0, "polarization"),
            (LaserPulse::POLARIZATION_LINEAR, 4.0, "e_field_angle_rad"),
            (
                LaserPulse::POLARIZATION_LINEAR,
                f64::NAN,
                "e_field_angle_rad",
            ),
        ] {
            let bad = LaserPulse {
                polarization: code,
                e_field_angle_rad: angle,
                ..pulse_msg(&p, &s)
            };
            let e = pulse_event(&bad).unwrap_err();
            assert!(e.starts_with(field), "{e}");
        }
        assert_eq!(back.shot_id, 4);
        assert!((back.intensity_on_droplet_w_m2 / p.intensity_on_droplet_w_m2 - 1.0).abs() < 1e-12);
        assert!((back.time_s - 0.5).abs() < 1e-9);
        assert_eq!(s.focal_diameter_m, 60e-6);
        let d = DropletEvent {
            droplet_id: 9,
            arrival_time_s: 1.25,
            diameter_m: 48e-6,
            velocity_m_s: 10.1,
            offset_m: (1e-6, -2e-6),
        };
        let back = droplet_event(&droplet_msg(&d));
        assert_eq!((back.droplet_id, back.offset_m), (9, (1e-6, -2e-6)));
        assert!((back.arrival_time_s - 1.25).abs() < 1e-9);
    }

    /// A `ShellVelocities` names the geometry its shot ran in; a name the
    /// rig does not know is refused by field, an empty one (a peer that
    /// does not say) is accepted.
    #[test]
    fn the_geometry_of_a_shell_message_is_a_known_name() {
        let mut sv = ShellVelocities {
            geometry: "axisymmetric".into(),
            ..ShellVelocities::default()
        };
        assert!(check_shells(&sv).is_ok());
        sv.geometry = String::new();
        assert!(check_shells(&sv).is_ok());
        sv.geometry = "half".into();
        let e = check_shells(&sv).unwrap_err();
        assert_eq!(e.field, "geometry");
        assert!(e.to_string().contains("axisymmetric, quarter, full"), "{e}");
    }

    #[test]
    fn particles_round_trip_and_bad_clouds_are_refused() {
        let pts = vec![(DVec3::new(1e-6, -2e-6, 3e-6), 0.5e-6), (DVec3::ZERO, 1e-6)];
        let m = particles_msg(1e-7, &pts);
        let back = particles_from_msg(&m).unwrap();
        assert_eq!(back.len(), 2);
        assert!((back[0].0 - pts[0].0).length() < 1e-12 && (back[0].1 - 0.5e-6).abs() < 1e-13);
        let mut bad = m.clone();
        bad.data.pop();
        assert!(
            particles_from_msg(&bad)
                .unwrap_err()
                .contains("16 bytes per point")
        );
        let mut bad = m;
        bad.fields[3].name = "intensity".into();
        assert!(particles_from_msg(&bad).unwrap_err().contains("radius"));
    }

    #[test]
    fn a_shadowgraph_frame_is_a_stamped_mono_image_with_its_intrinsics() {
        use crate::late_time::{LateTimeModel, LateTimeParams};
        let model = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 30.0, 60.0));
        let cam = shadowgraph_camera(&CameraSettings {
            delay_s: 2e-6,
            ..CameraSettings::rear()
        });
        let (img, info) = shadowgraph_frame(&cam, 0.5, &model).unwrap();
        assert_eq!(
            (img.encoding.as_str(), img.width, img.step),
            ("mono8", 512, 512)
        );
        assert_eq!(img.data.len(), 512 * 512);
        assert_eq!(img.header.frame_id, "rear_shadowgraph");
        assert_eq!(info.header, img.header);
        assert!((img.header.stamp.as_secs_f64() - 0.500002).abs() < 1e-9);
        assert!(
            (info.k[0] - 1.0 / 0.5e-6).abs() < 1e-3,
            "fx = 1 / object pixel"
        );
        let dark = img.data.iter().filter(|p| **p < 128).count() as f64 / (512.0 * 512.0);
        // The rear view of a 30 m/s shell at 2 µs: a disc of radius
        // b = R0 cos ωt + (v0/ω) sin ωt ≈ 78.7 µm on the 256 µm field.
        let w = model.params().omega();
        let b = 24.5e-6 * (w * 2e-6).cos() + 30.0 / w * (w * 2e-6).sin();
        let expected = std::f64::consts::PI * b * b / (256e-6 * 256e-6);
        assert!((dark - expected).abs() < 0.01, "{dark} vs {expected}");
        let mut bad = cam.clone();
        bad.exposure_s = -1.0;
        assert_eq!(
            shadowgraph_frame(&bad, 0.0, &model).unwrap_err().field,
            "exposure_s"
        );
    }
}
