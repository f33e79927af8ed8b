// The device's fixed-function and stream state: transforms, material,
// lights, clip planes, clip status, stream sources and frequencies, indices
// (issue 4). Owned by Device (member fixedFunction_); Reset() restores what
// CreateDevice and Device::Reset leave.
#pragma once

#include "api/com_object.h"
#include "api/index_buffer.h"
#include "api/vertex_buffer.h"

#include <d3d9.h>

#include <array>
#include <map>

namespace soft9 {

// One stream source binding (SetStreamSource / SetStreamSourceFreq).
struct StreamBinding {
    HoldPtr<VertexBuffer> buffer;  // internal hold, not a public reference
    UINT offset = 0;
    UINT stride = 0;
    UINT frequency = 1;  // SetStreamSourceFreq's Setting; 1 = ordinary data
};

// A light the application set (or LightEnable created) at some index.
struct LightSlot {
    D3DLIGHT9 light{};
    bool enabled = false;
};

struct FixedFunctionState {
    // D3D9 allows at most 16 streams (D3DCAPS9::MaxStreams is 0..16) and 32
    // user clip planes (D3DMAXUSERCLIPPLANES); the device's caps decide how
    // many of these are reachable.
    static constexpr unsigned kMaxStreams = 16;
    static constexpr unsigned kMaxClipPlanes = D3DMAXUSERCLIPPLANES;
    static constexpr unsigned kWorldMatrices = 256;  // D3DTS_WORLDMATRIX(0..255)
    static constexpr unsigned kTextureMatrices = 8;  // D3DTS_TEXTURE0..7

    // Matrices, each identity after CreateDevice/Reset.
    std::array<D3DMATRIX, kWorldMatrices> world{};
    D3DMATRIX view{};
    D3DMATRIX projection{};
    std::array<D3DMATRIX, kTextureMatrices> texture{};

    D3DMATERIAL9 material{};
    // Sparse: "any DWORD index is valid" (seed L4249), so a map, not an array.
    std::map<DWORD, LightSlot> lights;
    std::array<std::array<float, 4>, kMaxClipPlanes> clipPlanes{};
    D3DCLIPSTATUS9 clipStatus{};

    std::array<StreamBinding, kMaxStreams> streams;
    HoldPtr<IndexBuffer> indices;

    // The storage for a transform state, or nullptr for a state D3D9 does
    // not define (D3DTS_VIEW, PROJECTION, TEXTURE0..7, WORLDMATRIX(0..255)).
    D3DMATRIX* Transform(D3DTRANSFORMSTATETYPE state) {
        const DWORD s = static_cast<DWORD>(state);
        if (s == D3DTS_VIEW) return &view;
        if (s == D3DTS_PROJECTION) return &projection;
        if (s >= D3DTS_TEXTURE0 && s <= D3DTS_TEXTURE7) return &texture[s - D3DTS_TEXTURE0];
        if (s >= 256 && s < 256 + kWorldMatrices) return &world[s - 256];
        return nullptr;
    }

    static D3DMATRIX Identity() {
        D3DMATRIX m{};
        m._11 = m._22 = m._33 = m._44 = 1.0f;
        return m;
    }

    // The light LightEnable creates at an index SetLight never set (seed
    // L4400-L4413): white directional light travelling along +z.
    static D3DLIGHT9 DefaultLight() {
        D3DLIGHT9 light{};
        light.Type = D3DLIGHT_DIRECTIONAL;
        light.Diffuse = {1.0f, 1.0f, 1.0f, 0.0f};
        light.Direction = {0.0f, 0.0f, 1.0f};
        return light;
    }

    // The material after CreateDevice (seed L4998-L5005): white diffuse
    // (alpha 0), everything else 0.
    static D3DMATERIAL9 DefaultMaterial() {
        D3DMATERIAL9 material{};
        material.Diffuse = {1.0f, 1.0f, 1.0f, 0.0f};
        return material;
    }

    // What CreateDevice and Reset leave: identity matrices, the default
    // material, no lights, zero clip planes and clip status, no stream or
    // index buffer bound, every stream frequency 1.
    void Reset() {
        const D3DMATRIX identity = Identity();
        world.fill(identity);
        view = identity;
        projection = identity;
        texture.fill(identity);
        material = DefaultMaterial();
        lights.clear();
        for (auto& plane : clipPlanes) plane = {0.0f, 0.0f, 0.0f, 0.0f};
        clipStatus = D3DCLIPSTATUS9{};
        for (StreamBinding& stream : streams) {
            stream.buffer.Reset();
            stream.offset = 0;
            stream.stride = 0;
            stream.frequency = 1;
        }
        indices.Reset();
    }
};

}  // namespace soft9
