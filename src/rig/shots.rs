//! The rig's shot accounting: the one place that accepts a trigger and
//! gives it the shot id that every later message of the shot carries.
//!
//! A trigger (a topic trigger, a `Fire` request or a shot of a scan) is
//! accepted when the laser can fire it with its live settings
//! (`Laser::check_energy`: the energy within 0.08–1.66 mJ and below
//! `head_energy_j`) and fewer than `capacity` accepted shots have not yet
//! ended. Every accepted shot then ends exactly once, `done` or `failed`
//! with the reason ([`ShotBook::end`] says whether this call is the one
//! that ended it). Counting open shots rather than queued triggers is the
//! back-pressure from the target to the laser: the laser accepts only what
//! the target will run.
//!
//! Shot ids are `run_id × 10⁶ + n`, with n = 1, 2, … counting the run's
//! accepted shots, so [`NO_SHOT`] (0) is never a real id and a restarted rig
//! (a new run id, by default the start time in Unix milliseconds) never
//! repeats one: the run and the shot are both readable in the decimal id.

use super::laser::Laser;
use crate::field_error::FieldError;
use std::collections::BTreeSet;

/// The shot id of a message that belongs to no shot (a refused trigger).
pub const NO_SHOT: u64 = 0;

/// Shots one run may accept: the factor between the run id and the shot id.
pub const SHOTS_PER_RUN: u64 = 1_000_000;

/// The id of one run of the rig, the upper digits of its shot ids.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunId(u64);

impl RunId {
    /// The largest run id whose shot ids fit a `uint64`.
    pub const MAX: u64 = u64::MAX / SHOTS_PER_RUN - 1;

    /// A run id chosen by the user (`launch.run_id`, `--run-id`).
    pub fn new(id: u64) -> Result<RunId, FieldError> {
        if id <= Self::MAX {
            Ok(RunId(id))
        } else {
            Err(FieldError::new(
                "run_id",
                format!("must be in [0, {}] (got {id})", Self::MAX),
            ))
        }
    }

    /// The run id of a run starting now: Unix time in milliseconds.
    pub fn from_wall_clock() -> RunId {
        let ms = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_millis() as u64)
            .unwrap_or(1);
        RunId(ms.min(Self::MAX))
    }

    /// The id itself.
    pub fn get(self) -> u64 {
        self.0
    }

    /// The id of this run's `n`-th accepted shot (n ≥ 1).
    pub fn shot_id(self, n: u64) -> u64 {
        self.0 * SHOTS_PER_RUN + n
    }
}

/// How a shot ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Ending {
    /// Fired, simulated and published.
    Done,
    /// Not completed, and why.
    Failed(String),
}

impl Ending {
    /// The TargetStatus state of this ending.
    pub fn state(&self) -> &'static str {
        match self {
            Ending::Done => "done",
            Ending::Failed(_) => "failed",
        }
    }
}

/// The start of the refusal of a trigger that found the rig busy.
pub const BUSY: &str = "the rig is busy";

/// Whether a refusal is the busy one (retry later), not a bad request.
pub fn is_busy(refusal: &str) -> bool {
    refusal.starts_with(BUSY)
}

/// Accepted shots that have not ended, and the ids given so far.
#[derive(Debug)]
pub struct ShotBook {
    run: RunId,
    accepted: u64,
    capacity: usize,
    open: BTreeSet<u64>,
}

impl ShotBook {
    /// A book of run `run` holding at most `capacity` open shots.
    pub fn new(run: RunId, capacity: usize) -> ShotBook {
        ShotBook {
            run,
            accepted: 0,
            capacity: capacity.max(1),
            open: BTreeSet::new(),
        }
    }

    /// Accept a trigger of `energy_j` for `laser` as it is set now: the new
    /// shot's id, or why it was refused (the allowed range, or busy).
    pub fn accept(&mut self, energy_j: f64, laser: &Laser) -> Result<u64, String> {
        laser.check_energy(energy_j).map_err(|e| e.to_string())?;
        if self.open.len() >= self.capacity {
            return Err(format!(
                "{BUSY}: {} accepted shots have not ended (queue_capacity {}); try again after the next TargetStatus 'done' or 'failed'",
                self.open.len(),
                self.capacity
            ));
        }
        if self.accepted + 1 >= SHOTS_PER_RUN {
            return Err(format!(
                "run {} has accepted {} shots, the most one run can number; restart the rig",
                self.run.get(),
                self.accepted
            ));
        }
        self.accepted += 1;
        let id = self.run.shot_id(self.accepted);
        self.open.insert(id);
        Ok(id)
    }

    /// End shot `shot_id`: true if this call ended it (the caller then
    /// publishes its ending), false if it was not open (never accepted, or
    /// already ended).
    pub fn end(&mut self, shot_id: u64) -> bool {
        self.open.remove(&shot_id)
    }

    /// Whether shot `shot_id` was accepted and has not ended.
    pub fn is_open(&self, shot_id: u64) -> bool {
        self.open.contains(&shot_id)
    }

    /// End every open shot (the rig is stopping): their ids, oldest first.
    pub fn end_all(&mut self) -> Vec<u64> {
        std::mem::take(&mut self.open).into_iter().collect()
    }

    /// The run id.
    pub fn run(&self) -> RunId {
        self.run
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig::laser::LaserSettings;

    fn laser(head_energy_j: f64) -> Laser {
        Laser::new(
            LaserSettings {
                head_energy_j,
                ..Default::default()
            },
            1,
        )
        .unwrap()
    }

    /// Ids count from 1 in the run's digits; a refusal takes no id.
    #[test]
    fn accepted_triggers_get_consecutive_ids_of_the_run_and_refusals_none() {
        let mut book = ShotBook::new(RunId::new(42).unwrap(), 8);
        let l = laser(1.66e-3);
        assert_eq!(book.accept(1e-3, &l), Ok(42_000_001));
        let e = book.accept(5e-3, &l).unwrap_err();
        assert!(e.contains("energy_j") && e.contains("1.66e-3"), "{e}");
        assert_eq!(book.accept(0.5e-3, &l), Ok(42_000_002));
        assert_ne!(book.run().shot_id(1), NO_SHOT);
        assert_eq!(RunId::new(0).unwrap().shot_id(1), 1, "run 0 counts 1, 2, …");
    }

    /// Issue 24 item 1: the laser's live head energy bounds what is
    /// accepted, so a trigger it cannot fire is refused, not lost later.
    #[test]
    fn a_trigger_above_the_live_head_energy_is_refused_with_that_range() {
        let mut book = ShotBook::new(RunId::new(1).unwrap(), 8);
        let e = book.accept(1.5e-3, &laser(1e-3)).unwrap_err();
        assert!(
            e.contains("energy_j") && e.contains("[8e-5, 1e-3]"),
            "the range the laser has now: {e}"
        );
        assert_eq!(book.accept(0.9e-3, &laser(1e-3)), Ok(1_000_001));
    }

    /// Open shots bound acceptance; each shot ends once.
    #[test]
    fn open_shots_bound_acceptance_and_each_ends_exactly_once() {
        let mut book = ShotBook::new(RunId::new(0).unwrap(), 2);
        let l = laser(1.66e-3);
        let (a, b) = (
            book.accept(1e-3, &l).unwrap(),
            book.accept(1e-3, &l).unwrap(),
        );
        let busy = book.accept(1e-3, &l).unwrap_err();
        assert!(
            is_busy(&busy) && busy.contains("queue_capacity 2"),
            "{busy}"
        );
        assert!(book.end(a), "the first end ends it");
        assert!(!book.end(a), "a second end does not");
        assert!(!book.end(999), "an id never accepted is not ended");
        let c = book.accept(1e-3, &l).unwrap();
        assert_eq!(c, 3);
        assert!(book.is_open(b) && !book.is_open(a));
        assert_eq!(book.end_all(), vec![b, c]);
        assert!(!book.is_open(b) && !book.end(c));
    }

    #[test]
    fn run_ids_are_bounded_and_time_based_ones_grow() {
        assert!(RunId::new(RunId::MAX).is_ok());
        let e = RunId::new(RunId::MAX + 1).unwrap_err().to_string();
        assert!(e.contains("run_id"), "{e}");
        let max_shot = RunId::new(RunId::MAX).unwrap().shot_id(SHOTS_PER_RUN - 1);
        assert!(max_shot < u64::MAX);
        let t = RunId::from_wall_clock().get();
        // After 2026-01-01 in Unix milliseconds.
        assert!(t > 1_767_225_600_000, "{t}");
    }
}
