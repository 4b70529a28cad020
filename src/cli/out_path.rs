//! Output paths checked before a run: a folder that can be created and
//! written into, a file whose place is not taken by a folder. A long run
//! must not end in "permission denied" or "is a directory" with its work
//! lost, so every command checks where it will write first and names the
//! path when it cannot.

use anyhow::{Context, Result, bail};
use std::path::Path;

/// `dir` exists (created if need be) and a file can be written in it.
pub fn writable_dir(dir: &Path) -> Result<()> {
    if dir.exists() && !dir.is_dir() {
        bail!(
            "{} is a file, not a folder: give a folder for the outputs",
            dir.display()
        );
    }
    std::fs::create_dir_all(dir)
        .with_context(|| format!("cannot create the output folder {}", dir.display()))?;
    let probe = dir.join(format!(".droplet-rig-write-check-{}", std::process::id()));
    std::fs::write(&probe, b"")
        .with_context(|| format!("cannot write into the output folder {}", dir.display()))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// `file` can be written: not a folder, in a folder that can be written.
pub fn writable_file(file: &Path) -> Result<()> {
    if file.is_dir() {
        bail!(
            "{} is a folder: give a file path for this output",
            file.display()
        );
    }
    match file.parent() {
        Some(d) if !d.as_os_str().is_empty() => writable_dir(d),
        _ => writable_dir(Path::new(".")),
    }
}

/// The outputs `names` under `dir`, none of them taken by a folder.
pub fn writable_files_in(dir: &Path, names: &[&str]) -> Result<()> {
    writable_dir(dir)?;
    for n in names {
        writable_file(&dir.join(n))?;
    }
    Ok(())
}
