// core/texture/procedural.h: Topic 3's procedural textures, and the notes' checkerboard.
//
// fakesphere(s, t) is the notes' function exactly as printed: 1 - r/0.3 inside a circle
// of radius 0.3 about (0.5, 0.5), 0.2 outside, where r is the distance from the center
// ("varies from 1 (white) at the center to 0 (black) at the edges of the sphere").
// makeCheckerboard is the notes' RGBpixmap::makeCheckerboard (its code is on the book's
// website, not in the notes): a square pixmap of checks in two colors, here with the
// size, the check size and the colors as parameters. OpenGL draws only bitmaps, so a
// procedural texture is also baked into one: the function at each texel's center.
#pragma once

#include <glm/glm.hpp>

#include "core/texture/texture.h"

namespace rs {

float fakesphere(float s, float t);

// The notes' fakesphere as a gray bitmap of C x R texels (the function at each texel's
// center), for nearest and bilinear reading and for OpenGL's glTexImage2D.
Texture bakeFakesphere(int columns, int rows);

// size x size texels in checks of check x check, color0 at texel (0, 0) and alternating.
Texture makeCheckerboard(int size, int check, glm::vec3 color0, glm::vec3 color1);

}  // namespace rs
