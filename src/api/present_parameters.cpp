#include "api/present_parameters.h"

#include "api/display_modes.h"
#include "core/format/format_info.h"
#include "wsi/window.h"

#include <cstring>

namespace soft9 {
namespace {

constexpr DWORD kVertexProcessingFlags =
    D3DCREATE_SOFTWARE_VERTEXPROCESSING | D3DCREATE_HARDWARE_VERTEXPROCESSING | D3DCREATE_MIXED_VERTEXPROCESSING;

constexpr DWORD kKnownBehaviorFlags =
    kVertexProcessingFlags | D3DCREATE_FPU_PRESERVE | D3DCREATE_MULTITHREADED | D3DCREATE_PUREDEVICE |
    D3DCREATE_DISABLE_DRIVER_MANAGEMENT | D3DCREATE_ADAPTERGROUP_DEVICE | D3DCREATE_DISABLE_DRIVER_MANAGEMENT_EX |
    D3DCREATE_NOWINDOWCHANGES | D3DCREATE_DISABLE_PSGP_THREADING | D3DCREATE_ENABLE_PRESENTSTATS |
    D3DCREATE_DISABLE_PRINTSCREEN | D3DCREATE_SCREENSAVER;

constexpr DWORD kOverlayPresentFlags =
    D3DPRESENTFLAG_OVERLAY_LIMITEDRGB | D3DPRESENTFLAG_OVERLAY_YCbCr_BT709 | D3DPRESENTFLAG_OVERLAY_YCbCr_xvYCC;

constexpr DWORD kKnownPresentFlags =
    D3DPRESENTFLAG_LOCKABLE_BACKBUFFER | D3DPRESENTFLAG_DISCARD_DEPTHSTENCIL | D3DPRESENTFLAG_DEVICECLIP |
    D3DPRESENTFLAG_VIDEO | D3DPRESENTFLAG_NOAUTOROTATE | D3DPRESENTFLAG_UNPRUNEDMODE | kOverlayPresentFlags |
    D3DPRESENTFLAG_RESTRICTED_CONTENT | D3DPRESENTFLAG_RESTRICT_SHARED_RESOURCE_DRIVER;

bool IsOneBit(DWORD value) { return value != 0 && (value & (value - 1)) == 0; }

// D3DPRESENT: windowed swap chains accept DEFAULT, ONE and IMMEDIATE;
// full-screen ones also TWO, THREE and FOUR where the caps list them.
// (A mature implementation accepts TWO..FOUR windowed too; the documentation
// restricts windowed mode to the three, and soft9 follows it.)
bool IsValidPresentationInterval(UINT interval, bool windowed, const D3DCAPS9& caps) {
    switch (interval) {
    case D3DPRESENT_INTERVAL_DEFAULT:
    case D3DPRESENT_INTERVAL_ONE:
    case D3DPRESENT_INTERVAL_IMMEDIATE:
        return true;
    case D3DPRESENT_INTERVAL_TWO:
    case D3DPRESENT_INTERVAL_THREE:
    case D3DPRESENT_INTERVAL_FOUR:
        return !windowed && (caps.PresentationIntervals & interval) != 0;
    default:
        return false;
    }
}

// Applications fill D3DPRESENT_PARAMETERS with any 32-bit value; the enum
// fields are read as the DWORDs they are, since values outside an enum's
// range are not valid C++ enum values.
template <class Enum>
DWORD RawValue(const Enum& field) {
    static_assert(sizeof(Enum) == sizeof(DWORD));
    DWORD value;
    std::memcpy(&value, &field, sizeof value);
    return value;
}

HRESULT ValidateSwapEffect(const D3DPRESENT_PARAMETERS& pp, bool windowed, bool isEx) {
    switch (RawValue(pp.SwapEffect)) {
    case D3DSWAPEFFECT_DISCARD:
    case D3DSWAPEFFECT_FLIP:
    case D3DSWAPEFFECT_COPY:
        return D3D_OK;
    case D3DSWAPEFFECT_FLIPEX:
        // 9Ex only, for windowed swap chains (DWM flip model); it rules out
        // lockable back buffers and DEVICECLIP (D3DPRESENTFLAG docs).
        if (!isEx || !windowed) return D3DERR_INVALIDCALL;
        if (pp.Flags & (D3DPRESENTFLAG_LOCKABLE_BACKBUFFER | D3DPRESENTFLAG_DEVICECLIP)) return D3DERR_INVALIDCALL;
        return D3D_OK;
    case D3DSWAPEFFECT_OVERLAY:
        // Needs hardware overlays (D3DCAPS_OVERLAY); soft9 has none.
        return D3DERR_INVALIDCALL;
    default:
        return D3DERR_INVALIDCALL;
    }
}

HRESULT ValidateMultiSample(const PresentationContext& context, const D3DPRESENT_PARAMETERS& pp,
                            D3DFORMAT backBufferFormat, bool windowed) {
    // D3DPRESENT_PARAMETERS: "must be D3DMULTISAMPLE_NONE unless SwapEffect
    // has been set to D3DSWAPEFFECT_DISCARD".
    if (pp.MultiSampleType != D3DMULTISAMPLE_NONE && pp.SwapEffect != D3DSWAPEFFECT_DISCARD) {
        return D3DERR_INVALIDCALL;
    }
    DWORD levels = 0;
    HRESULT hr = context.d3d->CheckDeviceMultiSampleType(context.adapter, context.deviceType, backBufferFormat,
                                                         windowed, pp.MultiSampleType, &levels);
    if (FAILED(hr)) return hr;
    // "Passing a larger value returns the error D3DERR_INVALIDCALL."
    if (pp.MultiSampleQuality >= levels) return D3DERR_INVALIDCALL;
    if (pp.EnableAutoDepthStencil && pp.MultiSampleType != D3DMULTISAMPLE_NONE) {
        hr = context.d3d->CheckDeviceMultiSampleType(context.adapter, context.deviceType, pp.AutoDepthStencilFormat,
                                                     windowed, pp.MultiSampleType, &levels);
        if (FAILED(hr)) return hr;
        if (pp.MultiSampleQuality >= levels) return D3DERR_INVALIDCALL;
    }
    return D3D_OK;
}

HRESULT ValidateAutoDepthStencil(const PresentationContext& context, const D3DPRESENT_PARAMETERS& pp,
                                 D3DFORMAT adapterFormat, D3DFORMAT backBufferFormat) {
    if (!pp.EnableAutoDepthStencil) return D3D_OK;  // AutoDepthStencilFormat is then ignored
    const FormatInfo* info = FindFormat(pp.AutoDepthStencilFormat);
    if (!info || info->kind != FormatKind::Depth) return D3DERR_INVALIDCALL;
    if (FAILED(context.d3d->CheckDeviceFormat(context.adapter, context.deviceType, adapterFormat,
                                              D3DUSAGE_DEPTHSTENCIL, D3DRTYPE_SURFACE,
                                              pp.AutoDepthStencilFormat)) ||
        FAILED(context.d3d->CheckDepthStencilMatch(context.adapter, context.deviceType, adapterFormat,
                                                   backBufferFormat, pp.AutoDepthStencilFormat))) {
        return D3DERR_INVALIDCALL;
    }
    // D3DPRESENTFLAG_DISCARD_DEPTHSTENCIL: "Discarding z-buffer data is
    // illegal for all lockable formats ... CreateDevice ... will fail."
    if ((pp.Flags & D3DPRESENTFLAG_DISCARD_DEPTHSTENCIL) && info->lockable) return D3DERR_INVALIDCALL;
    return D3D_OK;
}

}  // namespace

HRESULT ValidateBehaviorFlags(DWORD flags, const D3DCAPS9& caps) {
    if (flags & ~kKnownBehaviorFlags) return D3DERR_INVALIDCALL;
    // IDirect3D9::CreateDevice: the three vertex processing flags are
    // mutually exclusive and one of them must be given.
    if (!IsOneBit(flags & kVertexProcessingFlags)) return D3DERR_INVALIDCALL;
    if ((flags & (D3DCREATE_HARDWARE_VERTEXPROCESSING | D3DCREATE_MIXED_VERTEXPROCESSING)) &&
        !(caps.DevCaps & D3DDEVCAPS_HWTRANSFORMANDLIGHT)) {
        return D3DERR_INVALIDCALL;
    }
    if (flags & D3DCREATE_PUREDEVICE) {
        // D3DCREATE_PUREDEVICE: "... only valid with
        // D3DCREATE_HARDWARE_VERTEXPROCESSING".
        if (!(flags & D3DCREATE_HARDWARE_VERTEXPROCESSING)) return D3DERR_INVALIDCALL;
        if (!(caps.DevCaps & D3DDEVCAPS_PUREDEVICE)) return D3DERR_INVALIDCALL;
    }
    return D3D_OK;
}

HRESULT CompletePresentParameters(const PresentationContext& context, const D3DPRESENT_PARAMETERS& requested,
                                  const D3DDISPLAYMODEEX* fullscreenMode, D3DPRESENT_PARAMETERS* completed,
                                  D3DDISPLAYMODE* mode) {
    const D3DCAPS9& caps = *context.caps;
    D3DPRESENT_PARAMETERS pp = requested;
    const bool windowed = pp.Windowed != FALSE;

    if (HRESULT hr = ValidateSwapEffect(pp, windowed, context.isEx); FAILED(hr)) return hr;

    // BackBufferCount: 0 means 1; at most D3DPRESENT_BACK_BUFFERS_MAX (9Ex:
    // D3DPRESENT_BACK_BUFFERS_MAX_EX). COPY needs exactly one back buffer.
    if (pp.BackBufferCount == 0) pp.BackBufferCount = 1;
    const UINT maxBackBuffers = context.isEx ? D3DPRESENT_BACK_BUFFERS_MAX_EX : D3DPRESENT_BACK_BUFFERS_MAX;
    if (pp.BackBufferCount > maxBackBuffers) return D3DERR_INVALIDCALL;
    if (pp.SwapEffect == D3DSWAPEFFECT_COPY && pp.BackBufferCount != 1) return D3DERR_INVALIDCALL;

    if (pp.Flags & ~kKnownPresentFlags) return D3DERR_INVALIDCALL;
    if ((pp.Flags & kOverlayPresentFlags) && pp.SwapEffect != D3DSWAPEFFECT_OVERLAY) return D3DERR_INVALIDCALL;

    // The device window: hDeviceWindow, or the focus window when it is NULL
    // (written back, as a mature implementation does). IDirect3D9::CreateDevice:
    // hFocusWindow "may be NULL only if the hDeviceWindow member ... is set";
    // full-screen devices need a focus window.
    if (!pp.hDeviceWindow) pp.hDeviceWindow = context.focusWindow;
    if (!pp.hDeviceWindow) return D3DERR_INVALIDCALL;
    if (!windowed && !context.focusWindow) return D3DERR_INVALIDCALL;

    if (!IsValidPresentationInterval(pp.PresentationInterval, windowed, caps)) return D3DERR_INVALIDCALL;

    D3DDISPLAYMODE displayMode{};
    if (FAILED(context.d3d->GetAdapterDisplayMode(context.adapter, &displayMode))) return D3DERR_INVALIDCALL;

    if (windowed) {
        // "For windowed mode, the refresh rate must be 0."
        if (pp.FullScreen_RefreshRateInHz != 0) return D3DERR_INVALIDCALL;
        // "If Windowed is TRUE and either BackBufferWidth or BackBufferHeight
        // is zero, the corresponding dimension of the client area of the
        // hDeviceWindow (or the focus window, if hDeviceWindow is NULL) is
        // taken." A window soft9 cannot measure, or a 0x0 client area, fails.
        if (pp.BackBufferWidth == 0 || pp.BackBufferHeight == 0) {
            UINT width = 0, height = 0;
            if (!GetWindowClientSize(pp.hDeviceWindow, &width, &height)) return D3DERR_INVALIDCALL;
            if (pp.BackBufferWidth == 0) pp.BackBufferWidth = width;
            if (pp.BackBufferHeight == 0) pp.BackBufferHeight = height;
            if (pp.BackBufferWidth == 0 || pp.BackBufferHeight == 0) return D3DERR_INVALIDCALL;
        }
        // D3DFMT_UNKNOWN: "tells the runtime to use the current display-mode
        // format".
        if (pp.BackBufferFormat == D3DFMT_UNKNOWN) pp.BackBufferFormat = displayMode.Format;
        if (FAILED(context.d3d->CheckDeviceType(context.adapter, context.deviceType, displayMode.Format,
                                                pp.BackBufferFormat, TRUE))) {
            return D3DERR_INVALIDCALL;
        }
    } else {
        // Full screen: the back buffer format must be given and the size and
        // refresh rate must be one of the enumerated modes (rate 0,
        // D3DPRESENT_RATE_DEFAULT, lets the runtime pick: soft9's modes all
        // run at 60 Hz).
        if (pp.BackBufferFormat == D3DFMT_UNKNOWN) return D3DERR_INVALIDCALL;
        D3DFORMAT modeFormat = ModeFormatFor(pp.BackBufferFormat);
        if (fullscreenMode) {
            modeFormat = fullscreenMode->Format;
            if (pp.BackBufferWidth == 0) pp.BackBufferWidth = fullscreenMode->Width;
            if (pp.BackBufferHeight == 0) pp.BackBufferHeight = fullscreenMode->Height;
        }
        if (modeFormat == D3DFMT_UNKNOWN ||
            FAILED(context.d3d->CheckDeviceType(context.adapter, context.deviceType, modeFormat,
                                                pp.BackBufferFormat, FALSE))) {
            return D3DERR_INVALIDCALL;
        }
        const UINT rate = pp.FullScreen_RefreshRateInHz ? pp.FullScreen_RefreshRateInHz : kModeRefreshRate;
        if (!HasMode(modeFormat, pp.BackBufferWidth, pp.BackBufferHeight, rate)) return D3DERR_INVALIDCALL;
        displayMode.Width = pp.BackBufferWidth;
        displayMode.Height = pp.BackBufferHeight;
        displayMode.RefreshRate = rate;
        displayMode.Format = modeFormat;
    }

    if (HRESULT hr = ValidateMultiSample(context, pp, pp.BackBufferFormat, windowed); FAILED(hr)) return hr;
    if (HRESULT hr = ValidateAutoDepthStencil(context, pp, displayMode.Format, pp.BackBufferFormat); FAILED(hr)) {
        return hr;
    }

    // soft9 allocates back buffers in memory; beyond this size the request is
    // treated as video memory exhaustion, which CreateDevice documents.
    if (pp.BackBufferWidth > kMaxSurfaceDimension || pp.BackBufferHeight > kMaxSurfaceDimension) {
        return D3DERR_OUTOFVIDEOMEMORY;
    }

    *completed = pp;
    if (mode) *mode = displayMode;
    return D3D_OK;
}

}  // namespace soft9
