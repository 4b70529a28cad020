//! Salvaging a damaged recording record by record: every chunk is kept
//! only if its CRC (MCAP's `uncompressed_crc`, a CRC-32 of the chunk's
//! records) matches, a chunk that fails is dropped and said why, and after
//! a damaged stretch the walk resynchronises on the next chunk that passes
//! its CRC, so the intact chunks after the damage are kept too.
//!
//! The MCAP layout (MCAP specification, "Records"): the magic bytes, then
//! records of one opcode byte, a little-endian u64 length and the body;
//! the data section ends with a Data End record, the summary follows.

use super::reader::RecordedMessage;
use mcap::read::Options;
use mcap::records::Record;
use std::collections::{BTreeMap, HashMap};

/// The magic bytes at both ends of an MCAP file.
const MAGIC: &[u8] = b"\x89MCAP0\r\n";
/// Opcodes of a chunk record and of the data end record.
const OP_CHUNK: u8 = 0x06;
const OP_DATA_END: u8 = 0x0F;
/// Opcodes of the summary records read: schema, channel, footer.
const OP_SCHEMA: u8 = 0x03;
const OP_CHANNEL: u8 = 0x04;
const OP_FOOTER: u8 = 0x02;
/// Opcode byte + u64 length.
const RECORD_PREFIX: usize = 9;
/// A chunk claiming more than this uncompressed is not a chunk of ours.
const MAX_CHUNK_BYTES: u64 = 1 << 30;

/// What a walk over a damaged file kept, and what it left out.
#[derive(Debug, Default)]
pub(crate) struct Salvage {
    /// Every message of every chunk that passed its CRC, in file order.
    pub messages: Vec<RecordedMessage>,
    /// Metadata records by name.
    pub metadata: BTreeMap<String, BTreeMap<String, String>>,
    /// What was left out and why, one line each (byte offsets in the file).
    pub dropped: Vec<String>,
    /// Chunks kept.
    pub chunks_kept: u64,
}

/// Schema names and channels seen so far (chunks may define them).
#[derive(Default)]
struct Links {
    schemas: HashMap<u16, String>,
    channels: HashMap<u16, (String, u16)>,
}

impl Links {
    /// The message on `channel_id`, once its channel and that channel's
    /// schema are both known (a chunk may define a channel whose schema an
    /// earlier, dropped chunk defined: the summary has it).
    fn message(&self, channel_id: u16, log_time_ns: u64, data: &[u8]) -> Option<RecordedMessage> {
        let (topic, schema) = self.channels.get(&channel_id)?;
        Some(RecordedMessage {
            topic: topic.clone(),
            type_name: self.schemas.get(schema)?.clone(),
            log_time_ns,
            data: data.to_vec(),
        })
    }
}

/// A message read before its channel or schema was: its place in file
/// order and what is needed to fill it in.
struct Pending {
    place: usize,
    channel_id: u16,
    log_time_ns: u64,
    data: Vec<u8>,
}

/// The record starting at `pos`: its opcode and where it ends, if its
/// length fits in the file.
fn record_at(buf: &[u8], pos: usize) -> Option<(u8, usize)> {
    let len_bytes: [u8; 8] = buf.get(pos + 1..pos + RECORD_PREFIX)?.try_into().ok()?;
    let len = usize::try_from(u64::from_le_bytes(len_bytes)).ok()?;
    let end = pos.checked_add(RECORD_PREFIX)?.checked_add(len)?;
    (end <= buf.len()).then_some((buf[pos], end))
}

/// The records of the chunk record `bytes` (opcode to end), decompressed
/// and checked against the chunk's CRC; the error says what failed.
fn chunk_records(bytes: &[u8]) -> Result<Vec<Record<'static>>, String> {
    if let Ok(Record::Chunk { header, .. }) =
        mcap::read::parse_record(OP_CHUNK, &bytes[RECORD_PREFIX..])
        && header.uncompressed_size > MAX_CHUNK_BYTES
    {
        return Err(format!(
            "claims {} bytes uncompressed",
            header.uncompressed_size
        ));
    }
    let mut mini = Vec::with_capacity(MAGIC.len() + bytes.len() + 13);
    mini.extend_from_slice(MAGIC);
    mini.extend_from_slice(bytes);
    mini.push(OP_DATA_END);
    mini.extend_from_slice(&4u64.to_le_bytes());
    mini.extend_from_slice(&0u32.to_le_bytes());
    let options = Options::IgnoreEndMagic | Options::ValidateChunkCrcs;
    let flat =
        mcap::read::ChunkFlattener::new_with_options(&mini, options).map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    for r in flat {
        match r.map_err(|e| e.to_string())? {
            Record::DataEnd(_) => break,
            r => out.push(r.into_owned()),
        }
    }
    Ok(out)
}

/// The next position after `from` where a chunk record starts that passes
/// its CRC, if any.
fn resync(buf: &[u8], from: usize) -> Option<usize> {
    (from..buf.len()).find(|&p| {
        buf[p] == OP_CHUNK
            && record_at(buf, p).is_some_and(|(_, end)| chunk_records(&buf[p..end]).is_ok())
    })
}

impl Salvage {
    /// Take in the records of a good chunk or top-level records.
    fn take(&mut self, links: &mut Links, r: Record<'_>, pending: &mut Vec<Pending>) {
        match r {
            Record::Schema { header, .. } => {
                links.schemas.insert(header.id, header.name);
            }
            Record::Channel(c) => {
                links.channels.insert(c.id, (c.topic, c.schema_id));
            }
            Record::Message { header, data } => {
                // Every message takes its place in file order now; one
                // whose definitions come later is filled in at the end.
                let place = self.messages.len();
                match links.message(header.channel_id, header.log_time, &data) {
                    Some(m) => self.messages.push(m),
                    None => {
                        self.messages.push(RecordedMessage {
                            topic: String::new(),
                            type_name: String::new(),
                            log_time_ns: header.log_time,
                            data: Vec::new(),
                        });
                        pending.push(Pending {
                            place,
                            channel_id: header.channel_id,
                            log_time_ns: header.log_time,
                            data: data.into_owned(),
                        });
                    }
                }
            }
            Record::Metadata(m) => {
                self.metadata.insert(m.name, m.metadata);
            }
            _ => {}
        }
    }
}

/// Walk `buf` (an MCAP file, possibly damaged) record by record and keep
/// what can be trusted (see the module doc).
pub(crate) fn salvage(buf: &[u8]) -> Salvage {
    let mut s = Salvage::default();
    let mut links = Links::default();
    let mut pending = Vec::new();
    let mut pos = MAGIC.len();
    // Past the data end record: the summary, whose schemas and channels
    // resolve messages of chunks whose own definitions were dropped.
    let mut summary = false;
    while pos < buf.len() {
        if summary {
            match record_at(buf, pos) {
                Some((OP_FOOTER, _)) | None => break,
                Some((op @ (OP_SCHEMA | OP_CHANNEL), end)) => {
                    if let Ok(r) = mcap::read::parse_record(op, &buf[pos + RECORD_PREFIX..end]) {
                        s.take(&mut links, r, &mut pending);
                    }
                    pos = end;
                }
                Some((_, end)) => pos = end,
            }
            continue;
        }
        let Some((op, end)) = record_at(buf, pos) else {
            s.dropped.push(format!(
                "byte {pos}: a record that runs past the end of the file (truncated or damaged)"
            ));
            match resync(buf, pos + 1) {
                Some(next) => {
                    s.dropped.push(format!(
                        "bytes {pos}..{next}: skipped to the next good chunk"
                    ));
                    pos = next;
                    continue;
                }
                None => break,
            }
        };
        if op == OP_DATA_END {
            summary = true;
            pos = end;
            continue;
        }
        if op == OP_CHUNK {
            match chunk_records(&buf[pos..end]) {
                Ok(records) => {
                    s.chunks_kept += 1;
                    for r in records {
                        s.take(&mut links, r, &mut pending);
                    }
                    pos = end;
                }
                Err(e) => {
                    // The chunk's own length may be what is damaged: go on
                    // at the next chunk that checks out, not at `end`.
                    let next = resync(buf, pos + 1);
                    let upto = next.unwrap_or(buf.len());
                    s.dropped.push(format!(
                        "chunk at byte {pos}: {e}; bytes {pos}..{upto} dropped"
                    ));
                    match next {
                        Some(n) => pos = n,
                        None => break,
                    }
                }
            }
            continue;
        }
        match mcap::read::parse_record(op, &buf[pos + RECORD_PREFIX..end]) {
            Ok(r) => s.take(&mut links, r, &mut pending),
            Err(e) => s
                .dropped
                .push(format!("record {op:#04x} at byte {pos}: {e}")),
        }
        pos = end;
    }
    // Messages whose channel or schema was defined later in the file.
    let mut lost: BTreeMap<u16, u64> = BTreeMap::new();
    let mut unresolved = vec![false; s.messages.len()];
    for p in pending {
        match links.message(p.channel_id, p.log_time_ns, &p.data) {
            Some(m) => s.messages[p.place] = m,
            None => {
                unresolved[p.place] = true;
                *lost.entry(p.channel_id).or_default() += 1;
            }
        }
    }
    let mut k = 0;
    s.messages.retain(|_| {
        k += 1;
        !unresolved[k - 1]
    });
    for (channel, n) in lost {
        s.dropped.push(format!(
            "{n} messages on channel {channel}, whose definition was in a dropped part"
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A recording of `n` clock and trigger pairs, several chunks long.
    fn recording(name: &str, n: u64) -> Vec<u8> {
        let dir = std::env::temp_dir().join(format!("droplet-rig-salvage-{}", std::process::id()));
        let path = dir.join(name);
        crate::record::sample_recording(&path, n);
        std::fs::read(&path).unwrap()
    }

    /// Byte offsets of the file's top-level chunk records.
    fn chunks(buf: &[u8]) -> Vec<usize> {
        let (mut pos, mut out) = (MAGIC.len(), Vec::new());
        while let Some((op, end)) = record_at(buf, pos) {
            if op == OP_DATA_END {
                break;
            }
            if op == OP_CHUNK {
                out.push(pos);
            }
            pos = end;
        }
        out
    }

    /// The messages of the intact file without those of chunk `k`.
    fn without_chunk(buf: &[u8], k: usize) -> (Vec<RecordedMessage>, usize) {
        let all = salvage(buf);
        assert!(all.dropped.is_empty(), "{:?}", all.dropped);
        let at = chunks(buf)[k];
        let (_, end) = record_at(buf, at).unwrap();
        let in_chunk = chunk_records(&buf[at..end])
            .unwrap()
            .iter()
            .filter(|r| matches!(r, Record::Message { .. }))
            .count();
        let before: usize = chunks(buf)[..k]
            .iter()
            .map(|&p| {
                let (_, e) = record_at(buf, p).unwrap();
                chunk_records(&buf[p..e])
                    .unwrap()
                    .iter()
                    .filter(|r| matches!(r, Record::Message { .. }))
                    .count()
            })
            .sum();
        let mut m = all.messages;
        m.drain(before..before + in_chunk);
        (m, in_chunk)
    }

    /// One flipped bit in a chunk's compressed records: the linear read
    /// refuses the file (CRC or decompression), and the salvage drops that
    /// chunk alone, says so, and keeps every other message unchanged.
    #[test]
    fn a_flipped_bit_drops_its_chunk_and_nothing_else() {
        let good = recording("bit.mcap", 20_000);
        let at = chunks(&good);
        assert!(at.len() >= 4, "{} chunks", at.len());
        let (want, lost) = without_chunk(&good, 1);
        let (_, end) = record_at(&good, at[1]).unwrap();
        let mut bad = good.clone();
        bad[(at[1] + end) / 2] ^= 0x10;
        assert!(crate::record::read_messages(&bad).is_err());
        let s = salvage(&bad);
        assert_eq!(s.dropped.len(), 1, "{:?}", s.dropped);
        assert!(
            s.dropped[0].starts_with(&format!("chunk at byte {}", at[1])),
            "{:?}",
            s.dropped
        );
        assert_eq!(s.chunks_kept as usize, at.len() - 1);
        assert!(lost > 0);
        assert_eq!(s.messages.len(), want.len());
        assert!(s.messages.iter().zip(&want).all(|(a, b)| a.data == b.data
            && a.topic == b.topic
            && a.log_time_ns == b.log_time_ns));
    }

    /// 64 bytes overwritten over a chunk's record header (its opcode and
    /// length gone): the walk resynchronises on the next good chunk and
    /// keeps every chunk after the damage.
    #[test]
    fn damage_mid_file_keeps_every_intact_chunk_after_it() {
        let good = recording("mid.mcap", 20_000);
        let at = chunks(&good);
        let (want, _) = without_chunk(&good, 2);
        let mut bad = good.clone();
        for b in &mut bad[at[2]..at[2] + 64] {
            *b = !*b;
        }
        let s = salvage(&bad);
        assert_eq!(s.chunks_kept as usize, at.len() - 1, "{:?}", s.dropped);
        assert_eq!(s.messages.len(), want.len(), "{:?}", s.dropped);
        assert_eq!(s.messages.last().unwrap().data, want.last().unwrap().data);
        assert!(
            s.dropped
                .iter()
                .any(|d| d.contains(&format!("{}..{}", at[2], at[3]))),
            "{:?}",
            s.dropped
        );
    }

    /// A file cut inside a chunk keeps the chunks before the cut and says
    /// where the cut record starts.
    #[test]
    fn a_truncated_file_keeps_the_chunks_before_the_cut() {
        let good = recording("cut.mcap", 20_000);
        let at = chunks(&good);
        let cut = &good[..at[3] + 100];
        let s = salvage(cut);
        assert_eq!(s.chunks_kept, 3);
        assert!(
            s.dropped
                .iter()
                .any(|d| d.starts_with(&format!("byte {}", at[3]))),
            "{:?}",
            s.dropped
        );
    }
}
