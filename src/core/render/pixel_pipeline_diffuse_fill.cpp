#include "core/render/pixel_pipeline_diffuse_fill.h"

#include "core/raster/argb_quad_simd.h"
#include "core/render/fill_quad_pairs.h"
#include "core/render/pixel_pipeline_diffuse_fill_pairs.h"

#include <cstring>

namespace soft9 {

#if defined(__SSE2__)

bool DiffuseFillStages(const PixelPipelineSetup& setup) {
    const TextureStageSetup& stages = setup.stages;
    if (setup.shader.program || !stages.singleSelection || stages.textureReadMask != 0) return false;
    // Both selections read the interpolated diffuse color.
    StageColors probe;
    TextureStageQuadInputs inputs;
    inputs.diffuse = &probe;
    inputs.specular = &probe + 1;  // any other address: never the diffuse one
    return SelectedStageSource(stages, inputs, false) == &probe && SelectedStageSource(stages, inputs, true) == &probe;
}

DiffuseFillPath DiffuseFillPathOf(const PixelPipelineSetup& setup) {
    // The interpolated-quad form has no specular add and no fog.
    if (!DiffuseFillStages(setup) || setup.specularEnable || setup.merger.fog.kind != PixelFogKind::None)
        return DiffuseFillPath::None;
    const FillMergePath path = FillMergePathOf(setup.merger);
    return path == FillMergePath::BlendArgbAlphaOne ? DiffuseFillPath::None : path;  // not on this path
}

namespace {

bool NeedsTests(const PixelPipelineSetup& setup) { return FillNeedsTests(setup.merger, setup.occlusionSamples); }

inline unsigned CountPixels(QuadMask mask) { return unsigned(__builtin_popcount(mask)); }

// Tests: a depth/stencil test runs or an occlusion query counts (false:
// neither, and the loop has no per-quad branch for them).
template <bool HasAlpha, bool Blend, bool Tests>
uint64_t ShadeQuadsWith(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                        const QuadInterpolants* quads, const int32_t* quadX, const int32_t* quadY,
                        const uint32_t* coverage, unsigned count) {
    const bool counting = Tests && setup.occlusionSamples != nullptr;
    uint64_t passed = 0;
    for (unsigned q = 0; q < count; ++q) {
        const QuadMask live = coverage[q] & kFullQuad;
        if (!live) continue;
        const float(*diffuse)[4] = quads[q].varying + kVaryingDiffuse * 4;
        const QuadMask written = MergeFillQuad<HasAlpha, Blend, Tests>(
            setup.merger, primitive, unsigned(quadX[q]), unsigned(quadY[q]), live, quads[q].z,
            SaturateLanes(_mm_loadu_ps(diffuse[0])), SaturateLanes(_mm_loadu_ps(diffuse[1])),
            SaturateLanes(_mm_loadu_ps(diffuse[2])), SaturateLanes(_mm_loadu_ps(diffuse[3])));
        if (counting) passed += CountPixels(written);
    }
    return passed;
}

// The planes a batch reads besides diffuse and z: the specular color (with
// SPECULARENABLE) and the fog's.
struct DiffuseFillExtras {
    bool specular = false;
    const AttributePlane* specularPlanes[3] = {nullptr, nullptr, nullptr};  // r, g, b
    FillPlaneLanes specularLanes[3];  // of specularPlanes, for batches of more than one quad
    FillFogPlanes fog;
};

// A plane's values at the quad's pixels x, y: FillPlaneLanes's
// (atOrigin + ddx * x) + ddy * y, for a batch of one quad (the pixel-sized
// triangles of a dense mesh), where setting up the lanes and the row cost
// more than the one evaluation.
[[gnu::always_inline]] inline __m128 PlaneAt(const AttributePlane& plane, __m128 x, __m128 y) {
    return _mm_add_ps(_mm_add_ps(_mm_set1_ps(plane.atOrigin), _mm_mul_ps(_mm_set1_ps(plane.ddx), x)),
                      _mm_mul_ps(_mm_set1_ps(plane.ddy), y));
}

// ShadeRasterQuadsWith for one quad: the same operations on the same
// values, the planes evaluated where they are read.
template <bool HasAlpha, bool Blend, bool UnitWeight, bool Tests, bool Extras>
uint64_t ShadeOneRasterQuadWith(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                const MergePrimitive& primitive, const AttributePlane* const* diffuse,
                                DiffuseFillExtras& extras, const RasterQuad& quad) {
    const QuadMask live = quad.coverage & kFullQuad;
    if (!live) return 0;
    FillFogPlanes& fog = extras.fog;
    const bool fogOn = Extras && fog.on();
    const bool specular = Extras && extras.specular;
    const bool readsZ = (Tests && setup.merger.depthStencil.run != nullptr) || (fogOn && fog.fromZ());
    const __m128 y = FillPixelY(quad.y, planes.originY);
    const __m128 x = FillPixelX(quad.x, planes.originX);
    if constexpr (Extras) {
        if (fogOn) fog.Row(y);
    }
    alignas(16) float depth[kQuadPixels];
    __m128 zx = _mm_setzero_ps();
    if (readsZ) {
        zx = PlaneAt(planes.z, x, y);
        _mm_store_ps(depth, zx);
    }
    __m128 vr = PlaneAt(*diffuse[0], x, y), vg = PlaneAt(*diffuse[1], x, y), vb = PlaneAt(*diffuse[2], x, y),
           va = PlaneAt(*diffuse[3], x, y);
    __m128 inverseQ = _mm_set1_ps(1.0f);
    if constexpr (!UnitWeight)
        inverseQ = FillInverseWeight(PlaneAt(planes.weight, x, y), _mm_set1_ps(planes.minimumWeight));
    FillDiffuseColor<UnitWeight>(inverseQ, vr, vg, vb, va);
    if constexpr (Extras) {
        if (specular) {
            const auto interpolate = [&](const AttributePlane& plane) {
                const __m128 value = PlaneAt(plane, x, y);
                if constexpr (UnitWeight) return value;
                return _mm_mul_ps(value, inverseQ);
            };
            AddFillSpecular(SaturateLanes(interpolate(*extras.specularPlanes[0])),
                            SaturateLanes(interpolate(*extras.specularPlanes[1])),
                            SaturateLanes(interpolate(*extras.specularPlanes[2])), vr, vg, vb);
        }
        if (fogOn) fog.Apply<UnitWeight>(x, zx, inverseQ, vr, vg, vb);
        vr = SaturateLanes(vr);
        vg = SaturateLanes(vg);
        vb = SaturateLanes(vb);
    }
    const QuadMask written = MergeFillQuad<HasAlpha, Blend, Tests>(
        setup.merger, primitive, unsigned(quad.x), unsigned(quad.y), live, depth, vr, vg, vb, va);
    return Tests && setup.occlusionSamples != nullptr ? CountPixels(written) : 0;
}

// Extras: the specular add or fog runs (false: neither, and the loop has
// no branch for them).
template <bool HasAlpha, bool Blend, bool UnitWeight, bool Tests, bool Extras>
uint64_t ShadeRasterQuadsWith(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                              const MergePrimitive& primitive, const AttributePlane* const* diffuse,
                              DiffuseFillExtras& extras, const RasterQuad* quads, unsigned count) {
    if constexpr (Extras) {
        if (extras.specular) {
            for (unsigned c = 0; c < 3; ++c) extras.specularLanes[c] = FillPlaneLanes(*extras.specularPlanes[c]);
        }
    }
    const bool counting = Tests && setup.occlusionSamples != nullptr;
    FillFogPlanes& fog = extras.fog;
    const bool fogOn = Extras && fog.on();
    const bool specular = Extras && extras.specular;
    const bool readsZ = (Tests && setup.merger.depthStencil.run != nullptr) || (fogOn && fog.fromZ());
    FillPlaneLanes z(planes.z), weight(planes.weight);
    FillPlaneLanes r(*diffuse[0]), g(*diffuse[1]), b(*diffuse[2]), a(*diffuse[3]);
    const __m128 minimumWeight = _mm_set1_ps(planes.minimumWeight), one = _mm_set1_ps(1.0f);
    uint64_t passed = 0;
    bool haveRow = false;
    int32_t rowY = 0;
    for (unsigned q = 0; q < count; ++q) {
        const RasterQuad& quad = quads[q];
        const QuadMask live = quad.coverage & kFullQuad;
        if (!live) continue;
        if (!haveRow || quad.y != rowY) {
            haveRow = true;
            rowY = quad.y;
            const __m128 y = FillPixelY(quad.y, planes.originY);
            r.Row(y);
            g.Row(y);
            b.Row(y);
            a.Row(y);
            if (readsZ) z.Row(y);
            if constexpr (!UnitWeight) weight.Row(y);
            if constexpr (Extras) {
                if (specular) {
                    for (FillPlaneLanes& lanes : extras.specularLanes) lanes.Row(y);
                }
                if (fogOn) extras.fog.Row(y);
            }
        }
        const __m128 x = FillPixelX(quad.x, planes.originX);
        alignas(16) float depth[kQuadPixels];
        __m128 zx = _mm_setzero_ps();
        if (readsZ) {
            zx = z.At(x);
            _mm_store_ps(depth, zx);
        }
        __m128 vr = r.At(x), vg = g.At(x), vb = b.At(x), va = a.At(x);
        __m128 inverseQ = one;
        if constexpr (!UnitWeight) inverseQ = FillInverseWeight(weight.At(x), minimumWeight);
        FillDiffuseColor<UnitWeight>(inverseQ, vr, vg, vb, va);
        if constexpr (Extras) {
            if (specular) {
                const auto interpolate = [&](const FillPlaneLanes& lanes) {
                    const __m128 value = lanes.At(x);
                    if constexpr (UnitWeight) return value;
                    return _mm_mul_ps(value, inverseQ);
                };
                AddFillSpecular(SaturateLanes(interpolate(extras.specularLanes[0])),
                                SaturateLanes(interpolate(extras.specularLanes[1])),
                                SaturateLanes(interpolate(extras.specularLanes[2])), vr, vg, vb);
            }
            if (fogOn) fog.Apply<UnitWeight>(x, zx, inverseQ, vr, vg, vb);
            // The merger's saturation.
            vr = SaturateLanes(vr);
            vg = SaturateLanes(vg);
            vb = SaturateLanes(vb);
        }
        const QuadMask written = MergeFillQuad<HasAlpha, Blend, Tests>(
            setup.merger, primitive, unsigned(quad.x), unsigned(quad.y), live, depth, vr, vg, vb, va);
        if (counting) passed += CountPixels(written);
    }
    return passed;
}

template <bool HasAlpha, bool Blend>
uint64_t ShadeQuadsTested(const PixelPipelineSetup& setup, const MergePrimitive& primitive,
                          const QuadInterpolants* quads, const int32_t* quadX, const int32_t* quadY,
                          const uint32_t* coverage, unsigned count) {
    return NeedsTests(setup)
               ? ShadeQuadsWith<HasAlpha, Blend, true>(setup, primitive, quads, quadX, quadY, coverage, count)
               : ShadeQuadsWith<HasAlpha, Blend, false>(setup, primitive, quads, quadX, quadY, coverage, count);
}

// The smallest batch the two-quad form takes: below it (small triangles,
// a few quads, seldom two adjacent full ones) its per-batch set-up costs
// more than it saves (geometry_lit: 1.2 % more instructions with 2).
constexpr unsigned kPairBatchQuads = 8;

// Two quads per AVX2 register where they allow (the same bits). Out of
// line, so that the SSE2 loops stay inlined into their callers.
template <bool HasAlpha, bool Blend>
[[gnu::noinline]] uint64_t ShadeRasterQuadPairs(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                                const MergePrimitive& primitive, const AttributePlane* const* diffuse,
                                                const RasterQuad* quads, unsigned count, bool tests) {
    if (planes.unitWeight) {
        return tests ? ShadeDiffuseFillQuadPairs<HasAlpha, Blend, true, true>(setup, planes, primitive, diffuse, quads,
                                                                              count)
                     : ShadeDiffuseFillQuadPairs<HasAlpha, Blend, true, false>(setup, planes, primitive, diffuse,
                                                                               quads, count);
    }
    return tests ? ShadeDiffuseFillQuadPairs<HasAlpha, Blend, false, true>(setup, planes, primitive, diffuse, quads,
                                                                           count)
                 : ShadeDiffuseFillQuadPairs<HasAlpha, Blend, false, false>(setup, planes, primitive, diffuse, quads,
                                                                            count);
}

template <bool HasAlpha, bool Blend, bool Extras>
uint64_t ShadeRasterQuadsTested(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                const MergePrimitive& primitive, const AttributePlane* const* diffuse,
                                DiffuseFillExtras& extras, const RasterQuad* quads, unsigned count) {
    const bool tests = NeedsTests(setup);
    if (count == 1) {
        // Before the batch loop's call, whose set-up a single quad does not need.
        if (planes.unitWeight) {
            return tests ? ShadeOneRasterQuadWith<HasAlpha, Blend, true, true, Extras>(setup, planes, primitive, diffuse,
                                                                                       extras, quads[0])
                         : ShadeOneRasterQuadWith<HasAlpha, Blend, true, false, Extras>(setup, planes, primitive,
                                                                                        diffuse, extras, quads[0]);
        }
        return tests ? ShadeOneRasterQuadWith<HasAlpha, Blend, false, true, Extras>(setup, planes, primitive, diffuse,
                                                                                    extras, quads[0])
                     : ShadeOneRasterQuadWith<HasAlpha, Blend, false, false, Extras>(setup, planes, primitive, diffuse,
                                                                                     extras, quads[0]);
    }
    if (!Extras && count >= kPairBatchQuads && FillQuadPairsEnabled())
        return ShadeRasterQuadPairs<HasAlpha, Blend>(setup, planes, primitive, diffuse, quads, count, tests);
    if (planes.unitWeight) {
        return tests ? ShadeRasterQuadsWith<HasAlpha, Blend, true, true, Extras>(setup, planes, primitive, diffuse,
                                                                                 extras, quads, count)
                     : ShadeRasterQuadsWith<HasAlpha, Blend, true, false, Extras>(setup, planes, primitive, diffuse,
                                                                                  extras, quads, count);
    }
    return tests ? ShadeRasterQuadsWith<HasAlpha, Blend, false, true, Extras>(setup, planes, primitive, diffuse,
                                                                              extras, quads, count)
                 : ShadeRasterQuadsWith<HasAlpha, Blend, false, false, Extras>(setup, planes, primitive, diffuse,
                                                                               extras, quads, count);
}

template <bool HasAlpha, bool Blend>
uint64_t ShadeRasterQuadsWeighted(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                  const MergePrimitive& primitive, const AttributePlane* const* diffuse,
                                  DiffuseFillExtras& extras, const RasterQuad* quads, unsigned count) {
    return extras.specular || setup.merger.fog.kind != PixelFogKind::None
               ? ShadeRasterQuadsTested<HasAlpha, Blend, true>(setup, planes, primitive, diffuse, extras, quads, count)
               : ShadeRasterQuadsTested<HasAlpha, Blend, false>(setup, planes, primitive, diffuse, extras, quads,
                                                                count);
}

// SetupTriangleInterpolants writes the planes of the active slots in
// increasing slot order, components x, y, z, w: diffuse (slot 0) first,
// specular next when it is active and interpolated. When planes first..
// first + 3 are slot's four components in order, points `out` at them (one
// 4-byte compare instead of a search per batch, which is one quad for small
// triangles).
bool InSlotOrder(const TriangleInterpolants& planes, unsigned slot, unsigned first, const AttributePlane** out) {
    if (planes.perspectiveCount < first + 4) return false;
    uint32_t components;
    std::memcpy(&components, planes.perspectiveComponent + first, 4);
    const uint32_t c0 = slot * 4;
    if (components != (c0 | (c0 + 1) << 8 | (c0 + 2) << 16 | (c0 + 3) << 24)) return false;
    for (unsigned c = 0; c < 4; ++c) out[c] = &planes.perspective[first + c];
    return true;
}

}  // namespace

uint64_t ShadeDiffuseFillQuads(DiffuseFillPath path, const PixelPipelineSetup& setup,
                               const MergePrimitive& primitive, const QuadInterpolants* quads, const int32_t* quadX,
                               const int32_t* quadY, const uint32_t* coverage, unsigned count) {
    switch (path) {
        case DiffuseFillPath::BlendArgb:
            return ShadeQuadsTested<true, true>(setup, primitive, quads, quadX, quadY, coverage, count);
        case DiffuseFillPath::BlendXrgb:
            return ShadeQuadsTested<false, true>(setup, primitive, quads, quadX, quadY, coverage, count);
        case DiffuseFillPath::WriteArgb:
            return ShadeQuadsTested<true, false>(setup, primitive, quads, quadX, quadY, coverage, count);
        case DiffuseFillPath::WriteXrgb:
            return ShadeQuadsTested<false, false>(setup, primitive, quads, quadX, quadY, coverage, count);
        case DiffuseFillPath::None:
        case DiffuseFillPath::BlendArgbAlphaOne: break;
    }
    return 0;
}

bool ShadeDiffuseFillRasterQuads(DiffuseFillPath path, const PixelPipelineSetup& setup,
                                 const TriangleInterpolants& planes, const MergePrimitive& primitive,
                                 const RasterQuad* quads, unsigned count, uint64_t* passed) {
    // z is read when a test runs or fog is from z; InterpolateQuad's other
    // rows (rhw unless fog is from w, the constant components) are not read
    // on this path.
    const AttributePlane* diffuse[4] = {nullptr, nullptr, nullptr, nullptr};
    const AttributePlane* specular[4] = {nullptr, nullptr, nullptr, nullptr};
    // In slot order (the usual layout) every plane read is there; otherwise
    // a search, and a missing plane (flat colors are constants) takes the
    // general path.
    if (!InSlotOrder(planes, kVaryingDiffuse, 0, diffuse) ||
        (setup.specularEnable && !InSlotOrder(planes, kVaryingSpecular, 4, specular))) {
        for (unsigned j = 0; j < planes.perspectiveCount; ++j) {
            const unsigned component = planes.perspectiveComponent[j];
            if (component / 4 == kVaryingDiffuse) diffuse[component % 4] = &planes.perspective[j];
            if (component / 4 == kVaryingSpecular) specular[component % 4] = &planes.perspective[j];
        }
        for (const AttributePlane* plane : diffuse) {
            if (!plane) return false;
        }
        if (setup.specularEnable && (!specular[0] || !specular[1] || !specular[2])) return false;
    }
    DiffuseFillExtras extras;
    if (setup.specularEnable) {
        for (unsigned c = 0; c < 3; ++c) extras.specularPlanes[c] = specular[c];
        extras.specular = true;
    }
    if (setup.merger.fog.kind != PixelFogKind::None &&
        !extras.fog.Init(setup.merger.fog, setup.layout, planes))
        return false;
    switch (path) {
        case DiffuseFillPath::BlendArgb:
            *passed = ShadeRasterQuadsWeighted<true, true>(setup, planes, primitive, diffuse, extras, quads, count);
            return true;
        case DiffuseFillPath::BlendXrgb:
            *passed = ShadeRasterQuadsWeighted<false, true>(setup, planes, primitive, diffuse, extras, quads, count);
            return true;
        case DiffuseFillPath::WriteArgb:
            *passed = ShadeRasterQuadsWeighted<true, false>(setup, planes, primitive, diffuse, extras, quads, count);
            return true;
        case DiffuseFillPath::WriteXrgb:
            *passed = ShadeRasterQuadsWeighted<false, false>(setup, planes, primitive, diffuse, extras, quads, count);
            return true;
        case DiffuseFillPath::None:
        case DiffuseFillPath::BlendArgbAlphaOne: break;
    }
    return false;
}

#else  // no SSE2: the general path everywhere

DiffuseFillPath DiffuseFillPathOf(const PixelPipelineSetup&) { return DiffuseFillPath::None; }

bool DiffuseFillStages(const PixelPipelineSetup&) { return false; }

uint64_t ShadeDiffuseFillQuads(DiffuseFillPath, const PixelPipelineSetup&, const MergePrimitive&,
                               const QuadInterpolants*, const int32_t*, const int32_t*, const uint32_t*, unsigned) {
    return 0;
}

bool ShadeDiffuseFillRasterQuads(DiffuseFillPath, const PixelPipelineSetup&, const TriangleInterpolants&,
                                 const MergePrimitive&, const RasterQuad*, unsigned, uint64_t*) {
    return false;
}

#endif

}  // namespace soft9
