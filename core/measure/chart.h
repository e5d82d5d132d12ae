// core/measure/chart.h: the speed-against-accuracy chart, laid out once for both drawers.
//
// One panel per family: time per frame (ms) across, error (the family's unit) up, both
// on log scales whose ends are whole decades around the data; one series per method, a
// point per setting, the Pareto front as a dashed line. An error of 0 (the method is
// exact there) cannot sit on a log scale: it is drawn on the panel's floor and says so.
// chartSvg writes it with the project's own small SVG writer; the app draws the same
// layout with ImDrawList (app/gui/panel_chart.cpp).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/measure/measure.h"

namespace rs {

struct LogAxis {
    double lo = 1, hi = 10;        // the ends, whole decades
    std::vector<double> ticks;     // the decades between, both ends included
    std::string label;             // with its unit
    // Where v falls, 0 at lo and 1 at hi (values at or below lo on 0: the floor).
    double at(double v) const;
};

struct ChartPanel {
    std::string family;
    LogAxis time, error;
    std::vector<std::string> methods;  // the series, in the order of the points
    bool zeroOnFloor = false;          // some error was 0 and sits on the floor
};

std::vector<ChartPanel> chartPanels(const std::vector<MeasurePoint>& points);

// The series' colors (0..1), by index into ChartPanel::methods; distinct for up to 8.
glm::vec3 seriesColor(int index);

// The whole chart as an SVG document, width x height pixels.
std::string chartSvg(const std::vector<MeasurePoint>& points, int width = 1400, int height = 1000);

// The table as CSV, one row a point, with a header.
std::string measureCsv(const std::vector<MeasurePoint>& points);

}  // namespace rs
