//! Rust mirrors of the ROS 2 messages the rig publishes and the services it
//! offers. Field names, types and order equal the `.msg`/`.srv` files in
//! `msgs/droplet_rig_msgs` and the standard packages (checked by
//! `tests/msgs.rs`); CDR serialises structs positionally, so the order is
//! the wire format.

use serde::{Deserialize, Serialize};

/// `builtin_interfaces/Time`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Time {
    /// Seconds.
    pub sec: i32,
    /// Nanoseconds within the second.
    pub nanosec: u32,
}

impl Time {
    /// From seconds (s ≥ 0).
    pub fn from_secs_f64(t: f64) -> Self {
        let sec = t.floor();
        Time {
            sec: sec as i32,
            nanosec: ((t - sec) * 1e9).round().min(999_999_999.0) as u32,
        }
    }
    /// As seconds.
    pub fn as_secs_f64(&self) -> f64 {
        self.sec as f64 + 1e-9 * self.nanosec as f64
    }
}

/// `std_msgs/Header`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// Time stamp.
    pub stamp: Time,
    /// Coordinate frame.
    pub frame_id: String,
}

/// `droplet_rig_msgs/Droplet`: a droplet reaching the focus.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Droplet {
    /// Header.
    pub header: Header,
    /// Sequence number in the stream.
    pub droplet_id: u64,
    /// Diameter (m).
    pub diameter_m: f64,
    /// Fall velocity (m/s).
    pub velocity_m_s: f64,
    /// Offset of the centre from the focus, perpendicular to the beam (m).
    pub offset_x_m: f64,
    /// Offset of the centre from the focus, perpendicular to the beam (m).
    pub offset_y_m: f64,
}

/// `droplet_rig_msgs/LaserPulse`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LaserPulse {
    /// Header.
    pub header: Header,
    /// Shot number.
    pub shot_id: u64,
    /// The droplet it hit.
    pub droplet_id: u64,
    /// Energy on target (J).
    pub energy_j: f64,
    /// Wavelength (m).
    pub wavelength_m: f64,
    /// Duration (s).
    pub duration_s: f64,
    /// Focal FWHM diameter (m).
    pub focal_diameter_m: f64,
    /// I_L = 4E/(τπD_L²) (W/m²).
    pub intensity_w_m2: f64,
    /// Peak fluence at the droplet given the offset (J/m²).
    pub fluence_on_droplet_j_m2: f64,
    /// Beam-axis offset from the droplet centre (m).
    pub pointing_offset_m: f64,
    /// `POLARIZATION_IGNORED` (0), `_LINEAR` (1) or `_CIRCULAR` (2).
    pub polarization: u8,
    /// E-field angle from +y towards +z (rad, [0, π)); 0 unless linear.
    pub e_field_angle_rad: f64,
}

impl LaserPulse {
    /// The seed's cos θ deposition.
    pub const POLARIZATION_IGNORED: u8 = 0;
    /// Linear, E at `e_field_angle_rad`.
    pub const POLARIZATION_LINEAR: u8 = 1;
    /// Circular.
    pub const POLARIZATION_CIRCULAR: u8 = 2;
}

/// `droplet_rig_msgs/ShellVelocities`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ShellVelocities {
    /// Header.
    pub header: Header,
    /// Shot number.
    pub shot_id: u64,
    /// Front transverse (m/s).
    pub front_transverse_m_s: f64,
    /// Rear longitudinal (m/s).
    pub rear_longitudinal_m_s: f64,
    /// Converged in time.
    pub converged: bool,
    /// Central cavitation.
    pub cavitation: bool,
    /// Rear spall.
    pub spall: bool,
    /// Half-angle of the rear cap that drives the rear shell (rad; where
    /// the rear layer's speed is half-way between rear and front, else the
    /// cracked cap); 0 without spall.
    pub rear_cap_half_angle_rad: f64,
    /// Mass fraction in the thick equatorial band (0–1).
    pub ring_mass_fraction: f64,
    /// The rear half's thinnest wall over the mean wall, where it breaks
    /// ((0, 2]; 0: not measured, the mean).
    pub rear_thinnest_wall_ratio: f64,
    /// The same for the front half.
    pub front_thinnest_wall_ratio: f64,
    /// Front rim's transverse contrast along/across E, [−1, 1]; 0 unless
    /// linearly polarised.
    pub front_azimuthal_contrast: f64,
    /// The same for the rear rim, just behind the equator, [−1, 1].
    pub rear_azimuthal_contrast: f64,
    /// E-field angle from +y towards +z (rad, [0, π)).
    pub e_field_angle_rad: f64,
    /// The geometry the shot ran in: `axisymmetric`, `quarter` or `full`
    /// (`droplet::setup::Symmetry`).
    pub geometry: String,
}

/// `droplet_rig_msgs/AxialProfile`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AxialProfile {
    /// Header.
    pub header: Header,
    /// Shot number.
    pub shot_id: u64,
    /// t* = c0 t / R.
    pub t_star: f64,
    /// x/R.
    pub x_over_r: Vec<f64>,
    /// Pressure (Pa).
    pub pressure_pa: Vec<f64>,
    /// v_x (m/s).
    pub velocity_m_s: Vec<f64>,
    /// Density (kg/m³).
    pub density_kg_m3: Vec<f64>,
}

/// `droplet_rig_msgs/TargetStatus`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TargetStatus {
    /// Header.
    pub header: Header,
    /// Shot number.
    pub shot_id: u64,
    /// idle, running, done or failed.
    pub state: String,
    /// 0..1.
    pub progress: f64,
    /// Detail.
    pub message: String,
}

/// `droplet_rig_msgs/SettingStatistics`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SettingStatistics {
    /// Header.
    pub header: Header,
    /// Energy setting (J).
    pub energy_j: f64,
    /// Camera delay (s).
    pub delay_s: f64,
    /// Samples.
    pub samples: u32,
    /// Mean front transverse (m/s).
    pub front_transverse_mean_m_s: f64,
    /// Standard deviation (m/s).
    pub front_transverse_std_m_s: f64,
    /// Mean rear longitudinal (m/s).
    pub rear_longitudinal_mean_m_s: f64,
    /// Standard deviation (m/s).
    pub rear_longitudinal_std_m_s: f64,
}

/// `droplet_rig_msgs/FireTrigger`: trigger by topic.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FireTrigger {
    /// Energy on target (J).
    pub energy_j: f64,
}

/// `rosgraph_msgs/Clock`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Clock {
    /// The simulated time.
    pub clock: Time,
}

/// `sensor_msgs/Image`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Image {
    /// Header.
    pub header: Header,
    /// Rows.
    pub height: u32,
    /// Columns.
    pub width: u32,
    /// Pixel encoding, e.g. `mono8`.
    pub encoding: String,
    /// Byte order of multi-byte pixels.
    pub is_bigendian: u8,
    /// Bytes per row.
    pub step: u32,
    /// Pixels, row-major.
    pub data: Vec<u8>,
}

/// `sensor_msgs/RegionOfInterest`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RegionOfInterest {
    /// Left column.
    pub x_offset: u32,
    /// Top row.
    pub y_offset: u32,
    /// Rows.
    pub height: u32,
    /// Columns.
    pub width: u32,
    /// Rectify the region.
    pub do_rectify: bool,
}

/// `sensor_msgs/CameraInfo`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CameraInfo {
    /// Header.
    pub header: Header,
    /// Rows.
    pub height: u32,
    /// Columns.
    pub width: u32,
    /// Distortion model name.
    pub distortion_model: String,
    /// Distortion coefficients.
    pub d: Vec<f64>,
    /// Intrinsics, row-major 3×3.
    pub k: [f64; 9],
    /// Rectification, row-major 3×3.
    pub r: [f64; 9],
    /// Projection, row-major 3×4.
    pub p: [f64; 12],
    /// Binning.
    pub binning_x: u32,
    /// Binning.
    pub binning_y: u32,
    /// Region of interest.
    pub roi: RegionOfInterest,
}

/// `sensor_msgs/PointField`: one field of a point cloud's points.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PointField {
    /// Field name (`x`, `y`, `z`, `radius`).
    pub name: String,
    /// Byte offset in the point.
    pub offset: u32,
    /// Data type: 7 is FLOAT32.
    pub datatype: u8,
    /// Elements in the field.
    pub count: u32,
}

/// `sensor_msgs/PointCloud2`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PointCloud2 {
    /// Header.
    pub header: Header,
    /// Rows (1 for an unordered cloud).
    pub height: u32,
    /// Points per row.
    pub width: u32,
    /// Layout of a point.
    pub fields: Vec<PointField>,
    /// Byte order.
    pub is_bigendian: bool,
    /// Bytes per point.
    pub point_step: u32,
    /// Bytes per row.
    pub row_step: u32,
    /// Points.
    pub data: Vec<u8>,
    /// No invalid points.
    pub is_dense: bool,
}

/// `droplet_rig_msgs/srv/Fire` request.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FireRequest {
    /// Energy on target (J).
    pub energy_j: f64,
}

/// `droplet_rig_msgs/srv/Fire` response.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FireResponse {
    /// Whether the laser was armed.
    pub accepted: bool,
    /// Shot number when accepted.
    pub shot_id: u64,
    /// Why a request was refused, with the allowed range.
    pub message: String,
}

/// A ROS 2 message type and its full name, `pkg/msg/Type` (the DDS type
/// name and the MCAP schema name derive from it).
pub trait RosType: ros2_client::Message {
    /// `pkg/msg/Type`.
    const TYPE_NAME: &'static str;
    /// Keep-last depth of the rig's writers and readers of this type. The
    /// events a client counts (statuses, pulses, shells, droplets, triggers)
    /// keep 1000: a reliable keep-last writer may overwrite a sample its
    /// readers have not acknowledged yet, and with 10 a stopping rig's burst
    /// of statuses lost an `accepted` one under load (tests/accounting.rs).
    /// Streams where only the latest matters (images, clouds, profiles, the
    /// clock) keep 10.
    const HISTORY_DEPTH: usize = 10;
    /// Whether the rig's writers keep their history for late and returning
    /// readers (transient local): only the shot statuses, which a client
    /// reconciles against its accepted shots. (Pulses and droplets are
    /// commands to the instruments downstream, which must not act on old
    /// ones after a restart.)
    const TRANSIENT_LOCAL: bool = false;
}

macro_rules! ros_message {
    ($($t:ty => $name:literal $(, depth $depth:expr)? $(, transient_local $tl:literal)?);* $(;)?) => { $(
        impl ros2_client::Message for $t {}
        impl RosType for $t {
            const TYPE_NAME: &'static str = $name;
            $(const HISTORY_DEPTH: usize = $depth;)?
            $(const TRANSIENT_LOCAL: bool = $tl;)?
        }
    )*
        /// The keep-last depth and durability (transient local or not) of
        /// the rig's writers of `type_name` (`pkg/msg/Type`), as the
        /// recorder writes them in `offered_qos_profiles`.
        pub fn offered_qos_of(type_name: &str) -> Option<(usize, bool)> {
            match type_name {
                $($name => Some((<$t as RosType>::HISTORY_DEPTH, <$t as RosType>::TRANSIENT_LOCAL)),)*
                _ => None,
            }
        }
    };
}

/// The keep-last depth of an event stream ([`RosType::HISTORY_DEPTH`]).
pub const EVENT_HISTORY_DEPTH: usize = 1000;
ros_message!(
    Image => "sensor_msgs/msg/Image";
    CameraInfo => "sensor_msgs/msg/CameraInfo";
    RegionOfInterest => "sensor_msgs/msg/RegionOfInterest";
    PointField => "sensor_msgs/msg/PointField";
    PointCloud2 => "sensor_msgs/msg/PointCloud2";
    Time => "builtin_interfaces/msg/Time";
    Header => "std_msgs/msg/Header";
    Droplet => "droplet_rig_msgs/msg/Droplet", depth EVENT_HISTORY_DEPTH;
    LaserPulse => "droplet_rig_msgs/msg/LaserPulse", depth EVENT_HISTORY_DEPTH;
    ShellVelocities => "droplet_rig_msgs/msg/ShellVelocities", depth EVENT_HISTORY_DEPTH;
    AxialProfile => "droplet_rig_msgs/msg/AxialProfile";
    TargetStatus => "droplet_rig_msgs/msg/TargetStatus", depth EVENT_HISTORY_DEPTH, transient_local true;
    SettingStatistics => "droplet_rig_msgs/msg/SettingStatistics", depth EVENT_HISTORY_DEPTH;
    FireTrigger => "droplet_rig_msgs/msg/FireTrigger", depth EVENT_HISTORY_DEPTH;
    Clock => "rosgraph_msgs/msg/Clock";
    FireRequest => "droplet_rig_msgs/srv/Fire_Request";
    FireResponse => "droplet_rig_msgs/srv/Fire_Response";
);

/// A header stamped `t_s` (simulated seconds) in `frame`.
pub fn header(t_s: f64, frame: &str) -> Header {
    Header {
        stamp: Time::from_secs_f64(t_s),
        frame_id: frame.into(),
    }
}
