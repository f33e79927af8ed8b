// The D3DTEXTUREOP formulas (see texture_ops.h for the table and the
// choices where D3D9 gives none). One switch per call picks a loop over the
// quad's pixels; the loops hold no branches, so g++ vectorizes them.
#include "core/pixel/texture_ops.h"

#include "core/raster/quad_simd.h"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace soft9 {

namespace {

constexpr unsigned kLanes = kTextureStageLanes;

inline float Saturate(float x) { return std::clamp(x, 0.0f, 1.0f); }

// For every channel c in range: out[c][i] = Saturate(value(x0, x1, x2, i))
// with x0..x2 the channel c of the three sources (null where absent). The
// channel pointers are fetched outside the pixel loop, which keeps it free
// of branches.
template <typename Value>
void WriteChannels(unsigned firstChannel, unsigned endChannel, const StageColors* source0,
                   const StageColors* source1, const StageColors* source2, StageColors& out, Value value) {
    for (unsigned c = firstChannel; c < endChannel; ++c) {
        const float* x0 = source0 ? source0->Channel(c) : nullptr;
        const float* x1 = source1 ? source1->Channel(c) : nullptr;
        const float* x2 = source2 ? source2->Channel(c) : nullptr;
        // Through a local array: g++ -O2 then knows the result aliases no
        // input and vectorizes the loop.
        // The saturation is Saturate's std::clamp, in SSE2 (ClampUnitFour).
        float result[kLanes];
        for (unsigned i = 0; i < kLanes; ++i) result[i] = value(x0, x1, x2, i);
        ClampUnitFour(result, out.Channel(c));
    }
}

#if defined(__SSE2__)
// WriteChannels in SSE2 for the operations below: value(x1, x2) on the four
// lanes of a channel, then std::clamp(v, 0, 1) as its two selects (v < 0 ?
// 0 : (1 < v ? 1 : v), so NaN and -0 pass through as they do there).
template <typename Value>
void WriteChannelsSimd(unsigned firstChannel, unsigned endChannel, const StageColors* source1,
                       const StageColors* source2, StageColors& out, Value value) {
    const __m128 zero = _mm_setzero_ps();
    auto channel = [&](const float* x1, const float* x2, float* result) {
        _mm_storeu_ps(result, ClampUnitLanes(value(x1 ? _mm_loadu_ps(x1) : zero, x2 ? _mm_loadu_ps(x2) : zero)));
    };
    // The cascade's two calls, color (r, g, b) and alpha, without the
    // per-channel Channel() lookups.
    if (firstChannel == 0 && endChannel >= 3) {
        channel(source1 ? source1->r : nullptr, source2 ? source2->r : nullptr, out.r);
        channel(source1 ? source1->g : nullptr, source2 ? source2->g : nullptr, out.g);
        channel(source1 ? source1->b : nullptr, source2 ? source2->b : nullptr, out.b);
        firstChannel = 3;
    }
    if (firstChannel == 3 && endChannel == 4) {
        channel(source1 ? source1->a : nullptr, source2 ? source2->a : nullptr, out.a);
        return;
    }
    for (unsigned c = firstChannel; c < endChannel; ++c) {
        channel(source1 ? source1->Channel(c) : nullptr, source2 ? source2->Channel(c) : nullptr, out.Channel(c));
    }
}
#endif

}  // namespace

StageColors BroadcastStageColor(float r, float g, float b, float a) {
    StageColors colors;
    for (unsigned i = 0; i < kLanes; ++i) {
        colors.r[i] = r;
        colors.g[i] = g;
        colors.b[i] = b;
        colors.a[i] = a;
    }
    return colors;
}

StageColors BroadcastStageColor(D3DCOLOR color) {
    return BroadcastStageColor(float((color >> 16) & 0xFF) / 255.0f, float((color >> 8) & 0xFF) / 255.0f,
                               float(color & 0xFF) / 255.0f, float(color >> 24) / 255.0f);
}

void ApplyTextureOp(D3DTEXTUREOP op, const TextureOpInputs& inputs, unsigned firstChannel, unsigned endChannel,
                    StageColors& out) {
    const StageColors* arg0 = inputs.argument[0];
    const StageColors* arg1 = inputs.argument[1];
    const StageColors* arg2 = inputs.argument[2];
    const float* blend = inputs.blendAlpha;
    // Arg1's alpha, for the four *_ADD* operations.
    const float* alpha1 = arg1 ? arg1->a : nullptr;
    // Every pixel loop below reads x0/x1/x2 = channel c of Arg0/Arg1/Arg2.
    auto write = [&](auto value) { WriteChannels(firstChannel, endChannel, arg0, arg1, arg2, out, value); };
    using P = const float*;

#if defined(__SSE2__)
    switch (op) {
    case D3DTOP_SELECTARG1:
        WriteChannelsSimd(firstChannel, endChannel, arg1, nullptr, out, [](__m128 x1, __m128) { return x1; });
        return;
    case D3DTOP_SELECTARG2:
        WriteChannelsSimd(firstChannel, endChannel, nullptr, arg2, out, [](__m128, __m128 x2) { return x2; });
        return;
    case D3DTOP_MODULATE:
        WriteChannelsSimd(firstChannel, endChannel, arg1, arg2, out,
                          [](__m128 x1, __m128 x2) { return _mm_mul_ps(x1, x2); });
        return;
    case D3DTOP_ADD:
        WriteChannelsSimd(firstChannel, endChannel, arg1, arg2, out,
                          [](__m128 x1, __m128 x2) { return _mm_add_ps(x1, x2); });
        return;
    default: break;
    }
#endif
    switch (op) {
    case D3DTOP_SELECTARG1:
        write([](P, P x1, P, unsigned i) { return x1[i]; });
        break;
    case D3DTOP_SELECTARG2:
        write([](P, P, P x2, unsigned i) { return x2[i]; });
        break;
    case D3DTOP_MODULATE:
        write([](P, P x1, P x2, unsigned i) { return x1[i] * x2[i]; });
        break;
    case D3DTOP_MODULATE2X:
        write([](P, P x1, P x2, unsigned i) { return 2.0f * x1[i] * x2[i]; });
        break;
    case D3DTOP_MODULATE4X:
        write([](P, P x1, P x2, unsigned i) { return 4.0f * x1[i] * x2[i]; });
        break;
    case D3DTOP_ADD:
        write([](P, P x1, P x2, unsigned i) { return x1[i] + x2[i]; });
        break;
    case D3DTOP_ADDSIGNED:
        write([](P, P x1, P x2, unsigned i) { return x1[i] + x2[i] - 0.5f; });
        break;
    case D3DTOP_ADDSIGNED2X:
        write([](P, P x1, P x2, unsigned i) { return 2.0f * (x1[i] + x2[i] - 0.5f); });
        break;
    case D3DTOP_SUBTRACT:
        write([](P, P x1, P x2, unsigned i) { return x1[i] - x2[i]; });
        break;
    case D3DTOP_ADDSMOOTH:
        write([](P, P x1, P x2, unsigned i) { return x1[i] + x2[i] - x1[i] * x2[i]; });
        break;
    case D3DTOP_BLENDDIFFUSEALPHA:
    case D3DTOP_BLENDTEXTUREALPHA:
    case D3DTOP_BLENDFACTORALPHA:
    case D3DTOP_BLENDCURRENTALPHA:
        write([blend](P, P x1, P x2, unsigned i) { return x1[i] * blend[i] + x2[i] * (1.0f - blend[i]); });
        break;
    case D3DTOP_BLENDTEXTUREALPHAPM:
        write([blend](P, P x1, P x2, unsigned i) { return x1[i] + x2[i] * (1.0f - blend[i]); });
        break;
    case D3DTOP_PREMODULATE:
        // Arg0 is unused here: its slot carries the next stage's texel.
        if (inputs.nextTexture) {
            WriteChannels(firstChannel, endChannel, inputs.nextTexture, arg1, nullptr, out,
                          [](P next, P x1, P, unsigned i) { return x1[i] * next[i]; });
        } else {
            write([](P, P x1, P, unsigned i) { return x1[i]; });
        }
        break;
    case D3DTOP_MODULATEALPHA_ADDCOLOR:
        write([alpha1](P, P x1, P x2, unsigned i) { return x1[i] + alpha1[i] * x2[i]; });
        break;
    case D3DTOP_MODULATECOLOR_ADDALPHA:
        write([alpha1](P, P x1, P x2, unsigned i) { return x1[i] * x2[i] + alpha1[i]; });
        break;
    case D3DTOP_MODULATEINVALPHA_ADDCOLOR:
        write([alpha1](P, P x1, P x2, unsigned i) { return (1.0f - alpha1[i]) * x2[i] + x1[i]; });
        break;
    case D3DTOP_MODULATEINVCOLOR_ADDALPHA:
        write([alpha1](P, P x1, P x2, unsigned i) { return (1.0f - x1[i]) * x2[i] + alpha1[i]; });
        break;
    case D3DTOP_DOTPRODUCT3: {
        float dot[kLanes];
        for (unsigned i = 0; i < kLanes; ++i) {
            dot[i] = (2.0f * arg1->r[i] - 1.0f) * (2.0f * arg2->r[i] - 1.0f) +
                     (2.0f * arg1->g[i] - 1.0f) * (2.0f * arg2->g[i] - 1.0f) +
                     (2.0f * arg1->b[i] - 1.0f) * (2.0f * arg2->b[i] - 1.0f);
        }
        const float* sum = dot;
        write([sum](P, P, P, unsigned i) { return sum[i]; });
        break;
    }
    case D3DTOP_MULTIPLYADD:
        write([](P x0, P x1, P x2, unsigned i) { return x0[i] + x1[i] * x2[i]; });
        break;
    case D3DTOP_LERP:
        write([](P x0, P x1, P x2, unsigned i) { return x0[i] * x1[i] + (1.0f - x0[i]) * x2[i]; });
        break;
    default:
        // DISABLE, the bump operations and values D3D9 does not define are
        // not blends: the setup never asks for them.
        break;
    }
}

void PerturbBumpCoordinates(const BumpEnvironment& bump, const StageColors& bumpTexel, float u[kTextureStageLanes],
                            float v[kTextureStageLanes]) {
    const float m00 = bump.m00, m01 = bump.m01, m10 = bump.m10, m11 = bump.m11;
    float du[kLanes], dv[kLanes];  // local, so the loop vectorizes (no aliasing)
    for (unsigned i = 0; i < kLanes; ++i) {
        du[i] = bumpTexel.r[i] * m00 + bumpTexel.g[i] * m10;
        dv[i] = bumpTexel.r[i] * m01 + bumpTexel.g[i] * m11;
    }
    for (unsigned i = 0; i < kLanes; ++i) {
        u[i] += du[i];
        v[i] += dv[i];
    }
}

void ApplyBumpLuminance(const BumpEnvironment& bump, const StageColors& bumpTexel, StageColors& environmentTexel) {
    if (!bump.luminance) return;
    for (unsigned i = 0; i < kLanes; ++i) {
        const float luminance = Saturate(bumpTexel.b[i] * bump.luminanceScale + bump.luminanceOffset);
        environmentTexel.r[i] *= luminance;
        environmentTexel.g[i] *= luminance;
        environmentTexel.b[i] *= luminance;
    }
}

}  // namespace soft9
