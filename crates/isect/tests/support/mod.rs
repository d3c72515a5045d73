//! Test support shared by the integration tests: exact rational arithmetic (`q`), input
//! generators (`gen`), and one plain exact reference per query family (`ref_*`).
//!
//! The references share no code with the library's fast paths: they are written from the
//! definitions (closed sets, the ray's closed interval) in rational arithmetic, so a decision
//! they make is the true one for the given floating-point inputs.
#![allow(dead_code)]

pub mod gen;
pub mod q;

pub mod ref_bv_bv;
pub mod ref_frustum;
pub mod ref_plane_box;
pub mod ref_ray_box;
pub mod ref_ray_polygon;
pub mod ref_ray_sphere;
pub mod ref_ray_triangle;
pub mod ref_sat;
pub mod ref_triangle_box;
pub mod ref_triangle_triangle;
