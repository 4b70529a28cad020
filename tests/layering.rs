//! The layering of `src/`: the physics packages (SPH core, materials,
//! laser, droplet, late time) import no ROS, recording, viewer or CLI code
//! and no clap, and no two top-level modules depend on each other, directly
//! or round a longer cycle. ARCHITECTURE.md draws the graph this checks.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The physics packages: a researcher lifts these out without the rig.
const PHYSICS: [&str; 5] = ["sph", "materials", "laser", "droplet", "late_time"];

/// What the physics packages must not import.
const ABOVE_PHYSICS: [&str; 8] = [
    "ros",
    "record",
    "viz",
    "cli",
    "interface",
    "render",
    "rig",
    "scene",
];

/// Top-level module of a file under `src/` (`main.rs` belongs to `cli`).
fn top_module(rel: &str) -> String {
    let rel = rel.trim_start_matches("src/");
    if rel == "main.rs" {
        return "cli".into();
    }
    let first = rel.split('/').next().unwrap();
    first.trim_end_matches(".rs").to_string()
}

/// The code of a file without its comments (doc comments included: a doc
/// may name the module that uses this one without depending on it).
fn code_of(text: &str) -> String {
    text.lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The top-level modules a file's code names: `crate::X` inside the
/// library, `droplet_rig::X` from the binary.
fn referenced(text: &str) -> BTreeSet<String> {
    let text = code_of(text);
    let text = text.as_str();
    let mut out = BTreeSet::new();
    for prefix in ["crate::", "droplet_rig::"] {
        let mut rest = text;
        while let Some(i) = rest.find(prefix) {
            let after = &rest[i + prefix.len()..];
            let name: String = after
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            // `crate::{a, b}` lists several modules.
            if name.is_empty() && after.starts_with('{') {
                let close = after.find('}').unwrap_or(after.len());
                for part in after[1..close].split(',') {
                    let n: String = part
                        .trim()
                        .chars()
                        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                        .collect();
                    if !n.is_empty() {
                        out.insert(n);
                    }
                }
            } else if !name.is_empty() {
                out.insert(name);
            }
            rest = after;
        }
    }
    out
}

/// Whether the file's text uses clap (an attribute, a path or an import).
fn uses_clap(text: &str) -> bool {
    let text = code_of(text);
    text.contains("clap::") || text.contains("use clap") || text.contains("#[arg(")
}

/// Every `.rs` file under `dir`, as (path relative to the crate root, text).
fn sources(root: &Path, dir: &Path, out: &mut Vec<(String, String)>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            sources(root, &p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            let rel = p
                .strip_prefix(root)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            out.push((rel, std::fs::read_to_string(&p).unwrap()));
        }
    }
}

/// The layering violations of a tree of (path, text): physics importing
/// what sits above it, clap in physics, and cycles between top-level
/// modules (each reported once, as the modules on it).
fn violations(files: &[(String, String)]) -> Vec<String> {
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    let tops: BTreeSet<String> = files.iter().map(|(p, _)| top_module(p)).collect();
    let mut bad = Vec::new();
    for (path, text) in files {
        let me = top_module(path);
        let refs: BTreeSet<String> = referenced(text)
            .into_iter()
            .filter(|r| *r != me && tops.contains(r))
            .collect();
        if PHYSICS.contains(&me.as_str()) {
            for r in &refs {
                if ABOVE_PHYSICS.contains(&r.as_str()) {
                    bad.push(format!("{path}: physics package `{me}` imports `{r}`"));
                }
            }
            if uses_clap(text) {
                bad.push(format!("{path}: physics package `{me}` uses clap"));
            }
        }
        graph.entry(me).or_default().extend(refs);
    }
    bad.extend(cycles(&graph));
    bad
}

/// Cycles of the module graph, by depth-first search from each module.
fn cycles(graph: &BTreeMap<String, BTreeSet<String>>) -> Vec<String> {
    let mut found = BTreeSet::new();
    for start in graph.keys() {
        let mut stack = vec![(start.clone(), vec![start.clone()])];
        let mut seen = BTreeSet::new();
        while let Some((node, path)) = stack.pop() {
            for next in graph.get(&node).into_iter().flatten() {
                if next == start {
                    let mut cycle = path.clone();
                    // One name per cycle, whichever module it starts from.
                    let k = (0..cycle.len()).min_by_key(|&i| cycle[i].clone()).unwrap();
                    cycle.rotate_left(k);
                    found.insert(format!("cycle: {} -> {}", cycle.join(" -> "), cycle[0]));
                } else if seen.insert(next.clone()) {
                    let mut p = path.clone();
                    p.push(next.clone());
                    stack.push((next.clone(), p));
                }
            }
        }
    }
    found.into_iter().collect()
}

fn tree() -> Vec<(String, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    sources(root, &root.join("src"), &mut files);
    files.sort();
    files
}

/// The real tree keeps its layers.
#[test]
fn the_physics_imports_nothing_above_it_and_no_modules_import_each_other() {
    let files = tree();
    assert!(files.len() > 50, "found {} files", files.len());
    for p in PHYSICS {
        assert!(
            files.iter().any(|(f, _)| top_module(f) == p),
            "no package `{p}` under src/"
        );
    }
    let bad = violations(&files);
    assert!(bad.is_empty(), "layering broken:\n{}", bad.join("\n"));
}

/// The check catches an upward import, clap in physics and a two-module
/// cycle when they are planted in a copy of the real tree.
#[test]
fn a_planted_upward_import_or_cycle_is_caught() {
    let mut files = tree();
    files.push((
        "src/sph/planted.rs".into(),
        "use crate::ros::wire::context;\n#[derive(clap::ValueEnum)] enum A {}".into(),
    ));
    files.push((
        "src/interface/planted.rs".into(),
        "use crate::record::Recorder;".into(),
    ));
    let bad = violations(&files);
    assert!(
        bad.iter().any(|b| b.contains("`sph` imports `ros`")),
        "{bad:?}"
    );
    assert!(bad.iter().any(|b| b.contains("`sph` uses clap")), "{bad:?}");
    assert!(
        bad.iter()
            .any(|b| b.starts_with("cycle:") && b.contains("interface") && b.contains("record")),
        "{bad:?}"
    );
}

/// No file under `src/` points at notes outside the repository.
#[test]
fn the_sources_reference_nothing_outside_the_repository() {
    for (path, text) in tree() {
        for outside in [
            "../shared",
            "PHYSICS.md",
            "DESIGN.md",
            "INTEROP.md",
            "AXISYMMETRIC.md",
        ] {
            assert!(
                !text.contains(outside),
                "{path} refers to {outside}, which is not in this repository"
            );
        }
    }
}

/// Every source file stays readable: at most 1000 lines (split a module
/// that grows past it; tests go in a `tests` submodule file).
#[test]
fn no_source_file_is_longer_than_1000_lines() {
    for (path, text) in tree() {
        let n = text.lines().count();
        assert!(n <= 1000, "{path} has {n} lines");
    }
}
