#include "core/render/pixel_pipeline_shader_fill.h"

#include "core/raster/argb_quad_simd.h"
#include "core/render/pixel_shader_stage.h"

#include <algorithm>
#include <cstring>

namespace soft9 {

#if defined(__SSE2__)

bool ShaderFillApplies(const PixelPipelineSetup& setup) {
    if (!setup.shader.program) return false;
    const ShaderInterface& io = InterfaceOf(*setup.shader.program);
    return !io.writesDepth && setup.shader.inputVaryings.size() == io.inputs.size();
}

namespace {

// The most lane rows one batch fills (input components the shader
// declares); a program with more takes the general path.
constexpr unsigned kMaxLaneRows = 64;

// One input component evaluated from a plane into its lane row.
struct PlaneRow {
    __m128 atOrigin, ddx, ddy;
    float* row;  // ShaderBatch input register's component: 16 lanes
};

// One input component that is a constant (flat shading) or 0 (an input
// with no varying).
struct ConstantRow {
    float value;
    float* row;
};

// Where a triangle's batches put each declared input component, resolved
// once per call.
struct ShaderFillRows {
    PlaneRow planes[kMaxLaneRows];
    ConstantRow constants[kMaxLaneRows];
    unsigned planeCount = 0, constantCount = 0;

    bool Resolve(const PixelShaderSetup& shader, const TriangleInterpolants& triangle, LaneVec4* inputs) {
        // Per varying component: its plane (index) or constant (0x80 | index).
        uint8_t source[kVaryingComponentCount];
        std::memset(source, 0xFF, sizeof source);
        for (unsigned j = 0; j < triangle.perspectiveCount; ++j) source[triangle.perspectiveComponent[j]] = uint8_t(j);
        for (unsigned j = 0; j < triangle.constantCount; ++j)
            source[triangle.constantComponent[j]] = uint8_t(0x80u | j);
        const ShaderInterface& io = InterfaceOf(*shader.program);
        const size_t inputCount = shader.inputVaryings.size();
        for (size_t i = 0; i < inputCount; ++i) {
            const int slot = shader.inputVaryings[i];
            const unsigned mask = io.inputs[i].mask;
            for (unsigned c = 0; c < 4; ++c) {
                if (!(mask & (1u << c))) continue;
                if (planeCount + constantCount >= kMaxLaneRows) return false;
                float* const row = inputs[i].c[c];
                if (slot < 0) {
                    constants[constantCount++] = {0.0f, row};
                    continue;
                }
                const uint8_t from = source[unsigned(slot) * 4 + c];
                if (from == 0xFF) return false;  // not interpolated: the general path's business
                if (from & 0x80u) {
                    constants[constantCount++] = {triangle.constant[from & 0x7Fu], row};
                    continue;
                }
                const AttributePlane& plane = triangle.perspective[from];
                planes[planeCount++] = {_mm_set1_ps(plane.atOrigin), _mm_set1_ps(plane.ddx), _mm_set1_ps(plane.ddy),
                                        row};
            }
        }
        return true;
    }
};

inline unsigned CountPixels(QuadMask mask) { return unsigned(__builtin_popcount(mask)); }

// Fog: the merger's fog runs (false: the loop has no step for it).
template <bool HasAlpha, bool Blend, bool AlphaOne, bool UnitWeight, bool Tests, bool Fog>
uint64_t ShadeShaderQuadsWith(const PixelPipelineSetup& setup, const TriangleInterpolants& triangle,
                              const MergePrimitive& primitive, const ShaderFillRows& rows, FillFogPlanes& fog,
                              ShaderBatch& b, const RasterQuad* quads, unsigned count) {
    const PixelShaderSetup& shader = setup.shader;
    const ShaderInterface& io = InterfaceOf(*shader.program);
    const bool counting = Tests && setup.occlusionSamples != nullptr;
    const bool readsZ = (Tests && setup.merger.depthStencil.run != nullptr) || (Fog && fog.fromZ());
    const bool saturate = shader.saturateColor;
    const bool readsPosition = io.readsPosition, readsFace = io.readsFace;
    const bool writesColor0 = io.colorOutputs & 1u;
    const bool frontFacing = primitive.counterClockwise == (shader.cullMode == D3DCULL_CW);
    const __m128 one = _mm_set1_ps(1.0f), minimumWeight = _mm_set1_ps(triangle.minimumWeight);
    const FillPlaneLanes weight(triangle.weight), z(triangle.z);
    const __m128 zDdy = z.ddy, weightDdy = weight.ddy;
    uint64_t passed = 0;
    for (unsigned first = 0; first < count; first += 4) {
        const unsigned n = std::min(4u, count - first);
        const RasterQuad* const group = quads + first;
        // Lanes of absent quads repeat the last quad (run, never read), as
        // RunPixelShaderQuads has them.
        __m128 x[4], y[4], inverseQ[4] = {one, one, one, one};
#pragma GCC unroll 4
        for (unsigned q = 0; q < 4; ++q) {
            const RasterQuad& quad = group[std::min(q, n - 1)];
            x[q] = FillPixelX(quad.x, triangle.originX);
            y[q] = FillPixelY(quad.y, triangle.originY);
            if constexpr (!UnitWeight) {
                // InterpolatePerspective: q clamped to minimumWeight
                // (MAXPS(q, min)), then v * (1 / q).
                const __m128 w = _mm_add_ps(_mm_add_ps(weight.atOrigin, _mm_mul_ps(weight.ddx, x[q])),
                                            _mm_mul_ps(weightDdy, y[q]));
                inverseQ[q] = _mm_div_ps(one, _mm_max_ps(w, minimumWeight));
            }
        }
        for (unsigned j = 0; j < rows.planeCount; ++j) {
            const PlaneRow& plane = rows.planes[j];
#pragma GCC unroll 4
            for (unsigned q = 0; q < 4; ++q) {
                __m128 value = _mm_add_ps(_mm_add_ps(plane.atOrigin, _mm_mul_ps(plane.ddx, x[q])),
                                          _mm_mul_ps(plane.ddy, y[q]));
                if constexpr (!UnitWeight) value = _mm_mul_ps(value, inverseQ[q]);
                _mm_storeu_ps(plane.row + 4 * q, value);
            }
        }
        for (unsigned j = 0; j < rows.constantCount; ++j) {
            const __m128 value = _mm_set1_ps(rows.constants[j].value);
            float* const row = rows.constants[j].row;
            for (unsigned q = 0; q < 4; ++q) _mm_storeu_ps(row + 4 * q, value);
        }
        if (readsPosition) {
            for (unsigned q = 0; q < 4; ++q) {
                const RasterQuad& quad = group[std::min(q, n - 1)];
                for (unsigned p = 0; p < 4; ++p) {
                    b.position[0][q * 4 + p] = float(quad.x + int32_t(p & 1));
                    b.position[1][q * 4 + p] = float(quad.y + int32_t(p >> 1));
                }
            }
        }
        if (readsFace) std::fill(b.face, b.face + kShaderLanes, frontFacing ? 1.0f : -1.0f);
        if (!writesColor0) std::memset(&b.color[0], 0, sizeof b.color[0]);
        b.laneMask = n >= 4 ? 0xFFFFu : (1u << (4 * n)) - 1u;
        b.killed = 0;
        RunShader(*shader.program, shader.constants, shader.samplers, &b);

        const uint32_t killed = b.killed;
        const LaneVec4& color = b.color[0];
        for (unsigned q = 0; q < n; ++q) {
            const RasterQuad& quad = group[q];
            const QuadMask live = quad.coverage & ~QuadMask((killed >> (4 * q)) & 0xFu) & kFullQuad;
            if (!live) continue;
            alignas(16) float depth[kQuadPixels];
            __m128 zx = _mm_setzero_ps();
            if (readsZ) {
                zx = _mm_add_ps(_mm_add_ps(z.atOrigin, _mm_mul_ps(z.ddx, x[q])), _mm_mul_ps(zDdy, y[q]));
                _mm_store_ps(depth, zx);
            }
            __m128 r = _mm_loadu_ps(&color.c[0][q * 4]), g = _mm_loadu_ps(&color.c[1][q * 4]);
            __m128 bl = _mm_loadu_ps(&color.c[2][q * 4]), a = _mm_loadu_ps(&color.c[3][q * 4]);
            if constexpr (Fog) {
                // ps_1_x's std::clamp to 0..1 as the color leaves the shader
                // (ClampUnitLanes: NaN and -0 kept), which the fog blend
                // sees; then the merger's fog on the color as it is.
                if (saturate) {
                    r = ClampUnitLanes(r);
                    g = ClampUnitLanes(g);
                    bl = ClampUnitLanes(bl);
                    a = ClampUnitLanes(a);
                }
                fog.Row(y[q]);
                fog.Apply<UnitWeight>(x[q], zx, inverseQ[q], r, g, bl);
            }
            // The merger's saturation of the color (NaN -> 0).
            const QuadMask written = MergeFillQuad<HasAlpha, Blend, Tests, AlphaOne>(
                setup.merger, primitive, unsigned(quad.x), unsigned(quad.y), live, depth, SaturateLanes(r),
                SaturateLanes(g), SaturateLanes(bl), SaturateLanes(a));
            if (counting) passed += CountPixels(written);
        }
    }
    return passed;
}

template <bool HasAlpha, bool Blend, bool AlphaOne, bool Fog>
uint64_t ShadeShaderQuadsTested(const PixelPipelineSetup& setup, const TriangleInterpolants& triangle,
                                const MergePrimitive& primitive, const ShaderFillRows& rows, FillFogPlanes& fog,
                                ShaderBatch& b, const RasterQuad* quads, unsigned count) {
    const bool tests = FillNeedsTests(setup.merger, setup.occlusionSamples);
    if (triangle.unitWeight) {
        return tests ? ShadeShaderQuadsWith<HasAlpha, Blend, AlphaOne, true, true, Fog>(setup, triangle, primitive,
                                                                                        rows, fog, b, quads, count)
                     : ShadeShaderQuadsWith<HasAlpha, Blend, AlphaOne, true, false, Fog>(setup, triangle, primitive,
                                                                                         rows, fog, b, quads, count);
    }
    return tests ? ShadeShaderQuadsWith<HasAlpha, Blend, AlphaOne, false, true, Fog>(setup, triangle, primitive, rows,
                                                                                     fog, b, quads, count)
                 : ShadeShaderQuadsWith<HasAlpha, Blend, AlphaOne, false, false, Fog>(setup, triangle, primitive,
                                                                                      rows, fog, b, quads, count);
}

template <bool HasAlpha, bool Blend, bool AlphaOne>
uint64_t ShadeShaderQuadsFogged(const PixelPipelineSetup& setup, const TriangleInterpolants& triangle,
                                const MergePrimitive& primitive, const ShaderFillRows& rows, FillFogPlanes& fog,
                                ShaderBatch& b, const RasterQuad* quads, unsigned count) {
    return fog.on() ? ShadeShaderQuadsTested<HasAlpha, Blend, AlphaOne, true>(setup, triangle, primitive, rows, fog,
                                                                              b, quads, count)
                    : ShadeShaderQuadsTested<HasAlpha, Blend, AlphaOne, false>(setup, triangle, primitive, rows,
                                                                               fog, b, quads, count);
}

}  // namespace

bool ShadeShaderFillRasterQuads(FillMergePath path, const PixelPipelineSetup& setup,
                                const TriangleInterpolants& planes, const MergePrimitive& primitive,
                                const RasterQuad* quads, unsigned count, uint64_t* passed) {
    const PixelShaderLanes lanes = ThreadPixelShaderLanes(setup.shader.inputVaryings.size());
    ShaderFillRows rows;
    if (!rows.Resolve(setup.shader, planes, lanes.inputs)) return false;
    FillFogPlanes fog;  // off unless the merger fogs
    if (setup.merger.fog.kind != PixelFogKind::None && !fog.Init(setup.merger.fog, setup.layout, planes))
        return false;
    ShaderBatch& b = *lanes.batch;
    b.inputs = lanes.inputs;
    b.outputs = nullptr;
    switch (path) {
        case FillMergePath::BlendArgb:
            *passed = ShadeShaderQuadsFogged<true, true, false>(setup, planes, primitive, rows, fog, b, quads, count);
            return true;
        case FillMergePath::BlendXrgb:
            *passed = ShadeShaderQuadsFogged<false, true, false>(setup, planes, primitive, rows, fog, b, quads, count);
            return true;
        case FillMergePath::WriteArgb:
            *passed = ShadeShaderQuadsFogged<true, false, false>(setup, planes, primitive, rows, fog, b, quads, count);
            return true;
        case FillMergePath::WriteXrgb:
            *passed = ShadeShaderQuadsFogged<false, false, false>(setup, planes, primitive, rows, fog, b, quads, count);
            return true;
        case FillMergePath::BlendArgbAlphaOne:
            *passed = ShadeShaderQuadsFogged<true, true, true>(setup, planes, primitive, rows, fog, b, quads, count);
            return true;
        case FillMergePath::None: break;
    }
    return false;
}

#else  // no SSE2: the general path everywhere

bool ShaderFillApplies(const PixelPipelineSetup&) { return false; }

bool ShadeShaderFillRasterQuads(FillMergePath, const PixelPipelineSetup&, const TriangleInterpolants&,
                                const MergePrimitive&, const RasterQuad*, unsigned, uint64_t*) {
    return false;
}

#endif

}  // namespace soft9
