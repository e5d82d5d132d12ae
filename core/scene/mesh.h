// core/scene/mesh.h: polygon meshes, the shapes a scene can name, and their normals.
//
// A mesh is a list of vertices (position, and optionally normal, color and texture
// coordinates (s, t)) and a list of faces, each a convex polygon given by vertex indices,
// counter-clockwise seen from outside. Built-in shapes are centered at the origin and
// 2 units across, like glutSolidCube(2); a transform places them.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace rs {

struct Mesh {
    std::vector<glm::vec3> positions;  // model coordinates
    std::vector<glm::vec3> normals;    // one per vertex, or empty (then computeNormals)
    std::vector<glm::vec3> colors;     // one per vertex, or empty (used when unlit)
    std::vector<glm::vec2> texcoords;  // one (s, t) per vertex, or empty
    std::vector<std::vector<int>> faces;  // convex polygons, indices into the vertices
};

Mesh makeQuad();                   // the square -1..1 in the z = 0 plane, facing +z
Mesh makeCube();                   // the cube -1..1, six quads with their own normals
Mesh makeSphere(int segments);     // radius 1; segments around, segments / 2 from pole to pole
Mesh makePlane(int divisions);     // the square -1..1 in the y = 0 plane, facing +y, n x n quads

// Smooth per-vertex normals: each vertex gets the sum of the area-weighted normals of
// the faces around its position (vertices at one position share it), normalized.
// A vertex of zero-area faces only gets (0, 0, 1).
void computeNormals(Mesh& mesh);

}  // namespace rs
