// tests/oracle.h: the OpenGL oracle the oracle tests share (glref under OSMesa, one
// context for the whole test binary).
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "app/glref/osmesa_context.h"
#include "core/pipeline/pipeline.h"

namespace rs {

inline const std::string kScenes = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/";

inline glref::OsmesaRenderer& gl() {
    static glref::OsmesaRenderer renderer;
    return renderer;
}

// How many pixels differ, and how many by more than `allowed` in some channel.
struct Difference {
    std::int64_t differing = 0, beyond = 0, pixels = 0;
};
inline Difference differ(const Image& a, const Image& b, int allowed) {
    Difference d;
    d.pixels = std::int64_t(a.width) * a.height;
    for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
        int worst = 0;
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(a.rgb[i + k]) - int(b.rgb[i + k])));
        d.differing += worst > 0;
        d.beyond += worst > allowed;
    }
    return d;
}

// Core's image against OpenGL's: at least `identical` of the pixels the same, at most
// `beyondShare` of them more than `allowed` apart (printed, for the closing notes).
inline void expectAgrees(const Scene& scene, const std::string& what, double identical, int allowed, double beyondShare) {
    Image core = render(scene), opengl = gl().render(scene);
    Difference d = differ(core, opengl, allowed);
    std::printf("%s: %lld of %lld pixels differ, %lld by more than %d\n", what.c_str(), (long long)d.differing,
                (long long)d.pixels, (long long)d.beyond, allowed);
    EXPECT_GE(1.0 - double(d.differing) / double(d.pixels), identical) << what;
    EXPECT_LE(double(d.beyond) / double(d.pixels), beyondShare) << what;
}

}  // namespace rs
