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

// The fraction g along the face at screen fraction f, for 1/w qL and qR at the ends.
inline double faceFraction(double f, double qL, double qR) {
    double d = (1 - f) * qL + f * qR;
    return d != 0 ? f * qR / d : f;
}

}  // namespace rs
