// core/io/scene_textures.h: a scene file's textures, and an object's use of one.
//
// Internal to core/io (scene_json.cpp calls it). The format is docs/scene-format.md:
//   "textures": { "checker":  { "procedural": "checkerboard", "size": 64, "check": 8,
//                               "colors": [[0, 0, 0], [1, 1, 1]] },
//                 "sphere":   { "procedural": "fakesphere", "size": [64, 64] },
//                 "mandrill": { "file": "mandrill.bmp" } }
//   an object:  "texture": "checker"   or
//               "texture": { "name": "checker", "mode": "decal", "filter": "linear", "wrap": "clamp" }
// A file is a PNG or a 24-bit BMP (the notes' readBMPFile), relative to the scene's folder
// (or, if not found there, to assets/), at most 4096 texels a side.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "core/image/image.h"
#include "core/io/json_reader.h"
#include "core/scene/scene.h"

namespace rs {

inline constexpr int kMaxTextureSide = 4096;
// All of a scene's textures together: at most 64 M texels (192 MB), four 4096 x 4096 ones.
inline constexpr std::int64_t kMaxSceneTexels = std::int64_t(1) << 26;

// An image as a texture: rows flipped, so that row r = 0 is the picture's bottom (t = 0).
Texture textureFromImage(const Image& image, const std::string& name);

// Reads the "textures" object into scene.textures; returns each name's index.
std::map<std::string, int> readTextures(const Json& value, const JsonPlace& place, const std::filesystem::path& folder,
                                        Scene& scene);

// An object's "texture": a name, or an object with the name and how it is read.
TextureUse readTextureUse(const Json& value, const JsonPlace& place, const std::map<std::string, int>& byName);

}  // namespace rs
