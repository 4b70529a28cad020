//! `droplet-rig launch [FILE]`: the rig on ROS 2 in one process.

use anyhow::{Context, Result};
use droplet_rig::ros::launch_config::LaunchConfig;
use droplet_rig::ros::rig::{RigOptions, run as run_rig};
use droplet_rig::shot::Fidelity;
use ros2_client::dds::ServiceMapping;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Overrides given on the command line.
pub struct LaunchArgs<'a> {
    pub file: Option<&'a Path>,
    pub domain_id: Option<u16>,
    pub service_mapping: Option<&'a str>,
    pub fidelity: Option<Fidelity>,
    pub end_t_star: Option<f64>,
    pub duration_s: Option<f64>,
    pub all_networks: bool,
}

/// Start the rig; stop on SIGINT/SIGTERM or after `duration_s`.
pub fn run(a: LaunchArgs) -> Result<()> {
    let mut opts = match a.file {
        Some(f) => {
            let text =
                std::fs::read_to_string(f).with_context(|| format!("reading {}", f.display()))?;
            RigOptions::from_launch(&LaunchConfig::from_yaml(&text).map_err(anyhow::Error::msg)?)
        }
        None => RigOptions::default(),
    };
    if let Some(d) = a.domain_id {
        opts.domain_id = d;
    }
    if let Some(m) = a.service_mapping {
        opts.service_mapping = if m == "cyclone" {
            ServiceMapping::Cyclone
        } else {
            ServiceMapping::Enhanced
        };
    }
    if let Some(f) = a.fidelity {
        opts.fidelity = f;
    }
    if let Some(t) = a.end_t_star {
        opts.end_t_star = t;
    }
    if a.all_networks {
        opts.loopback_only = false;
    }
    let stop = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register(sig, stop.clone())?;
    }
    if let Some(d) = a.duration_s {
        let s = stop.clone();
        std::thread::spawn(move || {
            std::thread::sleep(std::time::Duration::from_secs_f64(d));
            s.store(true, Ordering::Relaxed);
        });
    }
    eprintln!(
        "droplet-rig: rig up under {} on DDS domain {} ({}), service mapping {:?}",
        opts.namespace,
        opts.domain_id,
        if opts.loopback_only {
            "loopback only"
        } else {
            "all networks"
        },
        opts.service_mapping
    );
    run_rig(opts, stop)
}
