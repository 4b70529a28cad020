//! `droplet-rig plan` and the planner options of `shot`: a request (which
//! outputs, a tolerance, a time budget) instead of a resolution, answered
//! from a trade table (docs/study.md, "Planning").

use anyhow::{Context, Result};
use droplet_rig::droplet::setup::Symmetry;
use droplet_rig::study::Way;
use droplet_rig::study::plan::{Plan, Request, TradeTable, plan, read_table};
use std::path::PathBuf;

/// A request: what it needs, within what error, in how long.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct PlanArgs {
    /// The largest error accepted on each requested output (relative for
    /// velocities and pressures, e.g. 0.1; degrees for the cap angle):
    /// the planner picks the cheapest way the trade table says meets it.
    #[arg(long)]
    pub tolerance: Option<f64>,
    /// The longest the shot may take (s): with a tolerance, a way over it
    /// is refused; alone, the most accurate way within it is picked.
    #[arg(long)]
    pub budget_s: Option<f64>,
    /// The outputs the request needs (names as in study.csv:
    /// front_transverse_m_s, rear_longitudinal_m_s, ...; default: all).
    #[arg(long, value_delimiter = ',')]
    pub outputs: Vec<String>,
    /// A trade table written by `study` (trade_table.json) in place of the
    /// shipped one.
    #[arg(long)]
    pub trade_table: Option<PathBuf>,
}

impl PlanArgs {
    /// Whether the request asks the planner at all.
    pub fn requested(&self) -> bool {
        self.tolerance.is_some() || self.budget_s.is_some()
    }
}

/// The trade table of `--trade-table`, else the shipped one.
fn table(args: &PlanArgs) -> Result<(TradeTable, serde_json::Value)> {
    let text = match &args.trade_table {
        Some(p) => {
            std::fs::read_to_string(p).with_context(|| format!("--trade-table {}", p.display()))?
        }
        None => droplet_rig::study::plan::SHIPPED_TRADE_TABLE_JSON.to_string(),
    };
    read_table(&text).map_err(anyhow::Error::msg)
}

/// The plan for a shot in `geometry`, and the way it names.
pub fn choose(
    args: &PlanArgs,
    geometry: Symmetry,
    energy_j: Option<f64>,
) -> Result<(Plan, Way, serde_json::Value)> {
    let (t, v) = table(args)?;
    decide(&t, &v, args, geometry, energy_j)
}

/// The plan from a table already read.
fn decide(
    t: &TradeTable,
    v: &serde_json::Value,
    args: &PlanArgs,
    geometry: Symmetry,
    energy_j: Option<f64>,
) -> Result<(Plan, Way, serde_json::Value)> {
    let request = Request {
        outputs: args.outputs.clone(),
        tolerance: args.tolerance,
        budget_s: args.budget_s,
        geometry: Some(geometry),
        energy_j,
    };
    let p = plan(t, &request).map_err(|e| anyhow::anyhow!("plan: {e}"))?;
    let way =
        Way::parse(&p.way).map_err(|e| anyhow::anyhow!("trade table way `{}`: {e}", p.way))?;
    let json = serde_json::json!({
        "way": p.way,
        "predicted_wall_s": p.predicted_wall_s,
        "predicted_errors": p.predicted_errors.iter().map(|(n, e)| (n.clone(), serde_json::json!(e))).collect::<serde_json::Map<_, _>>(),
        "reference": t.reference_way.clone(),
        "energy_j": energy_j,
        "tolerance": args.tolerance,
        "budget_s": args.budget_s,
        "trade_table": { "date": v["date"], "commit": v["commit"], "machine": v["machine"] },
    });
    Ok((p, way, json))
}

/// `droplet-rig plan`: print the decision, its predicted cost and errors,
/// and every way the table has for the shot's geometry.
pub fn run(args: &PlanArgs, geometry: Symmetry, energy_j: Option<f64>) -> Result<()> {
    let (t, v) = table(args)?;
    let (_, _, json) = decide(&t, &v, args, geometry, energy_j)?;
    println!("{}", serde_json::to_string_pretty(&json)?);
    eprintln!(
        "ways measured in {} (largest over the study's shots):",
        droplet_rig::choice::Choice::name(geometry)
    );
    for w in t.ways.iter().filter(|w| w.geometry == Some(geometry)) {
        let errs: Vec<String> = w
            .max_error
            .iter()
            .filter(|(n, _)| args.outputs.is_empty() || args.outputs.contains(n))
            .map(|(n, e)| format!("{n} {}", e.map_or("-".into(), |e| format!("{e:.3}"))))
            .collect();
        eprintln!(
            "  {:<16} ≤ {:>8.1} s  {}",
            w.way,
            w.wall_s_max,
            errs.join(", ")
        );
    }
    Ok(())
}
