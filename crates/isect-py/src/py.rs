//! The `#[pyfunction]` wrappers: each picks the twin by the dtype of its first array and
//! calls the function of the same name in that twin's family module. Arguments are passed
//! positionally by the Python layer (`python/isect/`), which holds the defaults, keyword
//! arguments and docstrings.

use pyo3::prelude::*;

/// Defines one `#[pyfunction]` per listed name in a family, and that family's `register`.
macro_rules! pyfns {
    ($family:ident: $( $name:ident ( $first:ident $(, $arg:ident)* ) ),* $(,)?) => {
        #[allow(unused_imports)]
        use super::*;
        $(
            #[pyfunction]
            #[allow(clippy::too_many_arguments)]
            pub fn $name<'py>(
                py: Python<'py>,
                $first: &Bound<'py, PyAny>,
                $($arg: &Bound<'py, PyAny>),*
            ) -> PyResult<Bound<'py, PyAny>> {
                $crate::twin!($first, |m, T, k| { k::$family::$name(py, $first $(, $arg)*) })
            }
        )*
        /// Adds this family's functions to the module.
        pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
            $( m.add_function(wrap_pyfunction!($name, m)?)?; )*
            Ok(())
        }
    };
}

/// `ray_sphere`.
pub mod ray_sphere {
    pyfns!(ray_sphere:
        ray_sphere_algebraic(origins, dirs, centers, radii, t_min, t_max),
        ray_sphere_algebraic_interval(origins, dirs, centers, radii, t_min, t_max),
        ray_sphere_geometric(origins, dirs, centers, radii, t_min, t_max),
        ray_sphere_intersects_exact(origins, dirs, centers, radii, t_min, t_max),
    );
}

/// `ray_box`.
pub mod ray_box {
    pyfns!(ray_box:
        ray_box_slabs(origins, dirs, box_min, box_max, t_min, t_max),
        ray_box_slabs_interval(origins, dirs, box_min, box_max, t_min, t_max),
        ray_box_slabs_exact(origins, dirs, box_min, box_max, t_min, t_max),
        ray_box_slope(origins, dirs, box_min, box_max, t_min, t_max),
        ray_box_slope_hit(origins, dirs, box_min, box_max, t_min, t_max),
        ray_box_slabs_obb(origins, dirs, centers, axes, halves, t_min, t_max),
        ray_box_slabs_obb_interval(origins, dirs, centers, axes, halves, t_min, t_max),
        ray_box_kdop(origins, dirs, kdop_min, kdop_max, t_min, t_max),
        ray_box_kdop_interval(origins, dirs, kdop_min, kdop_max, t_min, t_max),
        ray_box_convex_polyhedron(origins, dirs, normals, d, t_min, t_max),
        ray_box_convex_polyhedron_interval(origins, dirs, normals, d, t_min, t_max),
    );
}

/// `ray_triangle`.
pub mod ray_triangle {
    pyfns!(ray_triangle:
        ray_triangle_moller_trumbore(origins, dirs, tris, t_min, t_max),
        ray_triangle_moller_trumbore_culling(origins, dirs, tris, t_min, t_max),
        ray_triangle_with_normal(origins, dirs, tris, t_min, t_max),
        ray_triangle_watertight(origins, dirs, tris, t_min, t_max),
    );
}

/// `ray_polygon`.
pub mod ray_polygon {
    pyfns!(ray_polygon:
        ray_polygon_crossings(origins, dirs, vertices, plane_normal, plane_d, t_min, t_max),
        ray_polygon_winding_number(origins, dirs, vertices, plane_normal, plane_d, t_min, t_max),
        ray_polygon_point_in_polygon_crossings(points, vertices),
        ray_polygon_winding_number_2d(points, vertices),
    );
}

/// `plane_box`.
pub mod plane_box {
    pyfns!(plane_box:
        plane_box_plane_aabb(normals, d, box_min, box_max),
        plane_box_plane_aabb_exact(normals, d, box_min, box_max),
        plane_box_plane_obb(normals, d, centers, axes, halves),
        plane_box_plane_obb_exact(normals, d, centers, axes, halves),
        plane_box_plane_sphere(normals, d, centers, radii),
        plane_box_plane_sphere_exact(normals, d, centers, radii),
    );
}

/// `triangle_box`.
pub mod triangle_box {
    pyfns!(triangle_box:
        triangle_box_sat(tris, box_min, box_max),
        triangle_box_sat_exact(tris, box_min, box_max),
    );
}

/// `triangle_triangle`.
pub mod triangle_triangle {
    pyfns!(triangle_triangle:
        triangle_triangle_guigue_devillers(a, b),
        triangle_triangle_moller(a, b),
        triangle_triangle_intersection(a, b),
    );
}

/// `sphere_sphere`.
pub mod sphere_sphere {
    pyfns!(sphere_sphere:
        sphere_sphere_overlap(a_centers, a_radii, b_centers, b_radii),
        sphere_sphere_overlap_exact(a_centers, a_radii, b_centers, b_radii),
    );
}

/// `sphere_box`.
pub mod sphere_box {
    pyfns!(sphere_box:
        sphere_box_arvo(centers, radii, box_min, box_max),
        sphere_box_quick_reject(centers, radii, box_min, box_max),
        sphere_box_branchless(centers, radii, box_min, box_max),
        sphere_box_sphere_aabb_exact(centers, radii, box_min, box_max),
        sphere_box_sphere_obb(centers, radii, box_centers, box_axes, box_halves),
        sphere_box_sphere_obb_exact(centers, radii, box_centers, box_axes, box_halves),
    );
}

/// `aabb_aabb`.
pub mod aabb_aabb {
    pyfns!(aabb_aabb:
        aabb_aabb_overlap(a_min, a_max, b_min, b_max),
        aabb_aabb_overlap_center_half(a_centers, a_halves, b_centers, b_halves),
    );
}

/// `kdop_kdop`.
pub mod kdop_kdop {
    pyfns!(kdop_kdop:
        kdop_kdop_overlap(a_min, a_max, b_min, b_max),
        kdop_kdop_overlap_translated(a_min, a_max, b_min, b_max, offsets),
        kdop_kdop_overlap_translated_exact(a_min, a_max, b_min, b_max, offsets),
    );
}

/// `obb_obb`.
pub mod obb_obb {
    pyfns!(obb_obb:
        obb_obb_sat(a_centers, a_axes, a_halves, b_centers, b_axes, b_halves),
        obb_obb_sat_exact(a_centers, a_axes, a_halves, b_centers, b_axes, b_halves),
    );
}

/// `frustum`.
pub mod frustum {
    pyfns!(frustum:
        frustum_frustum_sphere(view_proj, ndc_min, ndc_max, depth, centers, radii),
        frustum_frustum_sphere_exact(view_proj, ndc_min, ndc_max, depth, centers, radii),
        frustum_frustum_aabb(view_proj, ndc_min, ndc_max, depth, box_min, box_max),
        frustum_frustum_aabb_exact(view_proj, ndc_min, ndc_max, depth, box_min, box_max),
        frustum_frustum_obb(view_proj, ndc_min, ndc_max, depth, centers, axes, halves),
        frustum_frustum_obb_exact(view_proj, ndc_min, ndc_max, depth, centers, axes, halves),
        frustum_frustum_point(view_proj, ndc_min, ndc_max, depth, points),
        frustum_from_view_projection(view_proj, ndc_min, ndc_max, depth),
    );
}

/// `sat`: the shape kinds are strings, so the dtype comes from the first array of `a`.
pub mod sat {
    use pyo3::prelude::*;

    /// SAT overlap of two shape sides (see the Python `isect.sat_overlap`).
    #[pyfunction]
    pub fn sat_overlap<'py>(
        py: Python<'py>,
        a_kind: &Bound<'py, PyAny>,
        a_args: &Bound<'py, PyAny>,
        b_kind: &Bound<'py, PyAny>,
        b_args: &Bound<'py, PyAny>,
        exact: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let first = crate::t64::sat::first_array(a_args)?;
        crate::twin!(&first, |m, T, k| {
            k::sat::sat_overlap(py, a_kind, a_args, b_kind, b_args, exact)
        })
    }

    /// The first separating axis per pair (see the Python `isect.sat_separating_axis`).
    #[pyfunction]
    pub fn sat_separating_axis<'py>(
        py: Python<'py>,
        a_kind: &Bound<'py, PyAny>,
        a_args: &Bound<'py, PyAny>,
        b_kind: &Bound<'py, PyAny>,
        b_args: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let first = crate::t64::sat::first_array(a_args)?;
        crate::twin!(&first, |m, T, k| {
            k::sat::sat_separating_axis(py, a_kind, a_args, b_kind, b_args)
        })
    }

    /// Whether a given axis separates each pair (see `isect.sat_separated_on_axis`).
    #[pyfunction]
    pub fn sat_separated_on_axis<'py>(
        py: Python<'py>,
        a_kind: &Bound<'py, PyAny>,
        a_args: &Bound<'py, PyAny>,
        b_kind: &Bound<'py, PyAny>,
        b_args: &Bound<'py, PyAny>,
        axes: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let first = crate::t64::sat::first_array(a_args)?;
        crate::twin!(&first, |m, T, k| {
            k::sat::sat_separated_on_axis(py, a_kind, a_args, b_kind, b_args, axes)
        })
    }

    /// SAT overlap with per-pair axis caches (see `isect.sat_overlap_cached`).
    #[pyfunction]
    pub fn sat_overlap_cached<'py>(
        py: Python<'py>,
        a_kind: &Bound<'py, PyAny>,
        a_args: &Bound<'py, PyAny>,
        b_kind: &Bound<'py, PyAny>,
        b_args: &Bound<'py, PyAny>,
        cache: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let first = crate::t64::sat::first_array(a_args)?;
        crate::twin!(&first, |m, T, k| {
            k::sat::sat_overlap_cached(py, a_kind, a_args, b_kind, b_args, cache)
        })
    }

    /// Adds this family's functions to the module.
    pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
        m.add_function(wrap_pyfunction!(sat_overlap, m)?)?;
        m.add_function(wrap_pyfunction!(sat_separating_axis, m)?)?;
        m.add_function(wrap_pyfunction!(sat_separated_on_axis, m)?)?;
        m.add_function(wrap_pyfunction!(sat_overlap_cached, m)?)?;
        m.add("SAT_AXIS_NONE", crate::t32::sat::AXIS_NONE)?;
        m.add("SAT_AXIS_FACE_A", crate::t32::sat::AXIS_FACE_A)?;
        m.add("SAT_AXIS_FACE_B", crate::t32::sat::AXIS_FACE_B)?;
        m.add("SAT_AXIS_EDGES", crate::t32::sat::AXIS_EDGES)?;
        m.add("SAT_AXIS_EXTRA", crate::t32::sat::AXIS_EXTRA)?;
        Ok(())
    }
}

/// Registers every family.
pub fn register_all(m: &Bound<'_, PyModule>) -> PyResult<()> {
    ray_sphere::register(m)?;
    ray_box::register(m)?;
    ray_triangle::register(m)?;
    ray_polygon::register(m)?;
    plane_box::register(m)?;
    triangle_box::register(m)?;
    triangle_triangle::register(m)?;
    sphere_sphere::register(m)?;
    sphere_box::register(m)?;
    aabb_aabb::register(m)?;
    kdop_kdop::register(m)?;
    obb_obb::register(m)?;
    frustum::register(m)?;
    sat::register(m)?;
    Ok(())
}
