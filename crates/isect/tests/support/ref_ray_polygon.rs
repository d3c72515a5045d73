//! Exact rational reference for ray_polygon (to be written).
