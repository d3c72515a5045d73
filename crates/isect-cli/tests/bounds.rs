//! `isect bounds`: the table on a generated OBJ and on the Stanford bunny, the PNG it writes,
//! and clean failures (message, non-zero exit, no panic) on bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn isect(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_isect"))
        .args(args)
        .output()
        .expect("run the isect binary")
}

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isect-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The unit cube [0, 1]^3 as 12 triangles, plus one vertex no face uses far away (which a
/// bounding volume of the mesh must ignore).
fn cube_obj() -> String {
    let mut s = String::from("# unit cube\n");
    for i in 0..8 {
        s += &format!("v {} {} {}\n", i & 1, i >> 1 & 1, i >> 2 & 1);
    }
    s += "v 100 100 100\n";
    for f in [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ] {
        s += &format!(
            "f {} {} {}\nf {} {} {}\n",
            f[0] + 1,
            f[1] + 1,
            f[2] + 1,
            f[0] + 1,
            f[2] + 1,
            f[3] + 1
        );
    }
    s
}

/// The table rows: method → (volume, area, volume ratio, area ratio).
fn rows(stdout: &str) -> Vec<(String, f64, f64, String, String)> {
    stdout
        .lines()
        .filter(|l| {
            ["box ", "k-DOP ", "sphere ", "hull "]
                .iter()
                .any(|k| l.starts_with(k))
        })
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            // kind, method (one or two words), volume, area, ratios, ms, ns/vertex
            let (method, rest) = if w[1] == "hull" || w[1] == "aabb" {
                (w[1].to_string(), &w[2..])
            } else {
                (format!("{} {}", w[1], w[2]), &w[3..])
            };
            (
                method,
                rest[0].parse().unwrap(),
                rest[1].parse().unwrap(),
                rest[2].to_string(),
                rest[3].to_string(),
            )
        })
        .collect()
}

fn decode_png(path: &Path) -> (u32, u32, Vec<u8>) {
    let dec = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = dec.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

fn has_color(rgb: &[u8], c: [u8; 3]) -> bool {
    rgb.chunks_exact(3).any(|p| p == c)
}

const METHODS: [&str; 20] = [
    "aabb",
    "obb pca",
    "obb pca_hull",
    "obb dito14",
    "obb dito26",
    "obb fast",
    "obb tight",
    "kdop 6",
    "kdop 14",
    "kdop 18",
    "kdop 26",
    "sphere aabb",
    "sphere two_pass",
    "sphere ritter",
    "sphere epos6",
    "sphere epos14",
    "sphere epos26",
    "sphere welzl",
    "sphere fast",
    "hull",
];

#[test]
fn bounds_of_a_generated_cube() {
    let d = scratch("cube");
    let obj = d.join("cube.obj");
    std::fs::write(&obj, cube_obj()).unwrap();
    let png_path = d.join("cube.png");
    let out = isect(&[
        "bounds",
        obj.to_str().unwrap(),
        "--png",
        png_path.to_str().unwrap(),
        "--rotations",
        "3",
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "stdout:\n{stdout}\nstderr:\n{stderr}");
    assert!(
        stdout.contains("9 vertices (8 referenced, 1 unreferenced), 12 triangles"),
        "{stdout}"
    );
    let rows = rows(&stdout);
    let names: Vec<&str> = rows.iter().map(|r| r.0.as_str()).collect();
    assert_eq!(names, METHODS, "{stdout}");
    let get = |m: &str| rows.iter().find(|r| r.0 == m).unwrap();
    // The unreferenced vertex at (100, 100, 100) is not bounded.
    let (_, v, a, rv, ra) = get("aabb");
    assert_eq!((*v, *a), (1.0, 6.0));
    assert_eq!((rv.as_str(), ra.as_str()), ("1.0000", "1.0000"));
    let hull = get("hull");
    assert!(
        (hull.1 - 1.0).abs() < 1e-5 && (hull.2 - 6.0).abs() < 1e-4,
        "{hull:?}"
    );
    // the minimal sphere of the unit cube has radius sqrt(3) / 2
    let welzl = get("sphere welzl");
    let r = 3f64.sqrt() / 2.0;
    assert!(
        (welzl.1 / (4.0 / 3.0 * std::f64::consts::PI * r * r * r) - 1.0).abs() < 1e-4,
        "{welzl:?}"
    );
    assert_eq!(welzl.3, "1.0000");
    for (m, v, ..) in &rows {
        // every volume holds the cube (the hull is the cube itself)
        assert!(*v >= 1.0 - 1e-5, "{m}: {v}");
    }
    assert!(stdout.contains("rot mean") && stdout.contains("3 fixed random rotations"));
    assert!(stdout.contains("wrote "), "{stdout}");
    let (w, h, rgb) = decode_png(&png_path);
    assert_eq!((w, h), (960, 720));
    // the default overlays: AABB red, sphere blue, OBB green, hull orange
    for c in [[230, 60, 50], [40, 90, 230], [40, 160, 60], [200, 120, 0]] {
        assert!(has_color(&rgb, c), "colour {c:?} missing");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn show_selects_the_volumes() {
    let d = scratch("show");
    let obj = d.join("cube.obj");
    std::fs::write(&obj, cube_obj()).unwrap();
    let png_path = d.join("s.png");
    let out = isect(&[
        "bounds",
        obj.to_str().unwrap(),
        "--png",
        png_path.to_str().unwrap(),
        "--show",
        "sphere:ritter,obb:pca",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (_, _, rgb) = decode_png(&png_path);
    assert!(has_color(&rgb, [40, 90, 230]) && has_color(&rgb, [40, 160, 60]));
    assert!(!has_color(&rgb, [230, 60, 50]) && !has_color(&rgb, [200, 120, 0]));
    let _ = std::fs::remove_dir_all(&d);
}

fn assert_clean_failure(out: &Output, needle: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "should fail: {stderr}");
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(stderr.contains(needle), "`{needle}` not in: {stderr}");
}

#[test]
fn bad_input_fails_cleanly() {
    let d = scratch("bad");
    let missing = d.join("missing.obj");
    assert_clean_failure(
        &isect(&["bounds", missing.to_str().unwrap()]),
        "missing.obj",
    );
    let corrupt = d.join("corrupt.obj");
    std::fs::write(&corrupt, "v 0 0 0\nv 1 0 0\nf 1 2 9\n").unwrap();
    assert_clean_failure(
        &isect(&["bounds", corrupt.to_str().unwrap()]),
        "corrupt.obj",
    );
    let junk = d.join("junk.ply");
    std::fs::write(&junk, [0xffu8, 0x00, 0x13, 0x37]).unwrap();
    assert_clean_failure(&isect(&["bounds", junk.to_str().unwrap()]), "junk.ply");
    let empty = d.join("empty.obj");
    std::fs::write(&empty, "# nothing\n").unwrap();
    let out = isect(&["bounds", empty.to_str().unwrap()]);
    assert_clean_failure(&out, "empty.obj");
    assert_clean_failure(&isect(&["bounds"]), "no mesh file");
    let cube = d.join("cube.obj");
    std::fs::write(&cube, cube_obj()).unwrap();
    let c = cube.to_str().unwrap();
    assert_clean_failure(&isect(&["bounds", c, "--show", "cone"]), "--show");
    assert_clean_failure(&isect(&["bounds", c, "--show", "obb:best"]), "tight");
    assert_clean_failure(&isect(&["bounds", c, "--rotations", "x"]), "--rotations");
    assert_clean_failure(&isect(&["bounds", c, "--png"]), "--png needs a value");
    assert_clean_failure(&isect(&["bounds", c, "--frobnicate"]), "unknown option");
    let unwritable = d.join("no/such/dir/out.png");
    assert_clean_failure(
        &isect(&["bounds", c, "--png", unwritable.to_str().unwrap()]),
        "out.png",
    );
    let _ = std::fs::remove_dir_all(&d);
}

fn meshes() -> PathBuf {
    match std::env::var_os("ISECT_MESHES") {
        Some(p) => PathBuf::from(p),
        None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/meshes"),
    }
}

#[test]
fn bounds_of_the_bunny() {
    let bunny = meshes().join("stanford-bunny.obj");
    if !bunny.is_file() {
        eprintln!("skip: meshes not found at {}", meshes().display());
        return;
    }
    let d = scratch("bunny");
    let png_path = d.join("bunny.png");
    let out = isect(&[
        "bounds",
        bunny.to_str().unwrap(),
        "--png",
        png_path.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        stdout.contains("35947 vertices (34834 referenced, 1113 unreferenced), 69451 triangles"),
        "{stdout}"
    );
    let rows = rows(&stdout);
    assert_eq!(rows.len(), METHODS.len(), "{stdout}");
    let get = |m: &str| rows.iter().find(|r| r.0 == m).unwrap().clone();
    let hull = get("hull");
    for (m, v, ..) in &rows {
        if m != "hull" {
            assert!(
                *v >= hull.1 * (1.0 - 1e-5),
                "{m} smaller than the hull: {v} < {}",
                hull.1
            );
        }
    }
    // the tightest sphere of its kind is Welzl's; the tightest box is no worse than the AABB
    assert_eq!(get("sphere welzl").3, "1.0000", "{stdout}");
    assert!(
        get("obb tight").1 <= get("aabb").1 * (1.0 + 1e-5),
        "{stdout}"
    );
    let (w, h, rgb) = decode_png(&png_path);
    assert_eq!((w, h), (960, 720));
    assert!(has_color(&rgb, [230, 60, 50]));
    let _ = std::fs::remove_dir_all(&d);
}
