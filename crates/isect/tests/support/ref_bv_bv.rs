//! Exact rational reference for bv_bv (to be written).
