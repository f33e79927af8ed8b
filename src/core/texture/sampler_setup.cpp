#include "core/texture/sampler_setup.h"

#include "core/format/format_info.h"
#include "core/texture/decoded_shadow.h"
#include "core/texture/sample_quad.h"
#include "core/texture/srgb.h"

#include <algorithm>
#include <cstring>

namespace soft9 {

SamplerStates SamplerStates::FromArray(const DWORD* states) {
    SamplerStates s;
    s.addressU = states[D3DSAMP_ADDRESSU];
    s.addressV = states[D3DSAMP_ADDRESSV];
    s.addressW = states[D3DSAMP_ADDRESSW];
    s.borderColor = states[D3DSAMP_BORDERCOLOR];
    s.magFilter = states[D3DSAMP_MAGFILTER];
    s.minFilter = states[D3DSAMP_MINFILTER];
    s.mipFilter = states[D3DSAMP_MIPFILTER];
    s.mipMapLodBias = states[D3DSAMP_MIPMAPLODBIAS];
    s.maxMipLevel = states[D3DSAMP_MAXMIPLEVEL];
    s.maxAnisotropy = states[D3DSAMP_MAXANISOTROPY];
    s.srgbTexture = states[D3DSAMP_SRGBTEXTURE];
    return s;
}

namespace {

// MAG/MINFILTER: only POINT (and NONE, which D3D9 does not allow here)
// samples the nearest texel; LINEAR, ANISOTROPIC, PYRAMIDALQUAD,
// GAUSSIANQUAD and unknown values filter linearly.
FilterKind ResolveFilter(DWORD value) {
    return value == D3DTEXF_POINT || value == D3DTEXF_NONE ? FilterKind::Point : FilterKind::Linear;
}

MipMode ResolveMip(DWORD value) {
    if (value == D3DTEXF_NONE) return MipMode::None;
    if (value == D3DTEXF_POINT) return MipMode::Point;
    return MipMode::Linear;
}

bool LevelsPresent(const TextureView& t, unsigned levels) {
    const unsigned faces = t.type == TextureType::Cube ? 6 : 1;
    for (unsigned f = 0; f < faces; ++f) {
        for (unsigned l = 0; l < levels; ++l) {
            if (!t.levels[f][l].data || t.levels[f][l].width == 0 || t.levels[f][l].height == 0) return false;
        }
    }
    return true;
}

}  // namespace

bool BuildSamplerSetup(const TextureView& texture, const SamplerStates& states, SamplerSetup* setup) {
    SamplerSetup s;
    s.texture = &texture;
    const unsigned levels = std::min(texture.levelCount, TextureView::kMaxLevels);
    const FormatInfo* info = FindFormat(texture.format);
    unsigned bw = 0, bh = 0;
    const bool decodable = info && TexelBlockSize(texture.format, &bw, &bh) &&
                           (!info->palettized || texture.palette != nullptr);
    if (levels == 0 || !decodable || !LevelsPresent(texture, levels)) {
        *setup = s;
        return false;
    }

    s.address[0] = AddressModeFromD3D(states.addressU);
    s.address[1] = AddressModeFromD3D(states.addressV);
    s.address[2] = AddressModeFromD3D(states.addressW);
    s.anyBorder = s.address[0] == AddressMode::Border || s.address[1] == AddressMode::Border ||
                  (texture.type == TextureType::Volume && s.address[2] == AddressMode::Border);
    const DWORD c = states.borderColor;
    s.borderColor = {float((c >> 16) & 0xff) / 255.0f, float((c >> 8) & 0xff) / 255.0f, float(c & 0xff) / 255.0f,
                     float(c >> 24) / 255.0f};
    s.magFilter = ResolveFilter(states.magFilter);
    s.minFilter = ResolveFilter(states.minFilter);
    s.mip = ResolveMip(states.mipFilter);
    std::memcpy(&s.lodBias, &states.mipMapLodBias, sizeof(float));
    if (!(s.lodBias == s.lodBias)) s.lodBias = 0.0f;  // NaN bits: no bias
    s.lastLevel = levels - 1;
    s.firstLevel = std::min<DWORD>(states.maxMipLevel, s.lastLevel);
    if (states.minFilter == D3DTEXF_ANISOTROPIC && states.maxAnisotropy > 1) {
        s.anisotropy = std::min<DWORD>(states.maxAnisotropy, 16);
    }
    s.srgb = states.srgbTexture != 0;
    s.needsLod = s.mip != MipMode::None || s.magFilter != s.minFilter || s.anisotropy > 1;

    s.blockWidth = bw;
    s.blockHeight = bh;
    s.bytesPerBlock = info->bytesPerBlock;
    s.alphaTable = UnormByteTable();
    s.colorTable = s.srgb ? SrgbByteTable() : UnormByteTable();
    if (texture.format == D3DFMT_A8R8G8B8) {
        s.fetch = TexelFetchKind::A8R8G8B8;
    } else if (texture.format == D3DFMT_X8R8G8B8) {
        s.fetch = TexelFetchKind::X8R8G8B8;
    } else if (const TextureView* decoded = texture.shadow ? texture.shadow->Acquire(texture) : nullptr) {
        // The same texels, decoded once (decoded_shadow.h).
        s.texture = decoded;
        const bool bytes = decoded->format == D3DFMT_A8R8G8B8;
        s.fetch = bytes ? TexelFetchKind::A8R8G8B8 : TexelFetchKind::Float4;
        s.blockWidth = s.blockHeight = 1;
        s.bytesPerBlock = bytes ? 4 : unsigned(sizeof(Float4));
    } else {
        s.fetch = TexelFetchKind::Decoded;
    }
    const TextureLevelView& top = texture.levels[0][0];
    s.baseSize[0] = float(top.width);
    s.baseSize[1] = float(top.height);
    s.baseSize[2] = float(std::max(top.depth, 1u));
    s.routine = PickSampleQuadRoutine(texture.type, s.fetch);
    s.channelsRoutine = PickSampleQuadChannelsRoutine(texture.type, s.fetch);
    const auto vectorMode = [](AddressMode m) { return m == AddressMode::Wrap || m == AddressMode::Clamp; };
    s.oneLevelBilinear = texture.type == TextureType::Texture2D && !s.needsLod && !s.srgb &&
                         s.minFilter == FilterKind::Linear && s.magFilter == FilterKind::Linear &&
                         (s.fetch == TexelFetchKind::A8R8G8B8 || s.fetch == TexelFetchKind::X8R8G8B8) &&
                         vectorMode(s.address[0]) && vectorMode(s.address[1]);
    s.valid = true;
    *setup = s;
    return true;
}

}  // namespace soft9
