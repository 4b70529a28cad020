//! Frames as PNG files (8- or 16-bit greyscale).

use super::Frame;
use std::path::Path;

/// Write `f` to `path` as a greyscale PNG of its bit depth.
pub fn write_png(f: &Frame, path: &Path) -> anyhow::Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let file = std::io::BufWriter::new(std::fs::File::create(path)?);
    let mut enc = png::Encoder::new(file, f.width, f.height);
    enc.set_color(png::ColorType::Grayscale);
    if f.bit_depth == 8 {
        enc.set_depth(png::BitDepth::Eight);
        enc.write_header()?.write_image_data(&f.data)?;
    } else {
        // PNG stores 16-bit samples big-endian.
        enc.set_depth(png::BitDepth::Sixteen);
        let be: Vec<u8> = f.data.chunks_exact(2).flat_map(|c| [c[1], c[0]]).collect();
        enc.write_header()?.write_image_data(&be)?;
    }
    Ok(())
}
