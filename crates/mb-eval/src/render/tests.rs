use super::*;
use mb_core::FaceScalar;

fn quad(z: f64, half: f64, color_value: f32) -> TriangleMesh {
    TriangleMesh {
        vertices: vec![
            Point3::new(-half, -half, z),
            Point3::new(half, -half, z),
            Point3::new(half, half, z),
            Point3::new(-half, half, z),
        ],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
        face_scalars: vec![FaceScalar {
            name: "temperature".into(),
            values: vec![color_value; 2],
        }],
        ..TriangleMesh::default()
    }
}

fn top_camera() -> Camera {
    Camera::look_at(
        Point3::new(0.0, 0.0, 5.0),
        Point3::origin(),
        Vector3::y(),
        40.0,
    )
}

fn is_bg(img: &RgbImage, x: u32, y: u32) -> bool {
    img.get_pixel(x, y).0 == BACKGROUND
}

#[test]
fn plane_covers_expected_pixels() {
    let (w, h) = (320u32, 200u32);
    let img = render_mesh(
        &quad(0.0, 1.0, 0.0),
        &top_camera(),
        w,
        h,
        &ColorMode::Uniform([200, 50, 50]),
    )
    .unwrap();
    // Half-size in pixels: focal * 1 / 5.
    let focal = h as f64 * 0.5 / 20f64.to_radians().tan();
    let half = focal / 5.0;
    let (cx, cy) = (w as f64 / 2.0, h as f64 / 2.0);
    let mut wrong = 0;
    for y in 0..h {
        for x in 0..w {
            let (px, py) = (x as f64 + 0.5 - cx, y as f64 + 0.5 - cy);
            let inside = px.abs() < half - 1.0 && py.abs() < half - 1.0;
            let outside = px.abs() > half + 1.0 || py.abs() > half + 1.0;
            if (inside && is_bg(&img, x, y)) || (outside && !is_bg(&img, x, y)) {
                wrong += 1;
            }
        }
    }
    assert_eq!(wrong, 0);
    // Facing the light head-on-ish: shaded colour keeps the hue.
    let c = img.get_pixel(w / 2, h / 2).0;
    assert!(c[0] > c[1] && c[0] > c[2] && c[0] > 100, "{c:?}");
}

#[test]
fn z_buffer_keeps_the_nearest_surface_in_any_order() {
    let far = quad(0.0, 1.0, 0.0);
    let near = quad(1.0, 0.3, 1.0);
    let mode = ColorMode::Scalar {
        name: "temperature".into(),
        min: 0.0,
        max: 1.0,
        colormap: Colormap::Gray,
    };
    for order in 0..2 {
        let mut m = if order == 0 {
            far.clone()
        } else {
            near.clone()
        };
        m.append(if order == 0 { &near } else { &far });
        let img = render_mesh(&m, &top_camera(), 200, 200, &mode).unwrap();
        let centre = img.get_pixel(100, 100).0;
        let edge = img.get_pixel(100, 100 - 45).0;
        assert!(
            centre[0] > 150,
            "order {order}: centre {centre:?} should be the near (white) quad"
        );
        assert!(
            edge[0] < 60 && edge != BACKGROUND,
            "order {order}: {edge:?} should be the far (black) quad"
        );
    }
}

#[test]
fn cube_is_drawn_in_normal_colours() {
    // A unit cube from a corner view: three visible faces in three different colours.
    let v: Vec<Point3<f64>> = (0..8)
        .map(|i| Point3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
        .collect();
    let faces = [
        [0, 1, 3, 2],
        [4, 6, 7, 5],
        [0, 4, 5, 1],
        [2, 3, 7, 6],
        [0, 2, 6, 4],
        [1, 5, 7, 3],
    ];
    let mut tris = Vec::new();
    for f in faces {
        tris.push([f[0], f[1], f[2]]);
        tris.push([f[0], f[2], f[3]]);
    }
    let cube = TriangleMesh {
        vertices: v,
        triangles: tris,
        ..TriangleMesh::default()
    };
    let bounds = cube.bounds().unwrap();
    let cam = Camera::fit_with(&bounds, Vector3::new(-1.0, -0.8, -0.6), 40.0, 1.0);
    let img = render_mesh(&cube, &cam, 300, 300, &ColorMode::Normal).unwrap();
    let mut colours = std::collections::BTreeSet::new();
    let mut covered = 0;
    for p in img.pixels() {
        if p.0 != BACKGROUND {
            covered += 1;
            colours.insert(p.0);
        }
    }
    assert_eq!(colours.len(), 3, "{colours:?}");
    assert!(
        covered > 300 * 300 / 8,
        "fit leaves the cube too small: {covered}"
    );
    // Fit keeps every corner inside the image: the border rows are background.
    for x in 0..300 {
        assert!(is_bg(&img, x, 0) && is_bg(&img, x, 299));
    }
}

#[test]
fn renders_are_identical_for_any_thread_count() {
    let mut rng = mb_core::synth::SplitMix64::new(11);
    let mut m = TriangleMesh::default();
    for i in 0..3000u32 {
        let c = Point3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        );
        for _ in 0..3 {
            m.vertices.push(
                c + Vector3::new(
                    rng.range(-0.2, 0.2),
                    rng.range(-0.2, 0.2),
                    rng.range(-0.2, 0.2),
                ),
            );
        }
        m.triangles.push([3 * i, 3 * i + 1, 3 * i + 2]);
    }
    let cam = Camera::fit(&m.bounds().unwrap(), Vector3::new(-1.0, -1.0, -0.7));
    let pts = m.vertices.clone();
    let vals: Vec<f32> = (0..pts.len()).map(|i| i as f32).collect();
    let sc = PointScalar {
        values: &vals,
        min: 0.0,
        max: pts.len() as f64,
        colormap: Colormap::Inferno,
    };
    let run = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| {
                (
                    render_mesh(&m, &cam, 333, 207, &ColorMode::Normal).unwrap(),
                    render_points(&pts, &PointPaint::Scalar(sc), &cam, 333, 207, 2).unwrap(),
                )
            })
    };
    let a = run(1);
    assert_eq!(a, run(2));
    assert_eq!(a, run(8));
}

#[test]
fn points_splat_with_size_and_depth() {
    let cam = top_camera();
    let img = render_points(&[Point3::origin()], &PointPaint::Depth, &cam, 101, 101, 3).unwrap();
    let covered: Vec<(u32, u32)> = img
        .enumerate_pixels()
        .filter(|(_, _, p)| p.0 != BACKGROUND)
        .map(|(x, y, _)| (x, y))
        .collect();
    assert_eq!(covered.len(), 9);
    assert!(covered.contains(&(50, 50)));
    // Nearer point wins the pixel regardless of order.
    let vals = [0.0f32, 1.0];
    let sc = PointScalar {
        values: &vals,
        min: 0.0,
        max: 1.0,
        colormap: Colormap::Gray,
    };
    for pts in [
        [Point3::new(0.0, 0.0, 1.0), Point3::origin()],
        [Point3::origin(), Point3::new(0.0, 0.0, 1.0)],
    ] {
        let vals: Vec<f32> = pts.iter().map(|p| p.z as f32).collect();
        let sc2 = PointScalar {
            values: &vals,
            ..sc
        };
        let img = render_points(&pts, &PointPaint::Scalar(sc2), &cam, 101, 101, 1).unwrap();
        assert_eq!(img.get_pixel(50, 50).0, [255, 255, 255]);
        let _ = &sc;
    }
    assert!(matches!(
        render_points(
            &[Point3::origin()],
            &PointPaint::Scalar(sc),
            &cam,
            10,
            10,
            1
        ),
        Err(EvalError::LengthMismatch { .. })
    ));
    // Own colours: the nearer point's colour, and one colour a point.
    let pts = [Point3::new(0.0, 0.0, 1.0), Point3::origin()];
    let rgb = [[200, 10, 30], [5, 6, 7]];
    let img = render_points(&pts, &PointPaint::Rgb(&rgb), &cam, 101, 101, 1).unwrap();
    assert_eq!(img.get_pixel(50, 50).0, [200, 10, 30]);
    assert!(matches!(
        render_points(&pts, &PointPaint::Rgb(&rgb[..1]), &cam, 10, 10, 1),
        Err(EvalError::LengthMismatch { .. })
    ));
}

#[test]
fn errors_and_blank_images() {
    let m = quad(0.0, 1.0, 0.0);
    let mode = ColorMode::Scalar {
        name: "planarity".into(),
        min: 0.0,
        max: 1.0,
        colormap: Colormap::Viridis,
    };
    let e = render_mesh(&m, &top_camera(), 10, 10, &mode).unwrap_err();
    assert!(e.to_string().contains("temperature"), "{e}");
    assert!(render_mesh(&m, &top_camera(), 0, 10, &ColorMode::Normal).is_err());
    let blank = render_mesh(
        &TriangleMesh::default(),
        &top_camera(),
        8,
        8,
        &ColorMode::Normal,
    )
    .unwrap();
    assert!(blank.pixels().all(|p| p.0 == BACKGROUND));
    // Behind the camera: nothing drawn, no panic.
    let behind = quad(10.0, 1.0, 0.0);
    let img = render_mesh(&behind, &top_camera(), 8, 8, &ColorMode::Normal).unwrap();
    assert!(img.pixels().all(|p| p.0 == BACKGROUND));
}

#[test]
fn compose_colour_bar_and_save() {
    let a = RgbImage::from_pixel(120, 130, image::Rgb([255, 0, 0]));
    let b = RgbImage::from_pixel(100, 150, image::Rgb([0, 0, 255]));
    let c = compose_side_by_side(&[("voxel planes", a.clone()), ("input", b.clone())]).unwrap();
    assert_eq!(c.dimensions(), (2 * 120 + 3 * 10, 150 + 46 + 2 * 10));
    // Label text drew something dark in the label strip of panel 1.
    let dark = (10..130)
        .flat_map(|x| (10..56).map(move |y| (x, y)))
        .filter(|&(x, y)| c.get_pixel(x, y).0[0] < 100)
        .count();
    assert!(dark > 30, "{dark}");
    let g = compose_grid(&[("a", a.clone()), ("b", b.clone()), ("c", a.clone())], 2).unwrap();
    assert_eq!(g.dimensions(), (2 * 120 + 3 * 10, 2 * (150 + 46) + 3 * 10));
    let bar = add_color_bar(&a, Colormap::Inferno, 10.0, 30.0, "°C").unwrap();
    assert_eq!(bar.width(), 120 + 190);
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("x.png");
    save_png(&p, &bar).unwrap();
    let back = image::open(&p).unwrap().to_rgb8();
    assert_eq!(back, bar);
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no temp file left behind"
    );
    assert!(matches!(
        save_png(&dir.path().join("missing/x.png"), &bar),
        Err(EvalError::Io { .. })
    ));
}

#[test]
fn face_colours_are_the_uniform_colour_of_each_face() {
    // A face drawn in its own colour shades exactly as the same colour given uniformly.
    let mut m = quad(0.0, 1.0, 0.0);
    m.face_colors = Some(vec![[40, 180, 90]; m.triangles.len()]);
    let own = render_mesh(&m, &top_camera(), 120, 90, &ColorMode::FaceColors).unwrap();
    let uniform = render_mesh(
        &m,
        &top_camera(),
        120,
        90,
        &ColorMode::Uniform([40, 180, 90]),
    )
    .unwrap();
    assert_eq!(own, uniform);
    assert!(!is_bg(&own, 60, 45));
    m.face_colors = None;
    assert!(matches!(
        render_mesh(&m, &top_camera(), 10, 10, &ColorMode::FaceColors),
        Err(EvalError::MissingColors)
    ));
}

#[test]
fn downscale_halves_each_side_and_keeps_flat_colour() {
    let mut img = RgbImage::from_pixel(9, 4, image::Rgb([200, 10, 30]));
    let half = downscale(&img, 2);
    assert_eq!(half.dimensions(), (4, 2));
    assert!(half.pixels().all(|p| p.0 == [200, 10, 30]));
    // The left half black, the right half white: the halves stay apart.
    for (x, _, p) in img.enumerate_pixels_mut() {
        p.0 = if x < 4 { [0; 3] } else { [255; 3] };
    }
    let half = downscale(&img, 2);
    assert!(half.get_pixel(0, 0).0[0] < 40 && half.get_pixel(3, 1).0[0] > 215);
    assert_eq!(downscale(&img, 1), img);
    assert_eq!(downscale(&img, 0), img);
    assert_eq!(downscale(&img, 64).dimensions(), (1, 1));
}
