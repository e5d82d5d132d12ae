// core/measure/needs.h: "model no more than a scene needs".
//
// What a scene models beyond what its image can show: a mesh whose faces mostly cover
// under a pixel on screen (their detail is lost between pixel centers), and a texture with
// many times more texels than its face has pixels (nearest filtering skips most of them,
// and they cost memory and cache). Each note says what would do instead. `render` prints
// them; they change nothing.
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace rs {

struct ModellingNote {
    int object = -1;         // the object it is about
    std::string text;        // one sentence, with what would do
};

// Each object's faces projected by the scene's camera onto its image: a mesh is noted when
// at least 100 of its faces are on screen and over half of those cover under one pixel;
// a texture when it has over 16 times as many texels as its object's faces cover pixels.
std::vector<ModellingNote> modellingNotes(const Scene& scene);

}  // namespace rs
