//! An MCAP recording of the rig into Rerun (`replay --to-rerun`): each
//! recorded message becomes the entity the live sink would log, on the
//! `sim_time` timeline (log time since the recording's first message) and
//! the `shot` timeline (the messages' shot numbers).

use super::sink::RerunSink;
use crate::interface::cdr::decode_cdr;
use crate::interface::convert::particles_from_msg;
use crate::interface::msgs::*;
use crate::record::RecordedMessage;
use std::collections::BTreeMap;

/// What a conversion logged and skipped.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct ConversionReport {
    /// Messages logged, by entity path.
    pub logged: BTreeMap<String, u64>,
    /// Messages skipped, by topic, with the reason.
    pub skipped: BTreeMap<String, String>,
}

/// The camera name of `<ns>/camera/<name>/image_raw`.
fn camera_of(topic: &str) -> Option<&str> {
    let rest = topic.strip_suffix("/image_raw")?;
    let (_, name) = rest.rsplit_once("/camera/")?;
    Some(name)
}

/// Log every message of `messages` (in log-time order) to `sink`.
pub fn log_recording(sink: &mut RerunSink, messages: &[RecordedMessage]) -> ConversionReport {
    let mut report = ConversionReport::default();
    let t0 = messages.iter().map(|m| m.log_time_ns).min().unwrap_or(0);
    let mut sorted: Vec<&RecordedMessage> = messages.iter().collect();
    sorted.sort_by_key(|m| m.log_time_ns);
    for m in sorted {
        sink.set_time((m.log_time_ns - t0) as f64 * 1e-9, None);
        match log_one(sink, m) {
            Ok(Some(entity)) => *report.logged.entry(entity).or_default() += 1,
            Ok(None) => {}
            Err(why) => {
                report.skipped.entry(m.topic.clone()).or_insert(why);
            }
        }
    }
    report
}

/// Log one message; the entity it went to, None if it has no view.
fn log_one(sink: &mut RerunSink, m: &RecordedMessage) -> Result<Option<String>, String> {
    let rec = sink.stream().clone();
    let log = |path: &str, a: &dyn rerun::AsComponents| -> Result<Option<String>, String> {
        rec.log(path, a).map_err(|e| e.to_string())?;
        Ok(Some(path.to_string()))
    };
    match m.type_name.as_str() {
        t if t == LaserPulse::TYPE_NAME => {
            let p: LaserPulse = decode_cdr(&m.data)?;
            sink.set_shot(p.shot_id);
            log("rig/laser/energy_j", &rerun::Scalars::single(p.energy_j))?;
            log(
                "rig/laser/intensity_w_cm2",
                &rerun::Scalars::single(p.intensity_w_m2 * 1e-4),
            )?;
            log(
                "rig/events",
                &rerun::TextLog::new(format!(
                    "shot {}: pulse {:.3} mJ on droplet {}, I_L = {:.3e} W/cm^2",
                    p.shot_id,
                    p.energy_j * 1e3,
                    p.droplet_id,
                    p.intensity_w_m2 * 1e-4
                )),
            )
        }
        t if t == ShellVelocities::TYPE_NAME => {
            let s: ShellVelocities = decode_cdr(&m.data)?;
            sink.set_shot(s.shot_id);
            log(
                "shells/rear_longitudinal_m_s",
                &rerun::Scalars::single(s.rear_longitudinal_m_s),
            )?;
            log(
                "shells/front_transverse_m_s",
                &rerun::Scalars::single(s.front_transverse_m_s),
            )
        }
        t if t == AxialProfile::TYPE_NAME => {
            let a: AxialProfile = decode_cdr(&m.data)?;
            super::sink::log_profiles(
                &rec,
                &a.x_over_r,
                &a.pressure_pa,
                &a.velocity_m_s,
                &a.density_kg_m3,
            );
            Ok(Some("profiles/pressure_gpa".into()))
        }
        t if t == Image::TYPE_NAME => {
            let i: Image = decode_cdr(&m.data)?;
            if i.encoding != "mono8" || i.data.len() != (i.width * i.height) as usize {
                return Err(format!(
                    "image encoding {} ({} bytes) is not mono8",
                    i.encoding,
                    i.data.len()
                ));
            }
            let name = camera_of(&m.topic).unwrap_or("other");
            log(
                &format!("camera/{name}/image"),
                &rerun::Image::from_l8(i.data, [i.width, i.height]),
            )
        }
        t if t == PointCloud2::TYPE_NAME => {
            let c: PointCloud2 = decode_cdr(&m.data)?;
            let pts = particles_from_msg(&c)?;
            let pos: Vec<[f32; 3]> = pts
                .iter()
                .map(|(x, _)| [(x.x * 1e6) as f32, (x.y * 1e6) as f32, (x.z * 1e6) as f32])
                .collect();
            let rad: Vec<f32> = pts.iter().map(|(_, r)| (r * 1e6) as f32).collect();
            log(
                "droplet/particles",
                &rerun::Points3D::new(pos)
                    .with_radii(rad)
                    .with_colors([rerun::Color::from_rgb(170, 170, 170)]),
            )
        }
        t if t == TargetStatus::TYPE_NAME => {
            let s: TargetStatus = decode_cdr(&m.data)?;
            if s.state == "running" {
                return Ok(None);
            }
            log(
                "rig/events",
                &rerun::TextLog::new(format!("shot {}: {} {}", s.shot_id, s.state, s.message)),
            )
        }
        t if t == FireTrigger::TYPE_NAME => {
            let f: FireTrigger = decode_cdr(&m.data)?;
            log(
                "rig/events",
                &rerun::TextLog::new(format!("trigger: {:.3} mJ", f.energy_j * 1e3)),
            )
        }
        t if t == SettingStatistics::TYPE_NAME => {
            let s: SettingStatistics = decode_cdr(&m.data)?;
            log(
                "sequencer/front_transverse_mean_m_s",
                &rerun::Scalars::single(s.front_transverse_mean_m_s),
            )?;
            log(
                "sequencer/rear_longitudinal_mean_m_s",
                &rerun::Scalars::single(s.rear_longitudinal_mean_m_s),
            )
        }
        t if t == Clock::TYPE_NAME || t == CameraInfo::TYPE_NAME || t == Droplet::TYPE_NAME => {
            Ok(None)
        }
        other => Err(format!("type {other} has no Rerun view")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_names_come_from_the_topic() {
        assert_eq!(camera_of("/rig/camera/side/image_raw"), Some("side"));
        assert_eq!(camera_of("/lab/x/camera/rear/image_raw"), Some("rear"));
        assert_eq!(camera_of("/rig/camera/side/camera_info"), None);
    }
}
