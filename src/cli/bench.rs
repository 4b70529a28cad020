//! `droplet-rig bench`.

use anyhow::{Context, Result};
use droplet_rig::bench::{BenchResult, measure};
use std::path::Path;
use std::time::Instant;

/// Measure each size on one thread and on all threads; print a table.
pub fn run(sizes: &[usize], repeats: usize, json: Option<&Path>) -> Result<()> {
    let epoch = Instant::now();
    let clock = move || epoch.elapsed().as_secs_f64();
    let all = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let mut thread_counts = vec![1];
    if all > 1 {
        thread_counts.push(all);
    }
    let mut results: Vec<BenchResult> = Vec::new();
    println!(
        "{:>9} {:>7} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>11} {:>11} {:>11}",
        "N",
        "threads",
        "nbrs",
        "search_s",
        "pair1_s",
        "grad_s",
        "pairM_s",
        "step1_s",
        "step_s",
        "upd1/s",
        "updates/s",
        "pairs/s"
    );
    for &n in sizes {
        for &t in &thread_counts {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .context("thread pool")?;
            let r = pool.install(|| measure(n, repeats, &clock));
            println!(
                "{:>9} {:>7} {:>6.1} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>11.3e} {:>11.3e} {:>11.3e}",
                r.particles,
                r.threads,
                r.neighbours_per_particle,
                r.neighbour_search_s,
                r.pair_loop_first_order_s,
                r.gradient_pass_s,
                r.pair_loop_muscl_s,
                r.step_first_order_s,
                r.step_s,
                r.particle_updates_first_order_per_s,
                r.particle_updates_per_s,
                r.pair_interactions_per_s
            );
            results.push(r);
        }
    }
    if let Some(p) = json {
        std::fs::write(p, serde_json::to_string_pretty(&results)?)?;
    }
    Ok(())
}
