// BuildScreenPrimitives: trivial accept/reject by clip codes, homogeneous
// clipping, divide, viewport and culling (spec partC C.14-C.15; the order
// of work is the header's).
#include "core/geometry/screen_primitives.h"

#include "core/geometry/clip_polygon.h"
#include "core/sched/worker_pool.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

namespace soft9 {

namespace {

// The planes a primitive is clipped against, one bit each. Near, far and
// the w floor first: after them every vertex has w > 0, so the later
// planes work on ordinary points in front of the eye.
enum ClipPlaneBit : unsigned {
    kPlaneNear = 0,         // z >= 0
    kPlaneFar = 1,          // z <= w
    kPlaneMinimumW = 2,     // w >= kMinimumClipW
    kPlaneGuardLeft = 3,    // x and y: the guard band's edges, not the viewport's
    kPlaneGuardRight = 4,
    kPlaneGuardTop = 5,
    kPlaneGuardBottom = 6,
    kPlaneUser0 = 7,        // user clip planes 0..5
};
static_assert(kPlaneUser0 + kUserClipPlanes <= kMaxClipPlanes);

// z >= 0 and z <= w already imply w >= 0; the clip-space origin (and
// vertices made by clipping through it) has w == 0, which cannot be
// divided. This floor keeps every clipped vertex's 1/w finite; a real
// projection's w is at least its near distance inside the volume, far
// above it (partC C.14 [INTERPRET]: "always clip against w > 0").
constexpr float kMinimumClipW = 1.0e-6f;

// partC C.15: sx = X + (1 + x/w) W/2, sy = Y + (1 - y/w) H/2 (y flips:
// the screen's y grows downwards), sz = MinZ + z/w (MaxZ - MinZ).
struct ViewportMapping {
    float left, top, halfWidth, halfHeight, minZ, depthRange;

    explicit ViewportMapping(const D3DVIEWPORT9& viewport)
        : left(static_cast<float>(viewport.X)),
          top(static_cast<float>(viewport.Y)),
          halfWidth(static_cast<float>(viewport.Width) * 0.5f),
          halfHeight(static_cast<float>(viewport.Height) * 0.5f),
          minZ(viewport.MinZ),
          depthRange(viewport.MaxZ - viewport.MinZ) {}
};

// Writes the screen position and varyings; false when the position is not
// finite (a NaN or infinite input, or w == 0 with clipping off), which no
// rasterizer can draw.
bool ToScreen(const ProcessedVertex& vertex, const ViewportMapping& mapping, ScreenVertex* screen) {
    const Vec4& p = vertex.position;
    const float rhw = 1.0f / p.w;
    screen->x = mapping.left + (1.0f + p.x * rhw) * mapping.halfWidth;
    screen->y = mapping.top + (1.0f - p.y * rhw) * mapping.halfHeight;
    screen->z = mapping.minZ + p.z * rhw * mapping.depthRange;
    screen->rhw = rhw;
    std::memcpy(screen->varyings, vertex.varyings, sizeof(screen->varyings));
    return std::isfinite(screen->x) && std::isfinite(screen->y) && std::isfinite(screen->z) &&
           std::isfinite(screen->rhw);
}

// Pre-transformed (XYZRHW) vertices: the position already is the screen
// position, so nothing is divided or mapped. Nor are they clipped: partC
// C.14.4 says Direct3D does not clip transformed vertices (outside
// ProcessVertices output); C.14.5's back-transform clipping is optional
// (D3DPMISCCAPS_CLIPTLVERTS). x and y outside the viewport are left to the
// rasterizer's scissor.
void CopyScreen(const ProcessedVertex& vertex, ScreenVertex* screen) {
    screen->x = vertex.position.x;
    screen->y = vertex.position.y;
    screen->z = vertex.position.z;
    screen->rhw = vertex.position.w;
    std::memcpy(screen->varyings, vertex.varyings, sizeof(screen->varyings));
}

// Twice the signed screen area. The screen's y points down, so a positive
// value is a triangle whose vertices run clockwise as seen on the screen.
// Double so that the sign of a thin triangle with far-apart guard-band
// coordinates is still right.
double SignedArea2(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c) {
    const double abx = static_cast<double>(b.x) - a.x, aby = static_cast<double>(b.y) - a.y;
    const double acx = static_cast<double>(c.x) - a.x, acy = static_cast<double>(c.y) - a.y;
    return abx * acy - acx * aby;
}

// D3DCULL (learn.microsoft.com/windows/win32/direct3d9/d3dcull):
// D3DCULL_CW culls back faces with clockwise vertices, D3DCULL_CCW those
// with counterclockwise vertices; front faces are clockwise ("Face and
// Vertex Normal Vectors (Direct3D 9)"), hence the default CCW. Values other
// than CW and CCW cull nothing, as NONE. A zero-area triangle is dropped
// in every mode: it covers no pixel center, and it has no winding to give
// two-sided stencil or VFACE.
bool IsCulled(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, DWORD cullMode) {
    const double area2 = SignedArea2(a, b, c);
    if (!(area2 != 0.0)) return true;
    if (cullMode == D3DCULL_CW) return area2 > 0.0;
    if (cullMode == D3DCULL_CCW) return area2 < 0.0;
    return false;
}

// A corner of a triangle that is not clipped, on the screen: false when it
// has no screen position (w <= 0 with clipping off, or not finite), which
// drops the triangle.
bool MapUnclippedToScreen(const ProcessedVertex& vertex, const GeometrySettings& settings,
                          const ViewportMapping& mapping, ScreenVertex* screen) {
    if (settings.pretransformed) {
        CopyScreen(vertex, screen);
        return true;
    }
    // D3DRS_CLIPPING FALSE: nothing is clipped, but a vertex with w <= 0 has
    // no screen position.
    if (!settings.clipping && !(vertex.position.w > 0.0f)) return false;
    return ToScreen(vertex, mapping, screen);
}

// The corner (0..cornerCount-1) the assembler named as provoking.
int ProvokingCorner(const AssembledPrimitive& primitive, unsigned cornerCount) {
    for (unsigned corner = 0; corner < cornerCount; ++corner) {
        if (primitive.vertex[corner] == primitive.provoking) return static_cast<int>(corner);
    }
    return 0;
}

// The planes a primitive is clipped against (ClipPlaneBit order), in clip
// space, and which of them are on.
class ClipPlaneSet {
public:
    ClipPlaneSet(const GeometrySettings& settings, const ViewportMapping& mapping) {
        Make(settings, mapping);
#if defined(__SSE2__)
        MakeGroups();
#endif
    }

    const ClipPlane* Planes() const { return planes_; }

    // Bit p set when the position is outside plane p (NaN counts as
    // outside).
    uint32_t OutsideMask(const Vec4& position) const {
#if defined(__SSE2__)
        // Four planes per group, one per lane, each lane's distance with
        // PlaneDistance's operations in its order: (((x cx + y cy) + z cz)
        // + w cw) + constant. CMPGEPS is false for NaN, as the scalar test.
        const __m128 x = _mm_set1_ps(position.x), y = _mm_set1_ps(position.y), z = _mm_set1_ps(position.z),
                     w = _mm_set1_ps(position.w);
        uint32_t inside = 0;
        for (unsigned group = 0; group < activeGroups_; ++group) {
            const PlaneGroup& g = groups_[group];
            __m128 distance = _mm_add_ps(_mm_mul_ps(x, _mm_load_ps(g.x)), _mm_mul_ps(y, _mm_load_ps(g.y)));
            distance = _mm_add_ps(distance, _mm_mul_ps(z, _mm_load_ps(g.z)));
            distance = _mm_add_ps(distance, _mm_mul_ps(w, _mm_load_ps(g.w)));
            distance = _mm_add_ps(distance, _mm_load_ps(g.constant));
            inside |= static_cast<uint32_t>(_mm_movemask_ps(_mm_cmpge_ps(distance, _mm_setzero_ps()))) << (4 * group);
        }
        return ~inside & activePlanes_;
#else
        uint32_t mask = 0;
        for (uint32_t active = activePlanes_; active != 0; active &= active - 1) {
            const unsigned plane = static_cast<unsigned>(__builtin_ctz(active));
            if (!(PlaneDistance(planes_[plane], position) >= 0.0f)) mask |= 1u << plane;
        }
        return mask;
#endif
    }

private:
    // The guard band in clip space: sx >= guardBandLeft is
    // X + (1 + x/w) W/2 >= left, i.e. x/w >= 2 (left - X) / W - 1, i.e.
    // x - a w >= 0 for w > 0 (the near and w planes come first); likewise
    // for the other three edges with the y flip. A guard band narrower than
    // the viewport is widened to it: the x/y planes never cut inside the
    // view volume.
    void Make(const GeometrySettings& settings, const ViewportMapping& mapping) {
        float left = -1.0f, right = 1.0f, top = 1.0f, bottom = -1.0f;  // in x/w and y/w
        if (mapping.halfWidth > 0.0f) {
            left = std::fmin(-1.0f, (settings.guardBandLeft - mapping.left) / mapping.halfWidth - 1.0f);
            right = std::fmax(1.0f, (settings.guardBandRight - mapping.left) / mapping.halfWidth - 1.0f);
        }
        if (mapping.halfHeight > 0.0f) {
            top = std::fmax(1.0f, 1.0f - (settings.guardBandTop - mapping.top) / mapping.halfHeight);
            bottom = std::fmin(-1.0f, 1.0f - (settings.guardBandBottom - mapping.top) / mapping.halfHeight);
        }
        planes_[kPlaneNear] = {{0.0f, 0.0f, 1.0f, 0.0f}, 0.0f};
        planes_[kPlaneFar] = {{0.0f, 0.0f, -1.0f, 1.0f}, 0.0f};
        planes_[kPlaneMinimumW] = {{0.0f, 0.0f, 0.0f, 1.0f}, -kMinimumClipW};
        planes_[kPlaneGuardLeft] = {{1.0f, 0.0f, 0.0f, -left}, 0.0f};
        planes_[kPlaneGuardRight] = {{-1.0f, 0.0f, 0.0f, right}, 0.0f};
        planes_[kPlaneGuardTop] = {{0.0f, -1.0f, 0.0f, top}, 0.0f};
        planes_[kPlaneGuardBottom] = {{0.0f, 1.0f, 0.0f, -bottom}, 0.0f};
        activePlanes_ = (1u << kPlaneUser0) - 1;
        for (unsigned plane = 0; plane < kUserClipPlanes; ++plane) {
            planes_[kPlaneUser0 + plane] = {settings.userClipPlanes[plane], 0.0f};
            if (settings.userClipPlaneMask & (1u << plane)) activePlanes_ |= 1u << (kPlaneUser0 + plane);
        }
    }

#if defined(__SSE2__)
    // planes_ by component, four planes a group (OutsideMask).
    void MakeGroups() {
        for (unsigned plane = 0; plane < kMaxClipPlanes; ++plane) {
            PlaneGroup& g = groups_[plane / 4];
            const unsigned lane = plane % 4;
            g.x[lane] = planes_[plane].coefficients.x;
            g.y[lane] = planes_[plane].coefficients.y;
            g.z[lane] = planes_[plane].coefficients.z;
            g.w[lane] = planes_[plane].coefficients.w;
            g.constant[lane] = planes_[plane].constant;
        }
        activeGroups_ = activePlanes_ == 0 ? 0 : (32u - static_cast<unsigned>(__builtin_clz(activePlanes_)) + 3) / 4;
    }
    struct alignas(16) PlaneGroup {
        float x[4], y[4], z[4], w[4], constant[4];
    };
    PlaneGroup groups_[kMaxClipPlanes / 4]{};
    unsigned activeGroups_ = 0;
#endif

    ClipPlane planes_[kMaxClipPlanes]{};
    uint32_t activePlanes_ = 0;
};

// Where the builder finds the ScreenVertex a processed vertex already has
// in the output: screenIndex[processed - base] for processed vertices in
// [base, base + span), or nowhere (every corner maps on its own).
struct VertexSharing {
    uint32_t* screenIndex = nullptr;
    uint32_t base = 0;
    std::vector<uint32_t>* inOutput = nullptr;  // the processed vertices whose entry is set
};

class ScreenPrimitiveBuilder {
public:
    ScreenPrimitiveBuilder(const ProcessedVertex* vertices, const uint32_t* order, const GeometrySettings& settings,
                           const ScreenVertexCache& codes, VertexSharing sharing, ScreenPrimitives* out)
        : vertices_(vertices), order_(order), settings_(settings), mapping_(settings.viewport),
          planes_(settings, mapping_), out_(out), clipCodes_(codes.clipCodes.data()),
          outside_(codes.outside.data()), sharing_(sharing) {}

    // Unclipped triangles name these screen vertices of the processed
    // vertices (PrepareScreenVertexCodesAndShared) instead of making their own.
    void UseSharedVertices(const ScreenVertex* shared, const uint8_t* valid) {
        shared_ = shared;
        sharedValid_ = valid;
    }

    void Point(const AssembledPrimitive& primitive) {
        const ProcessedVertex& vertex = Corner(primitive, 0);
        ScreenVertex screen;
        if (settings_.pretransformed) {
            CopyScreen(vertex, &screen);
        } else {
            // No guard band for points: a point whose center is outside the
            // volume or a user plane is dropped, sprite and all.
            if (settings_.clipping && ClipCodes(vertex.position, settings_) != 0) return;
            if (!(vertex.position.w > 0.0f) || !ToScreen(vertex, mapping_, &screen)) return;
        }
        const uint32_t index = Append(screen);
        out_->primitives.push_back({{index, index, index}, index});
    }

    void Line(const AssembledPrimitive& primitive) {
        const int provoking = ProvokingCorner(primitive, 2);
        const ProcessedVertex* corners[2] = {&Corner(primitive, 0), &Corner(primitive, 1)};
        ScreenVertex screen[2];
        int cornerOf[2] = {0, 1};
        if (settings_.pretransformed) {
            CopyScreen(*corners[0], &screen[0]);
            CopyScreen(*corners[1], &screen[1]);
        } else if (!settings_.clipping) {
            if (!(corners[0]->position.w > 0.0f) || !(corners[1]->position.w > 0.0f)) return;
            if (!ToScreen(*corners[0], mapping_, &screen[0]) || !ToScreen(*corners[1], mapping_, &screen[1])) return;
        } else {
            if ((ClipCodes(corners[0]->position, settings_) & ClipCodes(corners[1]->position, settings_)) != 0) return;
            const uint32_t outside0 = planes_.OutsideMask(corners[0]->position);
            const uint32_t outside1 = planes_.OutsideMask(corners[1]->position);
            if ((outside0 & outside1) != 0) return;
            ClipVertex a{*corners[0], 0}, b{*corners[1], 1};
            if ((outside0 | outside1) != 0 && !ClipLineToPlanes(&a, &b, planes_.Planes(), outside0 | outside1)) return;
            if (!ToScreen(a.vertex, mapping_, &screen[0]) || !ToScreen(b.vertex, mapping_, &screen[1])) return;
            cornerOf[0] = a.corner;
            cornerOf[1] = b.corner;
        }
        // Lines are never culled.
        const uint32_t first = Append(screen[0]);
        const uint32_t second = Append(screen[1]);
        uint32_t provokingIndex;
        if (cornerOf[0] == provoking) {
            provokingIndex = first;
        } else if (cornerOf[1] == provoking) {
            provokingIndex = second;
        } else {
            provokingIndex = AppendProvoking(screen[0], *corners[provoking]);
        }
        out_->primitives.push_back({{first, second, second}, provokingIndex});
    }

    // Inlined into the loops over a piece's triangles (a call per triangle
    // and its register saves cost about a tenth of the work).
    [[gnu::always_inline]] void Triangle(const AssembledPrimitive& primitive) {
        const int provoking = ProvokingCorner(primitive, 3);
        const uint32_t processed[3] = {order_[primitive.vertex[0]], order_[primitive.vertex[1]],
                                       order_[primitive.vertex[2]]};
        if (!settings_.pretransformed && settings_.clipping) {
            // Trivial reject against the real view volume: a triangle wholly
            // past x = w is gone even when the guard band holds it.
            const DWORD* codes = clipCodes_;
            if ((codes[processed[0]] & codes[processed[1]] & codes[processed[2]]) != 0) return;
            const uint32_t* outside = outside_;
            if ((outside[processed[0]] & outside[processed[1]] & outside[processed[2]]) != 0) return;
            const uint32_t clipMask = outside[processed[0]] | outside[processed[1]] | outside[processed[2]];
            if (clipMask != 0) {
                ClippedTriangle(primitive, provoking, clipMask);
                return;
            }
            // Trivial accept: inside near, far and the guard band.
        }
        if (shared_) {
            // sharedValid holds 0 or 1: one AND instead of three tests.
            if ((sharedValid_[processed[0]] & sharedValid_[processed[1]] & sharedValid_[processed[2]]) == 0) return;
            if (IsCulled(shared_[processed[0]], shared_[processed[1]], shared_[processed[2]], settings_.cullMode)) return;
            const uint32_t index[3] = {kSharedScreenVertex + processed[0], kSharedScreenVertex + processed[1],
                                       kSharedScreenVertex + processed[2]};
            out_->primitives.push_back({{index[0], index[1], index[2]}, index[provoking]});
            return;
        }
        // Each corner maps to the screen on its own, so a corner another
        // triangle already put in the output is taken from there.
        ScreenVertex computed[3];
        const ScreenVertex* screen[3];
        for (unsigned i = 0; i < 3; ++i) {
            const uint32_t index = SharedIndex(processed[i]);
            if (index != ScreenVertexCache::kNone) {
                screen[i] = &out_->vertices[index];
                continue;
            }
            if (!MapToScreen(vertices_[processed[i]], &computed[i])) return;
            screen[i] = &computed[i];
        }
        if (IsCulled(*screen[0], *screen[1], *screen[2], settings_.cullMode)) return;
        uint32_t index[3];
        for (unsigned i = 0; i < 3; ++i) {
            index[i] = SharedIndex(processed[i]);
            if (index[i] != ScreenVertexCache::kNone) continue;
            index[i] = Append(computed[i]);  // `screen` may dangle from here on
            Share(processed[i], index[i]);
        }
        out_->primitives.push_back({{index[0], index[1], index[2]}, index[provoking]});
    }

private:
    uint32_t SharedIndex(uint32_t processed) const {
        return sharing_.screenIndex ? sharing_.screenIndex[processed - sharing_.base] : ScreenVertexCache::kNone;
    }

    void Share(uint32_t processed, uint32_t index) {
        if (!sharing_.screenIndex) return;
        sharing_.screenIndex[processed - sharing_.base] = index;
        sharing_.inOutput->push_back(processed);
    }

    bool MapToScreen(const ProcessedVertex& vertex, ScreenVertex* screen) const {
        return MapUnclippedToScreen(vertex, settings_, mapping_, screen);
    }

    // A triangle that crosses a clip plane: clipped to a polygon whose
    // vertices are its own.
    void ClippedTriangle(const AssembledPrimitive& primitive, int provoking, uint32_t clipMask) {
        const ProcessedVertex* corners[3] = {&Corner(primitive, 0), &Corner(primitive, 1), &Corner(primitive, 2)};
        ScreenVertex screen[kMaxClipPolygonVertices];
        int cornerOf[kMaxClipPolygonVertices] = {0, 1, 2};
        ClipVertex polygon[kMaxClipPolygonVertices];
        for (unsigned i = 0; i < 3; ++i) polygon[i] = {*corners[i], static_cast<int>(i)};
        const unsigned count = ClipPolygonToPlanes(polygon, 3, planes_.Planes(), clipMask);
        if (count == 0) return;
        for (unsigned i = 0; i < count; ++i) {
            if (!ToScreen(polygon[i].vertex, mapping_, &screen[i])) return;
            cornerOf[i] = polygon[i].corner;
        }
        EmitFan(screen, cornerOf, count, provoking, *corners[provoking]);
    }

    const ProcessedVertex& Corner(const AssembledPrimitive& primitive, unsigned corner) const {
        return vertices_[order_[primitive.vertex[corner]]];
    }

    uint32_t Append(const ScreenVertex& vertex) {
        out_->vertices.push_back(vertex);
        return static_cast<uint32_t>(out_->vertices.size() - 1);
    }

    // Clipping removed the provoking corner: flat shading still needs its
    // colors, so they ride on a vertex of their own (at a position of the
    // clipped primitive, so the vertex is harmless to anyone who reads it).
    uint32_t AppendProvoking(const ScreenVertex& position, const ProcessedVertex& provoking) {
        ScreenVertex vertex = position;
        std::memcpy(vertex.varyings, provoking.varyings, sizeof(vertex.varyings));
        return Append(vertex);
    }

    // The clipped polygon as the fan (0, i, i + 1): each triangle keeps the
    // polygon's vertex order, hence the original winding, and each is
    // culled by its own screen winding. Every triangle gets the same
    // provoking vertex.
    void EmitFan(const ScreenVertex* screen, const int* cornerOf, unsigned count, int provoking,
                 const ProcessedVertex& provokingVertex) {
        bool kept[kMaxClipPolygonVertices] = {};
        bool anyKept = false;
        for (unsigned i = 1; i + 1 < count; ++i) {
            kept[i] = !IsCulled(screen[0], screen[i], screen[i + 1], settings_.cullMode);
            anyKept = anyKept || kept[i];
        }
        if (!anyKept) return;

        const uint32_t base = static_cast<uint32_t>(out_->vertices.size());
        uint32_t provokingIndex = UINT32_MAX;
        for (unsigned i = 0; i < count; ++i) {
            Append(screen[i]);
            if (cornerOf[i] == provoking) provokingIndex = base + i;
        }
        if (provokingIndex == UINT32_MAX) provokingIndex = AppendProvoking(screen[0], provokingVertex);
        for (unsigned i = 1; i + 1 < count; ++i) {
            if (kept[i]) out_->primitives.push_back({{base, base + i, base + i + 1}, provokingIndex});
        }
    }

    const ProcessedVertex* vertices_;
    const uint32_t* order_;
    const GeometrySettings& settings_;
    ViewportMapping mapping_;
    ClipPlaneSet planes_;
    ScreenPrimitives* out_;
    const DWORD* clipCodes_;
    const uint32_t* outside_;
    VertexSharing sharing_;
    const ScreenVertex* shared_ = nullptr;
    const uint8_t* sharedValid_ = nullptr;
};

}  // namespace

// Processed vertices per task when their clip codes are spread over the workers.
constexpr size_t kCodesPerTask = 8192;

void PrepareScreenVertexCodes(const ProcessedVertex* vertices, size_t vertexCount, const GeometrySettings& settings,
                              ScreenVertexCache* cache) {
    if (settings.pretransformed || !settings.clipping || cache->clipCodes.size() == vertexCount) return;
    cache->clipCodes.resize(vertexCount);
    cache->outside.resize(vertexCount);
    const ClipPlaneSet planes(settings, ViewportMapping(settings.viewport));
    const auto codeRange = [&](unsigned task) {
        const size_t first = size_t(task) * kCodesPerTask, stop = std::min(vertexCount, first + kCodesPerTask);
        for (size_t i = first; i < stop; ++i) {
            cache->clipCodes[i] = ClipCodes(vertices[i].position, settings);
            cache->outside[i] = planes.OutsideMask(vertices[i].position);
        }
    };
    WorkerPool::Instance().ParallelFor(unsigned((vertexCount + kCodesPerTask - 1) / kCodesPerTask), codeRange);
}

void PrepareScreenVertexCodesAndShared(const ProcessedVertex* vertices, size_t vertexCount,
                                       const GeometrySettings& settings, ScreenVertexCache* cache) {
    // The codes as PrepareScreenVertexCodes skips them; shared vertices
    // unless made already (or too many to name: shared indices are
    // kSharedScreenVertex + the processed vertex, and a draw of more
    // vertices than that, never seen: 400 GB of them, keeps its own).
    const bool codes = !settings.pretransformed && settings.clipping && cache->clipCodes.size() != vertexCount;
    const bool shared = vertexCount != 0 && vertexCount <= kSharedScreenVertex && cache->shared.size() != vertexCount;
    if (!codes && !shared) return;
    if (codes) {
        cache->clipCodes.resize(vertexCount);
        cache->outside.resize(vertexCount);
    }
    if (shared) {
        cache->shared.resize(vertexCount);
        cache->sharedValid.resize(vertexCount);
    }
    const ViewportMapping mapping(settings.viewport);
    const ClipPlaneSet planes(settings, mapping);
    DWORD* const clipCodes = cache->clipCodes.data();
    uint32_t* const outside = cache->outside.data();
    ScreenVertex* const screen = cache->shared.data();
    uint8_t* const valid = cache->sharedValid.data();
    // The loop for each choice of passes, without a test per vertex.
    const auto run = [&](auto withCodes, auto withShared) {
        WorkerPool::Instance().ParallelFor(unsigned((vertexCount + kCodesPerTask - 1) / kCodesPerTask),
                                           [&](unsigned task) {
            const size_t first = size_t(task) * kCodesPerTask, stop = std::min(vertexCount, first + kCodesPerTask);
            for (size_t i = first; i < stop; ++i) {
                if constexpr (decltype(withCodes)::value) {
                    clipCodes[i] = ClipCodes(vertices[i].position, settings);
                    outside[i] = planes.OutsideMask(vertices[i].position);
                }
                if constexpr (decltype(withShared)::value)
                    valid[i] = MapUnclippedToScreen(vertices[i], settings, mapping, &screen[i]);
            }
        });
    };
    if (codes && shared) {
        run(std::true_type{}, std::true_type{});
    } else if (codes) {
        run(std::true_type{}, std::false_type{});
    } else {
        run(std::false_type{}, std::true_type{});
    }
}

namespace {

void StartOutput(PrimitiveClass primitiveClass, size_t primitiveCount, ScreenPrimitives* out) {
    out->primitiveClass = primitiveClass;
    out->vertices.clear();
    out->primitives.clear();
    const size_t cornerCount =
        primitiveClass == PrimitiveClass::kPoint ? 1 : primitiveClass == PrimitiveClass::kLine ? 2 : 3;
    out->vertices.reserve(primitiveCount * cornerCount);
    out->primitives.reserve(primitiveCount);
}

}  // namespace

void BuildScreenPrimitives(const ProcessedVertex* vertices, size_t vertexCount, const uint32_t* order,
                           const AssembledPrimitive* primitives, size_t primitiveCount, PrimitiveClass primitiveClass,
                           const GeometrySettings& settings, ScreenPrimitives* out, ScreenVertexCache* cache) {
    StartOutput(primitiveClass, primitiveCount, out);
    if (primitiveClass == PrimitiveClass::kTriangle) PrepareScreenVertexCodes(vertices, vertexCount, settings, cache);
    // The previous output's vertices are gone: forget where they were.
    if (cache->screenIndex.size() != vertexCount) {
        cache->screenIndex.assign(vertexCount, ScreenVertexCache::kNone);
        cache->inOutput.clear();
    }
    for (uint32_t vertex : cache->inOutput) cache->screenIndex[vertex] = ScreenVertexCache::kNone;
    cache->inOutput.clear();

    ScreenPrimitiveBuilder builder(vertices, order, settings, *cache,
                                   VertexSharing{cache->screenIndex.data(), 0, &cache->inOutput}, out);
    for (size_t i = 0; i < primitiveCount; ++i) {
        switch (primitiveClass) {
        case PrimitiveClass::kPoint: builder.Point(primitives[i]); break;
        case PrimitiveClass::kLine: builder.Line(primitives[i]); break;
        case PrimitiveClass::kTriangle: builder.Triangle(primitives[i]); break;
        }
    }
}

void BuildScreenTrianglePiece(const ProcessedVertex* vertices, size_t vertexCount, const uint32_t* order,
                              const AssembledPrimitive* primitives, size_t primitiveCount,
                              const GeometrySettings& settings, const ScreenVertexCache& codes, ScreenPrimitives* out) {
    StartOutput(PrimitiveClass::kTriangle, primitiveCount, out);
    if (primitiveCount == 0) return;
    // The draw's shared screen vertices, when they were made (for every
    // processed vertex, so for every one the piece names).
    if (vertexCount != 0 && codes.shared.size() == vertexCount) {
        ScreenPrimitiveBuilder builder(vertices, order, settings, codes, VertexSharing{}, out);
        builder.UseSharedVertices(codes.shared.data(), codes.sharedValid.data());
        for (size_t i = 0; i < primitiveCount; ++i) builder.Triangle(primitives[i]);
        return;
    }
    // Otherwise the piece's triangles share screen vertices through a table
    // over the span of processed vertices the piece uses, kept per thread
    // (all kNone between pieces: the entries set are reset after the
    // piece). A piece whose span is too wide for the table maps every
    // corner on its own: the values are the same, there are only more.
    uint32_t lowest = UINT32_MAX, highest = 0;
    for (size_t i = 0; i < primitiveCount; ++i) {
        const uint32_t* corner = primitives[i].vertex;
        lowest = std::min({lowest, order[corner[0]], order[corner[1]], order[corner[2]]});
        highest = std::max({highest, order[corner[0]], order[corner[1]], order[corner[2]]});
    }
    constexpr uint32_t kMaxSharedSpan = 1u << 18;
    thread_local std::vector<uint32_t> screenIndex;
    thread_local std::vector<uint32_t> inOutput;
    VertexSharing sharing;
    if (highest - lowest < kMaxSharedSpan) {
        const size_t span = size_t(highest - lowest) + 1;
        if (screenIndex.size() < span) screenIndex.resize(span, ScreenVertexCache::kNone);
        inOutput.clear();
        sharing = VertexSharing{screenIndex.data(), lowest, &inOutput};
    }
    ScreenPrimitiveBuilder builder(vertices, order, settings, codes, sharing, out);
    for (size_t i = 0; i < primitiveCount; ++i) builder.Triangle(primitives[i]);
    if (sharing.screenIndex) {
        for (uint32_t processed : inOutput) screenIndex[processed - lowest] = ScreenVertexCache::kNone;
    }
}

void BuildScreenPrimitives(const ProcessedVertex* vertices, const uint32_t* order,
                           const std::vector<AssembledPrimitive>& primitives, PrimitiveClass primitiveClass,
                           const GeometrySettings& settings, ScreenPrimitives* out) {
    // The processed vertices the primitives reach.
    size_t vertexCount = 0;
    for (const AssembledPrimitive& primitive : primitives) {
        for (uint32_t position : primitive.vertex) vertexCount = std::max<size_t>(vertexCount, size_t(order[position]) + 1);
    }
    ScreenVertexCache cache;
    BuildScreenPrimitives(vertices, vertexCount, order, primitives.data(), primitives.size(), primitiveClass, settings,
                          out, &cache);
}

}  // namespace soft9
