// core/measure/exact.h: the exact answers each method is measured against.
//
// Shading: the lit sphere, shaded exactly at each pixel center. A ray from the eye
// through the center meets the true sphere (not a mesh of it); the hit point and its
// normal go into the shading model there, in the scene's convention (shading.h).
// Textures: coordinates from an exact ray-plane intersection at each pixel center (or at
// n x n points across the pixel, averaged: the supersampled reference for filtering).
// Shadows: core/measure/shadow_reference.h (a ray from each visible point to the light).
// Each returns the picture and which pixels it covers, so an error is counted only where
// the surface is (background is no one's error).
#pragma once

#include <cstdint>
#include <vector>

#include "core/image/image.h"
#include "core/scene/scene.h"
#include "core/texture/texture.h"

namespace rs {

struct Reference {
    Image image;                        // top row first, as render() gives it
    std::vector<std::uint8_t> covered;  // the same order: 1 where the exact surface is
};

// The scene's first object taken as the unit sphere it stands for (its model matrix
// places it; a uniform scale), shaded per pixel center with the scene's lights and
// material, background elsewhere.
Reference exactSphere(const Scene& scene);

// The scene's first object taken as the textured parallelogram tiltedFace makes (corners
// 0, 1, 3 at (s, t) = (0, 0), (1, 0), (0, 1)), decal: each pixel the texture read at the
// exact (s, t) of samples x samples points spread over it (1: its center), with `filter`,
// averaged. A pixel is covered when all its points lie on the face. The texture read is
// the object's, or the scene's texture `texture` when given (filtering: the whole one, where
// the object wears a mipmap level of it).
Reference exactTexturedFace(const Scene& scene, int samples, TextureFilter filter, int texture = -1);

// How far an image is from a reference, in 0..255 units, over the pixels either covers
// (`also`: the pixels the method drew, as differing from the background, count too).
struct ImageError {
    double rmse = 0;           // root mean square over channels and pixels
    double max = 0;            // the largest channel difference
    std::int64_t pixels = 0;   // pixels counted
    std::int64_t differing = 0;  // of them, pixels with any channel off by more than 2
};
ImageError imageError(const Image& image, const Reference& reference, const glm::vec3& background,
                      bool countDrawn = true);

}  // namespace rs
