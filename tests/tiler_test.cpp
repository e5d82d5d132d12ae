// The tiler against answers worked out by hand (Topic 2): the notes' quadrilateral, pixel
// ownership on shared edges, and the highlight Gouraud shading misses.
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <random>

#include "core/pipeline/pipeline.h"
#include "core/raster/edges.h"
#include "core/raster/polygon_shape.h"
#include "core/scene/mesh.h"

namespace rs {
namespace {

// A screen-only scene: no camera, no light, black background.
Scene screenScene(int width, int height, Convention convention, ShadingMode shading) {
    Scene scene;
    scene.width = width;
    scene.height = height;
    scene.background = glm::vec3(0);
    scene.convention = convention;
    scene.shading = shading;
    return scene;
}

// How many times the timeline wrote each pixel.
std::map<std::pair<int, int>, int> writesPerPixel(const Timeline& t) {
    std::map<std::pair<int, int>, int> writes;
    for (const PixelRecord& p : t.pixels())
        if (p.flags & kPixelWritten) ++writes[{p.x, p.y}];
    return writes;
}

std::optional<ScanlineRecord> scanlineAt(const Timeline& t, int ys) {
    for (const ScanlineRecord& s : t.scanlines())
        if (s.ys == ys) return s;
    return std::nullopt;
}

// assets/scenes/tiler-quad.json: v0 (12.5, 6.25) red, v1 (52.75, 14.5) green,
// v2 (44.25, 40.5) blue, v3 (8.75, 30) yellow. On scan line ys = 20 (center 20.5):
//   left edge v0 -> v3: f = (20.5 - 6.25) / (30 - 6.25) = 0.6, x = 12.5 - 3.75 * 0.6 = 10.25,
//     colorleft = lerp(red, yellow, 0.6) = (1, 0.6, 0)
//   right edge v1 -> v2: f = 6 / 26, x = 52.75 - 8.5 * 6 / 26 = 50.7885,
//     colorright = lerp(green, blue, 3/13) = (0, 10/13, 3/13)
//   xleft = ceil(10.25 - 0.5) = 10, xright = floor(50.7885 - 0.5) = 50,
//   colorinc = (colorright - colorleft) / 40 = (-0.025, 0.0042308, 0.0057692)
//   pixel x = 30: c = colorleft + 20 colorinc = (0.5, 0.684615, 0.115385) -> (128, 175, 29)
TEST(Tiler, NotesQuadrilateralScanLineByHand) {
    Scene scene = screenScene(64, 48, Convention::textbook, ShadingMode::gouraud);
    scene.screenPolygons.push_back({{{12.5f, 6.25f}, {52.75f, 14.5f}, {44.25f, 40.5f}, {8.75f, 30.0f}},
                                    {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}}});
    Timeline t = record(scene);
    std::optional<ScanlineRecord> s = scanlineAt(t, 20);
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->fleft, 0.6f, 1e-6);
    EXPECT_NEAR(s->fright, 6.0f / 26.0f, 1e-6);
    EXPECT_NEAR(s->xl, 10.25f, 1e-5);
    EXPECT_NEAR(s->xr, 50.788462f, 1e-4);
    EXPECT_EQ(s->xleft, 10);
    EXPECT_EQ(s->xright, 50);
    EXPECT_NEAR(s->colorleft.r, 1.0f, 1e-6);
    EXPECT_NEAR(s->colorleft.g, 0.6f, 1e-6);
    EXPECT_NEAR(s->colorleft.b, 0.0f, 1e-6);
    EXPECT_NEAR(s->colorright.g, 10.0f / 13.0f, 1e-6);
    EXPECT_NEAR(s->colorright.b, 3.0f / 13.0f, 1e-6);
    EXPECT_NEAR(s->colorinc.r, -0.025f, 1e-7);
    EXPECT_NEAR(s->colorinc.g, (10.0f / 13.0f - 0.6f) / 40.0f, 1e-7);
    EXPECT_NEAR(s->colorinc.b, (3.0f / 13.0f) / 40.0f, 1e-7);

    Image image = render(scene);
    const std::uint8_t* c = image.at(30, 48 - 1 - 20);  // window row 20 is PNG row 27
    EXPECT_EQ(c[0], 128);
    EXPECT_EQ(c[1], 175);
    EXPECT_EQ(c[2], 29);
}

// The square (0,0)-(8,8) as two triangles sharing the diagonal y = x. The centers
// (i + 0.5, i + 0.5), i = 0..7, lie exactly on it: the notes' <= loops fill them from both
// triangles (64 + 8 writes); OpenGL's rule gives each of the 64 pixels to one triangle.
Scene diagonalSquare(Convention convention) {
    Scene scene = screenScene(16, 16, convention, ShadingMode::flat);
    scene.screenPolygons.push_back({{{0, 0}, {8, 0}, {8, 8}}, std::vector<glm::vec3>(3, glm::vec3(1, 0, 0))});
    scene.screenPolygons.push_back({{{0, 0}, {8, 8}, {0, 8}}, std::vector<glm::vec3>(3, glm::vec3(0, 0, 1))});
    return scene;
}

TEST(Tiler, TextbookDoubleFillsTheSharedDiagonal) {
    auto writes = writesPerPixel(record(diagonalSquare(Convention::textbook)));
    int twice = 0, total = 0;
    for (auto [pixel, count] : writes) {
        total += count;
        if (count == 2) {
            ++twice;
            EXPECT_EQ(pixel.first, pixel.second) << "only diagonal pixels are filled twice";
        }
    }
    EXPECT_EQ(writes.size(), 64u);
    EXPECT_EQ(twice, 8);
    EXPECT_EQ(total, 72);
}

TEST(Tiler, SharedEdgeIsFilledOnce) {
    auto writes = writesPerPixel(record(diagonalSquare(Convention::opengl)));
    EXPECT_EQ(writes.size(), 64u);
    for (auto [pixel, count] : writes) EXPECT_EQ(count, 1) << pixel.first << "," << pixel.second;
    // The diagonal runs down from (8, 8) to (0, 0) in the first (red) triangle, which lies
    // to its right: a left edge, so the centers on it are the red triangle's.
    Image image = render(diagonalSquare(Convention::opengl));
    for (int i = 0; i < 8; ++i) EXPECT_EQ(image.at(i, 15 - i)[0], 255) << i;
}

// A rectangle whose edges pass through pixel centers: x = 2.5 .. 10.5, y = 2.5 .. 6.5.
// opengl keeps centers on the left and bottom edges: x 2..9, y 2..5, 32 pixels.
// textbook keeps all four: x 2..10, y 2..6, 45 pixels.
TEST(Tiler, CentersOnEdgesFollowEachConvention) {
    for (Convention convention : {Convention::opengl, Convention::textbook}) {
        Scene scene = screenScene(16, 16, convention, ShadingMode::flat);
        scene.screenPolygons.push_back({{{2.5f, 2.5f}, {10.5f, 2.5f}, {10.5f, 6.5f}, {2.5f, 6.5f}},
                                        std::vector<glm::vec3>(4, glm::vec3(1))});
        auto writes = writesPerPixel(record(scene));
        bool opengl = convention == Convention::opengl;
        EXPECT_EQ(writes.size(), opengl ? 32u : 45u);
        EXPECT_EQ(writes.count({2, 2}), 1u);
        EXPECT_EQ(writes.count({10, 6}), opengl ? 0u : 1u);
    }
}

// A 4 x 4 quad facing a camera at (0, 0, 4), a light at (0, 0, 1) over its center,
// textbook convention (no global ambient), material ambient 0, diffuse 0.25, specular 0.5.
// Phong shading, at the center (the 65 x 65 image's middle pixel): s = m = r = v = (0,0,1),
// so I = 0.25 * 1 + 0.5 * 1^f = 0.75 -> 191.
// Gouraud shading lerps the corners' colors; at a corner (2, 2, 0): s = (-2,-2,1)/3,
// lambert = 1/3, r = (2,2,1)/3, v = (-2,-2,4)/sqrt(24), r.v < 0: no highlight, so
// I = 0.25 / 3 = 0.0833 at every corner, and at the center -> 21. The highlight is missed.
Scene highlightScene(ShadingMode shading) {
    Scene scene;
    scene.width = scene.height = 65;
    scene.convention = Convention::textbook;
    scene.globalAmbient = glm::vec3(0);
    scene.shading = shading;
    scene.camera.set({0, 0, 4}, {0, 0, 0}, {0, 1, 0});
    scene.camera.setShape(60, 1, 0.5f, 50);
    Light light;
    light.position = {0, 0, 1, 1};
    scene.lights.push_back(light);
    Material m;
    m.ambient = glm::vec3(0);
    m.diffuse = glm::vec3(0.25f);
    m.specular = glm::vec3(0.5f);
    m.shininess = 20;
    scene.materials = {m};
    Object quad;
    quad.mesh = makeQuad();
    quad.transform = glm::mat4(2.0f);
    quad.transform[3][3] = 1;
    scene.objects.push_back(quad);
    return scene;
}

TEST(Tiler, GouraudMissesCenteredHighlightPhongFindsIt) {
    Image gouraud = render(highlightScene(ShadingMode::gouraud));
    Image phong = render(highlightScene(ShadingMode::phong));
    EXPECT_EQ(gouraud.at(32, 32)[0], 21);
    EXPECT_EQ(phong.at(32, 32)[0], 191);
}

// Phong shading without renormalizing: the lerped normal of corners that tilt apart is
// shorter than 1 between them, so the face darkens there.
TEST(Tiler, PhongWithoutRenormalizingDarkensBetweenCorners) {
    Scene scene = highlightScene(ShadingMode::phong);
    scene.lights[0].position = {0, 0, 1, 0};  // a distant light straight ahead
    scene.materials[0].specular = glm::vec3(0);
    Mesh& mesh = scene.objects[0].mesh;
    for (glm::vec3& n : mesh.normals) n = glm::normalize(glm::vec3(mesh.positions[&n - &mesh.normals[0]]) * 0.8f + glm::vec3(0, 0, 1));
    Image renormalized = render(scene);
    scene.renormalize = false;
    Image shortNormals = render(scene);
    // At the center the lerped normal is (0, 0, 1 / sqrt(1 + 2 * 0.64)) = (0, 0, 0.662):
    // lambert 0.662 instead of 1.
    EXPECT_EQ(renormalized.at(32, 32)[0], toByte(0.25f));
    EXPECT_EQ(shortNormals.at(32, 32)[0], toByte(0.25f / std::sqrt(1 + 2 * 0.64f)));
}

// The shapes worked out by hand: a square, either way round; an L-shaped dent; a star
// (turns one way, but twice around); a bow-tie; three corners on a line; two corners.
TEST(PolygonShape, ConvexDentedAndDegenerateByHand) {
    using V = std::vector<glm::vec2>;
    EXPECT_EQ(shapeOf(V{{0, 0}, {4, 0}, {4, 4}, {0, 4}}), PolygonShape::convex);
    EXPECT_EQ(shapeOf(V{{0, 4}, {4, 4}, {4, 0}, {0, 0}}), PolygonShape::convex);
    EXPECT_EQ(shapeOf(V{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}}), PolygonShape::notConvex);
    V star;
    for (int i = 0; i < 5; ++i) {
        double a = i * 4 * M_PI / 5;
        star.push_back(glm::vec2(float(std::cos(a)), float(std::sin(a))) * 10.0f);
    }
    EXPECT_EQ(shapeOf(star), PolygonShape::notConvex);
    EXPECT_EQ(shapeOf(V{{0, 0}, {4, 4}, {4, 0}, {0, 4}}), PolygonShape::notConvex);
    EXPECT_EQ(shapeOf(V{{0, 0}, {1, 1}, {2, 2}}), PolygonShape::degenerate);
    EXPECT_EQ(shapeOf(V{{0, 0}, {1, 1}}), PolygonShape::degenerate);
    EXPECT_EQ(shapeOf(V{{0, 0}, {4, 0}, {4, 0}, {0, 4}}), PolygonShape::convex);  // a repeated corner
    // Rows of the L: through its foot 2 crossings; through its upright, also 2; the
    // square's rows 2; below it 0.
    V l{{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};
    EXPECT_EQ(crossings(l, 1), 2);
    EXPECT_EQ(crossings(l, 3), 2);
    EXPECT_EQ(crossings(l, 7), 0);
    V u{{0, 0}, {6, 0}, {6, 4}, {4, 4}, {4, 2}, {2, 2}, {2, 4}, {0, 4}};  // a U: two spans at its top
    EXPECT_EQ(crossings(u, 3), 4);
    EXPECT_EQ(crossings(u, 1), 2);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// A polygon with area whose y-span holds no row's center (screen y 10.53 to 11.15: the
// centers are 10.5 and 11.5) fills nothing and says why: betweenRows, ybott 11 > ytop 10.
// One wholly below the image says neither, and one on a line has no area.
TEST(Tiler, APolygonBetweenTwoRowsCentersIsFlagged) {
    for (Convention c : {Convention::opengl, Convention::textbook}) {
        Scene scene = screenScene(32, 24, c, ShadingMode::flat);
        glm::vec3 red(1, 0, 0);
        scene.screenPolygons.push_back({{{2.0f, 10.53f}, {20.0f, 10.6f}, {9.0f, 11.15f}}, {red, red, red}});
        scene.screenPolygons.push_back({{{2.0f, -9.0f}, {20.0f, -9.0f}, {9.0f, -3.0f}}, {red, red, red}});
        scene.screenPolygons.push_back({{{2.0f, 2.0f}, {4.0f, 4.0f}, {6.0f, 6.0f}}, {red, red, red}});
        Timeline t = record(scene);
        ASSERT_EQ(t.polygons().size(), 3u);
        const PolygonRecord& between = t.polygons()[0];
        EXPECT_TRUE(between.betweenRows);
        EXPECT_FALSE(between.noArea);
        EXPECT_EQ(between.ybott, 11);
        EXPECT_EQ(between.ytop, 10);
        EXPECT_FALSE(t.polygons()[1].betweenRows);  // below the image: its rows exist, off it
        EXPECT_FALSE(t.polygons()[1].noArea);
        EXPECT_LT(t.polygons()[1].ytop, t.polygons()[1].ybott);
        EXPECT_TRUE(t.polygons()[2].noArea);
        EXPECT_FALSE(t.polygons()[2].betweenRows);
        for (const PixelRecord& p : t.pixels()) EXPECT_FALSE(p.flags & kPixelWritten);
    }
}

// The fast path's walk down the edges (eachRowSpan) finds the same xleft and xright as
// findSpan on every line, for triangles of every shape: slivers, corners on the grid
// and off it, horizontal bottom and top edges (whose lines findSpan tests one by one),
// both windings, partly off the image, and a band of rows. (Both use the same edges.)
TEST(Tiler, RowBoundsWalkFindsFindSpansPixels) {
    std::mt19937 random(26);
    std::uniform_real_distribution<float> at(-20, 84), near(0, 3);
    std::uniform_int_distribution<int> grid(-2, 66);
    int lines = 0, differing = 0, walked = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        RasterPolygon polygon;
        polygon.corners.resize(3);
        for (int i = 0; i < 3; ++i) {
            glm::vec2& p = polygon.corners[std::size_t(i)].screen;
            // Every third on whole and half pixels (centers, edges on them), some slivers.
            p = trial % 3 == 0 ? glm::vec2(grid(random) * 0.5f, grid(random) * 0.5f) : glm::vec2(at(random), at(random));
            if (trial % 5 == 0 && i == 2) p.x = polygon.corners[0].screen.x + near(random) * 0.25f;
        }
        if (trial % 4 == 1) polygon.corners[1].screen.y = polygon.corners[0].screen.y;  // a bottom or top edge
        const int width = 64, rowMin = trial % 7 == 0 ? 16 : 0, rowMax = trial % 7 == 0 ? 40 : 63;
        PolygonEdges edges, walk;
        setUpEdges(polygon, Convention::opengl, rowMin, rowMax, edges);
        walk = edges;
        std::map<int, std::pair<int, int>> expected, found;
        for (int ys = edges.ybott; ys <= edges.ytop; ++ys) {
            SpanEnds span = findSpan(edges, width);
            if (span.xleft <= span.xright) expected[ys] = {span.xleft, span.xright};
            ++lines;
        }
        RowBounds bounds;
        if (!rowBounds(walk, bounds)) continue;  // (no area)
        ++walked;
        auto row = [&](int ys, int xleft, int xright) { found[ys] = {xleft, xright}; };
        if (bounds.lefts == 1 && bounds.rights == 1) eachRowSpan<1, 1>(walk, bounds, width, row);
        else if (bounds.lefts == 1) eachRowSpan<1, 2>(walk, bounds, width, row);
        else if (bounds.rights == 1) eachRowSpan<2, 1>(walk, bounds, width, row);
        else eachRowSpan<2, 2>(walk, bounds, width, row);
        if (found != expected && ++differing <= 5)
            ADD_FAILURE() << "trial " << trial << ": " << found.size() << " lines walked, " << expected.size()
                          << " found by findSpan";
    }
    EXPECT_EQ(differing, 0);
    EXPECT_GT(walked, 3000);  // most triangles have area
    EXPECT_GT(lines, 20000);
}

}  // namespace
}  // namespace rs
