// Rows of the format support table (see format_support.h).
//
// After issue 2, soft9 implements surfaces only: offscreen plain surfaces,
// render targets, depth/stencil surfaces, Clear, lock and copies between
// surfaces. So the rows claim:
//   - plain surfaces for every color format the codec encodes and decodes;
//   - render targets for those, except R8G8B8: no D3D9 hardware renders to a
//     24-bit target and applications do not expect it, so soft9 keeps the
//     output merger's format list to the formats applications use;
//   - depth/stencil surfaces for the nine D3D9 depth formats (D32_LOCKABLE
//     and S8_LOCKABLE, 9Ex-only, come with issue 8);
//   - StretchRect conversions among those color formats: a source must be a
//     back buffer format and a target one of the unsigned formats D3D9 lists
//     for CheckDeviceFormatConversion.
// Textures, cube and volume textures, vertex and index buffers, the QUERY_*
// usages and multisampling are still unclaimed: issue 3 (resources) and
// issue 5 (sampling, blending, multisampling) add their bits here.
#include "core/format/format_support.h"

namespace soft9 {
namespace {

struct SupportRow {
    D3DFORMAT format;
    uint32_t bits;
};

constexpr uint32_t kSurfaceRT = kSupportPlainSurface | kSupportRenderTarget;
constexpr uint32_t kConvertBoth = kSupportConversionSource | kSupportConversionTarget;

constexpr SupportRow kSupport[] = {
    {D3DFMT_R8G8B8, kSupportPlainSurface | kSupportConversionTarget},
    {D3DFMT_A8R8G8B8, kSurfaceRT | kConvertBoth},
    {D3DFMT_X8R8G8B8, kSurfaceRT | kConvertBoth},
    {D3DFMT_R5G6B5, kSurfaceRT | kConvertBoth},
    {D3DFMT_X1R5G5B5, kSurfaceRT | kConvertBoth},
    {D3DFMT_A1R5G5B5, kSurfaceRT | kConvertBoth},
    {D3DFMT_A4R4G4B4, kSurfaceRT},
    {D3DFMT_X4R4G4B4, kSurfaceRT},
    {D3DFMT_A2B10G10R10, kSurfaceRT | kSupportConversionTarget},
    {D3DFMT_A8B8G8R8, kSurfaceRT | kSupportConversionTarget},
    {D3DFMT_X8B8G8R8, kSurfaceRT | kSupportConversionTarget},
    {D3DFMT_A2R10G10B10, kSurfaceRT | kConvertBoth},
    {D3DFMT_D16_LOCKABLE, kSupportDepthStencil},
    {D3DFMT_D32, kSupportDepthStencil},
    {D3DFMT_D15S1, kSupportDepthStencil},
    {D3DFMT_D24S8, kSupportDepthStencil},
    {D3DFMT_D24X8, kSupportDepthStencil},
    {D3DFMT_D24X4S4, kSupportDepthStencil},
    {D3DFMT_D16, kSupportDepthStencil},
    {D3DFMT_D32F_LOCKABLE, kSupportDepthStencil},
    {D3DFMT_D24FS8, kSupportDepthStencil},
};

}  // namespace

uint32_t FormatSupport(D3DFORMAT format) {
    for (const SupportRow& row : kSupport) {
        if (row.format == format) return row.bits;
    }
    return 0;
}

}  // namespace soft9
