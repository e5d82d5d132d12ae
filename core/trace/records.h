// core/trace/records.h: what the pipeline reports as it runs, as plain copyable values.
//
// Each record is one step a viewer can show (DESIGN.md, "The stepping model"): a stage
// begins, a vertex is transformed and lit, a polygon begins (ybott, ytop, its corners),
// a scan line begins (ys, xleft, xright, the fractions f and the left and right values),
// a pixel is decided (x, y, its value, depth test, old and new color).
// Records hold ids and numbers, never pointers into the scene. Coordinates are OpenGL
// window coordinates (y up), like the notes' ybott < ytop.
#pragma once

#include <array>
#include <cstdint>
#include <glm/glm.hpp>

namespace rs {

// The stages of the pipeline, in the order they run.
enum class Stage : std::uint8_t { vertex, raster };

// One vertex through model -> world -> eye -> clip -> screen, and its lit color.
struct VertexRecord {
    int object = 0;           // index into Scene::objects (-1: a screen polygon)
    int vertex = 0;           // index into that mesh's vertices (or the polygon's corners)
    glm::vec3 model{0};       // model coordinates
    glm::vec3 world{0};       // after the object's transform
    glm::vec3 eye{0};         // after the camera's view matrix V (eye at origin, looking down -z)
    glm::vec4 clip{0};        // after the projection (setShape)
    glm::vec3 screen{0};      // window x, y in pixels and depth z in 0..1 (0 if w <= 0: behind the eye)
    glm::vec3 normal{0};      // unit normal in eye space
    glm::vec3 color{0};       // lit color (or the vertex color when unlit), clamped to 0..1
};

// One corner of a polygon as the tiler sees it.
struct CornerRecord {
    glm::vec2 screen{0};   // window x, y in pixels
    float depth = 0;       // window depth 0..1
    glm::vec3 color{0};    // its color (flat and Gouraud)
    glm::vec3 normal{0};   // its eye-space normal (Phong shading)
};

constexpr int kMaxRecordedCorners = 8;  // polygons with more corners record the first 8

// A polygon begins: the tiler's double loop runs from ybott to ytop.
struct PolygonRecord {
    int object = 0;        // index into Scene::objects, -1 for a screen polygon
    int face = 0;          // face index in the mesh (or the screen polygon's index)
    int part = 0;          // opengl: which triangle of the face (OpenGL splits quads and polygons)
    int ybott = 0;         // first scan line filled (pixel row, window y)
    int ytop = 0;          // last scan line filled
    int cornerCount = 0;   // corners of this polygon (after clipping)
    std::array<CornerRecord, kMaxRecordedCorners> corners{};
    glm::vec3 flatColor{0};  // the one color of flat shading
    bool clipped = false;    // the near or far plane cut this polygon
};

// A scan line begins: find xleft and xright, then colorleft and colorright (or mleft, mright).
struct ScanlineRecord {
    int ys = 0;              // the scan line (pixel row, window y); its center is ys + 0.5
    int xleft = 0;           // first pixel filled
    int xright = -1;         // last pixel filled (xright < xleft: none)
    float xl = 0, xr = 0;    // where the left and right edges cross the line ys + 0.5
    int leftEdge = 0;        // the edges crossed: edge i runs from corner i to corner i + 1
    int rightEdge = 0;
    float fleft = 0;         // f = (ys + 0.5 - y of the edge's lower end) / (its height)
    float fright = 0;
    glm::vec3 colorleft{0};  // the color on the left edge, lerp(lower, upper, fleft)
    glm::vec3 colorright{0};
    glm::vec3 colorinc{0};   // (colorright - colorleft) / (xright - xleft); 0 when they are equal
    glm::vec3 mleft{0};      // Phong shading: the normals on the edges, lerped the same way
    glm::vec3 mright{0};
};

constexpr std::uint8_t kPixelWritten = 1;  // the depth test passed (or there was none)
constexpr std::uint8_t kDepthWritten = 2;  // the depth buffer took the fragment's depth

// A pixel is decided. Packed into 20 bytes (a 1024 x 1024 recording writes a million of
// them, and the recorder's speed is the speed of writing them).
struct PixelRecord {
    std::int16_t x = 0, y = 0;                // window coordinates (y up)
    std::array<std::uint8_t, 3> oldColor{};  // what the pixel held before
    std::array<std::uint8_t, 3> newColor{};  // what it holds after (== old if the test failed)
    std::uint8_t flags = 0;                   // kPixelWritten | kDepthWritten
    std::array<std::int8_t, 3> value{};      // the interpolated color or unit normal, x 127
    std::array<std::uint8_t, 3> depth24{};   // the fragment's depth, 24 bits, low byte first
    std::array<std::uint8_t, 3> oldDepth24{};  // what the depth buffer held before

    std::uint32_t depth() const { return unpack(depth24); }
    std::uint32_t oldDepth() const { return unpack(oldDepth24); }
    void setDepth(std::uint32_t d) { depth24 = pack(d); }
    void setOldDepth(std::uint32_t d) { oldDepth24 = pack(d); }
    float valueAt(int i) const { return value[i] / 127.0f; }

    static std::array<std::uint8_t, 3> pack(std::uint32_t d) {
        return {std::uint8_t(d), std::uint8_t(d >> 8), std::uint8_t(d >> 16)};
    }
    static std::uint32_t unpack(const std::array<std::uint8_t, 3>& b) {
        return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16;
    }
};
static_assert(sizeof(PixelRecord) <= 32, "issue 3: at most 32 bytes per pixel record (this one is 20)");

}  // namespace rs
