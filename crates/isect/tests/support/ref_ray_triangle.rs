//! Exact rational reference for ray_triangle (to be written).
