//! A virtual shot (`droplet-rig shot`, no ROS) as a recording: the
//! messages the rig would publish for it, on the rig's topics, with
//! header stamps and log times on the experiment's clock (pulse at
//! `t0_ns`, then the real droplet's time: t = t* · t_end / t*_end).

use super::{RecordError, Recorder};
use crate::droplet::shot::ShotResult;
use crate::interface::convert::*;
use crate::interface::msgs::header;
use crate::interface::msgs::{ShellVelocities, TargetStatus};
use crate::late_time::LateTimeModel;

/// The recorded shot's id: shot 1 of run 0 (`rig::shots`; 0 means no shot).
pub const SHOT_ID: u64 = 1;
use crate::rig::camera::CameraSettings;
use crate::rig::laser::{LaserSettings, PulseEvent, peak_fluence_j_m2};

/// Record shot `r` under namespace `ns`, the pulse at `t0_ns` (ns since the
/// epoch), with the shadowgraphs of `cameras`: the late-time droplet
/// ([`late_time_model`](crate::late_time::late_time_model)) rendered at each camera's delay and stamped at
/// the pulse plus the delay, as the rig's camera node publishes them.
pub fn record_shot(
    rec: &mut Recorder,
    ns: &str,
    r: &ShotResult,
    model: &LateTimeModel,
    t0_ns: u64,
    cameras: &[CameraSettings],
) -> Result<(), RecordError> {
    let laser = LaserSettings::default();
    let at = |t_s: f64| t0_ns + (t_s * 1e9).round() as u64;
    let t_per_star = r.t_end_experiment_s / r.spec.end_t_star;
    let pulse = PulseEvent {
        shot_id: SHOT_ID,
        droplet_id: 0,
        time_s: 0.0,
        energy_j: r.energy_j,
        intensity_w_m2: r.intensity_w_cm2 * 1e4,
        fluence_on_droplet_j_m2: peak_fluence_j_m2(r.energy_j, laser.focal_diameter_m),
        pointing_offset_m: 0.0,
        intensity_on_droplet_w_m2: r.intensity_w_cm2 * 1e4,
        polarization: r.spec.polarization,
    };
    rec.record(
        &format!("{ns}/laser/pulse"),
        &pulse_msg(&pulse, &laser),
        at(0.0),
    )?;
    for p in &r.profiles {
        let t = p.t_star * t_per_star;
        rec.record(
            &format!("{ns}/target/axial_profile"),
            &axial_profile_msg(t, SHOT_ID, p),
            at(t),
        )?;
    }
    for h in &r.shell_history {
        let t = h.t_star * t_per_star;
        let m = ShellVelocities {
            front_transverse_m_s: h.front_transverse_m_s,
            rear_longitudinal_m_s: h.rear_longitudinal_m_s,
            converged: false,
            ..shells_msg(t, SHOT_ID, r)
        };
        rec.record(&format!("{ns}/target/shells"), &m, at(t))?;
    }
    let t_end = r.t_end_experiment_s;
    // The final ShellVelocities carry the shot's result (as `shot.json`).
    rec.record(
        &format!("{ns}/target/shells"),
        &shells_msg(t_end, SHOT_ID, r),
        at(t_end),
    )?;
    rec.record(
        &format!("{ns}/target/particles"),
        &particles_msg(t_end, &r.final_state),
        at(t_end),
    )?;
    for cam in cameras {
        let t = cam.delay_s;
        let (image, info) = shadowgraph_frame(&shadowgraph_camera(cam), 0.0, model)
            .map_err(|e| RecordError::Input(format!("camera {}: {e}", cam.name)))?;
        rec.record(
            &format!("{ns}/camera/{}/image_raw", cam.name),
            &image,
            at(t),
        )?;
        rec.record(
            &format!("{ns}/camera/{}/camera_info", cam.name),
            &info,
            at(t),
        )?;
    }
    let done = TargetStatus {
        header: header(t_end, "target"),
        shot_id: SHOT_ID,
        state: "done".into(),
        progress: 1.0,
        message: String::new(),
    };
    rec.record(&format!("{ns}/target/status"), &done, at(t_end))
}
