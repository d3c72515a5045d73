//! Exact rational reference for plane_box (to be written).
