//! Writing MCAP files as rosbag2's MCAP storage plugin does: profile
//! `ros2`, `ros2msg` schemas (`schemas`), `cdr` messages, channel metadata
//! with the offered QoS, zstd chunks, summary and indexes.
//!
//! Crash safety: a chunk is closed (and the file flushed) when it reaches
//! [`CHUNK_SIZE_BYTES`] or [`FLUSH_INTERVAL`] after the last close, so a
//! `kill -9` loses at most the open chunk: ≤ 256 KiB of messages, and
//! ≤ 1 s of them when [`Recorder::tick`] is called.

use super::RecordError;
use crate::interface::msgs::RosType;
use crate::interface::schemas::{schema_text, short_name};
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

/// Uncompressed bytes per chunk: the most a `kill -9` can lose.
pub const CHUNK_SIZE_BYTES: u64 = 256 * 1024;
/// A chunk stays open at most this long (when `tick` is called).
pub const FLUSH_INTERVAL: Duration = Duration::from_secs(1);
/// Name of the metadata record describing how a recording was made.
pub const METADATA_NAME: &str = "droplet_rig";

/// The offered QoS of every rig topic (reliable, volatile, keep-last 10),
/// as rosbag2 (Jazzy) writes `offered_qos_profiles`.
pub const OFFERED_QOS_YAML: &str = "- history: keep_last\n  depth: 10\n  reliability: reliable\n  durability: volatile\n  deadline:\n    sec: 9223372036\n    nsec: 854775807\n  lifespan:\n    sec: 9223372036\n    nsec: 854775807\n  liveliness: automatic\n  liveliness_lease_duration:\n    sec: 9223372036\n    nsec: 854775807\n  avoid_ros_namespace_conventions: false\n";

/// [`OFFERED_QOS_YAML`] with the depth and durability the rig's writers of
/// `type_name` use (`interface::msgs::offered_qos_of`; keep-last 10,
/// volatile for a type it does not know).
pub fn offered_qos_yaml(type_name: &str) -> String {
    let (depth, transient_local) =
        crate::interface::msgs::offered_qos_of(type_name).unwrap_or((10, false));
    OFFERED_QOS_YAML
        .replacen("depth: 10", &format!("depth: {depth}"), 1)
        .replacen(
            "durability: volatile",
            if transient_local {
                "durability: transient_local"
            } else {
                "durability: volatile"
            },
            1,
        )
}

/// How a recording was made: stored in the `droplet_rig` metadata record.
#[derive(Clone, Debug, Default)]
pub struct Provenance {
    /// The command line.
    pub command: String,
    /// The scene, shot or launch configuration, as text.
    pub config: String,
    /// Format of `config`: `yaml` or `json`.
    pub config_format: String,
    /// Fidelity level.
    pub fidelity: String,
    /// Random seed of the instruments.
    pub seed: u64,
}

impl Provenance {
    fn to_map(&self) -> BTreeMap<String, String> {
        BTreeMap::from([
            ("software".into(), "droplet-rig".into()),
            ("software_version".into(), env!("CARGO_PKG_VERSION").into()),
            ("command".into(), self.command.clone()),
            ("config".into(), self.config.clone()),
            ("config_format".into(), self.config_format.clone()),
            ("fidelity".into(), self.fidelity.clone()),
            ("seed".into(), self.seed.to_string()),
        ])
    }
}

/// Which topics a recorder takes.
#[derive(Clone, Debug, PartialEq)]
pub enum TopicFilter {
    /// Every topic.
    All,
    /// Only these (full ROS names).
    Only(BTreeSet<String>),
}

impl TopicFilter {
    /// From a list: empty or containing `all` means every topic.
    pub fn from_list(topics: &[String]) -> Self {
        if topics.is_empty() || topics.iter().any(|t| t == "all") {
            TopicFilter::All
        } else {
            TopicFilter::Only(topics.iter().cloned().collect())
        }
    }
    /// Whether `topic` is taken.
    pub fn wants(&self, topic: &str) -> bool {
        match self {
            TopicFilter::All => true,
            TopicFilter::Only(s) => s.contains(topic),
        }
    }
}

/// What a finished recording holds.
#[derive(Clone, Debug, serde::Serialize)]
pub struct RecordingSummary {
    /// The file.
    pub path: PathBuf,
    /// Messages written.
    pub messages: u64,
    /// CDR bytes written (before compression).
    pub payload_bytes: u64,
}

/// A ROS 2 MCAP recording being written.
pub struct Recorder {
    writer: mcap::Writer<BufWriter<File>>,
    channels: HashMap<String, u16>,
    filter: TopicFilter,
    sequence: u32,
    last_close: Instant,
    messages: u64,
    payload_bytes: u64,
    path: PathBuf,
}

/// A recorder shared by the publishers of one process.
pub type SharedRecorder = Arc<Mutex<Recorder>>;

/// Nanoseconds since the Unix epoch, now.
pub fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_nanos() as u64)
        .unwrap_or(0)
}

/// `DIR/PREFIX-YYYYMMDDTHHMMSSZ.mcap` for the current UTC time.
pub fn timestamped_path(dir: &Path, prefix: &str) -> PathBuf {
    let stamp = humantime::format_rfc3339_seconds(SystemTime::now())
        .to_string()
        .replace([':', '-'], "");
    dir.join(format!("{prefix}-{stamp}.mcap"))
}

/// The CDR bytes of a message as ROS 2 sends them: the 4-byte
/// encapsulation header (CDR, little endian) and the payload.
pub fn cdr_bytes<M: serde::Serialize>(msg: &M) -> Result<Vec<u8>, RecordError> {
    crate::interface::cdr::encode_cdr(msg).map_err(RecordError::Encode)
}

impl Recorder {
    /// Create `path` (and its directory) and write the provenance record.
    pub fn create(
        path: &Path,
        provenance: &Provenance,
        filter: TopicFilter,
    ) -> Result<Self, RecordError> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| RecordError::io(dir, e))?;
        }
        let file = File::create(path).map_err(|e| RecordError::io(path, e))?;
        let mut writer = mcap::WriteOptions::new()
            .profile("ros2")
            .library(concat!("droplet-rig ", env!("CARGO_PKG_VERSION")))
            .compression(Some(mcap::Compression::Zstd))
            .chunk_size(Some(CHUNK_SIZE_BYTES))
            .create(BufWriter::new(file))?;
        writer.write_metadata(&mcap::records::Metadata {
            name: METADATA_NAME.into(),
            metadata: provenance.to_map(),
        })?;
        Ok(Recorder {
            writer,
            channels: HashMap::new(),
            filter,
            sequence: 0,
            last_close: Instant::now(),
            messages: 0,
            payload_bytes: 0,
            path: path.to_path_buf(),
        })
    }

    /// Whether this recorder takes `topic`.
    pub fn wants(&self, topic: &str) -> bool {
        self.filter.wants(topic)
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Record `msg` on `topic` at `log_time_ns` (if the filter takes it).
    pub fn record<M: RosType + serde::Serialize>(
        &mut self,
        topic: &str,
        msg: &M,
        log_time_ns: u64,
    ) -> Result<(), RecordError> {
        if !self.wants(topic) {
            return Ok(());
        }
        let data = cdr_bytes(msg)?;
        self.record_cdr(topic, M::TYPE_NAME, &data, log_time_ns)
    }

    /// Record CDR bytes of type `pkg/msg/Type` on `topic`, received and
    /// published at `log_time_ns`.
    pub fn record_cdr(
        &mut self,
        topic: &str,
        type_name: &str,
        data: &[u8],
        log_time_ns: u64,
    ) -> Result<(), RecordError> {
        self.record_cdr_sent(topic, type_name, data, log_time_ns, log_time_ns)
    }

    /// Record CDR bytes received at `log_time_ns` that the publisher sent
    /// at `publish_time_ns` (its DDS source timestamp), as rosbag2 does.
    pub fn record_cdr_sent(
        &mut self,
        topic: &str,
        type_name: &str,
        data: &[u8],
        log_time_ns: u64,
        publish_time_ns: u64,
    ) -> Result<(), RecordError> {
        if !self.wants(topic) {
            return Ok(());
        }
        let channel_id = self.channel(topic, type_name)?;
        self.writer.write_to_known_channel(
            &mcap::records::MessageHeader {
                channel_id,
                sequence: self.sequence,
                log_time: log_time_ns,
                publish_time: publish_time_ns,
            },
            data,
        )?;
        self.sequence = self.sequence.wrapping_add(1);
        self.messages += 1;
        self.payload_bytes += data.len() as u64;
        Ok(())
    }

    fn channel(&mut self, topic: &str, type_name: &str) -> Result<u16, RecordError> {
        if let Some(id) = self.channels.get(topic) {
            return Ok(*id);
        }
        let text = schema_text(type_name).map_err(|t| RecordError::UnknownType {
            topic: topic.into(),
            type_name: t,
        })?;
        let schema_name = short_name(type_name).replacen('/', "/msg/", 1);
        let schema = self
            .writer
            .add_schema(&schema_name, "ros2msg", text.as_bytes())?;
        let metadata = BTreeMap::from([(
            "offered_qos_profiles".to_string(),
            offered_qos_yaml(type_name),
        )]);
        let id = self.writer.add_channel(schema, topic, "cdr", &metadata)?;
        self.channels.insert(topic.into(), id);
        Ok(id)
    }

    /// Close the open chunk if it is older than [`FLUSH_INTERVAL`].
    pub fn tick(&mut self) -> Result<(), RecordError> {
        if self.last_close.elapsed() >= FLUSH_INTERVAL {
            self.writer.flush()?;
            self.last_close = Instant::now();
        }
        Ok(())
    }

    /// Write the summary and indexes and close the file (later messages are
    /// refused by the MCAP writer).
    pub fn finish(&mut self) -> Result<RecordingSummary, RecordError> {
        self.writer.finish()?;
        Ok(RecordingSummary {
            path: self.path.clone(),
            messages: self.messages,
            payload_bytes: self.payload_bytes,
        })
    }
}

#[cfg(test)]
mod qos_tests {
    use super::offered_qos_yaml;

    /// The recorded QoS is the one the rig's writers offer: statuses keep
    /// 1000 and are transient local, pulses keep 1000 volatile, images 10.
    #[test]
    fn offered_qos_profiles_follow_the_writers_of_each_type() {
        let status = offered_qos_yaml("droplet_rig_msgs/msg/TargetStatus");
        assert!(status.contains("depth: 1000") && status.contains("durability: transient_local"));
        let pulse = offered_qos_yaml("droplet_rig_msgs/msg/LaserPulse");
        assert!(pulse.contains("depth: 1000") && pulse.contains("durability: volatile"));
        let image = offered_qos_yaml("sensor_msgs/msg/Image");
        assert!(image.contains("depth: 10\n") && image.contains("durability: volatile"));
    }
}
