//! Exact rational reference for triangle_box (to be written).
