//! MCAP recordings in the rosbag2 layout: writing (`writer`), reading,
//! inspecting and recovering (`reader`), and the `ros2msg` schemas
//! (`schemas`). No DDS here: the ROS 2 side (recording another process's
//! rig, replay) lives in `ros::bag`.

pub mod reader;
mod salvage;
pub mod shot;
pub mod writer;

pub use reader::{Inspection, RecordedMessage, RecoveryReport, inspect, read_messages, recover};
pub use writer::{Provenance, Recorder, RecordingSummary, SharedRecorder, TopicFilter};

use std::path::Path;

/// Why a recording could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// The MCAP library refused the file or a record.
    #[error("MCAP: {0}")]
    Mcap(#[from] mcap::McapError),
    /// The file is not a ROS 2 recording.
    #[error("{0}")]
    NotRos2(String),
    /// The file has no summary (it was not finished).
    #[error("{0}")]
    Unfinished(String),
    /// A message type without a known definition.
    #[error("topic {topic}: no message definition for {type_name}")]
    UnknownType {
        /// The topic.
        topic: String,
        /// The type.
        type_name: String,
    },
    /// CDR encoding failed.
    #[error("CDR encoding: {0}")]
    Encode(String),
    /// A message could not be made from its input (e.g. a camera out of range).
    #[error("{0}")]
    Input(String),
}

impl RecordError {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        RecordError::Io {
            path: path.display().to_string(),
            source,
        }
    }
}

/// A test recording of `n` clock and trigger pairs at 10 ms (several
/// chunks for n in the thousands).
#[cfg(test)]
pub(crate) fn sample_recording(path: &Path, n: u64) -> RecordingSummary {
    use crate::interface::msgs::{Clock, FireTrigger, Time};
    let mut r = Recorder::create(
        path,
        &Provenance {
            command: "test".into(),
            config: "launch: {seed: 3}\n".into(),
            config_format: "yaml".into(),
            fidelity: "preview".into(),
            seed: 3,
        },
        TopicFilter::All,
    )
    .unwrap();
    for k in 0..n {
        let t = 1_000_000_000 + k * 10_000_000;
        r.record(
            "/clock",
            &Clock {
                clock: Time::from_secs_f64(k as f64 * 0.01),
            },
            t,
        )
        .unwrap();
        r.record(
            "/rig/laser/trigger",
            &FireTrigger {
                energy_j: 1e-3 + k as f64 * 1e-6,
            },
            t,
        )
        .unwrap();
    }
    r.finish().unwrap()
}
