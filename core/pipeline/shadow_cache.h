// core/pipeline/shadow_cache.h: the notes' point that the shadow buffer is loaded once.
//
// "The shadow buffer calculation is independent of the eye position, so in an animation in
// which only the eye moves, the shadow buffer is loaded only once. The shadow buffer must
// be recalculated whenever the objects move relative to the light source." A ShadowCache
// keeps the last buffer it loaded with a fingerprint of everything the light pass sees (the
// objects where they are, the light, the buffer's settings), and loads anew only when that
// changes; the eye, the camera and the image size are not part of it.
#pragma once

#include <cstdint>

#include "core/image/framebuffer.h"
#include "core/scene/scene.h"

namespace rs {

// A fingerprint of what the light pass sees (FNV-1a over the numbers).
std::uint64_t lightPassKey(const Scene& scene);

class ShadowCache {
public:
    // The scene's loaded buffer: the one kept, if the light pass would see the same; else
    // loaded now (and kept). The scene must use a shadow buffer (usesShadowBuffer).
    const Framebuffer& buffer(const Scene& scene);
    int loads() const { return loads_; }  // how many times it has loaded one

private:
    std::uint64_t key_ = 0;
    bool held_ = false;
    Framebuffer buffer_;
    int loads_ = 0;
};

}  // namespace rs
