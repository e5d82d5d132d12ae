// app/gui/formulas.cpp: the notes' formulas with a record's numbers filled in: what every
// kind shares, the shading terms and the pixel inspector's explanation. Each record kind's
// lines have a file of their own: formulas_geometry.cpp (vertices, projection steps,
// polygons), formulas_scanline.cpp (scan lines), formulas_pixel.cpp (pixels).
#include "app/gui/formulas.h"

#include <cstdarg>
#include <cstdio>

#include "app/gui/formulas_text.h"
#include "core/trace/span_values.h"

namespace rs::gui {

std::string printf(const char* f, ...) {
    char buffer[512];
    va_list args;
    va_start(args, f);
    std::vsnprintf(buffer, sizeof buffer, f, args);
    va_end(args);
    return noNegativeZero(buffer);
}

std::string format2(glm::vec2 v) { return printf("(%.4f, %.4f)", v.x, v.y); }
std::string format4(glm::vec4 v) { return printf("(%.3f, %.3f, %.3f, %.3f)", v.x, v.y, v.z, v.w); }
std::string bytes(const std::array<std::uint8_t, 3>& c) { return printf("(%d, %d, %d)", c[0], c[1], c[2]); }

std::string cornerLabel(const PolygonRecord& p, int i) {
    int n = std::min(p.cornerCount, kMaxRecordedCorners);
    if (i < 0 || i >= n) return "?";
    if (p.corners[i].faceCorner >= 0) return std::to_string(p.corners[i].faceCorner + 1);
    int cut = 0;  // the corners clipping made, lettered in the order the record keeps them
    for (int k = 0; k < i; ++k) cut += p.corners[k].faceCorner < 0;
    return std::string(1, char('a' + cut % 26));
}

std::string noNegativeZero(std::string text) {
    auto digit = [&](std::size_t i) { return i < text.size() && text[i] >= '0' && text[i] <= '9'; };
    for (std::size_t i = text.find('-'); i != std::string::npos; i = text.find('-', i + 1)) {
        if (i > 0 && (digit(i - 1) || text[i - 1] == '.' || text[i - 1] == 'e')) continue;  // a minus between numbers, an exponent
        std::size_t j = i + 1;
        bool zeros = digit(j);
        while (digit(j) || text[j] == '.') zeros = zeros && (text[j] == '0' || text[j] == '.'), ++j;
        if (zeros && !(j < text.size() && (text[j] == 'e' || text[j] == 'E'))) text.erase(i, 1);
    }
    return text;
}

std::string format(glm::vec3 v, int decimals) {
    return printf("(%.*f, %.*f, %.*f)", decimals, v.x, decimals, v.y, decimals, v.z);
}

Lines wrapFormula(const std::string& line, float width, const std::function<float(const std::string&)>& measure) {
    std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos) return {line};
    // A value is a group in parentheses of numbers only, such as (0.42, 0.13, 0.80): no
    // line break inside it. Any other space may break the line.
    std::vector<bool> inValue(line.size(), false);
    for (std::size_t open = line.find('('); open != std::string::npos; open = line.find('(', open + 1)) {
        std::size_t close = line.find(')', open);
        if (close == std::string::npos) break;
        std::string inside = line.substr(open + 1, close - open - 1);
        bool numbers = !inside.empty() && inside.find_first_not_of("0123456789.,+- einaf") == std::string::npos &&
                       inside.find('(') == std::string::npos;
        if (numbers)
            for (std::size_t i = open; i <= close; ++i) inValue[i] = true;
    }
    std::vector<std::string> words;
    std::string word;
    for (std::size_t i = indent; i < line.size(); ++i) {
        if (line[i] == ' ' && !inValue[i]) {
            if (!word.empty()) words.push_back(std::move(word));
            word.clear();
        } else {
            word += line[i];
        }
    }
    if (!word.empty()) words.push_back(std::move(word));
    Lines out;
    std::string current(indent, ' ');
    bool empty = true;
    for (const std::string& w : words) {
        std::string longer = empty ? current + w : current + " " + w;
        if (!empty && measure(longer) > width) {
            out.push_back(current);
            current = std::string(indent + 4, ' ') + w;
        } else {
            current = longer;
        }
        empty = false;
    }
    out.push_back(current);
    return out;
}

Lines shadingFormulas(Convention convention, const Shading& shading) {
    Lines out;
    bool textbook = convention == Convention::textbook;
    for (int i = 0; i < shading.lightCount; ++i) {
        const LightTerms& t = shading.lights[i];
        out.push_back(printf("light %d: s = %s  m = %s  v = %s", i, format(t.s).c_str(), format(t.m).c_str(),
                             format(t.v).c_str()));
        out.push_back(printf("  %s = %s  lambert = max(0, s.m) = %.3f  phong = %s = %.3f  phong^f = %.4f",
                             textbook ? "r" : "h", format(t.r).c_str(), t.lambert,
                             textbook ? "max(0, r.v)" : "max(0, m.h)", t.phong, t.phongf));
        out.push_back(printf("  att = %.3f: Ia*rho_a = %s  Id*rho_d*lambert = %s  Isp*rho_s*phong^f = %s",
                             t.attenuation, format(t.ambient, 3).c_str(), format(t.diffuse, 3).c_str(),
                             format(t.specular, 3).c_str()));
    }
    if (!textbook)
        out.push_back("emission " + format(shading.emission, 3) + " + global ambient * rho_a " +
                      format(shading.globalAmbient, 3));
    out.push_back("I = " + std::string(textbook ? "" : "emission + global + ") +
                  "sum(Ia*rho_a + Id*rho_d*lambert + Isp*rho_s*phong^f) = " + format(shading.sum, 3));
    out.push_back("clamped to [0, 1]: " + format(shading.color, 3));
    return out;
}

Lines explanationFormulas(const Scene& scene, const Explanation& e) {
    Lines out;
    out.push_back(printf("pixel (x, ys) = (%d, %d) in window coordinates (y up): color (%d, %d, %d)", e.x, e.windowY,
                         e.color[0], e.color[1], e.color[2]));
    out.push_back(printf("(row %d from the top in the PNG file)", e.y));
    if (e.fragments.empty()) out.push_back("no polygon covers this pixel: it shows the background");
    else if (e.winner < 0) out.push_back("polygons reach this pixel but none passed the depth test");
    for (std::size_t i = 0; i < e.fragments.size(); ++i) {
        const Fragment& f = e.fragments[i];
        out.push_back(printf("-- fragment %zu%s", i + 1, int(i) == e.winner ? " (the winner)" : ""));
        for (std::string& line : polygonFormulas(scene, f.polygon)) out.push_back("  " + line);
        for (std::string& line : scanlineFormulas(scene, f.polygon, f.scanline)) out.push_back("  " + line);
        for (std::string& line : pixelFormulas(scene, f.polygon, f.scanline, f.pixel, &f.side, &f.shadow))
            out.push_back("  " + line);
    }
    if (e.pixelShaded) {
        out.push_back("-- Phong shading at this pixel, P = " + format(e.fragments[e.winner].detail.eye, 3));
        for (std::string& line : shadingFormulas(scene.convention, e.shading)) out.push_back("  " + line);
    }
    for (const CornerShading& c : e.corners) {
        out.push_back(printf("-- vertex %d: eye %s, m %s", c.vertex, format(c.eye, 3).c_str(),
                             format(c.normal, 3).c_str()));
        for (std::string& line : shadingFormulas(scene.convention, c.shading)) out.push_back("  " + line);
    }
    return out;
}

}  // namespace rs::gui
