//! `droplet-rig verify`.

use anyhow::{Result, bail};
use droplet_rig::verify::{CASES, Size, format_table, run_case};
use std::path::Path;

/// Run the suite, print the table, fail if any row fails.
pub fn run(quick: bool, only: Option<&str>, json: Option<&Path>) -> Result<()> {
    let size = if quick { Size::Quick } else { Size::Full };
    let mut rows = Vec::new();
    for case in CASES.iter().filter(|c| only.is_none_or(|o| c.contains(o))) {
        let t = std::time::Instant::now();
        let r = run_case(case, size)?;
        eprintln!("{case}: {:.1} s", t.elapsed().as_secs_f64());
        rows.extend(r);
    }
    if rows.is_empty() {
        bail!(
            "--only {:?} matches no case (known: {})",
            only.unwrap_or(""),
            CASES.join(", ")
        );
    }
    print!("{}", format_table(&rows));
    if let Some(p) = json {
        std::fs::write(p, serde_json::to_string_pretty(&rows)?)?;
    }
    let failed = rows.iter().filter(|r| !r.pass).count();
    if failed > 0 {
        bail!("{failed} verification row(s) failed");
    }
    Ok(())
}
