#pragma once

#include "gitstar/planner/scene/Shape.h"

namespace gitstar
{
    namespace scene
    {
        /** Largest distance, in units of the padding, that one vertex moves. A vertex whose adjacent faces turn
            further than acos(1 / kMaxVertexOffsetFactor) (about 84 degrees) from its normal would otherwise
            move without bound; capping it loses the guarantee at that vertex only. */
        constexpr double kMaxVertexOffsetFactor = 10.0;

        /** The mesh grown by padding metres (>= 0), with the same triangles over welded vertices (exactly equal
            positions merged, triangles that collapse dropped).

            Each vertex v moves along its angle-weighted vertex normal n by padding / min_f(n . n_f), the
            minimum over its adjacent faces f with unit outward normals n_f, capped at kMaxVertexOffsetFactor x
            padding. So every vertex of a face moves at least padding beyond the face's plane, and the padded
            face lies entirely at least padding outside it (where no cap applies).

            Outward is taken from the winding when the mesh is closed and consistently wound (every edge used
            once in each direction by two triangles): the sign of the enclosed volume says whether the winding
            is counter-clockwise seen from outside. Otherwise (open surfaces, soups, inconsistent winding) each
            face's normal is turned away from the area-weighted centroid of the surface.

            What this guarantees:
            - closed convex mesh: the padded mesh encloses every point within padding of the original solid
              (when no vertex hits the cap). For a box it is exactly the box grown by padding.
            - closed non-convex mesh: the same near convex edges and vertices; at concave ones the offset faces
              meet like a mitre (exact in 2-D). Where a concave gap or a wall is thinner than 2 x padding, the
              offset surface can fold over itself and the enclosure can fail there.
            - open mesh: each face moves at least padding away from the centroid side of its plane; the other
              side is not padded.
            FCL tests mesh surfaces, not solids: a shape wholly inside a mesh does not collide with it, padded or
            not. */
        Mesh paddedMesh(const Mesh &mesh, double padding);
    }  // namespace scene
}  // namespace gitstar
