//! Bounding spheres (RTR4 §22.3.2).

use super::super::geom::Sphere;
use super::super::Vec3;
use super::BoundError;

/// A bounding-sphere construction, by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SphereMethod {
    /// Centre and half-diagonal of the AABB.
    AabbCentred,
    /// AABB centre, then the farthest point sets the radius.
    TwoPass,
    /// Ritter's extremal pair then growth pass.
    Ritter,
    /// EPOS with the 6 axis directions (Larsson 2008).
    Epos6,
    /// EPOS with 14 directions.
    Epos14,
    /// EPOS with 26 directions.
    Epos26,
    /// Welzl's exact minimal sphere.
    Welzl,
    /// The documented default fast sphere.
    Fast,
}

impl SphereMethod {
    /// Every method, in table order.
    pub const ALL: [SphereMethod; 8] = [
        SphereMethod::AabbCentred,
        SphereMethod::TwoPass,
        SphereMethod::Ritter,
        SphereMethod::Epos6,
        SphereMethod::Epos14,
        SphereMethod::Epos26,
        SphereMethod::Welzl,
        SphereMethod::Fast,
    ];

    /// The method's name as the front ends spell it (`"welzl"`, `"epos14"`, …).
    pub fn name(self) -> &'static str {
        match self {
            SphereMethod::AabbCentred => "aabb",
            SphereMethod::TwoPass => "two_pass",
            SphereMethod::Ritter => "ritter",
            SphereMethod::Epos6 => "epos6",
            SphereMethod::Epos14 => "epos14",
            SphereMethod::Epos26 => "epos26",
            SphereMethod::Welzl => "welzl",
            SphereMethod::Fast => "fast",
        }
    }

    /// The method with this name, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// The bounding sphere of `points` by `method`.
pub fn bounding_sphere(points: &[Vec3], method: SphereMethod) -> Result<Sphere, BoundError> {
    let _ = (points, method);
    unimplemented!("SKELETON")
}

/// A sphere enclosing every child sphere (children of different radii).
pub fn around_spheres(children: &[Sphere]) -> Result<Sphere, BoundError> {
    let _ = children;
    unimplemented!("SKELETON")
}
