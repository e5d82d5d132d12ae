// core/measure/chart.cpp: decades, colors, and the SVG and CSV writers.
#include "core/measure/chart.h"

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace rs {

namespace {

// Whole decades around [lo, hi] (both > 0).
LogAxis decades(double lo, double hi, std::string label) {
    LogAxis a;
    a.label = std::move(label);
    int first = int(std::floor(std::log10(lo))), last = int(std::ceil(std::log10(hi)));
    if (last <= first) last = first + 1;
    a.lo = std::pow(10.0, first), a.hi = std::pow(10.0, last);
    for (int k = first; k <= last; ++k) a.ticks.push_back(std::pow(10.0, k));
    return a;
}

std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

std::string number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

std::string hex(glm::vec3 c) {
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", int(c.r * 255 + 0.5f), int(c.g * 255 + 0.5f), int(c.b * 255 + 0.5f));
    return text;
}

}  // namespace

double LogAxis::at(double v) const {
    if (!(v > lo)) return 0;
    return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
}

std::vector<ChartPanel> chartPanels(const std::vector<MeasurePoint>& points) {
    std::vector<ChartPanel> panels;
    for (const std::string& family : measureFamilies())
        for (bool failure : {false, true}) {
            ChartPanel p;
            p.family = family, p.failure = failure;
            double tLo = 1e300, tHi = 0, eLo = 1e300, eHi = 0;
            std::string failureName;
            for (const MeasurePoint& m : points) {
                if (m.family != family || (failure && m.failure.empty())) continue;
                if (std::find(p.methods.begin(), p.methods.end(), m.method) == p.methods.end()) p.methods.push_back(m.method);
                if (failureName.empty()) failureName = m.failure;
                double v = plotted(p, m);
                tLo = std::min(tLo, m.ms), tHi = std::max(tHi, m.ms);
                if (v > 0) eLo = std::min(eLo, v), eHi = std::max(eHi, v);
                else p.zeroOnFloor = true;
            }
            if (p.methods.empty()) continue;
            if (eHi == 0) eLo = 0.1, eHi = 1;  // every error 0
            if (p.zeroOnFloor) eLo = std::min(eLo, eHi) / 10;  // a decade below the least nonzero one
            p.time = decades(std::max(tLo, 1e-6), std::max(tHi, 1e-6), "time per frame (ms, log)");
            p.error = decades(eLo, eHi, failure ? failureName + " (log)"
                                                : family == "shadows" ? "wrong pixels (% of visible, log)" : "RMSE (0..255, log)");
            p.title = failure ? family + ": " + failureName : family;
            panels.push_back(p);
        }
    return panels;
}

double plotted(const ChartPanel& panel, const MeasurePoint& point) {
    return panel.failure ? point.failureCount : point.rmse;
}

bool onFront(const ChartPanel& panel, const MeasurePoint& point, const std::vector<MeasurePoint>& points) {
    if (!panel.failure) return point.pareto;
    double v = plotted(panel, point);
    for (const MeasurePoint& q : points) {
        if (q.family != point.family || q.group != point.group || q.failure.empty()) continue;
        double w = plotted(panel, q);
        if (q.ms <= point.ms && w <= v && (q.ms < point.ms || w < v)) return false;
    }
    return true;
}

glm::vec3 seriesColor(int index) {
    static const glm::vec3 colors[] = {{0.12f, 0.47f, 0.71f}, {0.89f, 0.47f, 0.09f}, {0.17f, 0.63f, 0.17f},
                                       {0.84f, 0.15f, 0.16f}, {0.58f, 0.40f, 0.74f}, {0.55f, 0.34f, 0.29f},
                                       {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f}};
    return colors[index % 8];
}

std::string chartSvg(const std::vector<MeasurePoint>& points, int width, int height) {
    std::vector<ChartPanel> panels = chartPanels(points);
    int rowsNeeded = int(panels.size() + 1) / 2;
    if (height <= 0) height = 40 + 330 * std::max(rowsNeeded, 1);
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\">\n";
    s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    s << "<text x=\"" << width / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"18\">rasterstep: speed against "
         "accuracy (each family against its exact reference; lower left is better; dashed: the Pareto front)</text>\n";
    int columns = panels.size() > 1 ? 2 : 1, rows = int(panels.size() + 1) / 2;
    double cellW = double(width) / columns, cellH = (height - 40.0) / std::max(rows, 1);
    for (std::size_t k = 0; k < panels.size(); ++k) {
        const ChartPanel& p = panels[k];
        // The plot's box inside its cell: room for the tick labels left and below, the legend right.
        double x0 = (k % 2) * cellW + 70, y0 = 40 + (k / 2) * cellH + 30;
        double w = cellW - 70 - 190, h = cellH - 30 - 60;
        auto px = [&](double ms) { return x0 + p.time.at(ms) * w; };
        auto py = [&](double e) { return y0 + h - p.error.at(e) * h; };
        s << "<text x=\"" << x0 + w / 2 << "\" y=\"" << y0 - 10 << "\" text-anchor=\"middle\" font-size=\"15\" "
          << "font-weight=\"bold\">" << escaped(p.title) << "</text>\n";
        s << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << w << "\" height=\"" << h
          << "\" fill=\"none\" stroke=\"#444\"/>\n";
        for (double t : p.time.ticks) {
            s << "<line x1=\"" << px(t) << "\" y1=\"" << y0 << "\" x2=\"" << px(t) << "\" y2=\"" << y0 + h
              << "\" stroke=\"#ddd\"/>\n<text x=\"" << px(t) << "\" y=\"" << y0 + h + 16
              << "\" text-anchor=\"middle\" font-size=\"12\">" << number(t) << "</text>\n";
        }
        for (double e : p.error.ticks) {
            s << "<line x1=\"" << x0 << "\" y1=\"" << py(e) << "\" x2=\"" << x0 + w << "\" y2=\"" << py(e)
              << "\" stroke=\"#ddd\"/>\n<text x=\"" << x0 - 6 << "\" y=\"" << py(e) + 4
              << "\" text-anchor=\"end\" font-size=\"12\">" << number(e) << "</text>\n";
        }
        s << "<text x=\"" << x0 + w / 2 << "\" y=\"" << y0 + h + 36 << "\" text-anchor=\"middle\" font-size=\"13\">"
          << escaped(p.time.label) << "</text>\n";
        s << "<text transform=\"translate(" << x0 - 52 << "," << y0 + h / 2 << ") rotate(-90)\" text-anchor=\"middle\" "
          << "font-size=\"13\">" << escaped(p.error.label) << "</text>\n";
        if (p.zeroOnFloor)
            s << "<text x=\"" << x0 + 4 << "\" y=\"" << y0 + h - 4 << "\" font-size=\"11\" fill=\"#666\">"
              << "on the floor: error 0</text>\n";
        // Each series: its points joined in setting order, each labelled where its label
        // covers no other (9 px text, about 5.5 px a character: the first places free win).
        std::vector<std::array<double, 4>> labels;  // x0, y0, x1, y1 of the labels placed
        auto label = [&](double x, double y, const std::string& text) -> std::optional<std::array<double, 2>> {
            double lw = 5.5 * double(text.size()), lh = 10;
            for (auto [dx, dy] : {std::pair{5.0, -4.0}, {5.0, 13.0}, {-5.0 - lw, -4.0}, {-5.0 - lw, 13.0}}) {
                std::array<double, 4> b{x + dx - 2, y + dy - lh, x + dx + lw + 2, y + dy + 1};
                if (b[0] < x0 || b[2] > x0 + w || b[1] < y0 || b[3] > y0 + h) continue;
                bool free = true;
                for (const auto& o : labels) free = free && (b[2] <= o[0] || o[2] <= b[0] || b[3] <= o[1] || o[3] <= b[1]);
                if (!free) continue;
                labels.push_back(b);
                return std::array<double, 2>{x + dx, y + dy};
            }
            return std::nullopt;
        };
        if (p.zeroOnFloor) labels.push_back({x0, y0 + h - 16, x0 + 140, y0 + h});  // (its note)
        for (std::size_t m = 0; m < p.methods.size(); ++m) {

            std::string color = hex(seriesColor(int(m)));
            std::ostringstream line;
            auto shown = [&](const MeasurePoint& q) {
                return q.family == p.family && q.method == p.methods[m] && !(p.failure && q.failure.empty());
            };
            for (const MeasurePoint& q : points)
                if (shown(q)) line << px(q.ms) << "," << py(plotted(p, q)) << " ";
            s << "<polyline points=\"" << line.str() << "\" fill=\"none\" stroke=\"" << color
              << "\" stroke-width=\"1.5\" stroke-opacity=\"0.7\"/>\n";
            for (const MeasurePoint& q : points) {
                if (!shown(q)) continue;
                double v = plotted(p, q);
                s << "<g><title>" << escaped(q.method + ", " + q.setting) << ": " << number(q.ms) << " ms, "
                  << (p.failure ? escaped(q.failure) + " " : std::string("error ")) << number(v) << "</title><circle cx=\""
                  << px(q.ms) << "\" cy=\"" << py(v) << "\" r=\"4\" fill=\"" << color << "\"/></g>\n";
                if (auto at = label(px(q.ms), py(v), q.setting))
                    s << "<text x=\"" << (*at)[0] << "\" y=\"" << (*at)[1] << "\" font-size=\"9\" fill=\"" << color << "\">"
                      << escaped(q.setting) << "</text>\n";
            }
            double ly = y0 + 14 + 16 * double(m);
            s << "<rect x=\"" << x0 + w + 12 << "\" y=\"" << ly - 9 << "\" width=\"10\" height=\"10\" fill=\"" << color
              << "\"/>\n<text x=\"" << x0 + w + 26 << "\" y=\"" << ly << "\" font-size=\"12\">" << escaped(p.methods[m])
              << "</text>\n";
        }
        // Each group's Pareto front, fastest first.
        std::vector<std::string> groups;
        for (const MeasurePoint& q : points)
            if (q.family == p.family && std::find(groups.begin(), groups.end(), q.group) == groups.end()) groups.push_back(q.group);
        for (const std::string& group : groups) {
            std::vector<const MeasurePoint*> front;
            for (const MeasurePoint& q : points)
                if (q.family == p.family && q.group == group && !(p.failure && q.failure.empty()) && onFront(p, q, points))
                    front.push_back(&q);
            std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->ms < b->ms; });
            std::ostringstream line;
            for (const MeasurePoint* q : front) line << px(q->ms) << "," << py(plotted(p, *q)) << " ";
            s << "<polyline points=\"" << line.str() << "\" fill=\"none\" stroke=\"black\" stroke-width=\"2\" "
              << "stroke-dasharray=\"6,4\"/>\n";
        }
        double ly = y0 + 14 + 16 * double(p.methods.size());
        s << "<line x1=\"" << x0 + w + 12 << "\" y1=\"" << ly - 4 << "\" x2=\"" << x0 + w + 22 << "\" y2=\"" << ly - 4
          << "\" stroke=\"black\" stroke-width=\"2\" stroke-dasharray=\"3,2\"/>\n<text x=\"" << x0 + w + 26 << "\" y=\""
          << ly << "\" font-size=\"12\">Pareto front</text>\n";
    }
    s << "</svg>\n";
    return s.str();
}

std::string measureCsv(const std::vector<MeasurePoint>& points) {
    std::ostringstream s;
    s << "family,method,setting,image,ms,rmse,max,unit,failure,failure_count,pareto\n";
    auto quoted = [](const std::string& t) { return "\"" + t + "\""; };
    for (const MeasurePoint& p : points)
        s << p.family << "," << quoted(p.method) << "," << quoted(p.setting) << "," << p.scene.width << "x" << p.scene.height
          << "," << number(p.ms) << ","
          << number(p.rmse) << "," << number(p.max) << "," << quoted(errorUnit(p.family)) << "," << quoted(p.failure)
          << "," << number(p.failureCount) << "," << (p.pareto ? 1 : 0) << "\n";
    return s.str();
}

}  // namespace rs
