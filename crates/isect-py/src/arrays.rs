//! Array plumbing shared by every binding: dtype dispatch, shape checks, broadcasting,
//! finiteness checks, and the parallel loop that fills the outputs with the GIL released.
//!
//! The Python layer (`python/isect/_prep.py`) hands over C-contiguous arrays that are all
//! `float32` or all `float64`; this side checks shapes and values and names the argument in
//! every error.
//!
//! Two layers of drivers:
//! - [`fill`]: `out[i] = f(i)` in parallel, for inputs already checked.
//! - [`map`] and [`run_chunks`]: the checks fused into the loop. Each row is read once: a
//!   [`Decode`] turns row `i` of its arrays into a library value *and* a branch-free "valid"
//!   flag; only when some row is invalid is it looked at again, to name the argument and
//!   the row in the error ([`Decode::diagnose`]). The first invalid row (lowest index) is the
//!   one reported, whatever the thread count.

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
///
/// The three-name form `|m, T, k|` also binds `$k` to this crate's binding module of that
/// precision (`crate::t32` or `crate::t64`, the files under `src/twin/` compiled twice).
#[macro_export]
macro_rules! twin {
    ($first:expr, |$m:ident, $T:ident, $k:ident| $body:block) => {
        if $crate::arrays::is_f32($first) {
            #[allow(unused_imports)]
            use isect::f32 as $m;
            #[allow(unused_imports)]
            use $crate::t32 as $k;
            #[allow(dead_code)]
            type $T = f32;
            $body
        } else {
            #[allow(unused_imports)]
            use isect::f64 as $m;
            #[allow(unused_imports)]
            use $crate::t64 as $k;
            #[allow(dead_code)]
            type $T = f64;
            $body
        }
    };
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

    /// Row `i` as an array of `W` values (`W` must be the row width, checked when the rows
    /// were made; a mismatch gives zeros, never a panic).
    #[inline(always)]
    pub fn arr<const W: usize>(&self, i: usize) -> [T; W]
    where
        T: Default,
    {
        let j = if self.n == 1 { 0 } else { i };
        match self.data.get(j * W..j * W + W) {
            Some(s) => {
                let mut a = [T::default(); W];
                a.copy_from_slice(s);
                a
            }
            None => [T::default(); W],
        }
    }

    /// The contiguous values of rows `base .. base + len`, or `None` when this input
    /// broadcasts (or the range is out of bounds).
    #[inline(always)]
    pub fn block(&self, base: usize, len: usize) -> Option<&[T]> {
        if self.n == 1 {
            None
        } else {
            self.data.get(base * self.width..(base + len) * self.width)
        }
    }

    /// The index of the stored row that row `i` reads (0 when broadcasting).
    #[inline(always)]
    pub fn source(&self, i: usize) -> usize {
        if self.n == 1 {
            0
        } else {
            i
        }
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
                let one = if dims.len() == 1 {
                    format!("({},)", dims[0])
                } else {
                    format!("({})", dims.join(", "))
                };
                format!("shape (N, {}) or {one}", dims.join(", "))
            };
            return Err(PyValueError::new_err(format!(
                "{}: expected {want}, got shape {shape:?}",
                self.name
            )));
        };
        // `as_slice` alone would also take an F-contiguous or misaligned buffer (a view at an
        // odd byte offset); a typed slice over either is wrong, so both are refused here (the
        // Python layer copies such arrays first, with `np.require(..., "CA")`).
        let aligned = (numpy::PyArrayMethods::data(&*self.arr) as usize)
            .is_multiple_of(std::mem::align_of::<T>());
        if !self.arr.is_c_contiguous() || !aligned {
            return Err(PyValueError::new_err(format!(
                "{}: array must be C-contiguous and aligned",
                self.name
            )));
        }
        let data = self.arr.as_slice().map_err(|_| {
            PyValueError::new_err(format!("{}: array must be C-contiguous", self.name))
        })?;
        Ok(Rows { data, n, width })
    }

    /// Like [`Input::rows`], and every value must be finite.
    pub fn finite_rows(&self, row_shape: &[usize]) -> PyResult<Rows<'_, T>> {
        let r = self.rows(row_shape)?;
        check_finite(r.data, self.name)?;
        Ok(r)
    }

    /// The argument's name (for messages).
    pub fn name(&self) -> &'static str {
        self.name
    }

    /// The array's shape.
    pub fn shape(&self) -> &[usize] {
        self.arr.shape()
    }

    /// The rows of a `(N, W)` or `(W,)` array whose width `W` the caller infers (k-DOPs,
    /// polygons): returns the rows and `W`.
    pub fn rows_any_width(&self) -> PyResult<(Rows<'_, T>, usize)> {
        let shape = self.arr.shape();
        let w = match shape {
            [w] | [_, w] => *w,
            _ => {
                return Err(PyValueError::new_err(format!(
                    "{}: expected shape (N, K) or (K,), got shape {shape:?}",
                    self.name
                )))
            }
        };
        Ok((self.rows(&[w])?, w))
    }
}

/// The rows of an optional argument (`None` from Python leaves it out).
pub fn opt_input<'py, T: Float>(
    x: &Bound<'py, PyAny>,
    name: &'static str,
) -> PyResult<Option<Input<'py, T>>> {
    if x.is_none() {
        Ok(None)
    } else {
        input(x, name).map(Some)
    }
}

/// Errors when some value of `data` is NaN or infinite, naming the first.
pub fn check_finite<T: Float>(data: &[T], name: &str) -> PyResult<()> {
    // A branch-free fold per chunk vectorizes; the position is searched only on failure.
    let ok = data
        .chunks(256)
        .all(|c| c.iter().fold(true, |a, x| a & x.finite()));
    if ok {
        return Ok(());
    }
    let i = data.iter().position(|x| !x.finite()).unwrap_or(0);
    Err(PyValueError::new_err(format!(
        "{name}: value at flat index {i} is not finite ({}); NaN and infinity are not accepted",
        data[i].to_f64()
    )))
}

/// The common length of broadcast inputs: every length is 1 or N (NumPy's rule, so one row
/// against zero rows gives zero rows).
pub fn common_len(lens: &[(&str, usize)]) -> PyResult<usize> {
    let n = lens
        .iter()
        .map(|l| l.1)
        .filter(|&l| l != 1)
        .max()
        .unwrap_or(1);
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
pub const CHUNK: usize = 1 << 14;

/// Fills `out[i] = f(i)` for `i < n`, in parallel over chunks. Results do not depend on the
/// thread count.
pub fn fill<O: Send + Copy + Default>(n: usize, f: impl Fn(usize) -> O + Sync) -> Vec<O> {
    let mut out = vec![O::default(); n];
    out.par_chunks_mut(CHUNK)
        .enumerate()
        .for_each(|(c, chunk)| {
            let base = c * CHUNK;
            for (k, o) in chunk.iter_mut().enumerate() {
                *o = f(base + k);
            }
        });
    out
}

// ---------------------------------------------------------------------------------------------
// Fused decode-and-check drivers
// ---------------------------------------------------------------------------------------------

/// Turns row `i` of some input arrays into a library value, with a validity flag.
///
/// `get` must not branch on validity (it is the hot loop); an invalid row may produce any
/// value, which is computed on but never returned. `diagnose` is called only for a row whose
/// flag was false and says which argument is wrong there and why.
pub trait Decode: Sync {
    /// The library value of one row (a `Ray`, an `Aabb`, a pair of them, …).
    type Out;
    /// Appends `(argument name, row count)` of every input, for [`common_len`].
    fn lens(&self, out: &mut Vec<(&'static str, usize)>);
    /// Row `i` (broadcast inputs read their single row) and whether it is valid.
    fn get(&self, i: usize) -> (Self::Out, bool);
    /// Why row `i` is invalid, naming the argument and the row; `None` when it is valid.
    fn diagnose(&self, i: usize) -> Option<String>;
    /// Rows `base .. base + out.len()` into `out`; true when all are valid. The default reads
    /// row by row; the hot shapes override it with a loop over the block's contiguous data
    /// that the compiler vectorizes (validity of the whole block at once).
    #[inline(always)]
    fn get_block(&self, base: usize, out: &mut [Self::Out]) -> bool {
        rowwise(self, base, out)
    }
}

/// [`Decode::get_block`] row by row.
#[inline(always)]
pub fn rowwise<D: Decode + ?Sized>(d: &D, base: usize, out: &mut [D::Out]) -> bool {
    let mut ok = true;
    for (k, slot) in out.iter_mut().enumerate() {
        let (x, v) = d.get(base + k);
        *slot = x;
        ok &= v;
    }
    ok
}

impl<D: Decode + ?Sized> Decode for &D {
    type Out = D::Out;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        (**self).lens(out)
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Self::Out, bool) {
        (**self).get(i)
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        (**self).diagnose(i)
    }
    #[inline(always)]
    fn get_block(&self, base: usize, out: &mut [Self::Out]) -> bool {
        (**self).get_block(base, out)
    }
}

impl<A: Decode, B: Decode> Decode for (A, B) {
    type Out = (A::Out, B::Out);
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        self.0.lens(out);
        self.1.lens(out);
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Self::Out, bool) {
        let (a, oa) = self.0.get(i);
        let (b, ob) = self.1.get(i);
        ((a, b), oa & ob)
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        self.0.diagnose(i).or_else(|| self.1.diagnose(i))
    }
}

impl<A: Decode, B: Decode, C: Decode> Decode for (A, B, C) {
    type Out = (A::Out, B::Out, C::Out);
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        self.0.lens(out);
        self.1.lens(out);
        self.2.lens(out);
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Self::Out, bool) {
        let (a, oa) = self.0.get(i);
        let (b, ob) = self.1.get(i);
        let (c, oc) = self.2.get(i);
        ((a, b, c), oa & ob & oc)
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        self.0
            .diagnose(i)
            .or_else(|| self.1.diagnose(i))
            .or_else(|| self.2.diagnose(i))
    }
}

/// A decoder whose value is computed once when all its inputs have a single row (one ray
/// against N shapes: the ray and its precomputation are built once, not N times).
pub struct Cached<D: Decode> {
    inner: D,
    once: Option<(D::Out, bool)>,
}

impl<D: Decode> Cached<D>
where
    D::Out: Clone,
{
    /// Wraps `inner`, evaluating row 0 now when every input of it has one row.
    pub fn new(inner: D) -> Self {
        let mut lens = Vec::new();
        inner.lens(&mut lens);
        let once = lens.iter().all(|l| l.1 == 1).then(|| inner.get(0));
        Self { inner, once }
    }

    /// The wrapped decoder.
    pub fn inner(&self) -> &D {
        &self.inner
    }

    /// The single value when every input has one row.
    pub fn single(&self) -> Option<&(D::Out, bool)> {
        self.once.as_ref()
    }
}

impl<D: Decode> Decode for Cached<D>
where
    D::Out: Clone + Sync,
{
    type Out = D::Out;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        self.inner.lens(out)
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (Self::Out, bool) {
        match &self.once {
            Some(v) => v.clone(),
            None => self.inner.get(i),
        }
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        self.inner.diagnose(i)
    }
}

/// A decoder whose value is passed through a function (a precomputation per row, such as
/// the watertight test's sheared ray).
pub struct Mapped<D, F>(pub D, pub F);

impl<D: Decode, O, F: Fn(D::Out) -> O + Sync> Decode for Mapped<D, F> {
    type Out = O;
    fn lens(&self, out: &mut Vec<(&'static str, usize)>) {
        self.0.lens(out)
    }
    #[inline(always)]
    fn get(&self, i: usize) -> (O, bool) {
        let (x, ok) = self.0.get(i);
        ((self.1)(x), ok)
    }
    fn diagnose(&self, i: usize) -> Option<String> {
        self.0.diagnose(i)
    }
}

/// Decodes rows `base .. base + buf.len()` into `buf`; true when all are valid.
#[inline(always)]
pub fn decode_block<D: Decode>(d: &D, base: usize, buf: &mut [D::Out]) -> bool {
    d.get_block(base, buf)
}

/// The first invalid row in `base .. base + len`, after a block reported one.
pub fn first_bad<D: Decode>(d: &D, base: usize, len: usize) -> Option<usize> {
    (base..base + len).find(|&i| !d.get(i).1)
}

/// The common row count of a decoder's inputs (each 1 or N), or the broadcasting error.
pub fn decoded_len<D: Decode>(d: &D) -> PyResult<usize> {
    let mut lens = Vec::new();
    d.lens(&mut lens);
    common_len(&lens)
}

/// Output columns filled chunk by chunk in parallel: `(Vec<A>,)`, `(Vec<A>, Vec<B>)`, ….
pub trait Columns: Sized + Send {
    /// One row of output (a tuple of one value per column).
    type Item;
    /// Mutable views of one chunk of every column.
    type Chunk<'a>: Send
    where
        Self: 'a;
    /// Columns of `n` default values.
    fn alloc(n: usize) -> Self;
    /// The columns split into chunks of `size` rows, in parallel.
    fn par_chunks(&mut self, size: usize) -> impl IndexedParallelIterator<Item = Self::Chunk<'_>>;
    /// Rows in a chunk.
    fn chunk_len(c: &Self::Chunk<'_>) -> usize;
    /// Writes row `k` of a chunk.
    fn set(c: &mut Self::Chunk<'_>, k: usize, item: Self::Item);
}

impl<A: Send + Sync + Copy + Default + 'static> Columns for (Vec<A>,) {
    type Item = A;
    type Chunk<'a> = &'a mut [A];
    fn alloc(n: usize) -> Self {
        (vec![A::default(); n],)
    }
    fn par_chunks(&mut self, size: usize) -> impl IndexedParallelIterator<Item = Self::Chunk<'_>> {
        self.0.par_chunks_mut(size)
    }
    fn chunk_len(c: &Self::Chunk<'_>) -> usize {
        c.len()
    }
    #[inline(always)]
    fn set(c: &mut Self::Chunk<'_>, k: usize, item: A) {
        if let Some(o) = c.get_mut(k) {
            *o = item;
        }
    }
}

impl<A, B> Columns for (Vec<A>, Vec<B>)
where
    A: Send + Sync + Copy + Default + 'static,
    B: Send + Sync + Copy + Default + 'static,
{
    type Item = (A, B);
    type Chunk<'a> = (&'a mut [A], &'a mut [B]);
    fn alloc(n: usize) -> Self {
        (vec![A::default(); n], vec![B::default(); n])
    }
    fn par_chunks(&mut self, size: usize) -> impl IndexedParallelIterator<Item = Self::Chunk<'_>> {
        self.0.par_chunks_mut(size).zip(self.1.par_chunks_mut(size))
    }
    fn chunk_len(c: &Self::Chunk<'_>) -> usize {
        c.0.len()
    }
    #[inline(always)]
    fn set(c: &mut Self::Chunk<'_>, k: usize, item: (A, B)) {
        if let (Some(a), Some(b)) = (c.0.get_mut(k), c.1.get_mut(k)) {
            *a = item.0;
            *b = item.1;
        }
    }
}

impl<A, B, C> Columns for (Vec<A>, Vec<B>, Vec<C>)
where
    A: Send + Sync + Copy + Default + 'static,
    B: Send + Sync + Copy + Default + 'static,
    C: Send + Sync + Copy + Default + 'static,
{
    type Item = (A, B, C);
    type Chunk<'a> = (&'a mut [A], &'a mut [B], &'a mut [C]);
    fn alloc(n: usize) -> Self {
        (
            vec![A::default(); n],
            vec![B::default(); n],
            vec![C::default(); n],
        )
    }
    fn par_chunks(&mut self, size: usize) -> impl IndexedParallelIterator<Item = Self::Chunk<'_>> {
        self.0
            .par_chunks_mut(size)
            .zip(self.1.par_chunks_mut(size))
            .zip(self.2.par_chunks_mut(size))
            .map(|((a, b), c)| (a, b, c))
    }
    fn chunk_len(c: &Self::Chunk<'_>) -> usize {
        c.0.len()
    }
    #[inline(always)]
    fn set(c: &mut Self::Chunk<'_>, k: usize, item: (A, B, C)) {
        if let (Some(a), Some(b), Some(d)) = (c.0.get_mut(k), c.1.get_mut(k), c.2.get_mut(k)) {
            *a = item.0;
            *b = item.1;
            *d = item.2;
        }
    }
}

impl<A, B, C, D> Columns for (Vec<A>, Vec<B>, Vec<C>, Vec<D>)
where
    A: Send + Sync + Copy + Default + 'static,
    B: Send + Sync + Copy + Default + 'static,
    C: Send + Sync + Copy + Default + 'static,
    D: Send + Sync + Copy + Default + 'static,
{
    type Item = (A, B, C, D);
    type Chunk<'a> = (&'a mut [A], &'a mut [B], &'a mut [C], &'a mut [D]);
    fn alloc(n: usize) -> Self {
        (
            vec![A::default(); n],
            vec![B::default(); n],
            vec![C::default(); n],
            vec![D::default(); n],
        )
    }
    fn par_chunks(&mut self, size: usize) -> impl IndexedParallelIterator<Item = Self::Chunk<'_>> {
        self.0
            .par_chunks_mut(size)
            .zip(self.1.par_chunks_mut(size))
            .zip(self.2.par_chunks_mut(size).zip(self.3.par_chunks_mut(size)))
            .map(|((a, b), (c, d))| (a, b, c, d))
    }
    fn chunk_len(c: &Self::Chunk<'_>) -> usize {
        c.0.len()
    }
    #[inline(always)]
    fn set(c: &mut Self::Chunk<'_>, k: usize, item: (A, B, C, D)) {
        if let (Some(a), Some(b), Some(x), Some(y)) = (
            c.0.get_mut(k),
            c.1.get_mut(k),
            c.2.get_mut(k),
            c.3.get_mut(k),
        ) {
            *a = item.0;
            *b = item.1;
            *x = item.2;
            *y = item.3;
        }
    }
}

/// Runs `f(base, chunk)` over the output columns in parallel chunks of [`CHUNK`] rows; `f`
/// returns the index of the first invalid row it met, if any. Returns the columns, or the
/// lowest invalid index over all chunks (independent of the thread count).
pub fn run_chunks<C: Columns>(
    n: usize,
    f: impl Fn(usize, C::Chunk<'_>) -> Option<usize> + Sync,
) -> Result<C, usize> {
    let mut cols = C::alloc(n);
    let bad = cols
        .par_chunks(CHUNK)
        .enumerate()
        .filter_map(|(c, chunk)| f(c * CHUNK, chunk))
        .min();
    match bad {
        None => Ok(cols),
        Some(i) => Err(i),
    }
}

/// `out[i] = f(d.get(i))` for every row, in parallel, checking every row as it is read.
/// Errors with the message of the first invalid row.
pub fn map<D: Decode, C: Columns>(
    n: usize,
    d: &D,
    f: impl Fn(D::Out) -> C::Item + Sync,
) -> Result<C, String> {
    let r = run_chunks::<C>(n, |base, mut chunk| {
        let len = C::chunk_len(&chunk);
        let mut ok = true;
        for k in 0..len {
            let (x, valid) = d.get(base + k);
            ok &= valid;
            C::set(&mut chunk, k, f(x));
        }
        if ok {
            None
        } else {
            (base..base + len).find(|&i| !d.get(i).1)
        }
    });
    r.map_err(|i| bad_row(d, i))
}

/// The message for invalid row `i` of `d`.
pub fn bad_row<D: Decode>(d: &D, i: usize) -> String {
    d.diagnose(i).unwrap_or_else(|| {
        format!("row {i}: invalid input (internal check disagreed; please report)")
    })
}

/// Converts a driver's `Err(message)` into a Python `ValueError`.
pub fn value_error(msg: String) -> PyErr {
    PyValueError::new_err(msg)
}
