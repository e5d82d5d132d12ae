// core/shadow/projected.h: Topic 4's "shadows as texture".
//
// A point light at S casts each face F of a box onto the floor: each vertex V goes to
//     V' = S + (V - S) * (n.(A - S)) / (n.(V - S)),
// where the ray from S through V hits the plane through A with normal n; the new face F'
// is drawn on the plane with ambient light only, after the plane and before the box (the
// notes' order). The plane is the receiver's: the plane of its first face, facing the way
// that face does.
//
// Where the formula fails, each case is handled and recorded (records.h, ProjectionOutcome):
//   - the light not above the plane: no shadow falls on the plane's front, nothing drawn;
//   - a vertex level with the light (n.(V - S) = 0) or above it (the hit is behind S, and
//     using it would mirror the shadow): the face is cut just below the light's height, so
//     only the part that can cast is projected;
//   - a vertex under the plane: the face is cut at the plane;
//   - a projected face with no area (edge-on to the light): not drawn.
// F' lies on the plane lifted by the scene's offset along n (glref's shadow matrix projects
// onto the same lifted plane), so it wins the depth test against the plane it lies on; with
// offset 0 the two fight.
#pragma once

#include <vector>

#include "core/scene/scene.h"
#include "core/record/records.h"

namespace rs {

// The receiving plane: a point A on it and its unit normal n (valid false: the receiver
// has no face with an area).
struct ShadowPlane {
    glm::vec3 A{0}, n{0, 1, 0};
    bool valid = false;
};

// The receiver's plane in world coordinates (its first face, after its model matrix).
ShadowPlane receiverPlane(const Scene& scene);

// V' for one vertex: the record of its projection onto the plane lifted by offset along n
// (outcome hit, level, beyond or below, by V's height above the plane itself).
ProjectionRecord projectVertex(glm::vec3 V, glm::vec3 S, const ShadowPlane& plane, float offset);

// Every caster's faces projected, in order: each face's vertex records then its face
// record (what the projection stage reports), and the objects that hold the faces F'
// (one per caster that casts any, shadowOf set), to draw after the receiver.
struct Projection {
    std::vector<ProjectionRecord> steps;
    std::vector<Object> shadows;
};
Projection projectShadows(const Scene& scene);

// The scene as the pipeline draws it: with projected shadows, the objects holding F'
// appended (their indices follow the scene's own objects); otherwise the scene itself.
Scene withShadows(const Scene& scene, std::vector<ProjectionRecord>* steps = nullptr);

// The order objects are drawn in: the scene's own, with the shadow objects right after
// their receiver (the notes: the plane, then the shadows, then the box).
std::vector<int> drawingOrder(const Scene& scene);

}  // namespace rs
