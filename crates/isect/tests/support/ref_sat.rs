//! Exact rational reference for sat (to be written).
