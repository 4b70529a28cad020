//! `droplet-rig record | replay | info | recover`: MCAP recordings.

use anyhow::{Context as _, Result, bail};
use droplet_rig::record::reader::read_file;
use droplet_rig::record::writer::timestamped_path;
use droplet_rig::record::{Provenance, Recorder, TopicFilter, inspect, read_messages, recover};
use droplet_rig::ros::bag::{ReplayOptions, is_known_type, record, replay, rig_topics};
use droplet_rig::ros::wire::context;
use std::path::{Path, PathBuf};

/// DDS flags of `record` and `replay`.
#[derive(clap::Args)]
pub struct DdsArgs {
    /// DDS domain id (default: ROS_DOMAIN_ID, else 0).
    #[arg(long)]
    pub domain_id: Option<u16>,
    /// Let DDS discovery use every network interface, not just 127.0.0.1.
    #[arg(long)]
    pub all_networks: bool,
    /// Stop after this many seconds (default: until interrupted, or the end).
    #[arg(long)]
    pub duration_s: Option<f64>,
}

impl DdsArgs {
    fn context(&self) -> Result<ros2_client::dds::Context> {
        let domain = self.domain_id.unwrap_or_else(|| {
            std::env::var("ROS_DOMAIN_ID")
                .ok()
                .and_then(|d| d.parse().ok())
                .unwrap_or(0)
        });
        context(domain, !self.all_networks)
    }
}

/// `record`'s options.
#[derive(clap::Args)]
pub struct RecordArgs {
    /// Topics: `all` (every rig topic under --namespace), or full names
    /// separated by commas; a topic that is not a rig topic is given as NAME:TYPE
    /// (e.g. /lab/pulse:droplet_rig_msgs/msg/LaserPulse).
    #[arg(long, value_delimiter = ',', default_value = "all")]
    pub topics: Vec<String>,
    /// The rig's namespace.
    #[arg(long, default_value = "/rig")]
    pub namespace: String,
    /// Output file (default: recordings/record-<UTC time>.mcap).
    #[arg(short, long)]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub dds: DdsArgs,
}

/// `replay`'s options.
#[derive(clap::Args)]
pub struct ReplayArgs {
    /// The recording.
    pub file: PathBuf,
    /// Speed factor: 2 plays twice as fast.
    #[arg(long, default_value_t = 1.0)]
    pub rate: f64,
    /// Skip this much of the start (s).
    #[arg(long, default_value_t = 0.0)]
    pub start_offset_s: f64,
    /// Play again from the start at the end, until interrupted.
    #[arg(long = "loop")]
    pub repeat: bool,
    /// Only these topics (full names, separated by commas).
    #[arg(long, value_delimiter = ',')]
    pub topics: Vec<String>,
    /// Publish /clock with each message's recorded time.
    #[arg(long)]
    pub clock: bool,
    /// Wait up to this long for a subscriber on every topic before playing (s).
    #[arg(long, default_value_t = 3.0)]
    pub wait_for_subscribers_s: f64,
    /// Keep the replay thread at normal priority (by default it asks for
    /// real-time SCHED_FIFO 1, else nice -10, where the user may).
    #[arg(long)]
    pub normal_priority: bool,
    /// Instead of ROS 2, convert the recording (after --topics and
    /// --start-offset-s) to this Rerun .rrd file, at once.
    #[arg(long)]
    pub to_rerun: Option<PathBuf>,
    #[command(flatten)]
    pub dds: DdsArgs,
}

use super::launch::stop_flag;

/// (topic, type) of each requested topic.
fn resolve_topics(topics: &[String], ns: &str) -> Result<Vec<(String, String)>> {
    let known = rig_topics(ns);
    if topics.iter().any(|t| t == "all") {
        return Ok(known.into_iter().map(|(n, t)| (n, t.to_string())).collect());
    }
    topics
        .iter()
        .map(|t| {
            if let Some((name, ty)) = t.split_once(':') {
                if !is_known_type(ty) {
                    bail!("--topics {t}: {ty} is not a rig message type");
                }
                return Ok((name.to_string(), ty.to_string()));
            }
            known
                .iter()
                .find(|(n, _)| n == t)
                .map(|(n, ty)| (n.clone(), ty.to_string()))
                .with_context(|| {
                    format!(
                        "--topics {t}: not a rig topic under {ns} (known: {}); give other topics as NAME:TYPE",
                        known.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>().join(", ")
                    )
                })
        })
        .collect()
}

/// Record a rig from the wire until interrupted.
pub fn run_record(a: RecordArgs) -> Result<()> {
    let topics = resolve_topics(&a.topics, &a.namespace)?;
    let path = a
        .out
        .clone()
        .unwrap_or_else(|| timestamped_path(Path::new("recordings"), "record"));
    let provenance = Provenance {
        command: std::env::args().collect::<Vec<_>>().join(" "),
        config: serde_json::to_string(&topics)?,
        config_format: "json".into(),
        ..Provenance::default()
    };
    let recorder = Recorder::create(&path, &provenance, TopicFilter::All)?;
    let stop = stop_flag(a.dds.duration_s)?;
    let ctx = a.dds.context()?;
    eprintln!(
        "droplet-rig: recording {} topics to {}",
        topics.len(),
        path.display()
    );
    let s = record(&ctx, &topics, recorder, &stop)?;
    println!(
        "recorded {} messages ({} bytes of CDR) to {}",
        s.messages,
        s.payload_bytes,
        s.path.display()
    );
    Ok(())
}

/// Republish a recording.
pub fn run_replay(a: ReplayArgs) -> Result<()> {
    let buf = read_file(&a.file)?;
    let messages = read_messages(&buf).with_context(|| format!("{}", a.file.display()))?;
    let o = ReplayOptions {
        rate: a.rate,
        start_offset_s: a.start_offset_s,
        repeat: a.repeat,
        topics: a.topics.clone(),
        clock: a.clock,
        wait_for_subscribers_s: a.wait_for_subscribers_s,
        raise_priority: !a.normal_priority,
    };
    if let Some(rrd) = &a.to_rerun {
        return to_rerun(&messages, &o, rrd);
    }
    let stop = stop_flag(a.dds.duration_s)?;
    // Raised before the DDS context exists, so that its threads inherit
    // the priority: the replay thread's writes then never wait on a lock
    // held by a preempted DDS thread (4.8 ms once with the replay thread
    // alone raised, under load).
    if o.raise_priority {
        droplet_rig::ros::bag::raise_priority();
    }
    let ctx = a.dds.context()?;
    let r = replay(&ctx, &messages, &o, &stop)?;
    println!("{}", serde_json::to_string(&r)?);
    Ok(())
}

/// Convert the selected messages to an .rrd file.
fn to_rerun(
    messages: &[droplet_rig::record::RecordedMessage],
    o: &ReplayOptions,
    rrd: &Path,
) -> Result<()> {
    use droplet_rig::viz::{RerunSink, SinkOptions, Target};
    let selected: Vec<_> = droplet_rig::ros::bag::selection(messages, o)
        .into_iter()
        .cloned()
        .collect();
    let mut sink = RerunSink::new(&[Target::File(rrd.to_path_buf())], SinkOptions::default())?;
    let report = droplet_rig::viz::from_recording::log_recording(&mut sink, &selected);
    sink.finish()?;
    println!("{}", serde_json::to_string(&report)?);
    Ok(())
}

/// Print what a recording holds.
pub fn run_info(file: &Path, json: bool) -> Result<()> {
    use std::fmt::Write as _;
    let buf = read_file(file)?;
    let info = inspect(&buf).with_context(|| format!("{}", file.display()))?;
    let mut o = String::new();
    if json {
        o = serde_json::to_string_pretty(&info)? + "\n";
    } else {
        writeln!(o, "file:      {}", file.display())?;
        writeln!(
            o,
            "profile:   {} (written by {})",
            info.profile, info.library
        )?;
        writeln!(
            o,
            "messages:  {} in {} chunks over {:.9} s",
            info.messages,
            info.chunks,
            info.duration_s()
        )?;
        writeln!(o, "topics:")?;
        for t in &info.topics {
            writeln!(o, "  {:<36} {:<40} {:>8}", t.topic, t.type_name, t.messages)?;
        }
        for (name, m) in &info.metadata {
            writeln!(o, "metadata {name}:")?;
            for (k, v) in m.iter().filter(|(k, _)| k.as_str() != "config") {
                writeln!(o, "  {k}: {v}")?;
            }
            if let Some(c) = m.get("config").filter(|c| !c.is_empty()) {
                writeln!(o, "  config:")?;
                for l in c.lines() {
                    writeln!(o, "    {l}")?;
                }
            }
        }
    }
    print_ignoring_closed_pipe(&o)
}

/// Write to stdout; a reader that went away (`| head`) is not an error.
fn print_ignoring_closed_pipe(text: &str) -> Result<()> {
    use std::io::Write as _;
    match std::io::stdout().write_all(text.as_bytes()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => Ok(r?),
    }
}

/// Whether `a` and `b` name the same file: the same path once resolved
/// (`./a.mcap` and `a.mcap`, links), for an `b` that may not exist yet.
fn same_file(a: &Path, b: &Path) -> bool {
    let resolve = |p: &Path| {
        std::fs::canonicalize(p).ok().or_else(|| {
            let parent = match p.parent() {
                Some(d) if !d.as_os_str().is_empty() => d,
                _ => Path::new("."),
            };
            Some(std::fs::canonicalize(parent).ok()?.join(p.file_name()?))
        })
    };
    match (resolve(a), resolve(b)) {
        (Some(x), Some(y)) => x == y,
        _ => a == b,
    }
}

/// Rebuild a damaged recording: every chunk that passes its CRC, and a
/// line for each part left out.
pub fn run_recover(file: &Path, out: &Path) -> Result<()> {
    let buf = read_file(file)?;
    if same_file(file, out) {
        bail!(
            "-o {} is the damaged file itself: give another path (the damaged file is read, never overwritten)",
            out.display()
        );
    }
    let r = recover(&buf, out).with_context(|| format!("{}", file.display()))?;
    println!(
        "recovered {} messages ({} chunks) into {}",
        r.messages_kept,
        r.chunks_kept,
        out.display()
    );
    for d in &r.dropped {
        println!("dropped: {d}");
    }
    Ok(())
}
