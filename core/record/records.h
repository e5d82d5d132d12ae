// core/record/records.h: what the pipeline reports as it runs, as plain copyable values.
//
// Each record is one step a viewer can show (docs/architecture.md, "The stepping model"): a stage
// begins, a vertex is transformed and lit, a polygon begins (ybott, ytop, its corners),
// a scan line begins (ys, xleft, xright, the corners of both edges, the fractions f, the
// left and right values and how the span steps), a pixel is decided (x, y, its value,
// depth test, old and new color; some stages add side data, FragmentRecord).
// Records carry every number a formula on screen prints, so the app and `explain` read
// them and never re-derive geometry. They hold ids and numbers, never pointers into the
// scene. Coordinates are OpenGL window coordinates (y up), like the notes' ybott < ytop.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <glm/glm.hpp>
#include <glm/gtc/type_precision.hpp>

#include "core/math/values.h"
#include "core/texture/stepping.h"

namespace rs {

// What a stage does. A run's stages are data (StageRecord): each pass of the pipeline
// (pipeline/pass.h) has a vertex stage and a raster stage, into that pass's target.
enum class StageKind : std::uint8_t {
    vertex,      // every vertex through model -> world -> eye -> clip -> screen, lit
    raster,      // every face clipped, divided by w and filled by the tiler
    projection,  // Topic 4: each caster's faces projected from the light onto the plane (V -> V')
};

// The stage's name, as `trace` prints it.
inline const char* stageName(StageKind k) {
    return k == StageKind::vertex ? "vertex" : k == StageKind::raster ? "raster" : "projection";
}

// What a pass and its target are for: the picture, or (Topic 4) the shadow buffer d[i][j]
// that the light pass loads and the eye pass tests against.
enum class Role : std::uint8_t { image, shadowBuffer };

// Where each role's target lies among a run's targets (pass.h: clearedTargets).
constexpr int targetOf(Role role) { return role == Role::image ? 0 : 1; }

// A stage begins.
struct StageRecord {
    StageKind kind = StageKind::vertex;
    int pass = 0;          // which pass of the run (pipeline/pass.h)
    int target = 0;        // which target its pixels go into: targetOf(role)
    std::uint8_t pixelSides = 0;  // the parts of a FragmentRecord its pixel records keep (0: none)
    Role role = Role::image;  // what that target is for
    ValueLayout layout;       // the slots its fragment records keep (its objects' values)
};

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
    glm::vec3 color{0};       // lit color (or the vertex color when unlit), clamped to 0..1;
                              // with the specular kept apart, only emission + ambient + diffuse
    glm::vec2 texcoord{0};    // (s, t), the notes' glTexCoord2f (0 if the mesh has none)
    glm::vec3 specular{0};    // the specular part kept apart, clamped (0 where it is not)
    bool splitSpecular = false;  // its object keeps the specular apart (scene.h, SpecularColor)
    int shadowOf = -1;        // a vertex V' of a projected shadow (ambient light only): its caster
    bool fromLight = false;   // the shadow buffer's light pass: seen by the light camera, not lit
    glm::vec4 lightClip{0};   // the shadow buffer's eye pass: where the light camera sees it (clip)
    glm::vec3 ambient{0};     // and its color under ambient light only (lit scenes)
};

// Topic 4, shadows as texture: the ray from the light S through a caster's vertex V hits
// the plane through A with normal n at V' = S + (V - S) t, t = n.(A - S) / n.(V - S).
// Where that fails, the outcome says how (and the face is cut so only what can cast does).
enum class ProjectionOutcome : std::uint8_t {
    hit,      // 0 <= height of V < the light's: V' is on the plane, beyond V from S
    level,    // V is level with the light: n.(V - S) = 0, the ray runs along the plane, no hit
    beyond,   // V is above the light: the ray meets the plane behind S (t < 0); using that
              // hit would mirror the shadow, so the face is cut at just below the light
    below,    // V is under the plane (t < 1): it casts nothing onto the plane's front; cut at the plane
    made,     // a corner made where the face was cut (at the plane, or just below the light)
};
inline const char* outcomeName(ProjectionOutcome o) {
    const char* names[] = {"hit", "level", "beyond", "below", "made"};
    return names[int(o)];
}

// A projection step: one vertex V of a caster's face projected (face = false), or the face
// F' those make, ready to fill (face = true: corners, drawn or why not).
struct ProjectionRecord {
    bool face = false;       // false: a vertex; true: the face F' is done
    int object = 0;          // the caster (index into Scene::objects)
    int faceIndex = 0;       // its face
    int corner = -1;         // vertex steps: the face's corner (0-based), -1 for one made by cutting
    glm::vec3 V{0}, S{0};    // the vertex and the light, world coordinates
    glm::vec3 A{0}, n{0};    // the plane: a point on it and its unit normal (the receiver's)
    float numerator = 0;     // n.(A - S)
    float denominator = 0;   // n.(V - S)
    float t = 0;             // numerator / denominator (0 when there is no hit)
    glm::vec3 Vp{0};         // V' = S + (V - S) t, lifted by the offset along n (hit and made only)
    ProjectionOutcome outcome = ProjectionOutcome::hit;
    // Face steps:
    int corners = 0;         // corners of F' (after cutting)
    int shadowObject = -1;   // the object F' was added to (-1: not drawn)
    int shadowFace = -1;     // its face there
    bool degenerate = false; // F' has no area (the face is edge-on to the light): not drawn
    bool lightBelow = false; // the light is not above the plane: no shadow falls on its front
    int beforeClip = 0;      // corners of F' before it was cut to the receiving face
    bool clippedToReceiver = false;  // F' ran off the receiving face and was cut to it
};

// One corner of a polygon as the tiler sees it.
struct CornerRecord {
    glm::vec2 screen{0};   // window x, y in pixels
    float depth = 0;       // window depth 0..1
    glm::vec3 color{0};    // its color (flat and Gouraud; 0 where the pass carries none)
    glm::vec3 normal{0};   // its eye-space normal (Phong shading; 0 where none is carried)
    float invW = 1;        // 1/w (1 for screen polygons)
    int faceCorner = -1;   // which corner of the face this is (0-based), -1: made by clipping
    glm::vec2 texcoord{0}; // its (s, t) (textured; 0 where none is carried)
    glm::vec3 specular{0}; // its specular part, kept apart (0 where none is carried)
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
    int flatCorner = 0;      // the face's corner (0-based) that color came from
    glm::vec3 flatSpecular{0};  // flat shading with the specular kept apart: that corner's
    bool splitSpecular = false; // the specular is kept apart and added after the texture
    int shadowOf = -1;       // a projected shadow F' (ambient light only): the caster it is of
    bool shadowTested = false;  // the shadow buffer's eye pass: each pixel is tested (kPixelShadowed)
    bool depthOnly = false;     // the shadow buffer's light pass: loaded, testing only pseudodepth
    glm::vec3 flatAmbient{0};   // and flat shading's color in shadow (the same corner's, ambient only)
    bool clipped = false;    // the near or far plane cut this polygon
    bool perspective = true; // values perspective-correct (false: linear in screen space)
    bool textured = false;   // it wears a texture: its scan lines carry (s, t)
    TextureStepping stepping = TextureStepping::hyperbolic;  // how (s, t) steps across a span
    int correctEvery = 16;   // corrected stepping: exact every this many pixels
    bool depthTest = true;   // false: screen polygons, drawn with no depth test
    bool lit = false;        // Phong shading shades each pixel (false: the colors are lerped)
    bool noArea = false;     // it has no area (corners on one line, repeated, or not finite)
    bool betweenRows = false;  // it has area, but lies between two rows' centers: ytop < ybott, no row to fill
};

// A scan line begins: find xleft and xright, then colorleft and colorright (or mleft, mright).
// Its head is every number a timeline keeps but the value set (ScanlineRecord adds that,
// and the numbers that are the value set's own, rounded to float).
struct ScanlineHead {
    int ys = 0;              // the scan line (pixel row, window y); its center is ys + 0.5
    int xleft = 0;           // first pixel filled
    int xright = -1;         // last pixel filled (xright < xleft: none)
    float xl = 0, xr = 0;    // where the left and right edges cross the line ys + 0.5
    int leftEdge = 0;        // the edges crossed, in the tiler's counter-clockwise order
    int rightEdge = 0;
    // The corners each edge joins (indices into the polygon record's corners), its lower
    // end first, as the tiler ordered them: f runs from the lower end to the upper.
    int leftLower = 0, leftUpper = 0, rightLower = 0, rightUpper = 0;
    float fleft = 0;         // f = (ys + 0.5 - y of the edge's lower end) / (its height)
    float fright = 0;
    float qleft = 1, qright = 1;  // 1/w where the line crosses the left and right edges
    float g0 = 0, ginc = 0;  // the fraction across the span at xleft, and per pixel
    ValueLayout layout;      // the slots the span carries (math/values.h)
};

struct ScanlineRecord : ScanlineHead {
    // Every slot the span carries, as the tiler steps it: the values times 1/w at pixel
    // xleft and their change per pixel, in double (start, inc; z and q with them), and the
    // values themselves where the line crosses the left and right edges (left, right, in
    // float). spanValuesAt() (trace/span_values.h) gives any pixel's, to the last bit of
    // what the fragment step got; the normal mleft, (s, t) stleft, the specular part, P's
    // light clip coordinates are slots of these. Only the layout's numbers are set (the
    // rest read as 0).
    Values start, inc;
    SlotValues left, right;
    // The color's part of those and q, as the notes' loop and the span's kernel take them
    // (set from them by unpackScanline; the colors 0 where the layout carries none):
    glm::vec3 colorleft{0};  // the color on the left edge, lerp(lower, upper, fleft): left's color
    glm::vec3 colorright{0};
    glm::vec3 colorinc{0};   // (colorright - colorleft) / (xright - xleft) in float; 0 when they are equal
    float q0 = 1, qinc = 0;  // start's q and inc's, in float (the kernel's)
    glm::vec3 cq0{0}, cqinc{0};  // start's color and inc's, in float (the kernel's)
};

// A scan line's value set packed to its layout's numbers, as a timeline keeps it (a
// Gouraud line's 104 bytes, where the whole arrays take 608): start's z, q and numbers,
// inc's the same (double), then left's numbers and right's (float).
constexpr std::size_t scanlineNumberBytes(const ValueLayout& layout) {
    return 2 * (2 + std::size_t(layout.count)) * sizeof(double) + 2 * std::size_t(layout.count) * sizeof(float);
}
inline constexpr std::size_t kMaxScanlineNumberBytes = 2 * (2 + std::size_t(kMaxSlotNumbers)) * sizeof(double) +
                                                       2 * std::size_t(kMaxSlotNumbers) * sizeof(float);

// The packed numbers into a record's value set (the rest of its arrays: 0), and the color's
// part of them as the record gives it.
inline void unpackScanlineNumbers(const std::byte* in, ScanlineRecord& r) {
    const std::size_t n = std::size_t(r.layout.count), rest = std::size_t(kMaxSlotNumbers) - n;
    auto take = [&](void* to, std::size_t bytes) {
        std::memcpy(to, in, bytes);
        in += bytes;
    };
    for (Values* v : {&r.start, &r.inc}) {
        take(&v->z, sizeof(double)), take(&v->q, sizeof(double)), take(v->a.data(), n * sizeof(double));
        std::fill_n(v->a.data() + n, rest, 0.0);
    }
    for (SlotValues* v : {&r.left, &r.right}) {
        take(v->a.data(), n * sizeof(float));
        std::fill_n(v->a.data() + n, rest, 0.0f);
    }
    r.colorleft = r.colorright = r.cq0 = r.cqinc = glm::vec3(0);
    if (const int o = r.layout.offset[int(Slot::color)]; o >= 0) {
        for (int c = 0; c < 3; ++c) {
            const std::size_t j = std::size_t(o + c);
            r.colorleft[c] = r.left.a[j];
            r.colorright[c] = r.right.a[j];
            r.cq0[c] = float(r.start.a[j]);
            r.cqinc[c] = float(r.inc.a[j]);
        }
    }
    r.colorinc = r.xright > r.xleft ? (r.colorright - r.colorleft) / float(r.xright - r.xleft) : glm::vec3(0);
    r.q0 = float(r.start.q);
    r.qinc = float(r.inc.q);
}

// The record back from its head and its packed numbers.
inline ScanlineRecord unpackScanline(const ScanlineHead& head, const std::byte* numbers) {
    ScanlineRecord r;
    static_cast<ScanlineHead&>(r) = head;
    unpackScanlineNumbers(numbers, r);
    return r;
}

constexpr std::uint8_t kPixelWritten = 1;  // the depth test passed (or there was none)
constexpr std::uint8_t kDepthWritten = 2;  // the depth buffer took the fragment's depth
constexpr std::uint8_t kPixelShadowed = 4; // the shadow buffer's test found P in shadow (ambient light only)

// A pixel is decided. Packed into 16 bytes (a 1024 x 1024 recording writes a million of
// them, and the recorder's speed is the speed of writing them): the flags share y's two
// bytes (a target is at most kMaxImageSide, 8192, pixels a side: y takes 13 bits), so that
// eight records are four 32-byte stores. Its interpolated value is not kept here: it
// follows from its scan line's record at full precision (spanColorAt,
// trace/span_values.h), or, where it does not (lit Phong), from the stage's side data.
struct PixelRecord {
    std::int16_t x = 0;                       // window coordinates (y up)
    std::uint16_t y : 13 = 0;
    std::uint16_t flags : 3 = 0;              // kPixelWritten | kDepthWritten | kPixelShadowed
    std::array<std::uint8_t, 3> oldColor{};  // what the pixel held before
    std::array<std::uint8_t, 3> newColor{};  // what it holds after (== old if the test failed)
    std::array<std::uint8_t, 3> depth24{};   // the fragment's depth, 24 bits, low byte first
    std::array<std::uint8_t, 3> oldDepth24{};  // what the depth buffer held before

    std::uint32_t depth() const { return unpack(depth24); }
    std::uint32_t oldDepth() const { return unpack(oldDepth24); }
    void setDepth(std::uint32_t d) { depth24 = pack(d); }
    void setOldDepth(std::uint32_t d) { oldDepth24 = pack(d); }

    static std::array<std::uint8_t, 3> pack(std::uint32_t d) {
        return {std::uint8_t(d), std::uint8_t(d >> 8), std::uint8_t(d >> 16)};
    }
    static std::uint32_t unpack(const std::array<std::uint8_t, 3>& b) {
        return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16;
    }
};
static_assert(sizeof(PixelRecord) == 16, "a pixel record is 16 bytes");
inline constexpr int kMaxRecordedRows = 1 << 13;  // y's 13 bits (a scene's image, a shadow buffer: at most 8192)

// What the fragment step knew at a pixel (raster/fragment.h), kept beside its pixel record
// by a stage whose StageRecord says pixelSides (one with lit Phong shading, a texture, the
// specular kept apart or the shadow buffer's test): the app's panels, its formulas and
// `explain` read it and work none of it out again. A stage keeps the pixel's values (every
// slot it carries, as the fragment step got them) and the parts it has (kFragmentShading,
// kFragmentColor, kFragmentShadow), packed (the tiler packs it in place,
// raster/tiler.cpp): a textured Gouraud stage keeps 60 bytes a pixel, a lit Phong one 76;
// a part not kept reads as its defaults.
struct FragmentRecord {
    ValueLayout layout;       // which slots `values` holds: the stage's (StageRecord::layout)
    // Always: the pixel's values, divided by 1/w, as the fragment step got them (math/values.h):
    // the normal and P (Phong), (s, t), P's light clip coordinates, ...
    SlotValues values;
    // kFragmentShading: lit Phong
    glm::vec3 m{0};          // the normal as shaded (renormalized unless the scene says not)
    // kFragmentColor: what the color was made of
    glm::vec3 shaded{0};     // c, the shaded color before the texture (in shadow: ambient light only)
    glm::vec3 specular{0};   // the specular part kept apart, added after the texture (0: none)
    glm::vec3 texture{0};    // texture(s, t): the texel (nearest) or the filtered color read
    glm::i16vec2 texel{-1};  // nearest filtering: the texel [c][r] read (-1: none read, or bilinear)
    // kFragmentShadow: the shadow buffer's test (Topic 4), when kShadowTested: P in world
    // coordinates (from its light clip coordinates, a slot), its element [i][j], D and d[i][j].
    std::uint8_t shadow = 0;  // kShadowTested | kShadowInside | kShadowed | kShadowLocated
    std::int16_t i = 0, j = 0;
    glm::vec3 lightWorld{0};
    double D = 0, d = 1;

    // A slot of the pixel's values (zero where the stage carries none).
    glm::vec2 vec2(Slot s) const { return values.vec2(layout, s); }
    glm::vec3 vec3(Slot s) const { return values.vec3(layout, s); }
    glm::vec4 vec4(Slot s) const { return values.vec4(layout, s); }
};
constexpr std::uint8_t kShadowTested = 1;  // the pixel was tested against the shadow buffer
constexpr std::uint8_t kShadowInside = 2;  // P lay in the light camera's view
constexpr std::uint8_t kShadowed = 4;      // d[i][j] < D - bias: P is in shadow
constexpr std::uint8_t kShadowLocated = 8; // lightWorld holds P (the light's matrices carried it back)

// The parts of a fragment record a stage keeps beside the values (StageRecord::pixelSides).
constexpr std::uint8_t kFragmentShading = 1;  // m as shaded
constexpr std::uint8_t kFragmentColor = 2;    // shaded, specular, texture(s, t), the texel
constexpr std::uint8_t kFragmentShadow = 4;   // the shadow test

// Where each part lies in the record: [begin, end) in bytes.
struct FragmentPart { std::uint8_t part; std::size_t begin, end; };
inline constexpr FragmentPart kFragmentParts[3] = {
    {kFragmentShading, offsetof(FragmentRecord, m), offsetof(FragmentRecord, shaded)},
    {kFragmentColor, offsetof(FragmentRecord, shaded), offsetof(FragmentRecord, shadow)},
    {kFragmentShadow, offsetof(FragmentRecord, shadow), offsetof(FragmentRecord, D) + 2 * sizeof(double)}};
static_assert(offsetof(FragmentRecord, d) == offsetof(FragmentRecord, D) + sizeof(double));

// The bytes a record of these parts and slots packs into.
constexpr std::size_t fragmentBytes(std::uint8_t parts, const ValueLayout& layout) {
    std::size_t n = parts ? std::size_t(layout.count) * sizeof(float) : 0;
    for (const FragmentPart& p : kFragmentParts) n += (parts & p.part) ? p.end - p.begin : 0;
    return n;
}

// The most bytes a packed record takes (every slot, every part).
inline constexpr std::size_t kMaxFragmentBytes =
    std::size_t(kMaxSlotNumbers) * sizeof(float) + (kFragmentParts[2].end - kFragmentParts[0].begin);

// The packed form, which the tiler writes straight into the sink's place for it
// (raster/tiler.cpp) and unpackFragment reads: the values, layout.count floats, then each
// part kept, in kFragmentParts' order, as FragmentRecord lays its bytes out. The colour
// part is shaded, specular, texture and texel, one after the other:
static_assert(offsetof(FragmentRecord, specular) == offsetof(FragmentRecord, shaded) + sizeof(glm::vec3) &&
              offsetof(FragmentRecord, texture) == offsetof(FragmentRecord, specular) + sizeof(glm::vec3) &&
              offsetof(FragmentRecord, texel) == offsetof(FragmentRecord, texture) + sizeof(glm::vec3) &&
              offsetof(FragmentRecord, shadow) == offsetof(FragmentRecord, texel) + sizeof(glm::i16vec2) &&
              offsetof(FragmentRecord, shaded) == offsetof(FragmentRecord, m) + sizeof(glm::vec3));

// A record back from its packed values and parts (those not kept: the defaults).
inline FragmentRecord unpackFragment(const std::byte* in, std::uint8_t parts, const ValueLayout& layout) {
    FragmentRecord f;
    f.layout = layout;
    std::size_t n = std::size_t(layout.count) * sizeof(float);
    std::copy(in, in + n, reinterpret_cast<std::byte*>(f.values.a.data()));
    in += n;
    std::byte* to = reinterpret_cast<std::byte*>(&f);
    for (const FragmentPart& p : kFragmentParts)
        if (parts & p.part) {
            std::copy(in, in + (p.end - p.begin), to + p.begin);
            in += p.end - p.begin;
        }
    return f;
}
static_assert(std::is_trivially_copyable_v<FragmentRecord> && std::is_standard_layout_v<FragmentRecord>);

}  // namespace rs
