// core/measure/stepping_error.h: how far each stepping method's (s, t) is from the truth.
//
// The truth at a pixel is where the ray through its center meets the face's plane: that
// point's (s, t) on the face (an exact ray-plane intersection, in double). A method's
// (s, t) is what the tiler read there (the recorded spans, spanTexcoordAt). The error is
// the distance between the two, in texels of a C x R texture, over every pixel the face
// covers: its root mean square and its largest. tiltedFace is the test face for it: a
// square turned about the vertical by an angle (0: head-on), filling the middle of the
// picture; the speed of each method on it is the benchmark's (tests/bench).
#pragma once

#include "core/scene/scene.h"
#include "core/texture/stepping.h"

namespace rs {

struct SteppingError {
    double rmse = 0;         // texels
    double max = 0;          // texels
    std::int64_t pixels = 0; // pixels the face covers
};

// A 2 x 2 square at distance 3 turned `degrees` about the vertical, textured with a
// `texels` x `texels` checkerboard (decal, nearest), s and t 0..1 across it, seen by a
// 60-degree camera at the origin, `size` x `size` pixels, stepped by `stepping`.
Scene tiltedFace(double degrees, int size, int texels, TextureStepping stepping, int correctEvery = 16);

// The error of the scene's stepping on its first object (a parallelogram face whose
// corners 0, 1, 3 carry (s, t) = (0, 0), (1, 0), (0, 1), as tiltedFace makes it).
SteppingError steppingError(const Scene& scene);

}  // namespace rs
