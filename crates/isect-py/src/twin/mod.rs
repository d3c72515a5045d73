//! The bindings of one precision. This directory is compiled twice, as [`crate::t32`]
//! (`T = f32`, `m = isect::f32`) and [`crate::t64`] (`T = f64`, `m = isect::f64`), the way the
//! library compiles `src/real/`: one body of code, no generic scalar.
//!
//! Each family file holds one function per Python function, named alike; it extracts and
//! checks the arrays (names in messages are the Python argument names), runs the library
//! function over every row with the GIL released, and builds the output arrays.

pub use super::{m, T};
use crate::arrays::{
    bad_row, decode_block, decoded_len, first_bad, map, run_chunks, value_error, Decode,
};
use numpy::{Element, IntoPyArray};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

pub mod dec;

pub mod aabb_aabb;
pub mod bound;
pub mod frustum;
pub mod kdop_kdop;
pub mod obb_obb;
pub mod plane_box;
pub mod ray_box;
pub mod ray_polygon;
pub mod ray_sphere;
pub mod ray_triangle;
pub mod sat;
pub mod sphere_box;
pub mod sphere_sphere;
pub mod triangle_box;
pub mod triangle_triangle;

/// What every binding returns: an array or a tuple of arrays.
pub type Obj<'py> = PyResult<Bound<'py, PyAny>>;

/// Extracts each named Python argument as an [`crate::arrays::Input`] of this twin's `T`,
/// shadowing the argument (the name is the one errors will mention).
macro_rules! inputs {
    ($($x:ident),* $(,)?) => {
        $( let $x = $crate::arrays::input::<super::T>($x, stringify!($x))?; )*
    };
}
pub(crate) use inputs;

/// A vector as a 1-D NumPy array (no copy).
pub fn arr<'py, A: Element>(py: Python<'py>, v: Vec<A>) -> Bound<'py, PyAny> {
    v.into_pyarray(py).into_any()
}

/// A tuple of arrays.
pub fn tuple<'py, const K: usize>(py: Python<'py>, items: [Bound<'py, PyAny>; K]) -> Obj<'py> {
    Ok(PyTuple::new(py, items)?.into_any())
}

/// A value that is the same for every row (a polygon, a polyhedron): it does not take part
/// in broadcasting.
pub struct One<'a, X>(pub &'a X);

impl<'a, X: Sync> Decode for One<'a, X> {
    type Out = &'a X;
    fn lens(&self, _out: &mut Vec<(&'static str, usize)>) {}
    #[inline(always)]
    fn get(&self, _i: usize) -> (&'a X, bool) {
        (self.0, true)
    }
    fn diagnose(&self, _i: usize) -> Option<String> {
        None
    }
}

/// `f` over every row, one output column: `bool` for overlaps, `i8` for classifications.
pub fn col<'py, D: Decode, A>(py: Python<'py>, d: &D, f: impl Fn(D::Out) -> A + Sync) -> Obj<'py>
where
    A: Element + Send + Sync + Copy + Default + 'static,
{
    let n = decoded_len(d)?;
    let (a,) = py
        .allow_threads(|| map::<D, (Vec<A>,)>(n, d, &f))
        .map_err(value_error)?;
    Ok(arr(py, a))
}

/// A classification per row as `int8` codes.
pub fn classes<'py, D: Decode>(
    py: Python<'py>,
    d: &D,
    f: impl Fn(D::Out) -> isect::Classification + Sync,
) -> Obj<'py> {
    col(py, d, |x| crate::class_code(f(x)))
}

/// A ray hit per row: `(hit, t)` with `t` NaN where there is no hit.
pub fn hits<'py, D: Decode>(
    py: Python<'py>,
    d: &D,
    f: impl Fn(D::Out) -> Option<super::m::geom::RayHit> + Sync,
) -> Obj<'py> {
    let n = decoded_len(d)?;
    let (h, t) = py
        .allow_threads(|| {
            map::<D, (Vec<bool>, Vec<T>)>(n, d, |x| match f(x) {
                Some(hit) => (true, hit.t),
                None => (false, T::NAN),
            })
        })
        .map_err(value_error)?;
    tuple(py, [arr(py, h), arr(py, t)])
}

/// A clipped parameter interval per row: `(hit, t_enter, t_exit)`, NaN where no hit.
pub fn intervals<'py, D: Decode>(
    py: Python<'py>,
    d: &D,
    f: impl Fn(D::Out) -> Option<(T, T)> + Sync,
) -> Obj<'py> {
    let n = decoded_len(d)?;
    let (h, a, b) = py
        .allow_threads(|| {
            map::<D, (Vec<bool>, Vec<T>, Vec<T>)>(n, d, |x| match f(x) {
                Some((a, b)) => (true, a, b),
                None => (false, T::NAN, T::NAN),
            })
        })
        .map_err(value_error)?;
    tuple(py, [arr(py, h), arr(py, a), arr(py, b)])
}

/// A triangle hit per row: `(hit, t, u, v)`, NaN where there is no hit.
pub fn tri_hits<'py, D: Decode>(
    py: Python<'py>,
    d: &D,
    f: impl Fn(D::Out) -> Option<super::m::geom::TriangleHit> + Sync,
) -> Obj<'py> {
    let n = decoded_len(d)?;
    let (h, t, u, v) = py
        .allow_threads(|| {
            map::<D, (Vec<bool>, Vec<T>, Vec<T>, Vec<T>)>(n, d, |x| match f(x) {
                Some(k) => (true, k.t, k.u, k.v),
                None => (false, T::NAN, T::NAN, T::NAN),
            })
        })
        .map_err(value_error)?;
    tuple(py, [arr(py, h), arr(py, t), arr(py, u), arr(py, v)])
}

/// The depth range named by the Python layer (`"zero_to_one"` or `"neg_one_to_one"`).
pub fn depth_range(depth: &Bound<'_, PyAny>) -> PyResult<super::m::geom::DepthRange> {
    use super::m::geom::DepthRange;
    let s: String = depth
        .extract()
        .map_err(|_| value_error("depth: expected \"zero_to_one\" or \"neg_one_to_one\"".into()))?;
    match s.as_str() {
        "zero_to_one" => Ok(DepthRange::ZeroToOne),
        "neg_one_to_one" => Ok(DepthRange::NegOneToOne),
        _ => Err(value_error(format!(
            "depth: expected \"zero_to_one\" or \"neg_one_to_one\", got {s:?}"
        ))),
    }
}

/// Rows per block handed to a batch driver: the decoded values of a block stay in L1, and
/// short blocks keep the memory streams busy (measured: 64 rows beat 256 by about 15%).
pub const BLOCK: usize = 64;

/// True when every input of `d` has a single row.
fn single<D: Decode>(d: &D) -> bool {
    let mut lens = Vec::new();
    d.lens(&mut lens);
    lens.iter().all(|l| l.1 == 1)
}

/// Pairs `(a[i], b[i])` → `bool` through a slice driver of the batch module, block by block:
/// each block of rows is decoded and checked into two buffers (`za`, `zb` fill unused
/// slots), then `drive(a, a_single, b, b_single, out)` writes the block's answers. A side
/// whose inputs all have one row is decoded once and repeated, and flagged, so that `drive`
/// can call a one-against-many driver. `drive` returns false if the driver refused.
pub fn batch_pairs<'py, DA, DB>(
    py: Python<'py>,
    da: &DA,
    db: &DB,
    za: DA::Out,
    zb: DB::Out,
    drive: impl Fn(&[DA::Out], bool, &[DB::Out], bool, &mut [bool]) -> bool + Sync,
) -> Obj<'py>
where
    DA: Decode,
    DB: Decode,
    DA::Out: Copy + Sync,
    DB::Out: Copy + Sync,
{
    let both = (da, db);
    let n = decoded_len(&both)?;
    let (a_one, b_one) = (single(da), single(db));
    let r = py.allow_threads(|| {
        run_chunks::<(Vec<bool>,)>(n, |base, out| {
            let mut abuf = [za; BLOCK];
            let mut bbuf = [zb; BLOCK];
            let mut ok = true;
            if a_one {
                let (x, v) = da.get(0);
                abuf = [x; BLOCK];
                ok &= v;
            }
            if b_one {
                let (x, v) = db.get(0);
                bbuf = [x; BLOCK];
                ok &= v;
            }
            for (j, o) in out.chunks_mut(BLOCK).enumerate() {
                let (b0, len) = (base + j * BLOCK, o.len());
                if !a_one {
                    ok &= decode_block(da, b0, &mut abuf[..len]);
                }
                if !b_one {
                    ok &= decode_block(db, b0, &mut bbuf[..len]);
                }
                ok &= drive(&abuf[..len], a_one, &bbuf[..len], b_one, o);
            }
            if ok {
                None
            } else {
                first_bad(&both, base, out.len()).or(Some(base))
            }
        })
    });
    let (out,) = r.map_err(|i| value_error(bad_row(&both, i)))?;
    Ok(arr(py, out))
}
