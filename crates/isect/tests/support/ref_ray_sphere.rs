//! Exact rational reference for ray_sphere (to be written).
