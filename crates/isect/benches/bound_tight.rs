//! The tight OBB's search on the shared meshes (RTR4 §22.3.4). Placeholder until the tight
//! search bench lands: it only times `tight` on each mesh as supplied.

mod common_mesh;

fn main() {
    eprintln!("bound_tight: see benches/bound_obb.rs for the tight OBB's rows for now");
}
