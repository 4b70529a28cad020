//! The six `rcl_interfaces` parameter services of a node
//! (`<node>/get_parameters`, `get_parameter_types`, `set_parameters`,
//! `set_parameters_atomically`, `list_parameters`, `describe_parameters`),
//! served in the rig's service mapping (Enhanced for Fast DDS clients,
//! Cyclone for rmw_cyclonedds ones) from the instrument's live settings,
//! with each accepted change published on `/parameter_events`.
//!
//! ros2-client's own parameter services (its `Spinner`) answer only in the
//! Enhanced mapping, and its spinner also reads `/clock` as
//! `builtin_interfaces/msg/Time`; the rig's nodes run neither: a node made
//! by [`node`] serves its parameters on a thread of its own, and `/clock`
//! carries only the rig's `rosgraph_msgs/msg/Clock`.

use super::parameters::{LiveParameters, SettingsStore};
use super::replies::GatedServer;
use super::wire::service_qos;
use anyhow::Result;
use ros2_client::dds::{Context, Node, Publisher, Server, ServiceMapping};
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces::*;
use ros2_client::{Message, Name, NodeName, NodeOptions, ParameterValue, ServiceTypeName};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// The parameter every ROS 2 node has.
pub const USE_SIM_TIME: &str = "use_sim_time";
const USE_SIM_TIME_DESCRIPTION: &str = "Whether the node follows /clock (accepted for ROS 2 tools; \
     the rig's stamps are its own simulated or wall times either way)";

/// A node's parameters as the services see them: the instrument's
/// settings (if any) and `use_sim_time`.
pub struct NodeParameters {
    settings: Option<Box<dyn SettingsStore>>,
    use_sim_time: bool,
}

/// The wire form of a parameter value.
fn wire(v: ParameterValue) -> raw::ParameterValue {
    v.into()
}

impl NodeParameters {
    /// The parameters of a node with `live` settings.
    pub fn new(live: LiveParameters) -> Self {
        NodeParameters {
            settings: live.0,
            use_sim_time: false,
        }
    }

    /// Every parameter with its current value (sorted by name).
    fn values(&self) -> Result<Vec<(String, ParameterValue)>, String> {
        let mut v = match &self.settings {
            Some(s) => s.values()?,
            None => Vec::new(),
        };
        v.push((
            USE_SIM_TIME.into(),
            ParameterValue::Boolean(self.use_sim_time),
        ));
        v.sort_by(|a, b| a.0.cmp(&b.0));
        Ok(v)
    }

    /// The current value of each of `names` (not set for an unknown one).
    fn lookup(&self, names: &[String]) -> Vec<ParameterValue> {
        let values = self.values().unwrap_or_default();
        names
            .iter()
            .map(|n| {
                values
                    .iter()
                    .find(|(k, _)| k == n)
                    .map_or(ParameterValue::NotSet, |(_, v)| v.clone())
            })
            .collect()
    }

    /// `get_parameters`: each name's value, `NOT_SET` for an unknown one.
    pub fn get(&self, req: &GetParametersRequest) -> GetParametersResponse {
        GetParametersResponse {
            values: self.lookup(&req.names).into_iter().map(wire).collect(),
        }
    }

    /// `get_parameter_types`: each name's type, `NOT_SET` (0) for an unknown one.
    pub fn types(&self, req: &GetParameterTypesRequest) -> GetParameterTypesResponse {
        GetParameterTypesResponse {
            values: self
                .lookup(&req.names)
                .iter()
                .map(ParameterValue::to_parameter_type_raw)
                .collect(),
        }
    }

    /// `list_parameters`, as rclcpp answers it: every name under one of the
    /// prefixes (all with none), at most `depth` dots below it (0: any).
    pub fn list(&self, req: &ListParametersRequest) -> ListParametersResponse {
        let names: Vec<String> = self
            .values()
            .unwrap_or_default()
            .into_iter()
            .map(|(n, _)| n)
            .collect();
        ListParametersResponse {
            result: list(&names, &req.prefixes, req.depth),
        }
    }

    /// `describe_parameters`: each name's descriptor (description with its
    /// unit, range, constraints); an unknown name's says so.
    pub fn describe(&self, req: &DescribeParametersRequest) -> DescribeParametersResponse {
        let known = self.values().unwrap_or_default();
        let unknown = |name: &str| raw::ParameterDescriptor {
            name: name.to_string(),
            r#type: raw::ParameterType::NOT_SET,
            description: format!(
                "no such parameter; known: {}",
                known
                    .iter()
                    .map(|(n, _)| n.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
            additional_constraints: String::new(),
            read_only: true,
            dynamic_typing: false,
            floating_point_range: Vec::new(),
            integer_range: Vec::new(),
        };
        DescribeParametersResponse {
            values: req
                .names
                .iter()
                .map(|n| {
                    if n == USE_SIM_TIME {
                        return raw::ParameterDescriptor {
                            description: USE_SIM_TIME_DESCRIPTION.into(),
                            r#type: raw::ParameterType::BOOL,
                            read_only: false,
                            ..unknown(n)
                        };
                    }
                    self.settings
                        .as_ref()
                        .and_then(|s| s.describe(n))
                        .unwrap_or_else(|| unknown(n))
                })
                .collect(),
        }
    }

    /// Apply `changes` together: all or none. `use_sim_time` must be a
    /// Boolean; the others go to the instrument, checked against its ranges.
    fn apply(&mut self, changes: &[(String, ParameterValue)]) -> Result<(), String> {
        let mut sim_time = None;
        let mut settings = Vec::new();
        for (name, value) in changes {
            match (name.as_str(), value) {
                (USE_SIM_TIME, ParameterValue::Boolean(b)) => sim_time = Some(*b),
                (USE_SIM_TIME, other) => {
                    return Err(format!(
                        "parameter `{USE_SIM_TIME}` must be a boolean (got {other:?})"
                    ));
                }
                _ => settings.push((name.clone(), value.clone())),
            }
        }
        if !settings.is_empty() {
            match &self.settings {
                Some(s) => s.set(&settings)?,
                None => {
                    return Err(format!(
                        "unknown parameter `{}`; this node has only `{USE_SIM_TIME}`",
                        settings[0].0
                    ));
                }
            }
        }
        if let Some(b) = sim_time {
            self.use_sim_time = b;
        }
        Ok(())
    }

    /// The current values of the parameters named in `changes`, as a
    /// `/parameter_events` list of changed parameters.
    fn changed(&self, changes: &[(String, ParameterValue)]) -> Vec<raw::Parameter> {
        let names: Vec<String> = changes.iter().map(|(n, _)| n.clone()).collect();
        names
            .iter()
            .zip(self.lookup(&names))
            .map(|(name, v)| raw::Parameter {
                name: name.clone(),
                value: wire(v),
            })
            .collect()
    }

    /// `set_parameters`: each parameter on its own, in order; the result of
    /// each, and the parameters that changed.
    pub fn set(
        &mut self,
        req: &SetParametersRequest,
    ) -> (SetParametersResponse, Vec<raw::Parameter>) {
        let mut changed = Vec::new();
        let results = req
            .parameter
            .iter()
            .map(|p| {
                let change = [(p.name.clone(), ParameterValue::from(p.value.clone()))];
                let r = self.apply(&change);
                if r.is_ok() {
                    changed.extend(self.changed(&change));
                }
                r.into()
            })
            .collect();
        (SetParametersResponse { results }, changed)
    }

    /// `set_parameters_atomically`: all of them or none; the result, and
    /// the parameters that changed.
    pub fn set_atomically(
        &mut self,
        req: &SetParametersRequest,
    ) -> (SetParametersAtomicallyResponse, Vec<raw::Parameter>) {
        let changes: Vec<(String, ParameterValue)> = req
            .parameter
            .iter()
            .map(|p| (p.name.clone(), p.value.clone().into()))
            .collect();
        let r = self.apply(&changes);
        let changed = if r.is_ok() {
            self.changed(&changes)
        } else {
            Vec::new()
        };
        (
            SetParametersAtomicallyResponse { result: r.into() },
            changed,
        )
    }
}

/// rclcpp's `list_parameters` on `names`: those equal to a prefix or under
/// `prefix.` with fewer than `depth` further dots (0: any depth), all with
/// no prefixes; and the prefixes (up to the last dot) of the names listed.
pub fn list(names: &[String], prefixes: &[String], depth: u64) -> ListParametersResult {
    let shallow = |rest: &str| depth == 0 || (rest.matches('.').count() as u64) < depth;
    let mut result = ListParametersResult {
        names: Vec::new(),
        prefixes: Vec::new(),
    };
    for name in names {
        let listed = if prefixes.is_empty() {
            shallow(name)
        } else {
            prefixes.iter().any(|p| {
                name == p
                    || name
                        .strip_prefix(p.as_str())
                        .and_then(|r| r.strip_prefix('.'))
                        .is_some_and(|r| shallow(&format!(".{r}")))
            })
        };
        if listed {
            result.names.push(name.clone());
            if let Some((prefix, _)) = name.rsplit_once('.')
                && !result.prefixes.iter().any(|p| p == prefix)
            {
                result.prefixes.push(prefix.to_string());
            }
        }
    }
    result
}

/// The six servers of a node, in `mapping`, each with its replies held
/// until the client can hear them.
struct Servers {
    get: GatedServer<GetParametersRequest, GetParametersResponse>,
    types: GatedServer<GetParameterTypesRequest, GetParameterTypesResponse>,
    set: GatedServer<SetParametersRequest, SetParametersResponse>,
    set_atomically: GatedServer<SetParametersRequest, SetParametersAtomicallyResponse>,
    list: GatedServer<ListParametersRequest, ListParametersResponse>,
    describe: GatedServer<DescribeParametersRequest, DescribeParametersResponse>,
    /// `/parameter_events`.
    events: Publisher<raw::ParameterEvent>,
    /// The node's full name.
    node: String,
}

/// The server of `<node>/<service>` of type `rcl_interfaces/srv/<ty>`.
fn server<Req, Resp>(
    ctx: &Context,
    node: &mut Node,
    mapping: ServiceMapping,
    service: &str,
    ty: &str,
) -> Result<GatedServer<Req, Resp>>
where
    Req: Message + Clone + 'static,
    Resp: Message + 'static,
{
    let fqn = node.fully_qualified_name();
    let s: Server<Req, Resp> = node.create_server(
        mapping,
        &Name::new(&fqn, service)?,
        &ServiceTypeName::new("rcl_interfaces", ty),
        service_qos(),
        service_qos(),
    )?;
    let full = format!("{}/{service}", fqn.trim_end_matches('/'));
    Ok(GatedServer::with_server(ctx, s, &full, &full, false))
}

impl Servers {
    fn new(ctx: &Context, node: &mut Node, mapping: ServiceMapping) -> Result<Self> {
        Ok(Servers {
            get: server(ctx, node, mapping, "get_parameters", "GetParameters")?,
            types: server(
                ctx,
                node,
                mapping,
                "get_parameter_types",
                "GetParameterTypes",
            )?,
            set: server(ctx, node, mapping, "set_parameters", "SetParameters")?,
            set_atomically: server(
                ctx,
                node,
                mapping,
                "set_parameters_atomically",
                "SetParametersAtomically",
            )?,
            list: server(ctx, node, mapping, "list_parameters", "ListParameters")?,
            describe: server(
                ctx,
                node,
                mapping,
                "describe_parameters",
                "DescribeParameters",
            )?,
            events: node.create_publisher(&ctx.get_parameter_events_topic(), None)?,
            node: node.fully_qualified_name(),
        })
    }

    /// Publish the parameters that changed, if any.
    fn publish(&self, changed: Vec<raw::Parameter>) {
        if changed.is_empty() {
            return;
        }
        let event = raw::ParameterEvent {
            stamp: ros2_client::builtin_interfaces::Time::now(),
            node: self.node.clone(),
            new_parameters: Vec::new(),
            changed_parameters: changed,
            deleted_parameters: Vec::new(),
        };
        if let Err(e) = self.events.publish(event) {
            log::warn!("{}: a parameter event was not published: {e:?}", self.node);
        }
    }

    /// Answer every waiting request; true if one came.
    fn serve(&mut self, p: &mut NodeParameters) -> bool {
        let mut any = self.get.serve(|r| p.get(r));
        any |= self.types.serve(|r| p.types(r));
        any |= self.list.serve(|r| p.list(r));
        any |= self.describe.serve(|r| p.describe(r));
        let mut changed = Vec::new();
        any |= self.set.serve(|r| {
            let (reply, c) = p.set(r);
            changed.extend(c);
            reply
        });
        any |= self.set_atomically.serve(|r| {
            let (reply, c) = p.set_atomically(r);
            changed.extend(c);
            reply
        });
        self.publish(changed);
        any
    }
}

/// How long the serving thread sleeps when no request came.
const IDLE: Duration = Duration::from_millis(10);

/// The thread serving a node's parameters; stopped when dropped.
struct Serving {
    stop: Arc<AtomicBool>,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Drop for Serving {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// A ROS 2 node whose parameter services run on their own thread for as
/// long as it lives; used as the ros2-client `Node` it holds.
pub struct RigNode {
    /// Dropped first: the thread stops before the node goes.
    _serving: Serving,
    node: Node,
}

impl std::ops::Deref for RigNode {
    type Target = Node;
    fn deref(&self) -> &Node {
        &self.node
    }
}

impl std::ops::DerefMut for RigNode {
    fn deref_mut(&mut self) -> &mut Node {
        &mut self.node
    }
}

/// Node `ns/name` of `ctx`, its parameters `live` served in `mapping`.
pub fn node(
    ctx: &Context,
    ns: &str,
    name: &str,
    mapping: ServiceMapping,
    live: LiveParameters,
) -> Result<RigNode> {
    let mut node = ctx.new_node(
        NodeName::new(ns, name)?,
        // The project's own /rosout writer replaces ros2-client's (`rosout`).
        NodeOptions::new()
            .start_parameter_services(false)
            .enable_rosout(false),
    )?;
    let mut servers = Servers::new(ctx, &mut node, mapping)?;
    let mut params = NodeParameters::new(live);
    let stop = Arc::new(AtomicBool::new(false));
    let flag = stop.clone();
    let thread = std::thread::Builder::new()
        .name(format!("params {}", node.fully_qualified_name()))
        .spawn(move || {
            while !flag.load(Ordering::Relaxed) {
                if !servers.serve(&mut params) {
                    std::thread::sleep(IDLE);
                }
            }
        })?;
    Ok(RigNode {
        _serving: Serving {
            stop,
            thread: Some(thread),
        },
        node,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::laser::LaserSettings;
    use crate::ros::parameters::live_parameters;
    use std::sync::Mutex;

    fn laser() -> (Arc<Mutex<LaserSettings>>, NodeParameters) {
        let state = Arc::new(Mutex::new(LaserSettings::default()));
        let p = NodeParameters::new(live_parameters(
            &state,
            |s| s,
            |s, new| {
                new.validate()?;
                *s = new;
                Ok(())
            },
            LaserSettings::validate,
        ));
        (state, p)
    }

    fn names(n: &[&str]) -> Vec<String> {
        n.iter().map(|s| s.to_string()).collect()
    }

    fn set_request(params: &[(&str, ParameterValue)]) -> SetParametersRequest {
        SetParametersRequest {
            parameter: params
                .iter()
                .map(|(n, v)| raw::Parameter {
                    name: n.to_string(),
                    value: wire(v.clone()),
                })
                .collect(),
        }
    }

    #[test]
    fn describe_gives_the_description_unit_and_range() {
        let (_, p) = laser();
        let d = p.describe(&DescribeParametersRequest {
            names: names(&["wavelength_m", "polarization", "colour", USE_SIM_TIME]),
        });
        let w = &d.values[0];
        assert_eq!(w.name, "wavelength_m");
        assert_eq!(w.description, "Wavelength (m)");
        assert_eq!(w.r#type, raw::ParameterType::DOUBLE);
        assert_eq!(w.floating_point_range.len(), 1);
        let r = &w.floating_point_range[0];
        assert_eq!((r.from_value, r.to_value, r.step), (7.8e-7, 8.2e-7, 0.0));
        let pol = &d.values[1];
        assert_eq!(pol.r#type, raw::ParameterType::STRING);
        assert!(pol.floating_point_range.is_empty());
        for form in ["ignored", "circular", "linear:<deg>"] {
            assert!(pol.additional_constraints.contains(form), "{form}");
        }
        assert!(!pol.description.contains("not implemented"));
        let unknown = &d.values[2];
        assert_eq!(unknown.r#type, raw::ParameterType::NOT_SET);
        assert!(unknown.description.contains("wavelength_m"));
        assert_eq!(d.values[3].r#type, raw::ParameterType::BOOL);
    }

    #[test]
    fn get_list_and_types_read_the_instrument() {
        let (state, p) = laser();
        state.lock().unwrap().wavelength_m = 8.1e-7;
        let g = p.get(&GetParametersRequest {
            names: names(&["wavelength_m", "polarization", "colour"]),
        });
        let v: Vec<ParameterValue> = g.values.into_iter().map(Into::into).collect();
        assert_eq!(
            v,
            [
                ParameterValue::Double(8.1e-7),
                ParameterValue::String("ignored".into()),
                ParameterValue::NotSet
            ]
        );
        let l = p.list(&ListParametersRequest {
            prefixes: Vec::new(),
            depth: 0,
        });
        assert_eq!(
            l.result.names,
            [
                "duration_s",
                "energy_jitter_rel",
                "focal_diameter_m",
                "head_energy_j",
                "pointing_jitter_m",
                "polarization",
                USE_SIM_TIME,
                "wavelength_m"
            ]
        );
        let t = p.types(&GetParameterTypesRequest {
            names: names(&["duration_s", "polarization", "colour"]),
        });
        assert_eq!(t.values, [3, 4, 0]);
    }

    #[test]
    fn a_set_in_range_applies_and_one_outside_is_refused_with_the_range() {
        let (state, mut p) = laser();
        let (r, changed) = p.set(&set_request(&[
            ("wavelength_m", ParameterValue::Double(8.1e-7)),
            ("wavelength_m", ParameterValue::Double(1.064e-6)),
            ("energy_jitter_rel", ParameterValue::Integer(0)),
        ]));
        assert!(r.results[0].successful, "{}", r.results[0].reason);
        assert!(!r.results[1].successful);
        let reason = &r.results[1].reason;
        assert!(
            reason.contains("wavelength_m") && reason.contains("[7.8e-7, 8.2e-7] m"),
            "{reason}"
        );
        assert!(r.results[2].successful, "{}", r.results[2].reason);
        let s = state.lock().unwrap().clone();
        assert_eq!(s.wavelength_m, 8.1e-7, "the refusal changed nothing");
        assert_eq!(s.energy_jitter_rel, 0.0);
        let changed: Vec<&str> = changed.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(changed, ["wavelength_m", "energy_jitter_rel"]);
    }

    #[test]
    fn an_atomic_set_applies_all_or_none() {
        let (state, mut p) = laser();
        let (r, changed) = p.set_atomically(&set_request(&[
            ("duration_s", ParameterValue::Double(1e-12)),
            ("focal_diameter_m", ParameterValue::Double(1.0)),
        ]));
        assert!(!r.result.successful);
        assert!(
            r.result.reason.contains("focal_diameter_m"),
            "{}",
            r.result.reason
        );
        assert!(changed.is_empty());
        assert_eq!(*state.lock().unwrap(), LaserSettings::default());
        let (r, changed) = p.set_atomically(&set_request(&[
            ("duration_s", ParameterValue::Double(1e-12)),
            (USE_SIM_TIME, ParameterValue::Boolean(true)),
        ]));
        assert!(r.result.successful, "{}", r.result.reason);
        assert_eq!(changed.len(), 2);
        assert_eq!(state.lock().unwrap().duration_s, 1e-12);
        assert!(p.use_sim_time);
        let (r, _) = p.set(&set_request(&[(USE_SIM_TIME, ParameterValue::Integer(1))]));
        assert!(r.results[0].reason.contains("boolean"));
    }

    #[test]
    fn a_node_without_settings_has_only_use_sim_time() {
        let mut p = NodeParameters::new(LiveParameters::none());
        let l = p.list(&ListParametersRequest {
            prefixes: Vec::new(),
            depth: 0,
        });
        assert_eq!(l.result.names, [USE_SIM_TIME]);
        let (r, _) = p.set(&set_request(&[("energy_j", ParameterValue::Double(1e-3))]));
        assert!(r.results[0].reason.contains("unknown parameter `energy_j`"));
    }

    #[test]
    fn list_follows_rclcpp_prefixes_and_depth() {
        let n = names(&["a", "a.b", "a.b.c", "ab", "x.y"]);
        assert_eq!(list(&n, &[], 0).names, n);
        assert_eq!(list(&n, &[], 1).names, ["a", "ab"]);
        let r = list(&n, &names(&["a"]), 0);
        assert_eq!(r.names, ["a", "a.b", "a.b.c"]);
        assert_eq!(r.prefixes, ["a", "a.b"]);
        // The dot after the prefix counts towards the depth.
        assert_eq!(list(&n, &names(&["a"]), 1).names, ["a"]);
        assert_eq!(list(&n, &names(&["a"]), 2).names, ["a", "a.b"]);
    }
}
