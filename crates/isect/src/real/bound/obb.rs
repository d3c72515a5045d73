//! Oriented bounding boxes (RTR4 §22.3.4).

use super::super::geom::Obb;
use super::super::Vec3;
use super::BoundError;

/// An OBB construction, by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ObbMethod {
    /// PCA of the points.
    Pca,
    /// PCA of the hull surface (Gottschalk).
    PcaHull,
    /// Larsson–Källberg DiTO with the 14-DOP directions.
    Dito14,
    /// Larsson–Källberg DiTO with the 26-DOP directions.
    Dito26,
    /// The documented default linear-time OBB.
    Fast,
    /// A tight box: seeded search with local refinement on the hull (least volume).
    Tight,
}

impl ObbMethod {
    /// Every method, in table order.
    pub const ALL: [ObbMethod; 6] = [
        ObbMethod::Pca,
        ObbMethod::PcaHull,
        ObbMethod::Dito14,
        ObbMethod::Dito26,
        ObbMethod::Fast,
        ObbMethod::Tight,
    ];

    /// The method's name as the front ends spell it (`"pca"`, `"dito14"`, …).
    pub fn name(self) -> &'static str {
        match self {
            ObbMethod::Pca => "pca",
            ObbMethod::PcaHull => "pca_hull",
            ObbMethod::Dito14 => "dito14",
            ObbMethod::Dito26 => "dito26",
            ObbMethod::Fast => "fast",
            ObbMethod::Tight => "tight",
        }
    }

    /// The method with this name, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// The OBB of `points` by `method`.
pub fn obb(points: &[Vec3], method: ObbMethod) -> Result<Obb, BoundError> {
    let _ = (points, method);
    unimplemented!("SKELETON")
}
