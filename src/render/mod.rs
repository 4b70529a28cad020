//! Synthetic shadowgraphs: the camera model (`shadowgraph`) over the
//! late-time droplet (`late_time`), and image analysis
//! (`analysis`) as the experiment measures silhouettes.

pub mod analysis;
pub mod png;
pub mod shadowgraph;

pub use shadowgraph::{Frame, ShadowgraphCamera, render};

#[cfg(test)]
mod tests {
    use super::analysis::{extents, fit_velocity, rear_semi_axis_from_side};
    use super::*;
    use crate::late_time::{LateTimeModel, LateTimeParams};

    /// The loop the real rig closes: the shell velocities a shot gives
    /// (here 80 m/s front, 150 m/s rear) drive the late-time model; a delay
    /// series of synthetic frames, measured at 50 % of I0, gives back the
    /// velocities within the pixel-limited error (plus the oscillator's
    /// deceleration over the series, < 1 m/s here).
    #[test]
    fn velocities_measured_from_images_match_the_shells() {
        let (vf, vr) = (80.0, 150.0);
        let model = LateTimeModel::new(LateTimeParams::tin(24.5e-6, vf, vr));
        let delays = [100e-9, 200e-9, 300e-9, 400e-9];
        let (mut vertical, mut rear_axis) = (Vec::new(), Vec::new());
        let mut pixel = 0.0;
        for &d in &delays {
            let rear = ShadowgraphCamera {
                width: 768,
                height: 768,
                ..ShadowgraphCamera::rear(d)
            };
            let side = ShadowgraphCamera {
                width: 768,
                height: 768,
                ..ShadowgraphCamera::side(d)
            };
            pixel = rear.object_pixel_m();
            let er = extents(&render(&rear, &model).unwrap()).unwrap();
            let es = extents(&render(&side, &model).unwrap()).unwrap();
            vertical.push(er.vertical_px);
            let b = 0.5 * er.vertical_px * pixel;
            rear_axis.push(2.0 * rear_semi_axis_from_side(es.horizontal_px * pixel, b) / pixel);
        }
        let front = fit_velocity(&delays, &vertical, pixel).unwrap();
        let rear = fit_velocity(&delays, &rear_axis, pixel).unwrap();
        eprintln!("measured from images: front {front:?} (model {vf}), rear {rear:?} (model {vr})");
        assert!(
            (front.velocity_m_s - vf).abs() < front.pixel_error_m_s + 1.0,
            "front: {front:?} vs {vf}"
        );
        // The side view foreshortens x by sin 30°: twice the pixel error.
        assert!(
            (rear.velocity_m_s - vr).abs()
                < 2.0 * rear.pixel_error_m_s + 4.0 * front.pixel_error_m_s + 1.0,
            "rear: {rear:?} vs {vr}"
        );
    }

    /// A linearly polarised shot's elliptical section in the rear view
    /// (image columns along +y, rows along +z): with the E field along y the
    /// silhouette is 2 b_E wide and 2 b_⊥ high, b_E and b_⊥ the transverse
    /// radii of axially symmetric shells at v̄(1 ± ε) (each azimuth its own
    /// oscillator); with E along z the two swap. A delay series measured
    /// across the columns gives v̄(1 + ε), the speed along E.
    #[test]
    fn the_rear_camera_sees_the_polarisation_ellipse() {
        let (v, eps) = (80.0, 0.3);
        let base = LateTimeParams::tin(24.5e-6, v, 150.0);
        let round = |v0: f64| LateTimeModel::new(LateTimeParams::tin(24.5e-6, v0, 150.0));
        let radius = |m: &LateTimeModel, t: f64| match m.body_at(t) {
            crate::late_time::LateTimeBody::Shell { transverse_m, .. } => transverse_m,
            other => panic!("not a shell at {t}: {other:?}"),
        };
        let (along, across) = (round(v * (1.0 + eps)), round(v * (1.0 - eps)));
        let delays = [100e-9, 200e-9, 300e-9, 400e-9];
        for angle in [0.0, std::f64::consts::FRAC_PI_2] {
            let model = LateTimeModel::new(base.clone().with_transverse_contrast(eps, angle));
            let mut widths = Vec::new();
            let mut pixel = 0.0;
            for &d in &delays {
                let cam = ShadowgraphCamera {
                    width: 768,
                    height: 768,
                    ..ShadowgraphCamera::rear(d)
                };
                pixel = cam.object_pixel_m();
                let e = extents(&render(&cam, &model).unwrap()).unwrap();
                let (w_want, h_want) = if angle == 0.0 {
                    (radius(&along, d), radius(&across, d))
                } else {
                    (radius(&across, d), radius(&along, d))
                };
                for (got, want, what) in [
                    (e.horizontal_px, w_want, "width"),
                    (e.vertical_px, h_want, "height"),
                ] {
                    let want = 2.0 * want / pixel;
                    assert!(
                        (got - want).abs() < 2.5,
                        "E at {angle} rad, {d:e} s: {what} {got} px, want {want:.1}"
                    );
                }
                widths.push(if angle == 0.0 {
                    e.horizontal_px
                } else {
                    e.vertical_px
                });
            }
            let fit = fit_velocity(&delays, &widths, pixel).unwrap();
            assert!(
                (fit.velocity_m_s - v * (1.0 + eps)).abs() < fit.pixel_error_m_s + 1.0,
                "E at {angle} rad: {fit:?} vs {}",
                v * (1.0 + eps)
            );
        }
    }

    /// The rear camera at `delay_s`, 768 × 768 px with a 1 ns exposure (no
    /// motion blur), and its frame of `model`; `DROPLET_RIG_TEST_PNG=DIR`
    /// writes the frame as `DIR/<example>`.
    fn sharp_rear_frame(
        model: &LateTimeModel,
        delay_s: f64,
        example: &str,
    ) -> (ShadowgraphCamera, Frame) {
        let cam = ShadowgraphCamera {
            width: 768,
            height: 768,
            exposure_s: 1e-9,
            ..ShadowgraphCamera::rear(delay_s)
        };
        let frame = render(&cam, model).unwrap();
        if let Ok(dir) = std::env::var("DROPLET_RIG_TEST_PNG") {
            png::write_png(&frame, &std::path::Path::new(&dir).join(example)).unwrap();
        }
        (cam, frame)
    }

    /// A rear half that broke first ([`LateTimeModel::detached_at`]):
    /// between its break-up and the front's, the side camera draws the
    /// front half-shell and, beside it, the rear's fragments. The front
    /// half (x ≤ 0, semi-axes f and b) reaches at most √3/2·b along the
    /// image's horizontal axis u = (½, −√3/2, 0) (at its rim); dark pixels
    /// beyond that, where the rear's fragments fly, are the fragments.
    #[test]
    fn the_side_camera_sees_the_fragments_of_a_rear_that_broke_first() {
        use crate::late_time::LateTimeBody;
        use crate::late_time::shell_wall::HalfWalls;
        let r0 = 24.5e-6;
        let walls = HalfWalls {
            rear: 0.3,
            front: 1.0,
        };
        let model =
            LateTimeModel::new(LateTimeParams::tin(r0, 60.0, 120.0).with_thinnest_walls(walls));
        let (tr, _) = model.half_breakup().expect("the rear breaks first");
        let d = 0.5 * (tr + model.breakup_time().expect("then the front"));
        let LateTimeBody::Shell {
            rear_m,
            transverse_m,
            ..
        } = model.body_at(d)
        else {
            panic!("the front half-shell")
        };
        assert_eq!(rear_m, 0.0);
        let cam = ShadowgraphCamera {
            width: 1024,
            height: 1024,
            exposure_s: 1e-9,
            ..ShadowgraphCamera::side(d)
        };
        let (u, _, _) = cam.view.axes();
        let frame = render(&cam, &model).unwrap();
        let px = cam.object_pixel_m();
        let front_reach = 3f64.sqrt() / 2.0 * transverse_m;
        let debris_reach = model
            .detached_at(d)
            .iter()
            .map(|f| f.position_m.dot(u) + f.radius_m)
            .fold(0.0, f64::max);
        assert!(
            debris_reach > front_reach + 20e-6,
            "{debris_reach} {front_reach}"
        );
        // Columns past the front half's reach (and 3 px of blur) that hold
        // a pixel darker than half the background.
        let first = (frame.width as f64 / 2.0 + front_reach / px + 3.0).ceil() as usize;
        let dark = 0.5 * extents(&frame).unwrap().background;
        let dark_columns = (first..frame.width as usize)
            .filter(|&c| (0..frame.height as usize).any(|r| frame.value(c, r) < dark))
            .count();
        assert!(
            dark_columns as f64 > 10e-6 / px,
            "{dark_columns} dark columns"
        );
    }

    /// Jets in the rear view (image columns along +y, rows along +z): a
    /// polarised shell that throws jets along ±E (18 m/s, ε = 0.7, E along
    /// z; [`crate::late_time::lobe_jets`]) has collapsed to a drop by 10 µs;
    /// its silhouette is the drop's 2R0 wide and, with the jets, as tall as
    /// the model's outermost jet pieces reach (within the blur and 3 px).
    #[test]
    fn the_rear_camera_sees_the_jets_along_e() {
        let r0 = 24.5e-6;
        let model = LateTimeModel::new(
            LateTimeParams::tin(r0, 18.0, 0.0)
                .with_transverse_contrast(0.7, std::f64::consts::FRAC_PI_2),
        );
        let d = 10e-6;
        let (cam, frame) = sharp_rear_frame(&model, d, "example-jets-rear.png");
        let px = cam.object_pixel_m();
        let e = extents(&frame).unwrap();
        assert!((e.horizontal_px - 2.0 * r0 / px).abs() < 3.0, "{e:?}");
        let reach = model
            .jets_at(d)
            .iter()
            .map(|f| f.position_m.z.abs() + f.radius_m)
            .fold(0.0, f64::max);
        assert!(reach > r0 + 20e-6);
        assert!(
            (e.vertical_px - 2.0 * reach / px).abs() < 3.0,
            "{e:?} vs {}",
            2.0 * reach / px
        );
        // Without the contrast: a round drop.
        let round = LateTimeModel::new(LateTimeParams::tin(r0, 18.0, 0.0));
        let e = extents(&render(&cam, &round).unwrap()).unwrap();
        assert!((e.vertical_px - e.horizontal_px).abs() < 2.0, "{e:?}");
    }

    /// Jets on the ring in the rear view (the seed's 1.5e13 W/cm² frames):
    /// a shell just above its break-up threshold (17.25 m/s, ε = 0.8, E
    /// along z = the rows, 30 % of the mass in the ring) throws its jets at
    /// the lobes' onset (3.60 µs) and breaks up at 3.95 µs; at 6 µs the
    /// silhouette is the ring's outer diameter wide (within 3 px) and, with
    /// the jets, as tall as their reach, more than 20 µm beyond the ring on
    /// each side; without the contrast the ring is as tall as wide (3 px).
    /// `DROPLET_RIG_TEST_PNG=DIR` writes the frame as
    /// `DIR/example-jets-on-ring-rear.png`.
    #[test]
    fn the_rear_camera_sees_jets_on_the_ring() {
        let (r0, v, d) = (24.5e-6, 17.25, 6e-6);
        let params = LateTimeParams::tin(r0, v, v).with_ring(0.3);
        let model = LateTimeModel::new(
            params
                .clone()
                .with_transverse_contrast(0.8, std::f64::consts::FRAC_PI_2),
        );
        let (cam, frame) = sharp_rear_frame(&model, d, "example-jets-on-ring-rear.png");
        let px = cam.object_pixel_m();
        let ring = model.ring().expect("a ring");
        let edge = ring.motion(d).0 + ring.tube_radius_at(d);
        let reach = model
            .jets_at(d)
            .iter()
            .map(|f| f.position_m.z.abs() + f.radius_m)
            .fold(0.0, f64::max);
        assert!(reach > edge + 10e-6, "jets {reach} ring {edge}");
        let e = extents(&frame).unwrap();
        eprintln!("{e:?}: ring edge {edge} m, jets' reach {reach} m");
        assert!((e.horizontal_px - 2.0 * edge / px).abs() < 3.0, "{e:?}");
        assert!(
            (e.vertical_px - 2.0 * reach / px).abs() < 3.0,
            "{e:?} vs {}",
            2.0 * reach / px
        );
        let plain = LateTimeModel::new(params);
        let e = extents(&render(&cam, &plain).unwrap()).unwrap();
        assert!((e.vertical_px - e.horizontal_px).abs() < 3.0, "{e:?}");
    }

    /// The ℓ = 3 lobes' four jets in the rear view (15 m/s, rim contrasts
    /// −0.7 front and +0.7 rear, E along y = the image columns): at 10 µs
    /// the drop has dark arms along ±y (the rear jets, along E) and ±z (the
    /// front jets, across it) 12 µm beyond its edge, and none on the
    /// diagonals; the ℓ = 2 lobes' jets (ε = 0.7 both) give arms along ±y
    /// only. `DROPLET_RIG_TEST_PNG=DIR` writes the frame as
    /// `DIR/example-four-jets-rear.png`.
    #[test]
    fn the_rear_camera_sees_a_cross_of_four_jets() {
        let r0 = 24.5e-6;
        let cam = ShadowgraphCamera {
            width: 768,
            height: 768,
            exposure_s: 1e-9,
            ..ShadowgraphCamera::rear(10e-6)
        };
        let px = cam.object_pixel_m();
        // Darkness (1 − I/I_background) at 12 µm beyond the drop's edge
        // towards +y, −y, +z, −z, then the four diagonals.
        let arms = |m: &LateTimeModel, name: Option<&str>| {
            let f = render(&cam, m).unwrap();
            if let (Ok(dir), Some(name)) = (std::env::var("DROPLET_RIG_TEST_PNG"), name) {
                png::write_png(&f, &std::path::Path::new(&dir).join(name)).unwrap();
            }
            let bg = f.value(0, 0);
            let (mut sc, mut sr, mut n) = (0.0, 0.0, 0.0);
            for r in 0..f.height as usize {
                for c in 0..f.width as usize {
                    if f.value(c, r) < 0.5 * bg {
                        (sc, sr, n) = (sc + c as f64, sr + r as f64, n + 1.0);
                    }
                }
            }
            let (c0, r0px) = (sc / n, sr / n);
            let d = (r0 + 12e-6) / px;
            let h = std::f64::consts::FRAC_1_SQRT_2;
            [
                (1.0, 0.0),
                (-1.0, 0.0),
                (0.0, 1.0),
                (0.0, -1.0),
                (h, h),
                (-h, h),
                (h, -h),
                (-h, -h),
            ]
            .map(|(u, v): (f64, f64)| {
                let (c, r) = (
                    (c0 + u * d).round() as usize,
                    (r0px + v * d).round() as usize,
                );
                1.0 - f.value(c, r) / bg
            })
        };
        let cross = LateTimeModel::new(
            LateTimeParams::tin(r0, 15.0, 15.0)
                .with_transverse_contrast(-0.7, 0.0)
                .with_rear_transverse_contrast(Some(0.7)),
        );
        assert_eq!(cross.jets().len(), 4);
        let a = arms(&cross, Some("example-four-jets-rear.png"));
        assert!(a[..4].iter().all(|x| *x > 0.2), "arms {a:?}");
        assert!(a[4..].iter().all(|x| *x < 0.05), "diagonals {a:?}");
        let two = LateTimeModel::new(
            LateTimeParams::tin(r0, 15.0, 15.0).with_transverse_contrast(0.7, 0.0),
        );
        assert_eq!(two.jets().len(), 2);
        let b = arms(&two, None);
        assert!(b[..2].iter().all(|x| *x > 0.2), "arms along E {b:?}");
        assert!(b[2..].iter().all(|x| *x < 0.05), "nothing across E {b:?}");
    }

    /// The equatorial ring as the rear camera records it: after the shell's
    /// break-up the dark silhouette is the ring, 2(R + a) across, with R
    /// and a the model's ring radius and tube radius at that delay (the
    /// cap fragments inside are defocused and grey); the ring's expansion
    /// measured from a delay series is its speed.
    #[test]
    fn the_rear_camera_records_the_ring_at_its_radius() {
        let model = LateTimeModel::new(LateTimeParams::tin(24.5e-6, 60.0, 120.0).with_ring(0.3));
        let ring = model.ring().expect("a ring").clone();
        let delays: Vec<f64> = (1..=4)
            .map(|k| ring.formed_s + k as f64 * 0.2 * (ring.breakup_s - ring.formed_s))
            .collect();
        let mut across = Vec::new();
        let mut pixel = 0.0;
        for &d in &delays {
            let cam = ShadowgraphCamera {
                magnification: 2.0,
                width: 1024,
                height: 1024,
                ..ShadowgraphCamera::rear(d)
            };
            pixel = cam.object_pixel_m();
            let e = extents(&render(&cam, &model).unwrap()).unwrap();
            let (r, _) = ring.motion(d);
            let want = 2.0 * (r + ring.tube_radius_at(d)) / pixel;
            assert!(
                (e.horizontal_px - want).abs() < 3.0,
                "{d:e} s: {} px across, ring {want:.1} px",
                e.horizontal_px
            );
            across.push(e.horizontal_px);
        }
        let v = fit_velocity(&delays, &across, pixel).unwrap();
        let (_, v_mid) = ring.motion(0.5 * (delays[0] + delays[3]));
        assert!(
            (v.velocity_m_s - v_mid).abs() < v.pixel_error_m_s + 1.0,
            "{v:?} vs {v_mid}"
        );
    }
}
