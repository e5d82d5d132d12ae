// core/shadow/projected.cpp: V' = S + (V - S) t for every caster's face, and the faces F'.
#include "core/shadow/projected.h"

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

// A face's corners in world coordinates.
std::vector<glm::vec3> worldCorners(const Scene& scene, const Object& object, const std::vector<int>& face) {
    glm::mat4 model = modelMatrix(scene, object);
    std::vector<glm::vec3> out;
    for (int i : face) out.push_back(glm::vec3(model * glm::vec4(object.mesh.positions[std::size_t(i)], 1.0f)));
    return out;
}

// Newell's normal of a polygon: its direction is the facing (counter-clockwise seen from
// the front), its length twice the area.
glm::dvec3 newell(const std::vector<glm::vec3>& p) {
    glm::dvec3 n(0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        glm::dvec3 a(p[i]), b(p[(i + 1) % p.size()]);
        n += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    return n;
}

// One corner kept by cutting: where it came from (the face's corner, or -1), and where it is.
struct Kept {
    glm::vec3 V;
    int corner;
};

// The part of a polygon where height(V) >= low (keepAbove) or <= high: Sutherland-Hodgman
// against one plane of constant height.
std::vector<Kept> cut(const std::vector<Kept>& in, const ShadowPlane& plane, float level, bool keepAbove) {
    std::vector<Kept> out;
    auto inside = [&](glm::vec3 v) {
        float h = glm::dot(plane.n, v - plane.A);
        return keepAbove ? h >= level : h <= level;
    };
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Kept& a = in[i];
        const Kept& b = in[(i + 1) % in.size()];
        bool ina = inside(a.V), inb = inside(b.V);
        if (ina) out.push_back(a);
        if (ina != inb) {
            float ha = glm::dot(plane.n, a.V - plane.A), hb = glm::dot(plane.n, b.V - plane.A);
            float f = (level - ha) / (hb - ha);
            out.push_back(Kept{a.V + (b.V - a.V) * f, -1});
        }
    }
    return out;
}

// The receiving face as the notes draw on it: the outline of the receiver's corners that lie
// in its plane (the convex hull, counter-clockwise about n), in the plane's own 2-D basis.
struct Outline {
    glm::dvec3 origin{0}, e1{1, 0, 0}, e2{0, 0, 1};
    std::vector<glm::dvec2> hull;
    glm::dvec2 at(glm::vec3 p) const { return {glm::dot(glm::dvec3(p) - origin, e1), glm::dot(glm::dvec3(p) - origin, e2)}; }
};

// (F' lies on the plane lifted by the offset. The outline is moved up to that plane along
// the rays from the eye, so that on screen the cut edge falls on the face's own edge, not
// past it where the lifted plane is seen beyond the face's far side.)
Outline receiverOutline(const Scene& scene, const ShadowPlane& plane, float offset) {
    Outline out;
    glm::dvec3 n(plane.n);
    out.origin = glm::dvec3(plane.A);
    glm::dvec3 any = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    out.e1 = glm::normalize(glm::cross(n, any));
    out.e2 = glm::cross(n, out.e1);  // (e1, e2, n) right-handed: counter-clockwise seen from n
    const Object& receiver = scene.objects[std::size_t(scene.shadows.receiver)];
    std::vector<glm::dvec2> points;
    double size = 0;
    std::vector<glm::vec3> all;
    for (const std::vector<int>& face : receiver.mesh.faces)
        for (glm::vec3 p : worldCorners(scene, receiver, face)) all.push_back(p), size = std::max(size, glm::length(glm::dvec3(p) - out.origin));
    glm::dvec3 eye(scene.camera.eye());
    double eyeHeight = glm::dot(eye - out.origin, n);
    for (glm::vec3 p : all) {
        if (std::abs(glm::dot(glm::dvec3(p) - out.origin, n)) > 1e-5 * std::max(size, 1.0)) continue;
        glm::dvec3 q(p);
        double along = glm::dot(q - eye, n);
        if (std::abs(along) > 1e-12 && eyeHeight > double(offset)) q = eye + (q - eye) * ((double(offset) - eyeHeight) / along);
        points.push_back(glm::dvec2(glm::dot(q - out.origin, out.e1), glm::dot(q - out.origin, out.e2)));
    }
    // Andrew's monotone chain.
    std::sort(points.begin(), points.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    auto cross = [](glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
    std::vector<glm::dvec2> h(2 * points.size() + 1);
    std::size_t k = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], points[i]) <= 0) --k;
        h[k++] = points[i];
    }
    for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(h[k - 2], h[k - 1], points[i]) <= 0) --k;
        h[k++] = points[i];
    }
    h.resize(k > 1 ? k - 1 : 0);
    out.hull = h;
    return out;
}

// F' clipped to the receiving face (Sutherland-Hodgman against each edge of the outline):
// corners inside are kept exactly as they were, corners made where F' leaves the face are
// on the lifted plane.
std::vector<glm::vec3> clipToOutline(const std::vector<glm::vec3>& polygon, const Outline& outline, glm::vec3 lifted, bool& cut) {
    cut = false;
    if (outline.hull.size() < 3) return polygon;
    std::vector<glm::vec3> in = polygon, next;
    for (std::size_t e = 0; e < outline.hull.size() && !in.empty(); ++e) {
        glm::dvec2 a = outline.hull[e], b = outline.hull[(e + 1) % outline.hull.size()];
        auto side = [&](glm::vec3 p) { glm::dvec2 q = outline.at(p); return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x); };
        next.clear();
        for (std::size_t i = 0; i < in.size(); ++i) {
            glm::vec3 p = in[i], q = in[(i + 1) % in.size()];
            double sp = side(p), sq = side(q);
            if (sp >= 0) next.push_back(p);
            else cut = true;
            if ((sp >= 0) != (sq >= 0)) {
                double t = sp / (sp - sq);
                glm::dvec2 m = outline.at(p) + (outline.at(q) - outline.at(p)) * t;
                glm::dvec3 back = glm::dvec3(lifted) + outline.e1 * (m.x - glm::dot(glm::dvec3(lifted) - outline.origin, outline.e1)) +
                                  outline.e2 * (m.y - glm::dot(glm::dvec3(lifted) - outline.origin, outline.e2));
                next.push_back(glm::vec3(back));
            }
        }
        std::swap(in, next);
    }
    return in;
}

}  // namespace

ShadowPlane receiverPlane(const Scene& scene) {
    ShadowPlane plane;
    int r = scene.shadows.receiver;
    if (r < 0 || r >= int(scene.objects.size())) return plane;
    const Object& receiver = scene.objects[std::size_t(r)];
    for (const std::vector<int>& face : receiver.mesh.faces) {
        std::vector<glm::vec3> p = worldCorners(scene, receiver, face);
        glm::dvec3 n = newell(p);
        if (glm::length(n) > 1e-12) {
            plane.A = p[0];
            plane.n = glm::vec3(glm::normalize(n));
            plane.valid = true;
            return plane;
        }
    }
    return plane;
}

ProjectionRecord projectVertex(glm::vec3 V, glm::vec3 S, const ShadowPlane& plane, float offset) {
    ProjectionRecord r;
    r.V = V;
    r.S = S;
    r.A = plane.A + plane.n * offset;  // the plane F' is drawn on: lifted by the offset
    r.n = plane.n;
    r.numerator = glm::dot(plane.n, r.A - S);
    r.denominator = glm::dot(plane.n, V - S);
    // Heights above the plane itself: under it (< 0) casts nothing, above the light no hit.
    float lightHeight = glm::dot(plane.n, S - plane.A), height = glm::dot(plane.n, V - plane.A);
    if (std::abs(r.denominator) <= 1e-6f * std::max(1.0f, std::abs(lightHeight))) {
        r.outcome = ProjectionOutcome::level;
        return r;
    }
    r.t = r.numerator / r.denominator;
    if (height > lightHeight) r.outcome = ProjectionOutcome::beyond;  // t < 0: behind the light
    else if (height < 0) r.outcome = ProjectionOutcome::below;        // 0 < t < 1
    else r.Vp = S + (V - S) * r.t;
    return r;
}

Projection projectShadows(const Scene& scene) {
    Projection out;
    const ShadowSettings& settings = scene.shadows;
    if (settings.method != ShadowMethod::projected) return out;
    ShadowPlane plane = receiverPlane(scene);
    if (!plane.valid || settings.light < 0 || settings.light >= int(scene.lights.size())) return out;
    glm::vec4 light = scene.lights[std::size_t(settings.light)].position;
    if (light.w == 0) return out;  // (the scene reader refuses a directional light here)
    glm::vec3 S = glm::vec3(light) / light.w;
    float lightHeight = glm::dot(plane.n, S - plane.A);
    // Cut just below the light: a corner there projects far, but finitely, and forwards.
    float top = lightHeight - std::max(1e-3f * lightHeight, 1e-4f);
    int receiverMaterial = scene.objects[std::size_t(settings.receiver)].material;
    Outline outline = receiverOutline(scene, plane, settings.offset);
    glm::vec3 lifted = plane.A + plane.n * settings.offset;  // F' lies on the plane lifted so (glref's too)

    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const Object& caster = scene.objects[o];
        if (!caster.castsShadow || int(o) == settings.receiver || caster.shadowOf >= 0) continue;
        Object shadow;
        shadow.shadowOf = int(o);
        shadow.castsShadow = false;
        shadow.material = receiverMaterial;
        int shadowIndex = int(scene.objects.size() + out.shadows.size());
        for (std::size_t f = 0; f < caster.mesh.faces.size(); ++f) {
            std::vector<glm::vec3> corners = worldCorners(scene, caster, caster.mesh.faces[f]);
            std::vector<Kept> kept;
            for (std::size_t i = 0; i < corners.size(); ++i) {
                ProjectionRecord r = projectVertex(corners[i], S, plane, settings.offset);
                r.object = int(o);
                r.faceIndex = int(f);
                r.corner = int(i);
                out.steps.push_back(r);
                kept.push_back(Kept{corners[i], int(i)});
            }
            ProjectionRecord face;
            face.face = true;
            face.object = int(o);
            face.faceIndex = int(f);
            face.S = S;
            face.A = lifted;
            face.n = plane.n;
            face.numerator = glm::dot(plane.n, lifted - S);
            if (lightHeight <= 0) {  // the light on or under the plane: no shadow on its front
                face.lightBelow = true;
                out.steps.push_back(face);
                continue;
            }
            // Only the part between the plane and the light's height casts onto the plane.
            kept = cut(cut(kept, plane, 0.0f, true), plane, top, false);
            std::vector<glm::vec3> projected;
            for (const Kept& k : kept) {
                if (k.corner >= 0) {  // the face's own corner: its record above has V'
                    const ProjectionRecord& r = out.steps[out.steps.size() - corners.size() + std::size_t(k.corner)];
                    projected.push_back(r.outcome == ProjectionOutcome::hit ? r.Vp
                                                                            : projectVertex(k.V, S, plane, settings.offset).Vp);
                    continue;
                }
                // A corner made by the cut, at the plane or just below the light: its ray
                // hits the plane (n.(V - S) < 0 there), so V' follows from the formula.
                ProjectionRecord r = projectVertex(k.V, S, plane, settings.offset);
                r.object = int(o);
                r.faceIndex = int(f);
                r.outcome = ProjectionOutcome::made;
                r.t = r.numerator / r.denominator;
                r.Vp = S + (k.V - S) * r.t;
                out.steps.push_back(r);
                projected.push_back(r.Vp);
            }
            // The notes draw the shadow on the face that receives it: F' is cut to that face.
            face.beforeClip = int(projected.size());
            projected = clipToOutline(projected, outline, lifted, face.clippedToReceiver);
            face.corners = int(projected.size());
            double extent = 0;
            for (glm::vec3 p : projected) extent = std::max(extent, double(glm::length(p - projected[0])));
            face.degenerate = projected.size() < 3 || glm::length(newell(projected)) <= 1e-6 * extent * extent;
            if (!face.degenerate) {
                face.shadowObject = shadowIndex;
                face.shadowFace = int(shadow.mesh.faces.size());
                std::vector<int> indices;
                for (glm::vec3 p : projected) {
                    indices.push_back(int(shadow.mesh.positions.size()));
                    shadow.mesh.positions.push_back(p);
                    shadow.mesh.normals.push_back(plane.n);
                    shadow.mesh.colors.push_back(glm::vec3(1));
                }
                shadow.mesh.faces.push_back(indices);
            }
            out.steps.push_back(face);
        }
        if (!shadow.mesh.faces.empty()) out.shadows.push_back(std::move(shadow));
    }
    return out;
}

Scene withShadows(const Scene& scene, std::vector<ProjectionRecord>* steps) {
    for (const Object& o : scene.objects)
        if (o.shadowOf >= 0) return scene;  // already with its shadows
    Projection p = projectShadows(scene);
    if (steps) *steps = std::move(p.steps);
    Scene drawn = scene;
    for (Object& o : p.shadows) drawn.objects.push_back(std::move(o));
    return drawn;
}

std::vector<int> drawingOrder(const Scene& scene) {
    std::vector<int> order;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (scene.objects[i].shadowOf >= 0) continue;
        order.push_back(int(i));
        if (int(i) == scene.shadows.receiver)
            for (std::size_t k = 0; k < scene.objects.size(); ++k)
                if (scene.objects[k].shadowOf >= 0) order.push_back(int(k));
    }
    return order;
}

}  // namespace rs
