//! Reading recordings: `info` (summary, topics, provenance), the messages
//! in order (for replay; every chunk's CRC checked), and `recover` (every
//! chunk of a damaged file that passes its CRC, [`super::salvage`],
//! rewritten with a fresh summary and indexes).

use super::RecordError;
use super::writer::{METADATA_NAME, Provenance, Recorder, RecordingSummary, TopicFilter};
use mcap::read::Options;
use std::collections::BTreeMap;
use std::path::Path;

/// One topic of a recording.
#[derive(Clone, Debug, serde::Serialize)]
pub struct TopicInfo {
    /// Topic name.
    pub topic: String,
    /// `pkg/msg/Type`.
    pub type_name: String,
    /// Messages on it.
    pub messages: u64,
}

/// What `droplet-rig info` prints.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Inspection {
    /// MCAP profile.
    pub profile: String,
    /// Writing library.
    pub library: String,
    /// Topics, sorted by name.
    pub topics: Vec<TopicInfo>,
    /// All messages.
    pub messages: u64,
    /// First and last log time (ns since the epoch).
    pub start_ns: u64,
    /// Last log time (ns).
    pub end_ns: u64,
    /// Chunks.
    pub chunks: u32,
    /// Metadata records by name.
    pub metadata: BTreeMap<String, BTreeMap<String, String>>,
}

impl Inspection {
    /// Duration from the first to the last message (s).
    pub fn duration_s(&self) -> f64 {
        self.end_ns.saturating_sub(self.start_ns) as f64 * 1e-9
    }
}

/// A message read back.
#[derive(Clone, Debug)]
pub struct RecordedMessage {
    /// Topic.
    pub topic: String,
    /// `pkg/msg/Type` (the schema name).
    pub type_name: String,
    /// Log time (ns since the epoch).
    pub log_time_ns: u64,
    /// CDR bytes with their encapsulation header.
    pub data: Vec<u8>,
}

/// Read a whole file.
pub fn read_file(path: &Path) -> Result<Vec<u8>, RecordError> {
    std::fs::read(path).map_err(|e| RecordError::io(path, e))
}

/// The header record (profile, library) of an MCAP file; `NotRos2` for
/// anything that does not start like one.
fn header(buf: &[u8]) -> Result<mcap::records::Header, RecordError> {
    let not_mcap = || {
        RecordError::NotRos2(
            "not an MCAP file: it does not start with the MCAP magic bytes and a header record"
                .into(),
        )
    };
    let mut r = mcap::read::LinearReader::new_with_options(buf, Options::IgnoreEndMagic.into())
        .map_err(|_| not_mcap())?;
    match r.next() {
        Some(Ok(mcap::records::Record::Header(h))) => Ok(h),
        _ => Err(not_mcap()),
    }
}

/// Refuse files whose profile is not `ros2`.
fn require_ros2(h: &mcap::records::Header) -> Result<(), RecordError> {
    if h.profile == "ros2" {
        Ok(())
    } else {
        Err(RecordError::NotRos2(format!(
            "MCAP profile is {:?}, not \"ros2\": not a ROS 2 recording",
            h.profile
        )))
    }
}

/// Every metadata record reachable by a linear read (stops at damage).
fn metadata_records(buf: &[u8]) -> BTreeMap<String, BTreeMap<String, String>> {
    let mut out = BTreeMap::new();
    if let Ok(r) = mcap::read::LinearReader::new_with_options(buf, Options::IgnoreEndMagic.into()) {
        for rec in r {
            match rec {
                Ok(mcap::records::Record::Metadata(m)) => {
                    out.insert(m.name, m.metadata);
                }
                Ok(_) => {}
                Err(_) => break,
            }
        }
    }
    out
}

/// Summary, topics and provenance of a finished ROS 2 recording.
pub fn inspect(buf: &[u8]) -> Result<Inspection, RecordError> {
    let h = header(buf)?;
    require_ros2(&h)?;
    let summary = mcap::Summary::read(buf)
        .map_err(|e| RecordError::Unfinished(format!(
            "the file has no readable summary ({e}); it was probably not finished: `droplet-rig recover` rebuilds it"
        )))?
        .ok_or_else(|| RecordError::Unfinished(
            "the file has no summary; it was not finished: `droplet-rig recover` rebuilds it".into(),
        ))?;
    let stats = summary.stats.clone().unwrap_or_default();
    let mut topics: Vec<TopicInfo> = summary
        .channels
        .iter()
        .map(|(id, c)| TopicInfo {
            topic: c.topic.clone(),
            type_name: c
                .schema
                .as_ref()
                .map(|s| s.name.clone())
                .unwrap_or_default(),
            messages: stats.channel_message_counts.get(id).copied().unwrap_or(0),
        })
        .collect();
    topics.sort_by(|a, b| a.topic.cmp(&b.topic));
    Ok(Inspection {
        profile: h.profile,
        library: h.library,
        topics,
        messages: stats.message_count,
        start_ns: stats.message_start_time,
        end_ns: stats.message_end_time,
        chunks: stats.chunk_count,
        metadata: metadata_records(buf),
    })
}

/// Every message of a ROS 2 recording in file order, reading linearly; an
/// error names what is damaged (use `recover` on such a file).
pub fn read_messages(buf: &[u8]) -> Result<Vec<RecordedMessage>, RecordError> {
    let h = header(buf)?;
    require_ros2(&h)?;
    let (messages, error) = linear_messages(buf);
    match error {
        Some(e) => Err(RecordError::Unfinished(format!(
            "damaged after {} messages ({e}); `droplet-rig recover` keeps every complete chunk",
            messages.len()
        ))),
        None => Ok(messages),
    }
}

/// The messages a linear read reaches, and the error that stopped it.
fn linear_messages(buf: &[u8]) -> (Vec<RecordedMessage>, Option<mcap::McapError>) {
    let mut out = Vec::new();
    let options = Options::IgnoreEndMagic | Options::ValidateChunkCrcs;
    let stream = match mcap::MessageStream::new_with_options(buf, options) {
        Ok(s) => s,
        Err(e) => return (out, Some(e)),
    };
    for m in stream {
        match m {
            Ok(m) => out.push(RecordedMessage {
                topic: m.channel.topic.clone(),
                type_name: m
                    .channel
                    .schema
                    .as_ref()
                    .map(|s| s.name.clone())
                    .unwrap_or_default(),
                log_time_ns: m.log_time,
                data: m.data.into_owned(),
            }),
            Err(e) => return (out, Some(e)),
        }
    }
    (out, None)
}

/// What `recover` kept and what it left out.
#[derive(Clone, Debug, serde::Serialize)]
pub struct RecoveryReport {
    /// Messages kept (every message of every chunk that passed its CRC).
    pub messages_kept: u64,
    /// Chunks kept.
    pub chunks_kept: u64,
    /// What was left out and why (byte offsets in the damaged file): chunks
    /// that failed their CRC or did not decompress, stretches skipped to
    /// the next good chunk, a record cut off at the end.
    pub dropped: Vec<String>,
    /// The rebuilt file.
    pub output: RecordingSummary,
}

/// Rebuild `out` from every chunk of the damaged recording `buf` that
/// passes its CRC ([`super::salvage`]), with its provenance and a fresh
/// summary and indexes. The file is written beside `out` under a
/// temporary name and renamed over it at the end, so a failure leaves
/// `out` as it was.
pub fn recover(buf: &[u8], out: &Path) -> Result<RecoveryReport, RecordError> {
    let h = header(buf)?;
    require_ros2(&h)?;
    let s = super::salvage::salvage(buf);
    let provenance = s
        .metadata
        .get(METADATA_NAME)
        .map(provenance_of)
        .unwrap_or_default();
    let mut name = out.file_name().unwrap_or_default().to_os_string();
    name.push(".partial");
    let partial = out.with_file_name(name);
    let mut w = Recorder::create(&partial, &provenance, TopicFilter::All)?;
    for m in &s.messages {
        w.record_cdr(&m.topic, &m.type_name, &m.data, m.log_time_ns)?;
    }
    let mut output = w.finish()?;
    std::fs::rename(&partial, out).map_err(|e| RecordError::io(out, e))?;
    output.path = out.to_path_buf();
    Ok(RecoveryReport {
        messages_kept: s.messages.len() as u64,
        chunks_kept: s.chunks_kept,
        dropped: s.dropped,
        output,
    })
}

fn provenance_of(m: &BTreeMap<String, String>) -> Provenance {
    let get = |k: &str| m.get(k).cloned().unwrap_or_default();
    Provenance {
        command: get("command"),
        config: get("config"),
        config_format: get("config_format"),
        fidelity: get("fidelity"),
        seed: get("seed").parse().unwrap_or(0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_recording_reads_back_with_its_topics_counts_and_provenance() {
        let dir = std::env::temp_dir().join(format!("droplet-rig-rec-{}", std::process::id()));
        let path = dir.join("a.mcap");
        let s = crate::record::sample_recording(&path, 50);
        assert_eq!(s.messages, 100);
        let buf = read_file(&path).unwrap();
        let info = inspect(&buf).unwrap();
        assert_eq!(info.profile, "ros2");
        assert_eq!(info.messages, 100);
        assert_eq!(
            info.topics
                .iter()
                .map(|t| (t.topic.as_str(), t.type_name.as_str(), t.messages))
                .collect::<Vec<_>>(),
            [
                ("/clock", "rosgraph_msgs/msg/Clock", 50),
                ("/rig/laser/trigger", "droplet_rig_msgs/msg/FireTrigger", 50)
            ]
        );
        assert!((info.duration_s() - 0.49).abs() < 1e-9);
        assert_eq!(info.metadata[METADATA_NAME]["seed"], "3");
        let msgs = read_messages(&buf).unwrap();
        assert_eq!(msgs.len(), 100);
        // CDR: encapsulation header, then the f64 at offset 4 (aligned to 8 from the payload start).
        let trig = msgs
            .iter()
            .find(|m| m.topic == "/rig/laser/trigger")
            .unwrap();
        assert_eq!(&trig.data[..4], &[0, 1, 0, 0]);
        assert_eq!(
            f64::from_le_bytes(trig.data[4..12].try_into().unwrap()),
            1e-3
        );
    }

    #[test]
    fn damaged_and_foreign_files_get_errors_and_truncated_ones_recover() {
        let dir = std::env::temp_dir().join(format!("droplet-rig-rec2-{}", std::process::id()));
        let path = dir.join("big.mcap");
        crate::record::sample_recording(&path, 20_000);
        let buf = read_file(&path).unwrap();
        let cut = &buf[..buf.len() / 2];
        assert!(matches!(inspect(cut), Err(RecordError::Unfinished(_))));
        assert!(matches!(
            read_messages(cut),
            Err(RecordError::Unfinished(_))
        ));
        let rep = recover(cut, &dir.join("fixed.mcap")).unwrap();
        assert!(
            rep.messages_kept > 5_000 && rep.messages_kept < 40_000,
            "{rep:?}"
        );
        assert!(!rep.dropped.is_empty(), "{rep:?}");
        let fixed = read_file(&dir.join("fixed.mcap")).unwrap();
        let info = inspect(&fixed).unwrap();
        assert_eq!(info.messages, rep.messages_kept);
        assert_eq!(
            info.metadata[METADATA_NAME]["config"],
            "launch: {seed: 3}\n"
        );
        assert!(matches!(
            inspect(b"hello, not an mcap file"),
            Err(RecordError::NotRos2(_))
        ));
        let mut w = mcap::WriteOptions::new()
            .profile("")
            .create(std::io::Cursor::new(Vec::new()))
            .unwrap();
        w.finish().unwrap();
        let foreign = w.into_inner().into_inner();
        let e = inspect(&foreign).unwrap_err().to_string();
        assert!(e.contains("not a ROS 2 recording"), "{e}");
        assert!(recover(&foreign, &dir.join("x.mcap")).is_err());
    }
}
