//! Exact rational reference for ray_box (to be written).
