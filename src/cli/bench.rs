//! `droplet-rig bench`.

use anyhow::{Context, Result};
use droplet_rig::bench::{BenchResult, measure};
use std::path::Path;
use std::time::Instant;

/// Measure each size on one thread and on all threads (the global
/// `--threads N`, else every core); print a table.
pub fn run(sizes: &[usize], repeats: usize, json: Option<&Path>) -> Result<()> {
    let epoch = Instant::now();
    let clock = move || epoch.elapsed().as_secs_f64();
    let all = rayon::current_num_threads();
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

/// Recorder throughput: small messages, 256² and 1024² mono8 images
/// (silhouette-like: a dark disc, plus noise in the last case), and the
/// messages of one preview shot against the shot's own time.
pub fn run_recording(json: Option<&Path>) -> Result<()> {
    use droplet_rig::bench::measure_recording;
    use droplet_rig::interface::msgs::{Image, ShellVelocities};
    let epoch = Instant::now();
    let clock = move || epoch.elapsed().as_secs_f64();
    let dir = std::env::temp_dir().join(format!("droplet-rig-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    // Eight pre-built frames per kind, cycled, so the timing is the recorder's.
    let frames = |side: u32, noise: bool| -> Vec<Image> {
        (0..8u64)
            .map(|k| {
                let mut data = vec![255u8; (side * side) as usize];
                let (c, r) = (side as f64 / 2.0, side as f64 / 5.0 + k as f64);
                for (i, p) in data.iter_mut().enumerate() {
                    let (x, y) = ((i as u32 % side) as f64, (i as u32 / side) as f64);
                    if (x - c).hypot(y - c) < r {
                        *p = 0;
                    }
                    if noise {
                        let h = (i as u64 ^ k).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 60;
                        *p = p.saturating_sub(h as u8);
                    }
                }
                Image {
                    height: side,
                    width: side,
                    encoding: "mono8".into(),
                    step: side,
                    data,
                    ..Image::default()
                }
            })
            .collect()
    };
    let (small, big, noisy) = (frames(256, false), frames(1024, false), frames(1024, true));
    let image = |f: &Vec<Image>| {
        let f = f.clone();
        move |k: u64| f[(k % 8) as usize].clone()
    };
    let results = vec![
        measure_recording(
            "ShellVelocities",
            &dir.join("a.mcap"),
            "/rig/target/shells",
            200_000,
            |k| ShellVelocities {
                shot_id: k,
                front_transverse_m_s: k as f64,
                ..ShellVelocities::default()
            },
            &clock,
        )?,
        measure_recording(
            "Image 256x256 mono8 silhouette",
            &dir.join("b.mcap"),
            "/rig/camera/side/image_raw",
            2_000,
            image(&small),
            &clock,
        )?,
        measure_recording(
            "Image 1024x1024 mono8 silhouette",
            &dir.join("c.mcap"),
            "/rig/camera/side/image_raw",
            200,
            image(&big),
            &clock,
        )?,
        measure_recording(
            "Image 1024x1024 mono8 with noise",
            &dir.join("d.mcap"),
            "/rig/camera/side/image_raw",
            200,
            image(&noisy),
            &clock,
        )?,
    ];
    println!(
        "{:<34} {:>9} {:>10} {:>8} {:>11} {:>8} {:>6}",
        "messages", "N", "B/msg", "wall_s", "msgs/s", "MB/s", "ratio"
    );
    for r in &results {
        println!(
            "{:<34} {:>9} {:>10} {:>8.3} {:>11.0} {:>8.1} {:>6.3}",
            r.what,
            r.messages,
            r.bytes_per_message,
            r.wall_s,
            r.messages_per_s,
            r.mb_per_s,
            r.compression_ratio
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
    if let Some(p) = json {
        std::fs::write(p, serde_json::to_string_pretty(&results)?)?;
    }
    Ok(())
}

/// Shadowgraph rendering of 1024 × 1024 frames (8 sub-frames over 30 ns):
/// an intact shell, the same with a polarisation-elliptical section, a
/// cone-shaped rear shell, a fragment cloud and a
/// ring with cap fragments, jets, and a front half-shell beside the
/// fragments of a rear that broke first, best of `repeats`; with the time to build each
/// late-time model (its break-up search).
pub fn run_shadowgraph(repeats: usize) -> Result<()> {
    use droplet_rig::late_time::{LateTimeModel, LateTimeParams};
    use droplet_rig::render::{ShadowgraphCamera, render};
    let cases = [
        (
            "shell, 50 m/s at 1 us",
            LateTimeParams::tin(24.5e-6, 50.0, 80.0),
            1e-6,
        ),
        (
            "elliptic shell (eps 0.3), 1 us",
            LateTimeParams::tin(24.5e-6, 50.0, 80.0).with_transverse_contrast(0.3, 0.0),
            1e-6,
        ),
        (
            "cone rear, 130/500 m/s, 1 us",
            LateTimeParams::tin(24.5e-6, 130.0, 500.0).with_rear_cap(Some(7.8f64.to_radians())),
            1e-6,
        ),
        (
            "fragments, 100 m/s at 4 us",
            LateTimeParams::tin(24.5e-6, 100.0, 150.0),
            4e-6,
        ),
        (
            "ring + fragments, 5 us",
            LateTimeParams::tin(24.5e-6, 60.0, 120.0).with_ring(0.3),
            5e-6,
        ),
        (
            "drop + jets (18 m/s), 10 us",
            LateTimeParams::tin(24.5e-6, 18.0, 0.0).with_transverse_contrast(0.7, 0.0),
            10e-6,
        ),
        (
            "halves -0.31/+0.22, 1 us",
            LateTimeParams::tin(24.5e-6, 50.0, 80.0)
                .with_transverse_contrast(-0.31, 0.0)
                .with_rear_transverse_contrast(Some(0.22)),
            1e-6,
        ),
        (
            "drop + 4 jets (15 m/s), 10 us",
            LateTimeParams::tin(24.5e-6, 15.0, 15.0)
                .with_transverse_contrast(-0.7, 0.0)
                .with_rear_transverse_contrast(Some(0.7)),
            10e-6,
        ),
        (
            "rear broken first, 3 us",
            LateTimeParams::tin(24.5e-6, 60.0, 120.0)
                .with_ring(0.3)
                .with_thinnest_walls(droplet_rig::late_time::shell_wall::HalfWalls {
                    rear: 0.3,
                    front: 1.0,
                }),
            3e-6,
        ),
    ];
    println!(
        "{:<30} {:>10} {:>10} {:>10} {:>10}",
        "frame 1024x1024, 8 sub-frames", "best_ms", "frames/s", "fragments", "model_ms"
    );
    for (what, params, delay) in cases {
        let t0 = Instant::now();
        let model = LateTimeModel::new(params);
        let model_ms = t0.elapsed().as_secs_f64() * 1e3;
        let cam = ShadowgraphCamera {
            width: 1024,
            height: 1024,
            ..ShadowgraphCamera::side(delay)
        };
        let mut best = f64::INFINITY;
        for _ in 0..repeats.max(1) {
            let t0 = Instant::now();
            let f = render(&cam, &model)?;
            std::hint::black_box(&f);
            best = best.min(t0.elapsed().as_secs_f64());
        }
        let frags = match model.body_at(delay) {
            droplet_rig::late_time::LateTimeBody::Fragments(f) => f.len(),
            _ => 0,
        } + model.detached_at(delay).len();
        println!(
            "{what:<30} {:>10.1} {:>10.1} {frags:>10} {model_ms:>10.1}",
            best * 1e3,
            1.0 / best
        );
    }
    Ok(())
}
