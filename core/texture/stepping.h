// core/texture/stepping.h: how the tiler steps (s, t) across a scan line (Topic 3,
// "finding the coordinates (s, t) should be done carefully").
//
// Equal steps on the screen are not equal steps along a face seen at an angle: as the
// screen fraction f runs from 0 to 1 along a span, the fraction g along the face runs
//     g = f qR / ((1 - f) qL + f qR),   q = 1/w at the span's ends
// (the notes' question "as f varies from 0 to 1, how exactly does g vary?").
//   hyperbolic: s/w, t/w and 1/w step linearly (s/w += inc), and each pixel divides,
//               s = (s/w) / (1/w): exact (OpenGL with GL_NICEST);
//   affine:     s steps linearly between its exact values at the span's two ends,
//               s += sinc: cheap, and it swims on a face at a grazing angle;
//   corrected:  affine within runs of N pixels, exact at every Nth (and the last) pixel:
//               what software renderers did (one divide every 8, 16 or 32 pixels).
// On a face seen head-on, qL = qR and the three agree.
#pragma once

#include <algorithm>

#include <glm/glm.hpp>

namespace rs {

enum class TextureStepping { affine, hyperbolic, corrected };

// (s, t) at pixel k of a span of n pixels (k = x - xleft), stepped by `stepping`;
// exact(j) gives the hyperbolic (exact) value at pixel j.
template <class Exact>
glm::dvec2 steppedTexcoord(TextureStepping stepping, int every, int k, int n, const Exact& exact) {
    if (stepping == TextureStepping::hyperbolic || n <= 1) return exact(k);
    int k0 = 0, k1 = n - 1;  // affine: between the span's ends
    if (stepping == TextureStepping::corrected) {
        every = std::max(every, 1);
        k0 = k / every * every;
        k1 = std::min(k0 + every, n - 1);
    }
    if (k1 == k0) return exact(k0);
    glm::dvec2 a = exact(k0), b = exact(k1);
    return a + (b - a) * (double(k - k0) / double(k1 - k0));
}

// The exact (s, t) at pixel k of a span whose (s/w, t/w, 1/w) start at stq0 and change by
// stqinc per pixel: (s/w, t/w) / (1/w), in the tiler's own order of operations.
inline glm::dvec2 exactTexcoord(glm::dvec3 stq0, glm::dvec3 stqinc, int k) {
    double w = 1.0 / (stq0.z + double(k) * stqinc.z);
    return glm::dvec2((stq0.x + double(k) * stqinc.x) * w, (stq0.y + double(k) * stqinc.y) * w);
}

// The tiler's stepper across one span, pixel by pixel (k rising): hyperbolic divides at
// each pixel; affine and corrected divide only at the ends of their runs (once a span,
// or once every N pixels) and step s += sinc in between. Gives steppedTexcoord's
// numbers exactly.
struct TexcoordStepper {
    glm::dvec3 stq0{0, 0, 1}, stqinc{0};
    int n = 1;  // pixels in the span
    TextureStepping stepping = TextureStepping::hyperbolic;
    int every = 16;
    int k0 = -1, k1 = -1;   // the run the cached ends belong to
    glm::dvec2 a{0}, b{0};  // exact (s, t) at k0 and k1

    glm::dvec2 at(int k) {
        if (stepping == TextureStepping::hyperbolic || n <= 1) return exactTexcoord(stq0, stqinc, k);
        int e = std::max(every, 1);
        int run = stepping == TextureStepping::corrected ? k / e * e : 0;  // the run's first pixel
        if (run != k0) {  // a new run: divide at its two ends
            k0 = run;
            k1 = stepping == TextureStepping::corrected ? std::min(k0 + e, n - 1) : n - 1;
            a = exactTexcoord(stq0, stqinc, k0);
            b = k1 != k0 ? exactTexcoord(stq0, stqinc, k1) : a;
        }
        if (k1 == k0) return a;
        return a + (b - a) * (double(k - k0) / double(k1 - k0));
    }
};

// The fraction g along the face at screen fraction f, for 1/w qL and qR at the ends.
inline double faceFraction(double f, double qL, double qR) {
    double d = (1 - f) * qL + f * qR;
    return d != 0 ? f * qR / d : f;
}

}  // namespace rs
