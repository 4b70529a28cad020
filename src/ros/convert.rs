//! Instrument events ↔ ROS 2 messages. Both the one-process rig and the
//! standalone nodes publish through these, so a topic carries the same
//! fields whichever way the rig runs.

use super::msgs::*;
use super::wire::header;
use crate::rig::camera::CameraSettings;
use crate::rig::droplet_generator::DropletEvent;
use crate::rig::laser::{LaserSettings, PulseEvent, beam_profile};
use crate::rig::sequencer::{ScanShot, Sequencer, SettingStats};
use crate::shot::{Polarization, ShotResult};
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

/// `ShellVelocities` of a finished shot.
pub fn shells_msg(t_pulse_s: f64, shot_id: u64, r: &ShotResult) -> ShellVelocities {
    let walls = thinnest_walls_of(&r.cavitation, &r.spall);
    ShellVelocities {
        header: header(t_pulse_s, "droplet"),
        shot_id,
        front_transverse_m_s: r.front_transverse_m_s,
        rear_longitudinal_m_s: r.rear_longitudinal_m_s,
        converged: r.velocities_converged,
        cavitation: r.cavitation.present,
        spall: r.spall.detected,
        rear_cap_half_angle_rad: rear_cap_of(&r.spall),
        ring_mass_fraction: ring_fraction_of(&r.cavitation),
        rear_thinnest_wall_ratio: walls.rear,
        front_thinnest_wall_ratio: walls.front,
        front_azimuthal_contrast: match r.spec.polarization {
            Polarization::Linear { .. } => r.front_azimuthal.contrast,
            _ => 0.0,
        },
        rear_azimuthal_contrast: match r.spec.polarization {
            Polarization::Linear { .. } => r.rear_azimuthal.contrast,
            _ => 0.0,
        },
        e_field_angle_rad: match r.spec.polarization {
            Polarization::Linear { e_field_angle_deg } => e_field_angle_deg.to_radians(),
            _ => 0.0,
        },
    }
}

/// The rear cap that shapes the late-time rear shell (rad; 0 without
/// spall): the cap that drives it (the half-width of the rear layer's
/// speed excess, [`Spall::drive_half_angle_rad`]), else, with a rear no
/// faster than the front (where the cap does not change the shape), the
/// cracked cap.
///
/// [`Spall::drive_half_angle_rad`]: crate::physics::diagnostics::Spall::drive_half_angle_rad
pub fn rear_cap_of(s: &crate::physics::diagnostics::Spall) -> f64 {
    s.drive_half_angle_rad
        .or(s.cap_half_angle_rad)
        .filter(|_| s.detected)
        .unwrap_or(0.0)
}

/// The ring's mass fraction from the cavity's shape: semi-axes half its
/// axial extent and its transverse extent ([`ring_mass_fraction`]); 0
/// without cavitation.
///
/// [`ring_mass_fraction`]: crate::physics::equatorial_ring::ring_mass_fraction
pub fn ring_fraction_of(c: &crate::physics::diagnostics::Cavitation) -> f64 {
    match (c.zone_x_over_r, c.zone_transverse_over_r) {
        (Some((lo, hi)), Some(perp)) if c.present => {
            crate::physics::equatorial_ring::ring_mass_fraction(0.5 * (hi - lo), perp)
        }
        _ => 0.0,
    }
}

/// Each half's thinnest wall over the mean from the cavity's axial extent
/// and transverse extent ([`thinnest_walls`]); a uniform wall without
/// cavitation. The cavitated zone counts only the interior
/// (initial r < 0.85 R), so its rear end stops at the last lattice point
/// inside that; where the rear has spalled, the crack reaches on to the
/// spall depth (`Spall::depth_over_r`, read out to the surface), and the
/// rear wall is the spall layer: the zone's rear end is then 1 − depth
/// where that is further out.
///
/// [`thinnest_walls`]: crate::physics::shell_wall::thinnest_walls
pub fn thinnest_walls_of(
    c: &crate::physics::diagnostics::Cavitation,
    s: &crate::physics::diagnostics::Spall,
) -> crate::physics::shell_wall::HalfWalls {
    let crack_end = s.depth_over_r.filter(|_| s.detected).map(|d| 1.0 - d);
    match (c.zone_x_over_r, c.zone_transverse_over_r) {
        (Some((lo, hi)), Some(perp)) if c.present => {
            let hi = crack_end.map_or(hi, |x| hi.max(x));
            crate::physics::shell_wall::thinnest_walls(lo, hi, perp)
        }
        _ => crate::physics::shell_wall::HalfWalls::UNIFORM,
    }
}

/// `AxialProfile` of profile `p`, stamped `t_s`.
pub fn axial_profile_msg(
    t_s: f64,
    shot_id: u64,
    p: &crate::physics::diagnostics::AxialProfile,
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
    model: &crate::physics::late_time::LateTimeModel,
) -> Result<(Image, CameraInfo), crate::rig::RangeError> {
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

/// The late-time model of a shot: its droplet, shell velocities and
/// spalled rear cap, as [`late_time_from_shells`] builds it from the
/// shot's `ShellVelocities` (so the standalone cameras node agrees).
pub fn late_time_model(r: &ShotResult) -> crate::physics::late_time::LateTimeModel {
    late_time_from_shells(&shells_msg(0.0, 0, r), r.spec.droplet_diameter_m)
}

/// Whether `sv` can drive the late-time model: finite velocities
/// (|v| ≤ 1e4 m/s), a rear cap in [0, π/2] rad and a ring fraction in
/// [0, 1]; the error names the field and its range.
pub fn check_shells(sv: &ShellVelocities) -> Result<(), String> {
    let fields = [
        (
            "front_transverse_m_s",
            sv.front_transverse_m_s,
            -1e4,
            1e4,
            "m/s",
        ),
        (
            "rear_longitudinal_m_s",
            sv.rear_longitudinal_m_s,
            -1e4,
            1e4,
            "m/s",
        ),
        (
            "rear_cap_half_angle_rad",
            sv.rear_cap_half_angle_rad,
            0.0,
            std::f64::consts::FRAC_PI_2,
            "rad",
        ),
        ("ring_mass_fraction", sv.ring_mass_fraction, 0.0, 1.0, ""),
        (
            "rear_thinnest_wall_ratio",
            sv.rear_thinnest_wall_ratio,
            0.0,
            2.0,
            "",
        ),
        (
            "front_thinnest_wall_ratio",
            sv.front_thinnest_wall_ratio,
            0.0,
            2.0,
            "",
        ),
        (
            "front_azimuthal_contrast",
            sv.front_azimuthal_contrast,
            -1.0,
            1.0,
            "",
        ),
        (
            "rear_azimuthal_contrast",
            sv.rear_azimuthal_contrast,
            -1.0,
            1.0,
            "",
        ),
        (
            "e_field_angle_rad",
            sv.e_field_angle_rad,
            0.0,
            std::f64::consts::PI,
            "rad",
        ),
    ];
    for (name, v, lo, hi, unit) in fields {
        if !(v >= lo && v <= hi) {
            return Err(format!("{name} must be in [{lo}, {hi}] {unit} (got {v})"));
        }
    }
    Ok(())
}

/// The late-time model of a droplet of `diameter_m` from its
/// `ShellVelocities` (negative velocities count as 0; a cap angle of 0,
/// no spall, leaves the rear half an ellipsoid; a thinnest-wall ratio of
/// 0, not measured, is the mean wall).
pub fn late_time_from_shells(
    sv: &ShellVelocities,
    diameter_m: f64,
) -> crate::physics::late_time::LateTimeModel {
    use crate::physics::late_time::{LateTimeModel, LateTimeParams};
    let cap = (sv.spall && sv.rear_cap_half_angle_rad > 0.0).then_some(sv.rear_cap_half_angle_rad);
    LateTimeModel::new(
        LateTimeParams::tin(
            0.5 * diameter_m,
            sv.front_transverse_m_s.max(0.0),
            sv.rear_longitudinal_m_s.max(0.0),
        )
        .with_rear_cap(cap)
        .with_ring(sv.ring_mass_fraction)
        .with_thinnest_walls(crate::physics::shell_wall::HalfWalls {
            rear: measured_or_mean(sv.rear_thinnest_wall_ratio),
            front: measured_or_mean(sv.front_thinnest_wall_ratio),
        })
        .with_transverse_contrast(sv.front_azimuthal_contrast, sv.e_field_angle_rad)
        .with_rear_transverse_contrast(Some(sv.rear_azimuthal_contrast)),
    )
}

/// A thinnest-wall ratio from a message: 0 (not measured) is the mean, 1.
fn measured_or_mean(ratio: f64) -> f64 {
    if ratio > 0.0 { ratio } else { 1.0 }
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

    /// The cavity's extents reach the ring fraction (semi-axes: half the
    /// axial extent, the transverse extent), and the message carries the
    /// ring and the rear cap into the model the cameras render.
    #[test]
    fn the_cavity_and_the_spalled_cap_reach_the_late_time_model() {
        use crate::physics::diagnostics::Cavitation;
        use crate::physics::equatorial_ring::ring_mass_fraction;
        let cav = Cavitation {
            present: true,
            broken_pair_fraction: 0.03,
            zone_particles: 23,
            zone_x_over_r: Some((-0.7, 0.72)),
            zone_transverse_over_r: Some(0.36),
        };
        let f = ring_fraction_of(&cav);
        assert!(f > 0.0);
        assert_eq!(f, ring_mass_fraction(0.71, 0.36));
        assert_eq!(
            ring_fraction_of(&Cavitation {
                present: false,
                ..cav.clone()
            }),
            0.0
        );
        let sv = ShellVelocities {
            front_transverse_m_s: 100.0,
            rear_longitudinal_m_s: 200.0,
            spall: true,
            rear_cap_half_angle_rad: 0.5,
            ring_mass_fraction: f,
            ..ShellVelocities::default()
        };
        let m = late_time_from_shells(&sv, 49e-6);
        assert_eq!(m.params.rear_cap_half_angle_rad, Some(0.5));
        assert_eq!(m.params.ring_mass_fraction, f);
        assert!(m.ring().is_some());
        assert_eq!(check_shells(&sv), Ok(()));
        // The wall's thin pole: from the cavity (its rear end carried on to
        // a deeper-reaching spall crack), through the message, into the
        // model; 0 in the message (not measured) is a uniform wall.
        use crate::physics::diagnostics::Spall;
        use crate::physics::shell_wall::{HalfWalls, thinnest_walls};
        let spalled = |depth: f64| Spall {
            detected: true,
            depth_over_r: Some(depth),
            cap_half_angle_rad: Some(0.5),
            drive_half_angle_rad: None,
        };
        let no_spall = Spall {
            detected: false,
            ..spalled(0.1)
        };
        let q = thinnest_walls_of(&cav, &no_spall);
        assert_eq!(q, thinnest_walls(-0.7, 0.72, 0.36));
        assert!(q.rear > 0.01 && q.rear < 1.0, "{q:?}");
        let deeper = thinnest_walls_of(&cav, &spalled(0.1));
        assert_eq!(deeper, thinnest_walls(-0.7, 0.9, 0.36));
        assert!(deeper.rear < q.rear);
        // A crack short of the zone's end changes nothing.
        assert_eq!(thinnest_walls_of(&cav, &spalled(0.4)), q);
        assert_eq!(
            thinnest_walls_of(
                &Cavitation {
                    present: false,
                    ..cav.clone()
                },
                &spalled(0.1)
            ),
            HalfWalls::UNIFORM
        );
        let thin = ShellVelocities {
            rear_thinnest_wall_ratio: deeper.rear,
            front_thinnest_wall_ratio: deeper.front,
            ..sv.clone()
        };
        assert_eq!(
            late_time_from_shells(&thin, 49e-6).params.thinnest_walls,
            deeper
        );
        assert_eq!(m.params.thinnest_walls, HalfWalls::UNIFORM);
        let no_spall = late_time_from_shells(
            &ShellVelocities {
                spall: false,
                ..sv.clone()
            },
            49e-6,
        );
        assert_eq!(no_spall.params.rear_cap_half_angle_rad, None);
        // The polarisation contrast and angle reach the model.
        let polarised = ShellVelocities {
            front_azimuthal_contrast: 0.3,
            rear_azimuthal_contrast: -0.2,
            e_field_angle_rad: 1.0,
            ..sv.clone()
        };
        assert_eq!(check_shells(&polarised), Ok(()));
        let m = late_time_from_shells(&polarised, 49e-6);
        assert_eq!(
            (
                m.params.transverse_contrast,
                m.params.rear_transverse_contrast,
                m.params.e_field_angle_rad
            ),
            (0.3, Some(-0.2), 1.0)
        );
        // Out-of-range fields are refused by name, NaN included.
        for (bad, field) in [
            (
                ShellVelocities {
                    front_azimuthal_contrast: 1.5,
                    ..sv.clone()
                },
                "front_azimuthal_contrast",
            ),
            (
                ShellVelocities {
                    front_azimuthal_contrast: f64::NAN,
                    ..sv.clone()
                },
                "front_azimuthal_contrast",
            ),
            (
                ShellVelocities {
                    rear_azimuthal_contrast: -1.2,
                    ..sv.clone()
                },
                "rear_azimuthal_contrast",
            ),
            (
                ShellVelocities {
                    e_field_angle_rad: -0.5,
                    ..sv.clone()
                },
                "e_field_angle_rad",
            ),
            (
                ShellVelocities {
                    ring_mass_fraction: f64::NAN,
                    ..sv.clone()
                },
                "ring_mass_fraction",
            ),
            (
                ShellVelocities {
                    ring_mass_fraction: 1.5,
                    ..sv.clone()
                },
                "ring_mass_fraction",
            ),
            (
                ShellVelocities {
                    rear_cap_half_angle_rad: -0.1,
                    ..sv.clone()
                },
                "rear_cap_half_angle_rad",
            ),
            (
                ShellVelocities {
                    rear_thinnest_wall_ratio: 2.5,
                    ..sv.clone()
                },
                "rear_thinnest_wall_ratio",
            ),
            (
                ShellVelocities {
                    front_thinnest_wall_ratio: -0.1,
                    ..sv.clone()
                },
                "front_thinnest_wall_ratio",
            ),
            (
                ShellVelocities {
                    front_transverse_m_s: f64::INFINITY,
                    ..sv.clone()
                },
                "front_transverse_m_s",
            ),
        ] {
            let e = check_shells(&bad).unwrap_err();
            assert!(e.starts_with(field), "{e}");
        }
    }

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
        use crate::physics::late_time::{LateTimeModel, LateTimeParams};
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
        let w = model.params.omega();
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
