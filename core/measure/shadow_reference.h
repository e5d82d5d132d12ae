// core/measure/shadow_reference.h: the exact answer a shadow method is measured against.
//
// For each pixel center, a ray from the eye finds the visible point P exactly (the nearest
// face it hits), and a second ray from P towards the light says whether anything lies in
// between: P is in shadow or it is not, with no buffer, no resolution and no bias. Then
// the shadow buffer's verdicts, as its eye pass recorded them (kPixelShadowed), are
// counted against it: acne (shadowed where P is lit) and misses (lit where P is in shadow,
// peter-panning and jagged edges).
#pragma once

#include <cstdint>
#include <vector>

#include "core/scene/scene.h"

namespace rs {

// One pixel of the reference: window order (row 0 at the bottom), -1 nothing seen,
// 0 lit, 1 in shadow.
std::vector<std::int8_t> shadowReference(const Scene& scene);

// A shadow method's verdict at each pixel, as the eye pass decided it: the last written
// fragment's kPixelShadowed (the shadow buffer), or whether it belongs to a projected
// shadow F' (-1 where no object was drawn). Window order.
std::vector<std::int8_t> shadowVerdicts(const Scene& scene);

struct ShadowErrors {
    std::int64_t visible = 0;  // pixels where both see an object
    std::int64_t acne = 0;     // shadowed by the buffer, lit in truth
    std::int64_t missed = 0;   // lit by the buffer, in shadow in truth
    double wrongShare() const { return visible ? double(acne + missed) / double(visible) : 0.0; }
};
ShadowErrors compareShadows(const std::vector<std::int8_t>& verdicts, const std::vector<std::int8_t>& truth);

// The scene's shadow method against the reference (the data of speed against accuracy:
// docs/performance.md; the time is the benchmark's).
ShadowErrors shadowErrors(const Scene& scene);

}  // namespace rs
