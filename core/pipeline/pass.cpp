// core/pipeline/pass.cpp: a scene's passes, and the tiler's settings for each.
#include "core/pipeline/pass.h"

#include <algorithm>

#include "core/shadow/shadow_buffer.h"

namespace rs {

namespace {

// The slots a pass carries from the corners to the pixels (values.h): the color for
// flat and Gouraud shading (and Phong with no lights), the normal and the eye position
// for Phong shading that lights each pixel; (s, t) on textured faces; and the specular
// part beside the color where it is kept apart (Gouraud; Phong splits its own per pixel).
ValueLayout slotsFor(ShadingMode shading, bool lit, bool textured, bool split) {
    bool phong = shading == ShadingMode::phong && lit;
    ValueLayout layout = phong ? ValueLayout{Slot::normal, Slot::eye, Slot::toLight} : ValueLayout{Slot::color};
    if (textured) layout.add(Slot::texcoord);
    if (split && shading == ShadingMode::gouraud) layout.add(Slot::specular);  // flat: the polygon's own
    return layout;
}

// Whether any object of the scene keeps its specular apart.
bool anySplit(const Scene& scene) {
    for (const Object& o : scene.objects)
        if (splitsSpecular(scene, o)) return true;
    return false;
}

// Whether any object of the scene wears a texture (then the pass carries (s, t)).
bool anyTextured(const Scene& scene) {
    for (const Object& o : scene.objects)
        if (o.texture.texture >= 0) return true;
    return false;
}

// The tiler's settings for a scene's objects (screen: its screen polygons) in a view.
TilerSettings tilerSettings(const Scene& scene, const std::vector<Light>& eyeLights, bool screen) {
    TilerSettings s;
    s.ownership = scene.convention;
    s.perspective = scene.interpolation == Interpolation::byConvention
                        ? scene.convention == Convention::opengl
                        : scene.interpolation == Interpolation::perspective;
    s.shading = scene.shading;
    s.depthTest = !screen;
    s.renormalize = scene.renormalize;
    s.lit = !screen && !scene.lights.empty();
    bool textured = !screen && anyTextured(scene);
    s.layout = slotsFor(scene.shading, s.lit, textured, !screen && anySplit(scene));
    s.textures = &scene.textures;
    s.stepping = textureStepping(scene);
    s.correctEvery = scene.correctEvery;
    if (textured && s.stepping != TextureStepping::affine) s.perspective = true;  // hyperbolic needs 1/w
    s.lighting = scene.convention;
    s.materials = &scene.materials;
    s.lightCount = int(std::min<std::size_t>(eyeLights.size(), kMaxLights));
    std::copy_n(eyeLights.begin(), s.lightCount, s.lights.begin());
    s.globalAmbient = scene.globalAmbient;
    return s;
}

}  // namespace

View cameraView(const Scene& scene) {
    return View{scene.camera.viewMatrix(), scene.camera.projectionMatrix(), scene.width, scene.height};
}

std::vector<Light> eyeSpaceLights(const Scene& scene, const View& view) {
    std::vector<Light> lights;
    for (const Light& light : scene.lights) lights.push_back(toEyeSpace(light, view.V));
    return lights;
}

std::vector<Pass> passes(const Scene& scene) {
    std::vector<Pass> list;
    bool projected = scene.shadows.method == ShadowMethod::projected &&
                     std::none_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) { return o.shadowOf >= 0; });
    if (projected) {  // V -> V' first: the faces F' it makes are drawn by the passes after it
        Pass project;
        project.kind = PassKind::project;
        project.objects = project.screenPolygons = false;
        list.push_back(project);
    }
    bool buffered = usesShadowBuffer(scene);
    // (The light's camera only where a shadow buffer needs it: a scene with no shadows is
    // not refused for a light whose camera could not be built.)
    Camera light = buffered ? lightCamera(scene) : Camera{};
    if (buffered) {
        // The light pass: the shadow buffer loaded, testing only pseudodepth (no color).
        Pass load;
        int n = scene.shadows.resolution;
        load.view = View{light.viewMatrix(), light.projectionMatrix(), n, n};
        load.role = Role::shadowBuffer;
        load.target = targetOf(load.role);
        load.screenPolygons = false;
        TilerSettings& s = load.objectSettings;
        s.ownership = scene.convention;
        s.perspective = true;
        s.shading = ShadingMode::flat;
        s.layout = ValueLayout{};
        s.writeColor = false;
        s.depthSlopeOffset = scene.shadows.slopeBias;
        s.openglDepth = true;
        s.materials = &scene.materials;
        list.push_back(load);
    }
    // The eye pass: the scene through its camera, into the image.
    Pass eye;
    eye.view = cameraView(scene);
    eye.role = Role::image;
    eye.target = targetOf(eye.role);
    eye.eyeLights = eyeSpaceLights(scene, eye.view);
    eye.objectSettings = tilerSettings(scene, eye.eyeLights, false);
    eye.screenSettings = tilerSettings(scene, eye.eyeLights, true);
    // Its pixel records keep what the fragment step knew where a pixel's color is more than
    // the lerped or flat color: lit Phong, a texture, the specular kept apart, a shadow test.
    // (Each part only where it says something: the pixel's values always, m as shaded for lit
    // Phong, what the color was made of wherever it is more than the flat or lerped color,
    // the shadow test.)
    const ValueLayout& slots = eye.objectSettings.layout;
    bool phongLit = eye.objectSettings.shading == ShadingMode::phong && eye.objectSettings.lit;
    eye.pixelSides = std::uint8_t((phongLit ? kFragmentShading : 0) |
                                  (phongLit || slots.has(Slot::texcoord) || anySplit(scene) || buffered ? kFragmentColor : 0) |
                                  (buffered ? kFragmentShadow : 0));
    eye.objectSettings.fragmentParts = eye.screenSettings.fragmentParts = eye.pixelSides;
    if (buffered) {  // each pixel tested against the buffer: P's light clip coordinates carried
        TilerSettings& s = eye.objectSettings;
        eye.shadowTest = true;
        eye.lightViewProjection = light.projectionMatrix() * light.viewMatrix();
        s.shadowTarget = targetOf(Role::shadowBuffer);
        s.shadowBias = scene.shadows.bias;
        s.lightClipToWorld = glm::inverse(glm::dmat4(light.projectionMatrix()) * glm::dmat4(light.viewMatrix()));
        s.layout.add(Slot::lightClip);
        if (s.shading == ShadingMode::gouraud && s.lit) s.layout.add(Slot::ambient);
    }
    // Its fragment records keep every slot its objects carry (a screen polygon's fewer).
    eye.objectSettings.recordLayout = eye.screenSettings.recordLayout = eye.objectSettings.layout;
    list.push_back(eye);
    return list;
}

std::vector<Framebuffer> clearedTargets(const Scene& scene) {
    // In targetOf's order: the image, then (with a shadow buffer) d[i][j].
    static_assert(targetOf(Role::image) == 0 && targetOf(Role::shadowBuffer) == 1);
    std::vector<Framebuffer> targets;
    targets.emplace_back(scene.width, scene.height, scene.background);
    if (usesShadowBuffer(scene))  // every element starts at 1.0, the largest pseudodepth
        targets.push_back(Framebuffer::depthOnly(scene.shadows.resolution, scene.shadows.resolution));
    return targets;
}

}  // namespace rs
