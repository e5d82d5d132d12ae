// tests/gui_test_helpers.h: what the app-model tests share (gui_*_test.cpp).
#pragma once

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "app/gui/formulas.h"
#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"
#include "core/trace/span_values.h"

namespace rs::gui {

inline std::string scenePath(const std::string& name) {
    return std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/" + name;
}

inline bool contains(const Lines& lines, const std::string& text) {
    return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

inline std::string joined(const Lines& lines) {
    std::string all;
    for (const std::string& l : lines) all += l + "\n";
    return all;
}

// Every scan line's printed edge lines must agree with themselves and with the record:
// f from the printed y's of the two corners named, x from their printed x's and f, the
// line's center within the edge's y range, and x equal to the recorded crossing. A formula
// naming the wrong corners (as clockwise polygons once got) fails all of these.
inline void expectEdgeFormulasAgree(const Scene& scene, const Timeline& t, int& linesChecked) {
    for (std::int64_t step = 0; step < t.stepCount(); ++step) {
        StepInfo info = t.at(step);
        if (info.kind != StepKind::scanline) continue;
        const PolygonRecord& p = t.polygons()[info.polygon];
        const ScanlineRecord& s = t.scanlines()[info.scanline];
        if (s.xright < s.xleft) continue;
        Lines lines = scanlineFormulas(scene, p, s);
        for (const char* side : {"left", "right"}) {
            char a[8], b[8], a2[8], b2[8], a3[8];
            float yc, ylo, yhi, ylo2, f, xlo, xhi, f2, x;
            std::string fPattern = std::string("  f") + side +
                                   " = (ys + 0.5 - y%7[a-z0-9]) / (y%7[a-z0-9] - y%7[a-z0-9]) = (%f - %f) / (%f - %f) = %f";
            std::string xPattern = std::string("  x") + side[0] + " = lerp(x%7[a-z0-9], x%7[a-z0-9], f) = lerp(%f, %f, %f) = %f";
            bool fFound = false, xFound = false;
            for (const std::string& line : lines) {
                fFound = fFound || std::sscanf(line.c_str(), fPattern.c_str(), &a, &b, &a2, &yc, &ylo, &yhi, &ylo2, &f) == 8;
                xFound = xFound || std::sscanf(line.c_str(), xPattern.c_str(), &a3, &b2, &xlo, &xhi, &f2, &x) == 6;
            }
            ASSERT_TRUE(fFound && xFound) << side << "\n" << joined(lines);
            std::string where = std::string(side) + " edge at ys = " + std::to_string(s.ys) + "\n" + joined(lines);
            EXPECT_STREQ(a, a2) << where;
            EXPECT_STREQ(a, a3) << where;
            EXPECT_STREQ(b, b2) << where;
            EXPECT_NEAR(yc, s.ys + 0.5f, 1e-4) << where;
            EXPECT_LE(ylo, yc + 0.01f) << "the edge's lower end is below the line's center: " << where;
            EXPECT_GE(yhi, yc - 0.01f) << "its upper end above: " << where;
            if (yhi - ylo > 1) {  // the printed y's are rounded to 0.005: so may f be, divided by the height
                EXPECT_NEAR((yc - ylo) / (yhi - ylo), f, 0.0102 / (yhi - ylo) + 0.0006) << where;
            }
            // (x's printed to 0.005 and f to 0.0005, which the edge's width multiplies)
            EXPECT_NEAR(xlo + (xhi - xlo) * f2, x, 0.0102 + 0.00051 * std::abs(xhi - xlo)) << where;
            EXPECT_NEAR(x, side[0] == 'l' ? s.xl : s.xr, 0.006) << where;
            ++linesChecked;
        }
    }
}

inline Scene recordedIn(Scene scene, Convention convention) {
    scene.convention = convention;
    return scene;
}

}  // namespace rs::gui
