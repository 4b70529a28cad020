//! ROS 2 message definitions (`ros2msg`) for MCAP schemas, in rosbag2's
//! layout: the type's own `.msg` text, then each dependency depth-first,
//! once, after a line of 80 `=` and `MSG: pkg/Type` (rosbag2
//! `rosbag2_storage_mcap`, `message_definition_cache.cpp`).
//!
//! The rig's own types come from `msgs/droplet_rig_msgs/msg/*.msg`; the
//! standard ones are copied from ROS 2 Jazzy's `common_interfaces`,
//! `rcl_interfaces` and `rosgraph_msgs`, comments left out and nested
//! types written with their package.

/// Each known type, `pkg/Type`, and its definition.
const DEFINITIONS: &[(&str, &str)] = &[
    ("builtin_interfaces/Time", "int32 sec\nuint32 nanosec\n"),
    (
        "std_msgs/Header",
        "builtin_interfaces/Time stamp\nstring frame_id\n",
    ),
    ("rosgraph_msgs/Clock", "builtin_interfaces/Time clock\n"),
    (
        "sensor_msgs/Image",
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data\n",
    ),
    (
        "sensor_msgs/RegionOfInterest",
        "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n",
    ),
    (
        "sensor_msgs/CameraInfo",
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\nfloat64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nsensor_msgs/RegionOfInterest roi\n",
    ),
    (
        "sensor_msgs/PointField",
        "uint8 INT8 = 1\nuint8 UINT8 = 2\nuint8 INT16 = 3\nuint8 UINT16 = 4\nuint8 INT32 = 5\nuint8 UINT32 = 6\nuint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n",
    ),
    (
        "sensor_msgs/PointCloud2",
        "std_msgs/Header header\nuint32 height\nuint32 width\nsensor_msgs/PointField[] fields\nbool is_bigendian\nuint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n",
    ),
    (
        "droplet_rig_msgs/AxialProfile",
        include_str!("../../msgs/droplet_rig_msgs/msg/AxialProfile.msg"),
    ),
    (
        "droplet_rig_msgs/Droplet",
        include_str!("../../msgs/droplet_rig_msgs/msg/Droplet.msg"),
    ),
    (
        "droplet_rig_msgs/FireTrigger",
        include_str!("../../msgs/droplet_rig_msgs/msg/FireTrigger.msg"),
    ),
    (
        "droplet_rig_msgs/LaserPulse",
        include_str!("../../msgs/droplet_rig_msgs/msg/LaserPulse.msg"),
    ),
    (
        "droplet_rig_msgs/SettingStatistics",
        include_str!("../../msgs/droplet_rig_msgs/msg/SettingStatistics.msg"),
    ),
    (
        "droplet_rig_msgs/ShellVelocities",
        include_str!("../../msgs/droplet_rig_msgs/msg/ShellVelocities.msg"),
    ),
    (
        "droplet_rig_msgs/TargetStatus",
        include_str!("../../msgs/droplet_rig_msgs/msg/TargetStatus.msg"),
    ),
];

const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
    "uint32", "int64", "uint64", "string", "wstring",
];

/// The definition of `pkg/Type` (or `pkg/msg/Type`) alone, if known.
pub fn own_definition(type_name: &str) -> Option<&'static str> {
    let short = short_name(type_name);
    DEFINITIONS
        .iter()
        .find(|(n, _)| *n == short)
        .map(|(_, d)| *d)
}

/// `pkg/msg/Type` → `pkg/Type`.
pub fn short_name(type_name: &str) -> String {
    type_name.replacen("/msg/", "/", 1)
}

/// The complex field types of a definition, as `pkg/Type` (a bare name is
/// in `package`), constants and comments skipped.
fn dependencies(definition: &str, package: &str) -> Vec<String> {
    definition
        .lines()
        .map(|l| l.split('#').next().unwrap_or("").trim())
        .filter(|l| !l.is_empty() && !l.contains('='))
        .filter_map(|l| l.split_whitespace().next())
        .map(|t| t.split('[').next().unwrap_or(t))
        .filter(|t| !PRIMITIVES.contains(t) && !t.starts_with("string<"))
        .map(|t| {
            if t.contains('/') {
                short_name(t)
            } else if t == "Header" {
                "std_msgs/Header".to_string()
            } else {
                format!("{package}/{t}")
            }
        })
        .collect()
}

/// The full `ros2msg` schema text of `pkg/msg/Type` in rosbag2's layout, or
/// the name of the first type it cannot resolve.
pub fn schema_text(type_name: &str) -> Result<String, String> {
    let short = short_name(type_name);
    let own = own_definition(&short).ok_or_else(|| short.clone())?;
    let mut text = own.trim_end().to_string();
    text.push('\n');
    let mut seen = vec![short.clone()];
    let mut stack: Vec<String> = dependencies(own, package_of(&short));
    stack.reverse();
    while let Some(dep) = stack.pop() {
        if seen.contains(&dep) {
            continue;
        }
        let def = own_definition(&dep).ok_or_else(|| dep.clone())?;
        text.push_str(&"=".repeat(80));
        text.push_str(&format!("\nMSG: {dep}\n{}\n", def.trim_end()));
        let mut next = dependencies(def, package_of(&dep));
        next.reverse();
        stack.extend(next);
        seen.push(dep);
    }
    Ok(text)
}

fn package_of(short: &str) -> &str {
    short.split('/').next().unwrap_or("")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_known_type_resolves_with_its_dependencies_once() {
        for (name, _) in DEFINITIONS {
            let full = name.replacen('/', "/msg/", 1);
            let text = schema_text(&full).unwrap_or_else(|t| panic!("{name}: {t} unresolved"));
            for line in text.lines().filter(|l| l.starts_with("MSG: ")) {
                assert_eq!(text.matches(line).count(), 1, "{name}: {line} twice");
            }
        }
        let pulse = schema_text("droplet_rig_msgs/msg/LaserPulse").unwrap();
        let header = pulse.find("MSG: std_msgs/Header").unwrap();
        let time = pulse.find("MSG: builtin_interfaces/Time").unwrap();
        assert!(header < time, "depth-first: Header, then its Time");
        assert!(pulse.starts_with("# One laser pulse"));
        let cloud = schema_text("sensor_msgs/msg/PointCloud2").unwrap();
        assert!(cloud.contains("MSG: sensor_msgs/PointField\n"));
        assert_eq!(schema_text("foo_msgs/msg/Bar"), Err("foo_msgs/Bar".into()));
    }
}
