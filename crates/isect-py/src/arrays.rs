//! Array plumbing shared by every binding: dtype dispatch, shape checks, broadcasting,
//! finiteness checks, and the parallel loop that fills the outputs with the GIL released.
//!
//! The Python layer (`python/isect/_prep.py`) hands over C-contiguous arrays that are all
//! `float32` or all `float64`; this side checks shapes and values and names the argument in
//! every error.

use numpy::{Element, PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use rayon::prelude::*;

/// The two float element types the bindings serve.
pub trait Float: Element + Copy + Send + Sync + PartialOrd + 'static {
    /// True for a finite value.
    fn finite(self) -> bool;
    /// Conversion to `f64` for messages.
    fn to_f64(self) -> f64;
}
impl Float for f32 {
    #[inline(always)]
    fn finite(self) -> bool {
        self.is_finite()
    }
    fn to_f64(self) -> f64 {
        self as f64
    }
}
impl Float for f64 {
    #[inline(always)]
    fn finite(self) -> bool {
        self.is_finite()
    }
    fn to_f64(self) -> f64 {
        self
    }
}

/// True when `x` is a `float32` array (the Python layer guarantees all inputs share a dtype).
pub fn is_f32(x: &Bound<'_, PyAny>) -> bool {
    x.downcast::<PyArrayDyn<f32>>().is_ok()
}

/// Runs `$body` with `$m` bound to `isect::f32` or `isect::f64` and `$T` to the scalar, chosen
/// by the dtype of `$first`.
#[macro_export]
macro_rules! twin {
    ($first:expr, |$m:ident, $T:ident| $body:block) => {
        if $crate::arrays::is_f32($first) {
            #[allow(unused_imports)]
            use isect::f32 as $m;
            #[allow(dead_code)]
            type $T = f32;
            $body
        } else {
            #[allow(unused_imports)]
            use isect::f64 as $m;
            #[allow(dead_code)]
            type $T = f64;
            $body
        }
    };
}

/// A borrowed input array viewed as `n` rows of `width` values (`n = 1` broadcasts).
pub struct Rows<'a, T> {
    /// The values, row-major.
    pub data: &'a [T],
    /// Number of rows (1 broadcasts against any length).
    pub n: usize,
    /// Values per row.
    pub width: usize,
}

impl<T: Copy> Rows<'_, T> {
    /// Row `i`, or row 0 when this input broadcasts.
    #[inline(always)]
    pub fn row(&self, i: usize) -> &[T] {
        let j = if self.n == 1 { 0 } else { i };
        &self.data[j * self.width..(j + 1) * self.width]
    }

    /// Value `i` of a one-value-per-row input.
    #[inline(always)]
    pub fn at(&self, i: usize) -> T {
        let j = if self.n == 1 { 0 } else { i };
        self.data[j * self.width]
    }
}

/// An input array kept borrowed from Python for the duration of a call.
pub struct Input<'py, T: Element> {
    arr: PyReadonlyArrayDyn<'py, T>,
    name: &'static str,
}

/// Extracts `x` as an array of `T` (the Python layer has already converted dtypes).
pub fn input<'py, T: Float>(x: &Bound<'py, PyAny>, name: &'static str) -> PyResult<Input<'py, T>> {
    let arr = x.extract::<PyReadonlyArrayDyn<'py, T>>().map_err(|_| {
        PyValueError::new_err(format!(
            "{name}: expected a float32 or float64 array (all arguments of one call share a dtype)"
        ))
    })?;
    Ok(Input { arr, name })
}

impl<'py, T: Float> Input<'py, T> {
    /// The array as rows of `row_shape` (e.g. `[3]` for points, `[3, 3]` for triangles, `[]`
    /// for scalars): shape `(N, *row_shape)` or exactly `row_shape` (one row, broadcast).
    pub fn rows(&self, row_shape: &[usize]) -> PyResult<Rows<'_, T>> {
        let shape = self.arr.shape();
        let width: usize = row_shape.iter().product();
        let n = if shape == row_shape {
            1
        } else if shape.len() == row_shape.len() + 1 && &shape[1..] == row_shape {
            shape[0]
        } else {
            let want = if row_shape.is_empty() {
                "a scalar or shape (N,)".to_string()
            } else {
                let dims: Vec<String> = row_shape.iter().map(|d| d.to_string()).collect();
                format!("shape (N, {}) or ({})", dims.join(", "), dims.join(", "))
            };
            return Err(PyValueError::new_err(format!("{}: expected {want}, got shape {shape:?}", self.name)));
        };
        let data = self
            .arr
            .as_slice()
            .map_err(|_| PyValueError::new_err(format!("{}: array must be C-contiguous", self.name)))?;
        Ok(Rows { data, n, width })
    }

    /// Like [`Input::rows`], and every value must be finite.
    pub fn finite_rows(&self, row_shape: &[usize]) -> PyResult<Rows<'_, T>> {
        let r = self.rows(row_shape)?;
        check_finite(r.data, self.name)?;
        Ok(r)
    }

    /// Like [`Input::rows`], every value must be non-NaN (infinities allowed: ray intervals).
    pub fn not_nan_rows(&self, row_shape: &[usize]) -> PyResult<Rows<'_, T>> {
        let r = self.rows(row_shape)?;
        if let Some(i) = r.data.iter().position(|x| x.partial_cmp(x).is_none()) {
            return Err(PyValueError::new_err(format!("{}: value at flat index {i} is NaN", self.name)));
        }
        Ok(r)
    }

    /// The argument's name (for messages).
    pub fn name(&self) -> &'static str {
        self.name
    }
}

/// Errors when some value of `data` is NaN or infinite, naming the first.
pub fn check_finite<T: Float>(data: &[T], name: &str) -> PyResult<()> {
    // A branch-free fold per chunk vectorizes; the position is searched only on failure.
    let ok = data.chunks(256).all(|c| c.iter().fold(true, |a, x| a & x.finite()));
    if ok {
        return Ok(());
    }
    let i = data.iter().position(|x| !x.finite()).unwrap_or(0);
    Err(PyValueError::new_err(format!(
        "{name}: value at flat index {i} is not finite ({}); NaN and infinity are not accepted",
        data[i].to_f64()
    )))
}

/// The common length of broadcast inputs: every length is 1 or N.
pub fn common_len(lens: &[(&str, usize)]) -> PyResult<usize> {
    let n = lens.iter().map(|l| l.1).max().unwrap_or(1);
    for (name, len) in lens {
        if *len != 1 && *len != n {
            let (other, _) = lens.iter().find(|l| l.1 == n).copied().unwrap_or(("?", n));
            return Err(PyValueError::new_err(format!(
                "{name} has {len} rows but {other} has {n}; lengths must match or be 1"
            )));
        }
    }
    Ok(n)
}

/// Rows per parallel task: large enough that rayon's overhead vanishes.
const CHUNK: usize = 1 << 14;

/// Fills `out[i] = f(i)` for `i < n`, in parallel over chunks. Results do not depend on the
/// thread count.
pub fn fill<O: Send + Copy + Default>(n: usize, f: impl Fn(usize) -> O + Sync) -> Vec<O> {
    let mut out = vec![O::default(); n];
    out.par_chunks_mut(CHUNK).enumerate().for_each(|(c, chunk)| {
        let base = c * CHUNK;
        for (k, o) in chunk.iter_mut().enumerate() {
            *o = f(base + k);
        }
    });
    out
}

/// Fills two outputs at once: `(a[i], b[i]) = f(i)`.
pub fn fill2<A, B>(n: usize, f: impl Fn(usize) -> (A, B) + Sync) -> (Vec<A>, Vec<B>)
where
    A: Send + Copy + Default,
    B: Send + Copy + Default,
{
    let mut a = vec![A::default(); n];
    let mut b = vec![B::default(); n];
    a.par_chunks_mut(CHUNK).zip(b.par_chunks_mut(CHUNK)).enumerate().for_each(|(c, (ca, cb))| {
        let base = c * CHUNK;
        for (k, (oa, ob)) in ca.iter_mut().zip(cb.iter_mut()).enumerate() {
            let (x, y) = f(base + k);
            *oa = x;
            *ob = y;
        }
    });
    (a, b)
}

/// Fills four outputs at once (ray/triangle: hit, t, u, v).
#[allow(clippy::type_complexity)]
pub fn fill4<A, B>(n: usize, f: impl Fn(usize) -> (A, B, B, B) + Sync) -> (Vec<A>, Vec<B>, Vec<B>, Vec<B>)
where
    A: Send + Copy + Default,
    B: Send + Copy + Default,
{
    let mut a = vec![A::default(); n];
    let mut b = vec![B::default(); n];
    let mut c = vec![B::default(); n];
    let mut d = vec![B::default(); n];
    a.par_chunks_mut(CHUNK)
        .zip(b.par_chunks_mut(CHUNK))
        .zip(c.par_chunks_mut(CHUNK).zip(d.par_chunks_mut(CHUNK)))
        .enumerate()
        .for_each(|(ci, ((ca, cb), (cc, cd)))| {
            let base = ci * CHUNK;
            for k in 0..ca.len() {
                let (w, x, y, z) = f(base + k);
                ca[k] = w;
                cb[k] = x;
                cc[k] = y;
                cd[k] = z;
            }
        });
    (a, b, c, d)
}
