//! The target's side of a shot, shared by the one-process rig (`rig.rs`)
//! and the standalone target and cameras nodes (`nodes.rs`): run the
//! physics of a pulse, publish its results, its cameras' images and its
//! status.
//!
//! Every accepted shot's status goes `accepted` → `running` (progress every
//! 10 %) → `done` or `failed` (with the reason), each stamped at the pulse
//! (or, before the pulse, at the rig's time) and carrying the shot's id; a
//! topic trigger the laser refused is answered `refused` with
//! [`NO_SHOT`](crate::rig::shots::NO_SHOT).

use super::rig::TargetShot;
use super::wire::{Tapped, Wiring, publisher};
use crate::droplet::shot::{ShotResult, run_shot};
use crate::interface::convert::*;
use crate::interface::msgs::*;
use crate::rig::camera::CameraTimings;
use crate::rig::shots::Ending;
use crate::rig::target::shot_spec;
use anyhow::Result;

/// A status message of shot `shot_id`.
pub(crate) fn target_status(
    t_s: f64,
    shot_id: u64,
    state: &str,
    progress: f64,
    message: String,
) -> TargetStatus {
    TargetStatus {
        header: header(t_s, "target"),
        shot_id,
        state: state.into(),
        progress,
        message,
    }
}

/// The status that ends shot `shot_id`: `done` (progress 1) or `failed`
/// with the reason (a failure is also logged).
pub(crate) fn ending_status(t_s: f64, shot_id: u64, ending: &Ending) -> TargetStatus {
    match ending {
        Ending::Done => target_status(t_s, shot_id, "done", 1.0, String::new()),
        Ending::Failed(why) => {
            log::warn!("shot {shot_id} failed: {why}");
            target_status(t_s, shot_id, "failed", 0.0, why.clone())
        }
    }
}

/// The laser's `accepted` for shot `shot_id` at `energy_j`.
pub(crate) fn accepted_status(t_s: f64, shot_id: u64, energy_j: f64) -> TargetStatus {
    target_status(
        t_s,
        shot_id,
        "accepted",
        0.0,
        format!("energy_j {energy_j:e} J"),
    )
}

/// A topic trigger's refusal (it has no reply): [`NO_SHOT`], the energy
/// asked for and the reason; also logged.
///
/// [`NO_SHOT`]: crate::rig::shots::NO_SHOT
pub(crate) fn refused_trigger_status(t_s: f64, energy_j: f64, why: &str) -> TargetStatus {
    let message = format!("FireTrigger energy_j {energy_j:e} J refused: {why}");
    log::warn!("{message}");
    target_status(t_s, crate::rig::shots::NO_SHOT, "refused", 0.0, message)
}

/// Why an accepted shot could not be fired: the laser's settings changed
/// after it was accepted (`Laser::arm`'s error).
pub(crate) fn unfireable(e: impl std::fmt::Display) -> String {
    format!(
        "the laser could not fire it with its settings of now (changed since the trigger was accepted): {e}"
    )
}

/// Run the shot of `pulse` on `droplet`, reporting progress on `status`
/// every 10 %; the result, or why the shot failed (the caller ends it).
pub(crate) fn run_target(
    pulse: &crate::rig::laser::PulseEvent,
    droplet: &crate::rig::droplet_generator::DropletEvent,
    shot: &TargetShot,
    status: &Tapped<TargetStatus>,
    sink: Option<&mut crate::viz::RerunSink>,
) -> Result<ShotResult, String> {
    let t = pulse.time_s;
    status.publish(target_status(
        t,
        pulse.shot_id,
        "running",
        0.0,
        String::new(),
    ));
    let mut spec = crate::droplet::shot::ShotSpec {
        end_t_star: shot.end_t_star,
        strength_scale: shot.strength_scale,
        ..shot
            .heating_depth
            .apply(shot_spec(pulse, droplet, shot.fidelity))
    };
    if let Some((geometry, n)) = shot.planned
        && geometry == spec.symmetry
    {
        spec.particles_per_radius = Some(n);
    }
    let mut last = 0.0;
    let mut progress = |f: f64| {
        if f - last >= 0.1 {
            last = f;
            status.publish(target_status(t, pulse.shot_id, "running", f, String::new()));
        }
    };
    let result = match sink {
        Some(sink) => {
            sink.begin_shot(
                pulse.shot_id,
                pulse.energy_j,
                pulse.intensity_on_droplet_w_m2 * 1e-4,
                droplet.diameter_m,
            );
            run_shot(
                &spec,
                &mut crate::viz::WithProgress {
                    sink,
                    progress: &mut progress,
                },
            )
        }
        None => run_shot(&spec, &mut progress),
    };
    result.map_err(|e| format!("the simulation stopped: {e}"))
}

/// Publish a finished shot's results: shell velocities, the axial profile
/// and the final particles (its `done` follows from the caller).
pub(crate) fn publish_shot(
    shot_id: u64,
    t_pulse_s: f64,
    r: &ShotResult,
    shells: &Tapped<ShellVelocities>,
    profile: &Tapped<AxialProfile>,
    particles: &Tapped<PointCloud2>,
) {
    shells.publish(shells_msg(t_pulse_s, shot_id, r));
    if let Some(p) = profile_msg(t_pulse_s, shot_id, r) {
        profile.publish(p);
    }
    particles.publish(particles_msg(
        t_pulse_s + r.t_end_experiment_s,
        &r.final_state,
    ));
}

/// Each camera's shadowgraph of the shot's late-time droplet at its delay
/// (`render`), stamped at the pulse plus the delay, with its CameraInfo.
pub(crate) fn publish_images(
    cameras: &CameraPublishers,
    timings: &CameraTimings,
    t_pulse_s: f64,
    model: &crate::late_time::LateTimeModel,
) {
    for (cam, (image, info)) in timings.cameras().iter().zip(cameras) {
        match shadowgraph_frame(&shadowgraph_camera(cam), t_pulse_s, model) {
            Ok((img, ci)) => {
                image.publish(img);
                info.publish(ci);
            }
            Err(e) => log::warn!("camera {}: {e}", cam.name),
        }
    }
}

/// Each camera's image and camera-info publishers (side, then rear).
pub(crate) type CameraPublishers = Vec<(Tapped<Image>, Tapped<CameraInfo>)>;

/// Image and camera-info publishers of the side and rear cameras.
pub(crate) fn camera_publishers(
    wiring: &Wiring,
    node: &mut ros2_client::dds::Node,
    ns: &str,
) -> Result<CameraPublishers> {
    ["side", "rear"]
        .iter()
        .map(|name| {
            let ns_cam = format!("{ns}/camera/{name}");
            Ok((
                publisher(wiring, node, &ns_cam, "image_raw")?,
                publisher(wiring, node, &ns_cam, "camera_info")?,
            ))
        })
        .collect()
}
