// app/gui/layout.cpp: columns of groups, in shares of the window, with the font deciding
// how many columns fit.
#include "app/gui/layout.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rs::gui {

namespace {

using Row = std::vector<std::vector<Panel>>;  // the groups side by side in one row

Rect rect(float x, float y, float w, float h) {
    return Rect{{std::max(x, 0.0f), std::max(y, 0.0f)}, glm::max(glm::vec2(w, h), glm::vec2(0))};
}

// The shares of set `name`: the user's if they moved it (and the count still matches),
// else the defaults; never negative, summing to 1.
std::vector<float> sharesFor(const LayoutState& state, const std::string& name, std::vector<float> defaults) {
    auto it = state.shares.find(name);
    std::vector<float> s = it != state.shares.end() && it->second.size() == defaults.size() ? it->second : defaults;
    float sum = 0;
    for (float& v : s) sum += (v = std::max(v, 0.0f));
    for (float& v : s) v = sum > 0 ? v / sum : 1.0f / float(s.size());
    return s;
}

struct Builder {
    Layout& l;
    const LayoutState& state;
    float titleHeight;

    // A column from x to x + w, the window's height h: its rows stacked by the shares of
    // set `name`; a collapsed group keeps its title bar and its row's height goes to the
    // others.
    void column(const std::string& name, float x, float w, float h, const std::vector<Row>& rows,
                std::vector<float> defaults) {
        std::vector<float> s = sharesFor(state, name, defaults);
        l.shares[name] = s;
        std::vector<bool> collapsed(rows.size());
        float fixed = 0, open = 0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            // A row collapses when each of its groups is collapsed.
            bool all = true;
            for (std::size_t g = 0; g < rows[i].size(); ++g) all = all && isCollapsed(id(name, i, g));
            collapsed[i] = all;
            if (all) fixed += titleHeight;
            else open += s[i];
        }
        float room = std::max(h - fixed, 0.0f);
        float y = 0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            float rowHeight = collapsed[i] ? std::min(titleHeight, h) : (open > 0 ? room * s[i] / open : 0);
            float gw = w / float(rows[i].size());
            for (std::size_t g = 0; g < rows[i].size(); ++g) {
                std::string gid = id(name, i, g);
                bool c = isCollapsed(gid);
                l.groups.push_back(Group{gid, rect(x + gw * float(g), y, gw, c ? std::min(titleHeight, rowHeight) : rowHeight),
                                         rows[i][g], c, ""});
            }
            y += rowHeight;
            // A splitter under this row, when it and the next are both open.
            if (i + 1 < rows.size() && !collapsed[i] && !collapsed[i + 1] && open > 0)
                l.splitters.push_back(Splitter{name, int(i), false, rect(x, y - 3, w, 6), room / open});
        }
    }

    bool isCollapsed(const std::string& gid) const {
        auto it = state.collapsed.find(gid);
        return it != state.collapsed.end() && it->second;
    }
    static std::string id(const std::string& column, std::size_t row, std::size_t group) {
        return column + "." + std::to_string(row) + (group ? "." + std::to_string(group) : "");
    }

    // Column boundaries: a vertical splitter at each inner one.
    std::vector<float> columns(const std::string& name, float w, float h, std::vector<float> defaults) {
        std::vector<float> s = sharesFor(state, name, defaults);
        l.shares[name] = s;
        std::vector<float> widths;
        float x = 0;
        for (std::size_t i = 0; i < s.size(); ++i) {
            widths.push_back(w * s[i]);
            x += w * s[i];
            if (i + 1 < s.size()) l.splitters.push_back(Splitter{name, int(i), true, rect(x - 3, 0, 6, h), w});
        }
        return widths;
    }
};

}  // namespace

const char* panelTitle(Panel p) {
    static const char* titles[kPanelCount] = {"Scene", "Timeline", "Stage view", "Values",
                                              "Final image", "OpenGL view", "Camera view", "Pixel inspector", "Texture view",
                                              "Light view", "Speed against accuracy", "Lesson", "Shading model"};
    return titles[int(p)];
}

const Group* Layout::find(Panel p) const {
    for (const Group& g : groups)
        if (std::find(g.panels.begin(), g.panels.end(), p) != g.panels.end()) return &g;
    return nullptr;
}

float bandWidth(float width, float fontSize) {
    float w = std::max(width, 0.0f);
    return std::min(std::max(kBandChars * charWidth(std::max(fontSize, 1.0f)), w * 0.30f), w * 0.45f);
}

const std::vector<Panel>& tabOrder() {
    static const std::vector<Panel> order{Panel::stage, Panel::values, Panel::final, Panel::opengl, Panel::camera,
                                          Panel::shading, Panel::texture, Panel::light, Panel::inspector, Panel::chart,
                                          Panel::timeline, Panel::scene};
    return order;
}

namespace {

// A lesson's step: the focus and its companions first, then every other panel, as tabs.
std::vector<Panel> lessonTabs(const std::vector<Panel>& first) {
    std::vector<Panel> tabs;
    auto add = [&](Panel p) {
        if (p != Panel::lesson && std::find(tabs.begin(), tabs.end(), p) == tabs.end()) tabs.push_back(p);
    };
    for (Panel p : first) add(p);
    for (Panel p : tabOrder()) add(p);
    return tabs;
}

// The step's layout: the main area on the left, the band on the right. The focus takes
// the main area, every other panel a tab beside it. The step's second panel goes where
// there is room for eight lines of it: under the lesson's text in the band (its contents'
// height, as drawn last frame), else in a row under the focus when that row can still be
// as tall as a 4:3 picture of kFocusShare of the window needs (with its title, tab bar and
// three lines of controls), else among the focus's tabs.
void lessonLayout(Builder& b, glm::vec2 s, float fontSize, const LessonFocus& focus) {
    Layout& l = b.l;
    l.mode = LayoutMode::lesson;
    float band = bandWidth(s.x, fontSize), main = std::max(s.x - band, 0.0f);
    float line = fontSize + 4, title = fontSize + 8, chrome = 2 * title + 3 * line + 16;
    float area = kFocusShare * s.x * s.y;
    float pictureHeight = std::max(std::sqrt(area * 0.75f), area / std::max(main - 16, 1.0f));
    float first = std::min(chrome + pictureHeight, s.y);
    float lessonHeight = focus.bandContent > 0 ? focus.bandContent + title + 8 : s.y;
    bool two = focus.panels.size() > 1;
    bool inBand = two && s.y - lessonHeight >= 8 * line + 2 * title;
    bool underFocus = two && !inBand && s.y - first >= 8 * line + 2 * title;
    std::vector<float> w = b.columns("lesson.columns", s.x, s.y, {main / std::max(s.x, 1.0f), band / std::max(s.x, 1.0f)});
    std::vector<Panel> second{two ? focus.panels[1] : Panel::lesson};
    std::vector<Panel> tabs = lessonTabs(focus.panels);
    if (inBand || underFocus) tabs.erase(std::find(tabs.begin(), tabs.end(), second[0]));
    std::string name = panelTitle(focus.panels[0]);
    if (underFocus) {
        float share = first / std::max(s.y, 1.0f);
        b.column("lesson.main", 0, w[0], s.y, {{tabs}, {second}}, {share, 1 - share});
    } else {
        b.column("lesson.main", 0, w[0], s.y, {{tabs}}, {1});
    }
    l.groups[l.groups.size() - (underFocus ? 2 : 1)].title = name + ": the step's panel (every other panel is a tab)";
    if (inBand) {
        float share = std::clamp(lessonHeight / std::max(s.y, 1.0f), 0.05f, 0.95f);
        b.column("lesson.band", w[0], w[1], s.y, {{{Panel::lesson}}, {second}}, {share, 1 - share});
    } else {
        b.column("lesson.band", w[0], w[1], s.y, {{{Panel::lesson}}}, {1});
    }
}

// Presenting a lesson: the focus over the whole width, the step's text under it; a picture
// narrower than the window (the shadow buffer, a square stage) with the text beside it. A
// step whose highlights name its second panel too: the two side by side, the text under
// both, where the focus's picture keeps a quarter of the window so.
void lessonPresentation(Builder& b, glm::vec2 s, float fontSize, const LessonFocus& focus) {
    b.l.mode = LayoutMode::lessonPresentation;
    Panel p = focus.panels[0];
    float caption = std::clamp(focus.captionHeight + 2 * fontSize + 8 + 24, 4 * fontSize, s.y * 0.4f);
    float share = s.y > 0 ? 1 - caption / s.y : 0.7f;
    // (A pair only where the focus's picture, in half the width above the caption, under its
    // title, tabs and three lines of controls, keeps a quarter of the window; a focus of
    // words, the values or the inspector, always.)
    const float line = fontSize + 4, title = fontSize + 8;
    const float boxW = s.x / 2 - 16, boxH = s.y * share - 2 * title - 3 * line - 16;
    const float pictureW = std::min(boxW, boxH * focus.aspect), pictureH = pictureW / std::max(focus.aspect, 0.01f);
    const bool pictured = p == Panel::stage || p == Panel::camera || p == Panel::light || p == Panel::texture ||
                          p == Panel::chart || p == Panel::final || p == Panel::opengl || p == Panel::shading;
    const bool roomForTwo = !pictured || (pictureW > 0 && pictureW * pictureH >= s.x * s.y / 4);
    if (focus.presentPair && focus.panels.size() > 1 && roomForTwo) {
        b.column("presentation.lesson", 0, s.x, s.y, {{{p}, {focus.panels[1]}}, {{Panel::lesson}}}, {share, 1 - share});
        return;
    }
    if (s.x > 1.1f * focus.aspect * s.y) {
        float across = std::min(s.y + 2 * fontSize, 0.65f * s.x) / std::max(s.x, 1.0f);  // the picture's column
        std::vector<float> w = b.columns("presentation.lesson.columns", s.x, s.y, {across, 1 - across});
        b.column("presentation.lesson", 0, w[0], s.y, {{{p}}}, {1});
        b.column("presentation.caption", w[0], w[1], s.y, {{{Panel::lesson}}}, {1});
        return;
    }
    b.column("presentation.lesson", 0, s.x, s.y, {{{focus.panels[0]}}, {{Panel::lesson}}}, {share, 1 - share});
}

}  // namespace

Layout layoutFor(glm::vec2 size, float fontSize, const LayoutState& state, const LessonFocus& focus) {
    glm::vec2 s = glm::max(size, glm::vec2(0));
    float cw = charWidth(std::max(fontSize, 1.0f));
    Layout l;
    Builder b{l, state, std::max(fontSize, 1.0f) + 8.0f};  // ImGui's title bar: the font plus its padding
    bool lesson = !focus.panels.empty() && !state.freeLayout;
    if (lesson && state.presentation) {
        lessonPresentation(b, s, std::max(fontSize, 1.0f), focus);
        return l;
    }
    if (lesson) {
        lessonLayout(b, s, std::max(fontSize, 1.0f), focus);
        return l;
    }
    if (state.presentation) {
        l.mode = LayoutMode::presentation;
        std::vector<float> w = b.columns("presentation.columns", s.x, s.y, {0.56f, 0.44f});
        b.column("presentation.stage", 0, w[0], s.y, {{{Panel::stage}}}, {1});
        b.column("presentation.values", w[0], w[1], s.y, {{{Panel::values}}}, {1});
        return l;
    }
    if (s.x >= (kLeftColumnChars + kLessonColumnChars + kRightColumnChars) * cw) {
        l.mode = LayoutMode::wide;
        float left = std::max(s.x * 0.22f, kLeftColumnChars * cw), right = std::max(s.x * 0.36f, kRightColumnChars * cw);
        float middle = std::max(s.x - left - right, 0.0f);
        float total = std::max(s.x, 1.0f);
        std::vector<float> w = b.columns("wide.columns", s.x, s.y, {left / total, middle / total, right / total});
        b.column("wide.left", 0, w[0], s.y, {{{Panel::scene, Panel::lesson}}, {{Panel::timeline}}}, {0.56f, 0.44f});
        b.column("wide.middle", w[0], w[1], s.y, {{{Panel::stage}}, {{Panel::values}}}, {0.62f, 0.38f});
        // The two images share a row; its height follows their 4:3 shape and a caption.
        float imageRow = std::min(s.y * 0.36f, w[2] * 0.5f * 0.75f + 3 * fontSize + 4);
        float image = s.y > 0 ? imageRow / s.y : 0.36f;
        b.column("wide.right", w[0] + w[1], w[2], s.y,
                 {{{Panel::final}, {Panel::opengl}}, {{Panel::shading, Panel::camera, Panel::texture, Panel::light, Panel::chart}}, {{Panel::inspector}}},
                 {image, (1 - image) * 0.55f, (1 - image) * 0.45f});
        return l;
    }
    l.mode = LayoutMode::narrow;
    std::vector<float> w = b.columns("narrow.columns", s.x, s.y, {0.38f, 0.62f});
    b.column("narrow.left", 0, w[0], s.y,
             {{{Panel::timeline, Panel::lesson, Panel::scene, Panel::texture, Panel::light, Panel::chart}},
              {{Panel::final, Panel::opengl, Panel::inspector, Panel::camera, Panel::shading}}},
             {0.5f, 0.5f});
    b.column("narrow.lesson", w[0], w[1], s.y, {{{Panel::stage}}, {{Panel::values}}}, {0.56f, 0.44f});
    return l;
}

void dragSplitter(LayoutState& state, const Layout& l, const Splitter& s, float delta, float minimum) {
    auto used = l.shares.find(s.shares);
    if (used == l.shares.end() || s.extent <= 0 || s.index + 1 >= int(used->second.size())) return;
    std::vector<float> shares = used->second;
    float& a = shares[std::size_t(s.index)];
    float& b = shares[std::size_t(s.index) + 1];
    float least = std::min(minimum / s.extent, (a + b) * 0.5f);
    float moved = std::clamp(delta / s.extent, least - a, b - least);
    a += moved;
    b -= moved;
    state.shares[s.shares] = shares;
}

}  // namespace rs::gui
