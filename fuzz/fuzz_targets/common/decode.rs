//! Input decoding shared by the `queries` and `bounds` fuzz targets.

/// `(raw, values)` from a fuzz input of at least one byte. The first byte picks the decoding:
/// when even, raw little-endian floats of type `$Real` (NaN, infinities, subnormals, values
/// near the largest finite one: the exact fallbacks' worst case); when odd, one byte per value
/// on the grid k/8 (touching, coplanar, collinear and tied configurations everywhere).
macro_rules! decode {
    ($data:expr, $Real:ty) => {{
        let raw = $data[0] & 1 == 0;
        let bytes = &$data[1..];
        let vals: Vec<$Real> = if raw {
            bytes
                .chunks_exact(std::mem::size_of::<$Real>())
                .map(|c| {
                    let mut b = [0u8; std::mem::size_of::<$Real>()];
                    b.copy_from_slice(c);
                    <$Real>::from_le_bytes(b)
                })
                .collect()
        } else {
            bytes.iter().map(|&b| (b as i8) as $Real / 8.0).collect()
        };
        (raw, vals)
    }};
}
