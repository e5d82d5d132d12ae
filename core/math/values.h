// core/math/values.h: the one set of values carried from a vertex to a pixel.
//
// Topic 2 lerps colors along edges and across spans (Gouraud), and the same lerps carry
// normals (Phong); textures carry (s, t) and the shadow buffer a light-space position the
// same way. All of them are slots of one structure, with one lerp, one increment and one
// perspective divide, used alike by clipping, the tiler, its planes and the records.
//
// A Values holds the window depth z, q = 1/w, and the slots a scene uses, packed one
// after the other (a ValueLayout says where each slot starts), so a scene pays only for
// the slots it uses: a Gouraud scene carries z, q and a color, 5 numbers; a lit Phong
// scene z, q, a normal and a position, 8.
//
// Perspective-correct interpolation (OpenGL) carries a value a as a/w beside 1/w, both
// linear in screen space, and takes a = (a/w) / (1/w) at a pixel: premultiplied() and
// divided(). Screen-linear interpolation (the notes' lerp) has q = 1 at every corner.
// Depth z is always screen-linear, as OpenGL's window z is.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <glm/glm.hpp>
#include <initializer_list>
#include <type_traits>

namespace rs {

// The slots, one row each: to carry a new value from vertex to pixel, add its row here
// and to Slot (and fill it in the vertex stage, read it in the fragment step).
struct SlotInfo {
    const char* name;  // as the records and the docs name it
    int size;          // how many numbers
};
inline constexpr SlotInfo kSlots[] = {
    {"color", 3},   // the lit (or given) color, 0..1: flat and Gouraud shading
    {"normal", 3},  // the eye-space normal m: Phong shading
    {"eye", 3},     // the eye-space position P: Phong shading
    {"texcoord", 2},  // (s, t): textures (Topic 3)
    {"specular", 3},  // a lit color's specular part, kept apart (scene.h, SpecularColor)
    {"lightClip", 4}, // the shadow buffer (Topic 4): P as the light camera sees it, clip coordinates
    {"ambient", 3},   // the shadow buffer, Gouraud: the color under ambient light only (P in shadow)
    {"toLight", 3},   // lit Phong: s, the unit vector from the corner towards light 0 (Topic 1), lerped
};
enum class Slot : std::uint8_t { color, normal, eye, texcoord, specular, lightClip, ambient, toLight };  // the rows of kSlots, in order

inline constexpr int kSlotCount = int(sizeof kSlots / sizeof kSlots[0]);
inline constexpr int kMaxSlotNumbers = [] {
    int n = 0;
    for (const SlotInfo& s : kSlots) n += s.size;
    return n;
}();

// Which slots a pass carries, and where each starts in Values::a.
struct ValueLayout {
    std::array<std::int8_t, kSlotCount> offset{};  // -1: not carried
    int count = 0;                                 // numbers in a, all slots together

    ValueLayout() { offset.fill(-1); }
    ValueLayout(std::initializer_list<Slot> slots) : ValueLayout() {
        for (Slot s : slots) add(s);
    }
    void add(Slot s) {
        if (has(s)) return;
        offset[int(s)] = std::int8_t(count);
        count += kSlots[int(s)].size;
    }
    bool has(Slot s) const { return offset[int(s)] >= 0; }
    bool operator==(const ValueLayout&) const = default;
};

// A slot's numbers in an array packed as `layout` says, as a glm vector of N (zero for a
// slot the layout does not carry), and written back (nothing, for a slot not carried).
template <int N, class T, std::size_t M>
glm::vec<N, T> slotOf(const std::array<T, M>& a, const ValueLayout& layout, Slot s) {
    glm::vec<N, T> v(0);
    int o = layout.offset[int(s)];
    if (o >= 0)
        for (int i = 0; i < N; ++i) v[i] = a[std::size_t(o + i)];
    return v;
}
template <int N, class T, std::size_t M>
void setSlot(std::array<T, M>& a, const ValueLayout& layout, Slot s, glm::vec<N, double> v) {
    int o = layout.offset[int(s)];
    if (o >= 0)
        for (int i = 0; i < N; ++i) a[std::size_t(o + i)] = T(v[i]);
}

struct Values {
    double z = 0;  // window depth, 0 at the near plane .. 1 at the far plane
    double q = 1;  // 1/w (perspective-correct), or 1 (screen-linear)
    std::array<double, kMaxSlotNumbers> a;  // the slots, packed as the layout says

    Values() : a{} {}
    // Only z and q set: for values about to be written slot by slot (valuesAt), so that a
    // pixel's values are not first zeroed, number by number, on the fast path.
    struct Unset {};
    explicit Values(Unset) {}

    glm::dvec2 vec2(const ValueLayout& layout, Slot s) const { return slotOf<2>(a, layout, s); }
    glm::dvec3 vec3(const ValueLayout& layout, Slot s) const { return slotOf<3>(a, layout, s); }
    glm::dvec4 vec4(const ValueLayout& layout, Slot s) const { return slotOf<4>(a, layout, s); }
    void set2(const ValueLayout& layout, Slot s, glm::dvec2 v) { setSlot<2>(a, layout, s, v); }
    void set(const ValueLayout& layout, Slot s, glm::dvec3 v) { setSlot<3>(a, layout, s, v); }
    void set4(const ValueLayout& layout, Slot s, glm::dvec4 v) { setSlot<4>(a, layout, s, v); }
};

// The slots of a Values in float, as the records keep them (a scan line's values where it
// crosses the edges, a pixel's values in its fragment record): the same layout, the
// numbers rounded to float.
struct SlotValues {
    std::array<float, kMaxSlotNumbers> a{};

    SlotValues() = default;
    SlotValues(const Values& v, const ValueLayout& layout) {
        for (int i = 0; i < layout.count; ++i) a[std::size_t(i)] = float(v.a[std::size_t(i)]);
    }
    glm::vec2 vec2(const ValueLayout& layout, Slot s) const { return slotOf<2>(a, layout, s); }
    glm::vec3 vec3(const ValueLayout& layout, Slot s) const { return slotOf<3>(a, layout, s); }
    glm::vec4 vec4(const ValueLayout& layout, Slot s) const { return slotOf<4>(a, layout, s); }
};

// How many numbers the loops below run over: a layout's count, known at run time (an
// int), or at compile time (Fixed<N>, where a scan line's loop is set up once a polygon
// for its layout: tiler.h), for which they unroll. The same operations either way, so the
// same numbers.
template <int N>
using Fixed = std::integral_constant<int, N>;

// lerp(a, b, f) = a + (b - a) f, every value at once.
// (Each of these writes the layout's numbers only: the rest of a result is not set.)
// (Two numbers at a time, as valuesAt finds them: the same operations, so the same numbers.)
template <class Count>
[[gnu::always_inline]] inline void lerpNumbers(const Values& a, const Values& b, double f, Count count, Values& r) {
    typedef double Pair __attribute__((vector_size(16)));
    const Pair f2 = {f, f};
    auto pair = [&](const double* x, const double* y, double* to) {
        Pair u, v;
        std::memcpy(&u, x, sizeof u);
        std::memcpy(&v, y, sizeof v);
        const Pair w = u + (v - u) * f2;
        std::memcpy(to, &w, sizeof w);
    };
    r.z = a.z + (b.z - a.z) * f;
    r.q = a.q + (b.q - a.q) * f;
    const int n = count;
    int i = 0;
#pragma GCC unroll 16
    for (; i + 2 <= n; i += 2) pair(&a.a[std::size_t(i)], &b.a[std::size_t(i)], &r.a[std::size_t(i)]);
    for (; i < n; ++i) {
        const std::size_t j = std::size_t(i);
        r.a[j] = a.a[j] + (b.a[j] - a.a[j]) * f;
    }
}
inline void lerp(const Values& a, const Values& b, double f, const ValueLayout& layout, Values& r) {
    lerpNumbers(a, b, f, layout.count, r);
}
inline Values lerp(const Values& a, const Values& b, double f, const ValueLayout& layout) {
    Values r(Values::Unset{});
    lerp(a, b, f, layout, r);
    return r;
}

// (b - a) * perStep: the increment that takes a to b in 1 / perStep steps (the notes'
// colorinc = (colorright - colorleft) / (xright - xleft)).
template <class Count>
[[gnu::always_inline]] inline void incrementNumbers(const Values& a, const Values& b, double perStep, Count count,
                                                    Values& d) {
    d.z = (b.z - a.z) * perStep;
    d.q = (b.q - a.q) * perStep;
    const int n = count;
#pragma GCC unroll 24
    for (int i = 0; i < n; ++i) d.a[i] = (b.a[i] - a.a[i]) * perStep;
}
inline Values increment(const Values& a, const Values& b, double perStep, const ValueLayout& layout) {
    Values d(Values::Unset{});
    incrementNumbers(a, b, perStep, layout.count, d);
    return d;
}

// a s + b t (the planes' set-up).
inline Values weighted(const Values& a, double s, const Values& b, double t, const ValueLayout& layout) {
    Values r(Values::Unset{});
    r.z = a.z * s + b.z * t;
    r.q = a.q * s + b.q * t;
    for (int i = 0; i < layout.count; ++i) r.a[i] = a.a[i] * s + b.a[i] * t;
    return r;
}

// A corner's values, ready to lerp: each slot times q = 1/w (q = 1: screen-linear).
// (Into r: z, q and the layout's numbers written, nothing else.)
inline void premultiplied(const Values& v, double q, const ValueLayout& layout, Values& r) {
    r.z = v.z;
    r.q = q;
    for (int i = 0; i < layout.count; ++i) r.a[i] = v.a[i] * q;
}
inline Values premultiplied(const Values& v, double q, const ValueLayout& layout) {
    Values r = v;
    premultiplied(v, q, layout, r);
    return r;
}

// The perspective divide: each slot's a/w divided by 1/w, giving the value itself.
inline Values divided(const Values& v, const ValueLayout& layout) {
    Values r(Values::Unset{});
    r.z = v.z, r.q = v.q;
    double w = 1.0 / v.q;
    for (int i = 0; i < layout.count; ++i) r.a[i] = v.a[i] * w;
    return r;
}

// A span's values at pixel k: start + k inc (the notes' c += colorinc, taken k times at
// once, so a long span does not drift), divided by its q, written into v's first
// layout.count numbers (and z, q) with nothing else touched.
// (Number i at pixel k, divided: w is 1 / q there.)
inline double numberAt(const Values& start, const Values& inc, double dk, double w, int i) {
    return (start.a[i] + dk * inc.a[i]) * w;
}
// (Two numbers at a time, with GCC's vector extension: each is found in the same
// operations as alone, so the numbers are the same.)
inline void valuesAt(const Values& start, const Values& inc, int k, const ValueLayout& layout, Values& v) {
    double dk = double(k);
    v.z = start.z + dk * inc.z;
    v.q = start.q + dk * inc.q;
    double w = 1.0 / v.q;
    typedef double Pair __attribute__((vector_size(16)));
    const Pair dk2 = {dk, dk}, w2 = {w, w};
    int i = 0;
    for (; i + 2 <= layout.count; i += 2) {
        Pair s, d;
        std::memcpy(&s, &start.a[std::size_t(i)], sizeof s);
        std::memcpy(&d, &inc.a[std::size_t(i)], sizeof d);
        Pair r = (s + dk2 * d) * w2;
        std::memcpy(&v.a[std::size_t(i)], &r, sizeof r);
    }
    for (; i < layout.count; ++i) v.a[std::size_t(i)] = numberAt(start, inc, dk, w, i);
}

// A triangle's values as planes in screen space: value(x, y) = at + ddx (x - x0) + ddy (y - y0).
// A triangle's a/w, 1/w and z are linear in window x and y, so in the opengl convention
// colorinc is the same on every scan line: ddx.
struct ValuePlanes {
    bool valid = false;  // false for corners on one line
    double x0 = 0, y0 = 0;
    Values at{Values::Unset{}}, ddx{Values::Unset{}}, ddy{Values::Unset{}};  // (set where valid, the layout's numbers)
};

namespace detail {
// One number's planes: d1 = b - a and d2 = c - a (as weighted(b, 1, a, -1) finds them),
// then ddx = d1 s1 + d2 t1 and ddy = d2 s2 + d1 t2.
inline void planeNumber(double a, double b, double c, double s1, double t1, double s2, double t2, double& ddx,
                        double& ddy) {
    double d1 = b * 1 + a * -1, d2 = c * 1 + a * -1;
    ddx = d1 * s1 + d2 * t1;
    ddy = d2 * s2 + d1 * t2;
}
}  // namespace detail

// The planes through three corners: positions pa, pb, pc, values a, b, c. (Into p: its
// z, q and layout's numbers, where valid.)
inline void planesThrough(glm::dvec2 pa, glm::dvec2 pb, glm::dvec2 pc, const Values& a, const Values& b,
                          const Values& c, const ValueLayout& layout, ValuePlanes& p) {
    p.valid = false;
    glm::dvec2 e1 = pb - pa, e2 = pc - pa;
    double det = e1.x * e2.y - e2.x * e1.y;
    if (!(det != 0)) return;
    // d1 = ddx e1.x + ddy e1.y and d2 = ddx e2.x + ddy e2.y, solved by Cramer's rule, one
    // number at a time.
    double s1 = e2.y / det, t1 = -e1.y / det, s2 = e1.x / det, t2 = -e2.x / det;
    p.valid = true;
    p.x0 = pa.x;
    p.y0 = pa.y;
    p.at.z = a.z, p.at.q = a.q;
    for (int i = 0; i < layout.count; ++i) p.at.a[i] = a.a[i];
    detail::planeNumber(a.z, b.z, c.z, s1, t1, s2, t2, p.ddx.z, p.ddy.z);
    detail::planeNumber(a.q, b.q, c.q, s1, t1, s2, t2, p.ddx.q, p.ddy.q);
    for (int i = 0; i < layout.count; ++i)
        detail::planeNumber(a.a[i], b.a[i], c.a[i], s1, t1, s2, t2, p.ddx.a[i], p.ddy.a[i]);
}
inline ValuePlanes planesThrough(glm::dvec2 pa, glm::dvec2 pb, glm::dvec2 pc, const Values& a, const Values& b,
                                 const Values& c, const ValueLayout& layout) {
    ValuePlanes p;
    planesThrough(pa, pb, pc, a, b, c, layout, p);
    return p;
}

// The values at (x, y), written into r's first layout.count numbers (and z, q) with
// nothing else touched (the tiler's span start, once a scan line).
// One number's plane at (x0 + dx, y0 + dy).
inline double planeValue(double at, double ddx, double ddy, double dx, double dy) { return at + ddx * dx + ddy * dy; }
template <class Count>
[[gnu::always_inline]] inline void planeAtNumbers(const ValuePlanes& p, double x, double y, Count count, Values& r) {
    double dx = x - p.x0, dy = y - p.y0;
    r.z = planeValue(p.at.z, p.ddx.z, p.ddy.z, dx, dy);
    r.q = planeValue(p.at.q, p.ddx.q, p.ddy.q, dx, dy);
    const int n = count;
#pragma GCC unroll 24
    for (int i = 0; i < n; ++i) r.a[i] = planeValue(p.at.a[i], p.ddx.a[i], p.ddy.a[i], dx, dy);
}
inline void planeAt(const ValuePlanes& p, double x, double y, const ValueLayout& layout, Values& r) {
    planeAtNumbers(p, x, y, layout.count, r);
}
inline Values planeAt(const ValuePlanes& p, double x, double y, const ValueLayout& layout) {
    Values r;
    planeAt(p, x, y, layout, r);
    return r;
}

}  // namespace rs
