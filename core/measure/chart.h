// core/measure/chart.h: the speed-against-accuracy chart, laid out once for both drawers.
//
// One panel per family: time per frame (ms) across, error (the family's unit) up, both
// on log scales whose ends are whole decades around the data; one series per method, a
// point per setting, the Pareto front as a dashed line. A family whose methods have a
// failure of their own (shading: the highlight's peak lost; stepping: the texel error;
// filtering: pixels off by more than 2) gets a second panel with that failure up, and its
// own front: RMSE alone can rank a method first that loses what the notes teach (Gouraud's
// RMSE beside Phong's on a sphere whose highlight Gouraud misses). An error of 0 (the method is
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
    bool failure = false;              // the failure panel: error is the points' failureCount
    std::string title;                 // "shading", "shading: highlight peak lost"
    LogAxis time, error;
    std::vector<std::string> methods;  // the series, in the order of the points
    bool zeroOnFloor = false;          // some error was 0 and sits on the floor
};

std::vector<ChartPanel> chartPanels(const std::vector<MeasurePoint>& points);
// What a panel plots up for a point: its error, or on a failure panel its failure count.
double plotted(const ChartPanel& panel, const MeasurePoint& point);
// Whether a point is on its panel's front (the points' own pareto for an error panel; on a
// failure panel, no point of its family and group at least as fast and as low, and better in one).
bool onFront(const ChartPanel& panel, const MeasurePoint& point, const std::vector<MeasurePoint>& points);

// The series' colors (0..1), by index into ChartPanel::methods; distinct for up to 8.
glm::vec3 seriesColor(int index);

// The whole chart as an SVG document, width pixels wide (height 0: as tall as its panels
// need, two a row). A point's setting labels it unless the label would cover another's.
std::string chartSvg(const std::vector<MeasurePoint>& points, int width = 1400, int height = 0);

// The table as CSV, one row a point, with a header; each row says the image it measured
// (a quick run's are smaller than a full run's under the same setting's name).
std::string measureCsv(const std::vector<MeasurePoint>& points);

}  // namespace rs
