//! `droplet-rig launch [FILE]`: the rig on ROS 2 in one process;
//! `droplet-rig node NAME --params FILE`: one instrument as its own process.

use anyhow::{Context, Result};
use droplet_rig::droplet::shot::Fidelity;
use droplet_rig::ros::launch_config::LaunchConfig;
use droplet_rig::ros::nodes::{NodeKind, run_node};
use droplet_rig::ros::rig::{RigOptions, run as run_rig};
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
    pub run_id: Option<u64>,
}

/// The rig's options: the launch or params file, then the flags.
fn options(a: &LaunchArgs) -> Result<RigOptions> {
    let mut opts = match a.file {
        Some(f) => {
            let text =
                std::fs::read_to_string(f).with_context(|| format!("reading {}", f.display()))?;
            RigOptions {
                config_text: text.clone(),
                ..RigOptions::from_launch(
                    &LaunchConfig::from_yaml(&text)
                        .map_err(anyhow::Error::msg)
                        .with_context(|| format!("in {}", f.display()))?,
                )
            }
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
        // A fidelity on the command line names the resolution itself: it
        // replaces the launch file's request.
        opts.planned = None;
        opts.fidelity = f;
    }
    if let Some(t) = a.end_t_star {
        opts.end_t_star = t;
    }
    if a.all_networks {
        opts.loopback_only = false;
    }
    if let Some(id) = a.run_id {
        droplet_rig::rig::shots::RunId::new(id)
            .map_err(|e| anyhow::anyhow!("--run-id: {}", e.message))?;
        opts.run_id = Some(id);
    }
    Ok(opts)
}

/// A flag set by SIGINT/SIGTERM or after `duration_s`.
pub(crate) fn stop_flag(duration_s: Option<f64>) -> Result<Arc<AtomicBool>> {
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
    Ok(stop)
}

fn announce(what: &str, opts: &RigOptions) {
    eprintln!(
        "droplet-rig: {what} up under {} on DDS domain {} ({}), service mapping {:?}",
        opts.namespace,
        opts.domain_id,
        if opts.loopback_only {
            "loopback only"
        } else {
            "all networks"
        },
        opts.service_mapping
    );
}

/// Start the rig; stop on SIGINT/SIGTERM or after `duration_s`. `record`
/// overrides the file's topics to record (`none`: nothing).
pub fn run(
    a: LaunchArgs,
    record: Option<Vec<String>>,
    record_out: Option<std::path::PathBuf>,
    rerun: &super::shot::RerunArgs,
) -> Result<()> {
    let mut opts = options(&a)?;
    opts.rerun_file = !rerun.no_rerun;
    opts.rerun_live = rerun.targets(std::path::Path::new(""));
    opts.rerun_live
        .retain(|t| !matches!(t, droplet_rig::viz::Target::File(_)));
    opts.rerun_options = rerun.options();
    if let Some(topics) = record {
        opts.record_topics = if topics.iter().any(|t| t == "none") {
            Vec::new()
        } else {
            topics
        };
    }
    if record_out.is_some() {
        opts.record_path = record_out;
        if opts.record_topics.is_empty() {
            opts.record_topics = vec!["all".into()];
        }
    }
    let stop = stop_flag(a.duration_s)?;
    announce("rig", &opts);
    run_rig(opts, stop)
}

/// Start one node; stop on SIGINT/SIGTERM or after `duration_s`.
pub fn run_one(kind: NodeKind, a: LaunchArgs) -> Result<()> {
    let opts = options(&a)?;
    let stop = stop_flag(a.duration_s)?;
    announce(&format!("node {}", kind.node_name()), &opts);
    run_node(kind, opts, stop)
}
