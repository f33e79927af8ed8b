#include "core/raster/triangle_interpolants.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__SSE2__) && defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define SOFT9_PLANES_AVX 1
#include <immintrin.h>
#include <atomic>
#else
#define SOFT9_PLANES_AVX 0
#endif

namespace soft9 {
namespace {

// Plane equations through three vertices at the snapped positions, solved
// in double and stored relative to the integer origin pixel.
class PlaneSolver {
public:
    PlaneSolver(const TriangleEdges& edges, int32_t originX, int32_t originY) {
        const double scale = 1.0 / static_cast<double>(kSubPixelScale);
        const double x0 = static_cast<double>(edges.x[0]) * scale, y0 = static_cast<double>(edges.y[0]) * scale;
        dx1_ = static_cast<double>(edges.x[1]) * scale - x0;
        dy1_ = static_cast<double>(edges.y[1]) * scale - y0;
        dx2_ = static_cast<double>(edges.x[2]) * scale - x0;
        dy2_ = static_cast<double>(edges.y[2]) * scale - y0;
        // Not zero: SetupTriangleEdges rejects triangles of zero snapped area.
        inverseDeterminant_ = 1.0 / (dx1_ * dy2_ - dx2_ * dy1_);
        originOffsetX_ = originX - x0;
        originOffsetY_ = originY - y0;
    }

    // The plane with value a0, a1, a2 at the three vertices. Equal values
    // give zero gradients and exactly that value.
    AttributePlane Solve(double a0, double a1, double a2) const {
        const double da1 = a1 - a0, da2 = a2 - a0;
        const double ddx = (da1 * dy2_ - da2 * dy1_) * inverseDeterminant_;
        const double ddy = (da2 * dx1_ - da1 * dx2_) * inverseDeterminant_;
        return {static_cast<float>(a0 + ddx * originOffsetX_ + ddy * originOffsetY_), static_cast<float>(ddx),
                static_cast<float>(ddy)};
    }

#if defined(__SSE2__)
    // Two planes at once, one per lane (first, second), with Solve's
    // operations in Solve's order: each lane's doubles and its rounding to
    // float are Solve's.
    void SolvePair(__m128d a0, __m128d a1, __m128d a2, AttributePlane* first, AttributePlane* second) const {
        const __m128d dx1 = _mm_set1_pd(dx1_), dy1 = _mm_set1_pd(dy1_), dx2 = _mm_set1_pd(dx2_),
                      dy2 = _mm_set1_pd(dy2_), inverse = _mm_set1_pd(inverseDeterminant_);
        const __m128d da1 = _mm_sub_pd(a1, a0), da2 = _mm_sub_pd(a2, a0);
        const __m128d ddx = _mm_mul_pd(_mm_sub_pd(_mm_mul_pd(da1, dy2), _mm_mul_pd(da2, dy1)), inverse);
        const __m128d ddy = _mm_mul_pd(_mm_sub_pd(_mm_mul_pd(da2, dx1), _mm_mul_pd(da1, dx2)), inverse);
        const __m128d atOrigin = _mm_add_pd(_mm_add_pd(a0, _mm_mul_pd(ddx, _mm_set1_pd(originOffsetX_))),
                                            _mm_mul_pd(ddy, _mm_set1_pd(originOffsetY_)));
        const __m128 at = _mm_cvtpd_ps(atOrigin), gx = _mm_cvtpd_ps(ddx), gy = _mm_cvtpd_ps(ddy);
        const __m128 pairs = _mm_unpacklo_ps(at, gx);  // at0, gx0, at1, gx1
        _mm_storel_pi(reinterpret_cast<__m64*>(&first->atOrigin), pairs);
        _mm_store_ss(&first->ddy, gy);
        _mm_storeh_pi(reinterpret_cast<__m64*>(&second->atOrigin), pairs);
        _mm_store_ss(&second->ddy, _mm_shuffle_ps(gy, gy, _MM_SHUFFLE(1, 1, 1, 1)));
    }
#endif

#if SOFT9_PLANES_AVX
    // Four planes at once, one per lane, with Solve's operations in Solve's
    // order (AVX's double lanes are IEEE operations lane by lane, and no
    // FMA is enabled, so nothing is fused): each lane's doubles and its
    // rounding to float are Solve's. Stores the four planes, 48 bytes, at
    // `out`; with Planes = 3 only the first three (36 bytes).
    template <unsigned Planes = 4>
    __attribute__((target("avx"), always_inline)) inline void SolveFour(__m256d a0, __m256d a1, __m256d a2,
                                                                           AttributePlane* out) const {
        const __m256d da1 = _mm256_sub_pd(a1, a0), da2 = _mm256_sub_pd(a2, a0);
        const __m256d inverse = _mm256_set1_pd(inverseDeterminant_);
        const __m256d ddx = _mm256_mul_pd(
            _mm256_sub_pd(_mm256_mul_pd(da1, _mm256_set1_pd(dy2_)), _mm256_mul_pd(da2, _mm256_set1_pd(dy1_))), inverse);
        const __m256d ddy = _mm256_mul_pd(
            _mm256_sub_pd(_mm256_mul_pd(da2, _mm256_set1_pd(dx1_)), _mm256_mul_pd(da1, _mm256_set1_pd(dx2_))), inverse);
        const __m256d atOrigin = _mm256_add_pd(_mm256_add_pd(a0, _mm256_mul_pd(ddx, _mm256_set1_pd(originOffsetX_))),
                                               _mm256_mul_pd(ddy, _mm256_set1_pd(originOffsetY_)));
        const __m128 at = _mm256_cvtpd_ps(atOrigin), gx = _mm256_cvtpd_ps(ddx), gy = _mm256_cvtpd_ps(ddy);
        // (at, gx, gy) per plane, plane after plane: 12 floats from the
        // three vectors of four.
        const __m128 low = _mm_unpacklo_ps(at, gx);   // at0 gx0 at1 gx1
        const __m128 high = _mm_unpackhi_ps(at, gx);  // at2 gx2 at3 gx3
        const __m128 first = _mm_shuffle_ps(low, _mm_shuffle_ps(gy, at, _MM_SHUFFLE(1, 1, 0, 0)),
                                            _MM_SHUFFLE(2, 0, 1, 0));  // at0 gx0 gy0 at1
        const __m128 second = _mm_shuffle_ps(_mm_shuffle_ps(gx, gy, _MM_SHUFFLE(1, 1, 1, 1)), high,
                                             _MM_SHUFFLE(1, 0, 2, 0));  // gx1 gy1 at2 gx2
        float* floats = &out->atOrigin;
        _mm_storeu_ps(floats, first);
        _mm_storeu_ps(floats + 4, second);
        if constexpr (Planes == 4) {
            const __m128 third = _mm_shuffle_ps(_mm_shuffle_ps(gy, high, _MM_SHUFFLE(2, 2, 2, 2)),
                                                _mm_shuffle_ps(high, gy, _MM_SHUFFLE(3, 3, 3, 3)),
                                                _MM_SHUFFLE(2, 0, 2, 0));  // gy2 at3 gx3 gy3
            _mm_storeu_ps(floats + 8, third);
        } else {
            static_assert(Planes == 3, "three or four planes");
            _mm_store_ss(floats + 8, _mm_movehl_ps(gy, gy));  // gy2
        }
    }
#endif

private:
    double dx1_, dy1_, dx2_, dy2_, inverseDeterminant_, originOffsetX_, originOffsetY_;
};
static_assert(sizeof(AttributePlane) == 3 * sizeof(float), "planes are three packed floats");

// Finite and positive: 0 < rhw <= FLT_MAX (false for NaN and infinities).
bool UsableRhw(float rhw) { return (rhw > 0.0f) & (rhw <= std::numeric_limits<float>::max()); }

#if !defined(__SSE2__)
float Component(const Vec4& v, unsigned component) {
    switch (component) {
        case 0: return v.x;
        case 1: return v.y;
        case 2: return v.z;
        default: return v.w;
    }
}
#endif

}  // namespace

void PrepareInterpolantTables(const InterpolantLayout& layout, TriangleInterpolants* out) {
    out->perspectiveCount = 0;
    out->constantCount = 0;
    // The active slots in increasing order, one set bit at a time, each
    // slot's four components together.
    for (uint32_t slots = layout.activeVaryings & ((1u << kVaryingCount) - 1); slots != 0; slots &= slots - 1) {
        const unsigned slot = static_cast<unsigned>(__builtin_ctz(slots));
        const bool flat = (layout.flatVaryings >> slot & 1u) != 0;
        uint8_t* components = flat ? out->constantComponent + out->constantCount
                                   : out->perspectiveComponent + out->perspectiveCount;
        for (unsigned component = 0; component < 4; ++component)
            components[component] = static_cast<uint8_t>(slot * 4 + component);
        (flat ? out->constantCount : out->perspectiveCount) += 4;
    }
}

namespace {

// The perspective weights of SetupTrianglePlanes. The rhw are positive and
// finite, the q in (0, 1] (or +0 where a quotient underflows), 1 otherwise:
// no NaN and no -0, where a plain comparison picks what fmax and fmin pick
// (without their calls).
inline void PerspectiveWeights(const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2, double* q) {
    q[0] = q[1] = q[2] = 1.0;
    // UsableRhw of the three, without a branch each.
    if (UsableRhw(v0.rhw) & UsableRhw(v1.rhw) & UsableRhw(v2.rhw)) {
        const double largest = std::max(std::max<double>(v0.rhw, v1.rhw), double(v2.rhw));
        q[0] = v0.rhw / largest;
        q[1] = v1.rhw / largest;
        q[2] = v2.rhw / largest;
    }
}

inline void FinishWeight(const double* q, TriangleInterpolants* out) {
    out->minimumWeight = static_cast<float>(0.5 * std::min(std::min(q[0], q[1]), q[2]));
    out->unitWeight = out->weight.atOrigin == 1.0f && out->weight.ddx == 0.0f && out->weight.ddy == 0.0f &&
                      out->minimumWeight < 1.0f;
}

inline void CopyConstants(const ScreenVertex& provoking, TriangleInterpolants* out) {
    for (unsigned j = 0; j < out->constantCount; j += 4) {
        const unsigned slot = out->constantComponent[j] >> 2;
        std::memcpy(&out->constant[j], &provoking.varyings[slot].x, 4 * sizeof(float));
    }
}

#if SOFT9_PLANES_AVX
bool CpuHasAvx() {
    __builtin_cpu_init();  // this may run before libgcc's own constructor
    return __builtin_cpu_supports("avx") != 0;
}

// Whether SetupTrianglePlanes takes its AVX form (UseTrianglePlanesAvx).
std::atomic<bool> g_planesAvx{CpuHasAvx()};

// SetupTrianglePlanes with four planes per solve: z, rhw and q together,
// then each slot's four components. The same values as the SSE2 form (each
// lane's operations are Solve's, in its order), in half the solves.
__attribute__((target("avx"))) void SetupTrianglePlanesAvx(const TriangleEdges& edges, const ScreenVertex& v0,
                                                          const ScreenVertex& v1, const ScreenVertex& v2,
                                                          const ScreenVertex& provoking, TriangleInterpolants* out) {
    out->originX = static_cast<int32_t>((edges.x[0] + kSubPixelScale / 2) >> kSubPixelBits);
    out->originY = static_cast<int32_t>((edges.y[0] + kSubPixelScale / 2) >> kSubPixelBits);
    const PlaneSolver solver(edges, out->originX, out->originY);
    double q[3];
    PerspectiveWeights(v0, v1, v2, q);
    // z, rhw and weight lie one after another (z's three floats, rhw's,
    // weight's): lanes (z, rhw, q, q again, unused; not 0, whose
    // zero-extending VMOVQ valgrind 3.19 cannot run).
    static_assert(offsetof(TriangleInterpolants, rhw) == offsetof(TriangleInterpolants, z) + sizeof(AttributePlane) &&
                      offsetof(TriangleInterpolants, weight) ==
                          offsetof(TriangleInterpolants, rhw) + sizeof(AttributePlane),
                  "z, rhw and weight adjacent");
    solver.SolveFour<3>(_mm256_setr_pd(v0.z, v0.rhw, q[0], q[0]), _mm256_setr_pd(v1.z, v1.rhw, q[1], q[1]),
                        _mm256_setr_pd(v2.z, v2.rhw, q[2], q[2]), &out->z);
    FinishWeight(q, out);
    const unsigned perspectiveSlots = out->perspectiveCount / 4;
    const bool unitQ = (q[0] == 1.0) & (q[1] == 1.0) & (q[2] == 1.0);  // v * 1.0 is v: no products
    const __m256d q0 = _mm256_set1_pd(q[0]), q1 = _mm256_set1_pd(q[1]), q2 = _mm256_set1_pd(q[2]);
    for (unsigned k = 0; k < perspectiveSlots; ++k) {
        const unsigned slot = out->perspectiveComponent[4 * k] >> 2;
        __m256d a0 = _mm256_cvtps_pd(_mm_loadu_ps(&v0.varyings[slot].x));
        __m256d a1 = _mm256_cvtps_pd(_mm_loadu_ps(&v1.varyings[slot].x));
        __m256d a2 = _mm256_cvtps_pd(_mm_loadu_ps(&v2.varyings[slot].x));
        if (!unitQ) {
            a0 = _mm256_mul_pd(a0, q0);
            a1 = _mm256_mul_pd(a1, q1);
            a2 = _mm256_mul_pd(a2, q2);
        }
        solver.SolveFour(a0, a1, a2, &out->perspective[4 * k]);
    }
    CopyConstants(provoking, out);
}
#endif

}  // namespace

bool UseTrianglePlanesAvx(bool enable) {
#if SOFT9_PLANES_AVX
    g_planesAvx.store(enable && CpuHasAvx(), std::memory_order_relaxed);
    return g_planesAvx.load(std::memory_order_relaxed);
#else
    (void)enable;
    return false;
#endif
}

void SetupTrianglePlanes(const TriangleEdges& edges, const ScreenVertex& v0, const ScreenVertex& v1,
                         const ScreenVertex& v2, const ScreenVertex& provoking, TriangleInterpolants* out) {
#if SOFT9_PLANES_AVX
    if (g_planesAvx.load(std::memory_order_relaxed)) {
        SetupTrianglePlanesAvx(edges, v0, v1, v2, provoking, out);
        return;
    }
#endif
    // The pixel nearest the first vertex: plane values there stay close to
    // the vertex values, which keeps float evaluation accurate.
    // floor((x + 128) / 256) as an arithmetic shift (FloorDivide's value
    // without its division; triangle_setup.cpp's FloorToPixel).
    out->originX = static_cast<int32_t>((edges.x[0] + kSubPixelScale / 2) >> kSubPixelBits);
    out->originY = static_cast<int32_t>((edges.y[0] + kSubPixelScale / 2) >> kSubPixelBits);
    const PlaneSolver solver(edges, out->originX, out->originY);
#if defined(__SSE2__)
    solver.SolvePair(_mm_set_pd(v0.rhw, v0.z), _mm_set_pd(v1.rhw, v1.z), _mm_set_pd(v2.rhw, v2.z), &out->z, &out->rhw);
#else
    out->z = solver.Solve(v0.z, v1.z, v2.z);
    out->rhw = solver.Solve(v0.rhw, v1.rhw, v2.rhw);
#endif

    double q[3];
    PerspectiveWeights(v0, v1, v2, q);
    out->weight = solver.Solve(q[0], q[1], q[2]);
    FinishWeight(q, out);

    // The slots of PrepareInterpolantTables: four components each, the
    // first naming the slot.
    const unsigned perspectiveSlots = out->perspectiveCount / 4;
#if defined(__SSE2__)
    // Components (x, y), then (z, w), two planes at a time; the values are
    // v * q in double, as in the scalar form below. All three q equal to 1
    // (equal rhw, the usual 3D draw, or unusable ones) leave v * q = v bit
    // for bit (a float converted to double times 1.0), so the products are
    // skipped.
    const bool unitQ = (q[0] == 1.0) & (q[1] == 1.0) & (q[2] == 1.0);
    const __m128d q0 = _mm_set1_pd(q[0]), q1 = _mm_set1_pd(q[1]), q2 = _mm_set1_pd(q[2]);
    for (unsigned k = 0; k < perspectiveSlots; ++k) {
        const unsigned slot = out->perspectiveComponent[4 * k] >> 2;
        const __m128 c0 = _mm_loadu_ps(&v0.varyings[slot].x), c1 = _mm_loadu_ps(&v1.varyings[slot].x),
                     c2 = _mm_loadu_ps(&v2.varyings[slot].x);
        __m128d a0[2] = {_mm_cvtps_pd(c0), _mm_cvtps_pd(_mm_movehl_ps(c0, c0))};
        __m128d a1[2] = {_mm_cvtps_pd(c1), _mm_cvtps_pd(_mm_movehl_ps(c1, c1))};
        __m128d a2[2] = {_mm_cvtps_pd(c2), _mm_cvtps_pd(_mm_movehl_ps(c2, c2))};
        if (!unitQ) {
            for (unsigned half = 0; half < 2; ++half) {
                a0[half] = _mm_mul_pd(a0[half], q0);
                a1[half] = _mm_mul_pd(a1[half], q1);
                a2[half] = _mm_mul_pd(a2[half], q2);
            }
        }
        AttributePlane* planes = &out->perspective[4 * k];
        solver.SolvePair(a0[0], a1[0], a2[0], &planes[0], &planes[1]);
        solver.SolvePair(a0[1], a1[1], a2[1], &planes[2], &planes[3]);
    }
#else
    for (unsigned k = 0; k < perspectiveSlots; ++k) {
        const unsigned slot = out->perspectiveComponent[4 * k] >> 2;
        for (unsigned component = 0; component < 4; ++component) {
            out->perspective[4 * k + component] =
                solver.Solve(Component(v0.varyings[slot], component) * q[0],
                             Component(v1.varyings[slot], component) * q[1],
                             Component(v2.varyings[slot], component) * q[2]);
        }
    }
#endif
    CopyConstants(provoking, out);
}

void SetupTriangleInterpolants(const TriangleEdges& edges, const ScreenVertex& v0, const ScreenVertex& v1,
                               const ScreenVertex& v2, const ScreenVertex& provoking, const InterpolantLayout& layout,
                               TriangleInterpolants* out) {
    PrepareInterpolantTables(layout, out);
    SetupTrianglePlanes(edges, v0, v1, v2, provoking, out);
}

namespace {

// Four pixels' values; plain arrays of four that g++ -O2 turns into vector
// operations (locals, so no aliasing with the output forces reloads).
struct Quad4 {
    float v[4];
};

inline Quad4 Evaluate(const AttributePlane& plane, const Quad4& x, const Quad4& y) {
    const float atOrigin = plane.atOrigin, ddx = plane.ddx, ddy = plane.ddy;
    Quad4 result;
    for (unsigned i = 0; i < 4; ++i) result.v[i] = atOrigin + ddx * x.v[i] + ddy * y.v[i];
    return result;
}

inline void Store(const Quad4& values, float* out) {
    for (unsigned i = 0; i < 4; ++i) out[i] = values.v[i];
}

// The perspective-correct varyings: (v * q) / q with q clamped.
void InterpolatePerspective(const TriangleInterpolants& planes, const Quad4& pixelX, const Quad4& pixelY,
                            QuadInterpolants* out) {
    // Inside the triangle q is at least the smallest vertex q; a helper pixel
    // outside it can see q near or below 0 (a sliver, a steep perspective):
    // the clamp keeps its extrapolated values finite, and a NaN q becomes it.
    const float minimumWeight = planes.minimumWeight;
    Quad4 q = Evaluate(planes.weight, pixelX, pixelY), inverseQ;
    for (unsigned i = 0; i < 4; ++i) q.v[i] = q.v[i] > minimumWeight ? q.v[i] : minimumWeight;
    for (unsigned i = 0; i < 4; ++i) inverseQ.v[i] = 1.0f / q.v[i];
    const unsigned perspectiveCount = planes.perspectiveCount;
    for (unsigned j = 0; j < perspectiveCount; ++j) {
        Quad4 values = Evaluate(planes.perspective[j], pixelX, pixelY);
        for (unsigned i = 0; i < 4; ++i) values.v[i] *= inverseQ.v[i];
        Store(values, out->varying[planes.perspectiveComponent[j]]);
    }
}

// Evaluate straight into the output, on four lanes at once: in SSE2 where
// there is SSE2 (g++ -O2 leaves much of the scalar form scalar), with the
// same products and sums in the same order, (atOrigin + ddx * x) + ddy * y.
#if defined(__SSE2__)
using Lanes = __m128;
inline Lanes LoadLanes(const Quad4& values) { return _mm_loadu_ps(values.v); }
static_assert(offsetof(AttributePlane, ddx) == offsetof(AttributePlane, atOrigin) + sizeof(float),
              "EvaluateInto loads atOrigin and ddx together");
inline void EvaluateInto(const AttributePlane& plane, Lanes x, Lanes y, float* out) {
    // atOrigin and ddx in one 8-byte load, each broadcast by one shuffle.
    const __m128i pair = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(&plane.atOrigin));
    const __m128 atOrigin = _mm_castsi128_ps(_mm_shuffle_epi32(pair, 0x00));
    const __m128 ddx = _mm_castsi128_ps(_mm_shuffle_epi32(pair, 0x55));
    const __m128 value = _mm_add_ps(_mm_add_ps(atOrigin, _mm_mul_ps(ddx, x)), _mm_mul_ps(_mm_set1_ps(plane.ddy), y));
    _mm_storeu_ps(out, value);
}
#else
using Lanes = Quad4;
inline Lanes LoadLanes(const Quad4& values) { return values; }
inline void EvaluateInto(const AttributePlane& plane, const Lanes& x, const Lanes& y, float* out) {
    Store(Evaluate(plane, x, y), out);
}
#endif

}  // namespace

void InterpolateQuad(const TriangleInterpolants& planes, int32_t quadX, int32_t quadY, QuadInterpolants* out) {
    const float dx = static_cast<float>(quadX - planes.originX), dy = static_cast<float>(quadY - planes.originY);
    const Quad4 pixelX{{dx, dx + 1.0f, dx, dx + 1.0f}};
    const Quad4 pixelY{{dy, dy, dy + 1.0f, dy + 1.0f}};
#if defined(__SSE2__)
    // The same lanes as pixelX and pixelY: dx + 0 is dx bit for bit (a
    // converted integer is never -0).
    const Lanes x = _mm_add_ps(_mm_set1_ps(dx), _mm_setr_ps(0.0f, 1.0f, 0.0f, 1.0f));
    const Lanes y = _mm_add_ps(_mm_set1_ps(dy), _mm_setr_ps(0.0f, 0.0f, 1.0f, 1.0f));
#else
    const Lanes x = LoadLanes(pixelX), y = LoadLanes(pixelY);
#endif
    EvaluateInto(planes.z, x, y, out->z);
    if (planes.readsRhw) EvaluateInto(planes.rhw, x, y, out->rhw);
    if (planes.unitWeight) {
        // q = 1 exactly (TriangleInterpolants::unitWeight): v * q is v.
        const unsigned perspectiveCount = planes.perspectiveCount;
        for (unsigned j = 0; j < perspectiveCount; ++j)
            EvaluateInto(planes.perspective[j], x, y, out->varying[planes.perspectiveComponent[j]]);
    } else {
        InterpolatePerspective(planes, pixelX, pixelY, out);
    }
    const unsigned constantCount = planes.constantCount;
    for (unsigned j = 0; j < constantCount; ++j) {
        const float value = planes.constant[j];
        float* row = out->varying[planes.constantComponent[j]];
        for (unsigned i = 0; i < 4; ++i) row[i] = value;
    }
}

void InterpolateQuads(const TriangleInterpolants& planes, const int32_t* quadX, const int32_t* quadY, unsigned count,
                      QuadInterpolants* out) {
#if defined(__SSE2__)
    // A batch of one or two quads (the small triangles of dense meshes):
    // InterpolateQuad per quad is cheaper than the chunk set-up below, and
    // gives the same values.
    if (count <= 2) {
        for (unsigned q = 0; q < count; ++q) InterpolateQuad(planes, quadX[q], quadY[q], &out[q]);
        return;
    }
    // Plane by plane over a chunk of quads: each plane's three values are
    // broadcast once per chunk instead of once per quad; every value is
    // InterpolateQuad's, (atOrigin + ddx * x) + ddy * y, (v * q) / q as
    // v * (1 / q) with q clamped below by minimumWeight (q > min ? q : min
    // is MAXPS(q, min)).
    constexpr unsigned kChunk = 64;
    __m128 x[kChunk], y[kChunk], inverseQ[kChunk];
    const __m128 stepX = _mm_setr_ps(0.0f, 1.0f, 0.0f, 1.0f), stepY = _mm_setr_ps(0.0f, 0.0f, 1.0f, 1.0f);
    for (unsigned first = 0; first < count; first += kChunk) {
        const unsigned n = count - first < kChunk ? count - first : kChunk;
        QuadInterpolants* const quads = out + first;
        for (unsigned q = 0; q < n; ++q) {
            // dx + 0 is dx bit for bit (a converted integer is never -0).
            x[q] = _mm_add_ps(_mm_set1_ps(static_cast<float>(quadX[first + q] - planes.originX)), stepX);
            y[q] = _mm_add_ps(_mm_set1_ps(static_cast<float>(quadY[first + q] - planes.originY)), stepY);
        }
        const auto evaluate = [&](const AttributePlane& plane, auto&& store) {
            const __m128 atOrigin = _mm_set1_ps(plane.atOrigin), ddx = _mm_set1_ps(plane.ddx);
            const __m128 ddy = _mm_set1_ps(plane.ddy);
            for (unsigned q = 0; q < n; ++q)
                store(q, _mm_add_ps(_mm_add_ps(atOrigin, _mm_mul_ps(ddx, x[q])), _mm_mul_ps(ddy, y[q])));
        };
        evaluate(planes.z, [&](unsigned q, __m128 v) { _mm_storeu_ps(quads[q].z, v); });
        if (planes.readsRhw) evaluate(planes.rhw, [&](unsigned q, __m128 v) { _mm_storeu_ps(quads[q].rhw, v); });
        const unsigned perspectiveCount = planes.perspectiveCount;
        if (planes.unitWeight) {
            for (unsigned j = 0; j < perspectiveCount; ++j) {
                const unsigned row = planes.perspectiveComponent[j];
                evaluate(planes.perspective[j], [&](unsigned q, __m128 v) { _mm_storeu_ps(quads[q].varying[row], v); });
            }
        } else if (perspectiveCount != 0) {
            const __m128 minimumWeight = _mm_set1_ps(planes.minimumWeight), one = _mm_set1_ps(1.0f);
            evaluate(planes.weight,
                     [&](unsigned q, __m128 v) { inverseQ[q] = _mm_div_ps(one, _mm_max_ps(v, minimumWeight)); });
            for (unsigned j = 0; j < perspectiveCount; ++j) {
                const unsigned row = planes.perspectiveComponent[j];
                evaluate(planes.perspective[j], [&](unsigned q, __m128 v) {
                    _mm_storeu_ps(quads[q].varying[row], _mm_mul_ps(v, inverseQ[q]));
                });
            }
        }
        for (unsigned j = 0; j < planes.constantCount; ++j) {
            const __m128 value = _mm_set1_ps(planes.constant[j]);
            const unsigned row = planes.constantComponent[j];
            for (unsigned q = 0; q < n; ++q) _mm_storeu_ps(quads[q].varying[row], value);
        }
    }
#else
    for (unsigned q = 0; q < count; ++q) InterpolateQuad(planes, quadX[q], quadY[q], &out[q]);
#endif
}

}  // namespace soft9
