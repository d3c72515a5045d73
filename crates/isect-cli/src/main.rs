//! `isect`: the command line (to be written).
fn main() {}
