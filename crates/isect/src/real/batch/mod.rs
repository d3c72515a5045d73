//! Batch kernels over structure-of-arrays lanes (to be written).
