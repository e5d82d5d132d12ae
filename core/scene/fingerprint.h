// core/scene/fingerprint.h: a scene's fingerprint, 64 bits of everything it holds.
//
// The browser's page has no OpenGL of its own to draw a scene as fixed function does, so
// the desktop build draws every shipped scene and lesson step with glref and names each
// image by its scene's fingerprint (docs/web.md). The page shows an image only when the
// scene it has open has that fingerprint: any edit (a slider, a switch, a dragged corner)
// changes it, so an edited scene never shows another scene's picture.
#pragma once

#include <cstdint>
#include <string>

#include "core/scene/scene.h"

namespace rs {

// FNV-1a over every field of the scene, in a fixed order: sizes, enums, every float's
// bits, every mesh, texture texel and polygon. Equal scenes give equal fingerprints; a
// change to any field changes it (but for a collision, 1 in 2^64 a pair).
std::uint64_t sceneFingerprint(const Scene& scene);

// The fingerprint as 16 hexadecimal digits (the shipped image's file name).
std::string fingerprintName(std::uint64_t fingerprint);

}  // namespace rs
