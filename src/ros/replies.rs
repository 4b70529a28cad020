//! Service servers (the laser's `Fire`, the parameter services) with
//! replies held until the client can hear them.
//!
//! DDS discovery is asymmetric. A client learns of the rig's request reader
//! (and sends requests) independently of the rig learning of the client's
//! reply reader. A volatile reply written before the rig's reply writer has
//! matched that reader is lost for good: in a burst of 1000 requests sent as
//! soon as the Cyclone DDS peer saw the service, the first 42 went unanswered
//! in one run of twelve, and the first one in a fresh-clone CI run.
//! `rmw_cyclonedds` (`check_for_response_reader`) and `rmw_fastrtps` hold a
//! reply until the client's response reader is matched; so does the rig.
//!
//! ros2-client's `Server` does not expose its reply writer's matches, so the
//! rig reads its participant's discovery database instead: a reply is sent
//! once a reader on the reply topic from the client's participant has been
//! known for [`MATCH_GRACE`] (the participant's event loop matches a reader
//! shortly after discovery records it), or, failing that, after
//! [`WAIT_LIMIT`] (a client without a reply reader gets nothing either way).

use super::wire::{Remaps, fire_server, full_name};
use crate::interface::msgs::{FireRequest, FireResponse};
use anyhow::Result;
use ros2_client::Message;
use ros2_client::dds::rustdds::DomainParticipant;
use ros2_client::dds::{Context, Node, Server, ServiceMapping};
use ros2_client::request_id::RmwRequestId;
use std::collections::{HashMap, VecDeque};
use std::time::{Duration, Instant};

/// How long a client's reply reader must have been in the discovery database
/// before its reply is sent: the time the participant needs to match it.
pub const MATCH_GRACE: Duration = Duration::from_millis(50);
/// How long a reply waits for its client's reader before it is sent anyway.
pub const WAIT_LIMIT: Duration = Duration::from_secs(5);
/// How often the discovery database is read while no reply is held, so a
/// client discovered well before its first request is not held at all.
pub const OBSERVE_PERIOD: Duration = Duration::from_millis(100);

/// A client's participant, as far as both service mappings carry it: the
/// first 8 bytes of its GUID prefix. The enhanced mapping sends the request
/// writer's whole GUID; the Cyclone mapping keeps only its upper half.
pub type ParticipantKey = [u8; 8];

fn key_of(bytes16: [u8; 16]) -> ParticipantKey {
    let mut k = [0u8; 8];
    k.copy_from_slice(&bytes16[..8]);
    k
}

/// What to do with a held reply now.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// The client's reply reader is matched: send.
    Send,
    /// Not yet known (or only just): keep it.
    Hold,
    /// Waited [`WAIT_LIMIT`] without the reader: send anyway, and say so.
    GiveUp,
}

/// When each reply reader's participant was first seen in discovery.
#[derive(Debug, Default)]
pub struct ReplyGate {
    first_seen: HashMap<ParticipantKey, Instant>,
}

impl ReplyGate {
    /// Take the participants whose reply readers discovery lists now: new
    /// ones are stamped `now`, those no longer listed are forgotten.
    pub fn observe(&mut self, listed: impl IntoIterator<Item = ParticipantKey>, now: Instant) {
        let listed: std::collections::HashSet<_> = listed.into_iter().collect();
        self.first_seen.retain(|k, _| listed.contains(k));
        for k in listed {
            self.first_seen.entry(k).or_insert(now);
        }
    }
    /// The verdict on a reply to `client`, whose request arrived at `received`.
    pub fn verdict(&self, client: &ParticipantKey, received: Instant, now: Instant) -> Verdict {
        match self.first_seen.get(client) {
            Some(&t) if now.saturating_duration_since(t) >= MATCH_GRACE => Verdict::Send,
            _ if now.saturating_duration_since(received) >= WAIT_LIMIT => Verdict::GiveUp,
            _ => Verdict::Hold,
        }
    }
}

/// A reply waiting for its client's reader.
struct Held<Resp> {
    id: RmwRequestId,
    reply: Resp,
    received: Instant,
}

/// A service server with its held replies.
pub struct GatedServer<Req: Message + 'static, Resp: Message + 'static> {
    server: Server<Req, Resp>,
    participant: DomainParticipant,
    /// How messages name the service (`Fire`, `/rig/laser/get_parameters`).
    what: String,
    /// The reply topic's DDS name, `rr<service>Reply`.
    reply_topic: String,
    /// Read the discovery database every [`OBSERVE_PERIOD`] while no reply
    /// is held, so a client known before its first request is not held.
    observe_idle: bool,
    gate: ReplyGate,
    /// When the discovery database was last read.
    observed: Option<Instant>,
    held: VecDeque<Held<Resp>>,
}

/// The laser's `Fire` server.
pub type FireService = GatedServer<FireRequest, FireResponse>;

impl FireService {
    /// The server of `<laser_ns>/fire` (remapped) on `node` of `ctx`.
    pub fn new(
        ctx: &Context,
        node: &mut Node,
        mapping: ServiceMapping,
        remaps: &Remaps,
        laser_ns: &str,
    ) -> Result<Self> {
        let server = fire_server(node, mapping, remaps, laser_ns)?;
        Ok(GatedServer::with_server(
            ctx,
            server,
            &full_name(remaps, laser_ns, "fire"),
            "Fire",
            true,
        ))
    }
}

impl<Req: Message + 'static, Resp: Message + 'static> GatedServer<Req, Resp> {
    /// `server` of the service named `service` (full ROS name) on `ctx`'s
    /// participant, called `what` in messages; `observe_idle`: keep
    /// discovery read while no reply is held.
    pub fn with_server(
        ctx: &Context,
        server: Server<Req, Resp>,
        service: &str,
        what: &str,
        observe_idle: bool,
    ) -> Self {
        GatedServer {
            server,
            participant: ctx.domain_participant(),
            what: what.to_string(),
            reply_topic: format!("rr{service}Reply"),
            observe_idle,
            gate: ReplyGate::default(),
            observed: None,
            held: VecDeque::new(),
        }
    }

    /// Answer every waiting request with `answer`, in arrival order, and send
    /// every reply whose client can hear it. True if a request came.
    pub fn serve(&mut self, mut answer: impl FnMut(&Req) -> Resp) -> bool {
        let mut any = false;
        loop {
            match self.server.receive_request() {
                Ok(Some((id, req))) => {
                    any = true;
                    self.held.push_back(Held {
                        id,
                        reply: answer(&req),
                        received: Instant::now(),
                    });
                }
                Ok(None) => break,
                Err(e) => {
                    log::warn!("a {} request could not be read: {e:?} (skipped)", self.what);
                    break;
                }
            }
        }
        self.flush();
        any
    }

    /// Stamp the participants whose reply readers discovery lists now.
    fn observe(&mut self, now: Instant) {
        let readers = self.participant.discovered_readers();
        self.gate.observe(
            readers
                .iter()
                .filter(|r| r.subscription_topic_data.topic_name == self.reply_topic)
                .map(|r| key_of(r.reader_proxy.remote_reader_guid.to_bytes())),
            now,
        );
        self.observed = Some(now);
    }

    /// Send the held replies that may go, keeping the others in order.
    fn flush(&mut self) {
        let now = Instant::now();
        if self.held.is_empty() {
            if self.observe_idle && self.observed.is_none_or(|t| now - t >= OBSERVE_PERIOD) {
                self.observe(now);
            }
            return;
        }
        self.observe(now);
        let mut kept = VecDeque::new();
        for h in std::mem::take(&mut self.held) {
            match self
                .gate
                .verdict(&key_of(h.id.writer_gid.to_bytes16()), h.received, now)
            {
                Verdict::Hold => kept.push_back(h),
                v => {
                    if v == Verdict::GiveUp {
                        log::warn!(
                            "{} reply {} sent without a matched reply reader after {:?}",
                            self.what,
                            h.id.sequence_number,
                            WAIT_LIMIT
                        );
                    }
                    if let Err(e) = self.server.send_response(h.id, h.reply) {
                        log::warn!(
                            "{} reply {} not sent: {e:?}",
                            self.what,
                            h.id.sequence_number
                        );
                    }
                }
            }
        }
        self.held = kept;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: ParticipantKey = [1, 2, 3, 4, 5, 6, 7, 8];
    const B: ParticipantKey = [9, 9, 9, 9, 9, 9, 9, 9];

    #[test]
    fn a_reply_waits_for_its_readers_grace_then_goes() {
        let t0 = Instant::now();
        let mut g = ReplyGate::default();
        // The request came before discovery listed the client's reader.
        assert_eq!(g.verdict(&A, t0, t0), Verdict::Hold);
        let seen = t0 + Duration::from_millis(300);
        g.observe([A], seen);
        assert_eq!(g.verdict(&A, t0, seen), Verdict::Hold, "just discovered");
        assert_eq!(g.verdict(&A, t0, seen + MATCH_GRACE / 2), Verdict::Hold);
        assert_eq!(g.verdict(&A, t0, seen + MATCH_GRACE), Verdict::Send);
        // Seeing it again does not restart the grace.
        g.observe([A, B], seen + MATCH_GRACE);
        assert_eq!(g.verdict(&A, t0, seen + MATCH_GRACE), Verdict::Send);
        assert_eq!(g.verdict(&B, t0, seen + MATCH_GRACE), Verdict::Hold);
    }

    #[test]
    fn a_reply_without_a_reader_is_sent_at_the_wait_limit() {
        let t0 = Instant::now();
        let mut g = ReplyGate::default();
        g.observe([B], t0);
        let late = t0 + WAIT_LIMIT;
        assert_eq!(
            g.verdict(&A, t0, late - Duration::from_millis(1)),
            Verdict::Hold
        );
        assert_eq!(g.verdict(&A, t0, late), Verdict::GiveUp);
        assert_eq!(g.verdict(&B, t0, late), Verdict::Send);
    }

    #[test]
    fn a_client_that_left_and_came_back_waits_again() {
        let t0 = Instant::now();
        let mut g = ReplyGate::default();
        g.observe([A], t0);
        let t1 = t0 + Duration::from_secs(1);
        assert_eq!(g.verdict(&A, t1, t1), Verdict::Send);
        g.observe([], t1);
        assert_eq!(g.verdict(&A, t1, t1), Verdict::Hold, "forgotten when gone");
        let t2 = t1 + Duration::from_millis(10);
        g.observe([A], t2);
        assert_eq!(g.verdict(&A, t1, t2), Verdict::Hold);
        assert_eq!(g.verdict(&A, t1, t2 + MATCH_GRACE), Verdict::Send);
    }

    #[test]
    fn both_mappings_key_a_client_by_its_participant() {
        // A reader and a request writer of one participant: same 12-byte
        // prefix, different entity ids.
        let prefix = [7u8, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11];
        let mut reader = [0u8; 16];
        reader[..12].copy_from_slice(&prefix);
        reader[12..].copy_from_slice(&[0, 0, 0x12, 0x04]);
        let mut writer = reader;
        writer[12..].copy_from_slice(&[0, 0, 0x13, 0x03]);
        // The Cyclone mapping rebuilds the GUID from the writer's upper half
        // and the header's lower 8 bytes.
        let mut cyclone = [0u8; 16];
        cyclone[..8].copy_from_slice(&writer[..8]);
        cyclone[8..].copy_from_slice(&0xB0Bu64.to_le_bytes());
        assert_eq!(key_of(reader), key_of(writer));
        assert_eq!(key_of(reader), key_of(cyclone));
        let mut other = reader;
        other[3] ^= 1;
        assert_ne!(key_of(other), key_of(writer));
    }
}
