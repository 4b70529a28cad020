//! Back-lit shadowgraphs of the late-time droplet (docs/physics.md §8):
//! transmitted intensity I = I0 exp(−t_m/ℓ) from the projected metal
//! thickness t_m along the view (Beer–Lambert; tin's absorption length
//! ℓ ≈ 10 nm, so > 30–50 nm of metal is black), averaged over sub-frames
//! of the back-light pulse (fast debris and the droplet's fall smear),
//! blurred by the optics' Gaussian PSF (σ = 0.21 λ/NA), with fragments off
//! the focal plane spread by their defocus (blur diameter 2 Δz NA), then turned into
//! electrons with shot and read noise, gain and 8- or 16-bit output.

use crate::field_error::FieldError;
use crate::late_time::{Fragment, LateTimeBody, LateTimeModel};
use crate::rig::camera::View;
use glam::DVec3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// Largest sensor (pixels): the memory cap of one frame.
pub const MAX_PIXELS: u64 = 64 * 1024 * 1024;

/// A shadowgraph camera (SI).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ShadowgraphCamera {
    /// Name (`side`, `rear`).
    pub name: String,
    /// View.
    pub view: View,
    /// Delay after the pulse (s).
    pub delay_s: f64,
    /// Back-light pulse length (s).
    pub exposure_s: f64,
    /// Sub-frames averaged over the exposure.
    pub sub_frames: u32,
    /// Optical magnification.
    pub magnification: f64,
    /// Sensor pixel pitch (m).
    pub pixel_pitch_m: f64,
    /// Sensor width (pixels).
    pub width: u32,
    /// Sensor height (pixels).
    pub height: u32,
    /// Numerical aperture.
    pub numerical_aperture: f64,
    /// Back-light wavelength (m).
    pub wavelength_m: f64,
    /// Absorption length of tin at the wavelength (m).
    pub absorption_length_m: f64,
    /// Fall velocity of the droplet (−z, m/s).
    pub fall_velocity_m_s: f64,
    /// Electrons at full illumination.
    pub full_well_e: f64,
    /// Read noise (electrons rms).
    pub read_noise_e: f64,
    /// Output bits: 8 or 16.
    pub bit_depth: u8,
    /// Noise seed.
    pub seed: u64,
}

impl ShadowgraphCamera {
    /// The rig's side camera: 10×, 5 µm pixels (0.5 µm at the object),
    /// 512², NA 0.2 at 532 nm, a 30 ns back-light, 8 sub-frames, 8 bit.
    pub fn side(delay_s: f64) -> Self {
        ShadowgraphCamera {
            name: "side".into(),
            view: View::Side,
            delay_s,
            exposure_s: 30e-9,
            sub_frames: 8,
            magnification: 10.0,
            pixel_pitch_m: 5e-6,
            width: 512,
            height: 512,
            numerical_aperture: 0.2,
            wavelength_m: 532e-9,
            absorption_length_m: 10e-9,
            fall_velocity_m_s: 10.0,
            full_well_e: 20_000.0,
            read_noise_e: 5.0,
            bit_depth: 8,
            seed: 1,
        }
    }
    /// The rear camera, same optics.
    pub fn rear(delay_s: f64) -> Self {
        ShadowgraphCamera {
            name: "rear".into(),
            view: View::Rear,
            ..ShadowgraphCamera::side(delay_s)
        }
    }

    /// Pixel size at the object (m).
    pub fn object_pixel_m(&self) -> f64 {
        self.pixel_pitch_m / self.magnification
    }

    /// Check every range.
    pub fn validate(&self) -> Result<(), FieldError> {
        use crate::rig::in_range;
        in_range("delay_s", self.delay_s, 0.0, 100e-6, "s")?;
        in_range("exposure_s", self.exposure_s, 1e-12, 1e-3, "s")?;
        in_range("sub_frames", self.sub_frames as f64, 1.0, 256.0, "")?;
        in_range("magnification", self.magnification, 0.01, 1000.0, "")?;
        in_range("pixel_pitch_m", self.pixel_pitch_m, 0.1e-6, 100e-6, "m")?;
        in_range("width", self.width as f64, 8.0, 16384.0, "px")?;
        in_range("height", self.height as f64, 8.0, 16384.0, "px")?;
        in_range(
            "width × height",
            self.width as f64 * self.height as f64,
            64.0,
            MAX_PIXELS as f64,
            "px",
        )?;
        in_range(
            "numerical_aperture",
            self.numerical_aperture,
            0.001,
            0.95,
            "",
        )?;
        in_range("wavelength_m", self.wavelength_m, 200e-9, 2e-6, "m")?;
        in_range(
            "absorption_length_m",
            self.absorption_length_m,
            1e-10,
            1e-6,
            "m",
        )?;
        in_range(
            "fall_velocity_m_s",
            self.fall_velocity_m_s,
            0.0,
            100.0,
            "m/s",
        )?;
        in_range("full_well_e", self.full_well_e, 100.0, 1e7, "e-")?;
        in_range("read_noise_e", self.read_noise_e, 0.0, 1e4, "e-")?;
        in_range("bit_depth", self.bit_depth as f64, 8.0, 16.0, "")?;
        if self.bit_depth != 8 && self.bit_depth != 16 {
            return Err(FieldError::new(
                "bit_depth",
                format!("must be 8 or 16 (got {})", self.bit_depth),
            ));
        }
        Ok(())
    }
}

/// A rendered frame.
#[derive(Clone, Debug)]
pub struct Frame {
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// 8 or 16.
    pub bit_depth: u8,
    /// Row-major from the top row; 16-bit samples little-endian.
    pub data: Vec<u8>,
    /// Noise-free transmitted intensity I/I0 per pixel (after blur).
    pub transmission: Vec<f32>,
}

impl Frame {
    /// The ROS encoding (`mono8` or `mono16`).
    pub fn encoding(&self) -> &'static str {
        if self.bit_depth == 8 {
            "mono8"
        } else {
            "mono16"
        }
    }
    /// The value of pixel (col, row) scaled to 0..1.
    pub fn value(&self, col: usize, row: usize) -> f64 {
        let i = row * self.width as usize + col;
        if self.bit_depth == 8 {
            self.data[i] as f64 / 255.0
        } else {
            u16::from_le_bytes([self.data[2 * i], self.data[2 * i + 1]]) as f64 / 65535.0
        }
    }
}

/// Metal path length (m) along the ray `q + s L` (droplet frame) through
/// the body.
fn path_through(body: &LateTimeBody, q: DVec3, look: DVec3) -> f64 {
    match body {
        LateTimeBody::Shell {
            centre_m,
            front_m,
            rear_m,
            transverse_m,
            rear_shape,
            thickness_m,
            front_ellipticity,
            rear_ellipticity,
            e_field,
        } => {
            let q = q - *centre_m;
            let b = *transverse_m;
            // Rays that pass the laser axis farther than the widest section
            // cross no wall ([`widest_section`]); `thickness_map` already
            // skips those outside the bounding sphere.
            if ray_axis_distance(q, look) > widest_section(b, *front_ellipticity, *rear_ellipticity)
            {
                return 0.0;
            }
            // Each half's elliptical section is the round one stretched by
            // S = (1 + η) along E, (1 − η) across it (η that half's): solve
            // in the round frame (q' = S⁻¹q, L' = S⁻¹L keep the ray
            // parameter s), and map the normal back by S⁻ᵀ = S⁻¹.
            // A round section (η = 0, the usual case) skips the map.
            let unstretch = |v: DVec3, eta: f64| {
                if eta == 0.0 {
                    return v;
                }
                let along = *e_field * v.dot(*e_field);
                let across = DVec3::new(0.0, v.y, v.z) - along;
                DVec3::new(v.x, 0.0, 0.0) + along / (1.0 + eta) + across / (1.0 - eta)
            };
            let mut path = 0.0;
            for (a, side, kappa, eta) in [
                (*front_m, -1.0, 1.0, *front_ellipticity),
                (*rear_m, 1.0, *rear_shape, *rear_ellipticity),
            ] {
                if a <= 0.0 || b <= 0.0 {
                    continue;
                }
                let (qr, lr) = (unstretch(q, eta), unstretch(look, eta));
                for (_, normal) in half_shell_hits(qr, lr, a, b, kappa, side) {
                    let cos = unstretch(normal, eta).normalize().dot(look).abs().max(1e-6);
                    // A grazing wall: at most the chord 2√(2 b h) of the wall.
                    path += (thickness_m / cos).min(2.0 * (2.0 * b * thickness_m).sqrt());
                }
            }
            path
        }
        LateTimeBody::Collapsed { centre_m, radius_m } => {
            let d = q - *centre_m;
            let rho2 = (d - look * d.dot(look)).length_squared();
            2.0 * (radius_m * radius_m - rho2).max(0.0).sqrt()
        }
        LateTimeBody::Fragments(_) => 0.0,
    }
}

/// The shell's widest radius from the laser axis: each half's quadric is
/// widest at the equator (b), its elliptical section stretched to at most
/// b(1 + |η|) (m).
fn widest_section(transverse_m: f64, front_ellipticity: f64, rear_ellipticity: f64) -> f64 {
    transverse_m * (1.0 + front_ellipticity.abs().max(rear_ellipticity.abs()))
}

/// A sphere that holds all of `body` (centre, radius; m): no ray that
/// misses it meets metal.
fn bounding_sphere(body: &LateTimeBody) -> Option<(DVec3, f64)> {
    match body {
        LateTimeBody::Shell {
            centre_m,
            front_m,
            rear_m,
            transverse_m: b,
            front_ellipticity: ef,
            rear_ellipticity: er,
            ..
        } => Some((
            *centre_m,
            front_m.max(*rear_m).max(widest_section(*b, *ef, *er)),
        )),
        LateTimeBody::Collapsed { centre_m, radius_m } => Some((*centre_m, *radius_m)),
        LateTimeBody::Fragments(_) => None,
    }
}

/// The closest approach of the line `q + s L` to the laser (x) axis
/// through the origin: |q·n|/|n| with n = L × x̂, or q's distance from
/// the axis for a ray along it.
fn ray_axis_distance(q: DVec3, look: DVec3) -> f64 {
    let n = look.cross(DVec3::X);
    let n2 = n.length_squared();
    if n2 > 1e-24 {
        q.dot(n).abs() / n2.sqrt()
    } else {
        (q.y * q.y + q.z * q.z).sqrt()
    }
}

/// Where the ray `q + s L` crosses one half of the shell, with the
/// surface normal there: the quadric y² + z² = b²(1 + βX + γX²), X =
/// side·x ∈ [0, a], β = (κ − 1)/a, γ = −κ/a² (κ = 1 the half-ellipsoid,
/// −1 the cone; `late_time`, "Rear shape"), side −1 the front half.
fn half_shell_hits(
    q: DVec3,
    look: DVec3,
    a: f64,
    b: f64,
    kappa: f64,
    side: f64,
) -> impl Iterator<Item = (DVec3, DVec3)> {
    let (beta, gamma) = ((kappa - 1.0) / a, -kappa / (a * a));
    let (xq, lx) = (side * q.x, side * look.x);
    let b2 = b * b;
    let qa = look.y * look.y + look.z * look.z - b2 * gamma * lx * lx;
    let qb = 2.0 * (q.y * look.y + q.z * look.z) - b2 * (beta * lx + 2.0 * gamma * xq * lx);
    let qc = q.y * q.y + q.z * q.z - b2 * (1.0 + beta * xq + gamma * xq * xq);
    let roots: [Option<f64>; 2] = if qa == 0.0 {
        [(qb != 0.0).then(|| -qc / qb), None]
    } else {
        let disc = qb * qb - 4.0 * qa * qc;
        if disc <= 0.0 {
            [None, None]
        } else {
            let d = disc.sqrt();
            [Some((-qb - d) / (2.0 * qa)), Some((-qb + d) / (2.0 * qa))]
        }
    };
    roots.into_iter().flatten().filter_map(move |s| {
        let x = q + look * s;
        let big_x = side * x.x;
        (0.0..=a).contains(&big_x).then(|| {
            let normal = DVec3::new(
                -side * b2 * (beta + 2.0 * gamma * big_x),
                2.0 * x.y,
                2.0 * x.z,
            );
            (x, normal)
        })
    })
}

/// The camera's image-plane geometry.
struct Plane {
    u: DVec3,
    v: DVec3,
    look: DVec3,
    px: f64,
    w: usize,
    h: usize,
}

impl Plane {
    fn new(cam: &ShadowgraphCamera) -> Self {
        let (u, v, look) = cam.view.axes();
        Plane {
            u,
            v,
            look,
            px: cam.object_pixel_m(),
            w: cam.width as usize,
            h: cam.height as usize,
        }
    }
    /// The point on the focal plane (through the origin) at pixel centre.
    fn point(&self, col: usize, row: usize) -> DVec3 {
        let x = (col as f64 + 0.5 - 0.5 * self.w as f64) * self.px;
        let y = (0.5 * self.h as f64 - row as f64 - 0.5) * self.px;
        self.u * x + self.v * y
    }
    /// The columns of `row` whose rays may pass within `radius` of
    /// `centre`, one pixel of margin either side: along the row the
    /// squared distance of the ray from the centre is |w + u x|², w the
    /// row start's offset across the line of sight, so x lies within
    /// −w·u ± √((w·u)² − |w|² + radius²).
    fn columns_within(&self, row: usize, centre: DVec3, radius: f64) -> std::ops::Range<usize> {
        let start = self.point(0, row) - centre;
        let w = start - self.look * start.dot(self.look);
        let wu = w.dot(self.u);
        let disc = wu * wu - w.length_squared() + radius * radius;
        if disc < 0.0 {
            return 0..0;
        }
        let (lo, hi) = ((-wu - disc.sqrt()) / self.px, (-wu + disc.sqrt()) / self.px);
        let first = (lo.floor() - 1.0).max(0.0) as usize;
        let last = ((hi.ceil() + 2.0).max(0.0) as usize).min(self.w);
        first.min(last)..last
    }
    /// Fractional pixel (col, row) of a point.
    fn pixel_of(&self, p: DVec3) -> (f64, f64) {
        (
            p.dot(self.u) / self.px + 0.5 * self.w as f64,
            0.5 * self.h as f64 - p.dot(self.v) / self.px,
        )
    }
}

/// Metal thickness (m) per pixel of one sub-frame, written over `t` (for fragments, the
/// equivalent thickness −ℓ ln(1 − a) of the light fraction a they block);
/// the body is shifted by `offset` (the fall).
///
/// A fragment in focus blocks exp(−chord/ℓ) (Beer–Lambert). A fragment at
/// depth Δz from the focal plane is out of focus over a disc of the defocus
/// blur radius |Δz| NA (diameter 2|Δz| NA); defocus spreads its shadow, not
/// its metal: it removes the fraction (r/r_blur)² of the light over that
/// disc, so far fragments turn grey. A fragment smaller than a pixel
/// removes its cross-section over the pixel's area. (A shell's silhouette
/// edge, its rim, lies in the focal plane: it gets the in-focus PSF only.)
///
/// Rows are filled in parallel; each pixel sums its fragments in their
/// order, so the map is the same for any number of threads.
fn thickness_map(
    body: &LateTimeBody,
    plane: &Plane,
    offset: DVec3,
    na: f64,
    ell: f64,
    t: &mut [f64],
) {
    match body {
        LateTimeBody::Fragments(frags) => {
            t.fill(0.0);
            add_fragments(frags, plane, offset, na, ell, t);
        }
        _ => {
            let bounds = bounding_sphere(body).map(|(c, r)| (c + offset, r));
            t.par_chunks_mut(plane.w)
                .enumerate()
                .for_each(|(row, line)| {
                    line.fill(0.0);
                    let cols = bounds.map_or(0..plane.w, |(c, r)| plane.columns_within(row, c, r));
                    for col in cols {
                        line[col] = path_through(body, plane.point(col, row) - offset, plane.look);
                    }
                });
        }
    }
}

/// Where one fragment's shadow falls on the image (pixels), worked out
/// once per sub-frame so that each row only tests which shadows cross it.
struct Footprint {
    /// Fractional pixel of the centre.
    cu: f64,
    cv: f64,
    /// Rows and columns of its disc's bounding box.
    rows: std::ops::Range<usize>,
    cols: std::ops::Range<usize>,
    /// The disc's radius squared, and the fragment's (m²).
    reach2: f64,
    r2: f64,
    /// Its chord (in focus) or a uniform equivalent thickness.
    shadow: Shadow,
}

/// What a fragment adds to the pixels its footprint covers.
enum Shadow {
    /// In focus: the chord 2√(r² − ρ²) through the sphere.
    Chord,
    /// Defocused over its disc, or smaller than its one pixel: the
    /// equivalent thickness −ℓ ln(1 − a) of the light fraction a it blocks.
    Uniform(f64),
}

impl Footprint {
    /// The footprint of `f` shifted by `offset`, or none off the image.
    fn of(f: &Fragment, plane: &Plane, offset: DVec3, na: f64, ell: f64) -> Option<Self> {
        let blocked = |a: f64| -ell * (1.0 - a.min(0.999)).ln();
        let area = plane.px * plane.px;
        let c = f.position_m + offset;
        let (cu, cv) = plane.pixel_of(c);
        let r = f.radius_m;
        let reach = r.max(c.dot(plane.look).abs() * na);
        let r_px = reach / plane.px;
        if r_px < 0.7 {
            // Smaller than a pixel: its cross-section over the pixel's area.
            let (col, row) = (cu.floor(), cv.floor());
            let inside =
                col >= 0.0 && row >= 0.0 && (col as usize) < plane.w && (row as usize) < plane.h;
            return inside.then(|| Footprint {
                cu,
                cv,
                rows: row as usize..row as usize + 1,
                cols: col as usize..col as usize + 1,
                reach2: f64::INFINITY,
                r2: r * r,
                shadow: Shadow::Uniform(blocked(std::f64::consts::PI * r * r / area)),
            });
        }
        let spread = (r / reach).powi(2);
        let rows =
            (cv - r_px).floor().max(0.0) as usize..((cv + r_px).ceil() as usize).min(plane.h);
        let cols =
            (cu - r_px).floor().max(0.0) as usize..((cu + r_px).ceil() as usize).min(plane.w);
        Some(Footprint {
            cu,
            cv,
            rows,
            cols,
            reach2: reach * reach,
            r2: r * r,
            shadow: if spread >= 1.0 {
                Shadow::Chord
            } else {
                Shadow::Uniform(blocked(spread))
            },
        })
    }
}

/// Add the fragments' shadows to the thickness map `t`, rows in parallel.
fn add_fragments(
    frags: &[Fragment],
    plane: &Plane,
    offset: DVec3,
    na: f64,
    ell: f64,
    t: &mut [f64],
) {
    let prints = footprints(frags, plane, offset, na, ell);
    t.par_chunks_mut(plane.w)
        .enumerate()
        .for_each(|(row, line)| fragments_row(&prints, plane.px, row, line));
}

/// Every fragment's footprint on the image, in the fragments' order.
fn footprints(
    frags: &[Fragment],
    plane: &Plane,
    offset: DVec3,
    na: f64,
    ell: f64,
) -> Vec<Footprint> {
    frags
        .iter()
        .filter_map(|f| Footprint::of(f, plane, offset, na, ell))
        .collect()
}

/// One row of [`thickness_map`] for a fragment cloud: each fragment's
/// shadow where it covers this row, added to `t`.
fn fragments_row(prints: &[Footprint], px: f64, row: usize, t: &mut [f64]) {
    let area = px * px;
    for f in prints.iter().filter(|f| f.rows.contains(&row)) {
        let dv = row as f64 + 0.5 - f.cv;
        for (col, v) in t.iter_mut().enumerate().take(f.cols.end).skip(f.cols.start) {
            let du = col as f64 + 0.5 - f.cu;
            let rho2 = (du * du + dv * dv) * area;
            if rho2 >= f.reach2 {
                continue;
            }
            *v += match f.shadow {
                Shadow::Chord => 2.0 * (f.r2 - rho2).max(0.0).sqrt(),
                Shadow::Uniform(d) => d,
            };
        }
    }
}

/// Separable Gaussian blur of `img` (w × h) with σ in pixels; the
/// background beyond the edges is 1 (full transmission).
fn blur(img: &mut [f32], w: usize, h: usize, sigma_px: f64) {
    if sigma_px < 0.05 {
        return;
    }
    let r = (3.0 * sigma_px).ceil() as isize;
    let k: Vec<f32> = (-r..=r)
        .map(|i| (-(i * i) as f64 / (2.0 * sigma_px * sigma_px)).exp() as f32)
        .collect();
    let norm: f32 = k.iter().sum();
    let at = |img: &[f32], x: isize, y: isize| {
        if x < 0 || y < 0 || x >= w as isize || y >= h as isize {
            1.0
        } else {
            img[y as usize * w + x as usize]
        }
    };
    // Rows in parallel; each pixel's sum runs in the same order.
    let mut tmp = vec![0f32; w * h];
    tmp.par_chunks_mut(w).enumerate().for_each(|(y, line)| {
        for (x, v) in line.iter_mut().enumerate() {
            *v = (-r..=r)
                .map(|i| k[(i + r) as usize] * at(img, x as isize + i, y as isize))
                .sum::<f32>()
                / norm;
        }
    });
    img.par_chunks_mut(w).enumerate().for_each(|(y, line)| {
        for (x, v) in line.iter_mut().enumerate() {
            *v = (-r..=r)
                .map(|i| k[(i + r) as usize] * at(&tmp, x as isize, y as isize + i))
                .sum::<f32>()
                / norm;
        }
    });
}

/// Render the shadowgraph of `model` seen by `cam` at its delay.
pub fn render(cam: &ShadowgraphCamera, model: &LateTimeModel) -> Result<Frame, FieldError> {
    cam.validate()?;
    let plane = Plane::new(cam);
    let n = plane.w * plane.h;
    let mut trans = vec![0f32; n];
    // One thickness buffer for all sub-frames: a fresh one per sub-frame
    // costs its page faults again, and on this VM each fault's TLB
    // shootdown across the worker threads cost more than the rays.
    let mut map = vec![0.0; n];
    for k in 0..cam.sub_frames {
        let t = (cam.delay_s + cam.exposure_s * ((k as f64 + 0.5) / cam.sub_frames as f64 - 0.5))
            .max(0.0);
        let body = model.body_at(t);
        let offset = DVec3::NEG_Z * cam.fall_velocity_m_s * t;
        let (na, ell) = (cam.numerical_aperture, cam.absorption_length_m);
        thickness_map(&body, &plane, offset, na, ell, &mut map);
        // The jets from the lobes and the fragments of a half that broke
        // first, if any, with the body.
        let jets = model.detached_at(t);
        if !jets.is_empty() {
            add_fragments(&jets, &plane, offset, na, ell, &mut map);
        }
        let share = 1.0 / cam.sub_frames as f32;
        trans
            .par_iter_mut()
            .zip(map.par_iter())
            .for_each(|(o, &m)| {
                // Most of a frame is clear: exp(0) = 1 without the call.
                *o += if m == 0.0 {
                    share
                } else {
                    (-m / cam.absorption_length_m).exp() as f32 * share
                };
            });
    }
    let sigma_psf = 0.21 * cam.wavelength_m / cam.numerical_aperture;
    blur(&mut trans, plane.w, plane.h, sigma_psf / plane.px);
    Ok(Frame {
        width: cam.width,
        height: cam.height,
        bit_depth: cam.bit_depth,
        data: digitise(cam, &trans),
        transmission: trans,
    })
}

/// Electrons with shot and read noise, to 8- or 16-bit counts (little
/// endian for 16 bits). Each row draws from its own ChaCha stream of the
/// camera's seed (stream = row), so rows digitise in parallel and a frame
/// is the same for any number of threads; one Box–Muller pair per pixel
/// gives its shot-noise and read-noise normals.
fn digitise(cam: &ShadowgraphCamera, trans: &[f32]) -> Vec<u8> {
    let w = cam.width as usize;
    let bytes = cam.bit_depth as usize / 8;
    let mut out = vec![0u8; trans.len() * bytes];
    out.par_chunks_mut(w * bytes)
        .zip(trans.par_chunks(w))
        .enumerate()
        .for_each(|(row, (out, trans))| digitise_row(cam, row as u64, trans, out));
    out
}

/// One row of [`digitise`].
fn digitise_row(cam: &ShadowgraphCamera, row: u64, trans: &[f32], out: &mut [u8]) {
    use rand::RngExt;
    let mut rng = ChaCha8Rng::seed_from_u64(cam.seed);
    rng.set_stream(row);
    let full = if cam.bit_depth == 8 { 255.0 } else { 65535.0 };
    let bytes = cam.bit_depth as usize / 8;
    for (&t, o) in trans.iter().zip(out.chunks_exact_mut(bytes)) {
        let u1: f64 = rng.random::<f64>().max(f64::MIN_POSITIVE);
        let u2: f64 = rng.random();
        let (sin, cos) = (2.0 * std::f64::consts::PI * u2).sin_cos();
        let g = (-2.0 * u1.ln()).sqrt();
        let e = cam.full_well_e * t as f64;
        let e = e + e.max(0.0).sqrt() * g * cos + cam.read_noise_e * g * sin;
        let dn = (e / cam.full_well_e * full).round().clamp(0.0, full);
        if bytes == 1 {
            o[0] = dn as u8;
        } else {
            o.copy_from_slice(&(dn as u16).to_le_bytes());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::late_time::LateTimeParams;

    /// Rays across the rear half at mid-length x = a/2, along z at height
    /// y: they cross the wall iff y < b·√((1 − ½)(1 + κ/2)), 0.5 b for the
    /// cone and 0.866 b for the ellipsoid; the front half is unchanged.
    #[test]
    fn the_rear_half_is_hit_where_its_quadric_says() {
        let (a, b, h) = (60e-6, 40e-6, 1e-6);
        let shell = |kappa: f64| LateTimeBody::Shell {
            centre_m: DVec3::ZERO,
            front_m: 30e-6,
            rear_m: a,
            transverse_m: b,
            rear_shape: kappa,
            thickness_m: h,
            front_ellipticity: 0.0,
            rear_ellipticity: 0.0,
            e_field: DVec3::Y,
        };
        let path = |kappa: f64, x: f64, y: f64| {
            path_through(&shell(kappa), DVec3::new(x, y, -1e-3), DVec3::Z)
        };
        for (kappa, edge) in [(-1.0, 0.5), (0.0, 0.5f64.sqrt()), (1.0, 0.75f64.sqrt())] {
            assert!(
                path(kappa, a / 2.0, (edge - 0.01) * b) > 2.0 * h * 0.99,
                "{kappa}"
            );
            assert_eq!(path(kappa, a / 2.0, (edge + 0.01) * b), 0.0, "{kappa}");
        }
        // Through the axis just behind the rim: the cone's two walls, each
        // inclined to the ray so that it crosses h·√(1 + b²/a²) of metal;
        // the ellipsoid's walls there are parallel to the axis (h each).
        let slant = (1.0 + (b / a).powi(2)).sqrt();
        assert!((path(-1.0, 1e-9, 0.0) / (2.0 * h * slant) - 1.0).abs() < 1e-6);
        assert!((path(1.0, 1e-9, 0.0) / (2.0 * h) - 1.0).abs() < 1e-3);
        assert_eq!(path(-1.0, 1.01 * a, 0.0), 0.0);
        // The front half-ellipsoid (semi-axis 30 um) is the same for any κ.
        let f = |kappa: f64| path(kappa, -15e-6, 0.3 * b);
        assert_eq!(f(-1.0), f(1.0));
        assert!(f(1.0) > 0.0);
    }

    fn still() -> LateTimeModel {
        // No expansion: the 49 µm droplet as a solid sphere after collapse.
        let mut p = LateTimeParams::tin(24.5e-6, 1e-9, 0.0);
        p.centre_velocity_m_s = 0.0;
        LateTimeModel::new(p)
    }

    #[test]
    fn an_opaque_sphere_casts_a_disc_of_its_diameter() {
        let mut cam = ShadowgraphCamera::rear(20e-6);
        cam.fall_velocity_m_s = 0.0;
        cam.read_noise_e = 0.0;
        let f = render(&cam, &still()).unwrap();
        let dark = f.transmission.iter().filter(|t| **t < 0.5).count() as f64;
        let px = cam.object_pixel_m();
        let area = std::f64::consts::PI * 24.5e-6f64.powi(2) / (px * px);
        assert!((dark / area - 1.0).abs() < 0.02, "{dark} px vs {area}");
        // Centre black, corner at full illumination within the noise.
        assert!(f.value(256, 256) < 0.02 && f.value(2, 2) > 0.95);
    }

    #[test]
    fn bad_cameras_are_refused_with_the_field() {
        let mut c = ShadowgraphCamera::side(1e-6);
        c.magnification = 0.0;
        assert_eq!(render(&c, &still()).unwrap_err().field, "magnification");
        let mut c = ShadowgraphCamera::side(-1e-9);
        c.delay_s = -1e-9;
        assert_eq!(c.validate().unwrap_err().field, "delay_s");
        let mut c = ShadowgraphCamera::side(1e-6);
        c.width = 16384;
        c.height = 16384;
        assert_eq!(c.validate().unwrap_err().field, "width × height");
        let mut c = ShadowgraphCamera::side(1e-6);
        c.bit_depth = 12;
        assert_eq!(c.validate().unwrap_err().field, "bit_depth");
        let mut c = ShadowgraphCamera::side(1e-6);
        c.exposure_s = 0.0;
        assert_eq!(c.validate().unwrap_err().field, "exposure_s");
    }

    /// A uniform field at transmission t: the counts' mean is t·full scale
    /// and their variance (e + read²)(full/well)², e = t·well (Poisson shot
    /// noise and Gaussian read noise); neighbouring rows, which draw from
    /// different streams, are uncorrelated.
    #[test]
    fn digitised_noise_has_the_shot_and_read_variance() {
        let mut cam = ShadowgraphCamera::rear(1e-6);
        (cam.width, cam.height, cam.bit_depth) = (512, 512, 16);
        cam.read_noise_e = 40.0;
        let t = 0.3f32;
        let data = digitise(&cam, &vec![t; 512 * 512]);
        let dn: Vec<f64> = data
            .chunks_exact(2)
            .map(|b| u16::from_le_bytes([b[0], b[1]]) as f64)
            .collect();
        let scale = 65535.0 / cam.full_well_e;
        let e = cam.full_well_e * t as f64;
        let (mean_want, var_want) = (e * scale, (e + 40.0f64.powi(2)) * scale * scale);
        let n = dn.len() as f64;
        let mean = dn.iter().sum::<f64>() / n;
        let var = dn.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (n - 1.0);
        // 4σ of the mean; the variance's own spread is √(2/n) ≈ 0.3 %.
        assert!(
            (mean - mean_want).abs() < 4.0 * (var_want / n).sqrt(),
            "mean {mean} vs {mean_want}"
        );
        assert!(
            (var / var_want - 1.0).abs() < 0.02,
            "variance {var} vs {var_want}"
        );
        let row = |k: usize| &dn[k * 512..(k + 1) * 512];
        let corr = |a: &[f64], b: &[f64]| {
            a.iter()
                .zip(b)
                .map(|(x, y)| (x - mean) * (y - mean))
                .sum::<f64>()
                / (511.0 * var)
        };
        for k in [0, 1, 100, 510] {
            let c = corr(row(k), row(k + 1));
            assert!(c.abs() < 0.2, "rows {k} and {} correlate: {c}", k + 1);
        }
        assert_ne!(row(0), row(1));
    }

    /// The frame does not depend on how many threads render it: a shell
    /// with jets and a fragment cloud, on one thread and on the pool.
    #[test]
    fn a_frame_is_the_same_on_one_thread_and_on_many() {
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let many = rayon::ThreadPoolBuilder::new()
            .num_threads(3)
            .build()
            .unwrap();
        let cases = [
            (
                LateTimeParams::tin(24.5e-6, 18.0, 0.0).with_transverse_contrast(0.7, 0.0),
                10e-6,
            ),
            (LateTimeParams::tin(24.5e-6, 100.0, 150.0), 4e-6),
            (
                LateTimeParams::tin(24.5e-6, 130.0, 500.0).with_rear_cap(Some(0.14)),
                1e-6,
            ),
        ];
        for (p, delay) in cases {
            let m = LateTimeModel::new(p);
            let mut cam = ShadowgraphCamera::side(delay);
            // 2 µm pixels at the object: a 512 × 400 µm field.
            (cam.width, cam.height, cam.pixel_pitch_m) = (256, 200, 20e-6);
            cam.fall_velocity_m_s = 0.0;
            let a = one.install(|| render(&cam, &m).unwrap());
            let b = many.install(|| render(&cam, &m).unwrap());
            assert_eq!(a.data, b.data);
            assert_eq!(a.transmission, b.transmission);
            let darkest = a.transmission.iter().fold(1f32, |m, t| m.min(*t));
            assert!(
                darkest < 0.98,
                "something is in view at {delay} s: {darkest}"
            );
        }
    }

    /// The columns a row renders hold every ray that passes within the
    /// radius of the centre (brute force over all columns), for the side
    /// view's tilted line of sight and the rear view's.
    #[test]
    fn a_rows_columns_hold_every_ray_near_the_body() {
        for cam in [ShadowgraphCamera::side(1e-6), ShadowgraphCamera::rear(1e-6)] {
            let plane = Plane::new(&cam);
            for (centre, radius) in [
                (DVec3::new(3e-6, -20e-6, 7e-6), 60e-6),
                (DVec3::new(-60e-6, 40e-6, -30e-6), 25e-6),
                (DVec3::new(0.0, 0.0, 150e-6), 200e-6),
            ] {
                let mut hits = 0;
                for row in 0..plane.h {
                    let cols = plane.columns_within(row, centre, radius);
                    for col in 0..plane.w {
                        let d = plane.point(col, row) - centre;
                        let near = (d - plane.look * d.dot(plane.look)).length() <= radius;
                        if near {
                            hits += 1;
                            assert!(cols.contains(&col), "row {row} col {col} outside {cols:?}");
                        }
                    }
                    // The chord 2r plus the margins and the rounding.
                    assert!(cols.len() <= (2.0 * radius / plane.px) as usize + 6);
                }
                assert!(hits > 0);
            }
        }
    }

    #[test]
    fn a_thin_wall_is_black_and_exposure_smears_a_moving_edge() {
        // A 100 m/s shell at 0.3 µs: walls ~0.5 µm thick, far above 10 nm.
        let m = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 100.0, 100.0));
        let mut cam = ShadowgraphCamera::rear(0.3e-6);
        cam.fall_velocity_m_s = 0.0;
        let f = render(&cam, &m).unwrap();
        assert!(
            f.transmission[256 * 512 + 256] < 0.01,
            "two walls on the axis are opaque"
        );
        // The edge width (10 %..90 %) grows with the exposure: 100 m/s x 300 ns = 30 µm.
        let edge = |exposure: f64| {
            let mut c = cam.clone();
            c.exposure_s = exposure;
            let f = render(&c, &m).unwrap();
            let row = &f.transmission[256 * 512..257 * 512];
            row.iter().filter(|t| **t > 0.1 && **t < 0.9).count()
        };
        assert!(
            edge(300e-9) > edge(1e-9) + 20,
            "{} vs {}",
            edge(300e-9),
            edge(1e-9)
        );
    }
}
