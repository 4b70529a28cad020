//! The Rust message types mirror the interface package exactly: for every
//! `.msg` and `.srv` file, field names, types and order must match.

mod common;

use droplet_rig::interface::msgs::*;
use serde_reflection::{ContainerFormat, Format, Registry, Tracer, TracerConfig};

/// (type, name) pairs of a ROS 2 interface definition, comments and
/// constants left out.
fn parse_fields(text: &str) -> Vec<(String, String)> {
    text.lines()
        .map(|l| l.split('#').next().unwrap().trim())
        .filter(|l| !l.is_empty() && !l.contains('='))
        .map(|l| {
            let mut it = l.split_whitespace();
            (
                it.next().unwrap().to_string(),
                it.next().expect("field name").to_string(),
            )
        })
        .collect()
}

/// The serde format a ROS 2 field type maps to.
fn ros_to_format(t: &str) -> Format {
    if let Some(inner) = t.strip_suffix("[]") {
        return Format::Seq(Box::new(ros_to_format(inner)));
    }
    if let Some((inner, n)) = t.strip_suffix(']').and_then(|x| x.split_once('[')) {
        return Format::TupleArray {
            content: Box::new(ros_to_format(inner)),
            size: n.parse().unwrap(),
        };
    }
    match t {
        "float64" => Format::F64,
        "float32" => Format::F32,
        "uint64" => Format::U64,
        "uint32" => Format::U32,
        "int32" => Format::I32,
        "uint8" => Format::U8,
        "bool" => Format::Bool,
        "string" => Format::Str,
        "std_msgs/Header" | "Header" => Format::TypeName("Header".into()),
        "builtin_interfaces/Time" => Format::TypeName("Time".into()),
        other => Format::TypeName(other.rsplit('/').next().unwrap().to_string()),
    }
}

fn registry() -> Registry {
    let mut tracer = Tracer::new(TracerConfig::default());
    let samples = serde_reflection::Samples::new();
    macro_rules! trace {
        ($($t:ty),*) => { $( tracer.trace_type::<$t>(&samples).unwrap(); )* };
    }
    trace!(
        Time,
        Header,
        Droplet,
        LaserPulse,
        ShellVelocities,
        AxialProfile,
        TargetStatus,
        SettingStatistics,
        FireTrigger,
        Clock,
        Image,
        CameraInfo,
        RegionOfInterest,
        PointField,
        PointCloud2,
        FireRequest,
        FireResponse
    );
    tracer.registry().unwrap()
}

fn mirrors(registry: &Registry, rust_name: &str, definition: &str) -> Result<(), String> {
    let Some(ContainerFormat::Struct(fields)) = registry.get(rust_name) else {
        return Err(format!("{rust_name} is not a traced struct"));
    };
    let got: Vec<(String, Format)> = fields
        .iter()
        .map(|f| (f.name.clone(), f.value.clone()))
        .collect();
    let want: Vec<(String, Format)> = parse_fields(definition)
        .iter()
        .map(|(t, n)| (n.clone(), ros_to_format(t)))
        .collect();
    if got == want {
        Ok(())
    } else {
        Err(format!(
            "{rust_name}: Rust {got:?}\n  vs definition {want:?}"
        ))
    }
}

fn assert_mirrors(registry: &Registry, rust_name: &str, definition: &str, what: &str) {
    if let Err(e) = mirrors(registry, rust_name, definition) {
        panic!("{rust_name} does not mirror {what}: {e}");
    }
}

#[test]
fn rust_types_mirror_every_msg_and_srv_file() {
    let reg = registry();
    let pkg = common::package_root().join("msgs/droplet_rig_msgs");
    let mut checked = 0;
    for entry in std::fs::read_dir(pkg.join("msg")).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_stem().unwrap().to_str().unwrap().to_string();
        assert_mirrors(
            &reg,
            &name,
            &std::fs::read_to_string(&path).unwrap(),
            &path.display().to_string(),
        );
        checked += 1;
    }
    for entry in std::fs::read_dir(pkg.join("srv")).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_stem().unwrap().to_str().unwrap().to_string();
        let text = std::fs::read_to_string(&path).unwrap();
        let (req, resp) = text.split_once("\n---\n").expect("a .srv has a --- line");
        assert_mirrors(
            &reg,
            &format!("{name}Request"),
            req,
            &format!("{} (request)", path.display()),
        );
        assert_mirrors(
            &reg,
            &format!("{name}Response"),
            resp,
            &format!("{} (response)", path.display()),
        );
        checked += 2;
    }
    assert!(checked >= 8);
    // The standard types, as defined by ROS 2 (std_msgs/Header, builtin_interfaces/Time).
    assert_mirrors(
        &reg,
        "Header",
        "builtin_interfaces/Time stamp\nstring frame_id",
        "std_msgs/Header",
    );
    assert_mirrors(
        &reg,
        "Time",
        "int32 sec\nuint32 nanosec",
        "builtin_interfaces/Time",
    );
    assert_mirrors(
        &reg,
        "Clock",
        "builtin_interfaces/Time clock",
        "rosgraph_msgs/Clock",
    );
    // sensor_msgs, as in common_interfaces (jazzy), constants left out.
    for (name, def) in [
        (
            "Image",
            "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\nuint8[] data",
        ),
        (
            "RegionOfInterest",
            "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify",
        ),
        (
            "CameraInfo",
            "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\nfloat64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\nRegionOfInterest roi",
        ),
        (
            "PointField",
            "uint8 INT8 = 1\nstring name\nuint32 offset\nuint8 datatype\nuint32 count",
        ),
        (
            "PointCloud2",
            "std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\nuint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense",
        ),
    ] {
        assert_mirrors(&reg, name, def, &format!("sensor_msgs/{name}"));
    }
}

#[test]
fn every_message_is_listed_in_cmakelists() {
    let pkg = common::package_root().join("msgs/droplet_rig_msgs");
    let cmake = std::fs::read_to_string(pkg.join("CMakeLists.txt")).unwrap();
    assert!(cmake.contains("rosidl_generate_interfaces"));
    for dir in ["msg", "srv"] {
        for entry in std::fs::read_dir(pkg.join(dir)).unwrap() {
            let f = entry.unwrap().file_name().into_string().unwrap();
            assert!(
                cmake.contains(&format!("\"{dir}/{f}\"")),
                "{dir}/{f} missing from CMakeLists.txt"
            );
        }
    }
    let xml = std::fs::read_to_string(pkg.join("package.xml")).unwrap();
    assert!(
        xml.contains("<name>droplet_rig_msgs</name>") && xml.contains("rosidl_interface_packages")
    );
}

#[test]
fn the_mirror_check_catches_a_swapped_field() {
    // Guard against a vacuous comparison: a definition with two fields
    // swapped must not match.
    let reg = registry();
    let swapped = "std_msgs/Header header\nuint64 shot_id\nfloat64 rear_longitudinal_m_s\nfloat64 front_transverse_m_s\nbool converged\nbool cavitation\nbool spall";
    assert!(mirrors(&reg, "ShellVelocities", swapped).is_err());
    let shipped = std::fs::read_to_string(
        common::package_root().join("msgs/droplet_rig_msgs/msg/ShellVelocities.msg"),
    )
    .unwrap();
    assert!(mirrors(&reg, "ShellVelocities", &shipped).is_ok());
}
