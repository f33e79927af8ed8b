#include "api/display_modes.h"

#include <iterator>

namespace soft9 {
namespace {

struct ModeSize {
    UINT width, height;
};

constexpr ModeSize kModeSizes[] = {
    {640, 480},   {800, 600},   {1024, 768}, {1280, 720},  {1280, 800},
    {1280, 1024}, {1366, 768},  {1600, 900}, {1920, 1080},
};

constexpr D3DFORMAT kModeFormats[] = {D3DFMT_X8R8G8B8, D3DFMT_R5G6B5, D3DFMT_X1R5G5B5, D3DFMT_A2R10G10B10};

}  // namespace

D3DDISPLAYMODE CurrentDisplayMode() {
    D3DDISPLAYMODE mode;
    mode.Width = 1920;
    mode.Height = 1080;
    mode.RefreshRate = kModeRefreshRate;
    mode.Format = D3DFMT_X8R8G8B8;
    return mode;
}

bool IsDisplayModeFormat(D3DFORMAT format) {
    for (D3DFORMAT f : kModeFormats) {
        if (f == format) return true;
    }
    return false;
}

D3DFORMAT ModeFormatFor(D3DFORMAT format) {
    switch (format) {
    case D3DFMT_A8R8G8B8: return D3DFMT_X8R8G8B8;
    case D3DFMT_A1R5G5B5: return D3DFMT_X1R5G5B5;
    default: return IsDisplayModeFormat(format) ? format : D3DFMT_UNKNOWN;
    }
}

UINT ModeCount(D3DFORMAT displayFormat) {
    return IsDisplayModeFormat(displayFormat) ? UINT(std::size(kModeSizes)) : 0;
}

bool ModeAt(D3DFORMAT displayFormat, UINT index, D3DDISPLAYMODE* mode) {
    if (index >= ModeCount(displayFormat)) return false;
    mode->Width = kModeSizes[index].width;
    mode->Height = kModeSizes[index].height;
    mode->RefreshRate = kModeRefreshRate;
    mode->Format = displayFormat;
    return true;
}

bool HasMode(D3DFORMAT displayFormat, UINT width, UINT height, UINT refreshRate) {
    if (!IsDisplayModeFormat(displayFormat) || refreshRate != kModeRefreshRate) return false;
    for (const ModeSize& size : kModeSizes) {
        if (size.width == width && size.height == height) return true;
    }
    return false;
}

bool IsBackBufferFormat(D3DFORMAT format) {
    switch (format) {
    case D3DFMT_A2R10G10B10:
    case D3DFMT_A8R8G8B8:
    case D3DFMT_X8R8G8B8:
    case D3DFMT_A1R5G5B5:
    case D3DFMT_X1R5G5B5:
    case D3DFMT_R5G6B5: return true;
    default: return false;
    }
}

bool IsWindowedDisplayFormat(D3DFORMAT format) {
    return format == D3DFMT_X8R8G8B8 || format == D3DFMT_R5G6B5 || format == D3DFMT_X1R5G5B5;
}

bool IsFullscreenBackBufferFor(D3DFORMAT displayFormat, D3DFORMAT backBufferFormat) {
    switch (displayFormat) {
    case D3DFMT_X8R8G8B8: return backBufferFormat == D3DFMT_X8R8G8B8 || backBufferFormat == D3DFMT_A8R8G8B8;
    case D3DFMT_X1R5G5B5: return backBufferFormat == D3DFMT_X1R5G5B5 || backBufferFormat == D3DFMT_A1R5G5B5;
    case D3DFMT_R5G6B5: return backBufferFormat == D3DFMT_R5G6B5;
    case D3DFMT_A2R10G10B10: return backBufferFormat == D3DFMT_A2R10G10B10;
    default: return false;
    }
}

}  // namespace soft9
