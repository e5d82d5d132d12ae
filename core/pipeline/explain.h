// core/pipeline/explain.h: why a pixel has its color (pbrt's --debugstart, for one pixel).
//
// The scene is run through the normal pipeline with a PixelProbe sink that keeps only
// what happens at one pixel: every fragment that reached it (the polygon, its scan line
// with xleft, xright and the left and right values, the fraction across the span, the
// interpolated value, the depth test), and then the shading terms behind the winner's
// color: per pixel for Phong shading, per corner for flat and Gouraud shading (whose
// pixels only lerp the corners' colors).
#pragma once

#include <vector>

#include "core/scene/scene.h"
#include "core/shading/shading.h"
#include "core/shadow/shadow_buffer.h"
#include "core/record/sink.h"

namespace rs {

// One polygon's visit to the pixel.
struct Fragment {
    PolygonRecord polygon;
    ScanlineRecord scanline;
    PixelRecord pixel;
    PixelDetail detail;
    FragmentRecord side;  // Phong: the normal and the point shaded there
    ShadowLookup shadow;  // the shadow buffer's test there (its polygon's record says shadowTested)
};

// The sink: remembers the current polygon and scan line, keeps the fragments that reach
// (x, y) of the image (target 0).
struct PixelProbe {
    static constexpr bool records = true;
    static constexpr bool wantsDetail = true;
    int x = 0, y = 0;  // window coordinates (y up)
    std::vector<Fragment> fragments;
    int targetNow = 0;
    PolygonRecord polygonNow;
    ScanlineRecord scanlineNow;
    StageRecord stageNow;
    void stage(const StageRecord& s) { targetNow = s.target, stageNow = s; }
    void vertex(const VertexRecord&) {}
    void projection(const ProjectionRecord&) {}
    void polygon(const PolygonRecord& r) { polygonNow = r; }
    ScanlineRecord& scanlineSlot() { return scanlineNow; }
    void scanline(const ScanlineRecord& r) {
        if (&r != &scanlineNow) scanlineNow = r;
    }
    PixelRecord slot;
    std::array<std::byte, kMaxFragmentBytes> side;
    PixelRecord& pixelSlot() { return slot; }
    std::byte* sideSlot() { return side.data(); }
    void pixel(const PixelRecord& r, const PixelDetail& d) {
        if (targetNow != 0 || r.x != x || r.y != y) return;
        FragmentRecord f = stageNow.pixelSides ? unpackFragment(side.data(), stageNow.pixelSides, stageNow.layout) : FragmentRecord{};
        fragments.push_back(Fragment{polygonNow, scanlineNow, r, d, f, ShadowLookup{}});
    }
};

// The shading at one corner of the winning face (flat and Gouraud shading).
struct CornerShading {
    int vertex = 0;         // index into the mesh's vertices
    glm::vec3 eye{0};       // the corner in eye space
    glm::vec3 normal{0};    // its unit normal in eye space
    Shading shading;
};

struct Explanation {
    int x = 0, y = 0;        // the pixel, PNG coordinates (0, 0 the top-left)
    int windowY = 0;         // the same row in window coordinates (y up)
    std::vector<Fragment> fragments;  // in drawing order
    int winner = -1;         // the last fragment written, or -1: no polygon covers the pixel
    std::array<std::uint8_t, 3> color{};  // the pixel's final color
    bool pixelShaded = false;             // Phong shading: `shading` is this pixel's
    Shading shading;                      // Phong shading: the terms at the pixel
    std::vector<CornerShading> corners;   // flat / Gouraud: the terms at each corner
};

// The terms at one vertex, as the vertex stage lit it: its eye position and normal with
// its object's material and the scene's lights (the vertex must belong to an object).
Shading vertexShading(const Scene& scene, const VertexRecord& v);

// Phong shading's terms at one pixel: the normal m and the point P its record's side
// data keeps, shaded with its object's material and the scene's lights, as the tiler's
// fragment step shaded them (the polygon must be an object's, in a lit scene).
// explain() gives them for the winner; the app for any pixel of a recording.
Shading pixelShading(const Scene& scene, const PolygonRecord& polygon, const FragmentRecord& side);

// Explains pixel (x, y), y counted from the top. Throws std::out_of_range off the image.
Explanation explain(const Scene& scene, int x, int y);

}  // namespace rs
