// What soft9 can do with each format: the table IDirect3D9::CheckDeviceFormat,
// CheckDepthStencilMatch, CheckDeviceMultiSampleType and
// CheckDeviceFormatConversion answer from (src/api/direct3d9_checks.cpp holds
// D3D9's rules for combining these bits; this file only says what exists).
//
// A later issue that implements a resource type or usage for a format edits
// only the rows in format_support.cpp.
#pragma once

#include <d3d9.h>

#include <cstdint>

namespace soft9 {

enum FormatSupportBits : uint32_t {
    kSupportPlainSurface = 1u << 0,   // D3DRTYPE_SURFACE, usage 0 (offscreen plain surfaces)
    kSupportRenderTarget = 1u << 1,   // D3DUSAGE_RENDERTARGET (surfaces; textures where also kSupportTexture...)
    kSupportDepthStencil = 1u << 2,   // D3DUSAGE_DEPTHSTENCIL (surfaces; depth textures likewise)
    kSupportTexture = 1u << 3,        // D3DRTYPE_TEXTURE
    kSupportCubeTexture = 1u << 4,    // D3DRTYPE_CUBETEXTURE
    kSupportVolumeTexture = 1u << 5,  // D3DRTYPE_VOLUMETEXTURE and D3DRTYPE_VOLUME
    kSupportVertexBuffer = 1u << 6,   // D3DRTYPE_VERTEXBUFFER (D3DFMT_VERTEXDATA)
    kSupportIndexBuffer = 1u << 7,    // D3DRTYPE_INDEXBUFFER (D3DFMT_INDEX16/32)
    kSupportDynamic = 1u << 8,        // D3DUSAGE_DYNAMIC textures
    kSupportAutoGenMipmap = 1u << 9,  // D3DUSAGE_AUTOGENMIPMAP (else D3DOK_NOAUTOGEN)
    kSupportDisplacementMap = 1u << 10,           // D3DUSAGE_DMAP
    kSupportFilter = 1u << 11,                    // D3DUSAGE_QUERY_FILTER
    kSupportPostPixelShaderBlending = 1u << 12,   // D3DUSAGE_QUERY_POSTPIXELSHADER_BLENDING
    kSupportSrgbRead = 1u << 13,                  // D3DUSAGE_QUERY_SRGBREAD
    kSupportSrgbWrite = 1u << 14,                 // D3DUSAGE_QUERY_SRGBWRITE
    kSupportVertexTexture = 1u << 15,             // D3DUSAGE_QUERY_VERTEXTEXTURE
    kSupportWrapAndMip = 1u << 16,                // D3DUSAGE_QUERY_WRAPANDMIP
    kSupportLegacyBumpMap = 1u << 17,             // D3DUSAGE_QUERY_LEGACYBUMPMAP
    kSupportConversionSource = 1u << 18,  // StretchRect / color-converting Present source
    kSupportConversionTarget = 1u << 19,  // StretchRect / color-converting Present target
    kSupportMultisample = 1u << 20,       // may be multisampled (D3DMULTISAMPLE_NONE is always fine)
};

// The support bits of `format`; 0 for formats soft9 does nothing with.
uint32_t FormatSupport(D3DFORMAT format);

}  // namespace soft9
