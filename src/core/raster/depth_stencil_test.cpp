#include "core/raster/depth_stencil_test.h"

#include "core/raster/depth_only_quad.h"
#include "core/raster/depth_stencil_pixel.h"

#include <cmath>
#include <cstring>

namespace soft9 {
namespace {

enum class DepthCode { None, Fixed, Float32, Float24 };

// Where depth and stencil sit in a pixel of Bytes bytes (little-endian), as
// depth_stencil_codec.cpp lays them out. One instantiation per format, so
// the shifts and masks are constants in each routine (the D24S8 and D16
// paths are plain integer code).
template <unsigned Bytes, DepthCode Kind, unsigned DepthShift, unsigned DepthBits, unsigned StencilShift,
          unsigned StencilBits>
struct Layout {
    static constexpr unsigned kBytes = Bytes;
    static constexpr DepthCode kKind = Kind;
    static constexpr unsigned kDepthShift = DepthShift, kStencilShift = StencilShift;
    static constexpr uint32_t kDepthMax = DepthBits >= 32 ? 0xFFFFFFFFu : (1u << DepthBits) - 1u;
    static constexpr uint32_t kStencilMax = (1u << StencilBits) - 1u;
    static constexpr uint32_t kDepthField = DepthBits ? kDepthMax << DepthShift : 0u;
    static constexpr uint32_t kStencilField = kStencilMax << StencilShift;
};

using D16LockableLayout = Layout<2, DepthCode::Fixed, 0, 16, 0, 0>;
using D16Layout = D16LockableLayout;
using D32Layout = Layout<4, DepthCode::Fixed, 0, 32, 0, 0>;
using D15S1Layout = Layout<2, DepthCode::Fixed, 1, 15, 0, 1>;
using D24S8Layout = Layout<4, DepthCode::Fixed, 8, 24, 0, 8>;
using D24X8Layout = Layout<4, DepthCode::Fixed, 8, 24, 0, 0>;
using D24X4S4Layout = Layout<4, DepthCode::Fixed, 8, 24, 0, 4>;
using D32FLayout = Layout<4, DepthCode::Float32, 0, 32, 0, 0>;
using D24FS8Layout = Layout<4, DepthCode::Float24, 8, 24, 0, 8>;
using S8Layout = Layout<1, DepthCode::None, 0, 0, 0, 8>;

// Two selects (NaN -> 0), which g++ vectorizes in a loop of their own.
float ClampUnit(float z) {
    z = z > 0.0f ? z : 0.0f;
    return z < 1.0f ? z : 1.0f;
}

// z in [0,1] as an unsigned float with 4 exponent bits (bias 15) and 20
// mantissa bits, rounded to nearest even; below 2^-14 subnormal (units of
// 2^-34). The same code EncodeDepthStencil writes for D24FS8.
uint32_t EncodeFloat24(float z) {
    if (!(z > 0.0f)) return 0;
    if (z >= 1.0f) return 15u << 20;
    int exponent;
    std::frexp(double(z), &exponent);  // z = m * 2^exponent, m in [0.5, 1)
    const int biased = exponent - 1 + 15;
    if (biased >= 1) {
        // 1.mantissa * 2^20 in [2^20, 2^21); exact in double, rounded half-even.
        const uint32_t kept = uint32_t(std::nearbyint(std::ldexp(double(z), 20 - (exponent - 1))));
        return (uint32_t(biased) << 20) + (kept - (1u << 20));  // a carry bumps the exponent
    }
    return uint32_t(std::nearbyint(std::ldexp(double(z), 34)));
}

template <class L>
uint32_t EncodeDepth(float z) {
    if constexpr (L::kKind == DepthCode::Fixed) {
        // round(z * (2^n - 1)) in double, as depth_stencil_codec.cpp (Clear)
        // does; up to 24 bits through int32, which SSE2 converts in vectors.
        if constexpr (L::kDepthMax <= 0xFFFFFFu) return uint32_t(int32_t(double(z) * double(L::kDepthMax) + 0.5));
        else return uint32_t(int64_t(double(z) * double(L::kDepthMax) + 0.5));
    } else if constexpr (L::kKind == DepthCode::Float32) {
        uint32_t bits;
        std::memcpy(&bits, &z, sizeof bits);  // non-negative floats order like their bits
        return bits;
    } else if constexpr (L::kKind == DepthCode::Float24) {
        return EncodeFloat24(z);
    } else {
        return 0;
    }
}

// Overwrites result[i] with op[i] where bit i of mask is set.
inline void Select(QuadMask mask, const uint32_t* op, uint32_t* result) {
    for (unsigned i = 0; i < kQuadPixels; ++i) result[i] = ((mask >> i) & 1u) ? op[i] : result[i];
}

template <class L>
QuadMask RunDepthStencilQuad(const DepthStencilSetup& setup, unsigned x, unsigned y, QuadMask live,
                             const float* depth, float depthOffset, bool counterClockwise) {
    uint8_t* row0 = setup.surface.data + size_t(y) * setup.surface.pitch + size_t(x) * L::kBytes;
    uint8_t* rows[2] = {row0, row0 + setup.surface.pitch};
    uint32_t pixel[kQuadPixels];
    if (live == kFullQuad) {
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            pixel[i] = depth_stencil_pixel::Load<L::kBytes>(rows[QuadPixelDy(i)] + QuadPixelDx(i) * L::kBytes);
        }
    } else {
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            // Only live pixels are read: a quad may hang over the surface edge.
            pixel[i] = ((live >> i) & 1u) ? depth_stencil_pixel::Load<L::kBytes>(rows[QuadPixelDy(i)] + QuadPixelDx(i) * L::kBytes) : 0u;
        }
    }

    const StencilFaceSetup& face = setup.faces[counterClockwise ? 1 : 0];
    uint32_t stencil[kQuadPixels];
    QuadMask stencilPass = live;
    if (setup.stencilTest) {
        uint32_t reference[kQuadPixels], masked[kQuadPixels];
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            stencil[i] = (pixel[i] >> L::kStencilShift) & L::kStencilMax;
            reference[i] = setup.stencilRef & setup.stencilMask;
            masked[i] = stencil[i] & setup.stencilMask;
        }
        stencilPass = live & face.compare(reference, masked);
    }

    uint32_t code[kQuadPixels];
    QuadMask depthPass = live;
    if (setup.depthTest) {
        // Clamp, encode and extract in loops of their own, each a vector
        // operation (fused, g++ turns the clamp into branches).
        float z[kQuadPixels];
        for (unsigned i = 0; i < kQuadPixels; ++i) z[i] = ClampUnit(depth[i] + depthOffset);
        for (unsigned i = 0; i < kQuadPixels; ++i) code[i] = EncodeDepth<L>(z[i]);
        uint32_t stored[kQuadPixels];
        for (unsigned i = 0; i < kQuadPixels; ++i) stored[i] = (pixel[i] >> L::kDepthShift) & L::kDepthMax;
        depthPass = live & setup.depthCompare(code, stored);
    }
    const QuadMask bothPass = stencilPass & depthPass;

    uint32_t updated[kQuadPixels];
    for (unsigned i = 0; i < kQuadPixels; ++i) updated[i] = pixel[i];
    QuadMask written = 0;
    if (setup.stencilTest) {
        uint32_t result[kQuadPixels], op[kQuadPixels];
        for (unsigned i = 0; i < kQuadPixels; ++i) result[i] = stencil[i];
        const QuadMask failed = live & ~stencilPass, depthFailed = stencilPass & ~depthPass;
        if (face.fail && failed) {
            face.fail(stencil, setup.stencilRef, L::kStencilMax, op);
            Select(failed, op, result);
            written |= failed;
        }
        if (face.depthFail && depthFailed) {
            face.depthFail(stencil, setup.stencilRef, L::kStencilMax, op);
            Select(depthFailed, op, result);
            written |= depthFailed;
        }
        if (face.pass && bothPass) {
            face.pass(stencil, setup.stencilRef, L::kStencilMax, op);
            Select(bothPass, op, result);
            written |= bothPass;
        }
        const uint32_t writeMask = setup.stencilWriteMask;
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            const uint32_t value = (stencil[i] & ~writeMask) | (result[i] & writeMask);
            updated[i] = (updated[i] & ~L::kStencilField) | (value << L::kStencilShift);
        }
    }
    if (setup.depthWrite && bothPass) {
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            const uint32_t withDepth = (updated[i] & ~L::kDepthField) | ((code[i] << L::kDepthShift) & L::kDepthField);
            updated[i] = ((bothPass >> i) & 1u) ? withDepth : updated[i];
        }
        written |= bothPass;
    }
    if (written == kFullQuad) {
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            depth_stencil_pixel::Store<L::kBytes>(rows[QuadPixelDy(i)] + QuadPixelDx(i) * L::kBytes, updated[i]);
        }
    } else {
        for (unsigned i = 0; i < kQuadPixels; ++i) {
            if ((written >> i) & 1u) depth_stencil_pixel::Store<L::kBytes>(rows[QuadPixelDy(i)] + QuadPixelDx(i) * L::kBytes, updated[i]);
        }
    }
    return bothPass;
}

template <DWORD Op>
void StencilOpQuad(const uint32_t* stored, uint32_t ref, uint32_t max, uint32_t* result) {
    for (unsigned i = 0; i < kQuadPixels; ++i) {
        const uint32_t s = stored[i];
        if constexpr (Op == D3DSTENCILOP_ZERO) result[i] = 0;
        else if constexpr (Op == D3DSTENCILOP_REPLACE) result[i] = ref & max;
        else if constexpr (Op == D3DSTENCILOP_INCRSAT) result[i] = s < max ? s + 1 : max;
        else if constexpr (Op == D3DSTENCILOP_DECRSAT) result[i] = s > 0 ? s - 1 : 0;
        else if constexpr (Op == D3DSTENCILOP_INVERT) result[i] = ~s & max;
        else if constexpr (Op == D3DSTENCILOP_INCR) result[i] = (s + 1) & max;
        else if constexpr (Op == D3DSTENCILOP_DECR) result[i] = (s - 1) & max;
        else result[i] = s;  // KEEP
    }
}

// Null for KEEP (and for values D3D9 does not define, soft9's choice): the
// stencil value stays.
StencilOpQuadFn SelectStencilOp(DWORD op) {
    switch (op) {
        case D3DSTENCILOP_ZERO: return StencilOpQuad<D3DSTENCILOP_ZERO>;
        case D3DSTENCILOP_REPLACE: return StencilOpQuad<D3DSTENCILOP_REPLACE>;
        case D3DSTENCILOP_INCRSAT: return StencilOpQuad<D3DSTENCILOP_INCRSAT>;
        case D3DSTENCILOP_DECRSAT: return StencilOpQuad<D3DSTENCILOP_DECRSAT>;
        case D3DSTENCILOP_INVERT: return StencilOpQuad<D3DSTENCILOP_INVERT>;
        case D3DSTENCILOP_INCR: return StencilOpQuad<D3DSTENCILOP_INCR>;
        case D3DSTENCILOP_DECR: return StencilOpQuad<D3DSTENCILOP_DECR>;
        default: return nullptr;
    }
}

StencilFaceSetup MakeFace(const StencilFaceState& state) {
    StencilFaceSetup face;
    face.compare = SelectQuadCompare(state.func);
    face.fail = SelectStencilOp(state.failOp);
    face.depthFail = SelectStencilOp(state.depthFailOp);
    face.pass = SelectStencilOp(state.passOp);
    return face;
}

// The SSE2 routine for the depth test without the stencil test, by ZFUNC
// and ZWRITEENABLE (depth_only_quad.h); null where a format has none.
using DepthOnlyPicker = DepthStencilQuadFn (*)(DWORD func, bool write);

struct FormatRoutine {
    D3DFORMAT format;
    DepthStencilQuadFn run;
    bool hasDepth;
    uint32_t stencilMax;
    uint32_t (*encode)(float);
    DepthOnlyPicker depthOnly;
};

template <class L>
constexpr DepthOnlyPicker DepthOnlyFor() {
#if defined(__SSE2__)
    if constexpr (L::kKind == DepthCode::Fixed && L::kDepthMax <= 0xFFFFFFu) return depth_only::Select<L>;
#endif
    return nullptr;
}

template <class L>
constexpr FormatRoutine Routine(D3DFORMAT format) {
    return {format, RunDepthStencilQuad<L>, L::kKind != DepthCode::None, L::kStencilMax, EncodeDepth<L>,
            DepthOnlyFor<L>()};
}

const FormatRoutine kRoutines[] = {
    Routine<D16LockableLayout>(D3DFMT_D16_LOCKABLE), Routine<D32Layout>(D3DFMT_D32),
    Routine<D15S1Layout>(D3DFMT_D15S1),              Routine<D24S8Layout>(D3DFMT_D24S8),
    Routine<D24X8Layout>(D3DFMT_D24X8),              Routine<D24X4S4Layout>(D3DFMT_D24X4S4),
    Routine<D16Layout>(D3DFMT_D16),                  Routine<D32FLayout>(D3DFMT_D32F_LOCKABLE),
    Routine<D24FS8Layout>(D3DFMT_D24FS8),            Routine<D32Layout>(D3DFMT_D32_LOCKABLE),
    Routine<S8Layout>(D3DFMT_S8_LOCKABLE),
};

const FormatRoutine* FindRoutine(D3DFORMAT format) {
    for (const FormatRoutine& routine : kRoutines) {
        if (routine.format == format) return &routine;
    }
    return nullptr;
}

}  // namespace

bool IsDepthStencilTestFormat(D3DFORMAT format) { return FindRoutine(format) != nullptr; }

bool DepthCodeOf(D3DFORMAT format, float z, uint32_t* code) {
    const FormatRoutine* routine = FindRoutine(format);
    if (!routine || !routine->hasDepth || !code) return false;
    *code = routine->encode(ClampUnit(z));
    return true;
}

bool MakeDepthStencilSetup(const DepthStencilState& state, const DepthStencilSurfaceView* surface,
                           DepthStencilSetup* setup) {
    *setup = DepthStencilSetup{};
    if (!surface || !surface->data) return true;
    const FormatRoutine* routine = FindRoutine(surface->format);
    if (!routine) return false;
    setup->surface = *surface;
    // ZENABLE FALSE turns off the test and the write (partB2 section 1);
    // TRUE and USEW test the value the caller passes.
    setup->depthTest = routine->hasDepth && (state.zEnable == D3DZB_TRUE || state.zEnable == D3DZB_USEW);
    setup->depthWrite = setup->depthTest && state.zWriteEnable;
    setup->depthCompare = SelectQuadCompare(state.zFunc);
    setup->depthBias = state.depthBias;
    setup->slopeScaleDepthBias = state.slopeScaleDepthBias;
    setup->stencilTest = state.stencilEnable && routine->stencilMax != 0;
    setup->stencilMax = routine->stencilMax;
    setup->stencilRef = state.stencilRef & routine->stencilMax;
    setup->stencilMask = state.stencilMask & routine->stencilMax;
    setup->stencilWriteMask = state.stencilWriteMask & routine->stencilMax;
    setup->faces[0] = MakeFace(state.clockwise);
    setup->faces[1] = state.twoSidedStencil ? MakeFace(state.counterClockwise) : setup->faces[0];
    if (setup->depthTest || setup->stencilTest) setup->run = routine->run;
    if (setup->depthTest && !setup->stencilTest && routine->depthOnly)
        setup->run = routine->depthOnly(state.zFunc, setup->depthWrite);
    return true;
}

}  // namespace soft9
