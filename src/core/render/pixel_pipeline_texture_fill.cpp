#include "core/render/pixel_pipeline_texture_fill.h"

#include "core/raster/quad_simd.h"
#include "core/render/fill_quad_pairs.h"
#include "core/render/pixel_pipeline_fill_merge.h"

#include <cstddef>
#include <cstring>

namespace soft9 {

#if defined(__SSE2__)

namespace {

static_assert(sizeof(StageColors) == 16 * sizeof(float) && offsetof(StageColors, g) == 4 * sizeof(float) &&
                  offsetof(StageColors, b) == 8 * sizeof(float) && offsetof(StageColors, a) == 12 * sizeof(float),
              "StageColors is r, g, b, a rows of four floats");

// Where a fill stage's operands live during a batch: the saturated diffuse
// color, the cascade's CURRENT (every stage's result, written in place) and
// the texel of the stage being run.
struct FillRegisters {
    alignas(16) StageColors diffuse;
    alignas(16) StageColors current;
    alignas(16) StageColors texel;
};

// One SELECTARG or MODULATE, its sources resolved: x1 (the selected source
// or Arg1) and x2 (MODULATE's Arg2), each the start of a StageColors.
struct FillOperation {
    bool modulate = false;
    const float* x1 = nullptr;
    const float* x2 = nullptr;
};

// One stage: its sampling (when the stage samples: the sampler, the planes
// of the coordinates it reads and where they are evaluated) and its two
// operations.
struct FillStage {
    int sampledStage = -1;  // the stage whose texture is sampled before the operations; -1: none
    const SamplerSetup* sampler = nullptr;
    unsigned coordinateCount = 0;  // u, v (2) or u, v, w (3)
    FillPlaneLanes coordinate[3];
    // An earlier stage whose coordinate planes have the same bits (one set
    // of texture coordinates for several stages): this stage reads that
    // one's evaluated coordinates and, where their LOD state matches, its
    // level plans (SampleBatchPlans); -1: its own.
    int coordinatesOf = -1;
    FillOperation color, alpha;
};

// The stages of a setup resolved against `registers`; false when some stage
// is outside the path.
class FillCascade {
public:
    // The draw-wide conditions, tested before anything is built: most
    // draws the path does not take fail here, and for one-quad batches
    // (small triangles) building the cascade first cost more than shading.
    static bool MayApply(const PixelPipelineSetup& setup) {
        const TextureStageSetup& stages = setup.stages;
        if (setup.shader.program || stages.readsSpecular || stages.usesTemp) return false;
        if (stages.stageCount == 0 || stages.textureReadMask == 0) return false;
        return !(stages.textureReadMask >> stages.stageCount);  // PREMODULATE's next-stage texel
    }

    bool Resolve(const PixelPipelineSetup& setup, FillRegisters* registers) {
        const TextureStageSetup& stages = setup.stages;
        if (!MayApply(setup)) return false;
        readsDiffuse_ = false;
        count_ = 0;
        for (unsigned s = 0; s < stages.stageCount; ++s) {
            const TextureStage& stage = stages.stages[s];
            if (stage.bump || stage.perturbedByPreviousStage || stage.readsNextTexture || stage.resultToTemp)
                return false;
            const bool sampled = (stages.textureReadMask >> s) & 1u;
            if (sampled && setup.sampling[s].projected) return false;
            FillStage& fill = stages_[count_++];
            fill.sampledStage = sampled ? int(s) : -1;
            if (!ResolveOperation(stage.colorSelects, stage.colorModulates, stage.colorArgument, s, sampled,
                                  registers, &fill.color) ||
                !ResolveOperation(stage.alphaSelects, stage.alphaModulates, stage.alphaArgument, s, sampled,
                                  registers, &fill.alpha))
                return false;
        }
        return true;
    }

    unsigned count() const { return count_; }
    const FillStage& stage(unsigned i) const { return stages_[i]; }
    FillStage& stage(unsigned i) { return stages_[i]; }
    bool readsDiffuse() const { return readsDiffuse_; }

private:
    const float* Source(const StageArgument& argument, unsigned s, bool sampled, FillRegisters* registers) {
        switch (argument.source) {
        case StageArgumentSource::Diffuse:
            readsDiffuse_ = true;
            return registers->diffuse.r;
        case StageArgumentSource::Current:
            // CURRENT is the diffuse color at stage 0.
            if (s == 0) readsDiffuse_ = true;
            return s == 0 ? registers->diffuse.r : registers->current.r;
        case StageArgumentSource::Texture:
            return sampled ? registers->texel.r : nullptr;
        case StageArgumentSource::Constant:
            return argument.constant.r;
        case StageArgumentSource::Specular:
        case StageArgumentSource::Temp:
            break;
        }
        return nullptr;
    }

    bool ResolveOperation(int8_t selects, bool modulates, const StageArgument (&arguments)[3], unsigned s,
                          bool sampled, FillRegisters* registers, FillOperation* out) {
        if (selects >= 0) {
            out->modulate = false;
            out->x1 = Source(arguments[selects], s, sampled, registers);
            return out->x1 != nullptr;
        }
        if (!modulates) return false;
        out->modulate = true;
        out->x1 = Source(arguments[1], s, sampled, registers);
        out->x2 = Source(arguments[2], s, sampled, registers);
        return out->x1 && out->x2;
    }

    FillStage stages_[kTextureStageCount];
    unsigned count_ = 0;
    bool readsDiffuse_ = false;
};

// Channels [First, First + Count) of one operation into `out` (CURRENT):
// ClampUnitFour of the source, or MultiplyClampUnitFour of the two.
template <unsigned C, bool Modulate>
[[gnu::always_inline]] inline void RunFillChannel(const FillOperation& operation, float* out) {
    const __m128 x1 = _mm_loadu_ps(operation.x1 + 4 * C);
    if constexpr (Modulate) {
        _mm_store_ps(out + 4 * C, ClampUnitLanes(_mm_mul_ps(x1, _mm_loadu_ps(operation.x2 + 4 * C))));
    } else {
        _mm_store_ps(out + 4 * C, ClampUnitLanes(x1));
    }
}

// The color operation (r, g, b) and the alpha operation (a), unrolled.
[[gnu::always_inline]] inline void RunFillOperations(const FillStage& stage, float* out) {
    if (stage.color.modulate) {
        RunFillChannel<0, true>(stage.color, out);
        RunFillChannel<1, true>(stage.color, out);
        RunFillChannel<2, true>(stage.color, out);
    } else {
        RunFillChannel<0, false>(stage.color, out);
        RunFillChannel<1, false>(stage.color, out);
        RunFillChannel<2, false>(stage.color, out);
    }
    if (stage.alpha.modulate) {
        RunFillChannel<3, true>(stage.alpha, out);
    } else {
        RunFillChannel<3, false>(stage.alpha, out);
    }
}

// The perspective planes of a triangle by component (slot * 4 + component):
// one pass over the planes instead of a search per component read.
class PerspectivePlanes {
public:
    explicit PerspectivePlanes(const TriangleInterpolants& planes) : planes_(planes) {
        std::memset(at_, 0, sizeof at_);
        for (unsigned j = 0; j < planes.perspectiveCount; ++j) at_[planes.perspectiveComponent[j]] = uint8_t(j + 1);
    }
    // Null when the component is no perspective plane.
    const AttributePlane* Find(unsigned component) const {
        return at_[component] ? &planes_.perspective[at_[component] - 1] : nullptr;
    }

private:
    const TriangleInterpolants& planes_;
    uint8_t at_[kVaryingComponentCount];  // index + 1 into planes_.perspective; 0: none
};
static_assert(kVaryingComponentCount < 256, "PerspectivePlanes indexes fit a byte");

// The diffuse planes a batch evaluates per quad (saturated into
// FillRegisters::diffuse); absent when the stages do not read diffuse or it
// is constant (flat shading).
struct FillPlanes {
    bool diffuse = false;
    FillPlaneLanes lanes[4];
    // SPECULARENABLE: the specular color's r, g, b planes (specularPlanes)
    // or its saturated constant value (flat shading).
    bool specular = false, specularPlanes = false;
    FillPlaneLanes specularLanes[3];
    __m128 specularConstant[3];
    FillFogPlanes fog;
};

// A quad of the batch being gathered: its pixels' x (FillPixelX) and 1 / q.
struct PendingQuad {
    const RasterQuad* quad;
    QuadMask live;
    __m128 x, inverseQ;
};

#if SOFT9_FILL_PAIRS
// The cascade two quads at a time (fill_quad_pairs.h), for batches without
// the specular add and fog: FillRegisters with eight lanes per channel
// (channel c at [c][0..7]), and each operation's sources resolved against
// them.
struct FillRegisterPairs {
    alignas(32) float diffuse[4][8];
    alignas(32) float current[4][8];
    alignas(32) float texel[4][8];
};

// A source of a fill operation: a register of FillRegisterPairs (pair) or
// a constant's StageColors (constant: its four equal lanes read into both
// halves).
struct PairSource {
    const float* pair = nullptr;
    const float* constant = nullptr;
};

struct PairOperation {
    bool modulate = false;
    PairSource x1, x2;
};

struct PairCascade {
    PairOperation color[kTextureStageCount], alpha[kTextureStageCount];
};

PairSource ResolvePairSource(const float* source, const FillRegisters& registers, const FillRegisterPairs& pairs) {
    if (source == registers.diffuse.r) return {&pairs.diffuse[0][0], nullptr};
    if (source == registers.current.r) return {&pairs.current[0][0], nullptr};
    if (source == registers.texel.r) return {&pairs.texel[0][0], nullptr};
    return {nullptr, source};
}

PairCascade ResolvePairCascade(const FillCascade& cascade, const FillRegisters& registers,
                               const FillRegisterPairs& pairs) {
    PairCascade out;
    for (unsigned i = 0; i < cascade.count(); ++i) {
        const FillStage& stage = cascade.stage(i);
        const FillOperation* operations[2] = {&stage.color, &stage.alpha};
        PairOperation* resolved[2] = {&out.color[i], &out.alpha[i]};
        for (unsigned k = 0; k < 2; ++k) {
            resolved[k]->modulate = operations[k]->modulate;
            resolved[k]->x1 = ResolvePairSource(operations[k]->x1, registers, pairs);
            if (operations[k]->modulate) resolved[k]->x2 = ResolvePairSource(operations[k]->x2, registers, pairs);
        }
    }
    return out;
}

// Channel c of a source over the pair's eight lanes.
SOFT9_FILL_PAIRS_INLINE __m256 PairChannel(const PairSource& source, unsigned c) {
    if (source.pair) return _mm256_load_ps(source.pair + 8 * c);
    return _mm256_broadcast_ps(reinterpret_cast<const __m128*>(source.constant + 4 * c));
}

// RunFillChannel on the pair.
SOFT9_FILL_PAIRS_INLINE void RunPairChannel(const PairOperation& operation, unsigned c, float* current) {
    const __m256 x1 = PairChannel(operation.x1, c);
    _mm256_store_ps(current + 8 * c,
                    fill_pairs::ClampUnit(operation.modulate ? _mm256_mul_ps(x1, PairChannel(operation.x2, c)) : x1));
}

// What the merge of a pair needs besides the colors: the merger, and for
// Tests the depth / stencil test's inputs (z's plane at the batch's row
// when readsZ) and whether pixels are counted.
struct PairMergeInputs {
    const PixelPipelineSetup& setup;
    const MergePrimitive& primitive;
    const FillPlaneLanes& z;
    bool readsZ, counting;
};

// One quad's merge with its color in registers (MergeFillQuad's steps:
// the tests where Tests, then the blend or store); returns the pixels
// written.
template <bool HasAlpha, bool Blend, bool AlphaOne, bool Tests>
[[gnu::always_inline]] inline QuadMask MergeOneOfPair(const PairMergeInputs& in, const PendingQuad& p, __m128 r,
                                                      __m128 g, __m128 b, __m128 a) {
    QuadMask live = p.live;
    if constexpr (Tests) {
        alignas(16) float depth[kQuadPixels];
        if (in.readsZ) _mm_store_ps(depth, in.z.At(p.x));
        live = DepthStencilQuad(in.setup.merger.depthStencil, unsigned(p.quad->x), unsigned(p.quad->y), live, depth,
                                in.primitive.depthOffset, in.primitive.counterClockwise);
        if (!live) return 0;
    }
    const ColorTargetView& target = in.setup.merger.targets[0].view;
    uint8_t* const row0 = target.data + size_t(p.quad->y) * target.pitch + size_t(p.quad->x) * 4;
    fill_pairs::MergeOne<HasAlpha, Blend, AlphaOne>(row0, target.pitch, live, r, g, b, a);
    return live;
}

// The per-quad part of a batch (ShadeTextureQuadsWith's, without extras)
// two quads at a time: quads k and k + 1 in the lanes 0-3 and 4-7 (an odd
// last quad in both halves), the same steps per lane as one quad; the tests
// per quad in quad order, the merge a pair's where both quads are adjacent
// and every pixel of both passed, else per quad. Returns the pixels
// written where counting.
template <bool HasAlpha, bool Blend, bool AlphaOne, bool UnitWeight, bool Tests>
__attribute__((target("avx2"))) uint64_t ShadePendingPairs(const PairMergeInputs& in, const FillCascade& cascade,
                                                           const PairCascade& operations, const FillPlanes& fill,
                                                           const PendingQuad* pending, unsigned pendingCount,
                                                           const StageColors (*texels)[kSampleBatchQuads],
                                                           FillRegisterPairs& registers) {
    using namespace fill_pairs;
    PlanePair diffuse[4];
    if (fill.diffuse) {
        for (unsigned c = 0; c < 4; ++c) diffuse[c] = MakePlanePair(fill.lanes[c]);
    }
    const ColorTargetView& target = in.setup.merger.targets[0].view;
    const unsigned stageCount = cascade.count();
    float* const current = &registers.current[0][0];
    uint64_t passed = 0;
    for (unsigned k = 0; k < pendingCount; k += 2) {
        const unsigned second = k + 1 < pendingCount ? k + 1 : k;
        const PendingQuad &p = pending[k], &q = pending[second];
        const __m256 x = Both(p.x, q.x), inverseQ = Both(p.inverseQ, q.inverseQ);
        if (fill.diffuse) {
            for (unsigned c = 0; c < 4; ++c) {
                __m256 value = At(diffuse[c], x);
                if constexpr (!UnitWeight) value = _mm256_mul_ps(value, inverseQ);
                _mm256_store_ps(registers.diffuse[c], Saturate(value));
            }
        }
        for (unsigned i = 0; i < stageCount; ++i) {
            if (cascade.stage(i).sampler) {
                for (unsigned c = 0; c < 4; ++c) {
                    _mm256_store_ps(registers.texel[c], Both(_mm_load_ps(texels[i][k].Channel(c)),
                                                             _mm_load_ps(texels[i][second].Channel(c))));
                }
            }
            RunPairChannel(operations.color[i], 0, current);
            RunPairChannel(operations.color[i], 1, current);
            RunPairChannel(operations.color[i], 2, current);
            RunPairChannel(operations.alpha[i], 3, current);
        }
        // The merger's saturation of the color.
        const __m256 r = Saturate(_mm256_load_ps(registers.current[0])), g = Saturate(_mm256_load_ps(registers.current[1]));
        const __m256 b = Saturate(_mm256_load_ps(registers.current[2])), a = Saturate(_mm256_load_ps(registers.current[3]));
        const bool adjacent = second != k && q.quad->y == p.quad->y && q.quad->x == p.quad->x + 2;
        if (adjacent && p.live == kFullQuad && q.live == kFullQuad) {
            // Distinct pixels: the two quads' tests are independent.
            QuadMask liveP = kFullQuad, liveQ = kFullQuad;
            if constexpr (Tests) {
                alignas(16) float depth[2][kQuadPixels];
                if (in.readsZ) {
                    _mm_store_ps(depth[0], in.z.At(p.x));
                    _mm_store_ps(depth[1], in.z.At(q.x));
                }
                const DepthStencilSetup& tests = in.setup.merger.depthStencil;
                liveP = DepthStencilQuad(tests, unsigned(p.quad->x), unsigned(p.quad->y), liveP, depth[0],
                                         in.primitive.depthOffset, in.primitive.counterClockwise);
                liveQ = DepthStencilQuad(tests, unsigned(q.quad->x), unsigned(q.quad->y), liveQ, depth[1],
                                         in.primitive.depthOffset, in.primitive.counterClockwise);
            }
            if (liveP == kFullQuad && liveQ == kFullQuad) {
                uint8_t* const row0 = target.data + size_t(p.quad->y) * target.pitch + size_t(p.quad->x) * 4;
                MergePair<HasAlpha, Blend, AlphaOne>(row0, target.pitch, r, g, b, a);
                passed += 2 * kQuadPixels;
                continue;
            }
            // Some pixel failed a test: each quad's passed pixels on their own.
            const PendingQuad tested[2] = {{p.quad, liveP, p.x, p.inverseQ}, {q.quad, liveQ, q.x, q.inverseQ}};
            for (unsigned h = 0; h < 2; ++h) {
                if (!tested[h].live) continue;
                passed += unsigned(__builtin_popcount(MergeOneOfPair<HasAlpha, Blend, AlphaOne, false>(
                    in, tested[h], h ? _mm256_extractf128_ps(r, 1) : _mm256_castps256_ps128(r),
                    h ? _mm256_extractf128_ps(g, 1) : _mm256_castps256_ps128(g),
                    h ? _mm256_extractf128_ps(b, 1) : _mm256_castps256_ps128(b),
                    h ? _mm256_extractf128_ps(a, 1) : _mm256_castps256_ps128(a))));
            }
            continue;
        }
        // In quad order (the same quad twice in a batch: the second's tests
        // and blend see the first's writes).
        passed += unsigned(__builtin_popcount(MergeOneOfPair<HasAlpha, Blend, AlphaOne, Tests>(
            in, p, _mm256_castps256_ps128(r), _mm256_castps256_ps128(g), _mm256_castps256_ps128(b),
            _mm256_castps256_ps128(a))));
        if (second != k) {
            passed += unsigned(__builtin_popcount(MergeOneOfPair<HasAlpha, Blend, AlphaOne, Tests>(
                in, q, _mm256_extractf128_ps(r, 1), _mm256_extractf128_ps(g, 1), _mm256_extractf128_ps(b, 1),
                _mm256_extractf128_ps(a, 1))));
        }
    }
    return in.counting ? passed : 0;
}
#endif  // SOFT9_FILL_PAIRS

// Extras: the specular add or fog runs (false: neither, and the loop has
// no branch for them).
// Out of line: each form is its own routine (inlined together into one
// caller they shared its registers, and the common form got slower).
template <bool HasAlpha, bool Blend, bool AlphaOne, bool UnitWeight, bool Tests, bool Extras>
[[gnu::noinline]] uint64_t ShadeTextureQuadsWith(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                               const MergePrimitive& primitive, FillCascade& cascade, FillRegisters& registers,
                               FillPlanes& fill, const RasterQuad* quads, unsigned count) {
    const bool counting = Tests && setup.occlusionSamples != nullptr;
    const FillFogPlanes& fog = fill.fog;
    const bool fogOn = Extras && fog.on();
    const bool specularPlanes = Extras && fill.specular && fill.specularPlanes;
    const bool readsZ = (Tests && setup.merger.depthStencil.run != nullptr) || (fogOn && fog.fromZ());
    FillPlaneLanes z(planes.z), weight(planes.weight);
    const __m128 minimumWeight = _mm_set1_ps(planes.minimumWeight), one = _mm_set1_ps(1.0f);
    const unsigned stageCount = cascade.count();
    float* const current = registers.current.r;
    // The quads of one row are shaded in batches of up to kSampleBatchQuads:
    // their coordinates first, then each stage's texels for the whole batch
    // (SampleQuadsChannels overlaps the quads' address arithmetic and
    // gathers), then per quad the cascade and the merge, in quad order.
    // A batch stays within a row, so the row state of the planes is the
    // batch's. Each quad gets the bits of the one-quad sampling.
    PendingQuad pending[kSampleBatchQuads];
    // u, v, w (w only for cube and volume textures) of quad k's lanes at
    // [4 * k], per stage; the texels per stage and quad.
    alignas(16) float coordinates[kTextureStageCount][3][4 * kSampleBatchQuads];
    alignas(16) StageColors texels[kTextureStageCount][kSampleBatchQuads];
    unsigned pendingCount = 0;
    uint64_t passed = 0;
    SampleBatchPlans plans[kTextureStageCount];  // the batch's level plans per coordinate source
#if SOFT9_FILL_PAIRS
    // Without the specular add and fog, two quads per AVX2 register (the same bits).
    const bool pairs = !Extras && FillQuadPairsEnabled();
    const PairMergeInputs pairMerge{setup, primitive, z, readsZ, counting};
    FillRegisterPairs pairRegisters;
    PairCascade pairOperations;
    if (pairs) {
        pairOperations = ResolvePairCascade(cascade, registers, pairRegisters);
        if (!fill.diffuse) {
            // Flat diffuse: the batch-wide constant in both halves.
            for (unsigned c = 0; c < 4; ++c) {
                const __m128 constant = _mm_load_ps(registers.diffuse.Channel(c));
                _mm_store_ps(pairRegisters.diffuse[c], constant);
                _mm_store_ps(pairRegisters.diffuse[c] + 4, constant);
            }
        }
    }
#endif
    const auto shadePending = [&]() {
        for (unsigned i = 0; i < stageCount; ++i) plans[i].valid = false;  // a new batch of lanes
        for (unsigned i = 0; i < stageCount; ++i) {
            const FillStage& stage = cascade.stage(i);
            if (!stage.sampler) continue;
            const unsigned source = stage.coordinatesOf >= 0 ? unsigned(stage.coordinatesOf) : i;
            SampleBatchLanes lanes;
            lanes.u = coordinates[source][0];
            lanes.v = coordinates[source][1];
            lanes.w = stage.coordinateCount == 3 ? coordinates[source][2] : nullptr;
            lanes.plans = &plans[source];
            lanes.out = texels[i][0].r;
            lanes.channelStride = kTextureStageLanes;
            lanes.quadStride = sizeof(StageColors) / sizeof(float);
            SampleQuadsChannels(*stage.sampler, pendingCount, (1u << pendingCount) - 1, LodInput::Implicit, lanes);
        }
#if SOFT9_FILL_PAIRS
        if constexpr (!Extras) {
            if (pairs) {
                passed += ShadePendingPairs<HasAlpha, Blend, AlphaOne, UnitWeight, Tests>(
                    pairMerge, cascade, pairOperations, fill, pending, pendingCount, texels, pairRegisters);
                pendingCount = 0;
                return;
            }
        }
#endif
        for (unsigned k = 0; k < pendingCount; ++k) {
            const PendingQuad& p = pending[k];
            const __m128 x = p.x, inverseQ = p.inverseQ;
            const auto interpolate = [&](const FillPlaneLanes& lanes) {
                const __m128 value = lanes.At(x);
                if constexpr (UnitWeight) return value;
                return _mm_mul_ps(value, inverseQ);
            };
            alignas(16) float depth[kQuadPixels];
            __m128 zx = _mm_setzero_ps();
            if (readsZ) {
                zx = z.At(x);
                _mm_store_ps(depth, zx);
            }
            if (fill.diffuse) {
                // Saturated as ColorsFromVarying does.
                _mm_store_ps(registers.diffuse.r, SaturateLanes(interpolate(fill.lanes[0])));
                _mm_store_ps(registers.diffuse.g, SaturateLanes(interpolate(fill.lanes[1])));
                _mm_store_ps(registers.diffuse.b, SaturateLanes(interpolate(fill.lanes[2])));
                _mm_store_ps(registers.diffuse.a, SaturateLanes(interpolate(fill.lanes[3])));
            }
            for (unsigned i = 0; i < stageCount; ++i) {
                const FillStage& stage = cascade.stage(i);
                if (stage.sampler) registers.texel = texels[i][k];
                RunFillOperations(stage, current);
            }
            __m128 cr = _mm_load_ps(registers.current.r), cg = _mm_load_ps(registers.current.g);
            __m128 cb = _mm_load_ps(registers.current.b);
            if constexpr (Extras) {
                if (fill.specular) {
                    // AddSpecularColor after the cascade, the specular color
                    // saturated as ColorsFromVarying does.
                    if (specularPlanes) {
                        AddFillSpecular(SaturateLanes(interpolate(fill.specularLanes[0])),
                                        SaturateLanes(interpolate(fill.specularLanes[1])),
                                        SaturateLanes(interpolate(fill.specularLanes[2])), cr, cg, cb);
                    } else {
                        AddFillSpecular(fill.specularConstant[0], fill.specularConstant[1],
                                        fill.specularConstant[2], cr, cg, cb);
                    }
                }
                if (fogOn) fog.Apply<UnitWeight>(x, zx, inverseQ, cr, cg, cb);
            }
            // The merger's saturation of the color.
            const QuadMask written = MergeFillQuad<HasAlpha, Blend, Tests, AlphaOne>(
                setup.merger, primitive, unsigned(p.quad->x), unsigned(p.quad->y), p.live, depth, SaturateLanes(cr),
                SaturateLanes(cg), SaturateLanes(cb), SaturateLanes(_mm_load_ps(registers.current.a)));
            if (counting) passed += unsigned(__builtin_popcount(written));
        }
        pendingCount = 0;
    };
    bool haveRow = false;
    int32_t rowY = 0;
    for (unsigned q = 0; q < count; ++q) {
        const RasterQuad& quad = quads[q];
        const QuadMask live = quad.coverage & kFullQuad;
        if (!live) continue;
        if (!haveRow || quad.y != rowY) {
            if (pendingCount) shadePending();
            haveRow = true;
            rowY = quad.y;
            const __m128 y = FillPixelY(quad.y, planes.originY);
            if (fill.diffuse) {
                for (FillPlaneLanes& lanes : fill.lanes) lanes.Row(y);
            }
            for (unsigned i = 0; i < stageCount; ++i) {
                FillStage& stage = cascade.stage(i);
                for (unsigned c = 0; c < stage.coordinateCount; ++c) stage.coordinate[c].Row(y);
            }
            if (readsZ) z.Row(y);
            if constexpr (!UnitWeight) weight.Row(y);
            if constexpr (Extras) {
                if (specularPlanes) {
                    for (FillPlaneLanes& lanes : fill.specularLanes) lanes.Row(y);
                }
                if (fogOn) fill.fog.Row(y);
            }
        }
        PendingQuad& p = pending[pendingCount];
        p.quad = &quad;
        p.live = live;
        p.x = FillPixelX(quad.x, planes.originX);
        // InterpolatePerspective: q clamped to minimumWeight (MAXPS(q, min)),
        // then v * (1 / q).
        p.inverseQ = one;
        if constexpr (!UnitWeight) p.inverseQ = FillInverseWeight(weight.At(p.x), minimumWeight);
        for (unsigned i = 0; i < stageCount; ++i) {
            const FillStage& stage = cascade.stage(i);
            if (!stage.sampler || stage.coordinatesOf >= 0) continue;
            for (unsigned c = 0; c < stage.coordinateCount; ++c) {
                __m128 value = stage.coordinate[c].At(p.x);
                if constexpr (!UnitWeight) value = _mm_mul_ps(value, p.inverseQ);
                _mm_store_ps(coordinates[i][c] + 4 * pendingCount, value);
            }
        }
        if (++pendingCount == kSampleBatchQuads) shadePending();
    }
    if (pendingCount) shadePending();
    return passed;
}

template <bool HasAlpha, bool Blend, bool AlphaOne, bool Extras>
uint64_t ShadeTextureQuadsTested(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                 const MergePrimitive& primitive, FillCascade& cascade, FillRegisters& registers,
                                 FillPlanes& fill, const RasterQuad* quads, unsigned count) {
    const bool tests = FillNeedsTests(setup.merger, setup.occlusionSamples);
    if (planes.unitWeight) {
        return tests ? ShadeTextureQuadsWith<HasAlpha, Blend, AlphaOne, true, true, Extras>(
                           setup, planes, primitive, cascade, registers, fill, quads, count)
                     : ShadeTextureQuadsWith<HasAlpha, Blend, AlphaOne, true, false, Extras>(
                           setup, planes, primitive, cascade, registers, fill, quads, count);
    }
    return tests ? ShadeTextureQuadsWith<HasAlpha, Blend, AlphaOne, false, true, Extras>(
                       setup, planes, primitive, cascade, registers, fill, quads, count)
                 : ShadeTextureQuadsWith<HasAlpha, Blend, AlphaOne, false, false, Extras>(
                       setup, planes, primitive, cascade, registers, fill, quads, count);
}

template <bool HasAlpha, bool Blend, bool AlphaOne>
uint64_t ShadeTextureQuadsWeighted(const PixelPipelineSetup& setup, const TriangleInterpolants& planes,
                                   const MergePrimitive& primitive, FillCascade& cascade,
                                   FillRegisters& registers, FillPlanes& fill, const RasterQuad* quads,
                                   unsigned count) {
    return fill.specular || setup.merger.fog.kind != PixelFogKind::None
               ? ShadeTextureQuadsTested<HasAlpha, Blend, AlphaOne, true>(setup, planes, primitive, cascade,
                                                                          registers, fill, quads, count)
               : ShadeTextureQuadsTested<HasAlpha, Blend, AlphaOne, false>(setup, planes, primitive, cascade,
                                                                           registers, fill, quads, count);
}

// The first componentCount components of a color varying: all planes
// (Gouraud), or all constants (flat shading); usable false when neither.
struct ColorPlanes {
    bool usable = false, arePlanes = false;
    const AttributePlane* lanes[4] = {nullptr, nullptr, nullptr, nullptr};
    float constant[4] = {0.0f, 0.0f, 0.0f, 0.0f};
};

ColorPlanes FindColorPlanes(const TriangleInterpolants& planes, const PerspectivePlanes& perspective, unsigned slot,
                            unsigned componentCount) {
    ColorPlanes out;
    unsigned found = 0;
    for (unsigned c = 0; c < componentCount; ++c) {
        out.lanes[c] = perspective.Find(slot * 4 + c);
        if (out.lanes[c]) ++found;
    }
    if (found == componentCount) {
        out.usable = out.arePlanes = true;
        return out;
    }
    unsigned constants = 0;
    for (unsigned j = 0; j < planes.constantCount; ++j) {
        const unsigned component = planes.constantComponent[j];
        if (component / 4 == slot && component % 4 < componentCount) {
            out.constant[component % 4] = planes.constant[j];
            ++constants;
        }
    }
    out.usable = found == 0 && constants == componentCount;
    return out;
}

}  // namespace

bool TextureFillApplies(const PixelPipelineSetup& setup) {
    if (FillMergePathOf(setup.merger) == FillMergePath::None) return false;
    FillRegisters registers;
    FillCascade cascade;
    return cascade.Resolve(setup, &registers);
}

bool ShadeTextureFillRasterQuads(FillMergePath path, const PixelPipelineSetup& setup,
                                 const TriangleInterpolants& planes, const MergePrimitive& primitive,
                                 const RasterQuad* quads, unsigned count, uint64_t* passed) {
    if (path == FillMergePath::None || !FillCascade::MayApply(setup)) return false;
    FillRegisters registers;
    FillCascade cascade;
    if (!cascade.Resolve(setup, &registers)) return false;

    const PerspectivePlanes perspective(planes);
    FillPlanes fill;
    if (cascade.readsDiffuse()) {
        const ColorPlanes diffuse = FindColorPlanes(planes, perspective, kVaryingDiffuse, 4);
        if (!diffuse.usable) return false;
        fill.diffuse = diffuse.arePlanes;
        if (fill.diffuse) {
            for (unsigned c = 0; c < 4; ++c) fill.lanes[c] = FillPlaneLanes(*diffuse.lanes[c]);
        } else {
            // Flat shading: the provoking vertex's color at every pixel,
            // saturated once for the batch.
            float* const rows[4] = {registers.diffuse.r, registers.diffuse.g, registers.diffuse.b,
                                    registers.diffuse.a};
            for (unsigned c = 0; c < 4; ++c) _mm_store_ps(rows[c], SaturateLanes(_mm_set1_ps(diffuse.constant[c])));
        }
    }
    if (setup.specularEnable) {
        const ColorPlanes specular = FindColorPlanes(planes, perspective, kVaryingSpecular, 3);
        if (!specular.usable) return false;
        fill.specular = true;
        fill.specularPlanes = specular.arePlanes;
        for (unsigned c = 0; c < 3; ++c) {
            if (fill.specularPlanes) {
                fill.specularLanes[c] = FillPlaneLanes(*specular.lanes[c]);
            } else {
                fill.specularConstant[c] = SaturateLanes(_mm_set1_ps(specular.constant[c]));
            }
        }
    }
    if (setup.merger.fog.kind != PixelFogKind::None &&
        !fill.fog.Init(setup.merger.fog, setup.layout, planes))
        return false;
    // The coordinates each sampled stage reads: u, v, and w for cube and
    // volume textures (SampleQuad does not read w of a 2-D texture).
    const AttributePlane* coordinatePlanes[kTextureStageCount][3] = {};
    for (unsigned i = 0; i < cascade.count(); ++i) {
        FillStage& stage = cascade.stage(i);
        if (stage.sampledStage < 0) continue;
        const StageSampling& sampling = setup.sampling[stage.sampledStage];
        const unsigned slot = kVaryingTexCoord0 + unsigned(stage.sampledStage);
        stage.sampler = &sampling.sampler;
        stage.coordinateCount = sampling.texture.type == TextureType::Texture2D ? 2 : 3;
        for (unsigned c = 0; c < stage.coordinateCount; ++c) {
            const AttributePlane* plane = perspective.Find(slot * 4 + c);
            if (!plane) return false;
            stage.coordinate[c] = FillPlaneLanes(*plane);
            coordinatePlanes[i][c] = plane;
        }
        for (unsigned j = 0; j < i && stage.coordinatesOf < 0; ++j) {
            const FillStage& earlier = cascade.stage(j);
            if (!earlier.sampler || earlier.coordinatesOf >= 0 || earlier.coordinateCount != stage.coordinateCount)
                continue;
            bool same = true;
            for (unsigned c = 0; c < stage.coordinateCount; ++c)
                same = same && std::memcmp(coordinatePlanes[i][c], coordinatePlanes[j][c], sizeof(AttributePlane)) == 0;
            if (same) stage.coordinatesOf = int(j);
        }
    }

    switch (path) {
    case FillMergePath::BlendArgb:
        *passed = ShadeTextureQuadsWeighted<true, true, false>(setup, planes, primitive, cascade, registers, fill, quads,
                                                        count);
        return true;
    case FillMergePath::BlendXrgb:
        *passed = ShadeTextureQuadsWeighted<false, true, false>(setup, planes, primitive, cascade, registers, fill, quads,
                                                         count);
        return true;
    case FillMergePath::WriteArgb:
        *passed = ShadeTextureQuadsWeighted<true, false, false>(setup, planes, primitive, cascade, registers, fill, quads,
                                                         count);
        return true;
    case FillMergePath::WriteXrgb:
        *passed = ShadeTextureQuadsWeighted<false, false, false>(setup, planes, primitive, cascade, registers, fill, quads,
                                                          count);
        return true;
    case FillMergePath::BlendArgbAlphaOne:
        *passed = ShadeTextureQuadsWeighted<true, true, true>(setup, planes, primitive, cascade, registers, fill, quads,
                                                              count);
        return true;
    case FillMergePath::None:
        break;
    }
    return false;
}

#else  // no SSE2: the general path everywhere

bool TextureFillApplies(const PixelPipelineSetup&) { return false; }

bool ShadeTextureFillRasterQuads(FillMergePath, const PixelPipelineSetup&, const TriangleInterpolants&,
                                 const MergePrimitive&, const RasterQuad*, unsigned, uint64_t*) {
    return false;
}

#endif

}  // namespace soft9
