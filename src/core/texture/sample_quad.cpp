// The sampling routines behind SampleQuad*: one instantiation per texture
// type and texel fetch kind, picked once per draw by BuildSamplerSetup.
// Per quad: coordinates (cube face selection), LOD per lane, the level plan,
// then level passes of four lanes each (point or linear, through the
// address modes), blended between mip levels. The common quad-uniform
// 2-D case (one LOD for the quad, LINEAR filters) runs sample_soa.h's
// channel-split SSE2 pass or, on CPUs with AVX2, sample_avx2.h's; both
// give the general path's bits. The batch entry (SampleQuadsChannels) runs
// that case over up to four quads: the plans of all (the LOD in SSE2
// lanes; none where the LOD cannot matter, SamplerSetup::oneLevelBilinear),
// then, on AVX2, two quads per register (sample_avx2.h's pair passes),
// with the levels' setups kept from pair to pair; every other quad goes
// through the per-quad routine.
#include "core/texture/sample_quad.h"

#include "core/texture/cube_face.h"
#include "core/texture/sample_simd.h"
#include "core/texture/sample_avx2.h"
#include "core/texture/sample_soa.h"
#include "core/texture/texel_fetch.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <type_traits>

namespace soft9 {
namespace {

#if SOFT9_SAMPLE_AVX2
// Whether the CPU (and the OS, which must save the YMM registers) offers
// AVX2; __builtin_cpu_init because this may run before libgcc's own
// constructor has filled in the CPU model.
bool CpuHasAvx2() {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
}

// Whether the quad-uniform 2-D pass runs its AVX2 form (sample_avx2.h).
std::atomic<bool> g_sampleAvx2{CpuHasAvx2()};
#endif

// The texel-space coordinates of one level pass: per lane the face (0 but
// for cube maps) and up to three normalized coordinates.
struct PassCoords {
    float c[3][4];
    int face[4];
};

inline Float4 Lerp(const Float4& x, const Float4& y, float f) {
#if SOFT9_SAMPLE_SIMD
    Float4 out;
    _mm_storeu_ps(&out.r, sample_simd::Lerp(_mm_loadu_ps(&x.r), _mm_loadu_ps(&y.r), _mm_set1_ps(f)));
    return out;
#else
    return {x.r + f * (y.r - x.r), x.g + f * (y.g - x.g), x.b + f * (y.b - x.b), x.a + f * (y.a - x.a)};
#endif
}

template <TextureType Type>
constexpr int kDims = Type == TextureType::Volume ? 3 : 2;

template <TextureType Type>
void PrepareCoords(const float* u, const float* v, const float* w, PassCoords* pc) {
    for (int l = 0; l < 4; ++l) {
        if constexpr (Type == TextureType::Cube) {
            const CubeFaceCoord cf = SelectCubeFace(u[l], v[l], w[l]);
            pc->face[l] = cf.face;
            pc->c[0][l] = cf.s;
            pc->c[1][l] = cf.t;
            pc->c[2][l] = 0.0f;
        } else {
            pc->face[l] = 0;
            pc->c[0][l] = u[l];
            pc->c[1][l] = v[l];
            pc->c[2][l] = Type == TextureType::Volume ? w[l] : 0.0f;
        }
    }
}

#if SOFT9_SAMPLE_SIMD
// The linear pass of 2-D textures without BORDER in SSE2 (sample_simd.h):
// the four lanes' address arithmetic at once (WRAP and CLAMP; the other
// modes through address_modes.h), then per lane the four taps as channel
// vectors and the nested lerps of LevelPassFor in the same order.

// Texel policies: Taps reads (x0, y0), (x1, y0), (x0, y1), (x1, y1) as
// channel vectors in a fixed order, Finish turns a blend of them into
// (r, g, b, a).
struct UnormByteTexels {  // A8R8G8B8 and X8R8G8B8 without sRGB: byte / 255
    uint32_t orMask;      // 0xff000000 for X8R8G8B8 (alpha 1)
    void Taps(const uint8_t* row0, const uint8_t* row1, int x0, int x1, __m128 t[4]) const {
        using sample_simd::Load32;
        sample_simd::UnormTexels(Load32(row0 + size_t(x0) * 4), Load32(row0 + size_t(x1) * 4),
                                 Load32(row1 + size_t(x0) * 4), Load32(row1 + size_t(x1) * 4), orMask, t);
    }
    static __m128 Finish(__m128 v) { return sample_simd::BgraToRgba(v); }
};

struct TableByteTexels {  // the same with sRGB: the sampler's byte tables
    const float* color;
    const float* alpha;
    bool opaque;
    __m128 One(uint32_t p) const {
        return _mm_setr_ps(color[p & 0xff], color[(p >> 8) & 0xff], color[(p >> 16) & 0xff],
                           opaque ? 1.0f : alpha[p >> 24]);
    }
    void Taps(const uint8_t* row0, const uint8_t* row1, int x0, int x1, __m128 t[4]) const {
        using sample_simd::Load32;
        t[0] = One(Load32(row0 + size_t(x0) * 4));
        t[1] = One(Load32(row0 + size_t(x1) * 4));
        t[2] = One(Load32(row1 + size_t(x0) * 4));
        t[3] = One(Load32(row1 + size_t(x1) * 4));
    }
    static __m128 Finish(__m128 v) { return sample_simd::BgraToRgba(v); }
};

struct FloatTexels {  // a Float4 shadow without sRGB
    static __m128 One(const uint8_t* p) { return _mm_loadu_ps(reinterpret_cast<const float*>(p)); }
    void Taps(const uint8_t* row0, const uint8_t* row1, int x0, int x1, __m128 t[4]) const {
        t[0] = One(row0 + size_t(x0) * sizeof(Float4));
        t[1] = One(row0 + size_t(x1) * sizeof(Float4));
        t[2] = One(row1 + size_t(x0) * sizeof(Float4));
        t[3] = One(row1 + size_t(x1) * sizeof(Float4));
    }
    static __m128 Finish(__m128 v) { return v; }
};

[[gnu::always_inline]] inline void LinearAxis4(AddressMode mode, const float c[4], const int size[4], int i0[4], int i1[4], float frac[4]) {
    if (mode == AddressMode::Wrap) {
        sample_simd::LinearAxisWrapOrClamp<true>(c, size, i0, i1, frac);
    } else if (mode == AddressMode::Clamp) {
        sample_simd::LinearAxisWrapOrClamp<false>(c, size, i0, i1, frac);
    } else {
        uint8_t in0[4], in1[4];  // all inside: no BORDER here
        AddressLinearAxis(mode, c, size, i0, i1, frac, in0, in1);
    }
}

template <class Texels>
void LinearPass2D(const SamplerSetup& s, const int level[4], const PassCoords& pc, const Texels& texels,
                  Float4 out[4]) {
    const TextureView& view = *s.texture;
    const TextureLevelView* lv[4];
    int size[2][4];
    if (level[0] == level[1] && level[0] == level[2] && level[0] == level[3]) {
        // One level for the quad (any LOD from the quad's derivatives).
        const TextureLevelView* one = &view.levels[0][level[0]];
        const int w = int(std::max(one->width, 1u)), h = int(std::max(one->height, 1u));
        for (int l = 0; l < 4; ++l) {
            lv[l] = one;
            size[0][l] = w;
            size[1][l] = h;
        }
    } else {
        for (int l = 0; l < 4; ++l) {
            lv[l] = &view.levels[0][level[l]];
            size[0][l] = int(std::max(lv[l]->width, 1u));
            size[1][l] = int(std::max(lv[l]->height, 1u));
        }
    }
    int x0[4], x1[4], y0[4], y1[4];
    float fx[4], fy[4];
    LinearAxis4(s.address[0], pc.c[0], size[0], x0, x1, fx);
    LinearAxis4(s.address[1], pc.c[1], size[1], y0, y1, fy);
    for (int l = 0; l < 4; ++l) {
        const uint8_t* row0 = lv[l]->data + size_t(y0[l]) * lv[l]->rowPitch;
        const uint8_t* row1 = lv[l]->data + size_t(y1[l]) * lv[l]->rowPitch;
        __m128 t[4];
        texels.Taps(row0, row1, x0[l], x1[l], t);
        const __m128 f = _mm_set1_ps(fx[l]);
        const __m128 plane =
            sample_simd::Lerp(sample_simd::Lerp(t[0], t[1], f), sample_simd::Lerp(t[2], t[3], f), _mm_set1_ps(fy[l]));
        _mm_storeu_ps(&out[l].r, Texels::Finish(plane));
    }
}

// Whether the SSE2 pass took the level pass (false: the scalar one runs).
template <class Fetcher>
bool LinearPass2DSimd(const SamplerSetup& s, const int level[4], const PassCoords& pc, Float4 out[4]) {
    if constexpr (std::is_same_v<Fetcher, texel_fetch::Float4Texels>) {
        if (s.srgb) return false;
        LinearPass2D(s, level, pc, FloatTexels{}, out);
        return true;
    } else if constexpr (std::is_same_v<Fetcher, texel_fetch::A8R8G8B8> ||
                         std::is_same_v<Fetcher, texel_fetch::X8R8G8B8>) {
        constexpr bool opaque = std::is_same_v<Fetcher, texel_fetch::X8R8G8B8>;
        if (s.srgb) {
            LinearPass2D(s, level, pc, TableByteTexels{s.colorTable, s.alphaTable, opaque}, out);
        } else {
            LinearPass2D(s, level, pc, UnormByteTexels{opaque ? 0xff000000u : 0u}, out);
        }
        return true;
    } else {
        return false;
    }
}
#endif

// One filter over one level per lane (level[l] of face[l]). kBorder: some
// axis is in BORDER mode, so taps may read the border color.
template <class Fetcher, TextureType Type, bool kBorder>
void LevelPassFor(const SamplerSetup& s, FilterKind filter, const int level[4], const PassCoords& pc, Float4 out[4]) {
#if SOFT9_SAMPLE_SIMD
    if constexpr (Type == TextureType::Texture2D && !kBorder) {
        if (filter == FilterKind::Linear && LinearPass2DSimd<Fetcher>(s, level, pc, out)) return;
    }
#endif
    constexpr int kD = kDims<Type>;
    const TextureView& view = *s.texture;
    const uint8_t* base[4];
    size_t rowPitch[4], slicePitch[4];
    int size[3][4];
    for (int l = 0; l < 4; ++l) {
        const TextureLevelView& lv = view.levels[pc.face[l]][level[l]];
        base[l] = lv.data;
        rowPitch[l] = lv.rowPitch;
        slicePitch[l] = lv.slicePitch;
        size[0][l] = int(std::max(lv.width, 1u));
        size[1][l] = int(std::max(lv.height, 1u));
        size[2][l] = int(std::max(lv.depth, 1u));
    }
    AddressMode mode[3] = {s.address[0], s.address[1], s.address[2]};
    if constexpr (Type == TextureType::Cube) mode[0] = mode[1] = AddressMode::Clamp;

    Fetcher fetch(s);
    if (filter == FilterKind::Point) {
        int idx[3][4] = {};
        uint8_t in[3][4] = {{1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}};
        for (int a = 0; a < kD; ++a) AddressPointAxis(mode[a], pc.c[a], size[a], idx[a], in[a]);
        for (int l = 0; l < 4; ++l) {
            const bool inside = !kBorder || (in[0][l] && in[1][l] && in[2][l]);
            out[l] = inside ? fetch.Load(base[l], rowPitch[l], slicePitch[l], idx[0][l], idx[1][l], idx[2][l])
                            : s.borderColor;
        }
        return;
    }

    int i0[3][4] = {}, i1[3][4] = {};
    float frac[3][4] = {};
    uint8_t in0[3][4] = {{1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}};
    uint8_t in1[3][4] = {{1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}};
    for (int a = 0; a < kD; ++a) AddressLinearAxis(mode[a], pc.c[a], size[a], i0[a], i1[a], frac[a], in0[a], in1[a]);
    for (int l = 0; l < 4; ++l) {
        // Nested lerps x + f * (y - x): exact at texel centres (f = 0, partD
        // D12: 1:1 quads are bit-exact) and over areas of one color.
        Float4 plane[2];
        for (int dz = 0; dz < (kD == 3 ? 2 : 1); ++dz) {
            const int z = dz ? i1[2][l] : i0[2][l];
            const bool inZ = dz ? in1[2][l] : in0[2][l];
            Float4 row[2];
            for (int dy = 0; dy < 2; ++dy) {
                const int y = dy ? i1[1][l] : i0[1][l];
                const bool inYZ = !kBorder || (inZ && (dy ? in1[1][l] : in0[1][l]));
                const bool in0x = !kBorder || (inYZ && in0[0][l]), in1x = !kBorder || (inYZ && in1[0][l]);
                const Float4 t0 =
                    in0x ? fetch.Load(base[l], rowPitch[l], slicePitch[l], i0[0][l], y, z) : s.borderColor;
                const Float4 t1 =
                    in1x ? fetch.Load(base[l], rowPitch[l], slicePitch[l], i1[0][l], y, z) : s.borderColor;
                row[dy] = Lerp(t0, t1, frac[0][l]);
            }
            plane[dz] = Lerp(row[0], row[1], frac[1][l]);
        }
        out[l] = kD == 3 ? Lerp(plane[0], plane[1], frac[2][l]) : plane[0];
    }
}

template <class Fetcher, TextureType Type>
void LevelPass(const SamplerSetup& s, FilterKind filter, const int level[4], const PassCoords& pc, Float4 out[4]) {
    if (s.anyBorder && Type != TextureType::Cube) {
        LevelPassFor<Fetcher, Type, true>(s, filter, level, pc, out);
    } else {
        LevelPassFor<Fetcher, Type, false>(s, filter, level, pc, out);
    }
}

// The quad's footprint: squared lengths of the texel-space derivatives along
// x and y, and the raw coordinate derivatives (for anisotropic taps).
struct Footprint {
    float lengthX2, lengthY2;
    float rawX[3], rawY[3];
};

template <TextureType Type>
Footprint QuadFootprint(const SamplerSetup& s, const float* u, const float* v, const float* w, int face0) {
    Footprint f{};
    const float* coord[3] = {u, v, w};
    constexpr int kRaw = Type == TextureType::Texture2D ? 2 : 3;
    for (int a = 0; a < kRaw; ++a) {
        f.rawX[a] = coord[a][1] - coord[a][0];
        f.rawY[a] = coord[a][2] - coord[a][0];
    }
    if constexpr (Type == TextureType::Cube) {
        const float dir[3] = {u[0], v[0], w[0]};
        float dsx, dtx, dsy, dty;
        CubeFaceDerivatives(face0, dir, f.rawX, &dsx, &dtx);
        CubeFaceDerivatives(face0, dir, f.rawY, &dsy, &dty);
        const float n = s.baseSize[0];
        f.lengthX2 = (dsx * dsx + dtx * dtx) * n * n;
        f.lengthY2 = (dsy * dsy + dty * dty) * n * n;
    } else {
        f.lengthX2 = f.lengthY2 = 0.0f;
        for (int a = 0; a < kDims<Type>; ++a) {
            const float dx = f.rawX[a] * s.baseSize[a], dy = f.rawY[a] * s.baseSize[a];
            f.lengthX2 += dx * dx;
            f.lengthY2 += dy * dy;
        }
    }
    return f;
}

// Which level(s) each lane reads.
struct LevelPlan {
    int level0[4], level1[4];
    float mipFrac[4];  // weight of level1
    bool magnify[4];
};

LevelPlan PlanLevels(const SamplerSetup& s, const float lambda[4], const float levelLambda[4]) {
#if SOFT9_SAMPLE_SIMD
    if (s.mip == MipMode::Linear) {
        // The scalar loop below for MIPFILTER LINEAR, four lanes at once.
        using sample_simd::Select;
        LevelPlan p;
        const __m128 minify = _mm_cmpgt_ps(_mm_loadu_ps(lambda), _mm_setzero_ps());  // NaN magnifies
        const __m128 lc = sample_simd::ClampRange(_mm_loadu_ps(levelLambda), float(s.firstLevel),
                                                  float(s.lastLevel));
        const __m128i first = _mm_set1_epi32(int(s.firstLevel)), last = _mm_set1_epi32(int(s.lastLevel));
        const __m128i l0 = _mm_cvttps_epi32(lc);  // lc >= 0: truncation is floor
        __m128i l1 = _mm_add_epi32(l0, _mm_set1_epi32(1));
        l1 = Select(_mm_cmpgt_epi32(l1, last), last, l1);  // std::min(l0 + 1, last)
        const __m128 frac = _mm_andnot_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(l1, l0)), _mm_sub_ps(lc, _mm_cvtepi32_ps(l0)));
        const __m128i minifyInt = _mm_castps_si128(minify);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(p.level0), Select(minifyInt, l0, first));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(p.level1), Select(minifyInt, l1, first));
        _mm_storeu_ps(p.mipFrac, _mm_and_ps(minify, frac));
        const int bits = _mm_movemask_ps(minify);
        p.magnify[0] = !(bits & 1);
        p.magnify[1] = !(bits & 2);
        p.magnify[2] = !(bits & 4);
        p.magnify[3] = !(bits & 8);
        return p;
    }
#endif
    LevelPlan p{};
    const float first = float(s.firstLevel), last = float(s.lastLevel);
    for (int l = 0; l < 4; ++l) {
        p.magnify[l] = !(lambda[l] > 0.0f);  // NaN magnifies too
        p.level0[l] = p.level1[l] = int(s.firstLevel);
        p.mipFrac[l] = 0.0f;
        if (p.magnify[l] || s.mip == MipMode::None) continue;
        float lc = levelLambda[l];
        lc = lc >= first ? lc : first;
        lc = lc <= last ? lc : last;
        if (s.mip == MipMode::Point) {
            p.level0[l] = p.level1[l] = std::min(int(lc + 0.5f), int(s.lastLevel));
        } else {
            const int l0 = int(lc);  // lc >= 0: truncation is floor
            p.level0[l] = l0;
            p.level1[l] = std::min(l0 + 1, int(s.lastLevel));
            p.mipFrac[l] = p.level1[l] == l0 ? 0.0f : lc - float(l0);
        }
    }
    return p;
}

template <class Fetcher, TextureType Type>
struct Sampler {
    const SamplerSetup& s;
    const float* u;
    const float* v;
    const float* w;
    const PassCoords& centre;
    unsigned taps;        // anisotropic taps along `axis` (1: none)
    const float* axis;    // raw coordinate offset spanning the footprint
    const LevelPlan& plan;

    // One level per lane, with the anisotropic taps averaged.
    void Level(FilterKind filter, const int level[4], Float4 out[4]) const {
        if (taps <= 1) {
            LevelPass<Fetcher, Type>(s, filter, level, centre, out);
            return;
        }
        const float invTaps = 1.0f / float(taps);
        for (unsigned k = 0; k < taps; ++k) {
            const float offset = (float(k) + 0.5f) * invTaps - 0.5f;
            float tu[4], tv[4], tw[4];
            for (int l = 0; l < 4; ++l) {
                tu[l] = u[l] + offset * axis[0];
                tv[l] = v[l] + offset * axis[1];
                tw[l] = w ? w[l] + offset * axis[2] : 0.0f;
            }
            PassCoords pc;
            PrepareCoords<Type>(tu, tv, tw, &pc);
            Float4 t[4];
            LevelPass<Fetcher, Type>(s, filter, level, pc, t);
            // A running mean: taps of one color average to exactly it.
            const float weight = 1.0f / float(k + 1);
            for (int l = 0; l < 4; ++l) out[l] = k == 0 ? t[l] : Lerp(out[l], t[l], weight);
        }
    }

    // Both levels of the plan, blended (MIPFILTER LINEAR).
    void Filter(FilterKind filter, Float4 out[4]) const {
        Level(filter, plan.level0, out);
        bool blend = false;
        for (int l = 0; l < 4; ++l) blend |= plan.mipFrac[l] > 0.0f;
        if (!blend) return;
        Float4 second[4];
        Level(filter, plan.level1, second);
#if SOFT9_SAMPLE_SIMD
        // As below: lanes with frac 0 keep level0's texel (a lerp by 0
        // would not, were level1's texel infinite or NaN).
        for (int l = 0; l < 4; ++l) {
            const __m128 f = _mm_set1_ps(plan.mipFrac[l]);
            const __m128 x = _mm_loadu_ps(&out[l].r);
            const __m128 blended = sample_simd::Lerp(x, _mm_loadu_ps(&second[l].r), f);
            _mm_storeu_ps(&out[l].r, sample_simd::Select(_mm_cmpgt_ps(f, _mm_setzero_ps()), blended, x));
        }
#else
        for (int l = 0; l < 4; ++l) {
            const float f = plan.mipFrac[l];
            if (!(f > 0.0f)) continue;
            out[l] = Lerp(out[l], second[l], f);
        }
#endif
    }
};

#if SOFT9_SAMPLE_SIMD
// One level of a 2-D texture for the whole quad, linear, in SSE2: the
// blends before Finish (the texel policy's channel order).
template <class Texels>
[[gnu::always_inline]] inline void UniformLinearLevel2D(const SamplerSetup& s, unsigned level, const float* u, const float* v,
                          const Texels& texels, __m128 out[4]) {
    const TextureLevelView& lv = s.texture->levels[0][level];
    const int w = int(std::max(lv.width, 1u)), h = int(std::max(lv.height, 1u));
    const int widths[4] = {w, w, w, w}, heights[4] = {h, h, h, h};
    int x0[4], x1[4], y0[4], y1[4];
    float fx[4], fy[4];
    LinearAxis4(s.address[0], u, widths, x0, x1, fx);
    LinearAxis4(s.address[1], v, heights, y0, y1, fy);
    for (int l = 0; l < 4; ++l) {
        const uint8_t* row0 = lv.data + size_t(y0[l]) * lv.rowPitch;
        const uint8_t* row1 = lv.data + size_t(y1[l]) * lv.rowPitch;
        __m128 t[4];
        texels.Taps(row0, row1, x0[l], x1[l], t);
        const __m128 f = _mm_set1_ps(fx[l]);
        out[l] =
            sample_simd::Lerp(sample_simd::Lerp(t[0], t[1], f), sample_simd::Lerp(t[2], t[3], f), _mm_set1_ps(fy[l]));
    }
}

// Both levels of the quad's plan, blended, stored as (r, g, b, a).
template <class Texels>
void UniformTrilinear2D(const SamplerSetup& s, unsigned level0, unsigned level1, float frac, const float* u,
                        const float* v, const Texels& texels, Float4* out) {
    __m128 a[4];
    UniformLinearLevel2D(s, level0, u, v, texels, a);
    if (frac > 0.0f) {
        __m128 b[4];
        UniformLinearLevel2D(s, level1, u, v, texels, b);
        const __m128 f = _mm_set1_ps(frac);
        for (int l = 0; l < 4; ++l) a[l] = sample_simd::Lerp(a[l], b[l], f);
    }
    for (int l = 0; l < 4; ++l) _mm_storeu_ps(&out[l].r, Texels::Finish(a[l]));
}

// The common case of 2-D textures: LINEAR MIN and MAG filters, no BORDER
// and no anisotropy, and one lambda for the whole quad (always for the
// quad's own LOD, texld and the fixed function; for texldb / texldl when
// the four lanes' bias / LOD have the same bits). The level plan
// (UniformPlan, sample_quad.h) is then one lane's (PlanLevels' arithmetic,
// once) and each level pass reads one level. The same operations as the
// general path, so the same bits.

inline bool SameFourBits(const float* x) {
    uint32_t b[4];
    std::memcpy(b, x, sizeof b);
    return b[0] == b[1] && b[0] == b[2] && b[0] == b[3];
}

template <class Fetcher>
constexpr bool kByteFetch =
    std::is_same_v<Fetcher, texel_fetch::A8R8G8B8> || std::is_same_v<Fetcher, texel_fetch::X8R8G8B8>;
template <class Fetcher>
constexpr bool kFloatFetch = std::is_same_v<Fetcher, texel_fetch::Float4Texels>;

// The draw-wide conditions of the uniform case (what remains is the quad's
// own: one lambda for its four lanes).
template <class Fetcher>
bool UniformSetup2D(const SamplerSetup& s) {
    if constexpr (!kByteFetch<Fetcher> && !kFloatFetch<Fetcher>) {
        return false;
    } else {
        return !(s.anyBorder || s.anisotropy > 1 || s.magFilter != FilterKind::Linear ||
                 s.minFilter != FilterKind::Linear || (kFloatFetch<Fetcher> && s.srgb));
    }
}

// False: not the uniform case (the general path runs).
template <class Fetcher>
bool PlanUniform2D(const SamplerSetup& s, const float* u, const float* v, LodInput lodInput,
                   const float* lod, UniformPlan* plan) {
    if constexpr (!kByteFetch<Fetcher> && !kFloatFetch<Fetcher>) {
        return false;
    } else {
        if (!UniformSetup2D<Fetcher>(s)) return false;
        float lambda = 1.0f;  // !needsLod: one level, lambda cannot matter
        if (s.needsLod) {
            if (lodInput != LodInput::Implicit && !SameFourBits(lod)) return false;
            if (lodInput == LodInput::Explicit) {
                lambda = lod[0] + s.lodBias;
            } else {
                // QuadFootprint's arithmetic for 2-D, inline.
                const float dux = (u[1] - u[0]) * s.baseSize[0], dvx = (v[1] - v[0]) * s.baseSize[1];
                const float duy = (u[2] - u[0]) * s.baseSize[0], dvy = (v[2] - v[0]) * s.baseSize[1];
                const float lengthX2 = 0.0f + dux * dux + dvx * dvx, lengthY2 = 0.0f + duy * duy + dvy * dvy;
                const float major2 = std::max(lengthX2, lengthY2);
                const float quadLambda = 0.5f * std::log2(major2);
                lambda = quadLambda + s.lodBias + (lodInput == LodInput::Bias ? lod[0] : 0.0f);
            }
        }
        // PlanLevels for one lane.
        plan->level0 = plan->level1 = s.firstLevel;
        plan->frac = 0.0f;
        if (lambda > 0.0f && s.mip != MipMode::None) {
            float lc = lambda;
            const float first = float(s.firstLevel), last = float(s.lastLevel);
            lc = lc >= first ? lc : first;
            lc = lc <= last ? lc : last;
            if (s.mip == MipMode::Point) {
                plan->level0 = plan->level1 = unsigned(std::min(int(lc + 0.5f), int(s.lastLevel)));
            } else {
                const int l0 = int(lc);
                const int l1 = std::min(l0 + 1, int(s.lastLevel));
                plan->level0 = unsigned(l0);
                plan->level1 = unsigned(l1);
                plan->frac = l1 == l0 ? 0.0f : lc - float(l0);
            }
        }
        return true;
    }
}

// The plan's levels of an A8R8G8B8 / X8R8G8B8 texture without sRGB,
// blended, as channel registers (r, g, b, a) of the four lanes
// (sample_soa.h).
template <bool kOpaque>
void UniformBytesChannels(const SamplerSetup& s, const UniformPlan& plan, const float* u, const float* v,
                          __m128 out[4]) {
    const sample_soa::AxisCoord cu = sample_soa::ReduceAxis(s.address[0], u);
    const sample_soa::AxisCoord cv = sample_soa::ReduceAxis(s.address[1], v);
    sample_soa::BilinearLevel<kOpaque>(s.texture->levels[0][plan.level0], cu, cv, out);
    if (plan.frac > 0.0f) {
        __m128 second[4];
        sample_soa::BilinearLevel<kOpaque>(s.texture->levels[0][plan.level1], cu, cv, second);
        const __m128 f = _mm_set1_ps(plan.frac);
#pragma GCC unroll 4
        for (int c = 0; c < (kOpaque ? 3 : 4); ++c) out[c] = sample_simd::Lerp(out[c], second[c], f);
    }
}

// The uniform case through the SSE2 passes (sample_soa.h for bytes
// without sRGB, the Float4-per-lane pass otherwise), kept out of line so
// that the AVX2 case's callers stay small.
template <class Fetcher>
[[gnu::noinline]] void SampleUniform2DSse2(const SamplerSetup& s, const UniformPlan& plan, const float* u,
                                           const float* v, Float4* out, float* channels, unsigned stride) {
    if constexpr (!kByteFetch<Fetcher> && !kFloatFetch<Fetcher>) return;  // never planned uniform
    if constexpr (kByteFetch<Fetcher>) {
        constexpr bool opaque = std::is_same_v<Fetcher, texel_fetch::X8R8G8B8>;
        if (!s.srgb) {
            __m128 c[4];
            UniformBytesChannels<opaque>(s, plan, u, v, c);
            if (channels) {
                for (unsigned k = 0; k < 4; ++k) _mm_storeu_ps(channels + k * stride, c[k]);
            } else {
                sample_soa::Transpose(c);
                for (unsigned l = 0; l < 4; ++l) _mm_storeu_ps(&out[l].r, c[l]);
            }
            return;
        }
    }
    Float4 texels[4];
    Float4* aos = channels ? texels : out;
    if constexpr (kFloatFetch<Fetcher>) {
        UniformTrilinear2D(s, plan.level0, plan.level1, plan.frac, u, v, FloatTexels{}, aos);
    } else if constexpr (kByteFetch<Fetcher>) {
        constexpr bool opaque = std::is_same_v<Fetcher, texel_fetch::X8R8G8B8>;
        UniformTrilinear2D(s, plan.level0, plan.level1, plan.frac, u, v,
                           TableByteTexels{s.colorTable, s.alphaTable, opaque}, aos);
    }
    if (channels) {
        __m128 m[4];
        for (unsigned l = 0; l < 4; ++l) m[l] = _mm_loadu_ps(&texels[l].r);
        sample_soa::Transpose(m);
        for (unsigned k = 0; k < 4; ++k) _mm_storeu_ps(channels + k * stride, m[k]);
    }
}

// The uniform case as (r, g, b, a) per lane (Float4 out[4]) or as
// channels (channels != nullptr: channel c of lane l at channels[c *
// stride + l]).
template <class Fetcher>
[[gnu::always_inline]] inline void SampleUniform2D(const SamplerSetup& s, const UniformPlan& plan, const float* u,
                                                   const float* v, Float4* out, float* channels, unsigned stride) {
#if SOFT9_SAMPLE_AVX2
    if constexpr (kByteFetch<Fetcher>) {
        constexpr bool opaque = std::is_same_v<Fetcher, texel_fetch::X8R8G8B8>;
        if (!s.srgb && g_sampleAvx2.load(std::memory_order_relaxed) &&
            sample_avx2::UniformBytes<opaque>(*s.texture, s.address, plan.level0, plan.level1, plan.frac, u, v,
                                              channels, stride, out)) {
            return;
        }
    }
#endif
    SampleUniform2DSse2<Fetcher>(s, plan, u, v, out, channels, stride);
}

// Whether `kept` holds plans made under s's LOD state for this call
// (PlanUniformQuads reads nothing else of s), and keeping that state.
inline bool SameBatchPlanState(const SampleBatchPlans& kept, const SamplerSetup& s, unsigned quadCount,
                               uint32_t quadMask, LodInput lodInput) {
    return kept.valid && kept.quadCount == quadCount && kept.quadMask == quadMask && kept.lodInput == lodInput &&
           kept.needsLod == s.needsLod && kept.mip == s.mip && kept.firstLevel == s.firstLevel &&
           kept.lastLevel == s.lastLevel && std::memcmp(kept.baseSize, s.baseSize, sizeof kept.baseSize) == 0 &&
           std::memcmp(&kept.lodBias, &s.lodBias, sizeof kept.lodBias) == 0;
}

void KeepBatchPlanState(const SamplerSetup& s, unsigned quadCount, uint32_t quadMask, LodInput lodInput,
                        SampleBatchPlans* kept) {
    kept->valid = true;
    kept->quadCount = quadCount;
    kept->quadMask = quadMask;
    kept->lodInput = lodInput;
    kept->needsLod = s.needsLod;
    kept->mip = s.mip;
    kept->firstLevel = s.firstLevel;
    kept->lastLevel = s.lastLevel;
    std::memcpy(kept->baseSize, s.baseSize, sizeof kept->baseSize);
    kept->lodBias = s.lodBias;
}

// PlanUniform2D over a batch (UniformSetup2D holds): the quads' LOD four
// at once in SSE2 lanes (quad q in lane q) through the same IEEE
// operations in the same order (std::max(x2, y2) is MAXPS(y2, x2): x2 < y2
// ? y2 : x2, NaN included), std::log2 per quad, then the plan of each.
// Returns the quads of quadMask that are uniform (texldb / texldl: the
// four lanes' bias / LOD with the same bits); plans[q] holds their plans.
uint32_t PlanUniformQuads(const SamplerSetup& s, unsigned quadCount, uint32_t quadMask, LodInput lodInput,
                          const SampleBatchLanes& lanes, UniformPlan plans[kSampleBatchQuads]) {
    uint32_t uniform = quadMask;
    alignas(16) float lambda[kSampleBatchQuads] = {1.0f, 1.0f, 1.0f, 1.0f};  // !needsLod: cannot matter
    if (s.needsLod) {
        const float* lod = lanes.lod;
        if (lodInput != LodInput::Implicit) {
            for (unsigned q = 0; q < quadCount; ++q) {
                if (!SameFourBits(lod + 4 * q)) uniform &= ~(1u << q);
            }
        }
        if (lodInput == LodInput::Explicit) {
            for (unsigned q = 0; q < quadCount; ++q) lambda[q] = lod[4 * q] + s.lodBias;
        } else {
            // Quad q's lanes in register q, transposed to lane k of every
            // quad in register k (a short batch through a padded copy).
            __m128 u[4], v[4];
            if (quadCount == kSampleBatchQuads) {
                for (unsigned q = 0; q < 4; ++q) u[q] = _mm_loadu_ps(lanes.u + 4 * q), v[q] = _mm_loadu_ps(lanes.v + 4 * q);
            } else {
                alignas(16) float pu[16] = {}, pv[16] = {};
                std::memcpy(pu, lanes.u, quadCount * 4 * sizeof(float));
                std::memcpy(pv, lanes.v, quadCount * 4 * sizeof(float));
                for (unsigned q = 0; q < 4; ++q) u[q] = _mm_load_ps(pu + 4 * q), v[q] = _mm_load_ps(pv + 4 * q);
            }
            _MM_TRANSPOSE4_PS(u[0], u[1], u[2], u[3]);
            _MM_TRANSPOSE4_PS(v[0], v[1], v[2], v[3]);
            const __m128 su = _mm_set1_ps(s.baseSize[0]), sv = _mm_set1_ps(s.baseSize[1]);
            const __m128 dux = _mm_mul_ps(_mm_sub_ps(u[1], u[0]), su), dvx = _mm_mul_ps(_mm_sub_ps(v[1], v[0]), sv);
            const __m128 duy = _mm_mul_ps(_mm_sub_ps(u[2], u[0]), su), dvy = _mm_mul_ps(_mm_sub_ps(v[2], v[0]), sv);
            const __m128 zero = _mm_setzero_ps();
            const __m128 x2 = _mm_add_ps(_mm_add_ps(zero, _mm_mul_ps(dux, dux)), _mm_mul_ps(dvx, dvx));
            const __m128 y2 = _mm_add_ps(_mm_add_ps(zero, _mm_mul_ps(duy, duy)), _mm_mul_ps(dvy, dvy));
            alignas(16) float major2[4];
            _mm_store_ps(major2, _mm_max_ps(y2, x2));
            for (unsigned q = 0; q < quadCount; ++q) {
                if (!((uniform >> q) & 1)) continue;
                const float quadLambda = 0.5f * std::log2(major2[q]);
                lambda[q] = quadLambda + s.lodBias + (lodInput == LodInput::Bias ? lod[4 * q] : 0.0f);
            }
        }
    }
    // PlanUniform2D's plan, quad q in lane q.
    alignas(16) int level0[4], level1[4];
    alignas(16) float frac[4] = {0, 0, 0, 0};
    const __m128i first = _mm_set1_epi32(int(s.firstLevel)), last = _mm_set1_epi32(int(s.lastLevel));
    if (s.mip == MipMode::None) {
        _mm_store_si128(reinterpret_cast<__m128i*>(level0), first);
        _mm_store_si128(reinterpret_cast<__m128i*>(level1), first);
    } else {
        using sample_simd::Select;
        const __m128 x = _mm_load_ps(lambda);
        const __m128i minify = _mm_castps_si128(_mm_cmpgt_ps(x, _mm_setzero_ps()));  // NaN: not
        const __m128 lc = sample_simd::ClampRange(x, float(s.firstLevel), float(s.lastLevel));
        if (s.mip == MipMode::Point) {
            __m128i l = _mm_cvttps_epi32(_mm_add_ps(lc, _mm_set1_ps(0.5f)));
            l = Select(_mm_cmpgt_epi32(l, last), last, l);  // std::min(l, last)
            l = Select(minify, l, first);
            _mm_store_si128(reinterpret_cast<__m128i*>(level0), l);
            _mm_store_si128(reinterpret_cast<__m128i*>(level1), l);
        } else {
            const __m128i l0 = _mm_cvttps_epi32(lc);  // lc >= 0: truncation is floor
            __m128i l1 = _mm_add_epi32(l0, _mm_set1_epi32(1));
            l1 = Select(_mm_cmpgt_epi32(l1, last), last, l1);  // std::min(l0 + 1, last)
            const __m128 f =
                _mm_andnot_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(l1, l0)), _mm_sub_ps(lc, _mm_cvtepi32_ps(l0)));
            _mm_store_si128(reinterpret_cast<__m128i*>(level0), Select(minify, l0, first));
            _mm_store_si128(reinterpret_cast<__m128i*>(level1), Select(minify, l1, first));
            _mm_store_ps(frac, _mm_and_ps(_mm_castsi128_ps(minify), f));
        }
    }
    for (unsigned q = 0; q < quadCount; ++q) {
        plans[q].level0 = unsigned(level0[q]);
        plans[q].level1 = unsigned(level1[q]);
        plans[q].frac = frac[q];
    }
    return uniform;
}

#if SOFT9_SAMPLE_AVX2
// A pair of the batch's quads for sample_avx2.h's pair passes: `pair` bit
// 0 for quad q, bit 1 for quad q + 1. One quad alone reads its lanes into
// both halves (so no other lanes' coordinates are read) and stores one.
struct QuadPair {
    unsigned q, pair;
};

[[gnu::always_inline]] inline __attribute__((target("avx2"))) void LoadPair(const float* c, QuadPair p, __m256* out) {
    if (p.pair == 3) {
        *out = _mm256_loadu_ps(c + 4 * p.q);
    } else {
        *out = _mm256_broadcast_ps(reinterpret_cast<const __m128*>(c + 4 * (p.pair == 1 ? p.q : p.q + 1)));
    }
}

[[gnu::always_inline]] inline __attribute__((target("avx2"))) void StorePair(const __m256 c[4], QuadPair p,
                                                                            const SampleBatchLanes& lanes) {
    const unsigned channelStride = lanes.channelStride, quadStride = lanes.quadStride;
    float* const out = lanes.out + p.q * quadStride;
    if (p.pair == 3 && quadStride == 4) {
        // The shader's lane registers: the pair's lanes of a channel are adjacent.
        _mm256_storeu_ps(out, c[0]);
        _mm256_storeu_ps(out + channelStride, c[1]);
        _mm256_storeu_ps(out + 2 * channelStride, c[2]);
        _mm256_storeu_ps(out + 3 * channelStride, c[3]);
        return;
    }
    if (p.pair & 1) {
        _mm_storeu_ps(out, _mm256_castps256_ps128(c[0]));
        _mm_storeu_ps(out + channelStride, _mm256_castps256_ps128(c[1]));
        _mm_storeu_ps(out + 2 * channelStride, _mm256_castps256_ps128(c[2]));
        _mm_storeu_ps(out + 3 * channelStride, _mm256_castps256_ps128(c[3]));
    }
    if (p.pair & 2) {
        float* const second = out + quadStride;
        _mm_storeu_ps(second, _mm256_extractf128_ps(c[0], 1));
        _mm_storeu_ps(second + channelStride, _mm256_extractf128_ps(c[1], 1));
        _mm_storeu_ps(second + 2 * channelStride, _mm256_extractf128_ps(c[2], 1));
        _mm_storeu_ps(second + 3 * channelStride, _mm256_extractf128_ps(c[3], 1));
    }
}

// The quads of `quads` (a subset of the batch's quadCount) that all read
// level `level` bilinearly, through sample_avx2.h's BilinearPair. False
// (nothing written): MakePairLevel's cases.
template <bool kOpaque>
__attribute__((target("avx2"))) bool BilinearBytesBatch(const SamplerSetup& s, unsigned level, unsigned quadCount,
                                                        uint32_t quads, const SampleBatchLanes& lanes) {
    sample_avx2::PairLevel setup;
    if (!sample_avx2::MakePairLevel(*s.texture, s.address, level, &setup)) return false;
    for (unsigned q = 0; q < quadCount; q += 2) {
        const QuadPair p{q, (quads >> q) & 3};
        if (p.pair == 0) continue;
        __m256 u, v, c[4];
        LoadPair(lanes.u, p, &u);
        LoadPair(lanes.v, p, &v);
        sample_avx2::BilinearPair<kOpaque>(setup, u, v, c);
        StorePair(c, p, lanes);
    }
    return true;
}

// The uniform quads of a batch, each with its plan: BilinearPair where the
// plan reads one level (frac not above 0), TrilinearPair where it blends
// two; the two quads of a pair share a register where their plans read
// the same levels the same way. False (nothing written): MakePairLevel's
// cases.
// The setup of `level` in *setup, made unless *made says it holds it
// (made[0]: whether it holds one, made[1]: its level).
[[gnu::always_inline]] inline __attribute__((target("avx2"))) bool SetUpLevel(const SamplerSetup& s, unsigned level,
                                                                             sample_avx2::PairLevel* setup,
                                                                             unsigned made[2]) {
    if (made[0] && made[1] == level) return true;
    made[0] = 1;
    made[1] = level;
    return sample_avx2::MakePairLevel(*s.texture, s.address, level, setup);
}

// The levels' setups of a planned batch (a: level0, b: level1), kept from
// pair to pair (a batch's quads mostly read the same levels).
struct PairLevels {
    sample_avx2::PairLevel a, b{};  // (b zeroed: GCC cannot see that SetUpLevel fills it before use)
    unsigned madeA[2] = {0, 0}, madeB[2] = {0, 0};  // SetUpLevel's
};

// One pair under its plan (the plans of its quads read the same levels the
// same way); the address modes passed MakePairLevel.
template <bool kOpaque>
[[gnu::always_inline]] inline __attribute__((target("avx2"))) void PlannedPair(const SamplerSetup& s, QuadPair p,
                                                                              const UniformPlan* plans,
                                                                              PairLevels* levels,
                                                                              const SampleBatchLanes& lanes) {
    const UniformPlan& plan = plans[p.pair == 2 ? p.q + 1 : p.q];
    __m256 u, v, c[4];
    LoadPair(lanes.u, p, &u);
    LoadPair(lanes.v, p, &v);
    SetUpLevel(s, plan.level0, &levels->a, levels->madeA);
    if (plan.frac > 0.0f) {
        SetUpLevel(s, plan.level1, &levels->b, levels->madeB);
        const __m256 mip = p.pair == 3 ? _mm256_set_m128(_mm_set1_ps(plans[p.q + 1].frac), _mm_set1_ps(plan.frac))
                                       : _mm256_set1_ps(plan.frac);
        sample_avx2::TrilinearPair<kOpaque>(levels->a, levels->b, u, v, mip, c);
    } else {
        sample_avx2::BilinearPair<kOpaque>(levels->a, u, v, c);
    }
    StorePair(c, p, lanes);
}

// The uniform quads of a batch, each with its plan: BilinearPair where the
// plan reads one level (frac not above 0), TrilinearPair where it blends
// two; the two quads of a pair share a register where their plans read
// the same levels the same way. False (nothing written): MakePairLevel's
// cases.
template <bool kOpaque>
__attribute__((target("avx2"))) bool PlannedBytesBatch(const SamplerSetup& s, unsigned quadCount, uint32_t quads,
                                                       const UniformPlan* plans, const SampleBatchLanes& lanes) {
    if (quads == 0) return true;
    PairLevels levels;
    if (!SetUpLevel(s, plans[__builtin_ctz(quads)].level0, &levels.a, levels.madeA)) return false;
    for (unsigned q = 0; q < quadCount; q += 2) {
        const unsigned pair = (quads >> q) & 3;
        if (pair == 0) continue;
        if (pair == 3) {
            const UniformPlan &x = plans[q], &y = plans[q + 1];
            const bool trilinear = x.frac > 0.0f;
            if (x.level0 != y.level0 || trilinear != (y.frac > 0.0f) || (trilinear && x.level1 != y.level1)) {
                PlannedPair<kOpaque>(s, {q, 1}, plans, &levels, lanes);
                PlannedPair<kOpaque>(s, {q, 2}, plans, &levels, lanes);
                continue;
            }
        }
        PlannedPair<kOpaque>(s, {q, pair}, plans, &levels, lanes);
    }
    return true;
}
#endif

// The uniform quads of a batch: AVX2's batch where it applies, the
// per-quad SSE2 pass for the rest.
template <class Fetcher>
void SampleUniformBatch2D(const SamplerSetup& s, unsigned quadCount, uint32_t quads, const UniformPlan* plans,
                          const SampleBatchLanes& lanes) {
#if SOFT9_SAMPLE_AVX2
    if constexpr (kByteFetch<Fetcher>) {
        constexpr bool opaque = std::is_same_v<Fetcher, texel_fetch::X8R8G8B8>;
        if (!s.srgb && g_sampleAvx2.load(std::memory_order_relaxed) &&
            PlannedBytesBatch<opaque>(s, quadCount, quads, plans, lanes)) {
            return;
        }
    }
#endif
    for (unsigned q = 0; quads != 0 && q < quadCount; ++q) {
        if ((quads >> q) & 1) {
            SampleUniform2DSse2<Fetcher>(s, plans[q], lanes.u + 4 * q, lanes.v + 4 * q, nullptr,
                                         lanes.out + q * lanes.quadStride, lanes.channelStride);
        }
    }
}
#endif

// Every case: per-lane LOD, level plan and level passes.
template <class Fetcher, TextureType Type>
[[gnu::noinline]] void SampleQuadGeneral(const SamplerSetup& s, const float* u, const float* v, const float* w, LodInput lodInput,
                       const float* lod, Float4* out) {
    PassCoords centre;
    PrepareCoords<Type>(u, v, w, &centre);

    float lambda[4], levelLambda[4];
    unsigned taps = 1;
    float axis[3] = {0, 0, 0};
    if (!s.needsLod) {
        // One level, one filter: lambda cannot change the result.
        for (int l = 0; l < 4; ++l) lambda[l] = levelLambda[l] = 1.0f;
    } else if (lodInput == LodInput::Explicit) {
        for (int l = 0; l < 4; ++l) lambda[l] = levelLambda[l] = lod[l] + s.lodBias;
    } else {
        const Footprint f = QuadFootprint<Type>(s, u, v, w, centre.face[0]);
        const float major2 = std::max(f.lengthX2, f.lengthY2), minor2 = std::min(f.lengthX2, f.lengthY2);
        // log2(0) = -inf: a quad with one coordinate magnifies.
        const float quadLambda = 0.5f * std::log2(major2);
        bool minifyAll = true;
        for (int l = 0; l < 4; ++l) {
            lambda[l] = quadLambda + s.lodBias + (lodInput == LodInput::Bias ? lod[l] : 0.0f);
            levelLambda[l] = lambda[l];
            minifyAll = minifyAll && lambda[l] > 0.0f;
        }
        if (s.anisotropy > 1 && minifyAll) {
            // D21 [INTERPRET]: N = min(ceil(major / minor), MAXANISOTROPY)
            // taps along the major axis, the level chosen for major / N.
            const float ratio = minor2 > 0.0f ? std::sqrt(major2 / minor2) : float(s.anisotropy);
            // (The ratio's last bits of rounding do not add a tap.)
            taps = unsigned(std::min(std::ceil(ratio * (1.0f - 1.0f / 1024)), float(s.anisotropy)));
            if (taps > 1) {
                const float* major = f.lengthX2 >= f.lengthY2 ? f.rawX : f.rawY;
                axis[0] = major[0], axis[1] = major[1], axis[2] = major[2];
                const float reduce = std::log2(float(taps));
                for (int l = 0; l < 4; ++l) levelLambda[l] -= reduce;
            }
        }
    }

    const LevelPlan plan = PlanLevels(s, lambda, levelLambda);
    const Sampler<Fetcher, Type> sampler{s, u, v, w, centre, taps, axis, plan};
    bool anyMagnify = false, anyMinify = false;
    for (int l = 0; l < 4; ++l) {
        anyMagnify |= plan.magnify[l];
        anyMinify |= !plan.magnify[l];
    }
    if (!anyMinify || s.magFilter == s.minFilter) {
        sampler.Filter(anyMinify ? s.minFilter : s.magFilter, out);
    } else if (!anyMagnify) {
        sampler.Filter(s.minFilter, out);
    } else {
        // Lanes on both sides of lambda = 0 (per-lane LOD or bias).
        Float4 minified[4];
        sampler.Filter(s.magFilter, out);
        sampler.Filter(s.minFilter, minified);
        for (int l = 0; l < 4; ++l) {
            if (!plan.magnify[l]) out[l] = minified[l];
        }
    }
}

// The routines: (r, g, b, a) per lane, or channel by channel.
template <class Fetcher, TextureType Type>
void SampleQuadImpl(const SamplerSetup& s, const float* u, const float* v, const float* w, LodInput lodInput,
                    const float* lod, Float4* out) {
#if SOFT9_SAMPLE_SIMD
    if constexpr (Type == TextureType::Texture2D) {
        UniformPlan plan;
        if (PlanUniform2D<Fetcher>(s, u, v, lodInput, lod, &plan)) {
            SampleUniform2D<Fetcher>(s, plan, u, v, out, nullptr, 0);
            return;
        }
    }
#endif
    SampleQuadGeneral<Fetcher, Type>(s, u, v, w, lodInput, lod, out);
}

// The general path's result split by channel.
template <class Fetcher, TextureType Type>
[[gnu::noinline]] void SampleQuadChannelsGeneral(const SamplerSetup& s, const float* u, const float* v,
                                                 const float* w, LodInput lodInput, const float* lod, float* out,
                                                 unsigned stride) {
    Float4 texels[4];
    SampleQuadGeneral<Fetcher, Type>(s, u, v, w, lodInput, lod, texels);
#if SOFT9_SAMPLE_SIMD
    __m128 m[4];
    for (unsigned l = 0; l < 4; ++l) m[l] = _mm_loadu_ps(&texels[l].r);
    sample_soa::Transpose(m);
    for (unsigned k = 0; k < 4; ++k) _mm_storeu_ps(out + k * stride, m[k]);
#else
    for (unsigned l = 0; l < 4; ++l) {
        out[l] = texels[l].r;
        out[stride + l] = texels[l].g;
        out[2 * stride + l] = texels[l].b;
        out[3 * stride + l] = texels[l].a;
    }
#endif
}

template <class Fetcher, TextureType Type>
void SampleQuadChannelsImpl(const SamplerSetup& s, const float* u, const float* v, const float* w,
                            LodInput lodInput, const float* lod, float* out, unsigned stride) {
#if SOFT9_SAMPLE_SIMD
    if constexpr (Type == TextureType::Texture2D) {
        UniformPlan plan;
        if (PlanUniform2D<Fetcher>(s, u, v, lodInput, lod, &plan)) {
            SampleUniform2D<Fetcher>(s, plan, u, v, nullptr, out, stride);
            return;
        }
    }
#endif
    SampleQuadChannelsGeneral<Fetcher, Type>(s, u, v, w, lodInput, lod, out, stride);
}

// The batch: the uniform 2-D quads together (SampleUniformBatch2D), every
// other quad of the mask through the per-quad routine.
template <class Fetcher, TextureType Type>
void SampleQuadsChannelsImpl(const SamplerSetup& s, unsigned quadCount, uint32_t quadMask, LodInput lodInput,
                             const SampleBatchLanes& lanes) {
    const uint32_t all = (1u << quadCount) - 1;
    quadMask &= all;
    uint32_t rest = quadMask;
#if SOFT9_SAMPLE_SIMD
    if constexpr (Type == TextureType::Texture2D) {
        if (UniformSetup2D<Fetcher>(s)) {
            SampleBatchPlans own;
            SampleBatchPlans& kept = lanes.plans ? *lanes.plans : own;
            if (!SameBatchPlanState(kept, s, quadCount, quadMask, lodInput)) {
                KeepBatchPlanState(s, quadCount, quadMask, lodInput, &kept);
                kept.uniform = PlanUniformQuads(s, quadCount, quadMask, lodInput, lanes, kept.plans);
            }
            SampleUniformBatch2D<Fetcher>(s, quadCount, kept.uniform, kept.plans, lanes);
            rest &= ~kept.uniform;
        }
    }
#endif
    if (rest == 0 && quadMask == all) return;  // (the common case: every quad sampled above)
    for (unsigned q = 0; q < quadCount; ++q) {
        float* out = lanes.out + q * lanes.quadStride;
        if ((rest >> q) & 1) {
            SampleQuadChannelsImpl<Fetcher, Type>(s, lanes.u + 4 * q, lanes.v + 4 * q,
                                                  lanes.w ? lanes.w + 4 * q : nullptr, lodInput,
                                                  lanes.lod ? lanes.lod + 4 * q : nullptr, out, lanes.channelStride);
        } else if (!((quadMask >> q) & 1)) {
            FillChannelsNoTexture(out, lanes.channelStride);
        }
    }
}

template <class Fetcher>
void SampleQuadsChannelsFor(const SamplerSetup& s, unsigned quadCount, uint32_t quadMask, LodInput lodInput,
                            const SampleBatchLanes& lanes) {
    switch (s.texture->type) {
        case TextureType::Cube: return SampleQuadsChannelsImpl<Fetcher, TextureType::Cube>(s, quadCount, quadMask, lodInput, lanes);
        case TextureType::Volume: return SampleQuadsChannelsImpl<Fetcher, TextureType::Volume>(s, quadCount, quadMask, lodInput, lanes);
        default: return SampleQuadsChannelsImpl<Fetcher, TextureType::Texture2D>(s, quadCount, quadMask, lodInput, lanes);
    }
}

template <class Fetcher>
SampleQuadRoutine PickForType(TextureType type) {
    switch (type) {
        case TextureType::Cube: return &SampleQuadImpl<Fetcher, TextureType::Cube>;
        case TextureType::Volume: return &SampleQuadImpl<Fetcher, TextureType::Volume>;
        default: return &SampleQuadImpl<Fetcher, TextureType::Texture2D>;
    }
}

template <class Fetcher>
SampleQuadChannelsRoutine PickChannelsForType(TextureType type) {
    switch (type) {
        case TextureType::Cube: return &SampleQuadChannelsImpl<Fetcher, TextureType::Cube>;
        case TextureType::Volume: return &SampleQuadChannelsImpl<Fetcher, TextureType::Volume>;
        default: return &SampleQuadChannelsImpl<Fetcher, TextureType::Texture2D>;
    }
}

}  // namespace

bool UseSampleQuadAvx2(bool enable) {
#if SOFT9_SAMPLE_AVX2
    g_sampleAvx2.store(enable && CpuHasAvx2(), std::memory_order_relaxed);
    return g_sampleAvx2.load(std::memory_order_relaxed);
#else
    (void)enable;
    return false;
#endif
}

SampleQuadRoutine PickSampleQuadRoutine(TextureType type, TexelFetchKind fetch) {
    switch (fetch) {
        case TexelFetchKind::A8R8G8B8: return PickForType<texel_fetch::A8R8G8B8>(type);
        case TexelFetchKind::X8R8G8B8: return PickForType<texel_fetch::X8R8G8B8>(type);
        case TexelFetchKind::Float4: return PickForType<texel_fetch::Float4Texels>(type);
        default: return PickForType<texel_fetch::Decoded>(type);
    }
}

SampleQuadChannelsRoutine PickSampleQuadChannelsRoutine(TextureType type, TexelFetchKind fetch) {
    switch (fetch) {
        case TexelFetchKind::A8R8G8B8: return PickChannelsForType<texel_fetch::A8R8G8B8>(type);
        case TexelFetchKind::X8R8G8B8: return PickChannelsForType<texel_fetch::X8R8G8B8>(type);
        case TexelFetchKind::Float4: return PickChannelsForType<texel_fetch::Float4Texels>(type);
        default: return PickChannelsForType<texel_fetch::Decoded>(type);
    }
}

// (Dispatched here rather than through a routine pointer in SamplerSetup,
// whose size the pixel pipeline's setup pins: once per batch, the switch
// costs a few instructions.)
void SampleQuadsChannels(const SamplerSetup& s, unsigned quadCount, uint32_t quadMask, LodInput lodInput,
                         const SampleBatchLanes& lanes) {
    if (!s.valid) {
        FillBatchNoTexture(quadCount, lanes);
        return;
    }
#if SOFT9_SAMPLE_AVX2
    if (s.oneLevelBilinear && g_sampleAvx2.load(std::memory_order_relaxed)) {
        // SampleQuadsChannelsImpl's uniform case with the LOD that cannot
        // matter, without the checks it makes on the way there.
        const uint32_t all = (1u << quadCount) - 1;
        const uint32_t quads = quadMask & all;
        const bool done = s.fetch == TexelFetchKind::X8R8G8B8
                              ? BilinearBytesBatch<true>(s, s.firstLevel, quadCount, quads, lanes)
                              : BilinearBytesBatch<false>(s, s.firstLevel, quadCount, quads, lanes);
        if (done) {
            for (unsigned q = 0; quads != all && q < quadCount; ++q) {
                if (!((quads >> q) & 1)) FillChannelsNoTexture(lanes.out + q * lanes.quadStride, lanes.channelStride);
            }
            return;
        }
    }
#endif
    switch (s.fetch) {
        case TexelFetchKind::A8R8G8B8: return SampleQuadsChannelsFor<texel_fetch::A8R8G8B8>(s, quadCount, quadMask, lodInput, lanes);
        case TexelFetchKind::X8R8G8B8: return SampleQuadsChannelsFor<texel_fetch::X8R8G8B8>(s, quadCount, quadMask, lodInput, lanes);
        case TexelFetchKind::Float4: return SampleQuadsChannelsFor<texel_fetch::Float4Texels>(s, quadCount, quadMask, lodInput, lanes);
        default: return SampleQuadsChannelsFor<texel_fetch::Decoded>(s, quadCount, quadMask, lodInput, lanes);
    }
}

}  // namespace soft9
