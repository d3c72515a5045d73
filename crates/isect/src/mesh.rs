//! Indexed triangle meshes (`f32`, as loaded from files and as a BVH will store them).
//!
//! A [`TriMesh`] is plain data: vertex positions and triangles as index triples. Its
//! constructor checks that every coordinate is finite and every index names a vertex, so code
//! downstream never indexes out of bounds. Degenerate (zero-area) triangles are kept: whether
//! they matter is the caller's decision (a ray never hits one; a bounding volume still bounds
//! its vertices).
//!
//! **Bounding volumes bound the referenced vertices only.** A file may carry vertices no
//! triangle uses (the Stanford bunny has 1,113); [`TriMesh::referenced_points`] skips them,
//! and every mesh front end (Python, CLI) bounds those points.

use crate::MeshError;

/// An indexed triangle mesh: positions and counter-clockwise index triples.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    /// Vertex positions.
    pub vertices: Vec<[f32; 3]>,
    /// Triangles as indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
}

impl TriMesh {
    /// A mesh from positions and triangles. Errors on a NaN or infinite coordinate, an index
    /// out of range, or more vertices than `u32` can index. An empty mesh is allowed.
    pub fn new(vertices: Vec<[f32; 3]>, triangles: Vec<[u32; 3]>) -> Result<Self, MeshError> {
        if u32::try_from(vertices.len()).is_err() {
            return Err(MeshError::TooManyVertices {
                got: vertices.len(),
            });
        }
        if let Some(index) = vertices
            .iter()
            .position(|v| !v.iter().all(|c| c.is_finite()))
        {
            return Err(MeshError::NonFiniteVertex { index });
        }
        let n = vertices.len();
        for (t, tri) in triangles.iter().enumerate() {
            for &i in tri {
                if i as usize >= n {
                    return Err(MeshError::IndexOutOfRange {
                        triangle: t,
                        index: i as u64,
                        vertices: n,
                    });
                }
            }
        }
        Ok(Self {
            vertices,
            triangles,
        })
    }

    /// True when the mesh has no triangle.
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// A flag per vertex: does some triangle use it?
    pub fn referenced_mask(&self) -> Vec<bool> {
        let mut used = vec![false; self.vertices.len()];
        for tri in &self.triangles {
            for &i in tri {
                if let Some(u) = used.get_mut(i as usize) {
                    *u = true;
                }
            }
        }
        used
    }

    /// How many vertices no triangle uses.
    pub fn unreferenced_count(&self) -> usize {
        self.referenced_mask().iter().filter(|u| !**u).count()
    }

    /// The positions of the vertices some triangle uses, each once, in index order. This is
    /// the point set a mesh's bounding volume bounds.
    pub fn referenced_points(&self) -> Vec<[f32; 3]> {
        let used = self.referenced_mask();
        self.vertices
            .iter()
            .zip(used)
            .filter_map(|(v, u)| u.then_some(*v))
            .collect()
    }

    /// [`Self::referenced_points`] as `f32` twin vectors, ready for [`crate::f32::bound`].
    pub fn referenced_points_f32(&self) -> Vec<glam::Vec3A> {
        self.referenced_points()
            .into_iter()
            .map(glam::Vec3A::from)
            .collect()
    }

    /// [`Self::referenced_points`] widened (exactly) to `f64`, for [`crate::f64::bound`].
    pub fn referenced_points_f64(&self) -> Vec<glam::DVec3> {
        self.referenced_points()
            .into_iter()
            .map(|v| glam::DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64))
            .collect()
    }

    /// The corners of triangle `t`, or `None` when `t` is out of range.
    pub fn triangle(&self, t: usize) -> Option<[[f32; 3]; 3]> {
        let tri = self.triangles.get(t)?;
        Some([
            *self.vertices.get(tri[0] as usize)?,
            *self.vertices.get(tri[1] as usize)?,
            *self.vertices.get(tri[2] as usize)?,
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validates_and_skips_unreferenced() {
        let v = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [9.0, 9.0, 9.0],
            [0.0, 1.0, 0.0],
        ];
        let m = TriMesh::new(v.clone(), vec![[0, 1, 3]]).unwrap();
        assert_eq!(m.unreferenced_count(), 1);
        assert_eq!(m.referenced_points().len(), 3);
        assert!(!m.referenced_points().contains(&[9.0, 9.0, 9.0]));
        assert!(matches!(
            TriMesh::new(v.clone(), vec![[0, 1, 4]]),
            Err(MeshError::IndexOutOfRange { index: 4, .. })
        ));
        let mut bad = v;
        bad[2][1] = f32::NAN;
        assert_eq!(
            TriMesh::new(bad, vec![]),
            Err(MeshError::NonFiniteVertex { index: 2 })
        );
        assert!(TriMesh::new(vec![], vec![])
            .unwrap()
            .referenced_points()
            .is_empty());
    }
}
