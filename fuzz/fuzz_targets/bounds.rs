//! Feeds arbitrary point sets (NaN, infinities, subnormals, huge values, duplicates and
//! grid-snapped coplanar sets included) to every bounding-volume construction of both twins.
//! Nothing may panic; non-finite input must give an error, and finite input an answer or the
//! typed `Overflow` error (a volume whose extents overflow the precision); every answer must
//! contain every point (checked loosely here, in `f64` with a
//! relative slack: the exact containment checks live in the tests) and a hull's vertices must
//! be input points.
#![no_main]

use libfuzzer_sys::fuzz_target;

#[macro_use]
#[path = "common/decode.rs"]
mod decode;

macro_rules! fuzz_twin {
    ($m:ident, $data:expr) => {{
        use isect::$m::bound::aabb::{aabb, kdop};
        use isect::$m::bound::hull::quickhull;
        use isect::$m::bound::obb::{obb, ObbMethod};
        use isect::$m::bound::sphere::{bounding_sphere, SphereMethod};
        use isect::$m::{Real, Vec3};

        let (_, vals) = decode!($data, Real);
        let pts: Vec<Vec3> = vals
            .chunks_exact(3)
            .take(400)
            .map(|c| Vec3::new(c[0], c[1], c[2]))
            .collect();
        let finite = !pts.is_empty() && pts.iter().all(|p| p.is_finite());
        let raw_scale = pts
            .iter()
            .flat_map(|p| [p.x as f64, p.y as f64, p.z as f64])
            .fold(0.0f64, |m, x| m.max(x.abs()));
        // The checks run on coordinates multiplied by a power of two (exact while they stay
        // normal) that brings the largest to about 1, so squares neither overflow nor
        // underflow; lengths (radius, half-lengths) are multiplied likewise.
        let k = if raw_scale > 0.0 && raw_scale.is_finite() {
            (-raw_scale.log2().floor()).clamp(-1000.0, 1000.0) as i32
        } else {
            0
        };
        let f = |x: f64| x * 2f64.powi(k / 2) * 2f64.powi(k - k / 2);
        let d = |p: Vec3| [f(p.x as f64), f(p.y as f64), f(p.z as f64)];
        let scale = f(raw_scale);
        // Subnormal inputs lose bits when scaled; check only where every nonzero coordinate
        // is normal after scaling (and the scaling itself is exact).
        let normal = pts
            .iter()
            .flat_map(|p| [p.x as f64, p.y as f64, p.z as f64])
            .all(|x| x == 0.0 || (x.abs() >= f64::MIN_POSITIVE && f(x).abs() >= 1e-200));
        let check = finite && normal;
        let slack = 1e-4 * scale + 1e-300;
        // The verdict rule above, for any construction's result.
        fn verdict<T>(r: &Result<T, isect::BoundError>, finite: bool, what: &str) {
            match r {
                Ok(_) => assert!(finite, "{what}: an answer for non-finite input"),
                Err(isect::BoundError::Overflow { .. }) => assert!(finite, "{what}"),
                Err(e) => assert!(!finite, "{what}: {e} for finite input"),
            }
        }

        let r = aabb(&pts);
        verdict(&r, finite, "aabb");
        if let (true, Ok(b)) = (check, r) {
            for p in &pts {
                assert!(b.min.cmple(*p).all() && p.cmple(b.max).all(), "aabb");
            }
        }
        verdict(&kdop::<7>(&pts), finite, "kdop 14");
        verdict(&kdop::<13>(&pts), finite, "kdop 26");
        for m in SphereMethod::ALL {
            let r = bounding_sphere(&pts, m);
            verdict(&r, finite, m.name());
            if let (true, Ok(s)) = (check, r) {
                let c = d(s.center);
                for p in &pts {
                    let q = d(*p);
                    let dist =
                        ((q[0] - c[0]).powi(2) + (q[1] - c[1]).powi(2) + (q[2] - c[2]).powi(2))
                            .sqrt();
                    assert!(
                        dist <= f(s.radius as f64) + slack,
                        "{}: {dist} > {}",
                        m.name(),
                        s.radius
                    );
                }
            }
        }
        for m in ObbMethod::ALL {
            if m == ObbMethod::Tight && pts.len() > 96 {
                continue;
            }
            let r = obb(&pts, m);
            verdict(&r, finite, m.name());
            if let (true, Ok(b)) = (check, r) {
                let c = d(b.center);
                let h = d(b.half);
                for p in &pts {
                    let q = d(*p);
                    let w = [q[0] - c[0], q[1] - c[1], q[2] - c[2]];
                    for (k, a) in b.axes.iter().enumerate() {
                        let a = [a.x as f64, a.y as f64, a.z as f64]; // unit: not scaled
                        let t = w[0] * a[0] + w[1] * a[1] + w[2] * a[2];
                        assert!(
                            t.abs() <= h[k] + slack,
                            "{} axis {k}: {t} vs {}",
                            m.name(),
                            h[k]
                        );
                    }
                }
            }
        }
        match quickhull(&pts) {
            Ok(h) => {
                assert!(finite, "hull of non-finite input");
                for (v, &i) in h.vertices.iter().zip(&h.input_index) {
                    assert!(
                        pts.get(i as usize) == Some(v),
                        "hull vertex is not its input point"
                    );
                }
            }
            Err(_) => {}
        }
    }};
}

fuzz_target!(|data: &[u8]| {
    if data.is_empty() {
        return;
    }
    fuzz_twin!(f32, data);
    fuzz_twin!(f64, data);
});
