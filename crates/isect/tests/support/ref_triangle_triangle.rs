//! Exact rational reference for triangle_triangle (to be written).
