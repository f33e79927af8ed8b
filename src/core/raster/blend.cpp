#include "core/raster/blend.h"

#include "core/raster/quad_simd.h"

#include <algorithm>

namespace soft9 {
namespace {

template <unsigned Channel>
const float* ChannelOf(const QuadColor& color) {
    if constexpr (Channel == 0) return color.r;
    else if constexpr (Channel == 1) return color.g;
    else if constexpr (Channel == 2) return color.b;
    else return color.a;
}

// The factor F for one channel (3 = alpha) of four pixels.
// The inputs and the output never overlap (__restrict), which lets g++ -O2
// turn each four-pixel loop into one vector operation.
template <DWORD F, unsigned Channel>
void FactorChannel(const BlendInputs& in, float* __restrict out) {
    const float* __restrict s = ChannelOf<Channel>(*in.src);
    const float* __restrict d = ChannelOf<Channel>(*in.dst);
    const float* __restrict sa = in.src->a;
    const float* __restrict da = in.dst->a;
    const float k = in.k[Channel];
    for (unsigned i = 0; i < kQuadPixels; ++i) {
        if constexpr (F == D3DBLEND_ZERO) out[i] = 0.0f;
        else if constexpr (F == D3DBLEND_ONE) out[i] = 1.0f;
        else if constexpr (F == D3DBLEND_SRCCOLOR) out[i] = s[i];
        else if constexpr (F == D3DBLEND_INVSRCCOLOR) out[i] = 1.0f - s[i];
        else if constexpr (F == D3DBLEND_SRCALPHA) out[i] = sa[i];
        else if constexpr (F == D3DBLEND_INVSRCALPHA) out[i] = 1.0f - sa[i];
        else if constexpr (F == D3DBLEND_DESTALPHA) out[i] = da[i];
        else if constexpr (F == D3DBLEND_INVDESTALPHA) out[i] = 1.0f - da[i];
        else if constexpr (F == D3DBLEND_DESTCOLOR) out[i] = d[i];
        else if constexpr (F == D3DBLEND_INVDESTCOLOR) out[i] = 1.0f - d[i];
        else if constexpr (F == D3DBLEND_SRCALPHASAT) out[i] = Channel == 3 ? 1.0f : std::min(sa[i], 1.0f - da[i]);
        else if constexpr (F == D3DBLEND_BLENDFACTOR) out[i] = k;
        else out[i] = 1.0f - k;  // D3DBLEND_INVBLENDFACTOR
    }
}

template <DWORD F>
void ColorFactor(const BlendInputs& in, QuadColor* out) {
    FactorChannel<F, 0>(in, out->r);
    FactorChannel<F, 1>(in, out->g);
    FactorChannel<F, 2>(in, out->b);
}

template <DWORD F>
void AlphaFactor(const BlendInputs& in, float* out) {
    FactorChannel<F, 3>(in, out);
}

template <DWORD Op>
void OpChannel(const float* __restrict s, const float* __restrict fs, const float* __restrict d,
               const float* __restrict fd, float* __restrict out) {
    for (unsigned i = 0; i < kQuadPixels; ++i) {
        if constexpr (Op == D3DBLENDOP_SUBTRACT) out[i] = s[i] * fs[i] - d[i] * fd[i];
        else if constexpr (Op == D3DBLENDOP_REVSUBTRACT) out[i] = d[i] * fd[i] - s[i] * fs[i];
        else if constexpr (Op == D3DBLENDOP_MIN) out[i] = std::min(s[i], d[i]);
        else if constexpr (Op == D3DBLENDOP_MAX) out[i] = std::max(s[i], d[i]);
        else out[i] = s[i] * fs[i] + d[i] * fd[i];  // D3DBLENDOP_ADD
    }
}

BlendOpFn SelectOp(DWORD op) {
    switch (op) {
        case D3DBLENDOP_SUBTRACT: return OpChannel<D3DBLENDOP_SUBTRACT>;
        case D3DBLENDOP_REVSUBTRACT: return OpChannel<D3DBLENDOP_REVSUBTRACT>;
        case D3DBLENDOP_MIN: return OpChannel<D3DBLENDOP_MIN>;
        case D3DBLENDOP_MAX: return OpChannel<D3DBLENDOP_MAX>;
        default: return OpChannel<D3DBLENDOP_ADD>;
    }
}

bool IsDefinedFactor(DWORD factor) { return factor >= D3DBLEND_ZERO && factor <= D3DBLEND_INVBLENDFACTOR; }

// The (source, destination) factor pair after the BOTH* rules and the
// undefined-value fallbacks of blend.h.
struct FactorPair {
    DWORD src, dest;
};

FactorPair ResolveFactors(DWORD src, DWORD dest) {
    if (src == D3DBLEND_BOTHSRCALPHA) return {D3DBLEND_SRCALPHA, D3DBLEND_INVSRCALPHA};
    if (src == D3DBLEND_BOTHINVSRCALPHA) return {D3DBLEND_INVSRCALPHA, D3DBLEND_SRCALPHA};
    if (!IsDefinedFactor(src)) src = D3DBLEND_ONE;
    if (dest == D3DBLEND_BOTHSRCALPHA) dest = D3DBLEND_SRCALPHA;
    else if (dest == D3DBLEND_BOTHINVSRCALPHA) dest = D3DBLEND_INVSRCALPHA;
    else if (!IsDefinedFactor(dest)) dest = D3DBLEND_ZERO;
    return {src, dest};
}

BlendColorFactorFn SelectColorFactor(DWORD factor) {
    switch (factor) {
        case D3DBLEND_ZERO: return ColorFactor<D3DBLEND_ZERO>;
        case D3DBLEND_ONE: return ColorFactor<D3DBLEND_ONE>;
        case D3DBLEND_SRCCOLOR: return ColorFactor<D3DBLEND_SRCCOLOR>;
        case D3DBLEND_INVSRCCOLOR: return ColorFactor<D3DBLEND_INVSRCCOLOR>;
        case D3DBLEND_SRCALPHA: return ColorFactor<D3DBLEND_SRCALPHA>;
        case D3DBLEND_INVSRCALPHA: return ColorFactor<D3DBLEND_INVSRCALPHA>;
        case D3DBLEND_DESTALPHA: return ColorFactor<D3DBLEND_DESTALPHA>;
        case D3DBLEND_INVDESTALPHA: return ColorFactor<D3DBLEND_INVDESTALPHA>;
        case D3DBLEND_DESTCOLOR: return ColorFactor<D3DBLEND_DESTCOLOR>;
        case D3DBLEND_INVDESTCOLOR: return ColorFactor<D3DBLEND_INVDESTCOLOR>;
        case D3DBLEND_SRCALPHASAT: return ColorFactor<D3DBLEND_SRCALPHASAT>;
        case D3DBLEND_BLENDFACTOR: return ColorFactor<D3DBLEND_BLENDFACTOR>;
        default: return ColorFactor<D3DBLEND_INVBLENDFACTOR>;
    }
}

BlendAlphaFactorFn SelectAlphaFactor(DWORD factor) {
    switch (factor) {
        case D3DBLEND_ZERO: return AlphaFactor<D3DBLEND_ZERO>;
        case D3DBLEND_ONE: return AlphaFactor<D3DBLEND_ONE>;
        case D3DBLEND_SRCCOLOR: return AlphaFactor<D3DBLEND_SRCCOLOR>;
        case D3DBLEND_INVSRCCOLOR: return AlphaFactor<D3DBLEND_INVSRCCOLOR>;
        case D3DBLEND_SRCALPHA: return AlphaFactor<D3DBLEND_SRCALPHA>;
        case D3DBLEND_INVSRCALPHA: return AlphaFactor<D3DBLEND_INVSRCALPHA>;
        case D3DBLEND_DESTALPHA: return AlphaFactor<D3DBLEND_DESTALPHA>;
        case D3DBLEND_INVDESTALPHA: return AlphaFactor<D3DBLEND_INVDESTALPHA>;
        case D3DBLEND_DESTCOLOR: return AlphaFactor<D3DBLEND_DESTCOLOR>;
        case D3DBLEND_INVDESTCOLOR: return AlphaFactor<D3DBLEND_INVDESTCOLOR>;
        case D3DBLEND_SRCALPHASAT: return AlphaFactor<D3DBLEND_SRCALPHASAT>;
        case D3DBLEND_BLENDFACTOR: return AlphaFactor<D3DBLEND_BLENDFACTOR>;
        default: return AlphaFactor<D3DBLEND_INVBLENDFACTOR>;
    }
}

bool IsAddOp(DWORD op) { return op != D3DBLENDOP_SUBTRACT && op != D3DBLENDOP_REVSUBTRACT && op != D3DBLENDOP_MIN && op != D3DBLENDOP_MAX; }

}  // namespace

BlendSetup MakeBlendSetup(const BlendState& state, bool clampToUnit) {
    BlendSetup setup;
    setup.clampToUnit = clampToUnit;
    if (!state.enable) return setup;
    const FactorPair color = ResolveFactors(state.srcBlend, state.destBlend);
    const FactorPair alpha = state.separateAlpha ? ResolveFactors(state.srcBlendAlpha, state.destBlendAlpha) : color;
    const DWORD alphaOp = state.separateAlpha ? state.blendOpAlpha : state.blendOp;
    // ONE * s + ZERO * d everywhere writes the source: no blending needed.
    const bool replaces = color.src == D3DBLEND_ONE && color.dest == D3DBLEND_ZERO && IsAddOp(state.blendOp) &&
                          alpha.src == D3DBLEND_ONE && alpha.dest == D3DBLEND_ZERO && IsAddOp(alphaOp);
    if (replaces) return setup;
    setup.enabled = true;
    setup.k[0] = float((state.blendFactor >> 16) & 0xFFu) / 255.0f;
    setup.k[1] = float((state.blendFactor >> 8) & 0xFFu) / 255.0f;
    setup.k[2] = float(state.blendFactor & 0xFFu) / 255.0f;
    setup.k[3] = float((state.blendFactor >> 24) & 0xFFu) / 255.0f;
    setup.srcColor = SelectColorFactor(color.src);
    setup.destColor = SelectColorFactor(color.dest);
    setup.srcAlpha = SelectAlphaFactor(alpha.src);
    setup.destAlpha = SelectAlphaFactor(alpha.dest);
    setup.colorOp = SelectOp(state.blendOp);
    setup.alphaOp = SelectOp(alphaOp);
    const FactorPair over{D3DBLEND_SRCALPHA, D3DBLEND_INVSRCALPHA};
    setup.sourceAlphaOver = clampToUnit && color.src == over.src && color.dest == over.dest &&
                            alpha.src == over.src && alpha.dest == over.dest && IsAddOp(state.blendOp) &&
                            IsAddOp(alphaOp);
    setup.sourceAlphaOverAlphaOne = clampToUnit && color.src == over.src && color.dest == over.dest &&
                                    alpha.src == D3DBLEND_ONE && alpha.dest == D3DBLEND_INVSRCALPHA &&
                                    IsAddOp(state.blendOp) && IsAddOp(alphaOp);
    return setup;
}

void ClampSourceQuad(const BlendSetup& setup, QuadColor* color) {
    if (!setup.clampToUnit) return;
    SaturateFour(color->r);
    SaturateFour(color->g);
    SaturateFour(color->b);
    SaturateFour(color->a);
}

void BlendQuad(const BlendSetup& setup, const QuadColor& src, const QuadColor& dst, QuadColor* out) {
    const BlendInputs in{&src, &dst, {setup.k[0], setup.k[1], setup.k[2], setup.k[3]}};
    QuadColor srcFactor, destFactor;
    setup.srcColor(in, &srcFactor);
    setup.destColor(in, &destFactor);
    setup.srcAlpha(in, srcFactor.a);
    setup.destAlpha(in, destFactor.a);
    setup.colorOp(src.r, srcFactor.r, dst.r, destFactor.r, out->r);
    setup.colorOp(src.g, srcFactor.g, dst.g, destFactor.g, out->g);
    setup.colorOp(src.b, srcFactor.b, dst.b, destFactor.b, out->b);
    setup.alphaOp(src.a, srcFactor.a, dst.a, destFactor.a, out->a);
    if (setup.clampToUnit) ClampSourceQuad(setup, out);
}

}  // namespace soft9
