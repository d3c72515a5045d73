//! kdop_kdop (to be written).
#[allow(unused_imports)]
use super::super::geom::*;
