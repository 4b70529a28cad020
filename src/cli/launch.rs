//! `droplet-rig launch`: the rig on ROS 2 in one process.

use anyhow::Result;
use droplet_rig::ros::rig::{RigOptions, run as run_rig};
use droplet_rig::shot::Fidelity;
use ros2_client::dds::ServiceMapping;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Start the rig; stop on SIGINT/SIGTERM or after `duration_s`.
pub fn run(
    domain_id: Option<u16>,
    mapping: &str,
    fidelity: Fidelity,
    end_t_star: f64,
    duration_s: Option<f64>,
    all_networks: bool,
) -> Result<()> {
    let mut opts = RigOptions {
        fidelity,
        end_t_star,
        loopback_only: !all_networks,
        ..RigOptions::default()
    };
    if let Some(d) = domain_id {
        opts.domain_id = d;
    }
    opts.service_mapping = if mapping == "cyclone" {
        ServiceMapping::Cyclone
    } else {
        ServiceMapping::Enhanced
    };
    let stop = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register(sig, stop.clone())?;
    }
    if let Some(d) = duration_s {
        let s = stop.clone();
        std::thread::spawn(move || {
            std::thread::sleep(std::time::Duration::from_secs_f64(d));
            s.store(true, Ordering::Relaxed);
        });
    }
    eprintln!(
        "droplet-rig: rig up on DDS domain {} ({}), service mapping {mapping}",
        opts.domain_id,
        if opts.loopback_only {
            "loopback only"
        } else {
            "all networks"
        }
    );
    run_rig(opts, stop)
}
