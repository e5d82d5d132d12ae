// core/measure/measure.cpp: each family's scenes, timed and compared with their references.
#include "core/measure/measure.h"

#include <cmath>

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/image/compare.h"
#include "core/measure/exact.h"
#include "core/pipeline/pipeline.h"
#include "core/scene/mesh.h"
#include "core/measure/shadow_reference.h"
#include "core/texture/procedural.h"
#include "core/measure/stepping_error.h"

namespace rs {

namespace {

// The median time of `repeats` renders on one thread (steadier on a shared machine than
// several, and each method's own cost), after one to warm the caches.
double medianMs(const Scene& scene, int repeats) {
    Image warm = render(scene, 1);
    (void)warm;
    std::vector<double> ms;
    for (int i = 0; i < repeats; ++i) {
        auto start = std::chrono::steady_clock::now();
        Image image = render(scene, 1);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    return ms[ms.size() / 2];
}

// The brightest pixel of the covered part, as the mean of its channels (0..255).
double peak(const Image& image, const std::vector<std::uint8_t>& covered) {
    double best = 0;
    for (int row = 0; row < image.height; ++row)
        for (int x = 0; x < image.width; ++x) {
            if (!covered[std::size_t(image.height - 1 - row) * image.width + x]) continue;
            const std::uint8_t* p = image.at(x, row);
            best = std::max(best, (p[0] + p[1] + p[2]) / 3.0);
        }
    return best;
}

// One planned point: its labels and scene, measured later (so the total is known first).
struct Plan {
    std::string family, method, setting, group;
    Scene scene;
};

void planShading(const MeasureOptions& o, std::vector<Plan>& out) {
    std::vector<int> segments = o.quick ? std::vector<int>{8, 32, 128} : std::vector<int>{4, 8, 16, 32, 64, 128, 256};
    int w = o.quick ? 320 : 640, h = o.quick ? 240 : 480;
    struct Method { const char* name; ShadingMode shading; Convention convention; bool renormalize; };
    const Method methods[] = {
        {"flat", ShadingMode::flat, Convention::opengl, true},
        {"gouraud", ShadingMode::gouraud, Convention::opengl, true},
        {"phong", ShadingMode::phong, Convention::opengl, true},
        {"phong, not renormalized", ShadingMode::phong, Convention::opengl, false},
        {"flat (textbook)", ShadingMode::flat, Convention::textbook, true},
        {"gouraud (textbook)", ShadingMode::gouraud, Convention::textbook, true},
        {"phong (textbook)", ShadingMode::phong, Convention::textbook, true},
    };
    for (const Method& m : methods)
        for (int n : segments) {
            Scene s = litSphere(n, m.shading, m.convention, w, h);
            s.renormalize = m.renormalize;
            s.description = std::string("Measured: ") + m.name + " shading of the lit sphere as a mesh of " + std::to_string(n) +
                            " segments, against the true sphere ray-traced and shaded exactly at each pixel center.";
            out.push_back({"shading", m.name, std::to_string(n) + " segments",
                           m.convention == Convention::opengl ? "opengl" : "textbook", s});
        }
}

void planStepping(const MeasureOptions& o, std::vector<Plan>& out) {
    std::vector<int> tilts = o.quick ? std::vector<int>{0, 60, 85} : std::vector<int>{0, 30, 45, 60, 75, 85};
    int size = o.quick ? 256 : 512;
    struct Method { std::string name; TextureStepping stepping; int every; };
    const Method methods[] = {{"affine", TextureStepping::affine, 16},
                              {"affine, exact every 8", TextureStepping::corrected, 8},
                              {"affine, exact every 16", TextureStepping::corrected, 16},
                              {"affine, exact every 32", TextureStepping::corrected, 32},
                              {"hyperbolic", TextureStepping::hyperbolic, 16}};
    for (const Method& m : methods)
        for (int tilt : tilts) {
            Scene s = tiltedFace(tilt, size, 256, m.stepping, m.every);
            s.description = "Measured: " + m.name + " texture stepping on a face turned " + std::to_string(tilt) +
                            " degrees, against (s, t) from an exact ray-plane intersection at each pixel center.";
            out.push_back({"stepping", m.name, std::to_string(tilt) + " deg", std::to_string(tilt) + " deg", s});
        }
}

void planFiltering(const MeasureOptions& o, std::vector<Plan>& out) {
    int size = o.quick ? 128 : 256;
    struct Setting { const char* name; double tilt; int texels, check; };
    const Setting settings[] = {{"magnified", 0, 16, 2}, {"minified", 0, 1024, 4}, {"minified, 60 deg", 60, 1024, 4}};
    // Nearest, bilinear, and nearest on the mipmap level with at most a texel for each of
    // the face's pixels (the texture halved until it has no more texels than those).
    const char* methods[] = {"nearest", "bilinear", "nearest, mipmap level"};
    for (int m = 0; m < 3; ++m)
        for (const Setting& st : settings) {
            Scene s = tiltedFace(st.tilt, size, st.texels, TextureStepping::hyperbolic);
            s.textures[0] = makeCheckerboard(st.texels, st.check, glm::vec3(0.9f, 0.2f, 0.1f), glm::vec3(1));
            s.objects[0].texture.filter = m == 1 ? TextureFilter::linear : TextureFilter::nearest;
            if (m == 2) {  // the level is a second texture; the first, whole, stays the reference's
                std::int64_t area = 0;
                for (std::uint8_t c : exactTexturedFace(s, 1, TextureFilter::nearest).covered) area += c;
                Texture level = s.textures[0];
                while (level.columns > 1 && double(level.columns) * level.rows > double(area)) level = halved(level);
                s.textures.push_back(level);
                s.objects[0].texture.texture = 1;
            }
            const Texture& worn = s.textures.back();
            s.description = std::string("Measured: ") + methods[m] + " filtering, " + st.name + " (" +
                            std::to_string(worn.columns) + " x " + std::to_string(worn.rows) +
                            " texels), against 4 x 4 exact samples a pixel of the whole texture, averaged.";
            out.push_back({"filtering", methods[m], st.name, st.name, s});
        }
}

void planShadows(const MeasureOptions& o, std::vector<Plan>& out) {
    if (!o.shadowScene) return;
    if (std::string why = shadowSceneProblem(*o.shadowScene); !why.empty())
        throw std::invalid_argument("the shadows family's scene cannot be measured: " + why);
    Scene base = *o.shadowScene;
    resize(base, 320, 240);
    Scene projected = base;
    projected.shadows.method = ShadowMethod::projected;
    projected.description = "Measured: projected shadows (Topic 4's shadows as texture), against rays cast from each "
                            "visible point to the light.";
    out.push_back({"shadows", "projected", "on the plane", "", projected});
    std::vector<int> resolutions = o.quick ? std::vector<int>{64, 256, 1024} : std::vector<int>{64, 256, 1024, 2048, 4096};
    struct Bias { const char* name; float bias, slope; };
    const Bias biases[] = {{"buffer, no bias", 0, 0}, {"buffer, bias 0.0005 + slope 2", 0.0005f, 2}, {"buffer, bias 0.05 + slope 2", 0.05f, 2}};
    for (const Bias& b : biases)
        for (int n : resolutions) {
            Scene s = base;
            s.shadows.method = ShadowMethod::buffer;
            s.shadows.resolution = n;
            s.shadows.bias = b.bias;
            s.shadows.slopeBias = b.slope;
            s.description = std::string("Measured: the shadow buffer at ") + std::to_string(n) + " x " + std::to_string(n) +
                            ", " + b.name + ", against rays cast from each visible point to the light.";
            out.push_back({"shadows", b.name, std::to_string(n), "", s});
        }
}

MeasurePoint run(const Plan& p, int repeats) {
    MeasurePoint m{p.family, p.method, p.setting, p.group, 0, 0, 0, "", 0, false, p.scene};
    m.ms = medianMs(p.scene, repeats);
    const Scene& s = p.scene;
    if (p.family == "shading") {
        Reference ref = exactSphere(s);
        Image image = render(s);
        ImageError e = imageError(image, ref, s.background);
        m.rmse = e.rmse, m.max = e.max;
        m.failure = "highlight peak lost";
        m.failureCount = peak(ref.image, ref.covered) - peak(image, ref.covered);
    } else if (p.family == "stepping") {
        Reference ref = exactTexturedFace(s, 1, TextureFilter::nearest);
        ImageError e = imageError(render(s), ref, s.background, false);
        m.rmse = e.rmse, m.max = e.max;
        m.failure = "(s, t) RMSE, texels";
        m.failureCount = steppingError(s).rmse;
    } else if (p.family == "filtering") {
        Reference ref = exactTexturedFace(s, 4, TextureFilter::linear, 0);  // the whole texture
        ImageError e = imageError(render(s), ref, s.background, false);
        m.rmse = e.rmse, m.max = e.max;
        m.failure = "pixels off by more than 2";
        m.failureCount = double(e.differing);
    } else {
        ShadowErrors e = shadowErrors(s);
        m.rmse = m.max = 100.0 * e.wrongShare();
        m.failure = s.shadows.method == ShadowMethod::projected ? "missed pixels" : "acne pixels";
        m.failureCount = double(s.shadows.method == ShadowMethod::projected ? e.missed : e.acne);
    }
    return m;
}

}  // namespace

Scene litSphere(int segments, ShadingMode shading, Convention convention, int width, int height) {
    Scene s;  // assets/scenes/lit-sphere.json, in code
    s.width = width, s.height = height;
    s.background = glm::vec3(0.1f, 0.1f, 0.15f);
    s.shading = shading;
    s.convention = convention;
    s.globalAmbient = glm::vec3(convention == Convention::opengl ? 0.2f : 0.0f);
    s.camera.set({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    s.camera.setShape(35, float(width) / float(height), 0.5f, 50);
    Light light;
    light.position = glm::vec4(3, 4, 5, 1);
    light.ambient = glm::vec3(0.1f), light.diffuse = glm::vec3(0.9f), light.specular = glm::vec3(1);
    s.lights.push_back(light);
    Material red;
    red.ambient = {0.3f, 0.05f, 0.05f}, red.diffuse = {0.8f, 0.1f, 0.1f}, red.specular = glm::vec3(0.9f), red.shininess = 40;
    s.materials.push_back(red);
    Object o;
    o.mesh = makeSphere(segments);
    o.material = 1;
    s.objects.push_back(o);
    return s;
}

const std::vector<std::string>& measureFamilies() {
    static const std::vector<std::string> names{"shading", "stepping", "filtering", "shadows"};
    return names;
}

std::string errorUnit(const std::string& family) { return family == "shadows" ? "% of visible pixels" : "0..255"; }

void markPareto(std::vector<MeasurePoint>& points) {
    for (MeasurePoint& p : points) {
        p.pareto = true;
        for (const MeasurePoint& q : points)
            if (&q != &p && q.family == p.family && q.group == p.group && q.ms <= p.ms && q.rmse <= p.rmse && (q.ms < p.ms || q.rmse < p.rmse)) {
                p.pareto = false;
                break;
            }
    }
}

std::vector<Cheapest> cheapestWithin(const std::vector<MeasurePoint>& points, double budget) {
    std::vector<Cheapest> out;
    auto best = [&](const std::string& family, const std::string& group, const std::string& method) {
        Cheapest c{family, group, method, nullptr};
        for (const MeasurePoint& p : points)
            if (p.family == family && p.group == group && (method.empty() || p.method == method) && p.rmse <= budget &&
                (!c.point || p.ms < c.point->ms))
                c.point = &p;
        return c;
    };
    for (const std::string& family : measureFamilies()) {
        std::vector<std::string> groups;
        for (const MeasurePoint& p : points)
            if (p.family == family && std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
        for (const std::string& group : groups) {
            out.push_back(best(family, group, ""));
            std::vector<std::string> methods;
            for (const MeasurePoint& p : points)
                if (p.family == family && p.group == group && std::find(methods.begin(), methods.end(), p.method) == methods.end())
                    methods.push_back(p.method);
            for (const std::string& m : methods) out.push_back(best(family, group, m));
        }
    }
    return out;
}

Image errorMap(const std::string& family, const Scene& scene, const Image& rendered) {
    if (family == "shading") return heatMap(rendered, exactSphere(scene).image);
    if (family == "stepping") return heatMap(rendered, exactTexturedFace(scene, 1, TextureFilter::nearest).image);
    if (family == "filtering") return heatMap(rendered, exactTexturedFace(scene, 4, TextureFilter::linear, 0).image);
    if (family != "shadows") return Image();
    std::vector<std::int8_t> truth = shadowReference(scene), verdicts = shadowVerdicts(scene);
    Image map(scene.width, scene.height);
    for (int y = 0; y < scene.height; ++y)
        for (int x = 0; x < scene.width; ++x) {
            std::size_t i = std::size_t(y) * scene.width + x;  // window order, row 0 at the bottom
            std::uint8_t* p = map.at(x, scene.height - 1 - y);
            glm::u8vec3 c(12, 12, 16);                                // nothing seen
            if (truth[i] >= 0 && verdicts[i] >= 0) {
                if (truth[i] == verdicts[i]) c = truth[i] ? glm::u8vec3(70) : glm::u8vec3(140);  // agree: dark in shadow
                else c = verdicts[i] ? glm::u8vec3(255, 40, 40) : glm::u8vec3(60, 120, 255);       // acne : missed
            }
            p[0] = c.r, p[1] = c.g, p[2] = c.b;
        }
    return map;
}

// Each shadow method is counted against rays to a point light, on a receiving plane, from
// objects that cast; without them every method's error would be zero, and the chart say nothing.
std::string shadowSceneProblem(const Scene& s) {
    int l = s.shadows.light;
    if (l < 0 || l >= int(s.lights.size())) return "it has no light " + std::to_string(l) + " (shadows.light) to cast shadows";
    if (s.lights[std::size_t(l)].position.w == 0) return "its light " + std::to_string(l) + " is directional, and shadows need a point light";
    if (s.shadows.receiver < 0) return "no object receives shadows (give one \"receivesShadows\": true)";
    for (std::size_t i = 0; i < s.objects.size(); ++i)
        if (int(i) != s.shadows.receiver && s.objects[i].castsShadow) return "";
    return "no object casts a shadow";
}

struct MeasurePlan {
    std::vector<Plan> plans;
};

Measurement::Measurement(const MeasureOptions& options) : plan_(std::make_unique<MeasurePlan>()) {
    for (const std::string& f : options.families)
        if (std::find(measureFamilies().begin(), measureFamilies().end(), f) == measureFamilies().end())
            throw std::invalid_argument("unknown family \"" + f + "\" (shading, stepping, filtering or shadows)");
    auto wanted = [&](const char* f) {
        return options.families.empty() || std::find(options.families.begin(), options.families.end(), f) != options.families.end();
    };
    std::vector<Plan>& plans = plan_->plans;
    if (wanted("shading")) planShading(options, plans);
    if (wanted("stepping")) planStepping(options, plans);
    if (wanted("filtering")) planFiltering(options, plans);
    if (wanted("shadows")) planShadows(options, plans);
    repeats_ = options.repeats > 0 ? options.repeats : (options.quick ? 3 : 7);
}

Measurement::~Measurement() = default;

int Measurement::total() const { return int(plan_->plans.size()); }

std::string Measurement::next() const {
    if (finished()) return "";
    const Plan& p = plan_->plans[points_.size()];
    return p.family + " " + p.method + " " + p.setting;
}

void Measurement::step() {
    if (finished()) return;
    points_.push_back(run(plan_->plans[points_.size()], repeats_));
    if (finished()) markPareto(points_);
}

namespace {

// One CSV line's fields: commas apart, "quoted" fields kept whole (as measureCsv quotes).
std::vector<std::string> csvFields(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (char c : line) {
        if (c == '"') quoted = !quoted;
        else if (c == ',' && !quoted) out.emplace_back();
        else out.back() += c;
    }
    if (quoted) throw std::invalid_argument("an unclosed quote");
    return out;
}

double csvNumber(const std::string& text, const char* field) {
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(v) || v < 0 || v > 1e9)
        throw std::invalid_argument(std::string(field) + ": expected a number from 0 to 1e9, got \"" + text + "\"");
    return v;
}

}  // namespace

std::vector<MeasurePoint> measuredPoints(const std::string& csv, const MeasureOptions& options) {
    MeasureOptions full = options;
    full.quick = false;
    std::vector<Plan> plans;
    planShading(full, plans);
    planStepping(full, plans);
    planFiltering(full, plans);
    if (full.shadowScene) planShadows(full, plans);
    std::vector<MeasurePoint> points;
    std::size_t start = 0;
    int line = 0;
    while (start < csv.size()) {
        std::size_t end = csv.find('\n', start);
        if (end == std::string::npos) end = csv.size();
        std::string text = csv.substr(start, end - start);
        start = end + 1;
        if (++line == 1 || text.empty()) continue;  // (the header)
        try {
            std::vector<std::string> f = csvFields(text);
            if (f.size() != 11) throw std::invalid_argument("expected 11 fields, got " + std::to_string(f.size()));
            auto plan = std::find_if(plans.begin(), plans.end(), [&](const Plan& p) {
                return p.family == f[0] && p.method == f[1] && p.setting == f[2];
            });
            if (plan == plans.end()) throw std::invalid_argument("no point " + f[0] + " " + f[1] + ", " + f[2] + " in the plan");
            MeasurePoint m{plan->family, plan->method, plan->setting, plan->group, csvNumber(f[4], "ms"),
                           csvNumber(f[5], "rmse"), csvNumber(f[6], "max"), f[8], csvNumber(f[9], "failure_count"),
                           f[10] == "1", plan->scene};
            points.push_back(std::move(m));
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("line " + std::to_string(line) + ": " + e.what());
        }
    }
    return points;
}

std::vector<MeasurePoint> measure(const MeasureOptions& options) {
    Measurement m(options);
    while (!m.finished()) {
        if (options.cancelled && options.cancelled()) break;
        if (options.progress) options.progress(m.done(), m.total(), m.next());
        m.step();
    }
    if (m.finished() && options.progress) options.progress(m.total(), m.total(), "done");
    if (!m.finished()) markPareto(m.points());
    return std::move(m.points());
}

}  // namespace rs
