//! Exact rational reference for frustum (to be written).
