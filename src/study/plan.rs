//! The planner: from a request (which outputs, an error tolerance, a time
//! budget) and a trade study's table, the cheapest way of answering a
//! shot that meets it, with its predicted cost and errors; or a refusal
//! that says what meeting it would cost (docs/study.md, "Planning").

use crate::droplet::setup::Symmetry;
use serde::{Deserialize, Serialize};

/// The trade table shipped with the crate: `study`'s run recorded in
/// docs/study.md (its date, commit and machine are inside).
pub const SHIPPED_TRADE_TABLE_JSON: &str = include_str!("../../docs/study/trade_table.json");

/// A `trade_table.json` as `study` writes it: the table and the whole
/// document (date, commit, machine).
pub fn read_table(json: &str) -> Result<(TradeTable, serde_json::Value), String> {
    let v: serde_json::Value =
        serde_json::from_str(json).map_err(|e| format!("trade table: not JSON ({e})"))?;
    let t = serde_json::from_value(v["table"].clone())
        .map_err(|e| format!("trade table: no `table` as `study` writes it ({e})"))?;
    Ok((t, v))
}

/// A request as a launch file gives it (`launch.request`).
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RequestSettings {
    /// The largest error accepted on each requested output.
    pub tolerance: Option<f64>,
    /// The longest a shot may take (s).
    pub budget_s: Option<f64>,
    /// The outputs needed (empty: all).
    #[serde(default)]
    pub outputs: Vec<String>,
}

/// One way as the trade table has it: measured over the study's shots.
#[derive(Clone, Debug, Deserialize, Serialize)]
pub struct TradeWay {
    /// The way as a user writes it (`standard`, `quarter:20`).
    pub way: String,
    /// Mean wall time over the shots (s).
    pub wall_s_mean: f64,
    /// Largest wall time over the shots (s): what the planner predicts.
    pub wall_s_max: f64,
    /// Largest peak resident memory over the shots (bytes).
    pub peak_rss_bytes_max: Option<u64>,
    /// The geometry every studied shot ran in this way (None if they
    /// differed: such a way is not planned).
    pub geometry: Option<Symmetry>,
    /// Per output, the largest error over the shots (None: not measured).
    pub max_error: Vec<(String, Option<f64>)>,
    /// Each studied shot's own wall time and errors.
    #[serde(default)]
    pub shots: Vec<ShotErrors>,
}

/// One studied shot answered one way.
#[derive(Clone, Debug, Deserialize, Serialize)]
pub struct ShotErrors {
    /// The shot's label.
    pub shot: String,
    /// Its pulse energy on target (J).
    pub energy_j: Option<f64>,
    /// Its wall time (s).
    pub wall_s: f64,
    /// Per output, its error (None: not measured).
    pub errors: Vec<(String, Option<f64>)>,
}

/// What the planner predicts for a way: the largest wall time and, per
/// output, the largest error over the shots the prediction rests on.
struct View {
    wall_s: f64,
    errors: Vec<(String, Option<f64>)>,
}

/// The studied shots a request at `energy_j` rests on: the nearest
/// studied energy at or below it and the nearest at or above it (one of
/// them outside the studied range); all shots without an energy.
fn bracketing(shots: &[ShotErrors], energy_j: Option<f64>) -> Vec<&ShotErrors> {
    let Some(e) = energy_j else {
        return shots.iter().collect();
    };
    let energies: Vec<f64> = shots.iter().filter_map(|s| s.energy_j).collect();
    let below = energies
        .iter()
        .cloned()
        .filter(|x| *x <= e)
        .fold(f64::NAN, f64::max);
    let above = energies
        .iter()
        .cloned()
        .filter(|x| *x >= e)
        .fold(f64::NAN, f64::min);
    shots
        .iter()
        .filter(|s| s.energy_j.is_some_and(|x| x == below || x == above))
        .collect()
}

/// A way's prediction for `request`: over the bracketing shots where the
/// table has each shot's numbers, else over all of them.
fn view(way: &TradeWay, request: &Request) -> View {
    let shots = bracketing(&way.shots, request.energy_j);
    if request.energy_j.is_none() || shots.is_empty() {
        return View {
            wall_s: way.wall_s_max,
            errors: way.max_error.clone(),
        };
    }
    let errors = way
        .max_error
        .iter()
        .map(|(name, _)| {
            let e = shots
                .iter()
                .map(|s| {
                    s.errors
                        .iter()
                        .find(|(n, _)| n == name)
                        .and_then(|(_, e)| *e)
                })
                .try_fold(0.0f64, |m, e| e.map(|e| m.max(e)));
            (name.clone(), e)
        })
        .collect();
    View {
        wall_s: shots.iter().map(|s| s.wall_s).fold(0.0, f64::max),
        errors,
    }
}

/// A trade table: what `study` measured, as the planner reads it.
#[derive(Clone, Debug, Deserialize, Serialize)]
pub struct TradeTable {
    /// The reference every error is counted against.
    pub reference_way: String,
    /// The ways, the reference among them (its errors 0 by construction).
    pub ways: Vec<TradeWay>,
}

/// What a request asks for.
#[derive(Clone, Debug, Default)]
pub struct Request {
    /// The outputs it needs (empty: every output of the table).
    pub outputs: Vec<String>,
    /// The largest error it accepts on each of them (the unit of each
    /// output's error: relative for velocities and pressures).
    pub tolerance: Option<f64>,
    /// The longest it may take (s).
    pub budget_s: Option<f64>,
    /// The geometry the shot runs in (r–z unless linearly polarised).
    pub geometry: Option<Symmetry>,
    /// The shot's pulse energy (J): the prediction rests on the studied
    /// shots nearest in energy on either side; None: on all of them.
    pub energy_j: Option<f64>,
}

/// The planner's decision.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Plan {
    /// The way chosen.
    pub way: String,
    /// Its predicted wall time (the largest the study measured, s).
    pub predicted_wall_s: f64,
    /// Its predicted error of each requested output (the largest the
    /// study measured) against the table's reference.
    pub predicted_errors: Vec<(String, f64)>,
}

/// Why no way meets a request.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// An output the table does not have.
    #[error("output `{name}` is not in the trade table (it has: {known})")]
    UnknownOutput {
        /// The name asked for.
        name: String,
        /// The names it has.
        known: String,
    },
    /// Neither a tolerance nor a budget.
    #[error("a request names a tolerance, a time budget or both")]
    Empty,
    /// Ways meet the tolerance, but none within the budget.
    #[error(
        "no way meets the tolerance {tolerance} within {budget_s} s: the cheapest that meets it, `{way}`, takes up to {wall_s:.1} s"
    )]
    OverBudget {
        /// The tolerance asked for.
        tolerance: f64,
        /// The budget asked for (s).
        budget_s: f64,
        /// The cheapest way that meets the tolerance.
        way: String,
        /// Its predicted wall time (s).
        wall_s: f64,
    },
    /// No way meets the tolerance at all (the reference included).
    #[error("no way in the trade table meets the tolerance {tolerance}{best}")]
    Unmet {
        /// The tolerance asked for.
        tolerance: f64,
        /// The most accurate way affordable and its largest error, as text.
        best: String,
    },
    /// No way fits the budget at all.
    #[error("no way fits {budget_s} s: the cheapest, `{way}`, takes up to {wall_s:.1} s")]
    NothingFits {
        /// The budget asked for (s).
        budget_s: f64,
        /// The cheapest way.
        way: String,
        /// Its predicted wall time (s).
        wall_s: f64,
    },
}

/// A way as the planner weighs it for one request.
struct Candidate<'a> {
    way: &'a str,
    view: View,
}

impl Candidate<'_> {
    /// The largest error over the requested outputs (None if any is
    /// unmeasured).
    fn worst(&self, outputs: &[String]) -> Option<f64> {
        outputs.iter().try_fold(0.0f64, |m, name| {
            let e = self.view.errors.iter().find(|(n, _)| n == name)?.1?;
            Some(m.max(e))
        })
    }

    fn plan(&self, outputs: &[String]) -> Plan {
        Plan {
            way: self.way.to_string(),
            predicted_wall_s: self.view.wall_s,
            predicted_errors: outputs
                .iter()
                .map(|n| {
                    let e = self.view.errors.iter().find(|(m, _)| m == n);
                    (n.clone(), e.and_then(|(_, e)| *e).unwrap_or(f64::NAN))
                })
                .collect(),
        }
    }
}

/// The plan for `request` from `table`: with a tolerance, the cheapest way
/// (by predicted wall time) whose every requested output's error is within
/// it, and within the budget if one is given; with a budget alone, the
/// most accurate way that fits it. Only ways measured in the request's
/// geometry are considered; with the request's energy the predictions
/// rest on the studied shots nearest in energy on either side.
pub fn plan(table: &TradeTable, request: &Request) -> Result<Plan, PlanError> {
    let known: Vec<&str> = table
        .ways
        .first()
        .map(|w| w.max_error.iter().map(|(n, _)| n.as_str()).collect())
        .unwrap_or_default();
    let outputs: Vec<String> = if request.outputs.is_empty() {
        known.iter().map(|s| s.to_string()).collect()
    } else {
        request.outputs.clone()
    };
    if let Some(n) = outputs.iter().find(|n| !known.contains(&n.as_str())) {
        return Err(PlanError::UnknownOutput {
            name: n.clone(),
            known: known.join(", "),
        });
    }
    let mut ways: Vec<Candidate> = table
        .ways
        .iter()
        .filter(|w| request.geometry.is_none() || w.geometry == request.geometry)
        .map(|w| Candidate {
            way: &w.way,
            view: view(w, request),
        })
        .collect();
    ways.sort_by(|a, b| a.view.wall_s.total_cmp(&b.view.wall_s));
    let fits = |c: &Candidate| request.budget_s.is_none_or(|b| c.view.wall_s <= b);
    let most_accurate = |ways: &[Candidate]| {
        ways.iter()
            .filter(|c| fits(c))
            .filter_map(|c| c.worst(&outputs).map(|e| (c, e)))
            .min_by(|a, b| {
                a.1.total_cmp(&b.1)
                    .then(a.0.view.wall_s.total_cmp(&b.0.view.wall_s))
            })
            .map(|(c, e)| (c.plan(&outputs), e))
    };
    match (request.tolerance, request.budget_s) {
        (None, None) => Err(PlanError::Empty),
        (Some(tol), budget) => {
            let meets: Vec<&Candidate> = ways
                .iter()
                .filter(|c| c.worst(&outputs).is_some_and(|e| e <= tol))
                .collect();
            if let Some(c) = meets.iter().find(|c| fits(c)) {
                return Ok(c.plan(&outputs));
            }
            if let (Some(c), Some(b)) = (meets.first(), budget) {
                return Err(PlanError::OverBudget {
                    tolerance: tol,
                    budget_s: b,
                    way: c.way.to_string(),
                    wall_s: c.view.wall_s,
                });
            }
            let best = most_accurate(&ways).map_or(String::new(), |(p, e)| {
                format!(": the most accurate, `{}`, is off by up to {e:.3}", p.way)
            });
            Err(PlanError::Unmet {
                tolerance: tol,
                best,
            })
        }
        (None, Some(b)) => most_accurate(&ways).map(|(p, _)| p).ok_or_else(|| {
            let c = ways.first();
            PlanError::NothingFits {
                budget_s: b,
                way: c.map_or(String::new(), |c| c.way.to_string()),
                wall_s: c.map_or(f64::NAN, |c| c.view.wall_s),
            }
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn way(name: &str, wall: f64, front: f64, rear: Option<f64>) -> TradeWay {
        TradeWay {
            way: name.into(),
            wall_s_mean: wall,
            wall_s_max: wall,
            peak_rss_bytes_max: None,
            geometry: Some(Symmetry::Axisymmetric),
            max_error: vec![("front".into(), Some(front)), ("rear".into(), rear)],
            shots: Vec::new(),
        }
    }

    fn table() -> TradeTable {
        TradeTable {
            reference_way: "192".into(),
            ways: vec![
                way("fine", 150.0, 0.05, Some(0.10)),
                way("preview", 1.0, 0.30, Some(0.60)),
                way("standard", 30.0, 0.04, Some(0.20)),
                way("192", 900.0, 0.0, Some(0.0)),
                way("odd", 2.0, 0.01, None),
                TradeWay {
                    geometry: Some(Symmetry::Quarter),
                    ..way("quarter:20", 14.0, 0.0, Some(0.0))
                },
            ],
        }
    }

    fn req(outputs: &[&str], tolerance: Option<f64>, budget_s: Option<f64>) -> Request {
        Request {
            outputs: outputs.iter().map(|s| s.to_string()).collect(),
            tolerance,
            budget_s,
            geometry: Some(Symmetry::Axisymmetric),
            energy_j: None,
        }
    }

    /// The cheapest way within the tolerance on every requested output; a
    /// way with an unmeasured requested output is never chosen for it;
    /// ways of another geometry are not considered.
    #[test]
    fn the_cheapest_way_within_the_tolerance() {
        let t = table();
        let p = plan(&t, &req(&["front"], Some(0.05), None)).unwrap();
        assert_eq!((p.way.as_str(), p.predicted_wall_s), ("odd", 2.0));
        let p = plan(&t, &req(&["front", "rear"], Some(0.15), None)).unwrap();
        assert_eq!(p.way, "fine");
        assert_eq!(
            p.predicted_errors,
            vec![("front".into(), 0.05), ("rear".into(), 0.10)]
        );
        let p = plan(&t, &req(&[], Some(0.25), None)).unwrap();
        assert_eq!(p.way, "standard");
    }

    /// With a budget alone, the most accurate way that fits it.
    #[test]
    fn the_most_accurate_way_within_the_budget() {
        let t = table();
        assert_eq!(
            plan(&t, &req(&["rear"], None, Some(60.0))).unwrap().way,
            "standard"
        );
        assert_eq!(
            plan(&t, &req(&["rear"], None, Some(1e4))).unwrap().way,
            "192"
        );
    }

    /// Requests that cannot be met are refused with what meeting them would
    /// cost, or how close the best affordable way comes.
    #[test]
    fn unmet_requests_say_what_they_would_cost() {
        let t = table();
        assert_eq!(
            plan(&t, &req(&["rear"], Some(0.15), Some(60.0))),
            Err(PlanError::OverBudget {
                tolerance: 0.15,
                budget_s: 60.0,
                way: "fine".into(),
                wall_s: 150.0
            })
        );
        let e = plan(&t, &req(&["rear"], None, Some(0.5))).unwrap_err();
        assert_eq!(
            e.to_string(),
            "no way fits 0.5 s: the cheapest, `preview`, takes up to 1.0 s"
        );
        let e = plan(&t, &req(&["rear"], Some(-1.0), Some(60.0))).unwrap_err();
        assert!(
            e.to_string()
                .contains("the most accurate, `standard`, is off by up to 0.200"),
            "{e}"
        );
        let e = plan(&t, &req(&["cap"], Some(0.1), None)).unwrap_err();
        assert!(e.to_string().contains("it has: front, rear"), "{e}");
        assert_eq!(plan(&t, &req(&[], None, None)), Err(PlanError::Empty));
    }

    /// With the request's energy the prediction rests on the studied shots
    /// nearest in energy on either side: a way that is good at high energy
    /// and bad at low energy is chosen for a high-energy request only.
    #[test]
    fn the_prediction_rests_on_the_nearest_studied_energies() {
        let shot = |e: f64, wall: f64, rear: f64| ShotErrors {
            shot: format!("{e}"),
            energy_j: Some(e),
            wall_s: wall,
            errors: vec![("front".into(), Some(0.0)), ("rear".into(), Some(rear))],
        };
        let mut coarse = way("coarse", 10.0, 0.0, Some(1.0));
        coarse.shots = vec![
            shot(1e-4, 5.0, 1.0),
            shot(1e-3, 8.0, 0.3),
            shot(1.6e-3, 10.0, 0.05),
        ];
        let mut fine = way("fine", 100.0, 0.0, Some(0.1));
        fine.shots = vec![
            shot(1e-4, 60.0, 0.1),
            shot(1e-3, 90.0, 0.02),
            shot(1.6e-3, 100.0, 0.01),
        ];
        let t = TradeTable {
            reference_way: "ref".into(),
            ways: vec![coarse, fine],
        };
        let at = |e: Option<f64>| Request {
            energy_j: e,
            ..req(&["rear"], Some(0.35), None)
        };
        let p = plan(&t, &at(Some(1.2e-3))).unwrap();
        assert_eq!((p.way.as_str(), p.predicted_wall_s), ("coarse", 10.0));
        assert_eq!(p.predicted_errors, vec![("rear".into(), 0.3)]);
        assert_eq!(
            plan(&t, &at(Some(1.6e-3))).unwrap().predicted_errors[0].1,
            0.05
        );
        assert_eq!(plan(&t, &at(Some(2e-3))).unwrap().predicted_wall_s, 10.0);
        let p = plan(&t, &at(Some(5e-4))).unwrap();
        assert_eq!((p.way.as_str(), p.predicted_wall_s), ("fine", 90.0));
        assert_eq!(plan(&t, &at(None)).unwrap().way, "fine");
    }
}
