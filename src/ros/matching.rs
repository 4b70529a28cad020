//! Waiting for readers before the first write.
//!
//! A reliable, volatile sample written before a subscriber has matched the
//! writer is lost to it for good: `replay` at rate 1 lost its t = 0 message
//! to an already running Cyclone DDS subscriber (3 runs of 3), and a scan
//! started by `launch` lost its first pulse the same way. Discovery is
//! asymmetric, so the writer's side knowing the reader is not enough: the
//! reader's side must also have matched the writer. As the `Fire` replies
//! do (`replies`), a first write waits until every topic it writes has a
//! reader that the participant's discovery database has listed for
//! [`READER_GRACE`], or until a bounded wait ends (nobody may be listening).

use ros2_client::dds::rustdds::DomainParticipant;
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How long a reader must have been known before a first write goes to it:
/// the time its own participant needs to match the writer (a few SEDP
/// round trips on loopback).
pub const READER_GRACE: Duration = Duration::from_millis(250);

/// When a reader of each topic was first seen, and whether all are ready.
#[derive(Debug, Default)]
pub struct ReaderWait {
    first_seen: HashMap<String, Instant>,
}

impl ReaderWait {
    /// Take the DDS topics that have a reader now (stamped `now` when new;
    /// a topic no longer listed is forgotten).
    pub fn observe<'a>(&mut self, with_readers: impl IntoIterator<Item = &'a str>, now: Instant) {
        let listed: std::collections::HashSet<&str> = with_readers.into_iter().collect();
        self.first_seen.retain(|t, _| listed.contains(t.as_str()));
        for t in listed {
            self.first_seen.entry(t.to_string()).or_insert(now);
        }
    }

    /// Whether every topic of `wanted` has had a reader for [`READER_GRACE`].
    pub fn ready(&self, wanted: &[String], now: Instant) -> bool {
        wanted.iter().all(|t| {
            self.first_seen
                .get(t)
                .is_some_and(|&s| now.saturating_duration_since(s) >= READER_GRACE)
        })
    }
}

/// Wait until each DDS topic of `dds_topics` (`rt/...`) has a matched
/// reader, at most `limit` (or until `stop`); true if all had one.
pub fn wait_for_readers(
    participant: &DomainParticipant,
    dds_topics: &[String],
    limit: Duration,
    stop: &AtomicBool,
) -> bool {
    let end = Instant::now() + limit;
    let mut wait = ReaderWait::default();
    loop {
        let now = Instant::now();
        let readers = participant.discovered_readers();
        wait.observe(
            readers
                .iter()
                .map(|r| r.subscription_topic_data.topic_name.as_str()),
            now,
        );
        if wait.ready(dds_topics, now) {
            return true;
        }
        if now >= end || stop.load(Ordering::Relaxed) {
            return false;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_topic_is_ready_a_grace_after_its_reader_appears() {
        let t0 = Instant::now();
        let wanted = vec!["rt/a".to_string(), "rt/b".to_string()];
        let mut w = ReaderWait::default();
        w.observe(["rt/a"], t0);
        assert!(!w.ready(&wanted, t0 + READER_GRACE), "rt/b has no reader");
        let t1 = t0 + Duration::from_millis(100);
        w.observe(["rt/a", "rt/b"], t1);
        assert!(!w.ready(&wanted, t1 + READER_GRACE / 2), "rt/b just seen");
        assert!(w.ready(&wanted, t1 + READER_GRACE));
        // A reader that went away must be seen anew.
        w.observe(["rt/b"], t1 + READER_GRACE);
        assert!(!w.ready(&wanted, t1 + 2 * READER_GRACE));
        assert!(w.ready(&[], t0), "nothing wanted: ready at once");
    }
}
