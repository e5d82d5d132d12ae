// Projected shadows against real OpenGL: glref draws each caster again through the classic
// shadow matrix onto the same lifted plane, under ambient light only, after the floor.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "app/glref/glref.h"
#include "core/io/scene_json.h"
#include "core/pipeline/explain.h"
#include "tests/oracle.h"

namespace rs {
namespace {

TEST(ShadowOracle, TheNotesBoxOnTheFloorMatchesOpenGL) {
    Scene s = loadScene(kScenes + "shadow-box.json");
    for (ShadingMode shading : {ShadingMode::gouraud, ShadingMode::flat}) {
        s.shading = shading;
        expectAgrees(s, shading == ShadingMode::flat ? "shadow box, flat" : "shadow box, Gouraud", 0.999, 1, 0.001);
    }
    // The light moved: the same agreement, and the shadow really moved (the images differ).
    Scene moved = loadScene(kScenes + "shadow-box.json");
    moved.lights[0].position = glm::vec4(-1.5f, 3, 2, 1);
    expectAgrees(moved, "shadow box, light moved", 0.999, 1, 0.001);
    EXPECT_GT(differ(render(s), render(moved), 0).differing, 1000);
}

// OpenGL decides for itself where a projected shadow falls (glref: the stencil buffer keeps
// it on the receiver's pixels, a clip plane drops what is under the plane, clipping at
// w < 0 what is above the light), and core agrees: the box with the light below its top
// corners, level with them, under the plane, and the box sunk through the plane. In both
// pictures not one pixel off the floor is darkened (the white background stays white
// where the floor does not cover it), and at least 99.9% of pixels are identical.
TEST(ShadowOracle, ShadowsWhereMethodsFailMatchOpenGLsStencilAndClipPlane) {
    struct Case { const char* name; glm::vec4 light; float sink; };
    const Case cases[] = {{"light below the top corners", {0.6f, 0.8f, 0.4f, 1}, 0},
                          {"light level with the top corners", {0.6f, 1.0f, 0.4f, 1}, 0},
                          {"light under the plane", {2, -1, 1, 1}, 0},
                          {"box through the plane", {2, 4, 1, 1}, 0.3f}};
    for (const Case& c : cases) {
        Scene s = loadScene(kScenes + "shadow-box.json");
        s.lights[0].position = c.light;
        s.objects[1].transform = glm::translate(glm::mat4(1.0f), glm::vec3(0, -c.sink, 0)) * s.objects[1].transform;
        expectAgrees(s, std::string("shadow box, ") + c.name, 0.999, 255, 1.0);
        // Off the floor, shadows change nothing: each picture against its own without shadows.
        Scene without = s;
        without.shadows.method = ShadowMethod::none;
        Scene floor = without;
        floor.objects.resize(1);
        floor.lights.clear();
        floor.objects[0].mesh.colors.assign(floor.objects[0].mesh.positions.size(), glm::vec3(0));  // black on white
        Image coverage = render(floor);
        Image core = render(s), coreWithout = render(without), opengl = gl().render(s), openglWithout = gl().render(without);
        long long off = 0, onFloor = 0;
        for (int y = 0; y < s.height; ++y)
            for (int x = 0; x < s.width; ++x) {
                bool floorPixel = coverage.at(x, y)[0] == 0;
                for (auto [with, plain] : {std::pair{&core, &coreWithout}, std::pair{&opengl, &openglWithout}}) {
                    bool changed = !std::equal(with->at(x, y), with->at(x, y) + 3, plain->at(x, y));
                    (floorPixel ? onFloor : off) += changed;
                }
            }
        std::printf("  %s: %lld pixels changed by shadows off the floor, %lld on it (both pictures)\n", c.name, off, onFloor);
        EXPECT_EQ(off, 0) << c.name;
    }
}

// Loading: OpenGL loads the same buffer through a framebuffer object with a depth
// renderbuffer, from the same light camera, with the same glPolygonOffset. Core's light
// pass sets each triangle's depth up as llvmpipe does (depth_plane.h: float planes, fused
// multiply-adds, the offset per pixel), from corners rounded as Mesa rounds them, so the
// two agree to within one 24-bit unit on at least 99.9% of the loaded elements (issue 27's
// aim), at slope bias 0 and 2; the rest lie on silhouettes, where the two cover an edge
// element differently and the depths behind it differ by the gap.
TEST(ShadowOracle, LoadingTheBufferMatchesOpenGLsFramebufferObject) {
    Scene s = loadScene(kScenes + "shadow-buffer.json");
    s.shadows.resolution = 512;
    for (float slope : {0.0f, 2.0f}) {
        s.shadows.slopeBias = slope;
        Framebuffer core = loadedShadowBuffer(s);
        gl().render(s);  // (makes the oracle's context current)
        std::vector<std::uint32_t> opengl = glref::loadShadowBuffer(s);
        ASSERT_EQ(core.depth.size(), opengl.size());
        // Counted over the elements either loaded only: the empty ones (about two thirds of
        // the buffer, 1.0 in both) would flatter the figures.
        std::int64_t equal = 0, loaded = 0, worst = 0, within = 0, within3 = 0;
        for (std::size_t i = 0; i < opengl.size(); ++i) {
            if (core.depth[i] == kDepthFar && opengl[i] == kDepthFar) continue;
            std::int64_t d = std::abs(std::int64_t(core.depth[i]) - std::int64_t(opengl[i]));
            ++loaded;
            equal += d == 0;
            within += d <= 1;
            within3 += d <= 3;
            if (core.depth[i] != kDepthFar && opengl[i] != kDepthFar) worst = std::max(worst, d);
        }
        double n = double(std::max<std::int64_t>(loaded, 1));
        std::printf("loading, slope %.0f, over the %lld loaded elements: %.2f%% equal, %.2f%% within 1 unit, %.2f%% within 3; "
                    "largest difference where both loaded %lld\n",
                    double(slope), (long long)loaded, 100 * equal / n, 100 * within / n, 100 * within3 / n, (long long)worst);
        EXPECT_GT(loaded, 10000);
        EXPECT_GE(within / n, 0.999) << "slope " << slope;
        EXPECT_GE(equal / n, 0.95) << "slope " << slope;
        EXPECT_GE(within3 / n, 0.9999) << "slope " << slope;
    }
}

// Using it: OpenGL's own shadow mapping (the depth texture compared with r, eye linear
// texture generation, ambient light then full light where the test passes) against core's
// test at each pixel: the images agree but for a few pixels at shadow edges.
TEST(ShadowOracle, UsingTheBufferMatchesOpenGLsShadowMapping) {
    Scene s = loadScene(kScenes + "shadow-buffer.json");
    for (ShadingMode shading : {ShadingMode::gouraud, ShadingMode::flat}) {
        s.shading = shading;
        expectAgrees(s, shading == ShadingMode::flat ? "shadow buffer, flat" : "shadow buffer, Gouraud", 0.995, 1, 0.001);
    }
    Scene coarse = loadScene(kScenes + "shadow-buffer.json");
    coarse.shadows.resolution = 256;
    coarse.shadows.bias = 0.002f;
    expectAgrees(coarse, "shadow buffer 256, bias 0.002", 0.995, 1, 0.002);
    // Where the two disagree on lit or shadowed (a pixel more than rounding apart), core's
    // test is on a shadow edge: some element next to P's gives the other verdict.
    Image mine = render(coarse), theirs = gl().render(coarse);
    Framebuffer buffer = loadedShadowBuffer(coarse);
    int disagreements = 0;
    for (int y = 0; y < coarse.height; ++y)
        for (int x = 0; x < coarse.width; ++x) {
            const std::uint8_t *a = mine.at(x, y), *b = theirs.at(x, y);
            int worst = std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
            if (worst <= 1) continue;
            ++disagreements;
            Explanation e = explain(coarse, x, y);
            ASSERT_GE(e.winner, 0) << x << ", " << y;
            const ShadowLookup& look = e.fragments[std::size_t(e.winner)].shadow;
            ASSERT_TRUE(look.inside) << x << ", " << y;
            bool edge = false;
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    int i = std::clamp(look.i + di, 0, buffer.width() - 1), j = std::clamp(look.j + dj, 0, buffer.height() - 1);
                    bool shadowed = buffer.depthAt(i, j) / double(kDepthFar) < look.D - look.bias;
                    edge = edge || shadowed != look.shadowed;
                }
            EXPECT_TRUE(edge) << "pixel " << x << ", " << y << " disagrees with OpenGL away from any shadow edge";
        }
    std::printf("shadow buffer 256: %d pixels disagree on the verdict, each within one element of a shadow edge\n",
                disagreements);
}

// A framebuffer object with nothing attached breaks the rule that one image at least be
// attached: glref refuses it with a message naming the rule.
TEST(ShadowOracle, AnIncompleteFramebufferObjectIsRefusedByName) {
    gl().render(loadScene(kScenes + "shadow-buffer.json"));
    GLuint fbo = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    try {
        glref::requireComplete("an empty framebuffer object");
        ADD_FAILURE() << "an incomplete framebuffer object was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("missing attachment"), std::string::npos) << e.what();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
}

}  // namespace
}  // namespace rs
