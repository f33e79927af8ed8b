// Triangle coverage: the fill rules of spec partA1 2.4.1 (seed lines
// 184-204) on core/raster's triangle setup and quad rasterizer.
//
// Expected pixel sets come from the seed's examples or from
// ReferenceCovers below, a per-pixel statement of the rule written
// independently of the rasterizer: a pixel is drawn when its centre, the
// point (px, py) with integer coordinates, is strictly inside the
// triangle, or lies on an edge that is a top edge (horizontal, the third
// vertex below it) or a left edge (the third vertex to its right). Test
// vertices lie on the 1/256-pixel grid, so snapping does not move them.
#include "core/raster/rasterize_triangle.h"
#include "core/raster/triangle_setup.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace soft9 {
namespace {

struct Point {
    double x, y;
};

struct Triangle {
    Point v[3];
};

ScreenVertex Vertex(Point p) {
    ScreenVertex vertex{};
    vertex.x = static_cast<float>(p.x);
    vertex.y = static_cast<float>(p.y);
    vertex.rhw = 1.0f;
    return vertex;
}

using PixelCounts = std::map<std::pair<int, int>, int>;  // (x, y) -> times drawn

// The rasterizer's two ways to the same quads: RasterizeTriangle picks one
// by size; the tests also force each on every triangle (the quad path only
// where its range allows; beyond it, it hands over to the spans itself).
// kOneQuad: OneQuadCoverage where the area lies in one quad (InOneQuad),
// RasterizeTriangle elsewhere.
enum class RasterPath { kAuto, kSpans, kQuadTests, kOneQuad };
constexpr RasterPath kAllPaths[] = {RasterPath::kAuto, RasterPath::kSpans, RasterPath::kQuadTests,
                                    RasterPath::kOneQuad};

const char* PathName(RasterPath path) {
    switch (path) {
        case RasterPath::kAuto: return "RasterizeTriangle";
        case RasterPath::kSpans: return "RasterizeTriangleBySpans";
        case RasterPath::kOneQuad: return "OneQuadCoverage";
        default: return "RasterizeTriangleByQuadTests";
    }
}

// Runs the rasterizer and checks the quad contract on the way: even,
// row-major, non-empty quads inside the tile, batches within the limit.
std::vector<RasterQuad> RasterizeQuads(const Triangle& triangle, const RasterRect& clip, const RasterRect& tile,
                                       RasterPath path = RasterPath::kAuto) {
    std::vector<RasterQuad> quads;
    TriangleEdges edges;
    if (!SetupTriangleEdges(Vertex(triangle.v[0]), Vertex(triangle.v[1]), Vertex(triangle.v[2]), &edges)) return quads;
    const auto sink = [&](const RasterQuad* batch, unsigned count) {
        EXPECT_GT(count, 0u);
        EXPECT_LE(count, kRasterQuadBatch);
        quads.insert(quads.end(), batch, batch + count);
    };
    const RasterRect area = Intersect(Intersect(edges.bounds, clip), tile);
    if (path == RasterPath::kAuto || (path == RasterPath::kOneQuad && (area.Empty() || !InOneQuad(area)))) {
        RasterizeTriangle(edges, clip, tile, sink);
    } else if (path == RasterPath::kOneQuad) {
        const uint32_t coverage = OneQuadCoverage(edges, area);
        if (coverage != 0) quads.push_back({area.x0 & ~1, area.y0 & ~1, coverage});
    } else if (!area.Empty()) {
        if (path == RasterPath::kSpans) {
            RasterizeTriangleBySpans(edges, area, sink);
        } else {
            RasterizeTriangleByQuadTests(edges, area, sink);
        }
    }
    for (size_t i = 0; i < quads.size(); ++i) {
        const RasterQuad& quad = quads[i];
        EXPECT_EQ(quad.x & 1, 0);
        EXPECT_EQ(quad.y & 1, 0);
        EXPECT_NE(quad.coverage, 0u);
        EXPECT_EQ(quad.coverage & ~15u, 0u);
        if (i > 0) {
            const RasterQuad& previous = quads[i - 1];
            EXPECT_TRUE(previous.y < quad.y || (previous.y == quad.y && previous.x < quad.x))
                << "quads out of row-major order";
        }
    }
    return quads;
}

void AddCoverage(const std::vector<RasterQuad>& quads, PixelCounts* counts) {
    for (const RasterQuad& quad : quads) {
        for (unsigned i = 0; i < 4; ++i) {
            if (quad.coverage >> i & 1u) ++(*counts)[{quad.x + static_cast<int>(i & 1), quad.y + static_cast<int>(i >> 1)}];
        }
    }
}

constexpr RasterRect kWholeArea = {-4096, -4096, 4096, 4096};

PixelCounts Draw(const std::vector<Triangle>& triangles, const RasterRect& clip = kWholeArea,
                 const RasterRect& tile = kWholeArea, RasterPath path = RasterPath::kAuto) {
    PixelCounts counts;
    for (const Triangle& triangle : triangles) AddCoverage(RasterizeQuads(triangle, clip, tile, path), &counts);
    return counts;
}

PixelCounts Draw(const std::vector<Triangle>& triangles, RasterPath path) {
    return Draw(triangles, kWholeArea, kWholeArea, path);
}

// --- the rule, stated per pixel ---------------------------------------------

int64_t Fixed(double pixels) { return static_cast<int64_t>(std::llround(pixels * 256.0)); }

// Sign of the cross product (b - a) x (p - a), in 1/256-pixel units.
int CrossSign(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t px, int64_t py) {
    const int64_t cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    return (cross > 0) - (cross < 0);
}

bool ReferenceCovers(const Triangle& triangle, int pixelX, int pixelY) {
    int64_t x[3], y[3];
    for (int i = 0; i < 3; ++i) {
        x[i] = Fixed(triangle.v[i].x);
        y[i] = Fixed(triangle.v[i].y);
    }
    if (CrossSign(x[0], y[0], x[1], y[1], x[2], y[2]) == 0) return false;
    const int64_t px = int64_t{pixelX} * 256, py = int64_t{pixelY} * 256;
    for (int i = 0; i < 3; ++i) {
        const int a = i, b = (i + 1) % 3, c = (i + 2) % 3;
        const int interiorSide = CrossSign(x[a], y[a], x[b], y[b], x[c], y[c]);
        const int pixelSide = CrossSign(x[a], y[a], x[b], y[b], px, py);
        if (pixelSide == interiorSide) continue;
        if (pixelSide != 0) return false;  // on the far side of this edge
        // The centre lies on this edge's line (and inside the other edges).
        if (y[a] == y[b]) {
            if (!(y[c] > y[a])) return false;  // a horizontal edge is a top edge when the triangle is below it
        } else {
            // Left edge: the third vertex is to the right of the edge's line at its own height.
            // (x[c] - xOnEdge) * (y[b] - y[a]) = this, so its sign with that of y[b] - y[a] tells.
            const int64_t scaledOffset = (x[c] - x[a]) * (y[b] - y[a]) - (y[c] - y[a]) * (x[b] - x[a]);
            const bool thirdVertexRight = (scaledOffset > 0) == (y[b] - y[a] > 0);
            if (!thirdVertexRight) return false;
        }
    }
    return true;
}

PixelCounts ReferenceCoverage(const Triangle& triangle, const RasterRect& area) {
    PixelCounts counts;
    for (int y = area.y0; y < area.y1; ++y) {
        for (int x = area.x0; x < area.x1; ++x) {
            if (ReferenceCovers(triangle, x, y)) counts[{x, y}] = 1;
        }
    }
    return counts;
}

PixelCounts OnceEach(int x0, int y0, int x1, int y1) {
    PixelCounts counts;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) counts[{x, y}] = 1;
    }
    return counts;
}

// The four triangles meeting at the centre that the seed's figures show a
// rectangle tessellated into (seed lines 198-201).
std::vector<Triangle> FourTrianglesAroundCentre(double left, double top, double right, double bottom) {
    const Point centre{(left + right) / 2, (top + bottom) / 2};
    const Point topLeft{left, top}, topRight{right, top}, bottomRight{right, bottom}, bottomLeft{left, bottom};
    return {{{topLeft, topRight, centre}},
            {{topRight, bottomRight, centre}},
            {{bottomRight, bottomLeft, centre}},
            {{bottomLeft, topLeft, centre}}};
}

Triangle Reversed(const Triangle& t) { return {{t.v[0], t.v[2], t.v[1]}}; }

// --- the seed's examples ----------------------------------------------------

// Seed line 186: the rectangle from (0, 0) to (5, 5) fills 25 pixels
// (width = right - left, height = bottom - top), here as two triangles
// split along either diagonal, in both windings.
TEST(TriangleRasterTest, SeedRectangle0To5Fills25Pixels) {
    const Point a{0, 0}, b{5, 0}, c{5, 5}, d{0, 5};
    const std::vector<Triangle> meshes[] = {
        {{{a, b, c}}, {{d, a, c}}},
        {{{a, b, d}}, {{b, c, d}}},
        {Reversed({{a, b, c}}), Reversed({{d, a, c}})},
    };
    for (const RasterPath path : kAllPaths) {
        SCOPED_TRACE(PathName(path));
        for (const auto& mesh : meshes) {
            const PixelCounts counts = Draw(mesh, path);
            EXPECT_EQ(counts.size(), 25u);
            EXPECT_EQ(counts, OnceEach(0, 0, 5, 5));
        }
    }
}

// Seed line 194: (0,0),(5,0),(5,5) gets 15 pixels and (0,5),(0,0),(5,5) 10,
// because the shared diagonal is the first triangle's left edge. With the
// diagonal x == y: the first keeps y <= x <= 4 (its top edge y == 0 and the
// diagonal are in, its right edge x == 5 is out); the second keeps
// 0 <= x < y (its left edge x == 0 in, the diagonal and its bottom edge
// y == 5 out).
TEST(TriangleRasterTest, SeedTrianglesSharingADiagonalGet15And10Pixels) {
    const Triangle first{{{0, 0}, {5, 0}, {5, 5}}};
    const Triangle second{{{0, 5}, {0, 0}, {5, 5}}};
    PixelCounts expectedFirst, expectedSecond;
    for (int y = 0; y < 5; ++y) {
        for (int x = 0; x < 5; ++x) {
            (x >= y ? expectedFirst : expectedSecond)[{x, y}] = 1;
        }
    }
    ASSERT_EQ(expectedFirst.size(), 15u);
    ASSERT_EQ(expectedSecond.size(), 10u);
    for (const RasterPath path : kAllPaths) {
        SCOPED_TRACE(PathName(path));
        EXPECT_EQ(Draw({first}, path), expectedFirst);
        EXPECT_EQ(Draw({second}, path), expectedSecond);
        // Winding does not matter (culling is done before the rasterizer).
        EXPECT_EQ(Draw({Reversed(first)}, path), expectedFirst);
        EXPECT_EQ(Draw({Reversed(second)}, path), expectedSecond);
        // Together: the 25 pixels of the rectangle, none twice.
        EXPECT_EQ(Draw({first, second}, path), OnceEach(0, 0, 5, 5));
    }
}

// Seed lines 198 and 204: the rectangle (0.5, 0.5)-(2.5, 4.5) as four
// triangles around its centre (1.5, 2.5) covers the centres x in {1, 2},
// y in {1, 2, 3, 4}, each in exactly one triangle.
TEST(TriangleRasterTest, SeedHalfPixelRectangleCoversEightPixelsOnce) {
    for (const RasterPath path : kAllPaths) {
        EXPECT_EQ(Draw(FourTrianglesAroundCentre(0.5, 0.5, 2.5, 4.5), path), OnceEach(1, 1, 3, 5)) << PathName(path);
    }
}

// Seed lines 201-204: moved to (1.0, 1.0)-(3.0, 5.0), centre (2.0, 3.0),
// most centres lie on edges and the top-left rule decides; the rectangle
// affects the same pixels as the one above, each once.
TEST(TriangleRasterTest, SeedIntegerRectangleCoversTheSamePixelsOnce) {
    const std::vector<Triangle> triangles = FourTrianglesAroundCentre(1.0, 1.0, 3.0, 5.0);
    for (const RasterPath path : kAllPaths) {
        SCOPED_TRACE(PathName(path));
        EXPECT_EQ(Draw(triangles, path), OnceEach(1, 1, 3, 5));
        // Every one of the four triangles follows the rule pixel by pixel.
        for (const Triangle& triangle : triangles) {
            EXPECT_EQ(Draw({triangle}, path), ReferenceCoverage(triangle, {-2, -2, 8, 8}));
        }
    }
}

// --- exactness against the rule --------------------------------------------

// Random triangles, many with vertices on integer and half-integer
// positions so that edges pass exactly through pixel centres, and many
// thin slivers: every pixel as ReferenceCovers says.
TEST(TriangleRasterTest, RandomTrianglesMatchThePerPixelRule) {
    std::mt19937 random(5);
    std::uniform_int_distribution<int> coarse(-8, 40);   // whole pixels
    std::uniform_int_distribution<int> fine(-8 * 256, 40 * 256);  // 1/256 pixels
    const RasterRect area{-10, -10, 42, 42};
    for (int i = 0; i < 600; ++i) {
        Triangle triangle;
        for (Point& p : triangle.v) {
            switch (i % 3) {
                case 0: p = {double(coarse(random)), double(coarse(random))}; break;
                case 1: p = {coarse(random) / 2.0, coarse(random) / 2.0}; break;
                default: p = {fine(random) / 256.0, fine(random) / 256.0}; break;
            }
        }
        const PixelCounts expected = ReferenceCoverage(triangle, area);
        for (const RasterPath path : kAllPaths) {
            ASSERT_EQ(Draw({triangle}, area, kWholeArea, path), expected) << "triangle " << i << ", " << PathName(path);
        }
    }
}

// Pixel-sized triangles (a dense mesh's), on half-pixel and 1/256-pixel
// positions, clipped by small rectangles: most of their areas lie in one
// quad, where OneQuadCoverage answers; every pixel as ReferenceCovers says.
TEST(TriangleRasterTest, PixelSizedTrianglesMatchThePerPixelRule) {
    std::mt19937 random(11);
    std::uniform_int_distribution<int> corner(0, 8 * 256);   // 1/256 pixels
    std::uniform_int_distribution<int> offset(-320, 320);  // within 1.25 pixels
    std::uniform_int_distribution<int> clipEdge(0, 9);
    unsigned inOneQuad = 0;
    for (int i = 0; i < 3000; ++i) {
        Triangle triangle;
        const Point base{corner(random) / 256.0, corner(random) / 256.0};
        for (Point& p : triangle.v) {
            p = {base.x + offset(random) / 256.0, base.y + offset(random) / 256.0};
            if (i % 2 == 0) p = {std::round(p.x * 2.0) / 2.0, std::round(p.y * 2.0) / 2.0};
        }
        RasterRect clip{clipEdge(random), clipEdge(random), 0, 0};
        clip.x1 = clip.x0 + 1 + clipEdge(random);
        clip.y1 = clip.y0 + 1 + clipEdge(random);
        if (i % 4 == 0) clip = {-4, -4, 16, 16};
        TriangleEdges edges;
        if (SetupTriangleEdges(Vertex(triangle.v[0]), Vertex(triangle.v[1]), Vertex(triangle.v[2]), &edges)) {
            const RasterRect area = Intersect(edges.bounds, clip);
            inOneQuad += !area.Empty() && InOneQuad(area);
        }
        const PixelCounts expected = ReferenceCoverage(triangle, clip);
        for (const RasterPath path : kAllPaths) {
            ASSERT_EQ(Draw({triangle}, clip, kWholeArea, path), expected) << "triangle " << i << ", " << PathName(path);
        }
    }
    EXPECT_GT(inOneQuad, 300u) << inOneQuad;  // the one-quad path was taken often
}

// --- shared edges: no pixel twice, none missed ----------------------------------

// A random order of the corners (either winding) of one triangle.
Triangle Shuffled(Point a, Point b, Point c, std::mt19937& random) {
    Triangle t{{a, b, c}};
    std::shuffle(std::begin(t.v), std::end(t.v), random);
    return t;
}

// A grid of cells over [left, left + cells * cellSize) x [top, ...), each
// split along a random diagonal: 2 * cells * cells triangles whose union is
// the rectangle. Inner vertices are jittered (by whole pixels or by 1/256
// steps), boundary ones stay on the rectangle.
std::vector<Triangle> JitteredGridMesh(int left, int top, int cells, int cellSize, bool wholePixelJitter,
                                       std::mt19937& random) {
    std::vector<Point> grid((cells + 1) * (cells + 1));
    std::uniform_int_distribution<int> pixelJitter(-1, 1);
    std::uniform_int_distribution<int> fineJitter(-384, 384);  // +-1.5 pixels
    for (int j = 0; j <= cells; ++j) {
        for (int i = 0; i <= cells; ++i) {
            Point p{double(left + i * cellSize), double(top + j * cellSize)};
            const bool innerX = i > 0 && i < cells, innerY = j > 0 && j < cells;
            if (innerX) p.x += wholePixelJitter ? pixelJitter(random) : fineJitter(random) / 256.0;
            if (innerY) p.y += wholePixelJitter ? pixelJitter(random) : fineJitter(random) / 256.0;
            grid[j * (cells + 1) + i] = p;
        }
    }
    std::vector<Triangle> triangles;
    std::bernoulli_distribution diagonal(0.5);
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            const Point a = grid[j * (cells + 1) + i], b = grid[j * (cells + 1) + i + 1];
            const Point c = grid[(j + 1) * (cells + 1) + i + 1], d = grid[(j + 1) * (cells + 1) + i];
            if (diagonal(random)) {
                triangles.push_back(Shuffled(a, b, c, random));
                triangles.push_back(Shuffled(a, c, d, random));
            } else {
                triangles.push_back(Shuffled(a, b, d, random));
                triangles.push_back(Shuffled(b, c, d, random));
            }
        }
    }
    return triangles;
}

// 200 triangles sharing edges and vertices; the union's boundary is the
// rectangle, whose left and top sides are in and right and bottom sides out.
TEST(TriangleRasterTest, GridMeshDrawsEveryPixelOnce) {
    std::mt19937 random(11);
    for (const bool wholePixels : {true, false}) {
        const std::vector<Triangle> mesh = JitteredGridMesh(3, 5, 10, 8, wholePixels, random);
        ASSERT_EQ(mesh.size(), 200u);
        for (const RasterPath path : kAllPaths) {
            EXPECT_EQ(Draw(mesh, path), OnceEach(3, 5, 83, 85))
                << (wholePixels ? "whole-pixel" : "sub-pixel") << " jitter, " << PathName(path);
        }
    }
}

// A fan of 100 triangles from one shared inner vertex to points along the
// rectangle's boundary (on the 1/256 grid and on whole pixels).
TEST(TriangleRasterTest, FanAroundASharedVertexDrawsEveryPixelOnce) {
    std::mt19937 random(17);
    const double left = -7, top = 2, right = 45, bottom = 39;
    for (int round = 0; round < 4; ++round) {
        std::uniform_real_distribution<double> along(0.0, 1.0);
        const auto onGrid = [&](double v) { return round % 2 == 0 ? std::round(v) : std::round(v * 256) / 256; };
        std::vector<Point> boundary;
        const int perSide = 25;
        // Clockwise on screen from the top-left corner; corners included.
        const std::vector<std::pair<Point, Point>> sides = {{{left, top}, {right, top}},
                                                            {{right, top}, {right, bottom}},
                                                            {{right, bottom}, {left, bottom}},
                                                            {{left, bottom}, {left, top}}};
        for (const auto& side : sides) {
            std::vector<double> ts{0.0};
            for (int k = 1; k < perSide; ++k) ts.push_back(along(random));
            std::sort(ts.begin(), ts.end());
            for (double t : ts) {
                boundary.push_back({onGrid(side.first.x + (side.second.x - side.first.x) * t),
                                    onGrid(side.first.y + (side.second.y - side.first.y) * t)});
            }
        }
        const Point centre{onGrid(left + (right - left) * (0.2 + 0.6 * along(random))),
                           onGrid(top + (bottom - top) * (0.2 + 0.6 * along(random)))};
        std::vector<Triangle> fan;
        for (size_t k = 0; k < boundary.size(); ++k) {
            fan.push_back(Shuffled(centre, boundary[k], boundary[(k + 1) % boundary.size()], random));
        }
        ASSERT_EQ(fan.size(), 100u);
        for (const RasterPath path : kAllPaths) {
            EXPECT_EQ(Draw(fan, path), OnceEach(-7, 2, 45, 39)) << "round " << round << ", " << PathName(path);
        }
    }
}

// --- clip rectangle and tiles ------------------------------------------------

PixelCounts Restricted(const PixelCounts& counts, const RasterRect& rect) {
    PixelCounts inside;
    for (const auto& [pixel, count] : counts) {
        if (pixel.first >= rect.x0 && pixel.first < rect.x1 && pixel.second >= rect.y0 && pixel.second < rect.y1) {
            inside[pixel] = count;
        }
    }
    return inside;
}

// The clip rectangle (odd edges) cuts pixels, not quads: a quad at its
// border carries only the inside pixels. Each tile gets its own share, with
// quads inside the tile, and the tiles together make the clipped triangle.
TEST(TriangleRasterTest, ClipRectangleAndTilesSplitCoverageExactly) {
    const Triangle triangles[] = {{{{-20.3, 3.7}, {90.6, -11.2}, {31.1, 77.9}}},  // larger than the quad path takes
                                  {{{3.3, 1.7}, {60.6, 9.2}, {21.1, 50.9}}}};
    const RasterRect clip{5, 3, 61, 47};
    for (const Triangle& triangle : triangles) {
        const PixelCounts expected = Restricted(ReferenceCoverage(triangle, {-40, -40, 120, 120}), clip);
        ASSERT_GT(expected.size(), 1000u);
        for (const RasterPath path : kAllPaths) {
            SCOPED_TRACE(PathName(path));
            EXPECT_EQ(Draw({triangle}, clip, kWholeArea, path), expected);
            PixelCounts tiled;
            const int tileSize = 16;
            for (int ty = -64; ty < 128; ty += tileSize) {
                for (int tx = -64; tx < 128; tx += tileSize) {
                    const RasterRect tile{tx, ty, tx + tileSize, ty + tileSize};
                    const std::vector<RasterQuad> quads = RasterizeQuads(triangle, clip, tile, path);
                    for (const RasterQuad& quad : quads) {
                        EXPECT_TRUE(quad.x >= tile.x0 && quad.x + 2 <= tile.x1 && quad.y >= tile.y0 &&
                                    quad.y + 2 <= tile.y1);
                    }
                    PixelCounts share;
                    AddCoverage(quads, &share);
                    EXPECT_EQ(share, Restricted(expected, tile));
                    AddCoverage(quads, &tiled);
                }
            }
            EXPECT_EQ(tiled, expected);
        }
    }
}

// Both paths emit the same quads, with the same coverage, in the same
// order, for small and large triangles clipped anywhere.
TEST(TriangleRasterTest, SpanAndQuadPathsEmitIdenticalQuads) {
    std::mt19937 random(29);
    std::uniform_int_distribution<int> coordinate(-4 * 256, 36 * 256);
    std::uniform_int_distribution<int> clipEdge(-2, 34);
    for (int i = 0; i < 500; ++i) {
        Triangle triangle;
        for (Point& p : triangle.v) p = {coordinate(random) / 256.0, coordinate(random) / 256.0};
        const int x0 = clipEdge(random), y0 = clipEdge(random);
        const RasterRect clip{x0, y0, x0 + 1 + clipEdge(random) / 2, y0 + 1 + clipEdge(random) / 2};
        const std::vector<RasterQuad> spans = RasterizeQuads(triangle, clip, kWholeArea, RasterPath::kSpans);
        const std::vector<RasterQuad> tests = RasterizeQuads(triangle, clip, kWholeArea, RasterPath::kQuadTests);
        ASSERT_EQ(spans.size(), tests.size()) << "triangle " << i;
        for (size_t q = 0; q < spans.size(); ++q) {
            ASSERT_TRUE(spans[q].x == tests[q].x && spans[q].y == tests[q].y && spans[q].coverage == tests[q].coverage)
                << "triangle " << i << " quad " << q;
        }
    }
}

// A partly covered quad still stands for four pixels: its coverage bits
// say which, with bit i = pixel (x + (i & 1), y + (i >> 1)).
TEST(TriangleRasterTest, QuadCoverageBitsNamePixels) {
    // Only pixel (3, 5) has its centre inside this small triangle.
    const Triangle triangle{{{2.75, 4.75}, {3.5, 4.75}, {2.75, 5.5}}};
    const std::vector<RasterQuad> quads = RasterizeQuads(triangle, kWholeArea, kWholeArea);
    ASSERT_EQ(quads.size(), 1u);
    EXPECT_EQ(quads[0].x, 2);
    EXPECT_EQ(quads[0].y, 4);
    EXPECT_EQ(quads[0].coverage, 1u << 3);  // (2 + 1, 4 + 1)
}

// More quads than one batch: they arrive in several sink calls, in order.
TEST(TriangleRasterTest, LargeTriangleArrivesInBatches) {
    const Triangle triangle{{{0, 0}, {64, 0}, {0, 64}}};
    unsigned calls = 0, quads = 0;
    TriangleEdges edges;
    ASSERT_TRUE(SetupTriangleEdges(Vertex(triangle.v[0]), Vertex(triangle.v[1]), Vertex(triangle.v[2]), &edges));
    RasterizeTriangle(edges, kWholeArea, kWholeArea, [&](const RasterQuad*, unsigned count) {
        ++calls;
        quads += count;
    });
    EXPECT_GT(calls, 1u);
    // Covered: x, y >= 0 and x + y < 64 (the hypotenuse is a right edge).
    // Quad row k (pixel rows 2k, 2k + 1) then spans x < 64 - 2k: 32 - k quads.
    EXPECT_EQ(quads, 32u * 33u / 2u);
    EXPECT_EQ(Draw({triangle}), ReferenceCoverage(triangle, {-1, -1, 66, 66}));
}

// Binning: a tile the triangle covers is never refused; one beyond an edge is.
TEST(TriangleRasterTest, MayCoverRectIsConservativeAndRejectsTilesBeyondAnEdge) {
    TriangleEdges edges;
    ASSERT_TRUE(SetupTriangleEdges(Vertex({0, 0}), Vertex({64, 0}), Vertex({0, 64}), &edges));
    EXPECT_FALSE(TriangleMayCoverRect(edges, {48, 48, 64, 64}));  // x + y >= 96 there
    EXPECT_FALSE(TriangleMayCoverRect(edges, {70, 0, 80, 10}));   // outside the bounds
    EXPECT_TRUE(TriangleMayCoverRect(edges, {16, 16, 32, 32}));

    std::mt19937 random(23);
    std::uniform_int_distribution<int> coordinate(-10 * 256, 74 * 256);
    for (int i = 0; i < 300; ++i) {
        Triangle triangle;
        for (Point& p : triangle.v) p = {coordinate(random) / 256.0, coordinate(random) / 256.0};
        TriangleEdges t;
        if (!SetupTriangleEdges(Vertex(triangle.v[0]), Vertex(triangle.v[1]), Vertex(triangle.v[2]), &t)) continue;
        for (int ty = 0; ty < 64; ty += 8) {
            for (int tx = 0; tx < 64; tx += 8) {
                const RasterRect tile{tx, ty, tx + 8, ty + 8};
                if (!ReferenceCoverage(triangle, tile).empty()) {
                    ASSERT_TRUE(TriangleMayCoverRect(t, tile)) << "triangle " << i << " tile " << tx << "," << ty;
                }
            }
        }
    }
}

// --- range -----------------------------------------------------------------

// The pixels x + y < sum of [0, 64)^2 (the triangle's hypotenuse x + y ==
// sum has the interior above-left of it: a right edge, so centres on it
// are out).
PixelCounts BelowDiagonal(int sum, const RasterRect& area) {
    PixelCounts counts;
    for (int y = area.y0; y < area.y1; ++y) {
        for (int x = area.x0; x < area.x1; ++x) {
            if (x + y < sum) counts[{x, y}] = 1;
        }
    }
    return counts;
}

// Vertices at the guard band (+-8192) and far beyond are exact: a huge
// right triangle whose hypotenuse crosses the clip rectangle.
TEST(TriangleRasterTest, GuardBandAndLargerCoordinatesAreExact) {
    const RasterRect clip{0, 0, 64, 64};
    const struct {
        double corner;
        int sum;
    } cases[] = {{-8176, 32}, {-1000000, 33}, {-2097152 + 64, 31}};
    for (const auto& c : cases) {
        const double far = c.sum - c.corner;  // the hypotenuse x + y == sum
        const Triangle triangle{{{c.corner, c.corner}, {far, c.corner}, {c.corner, far}}};
        EXPECT_EQ(Draw({triangle}, clip), BelowDiagonal(c.sum, clip)) << "corner " << c.corner;
        EXPECT_EQ(Draw({Reversed(triangle)}, clip), BelowDiagonal(c.sum, clip)) << "corner " << c.corner;
    }
    // The largest coordinates accepted, with the clip rectangle at the far corner too.
    const double limit = kMaxRasterCoordinate;
    const Triangle extreme{{{-limit, -limit}, {limit, -limit}, {-limit, limit}}};
    EXPECT_EQ(Draw({extreme}, {-32, -32, 32, 32}), BelowDiagonal(0, {-32, -32, 32, 32}));
    const RasterRect farCorner{-2097152, -2097152, -2097152 + 16, -2097152 + 16};
    EXPECT_EQ(Draw({extreme}, farCorner, farCorner), OnceEach(-2097152, -2097152, -2097152 + 16, -2097152 + 16));
}

TEST(TriangleRasterTest, OutOfRangeNonFiniteAndDegenerateTrianglesAreRejected) {
    const float bad[] = {1e9f, -3e6f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()};
    TriangleEdges edges;
    for (float value : bad) {
        ScreenVertex a = Vertex({0, 0}), b = Vertex({10, 0}), c = Vertex({0, 10});
        c.x = value;
        EXPECT_FALSE(SetupTriangleEdges(a, b, c, &edges)) << value;
        b.y = value;
        EXPECT_FALSE(SetupTriangleEdges(b, a, c, &edges)) << value;
    }
    // Zero area, also after snapping to 1/256 pixel.
    EXPECT_FALSE(SetupTriangleEdges(Vertex({0, 0}), Vertex({5, 5}), Vertex({10, 10}), &edges));
    EXPECT_FALSE(SetupTriangleEdges(Vertex({0, 0}), Vertex({10, 0.001}), Vertex({20, 0}), &edges));
    // A triangle between pixel centres is accepted and simply draws nothing.
    EXPECT_TRUE(Draw({{{{0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}}}}).empty());
}

// Snapping rounds to the nearest 1/256 pixel.
TEST(TriangleRasterTest, SnapsToTheNearest256thOfAPixel) {
    EXPECT_EQ(SnapToSubPixel(1.0f), 256);
    EXPECT_EQ(SnapToSubPixel(-2.5f), -640);
    EXPECT_EQ(SnapToSubPixel(0.3f / 256.0f), 0);
    EXPECT_EQ(SnapToSubPixel(0.7f / 256.0f), 1);
    EXPECT_EQ(SnapToSubPixel(-0.7f / 256.0f), -1);
    // A left edge a hair right of a pixel centre snaps onto it: the centre
    // then lies on the edge, and the top-left rule draws it.
    const Triangle nudged{{{3.001, 0}, {6, 3}, {3.001, 6}}};  // left edge x = 3 after snapping
    PixelCounts counts = Draw({nudged});
    EXPECT_EQ(counts.count({3, 3}), 1u);
}

}  // namespace
}  // namespace soft9
