// Where methods fail (docs/failures.md): for each classic failure, its scene in
// assets/scenes/failures/, the number that shows it under the failing setting, and the
// same number under the fix. Each prints both; with RASTERSTEP_FAILURE_PICTURES=DIR set
// it also writes DIR/NAME-fail.png and DIR/NAME-fixed.png, the pictures the page shows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "core/camera/camera.h"
#include "core/io/image_io.h"
#include "core/io/scene_json.h"
#include "core/measure/exact.h"
#include "core/pipeline/pipeline.h"
#include "core/shadow/projected.h"
#include "core/measure/shadow_reference.h"
#include "core/measure/stepping_error.h"
#include "core/trace/fill_counts.h"

namespace rs {
namespace {

Scene failure(const std::string& name) {
    return loadScene(std::string(RASTERSTEP_SOURCE_DIR) + "/assets/scenes/failures/" + name + ".json");
}

void picture(const std::string& name, const Image& image) {
    if (const char* dir = std::getenv("RASTERSTEP_FAILURE_PICTURES")) writePng(std::string(dir) + "/" + name + ".png", image);
}

double mean(const std::uint8_t* p) { return (p[0] + p[1] + p[2]) / 3.0; }

// Mach bands: the intensity profile along the middle scan line steps at every edge.
// Counted: neighbouring pixels more than 3 levels apart, 4 pixels or more in from the outline.
int steps(const Image& image, std::vector<int>* profile = nullptr) {
    int row = image.height / 2, first = -1, last = -1;
    for (int x = 0; x < image.width; ++x)
        if (mean(image.at(x, row)) > 0) (first < 0 ? first : last) = x, last = x;
    int n = 0;
    for (int x = first + 4; x + 1 < last - 3; ++x) n += std::abs(mean(image.at(x + 1, row)) - mean(image.at(x, row))) > 3;
    if (profile)
        for (int x = first; x <= last; x += 4) profile->push_back(int(mean(image.at(x, row)) + 0.5));
    return n;
}

TEST(Failures, MachBandsOnACoarseFlatSphere) {
    Scene s = failure("mach-bands");
    std::vector<int> profile;
    Image flat = render(s);
    int flatSteps = steps(flat, &profile);
    s.shading = ShadingMode::gouraud;
    Image gouraud = render(s);
    int gouraudSteps = steps(gouraud);
    std::printf("mach bands: steps of more than 3 levels along the middle scan line: flat %d, gouraud %d\n", flatSteps,
                gouraudSteps);
    std::printf("flat profile (every 4th pixel):");
    for (int v : profile) std::printf(" %d", v);
    std::printf("\n");
    EXPECT_GE(flatSteps, 3);  // the row crosses 4 faces: 3 edges between them
    EXPECT_EQ(gouraudSteps, 0);
    picture("mach-bands-fail", flat);
    picture("mach-bands-fixed", gouraud);
}

TEST(Failures, GouraudMissesAHighlightInsideAFace) {
    Scene s = failure("gouraud-highlight");
    Reference exact = exactSphere(s);
    auto peak = [&](const Image& image) {
        double best = 0;
        for (int row = 0; row < image.height; ++row)
            for (int x = 0; x < image.width; ++x)
                if (exact.covered[std::size_t(image.height - 1 - row) * image.width + x]) best = std::max(best, mean(image.at(x, row)));
        return best;
    };
    Image gouraud = render(s);
    s.shading = ShadingMode::phong;
    Image phong = render(s);
    double truth = peak(exact.image), lostG = truth - peak(gouraud), lostP = truth - peak(phong);
    std::printf("highlight peak: exact %.1f, lost by gouraud %.1f, by phong %.1f (0..255)\n", truth, lostG, lostP);
    EXPECT_GT(lostG, 30);
    EXPECT_LT(std::abs(lostP), 5);
    picture("gouraud-highlight-fail", gouraud);
    picture("gouraud-highlight-fixed", phong);
}

TEST(Failures, PhongWithoutRenormalizingDarkens) {
    Scene s = failure("phong-unnormalized");
    Reference exact = exactSphere(s);
    auto darker = [&](const Image& image) {  // mean of (exact - image) over the sphere's pixels
        double sum = 0;
        long n = 0;
        for (int row = 0; row < image.height; ++row)
            for (int x = 0; x < image.width; ++x)
                if (exact.covered[std::size_t(image.height - 1 - row) * image.width + x] && mean(image.at(x, row)) > 0)
                    sum += mean(exact.image.at(x, row)) - mean(image.at(x, row)), ++n;
        return sum / double(std::max(n, 1L));
    };
    Image unnormalized = render(s);
    s.renormalize = true;
    Image normalized = render(s);
    double a = darker(unnormalized), b = darker(normalized);
    std::printf("phong darker than exact, mean over the sphere: not renormalized %.2f, renormalized %.2f levels\n", a, b);
    // What renormalizing leaves is the coarse mesh's own error (its faces are chords of the
    // sphere, its outline inside the true one), which every shading of it shares.
    EXPECT_GT(a, 20);
    EXPECT_LT(std::abs(b), a / 2);
    picture("phong-unnormalized-fail", unnormalized);
    picture("phong-unnormalized-fixed", normalized);
}

TEST(Failures, TheNotesLoopsFillASharedEdgeTwice) {
    Scene s = failure("double-fill");
    auto doubles = [](const Scene& scene) {
        Timeline t;
        record(scene, t);
        return fillCounts(t, scene.width, scene.height).pixelsWrittenTwiceOrMore;
    };
    std::int64_t textbook = doubles(s);
    s.convention = Convention::opengl;
    std::int64_t opengl = doubles(s);
    std::printf("double fills on the shared diagonal: textbook %lld, opengl %lld\n", (long long)textbook, (long long)opengl);
    EXPECT_EQ(textbook, 24);  // the 24 pixel centers on the diagonal from (4.5, 4.5) to (27.5, 27.5)
    EXPECT_EQ(opengl, 0);
}

TEST(Failures, ATJunctionCracks) {
    Scene s = failure("t-junction");
    auto cracks = [](const Image& image) {  // background pixels with centers inside the rectangle 8..56 x 4..60
        int n = 0;
        for (int y = 4; y < 60; ++y)
            for (int x = 8; x < 56; ++x) n += mean(image.at(x, image.height - 1 - y)) == 0;
        return n;
    };
    Image cracked = render(s);
    s.screenPolygons[0].vertices.insert(s.screenPolygons[0].vertices.begin() + 2, glm::vec2(32.9f, 32));
    s.screenPolygons[0].colors.insert(s.screenPolygons[0].colors.begin() + 2, s.screenPolygons[0].colors[0]);
    Image whole = render(s);
    std::printf("t-junction: background pixels inside the rectangle: %d with the T-junction, %d with M shared\n",
                cracks(cracked), cracks(whole));
    EXPECT_GE(cracks(cracked), 8);  // the sliver between x = 32 and the edges through (32.9, 32)
    EXPECT_EQ(cracks(whole), 0);
    picture("t-junction-fail", cracked);
    picture("t-junction-fixed", whole);
}

TEST(Failures, AffineSteppingSwimsAtATilt) {
    Scene s = failure("affine-swimming");
    SteppingError affine = steppingError(s);
    Image bent = render(s);
    s.stepping = TextureStepping::hyperbolic;
    SteppingError hyperbolic = steppingError(s);
    Image straight = render(s);
    std::printf("(s, t) off, in texels (RMSE / max): affine %.2f / %.2f, hyperbolic %.6f / %.6f\n", affine.rmse, affine.max,
                hyperbolic.rmse, hyperbolic.max);
    EXPECT_GT(affine.rmse, 5);
    EXPECT_LT(hyperbolic.max, 0.01);
    picture("affine-swimming-fail", bent);
    picture("affine-swimming-fixed", straight);
}

TEST(Failures, NearestAliasesWhenMinified) {
    Scene s = failure("nearest-minified");
    Reference truth = exactTexturedFace(s, 4, TextureFilter::linear, 0);
    Image nearest = render(s);
    double aliased = imageError(nearest, truth, s.background, false).rmse;
    s.objects[0].texture.filter = TextureFilter::linear;
    double bilinear = imageError(render(s), truth, s.background, false).rmse;
    // The fix: a texture the size of what is shown (a mipmap level), each texel the mean of those it replaces.
    s.objects[0].texture.filter = TextureFilter::nearest;
    while (s.textures[0].columns > 128) s.textures[0] = halved(s.textures[0]);
    Image level = render(s);
    double fixed = imageError(level, truth, s.background, false).rmse;
    std::printf("minified 1024 x 1024 on ~74 x 74 pixels, RMSE against 4 x 4 samples a pixel: nearest %.1f, bilinear %.1f, "
                "nearest on the 128 x 128 level %.1f\n", aliased, bilinear, fixed);
    EXPECT_GT(aliased, 50);
    EXPECT_GT(bilinear, 50);  // four texels a pixel are no better than one
    EXPECT_LT(fixed, aliased / 5);
    picture("nearest-minified-fail", nearest);
    picture("nearest-minified-fixed", level);
}

TEST(Failures, TheNotesTexelIndexAtSEqualsOne) {
    // (int)(s * C) for s from 0 to 1 in steps of 1/1024, C = R = 256: only s = 1 gives C,
    // one past the last column; the wrapped read (repeat: column 0, clamp: C - 1) never does.
    Texture t;
    t.columns = t.rows = 256;
    t.texels.assign(256 * 256, glm::u8vec3(0));
    int printed = 0, repeat = 0, clamp = 0;
    for (int k = 0; k <= 1024; ++k) {
        float st = float(k) / 1024;
        glm::ivec2 a = notesTexel(st, st, 256, 256);
        printed += a.x < 0 || a.x >= 256;
        glm::ivec2 r = nearestTexel(t, {st, st}, TextureWrap::repeat), c = nearestTexel(t, {st, st}, TextureWrap::clamp);
        repeat += r.x < 0 || r.x >= 256;
        clamp += c.x < 0 || c.x >= 256;
    }
    std::printf("(int)(s C) outside 0..C-1 for s in 0..1: as printed %d, repeat %d, clamp %d\n", printed, repeat, clamp);
    EXPECT_EQ(printed, 1);
    EXPECT_EQ(notesTexel(1, 1, 256, 256), glm::ivec2(256, 256));
    EXPECT_EQ(repeat + clamp, 0);
    EXPECT_EQ(nearestTexel(t, {1, 1}, TextureWrap::repeat).x, 0);
    EXPECT_EQ(nearestTexel(t, {1, 1}, TextureWrap::clamp).x, 255);
}

TEST(Failures, TheCameraDriftsWithoutReorthonormalizing) {
    auto drift = [](bool keep) {
        Camera c;
        c.set({4, 4, 4}, {0, 0, 0}, {0, 1, 0});
        c.keepOrthonormal = keep;
        std::mt19937 engine(7);
        std::uniform_real_distribution<float> angle(-5, 5);
        for (int i = 0; i < 300000; ++i) {
            c.roll(angle(engine));
            c.pitch(angle(engine));
            c.yaw(angle(engine));
        }
        glm::vec3 u = c.u(), v = c.v(), n = c.n();
        return std::max({std::abs(glm::dot(u, v)), std::abs(glm::dot(u, n)), std::abs(glm::dot(v, n)),
                         std::abs(glm::length(u) - 1), std::abs(glm::length(v) - 1), std::abs(glm::length(n) - 1)});
    };
    float notes = drift(false), fixed = drift(true);
    std::printf("camera frame error after 900,000 rotations: the notes' code %g, re-orthonormalized %g\n", notes, fixed);
    EXPECT_GT(notes, 1e-5f);
    EXPECT_LT(fixed, 1e-6f);
}

TEST(Failures, ShadowAcnePeterPanningAndJaggies) {
    Scene acne = failure("shadow-acne");
    ShadowErrors noBias = shadowErrors(acne);
    Image acned = render(acne);
    acne.shadows.bias = 0.0005f, acne.shadows.slopeBias = 2;
    ShadowErrors biased = shadowErrors(acne);
    Image clean = render(acne);
    std::printf("acne: shadowed where lit, of %lld visible: no bias %lld, bias 0.0005 + slope 2 %lld\n",
                (long long)noBias.visible, (long long)noBias.acne, (long long)biased.acne);
    EXPECT_GT(noBias.acne, noBias.visible / 10);
    EXPECT_LT(biased.acne, biased.visible / 500);
    picture("shadow-acne-fail", acned);
    picture("shadow-acne-fixed", clean);

    Scene pan = failure("peter-panning");
    pan.shadows.resolution = 2048;
    ShadowErrors loose = shadowErrors(pan);
    Image floating = render(pan);
    pan.shadows.bias = 0.0005f;
    ShadowErrors tight = shadowErrors(pan);
    Image grounded = render(pan);
    std::printf("peter-panning: lit where in shadow, at 2048: bias 0.05 %lld, bias 0.0005 %lld\n", (long long)loose.missed,
                (long long)tight.missed);
    EXPECT_GT(loose.missed, 3 * tight.missed + 50);
    picture("peter-panning-fail", floating);
    picture("peter-panning-fixed", grounded);

    Scene jag = failure("jaggies");
    ShadowErrors coarse = shadowErrors(jag);
    Image jagged = render(jag);
    jag.shadows.resolution = 2048;
    ShadowErrors fine = shadowErrors(jag);
    Image smooth = render(jag);
    std::printf("jaggies: wrong pixels, 64 x 64 %lld, 2048 x 2048 %lld\n", (long long)(coarse.acne + coarse.missed),
                (long long)(fine.acne + fine.missed));
    EXPECT_GT(coarse.acne + coarse.missed, 8 * (fine.acne + fine.missed));
    picture("jaggies-fail", jagged);
    picture("jaggies-fixed", smooth);
}

TEST(Failures, AProjectedShadowWithTheLightBelowThePlane) {
    Scene s = failure("light-below-plane");
    ShadowPlane plane = receiverPlane(s);
    ASSERT_TRUE(plane.valid);
    glm::vec3 S(s.lights[0].position);
    // The formula as printed, with no check: every corner of the box lands on the plane.
    const Object& box = s.objects[1];
    glm::mat4 M = modelMatrix(s, box);
    int landed = 0;
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (glm::vec3 p : box.mesh.positions) {
        glm::vec3 V(M * glm::vec4(p, 1));
        float t = glm::dot(plane.n, plane.A - S) / glm::dot(plane.n, V - S);
        glm::vec3 Vp = S + (V - S) * t;
        if (std::isfinite(t) && std::abs(glm::dot(plane.n, Vp - plane.A)) < 1e-4f) {
            ++landed;
            lo = glm::min(lo, glm::vec2(Vp.x, Vp.z)), hi = glm::max(hi, glm::vec2(Vp.x, Vp.z));
        }
    }
    float area = (hi.x - lo.x) * (hi.y - lo.y);
    // Core checks n.(A - S): the light is under the plane, so no face F' is made.
    Projection p = projectShadows(s);
    std::vector<std::int8_t> verdicts = shadowVerdicts(s);
    long shadowed = 0;
    for (std::int8_t v : verdicts) shadowed += v == 1;
    std::printf("light below the plane: as printed %d of %zu corners land on the floor, a 'shadow' %.2f units across; "
                "core makes %zu shadow objects and %ld shadowed pixels\n", landed, box.mesh.positions.size(), area,
                p.shadows.size(), shadowed);
    EXPECT_EQ(landed, int(box.mesh.positions.size()));
    EXPECT_GT(area, 0.5f);
    EXPECT_TRUE(p.shadows.empty());
    EXPECT_EQ(shadowed, 0);
    picture("light-below-plane-fixed", render(s));
}

TEST(Failures, DepthFightsWithATinyNearDistance) {
    Scene s = failure("depth-fighting");
    auto blue = [](const Image& image) {  // the square behind showing through
        long n = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) n += image.at(x, y)[2] > 128 && image.at(x, y)[0] < 128;
        return n;
    };
    auto red = [](const Image& image) {
        long n = 0;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) n += image.at(x, y)[0] > 128 && image.at(x, y)[2] < 128;
        return n;
    };
    Image fighting = render(s);
    s.camera.setShape(s.camera.viewAngle(), s.camera.aspect(), 1, 100);
    Image resolved = render(s);
    std::printf("depth fighting: pixels where the square behind wins: near 0.001 %ld of %ld, near 1 %ld\n", blue(fighting),
                blue(fighting) + red(fighting), blue(resolved));
    EXPECT_GT(blue(fighting), red(fighting));
    EXPECT_EQ(blue(resolved), 0);
    EXPECT_GT(red(resolved), 1000);
    picture("depth-fighting-fail", fighting);
    picture("depth-fighting-fixed", resolved);
}

TEST(Failures, DividingByWNearZeroWithoutClipping) {
    Scene s = failure("near-plane");
    const std::vector<glm::vec3>& P = s.objects[0].mesh.positions;
    glm::mat4 V = s.camera.viewMatrix(), PV = s.camera.projectionMatrix() * V;
    // The truth: a pixel is covered when the ray through its center meets the triangle in
    // front of the near plane.
    glm::vec3 a(V * glm::vec4(P[0], 1)), b(V * glm::vec4(P[1], 1)), c(V * glm::vec4(P[2], 1));
    double tanHalf = std::tan(glm::radians(double(s.camera.viewAngle())) / 2), aspect = s.camera.aspect();
    auto inside2d = [](glm::dvec2 p, glm::dvec2 x, glm::dvec2 y, glm::dvec2 z) {
        auto side = [&](glm::dvec2 e0, glm::dvec2 e1) { return (e1.x - e0.x) * (p.y - e0.y) - (e1.y - e0.y) * (p.x - e0.x); };
        double d0 = side(x, y), d1 = side(y, z), d2 = side(z, x);
        return (d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0);
    };
    // As printed, with no clipping: each corner divided by its w, the near one's w < 0.
    std::vector<glm::dvec2> divided;
    for (glm::vec3 p : P) {
        glm::vec4 clip = PV * glm::vec4(p, 1);
        divided.push_back({(clip.x / clip.w * 0.5 + 0.5) * s.width, (clip.y / clip.w * 0.5 + 0.5) * s.height});
    }
    Image core = render(s);
    long truth = 0, coreWrong = 0, naiveWrong = 0;
    glm::dvec3 n = glm::cross(glm::dvec3(b - a), glm::dvec3(c - a));
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            glm::dvec3 d(((x + 0.5) / s.width * 2 - 1) * tanHalf * aspect, ((y + 0.5) / s.height * 2 - 1) * tanHalf, -1);
            double t = glm::dot(n, glm::dvec3(a)) / glm::dot(n, d);
            glm::dvec3 X = d * t;
            glm::dvec3 w0 = glm::cross(glm::dvec3(b - a), X - glm::dvec3(a)), w1 = glm::cross(glm::dvec3(c - b), X - glm::dvec3(b)),
                       w2 = glm::cross(glm::dvec3(a - c), X - glm::dvec3(c));
            bool hit = t > 0 && -X.z >= s.camera.nearDist() && glm::dot(w0, n) >= 0 && glm::dot(w1, n) >= 0 && glm::dot(w2, n) >= 0;
            bool drawn = mean(core.at(x, s.height - 1 - y)) > 0;
            bool naive = inside2d({x + 0.5, y + 0.5}, divided[0], divided[1], divided[2]);
            truth += hit;
            coreWrong += hit != drawn;
            naiveWrong += hit != naive;
        }
    std::printf("w near 0: pixels covered %ld; wrong as printed (divided, unclipped) %ld, wrong after clipping (core) %ld\n",
                truth, naiveWrong, coreWrong);
    EXPECT_GT(truth, 2000);
    EXPECT_GT(naiveWrong, truth / 4);
    EXPECT_LT(coreWrong, truth / 100);
    picture("near-plane-fixed", core);
}

}  // namespace
}  // namespace rs
