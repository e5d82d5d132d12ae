// A recording's runs of pixels, eight at a time (raster/span_recorded.h), against the
// notes' loop one pixel at a time, which they must equal byte for byte: every pixel record
// (where, what the pixel held and holds, the flags, the depths) and every fragment record
// (the values, the shaded color, the specular part, the texture read and the texel). The
// Recorder takes runs; stream() reports the same run one pixel at a time (its sink takes
// none), so the two are the two loops on the same scene. Every example scene, flat and
// Gouraud, both conventions, the stepping and the specular modes and the wraps, and a scene
// whose runs end at checkpoints partway along a scan line.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <vector>
#include <string>

#include "core/io/scene_json.h"
#include "core/pipeline/pipeline.h"
#include "core/raster/span_kernel.h"
#include "core/trace/stream.h"
#include "tests/same_bits.h"

namespace rs {
namespace {

const std::string kScenes = std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/";

bool samePixel(const PixelRecord& a, const PixelRecord& b) {
    return a.x == b.x && a.y == b.y && a.oldColor == b.oldColor && a.newColor == b.newColor && a.flags == b.flags &&
           a.depth24 == b.depth24 && a.oldDepth24 == b.oldDepth24;
}

bool sameFragment(const FragmentRecord& a, const FragmentRecord& b) {
    if (!(a.layout == b.layout)) return false;
    for (int i = 0; i < a.layout.count; ++i)
        if (!sameBits(a.values.a[std::size_t(i)], b.values.a[std::size_t(i)])) return false;
    return sameBits(a.m, b.m) && sameBits(a.shaded, b.shaded) && sameBits(a.specular, b.specular) &&
           sameBits(a.texture, b.texture) && a.texel == b.texel && a.shadow == b.shadow && a.i == b.i && a.j == b.j &&
           sameBits(a.lightWorld, b.lightWorld) && sameBits(a.D, b.D) && sameBits(a.d, b.d);
}

// Every pixel record and fragment record of the recording against the pixel-at-a-time
// run's; the first that differs is named. Returns the pixel records compared.
std::int64_t expectSameRecords(const Scene& scene, const std::string& what) {
    Timeline t = record(scene);
    const auto pixels = t.pixels();
    std::int64_t i = 0, differing = 0;
    stream(scene, [&](const StreamStep& s) {
        if (s.kind != StepKind::pixel) return true;
        if (i >= std::int64_t(pixels.size())) {
            ++i;
            return true;
        }
        const PixelRecord& run = pixels[std::size_t(i)];
        std::optional<FragmentRecord> side = t.side(i);
        bool same = samePixel(*s.pixel, run) && side.has_value() == (s.side != nullptr) &&
                    (!s.side || sameFragment(*s.side, *side));
        if (!same && differing++ == 0)
            ADD_FAILURE() << what << ": pixel record " << i << " at (" << s.pixel->x << ", " << s.pixel->y
                          << ") differs from the one-pixel loop's (recorded at (" << run.x << ", " << run.y << "))";
        ++i;
        return true;
    });
    EXPECT_EQ(i, std::int64_t(pixels.size())) << what << ": as many pixel records";
    EXPECT_EQ(differing, 0) << what;
    return i;
}

TEST(RecordedRuns, AreTheOnePixelLoopsRecordsOnEveryExample) {
    if (!hasEightAtATime()) GTEST_SKIP() << "this processor has no AVX2: the recording takes the one-pixel loop";
    const char* names[] = {"topic6-triangle", "tiler-quad", "shared-edge", "lit-sphere", "cube-directional",
                           "teapot", "textured-cube", "topic3-textures", "textured-cube-modulate", "stepping-tilted"};
    for (const char* name : names)
        for (ShadingMode shading : {ShadingMode::flat, ShadingMode::gouraud})
            for (Convention convention : {Convention::opengl, Convention::textbook}) {
                Scene scene = loadScene(kScenes + name + ".json");
                scene.shading = shading;
                scene.convention = convention;
                std::string what = std::string(name) + (shading == ShadingMode::flat ? ", flat" : ", Gouraud") +
                                   (convention == Convention::opengl ? ", opengl" : ", textbook");
                EXPECT_GT(expectSameRecords(scene, what), 0) << what;
            }
}

// The textured faces' ways: (s, t) stepped hyperbolic and affine (and corrected, which
// the one-pixel loop keeps), the specular part kept apart or not, repeat and clamp, decal
// and modulate.
TEST(RecordedRuns, AreTheOnePixelLoopsRecordsForEveryWayOfTexturing) {
    if (!hasEightAtATime()) GTEST_SKIP() << "this processor has no AVX2";
    for (const char* name : {"textured-cube", "textured-cube-modulate", "topic3-textures"})
        for (TextureStepping stepping : {TextureStepping::hyperbolic, TextureStepping::affine, TextureStepping::corrected})
            for (SpecularColor specular : {SpecularColor::single, SpecularColor::separate})
                for (TextureWrap wrap : {TextureWrap::repeat, TextureWrap::clamp})
                    for (TextureMode mode : {TextureMode::decal, TextureMode::modulate}) {
                        Scene scene = loadScene(kScenes + name + ".json");
                        scene.stepping = stepping, scene.steppingGiven = true;
                        scene.specular = specular, scene.specularGiven = true;
                        for (Object& o : scene.objects)
                            if (o.texture.texture >= 0) o.texture.wrap = wrap, o.texture.mode = mode;
                        std::string what = std::string(name) + ", stepping " + std::to_string(int(stepping)) +
                                           ", specular " + std::to_string(int(specular)) + ", wrap " +
                                           std::to_string(int(wrap)) + ", mode " + std::to_string(int(mode));
                        expectSameRecords(scene, what);
                    }
}

// A scene of many full-image quads at 64 x 64: a checkpoint every 4,096 pixel records,
// each partway along a scan line once the quads are offset, so runs end there: every one
// is taken, and the frame at every step near a checkpoint, rebuilt from the checkpoints,
// is the frame the records themselves draw, one after the other from the cleared image.
TEST(RecordedRuns, EndAtCheckpoints) {
    Scene scene;
    scene.width = scene.height = 64;
    for (int i = 0; i < 12; ++i) {
        float o = float(i) * 1.37f;
        scene.screenPolygons.push_back(
            {{{-1 + o, -3 + o}, {70 - o, -1}, {67, 66 - o}, {-2, 65}},
             {glm::vec3(i / 12.0f), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0.5f), glm::vec3(0.2f, 0.4f, 1)}});
    }
    expectSameRecords(scene, "overlapping quads");
    Timeline t = record(scene);
    Framebuffer drawn(scene.width, scene.height, scene.background);
    const auto pixels = t.pixels();
    ASSERT_GT(pixels.size(), 3u * 4096u);
    // One checkpoint every 4,096 records (a run that passed one would skip it), and the cleared frame.
    EXPECT_EQ(t.checkpointCount(), 1 + pixels.size() / 4096);
    std::int64_t checked = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const PixelRecord& p = pixels[i];
        std::uint8_t* to = drawn.pixel(p.x, p.y);
        to[0] = p.newColor[0], to[1] = p.newColor[1], to[2] = p.newColor[2];
        const std::size_t n = i + 1;
        if (n % 4096 > 2 && n % 4096 < 4094) continue;  // around each checkpoint only
        Framebuffer frame = t.frameAt(t.stepOfPixel(std::int64_t(i)));
        ASSERT_EQ(frame.color.rgb, drawn.color.rgb) << "the frame after pixel record " << i;
        ++checked;
    }
    EXPECT_GT(checked, 12);
}

// The texels read eight at once (eight_texels.h, texelWords: four bytes gathered at each
// texel's first) where a texture's last texel has no byte after it: the cube's textures
// made 1 x 1 (every read is the last texel) and 2 x 2 (a quarter of them), decal, each wrap.
// Known answers: every pixel the cube covers is one of the texels' bytes, on the fast path
// and in the recording's last frame alike (the background is white, which no texel is),
// and the recorded runs are the one-pixel loop's, byte for byte.
TEST(RecordedRuns, ReadTheLastTexelOfATexture) {
    const std::vector<glm::u8vec3> texels = {{10, 200, 30}, {250, 5, 5}, {5, 5, 250}, {200, 200, 0}};
    for (int size : {1, 2})
        for (TextureWrap wrap : {TextureWrap::repeat, TextureWrap::clamp}) {
            Scene scene = loadScene(kScenes + "textured-cube.json");
            for (Texture& t : scene.textures)
                t = Texture{t.name, size, size, std::vector<glm::u8vec3>(texels.begin(), texels.begin() + size * size)};
            for (Object& o : scene.objects)
                if (o.texture.texture >= 0) o.texture.wrap = wrap, o.texture.mode = TextureMode::decal;
            const std::string what = std::to_string(size) + " x " + std::to_string(size) + ", wrap " +
                                     std::to_string(int(wrap));
            const Image fast = render(scene, 1);
            Timeline t = record(scene);
            const Framebuffer recorded = t.frameAt(t.stepCount() - 1);
            ASSERT_EQ(fast.rgb, recorded.color.rgb) << what << ": the fast path and the recording";
            std::int64_t covered = 0, other = 0;
            std::vector<int> seen(texels.size(), 0);
            for (std::size_t i = 0; i + 2 < fast.rgb.size(); i += 3) {
                const glm::u8vec3 c(fast.rgb[i], fast.rgb[i + 1], fast.rgb[i + 2]);
                if (c == glm::u8vec3(255)) continue;
                ++covered;
                const auto at = std::find(texels.begin(), texels.begin() + size * size, c);
                if (at == texels.begin() + size * size) ++other;
                else ++seen[std::size_t(at - texels.begin())];
            }
            EXPECT_GT(covered, 50000) << what;
            EXPECT_EQ(other, 0) << what << ": pixels of no texel's color";
            for (int i = 0; i < size * size; ++i) EXPECT_GT(seen[std::size_t(i)], 0) << what << ": texel " << i;
            if (hasEightAtATime()) expectSameRecords(scene, what);
        }
}

}  // namespace
}  // namespace rs
