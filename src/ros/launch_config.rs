//! Launch configurations (`launch_configs/*.yaml`) in the ROS 2 parameter
//! file layout: one `launch:` block for the process, then one entry per
//! node, `<namespace>/<node>: {ros__parameters: {...}}`.
//!
//! ```yaml
//! launch:
//!   namespace: /rig          # node namespace
//!   domain_id: 0             # omitted: ROS_DOMAIN_ID, else 0
//!   loopback_only: true      # DDS on 127.0.0.1 only
//!   clock: sim               # sim (as fast as possible, /clock) | wall (paced)
//!   service_mapping: enhanced  # enhanced (Fast DDS) | cyclone (rmw_cyclonedds)
//!   fidelity: preview        # preview | standard | fine | extra
//!   request: {tolerance: 0.2, outputs: [rear_longitudinal_m_s]}  # or: the planner picks the way
//!   end_t_star: 3.0          # each shot runs to t* = c0 t / R
//!   heating_depth: 7.0e-8    # m, or computed (2T table) | computed_fresh (2T run)
//!   strength_scale: simulated  # strain rates of the tensile strength: simulated | experimental
//!   queue_capacity: 8        # accepted shots open at once (waiting or running)
//!   run_id: 7                # shot ids 7000001, 7000002, …; default: the start time (Unix ms)
//!   seed: 1
//!   record: []               # topics to record (MCAP, a later issue)
//!   remap: {/rig/laser/pulse: /lab/laser/pulse}   # full name -> full name
//! /rig/laser:
//!   ros__parameters: {head_energy_j: 1.66e-3, energy_jitter_rel: 0.03, ...}
//! /rig/droplet_generator:
//!   ros__parameters: {frequency_hz: 10.0, ...}
//! /rig/cameras:
//!   ros__parameters: {side_delay_s: 1.0e-6, side_exposure_s: 3.0e-8, rear_delay_s: ..., rear_exposure_s: ...}
//! /rig/sequencer:            # optional: the rig runs this scan by itself
//!   ros__parameters: {energies_j: [...], delays_s: [...], repetitions: 100}
//! ```

use crate::droplet::shot::Fidelity;
use crate::rig::camera::CameraTimings;
use crate::rig::droplet_generator::DropletGeneratorSettings;
use crate::rig::laser::LaserSettings;
use crate::rig::sequencer::ScanPlan;
use serde::Deserialize;
use std::collections::BTreeMap;

/// Clock mode of the rig.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ClockMode {
    /// Simulated time, as fast as possible, published on /clock.
    Sim,
    /// Droplet arrivals paced to wall time (hardware-in-the-loop).
    Wall,
}

/// Service wire mapping.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mapping {
    /// Fast DDS style (rmw_fastrtps, the Jazzy default).
    Enhanced,
    /// rmw_cyclonedds style.
    Cyclone,
}

/// The `launch:` block.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LaunchSettings {
    /// Node namespace.
    pub namespace: String,
    /// DDS domain; None: ROS_DOMAIN_ID or 0.
    pub domain_id: Option<u16>,
    /// Restrict DDS to loopback.
    pub loopback_only: bool,
    /// Clock mode.
    pub clock: ClockMode,
    /// Service mapping.
    pub service_mapping: Mapping,
    /// Shot resolution.
    pub fidelity: Fidelity,
    /// A request instead of a resolution: the planner picks the way from
    /// the shipped trade table (docs/study.md, "Planning").
    pub request: Option<crate::study::plan::RequestSettings>,
    /// What the planner picked for `request` (set by `from_yaml`).
    #[serde(skip)]
    pub planned: Option<PlannedResolution>,
    /// Shot length, t*.
    pub end_t_star: f64,
    /// Heating depth of each shot: a number (m), `computed` or `computed_fresh`.
    pub heating_depth: crate::droplet::shot::HeatingDepthRequest,
    /// At which droplet's strain rates each shot reads the tensile strength.
    pub strength_scale: crate::droplet::shot::StrengthScale,
    /// Accepted shots that may be open (waiting or running) at once.
    pub queue_capacity: usize,
    /// The run id of every shot id (`run_id × 10⁶ + n`); default: the
    /// start time in Unix milliseconds, so a restarted rig repeats no id.
    pub run_id: Option<u64>,
    /// Random seed of the instruments.
    pub seed: u64,
    /// Topics to record (used by the recording issue).
    pub record: Vec<String>,
    /// Topic and service remaps, full name → full name.
    pub remap: BTreeMap<String, String>,
}

impl Default for LaunchSettings {
    fn default() -> Self {
        LaunchSettings {
            namespace: "/rig".into(),
            domain_id: None,
            loopback_only: true,
            clock: ClockMode::Sim,
            service_mapping: Mapping::Enhanced,
            fidelity: Fidelity::Preview,
            request: None,
            planned: None,
            end_t_star: 3.0,
            heating_depth: Default::default(),
            strength_scale: Default::default(),
            queue_capacity: 8,
            run_id: None,
            seed: 1,
            record: Vec::new(),
            remap: BTreeMap::new(),
        }
    }
}

/// The resolution the planner chose for a launch file's request: the way,
/// the geometry it was planned for (the laser's polarisation at launch)
/// and its R/dx there.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedResolution {
    /// The way, as the trade table names it.
    pub way: String,
    /// The geometry it was planned for.
    pub geometry: crate::droplet::setup::Symmetry,
    /// Lattice particles per radius in that geometry.
    pub particles_per_radius: f64,
    /// Predicted wall time per shot (s).
    pub predicted_wall_s: f64,
}

/// The plan for a launch file's request, in the geometry of the laser's
/// polarisation at launch and for its pulse energy at launch.
fn planned(
    request: &crate::study::plan::RequestSettings,
    laser: &LaserSettings,
) -> Result<PlannedResolution, String> {
    let polarization = laser.polarization;
    use crate::study::plan::{Request, SHIPPED_TRADE_TABLE_JSON, plan, read_table};
    let geometry =
        crate::droplet::setup::Symmetry::simplest_for(polarization.simulated_absorption());
    let (table, _) = read_table(SHIPPED_TRADE_TABLE_JSON)?;
    let p = plan(
        &table,
        &Request {
            outputs: request.outputs.clone(),
            tolerance: request.tolerance,
            budget_s: request.budget_s,
            geometry: Some(geometry),
            energy_j: Some(laser.head_energy_j),
        },
    )
    .map_err(|e| e.to_string())?;
    let way = crate::study::Way::parse(&p.way)?;
    let spec = way.apply(&crate::droplet::shot::ShotSpec {
        polarization,
        ..Default::default()
    });
    Ok(PlannedResolution {
        way: p.way,
        geometry,
        particles_per_radius: spec.resolution(),
        predicted_wall_s: p.predicted_wall_s,
    })
}

/// A parsed launch file.
#[derive(Clone, Debug, Default)]
pub struct LaunchConfig {
    /// Process settings.
    pub launch: LaunchSettings,
    /// Laser parameters.
    pub laser: LaserSettings,
    /// Droplet generator parameters.
    pub droplet_generator: DropletGeneratorSettings,
    /// Camera delays and exposures.
    pub cameras: CameraTimings,
    /// Optional scan the rig runs by itself.
    pub sequencer: Option<ScanPlan>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Params<T> {
    #[serde(rename = "ros__parameters")]
    ros_parameters: T,
}

fn err(field: impl Into<String>, message: impl std::fmt::Display) -> String {
    format!("launch config `{}`: {message}", field.into())
}

fn typed<T: serde::de::DeserializeOwned>(key: &str, v: serde_norway::Value) -> Result<T, String> {
    serde_norway::from_value::<Params<T>>(v)
        .map(|p| p.ros_parameters)
        .map_err(|e| err(format!("{key}.ros__parameters"), e))
}

impl LaunchConfig {
    /// Parse and validate a launch file; errors name the field and the range.
    pub fn from_yaml(text: &str) -> Result<LaunchConfig, String> {
        let map: BTreeMap<String, serde_norway::Value> =
            serde_norway::from_str(text).map_err(|e| err("(root)", e))?;
        let mut cfg = LaunchConfig::default();
        if let Some(v) = map.get("launch") {
            cfg.launch = serde_norway::from_value(v.clone()).map_err(|e| err("launch", e))?;
        }
        let ns = cfg.launch.namespace.trim_end_matches('/').to_string();
        if !ns.starts_with('/') {
            return Err(err(
                "launch.namespace",
                format!("must start with '/' (got {ns:?})"),
            ));
        }
        for (key, v) in map {
            if key == "launch" {
                continue;
            }
            let node = key.strip_prefix(&format!("{ns}/")).unwrap_or("");
            match node {
                "laser" => cfg.laser = typed(&key, v)?,
                "droplet_generator" => cfg.droplet_generator = typed(&key, v)?,
                "cameras" => cfg.cameras = typed(&key, v)?,
                "sequencer" => cfg.sequencer = Some(typed(&key, v)?),
                _ => {
                    return Err(err(
                        &key,
                        format!(
                            "unknown node; expected one of {ns}/laser, {ns}/droplet_generator, {ns}/cameras, {ns}/sequencer"
                        ),
                    ));
                }
            }
        }
        cfg.laser
            .validate()
            .map_err(|e| err(format!("{ns}/laser.ros__parameters.{}", e.field), e))?;
        cfg.droplet_generator.validate().map_err(|e| {
            err(
                format!("{ns}/droplet_generator.ros__parameters.{}", e.field),
                e,
            )
        })?;
        cfg.cameras
            .validate()
            .map_err(|e| err(format!("{ns}/cameras.ros__parameters.{}", e.field), e))?;
        if let Some(p) = &cfg.sequencer {
            p.validate()
                .map_err(|e| err(format!("{ns}/sequencer.ros__parameters.{}", e.field), e))?;
        }
        let l = &cfg.launch;
        if !(l.end_t_star > 0.0 && l.end_t_star <= 50.0) {
            return Err(err(
                "launch.end_t_star",
                format!("must be in (0, 50] (got {})", l.end_t_star),
            ));
        }
        for (from, to) in &l.remap {
            if !from.starts_with('/') || !to.starts_with('/') || to.ends_with('/') {
                return Err(err(
                    format!("launch.remap.{from}"),
                    format!("names must be absolute ROS names (got {from:?} -> {to:?})"),
                ));
            }
        }
        if let Some(id) = l.run_id
            && let Err(e) = crate::rig::shots::RunId::new(id)
        {
            return Err(err("launch.run_id", e.message));
        }
        if !(1..=10_000).contains(&l.queue_capacity) {
            return Err(err(
                "launch.queue_capacity",
                format!("must be in [1, 10000] (got {})", l.queue_capacity),
            ));
        }
        if let Some(r) = cfg.launch.request.clone() {
            cfg.launch.planned =
                Some(planned(&r, &cfg.laser).map_err(|e| err("launch.request", e))?);
        }
        Ok(cfg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A request in the launch block is planned when the file is read,
    /// from the shipped trade table: the loosest front-velocity tolerance
    /// that every measured r–z way meets gets the cheapest of them (found
    /// here by scanning the table), at that way's R/dx in r–z, and the
    /// target takes it; a tolerance no way meets and a misspelt key are
    /// refused naming `launch.request`.
    #[test]
    fn a_request_is_planned_from_the_shipped_table() {
        use crate::droplet::setup::Symmetry::Axisymmetric;
        use crate::study::plan::{SHIPPED_TRADE_TABLE_JSON, TradeWay, read_table};
        let (table, _) = read_table(SHIPPED_TRADE_TABLE_JSON).unwrap();
        let front = |w: &TradeWay| {
            w.max_error
                .iter()
                .find(|(n, _)| n == "front_transverse_m_s")
                .and_then(|(_, e)| *e)
        };
        let rz: Vec<&TradeWay> = table
            .ways
            .iter()
            .filter(|w| w.geometry == Some(Axisymmetric) && front(w).is_some())
            .collect();
        let tolerance = rz.iter().filter_map(|w| front(w)).fold(0.0, f64::max);
        let cheapest = rz
            .iter()
            .min_by(|a, b| a.wall_s_max.total_cmp(&b.wall_s_max))
            .unwrap();
        let c = LaunchConfig::from_yaml(&format!(
            "launch:\n  request: {{tolerance: {tolerance}, outputs: [front_transverse_m_s]}}\n"
        ))
        .unwrap();
        let p = c.launch.planned.clone().unwrap();
        assert_eq!(
            (p.way.as_str(), p.geometry),
            (cheapest.way.as_str(), Axisymmetric)
        );
        let n = crate::study::Way::parse(&p.way)
            .unwrap()
            .apply(&crate::droplet::shot::ShotSpec::default())
            .resolution();
        assert_eq!(p.particles_per_radius, n);
        assert_eq!(
            crate::ros::rig::RigOptions::from_launch(&c)
                .target_shot()
                .planned,
            Some((Axisymmetric, n))
        );
        let e = LaunchConfig::from_yaml("launch:\n  request: {tolerance: -1}\n").unwrap_err();
        assert!(
            e.contains("`launch.request`") && e.contains("no way"),
            "{e}"
        );
        let e = LaunchConfig::from_yaml("launch:\n  request: {tolerence: 0.1}\n").unwrap_err();
        assert!(e.contains("tolerence"), "{e}");
    }

    /// The run id of every shot id: set by the config, bounded so that
    /// `run_id × 10⁶ + n` fits a uint64.
    #[test]
    fn the_run_id_is_read_and_bounded() {
        let c = LaunchConfig::from_yaml("launch: {run_id: 7}\n").unwrap();
        assert_eq!(c.launch.run_id, Some(7));
        assert_eq!(
            LaunchConfig::from_yaml("launch: {}\n")
                .unwrap()
                .launch
                .run_id,
            None
        );
        let e = LaunchConfig::from_yaml("launch: {run_id: 18446744073709}\n").unwrap_err();
        assert!(
            e.contains("launch.run_id") && e.contains("18446744073708"),
            "{e}"
        );
    }

    #[test]
    fn shipped_configs_parse() {
        for (name, text) in [
            (
                "default_rig",
                include_str!("../../launch_configs/default_rig.yaml"),
            ),
            (
                "high_intensity_shot",
                include_str!("../../launch_configs/high_intensity_shot.yaml"),
            ),
            (
                "energy_scan_spall_threshold",
                include_str!("../../launch_configs/energy_scan_spall_threshold.yaml"),
            ),
            (
                "delay_scan",
                include_str!("../../launch_configs/delay_scan.yaml"),
            ),
            (
                "planned_shot",
                include_str!("../../launch_configs/planned_shot.yaml"),
            ),
        ] {
            LaunchConfig::from_yaml(text).unwrap_or_else(|e| panic!("{name}: {e}"));
        }
        let scan = LaunchConfig::from_yaml(include_str!(
            "../../launch_configs/energy_scan_spall_threshold.yaml"
        ))
        .unwrap();
        let plan = scan.sequencer.unwrap();
        // 1.1e13 .. 1.5e13 W/cm^2 through I = 4E/(tau pi D^2).
        let i = |e: f64| crate::laser::pulse::intensity_w_m2(e, 800e-15, 60e-6) / 1e4;
        assert!(
            (i(plan.energies_j[0]) - 1.1e13).abs() < 0.02e13
                && (i(*plan.energies_j.last().unwrap()) - 1.5e13).abs() < 0.02e13
        );
    }

    /// The laser's polarisation is a parameter: text form, and a bad
    /// word is refused naming the parameter.
    #[test]
    fn the_laser_takes_a_polarisation() {
        let c = LaunchConfig::from_yaml(
            "/rig/laser:\n  ros__parameters: {polarization: \"linear:90\"}\n",
        )
        .unwrap();
        assert_eq!(
            c.laser.polarization,
            crate::droplet::shot::Polarization::Linear {
                e_field_angle_deg: 90.0
            }
        );
        assert_eq!(
            LaunchConfig::from_yaml("/rig/laser:\n  ros__parameters: {}\n")
                .unwrap()
                .laser
                .polarization,
            crate::droplet::shot::Polarization::Ignored
        );
        let e =
            LaunchConfig::from_yaml("/rig/laser:\n  ros__parameters: {polarization: elliptic}\n")
                .unwrap_err();
        assert!(
            e.contains("/rig/laser.ros__parameters") && e.contains("polarization"),
            "{e}"
        );
    }

    /// `strength_scale` reaches the target's shots; omitted it is the
    /// shot default, and a wrong word is refused naming the allowed ones.
    #[test]
    fn the_launch_block_sets_the_strength_scale() {
        use crate::droplet::shot::StrengthScale;
        use crate::ros::rig::RigOptions;
        let c = LaunchConfig::from_yaml("launch:\n  strength_scale: experimental\n").unwrap();
        let shot = RigOptions::from_launch(&c).target_shot();
        assert_eq!(shot.strength_scale, StrengthScale::Experimental);
        let c = LaunchConfig::from_yaml("launch:\n  fidelity: fine\n").unwrap();
        assert_eq!(
            RigOptions::from_launch(&c).target_shot().strength_scale,
            crate::droplet::shot::ShotSpec::default().strength_scale
        );
        let e = LaunchConfig::from_yaml("launch: {strength_scale: real}\n").unwrap_err();
        assert!(
            e.contains("launch") && e.contains("simulated") && e.contains("experimental"),
            "{e}"
        );
    }

    #[test]
    fn bad_configs_name_the_field() {
        let e =
            LaunchConfig::from_yaml("/rig/laser:\n  ros__parameters: {wavelength_m: 1.064e-6}\n")
                .unwrap_err();
        assert!(
            e.contains("/rig/laser.ros__parameters.wavelength_m") && e.contains("[7.8e-7, 8.2e-7]"),
            "{e}"
        );
        let e = LaunchConfig::from_yaml("/rig/camera9:\n  ros__parameters: {}\n").unwrap_err();
        assert!(
            e.contains("/rig/camera9") && e.contains("unknown node"),
            "{e}"
        );
        let e = LaunchConfig::from_yaml("launch: {remap: {/rig/laser/pulse: relative/name}}\n")
            .unwrap_err();
        assert!(
            e.contains("launch.remap./rig/laser/pulse") && e.contains("absolute"),
            "{e}"
        );
        let e = LaunchConfig::from_yaml("/rig/cameras:\n  ros__parameters: {rear_delay_s: 1.0}\n")
            .unwrap_err();
        assert!(
            e.contains("/rig/cameras.ros__parameters.rear_delay_s") && e.contains("[0e0, 1e-4]"),
            "{e}"
        );
        let e = LaunchConfig::from_yaml("launch: {clock: lunar}\n").unwrap_err();
        assert!(e.contains("launch") && e.contains("lunar"), "{e}");
        let e = LaunchConfig::from_yaml("/rig/sequencer:\n  ros__parameters: {energies_j: [5.0e-3], delays_s: [1.0e-6], repetitions: 10}\n").unwrap_err();
        assert!(e.contains("sequencer.ros__parameters.energies_j"), "{e}");
    }
}
