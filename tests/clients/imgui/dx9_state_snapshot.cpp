#include "dx9_state_snapshot.h"

#include <cstring>

namespace imgui_client {
namespace {

#define NAMED(value) {#value, value}

// The render, texture stage and sampler states ImGui_ImplDX9_SetupRenderState sets.
const std::pair<const char*, D3DRENDERSTATETYPE> kRenderStates[] = {
    NAMED(D3DRS_FILLMODE), NAMED(D3DRS_SHADEMODE), NAMED(D3DRS_ZWRITEENABLE), NAMED(D3DRS_ALPHATESTENABLE),
    NAMED(D3DRS_CULLMODE), NAMED(D3DRS_ZENABLE), NAMED(D3DRS_ALPHABLENDENABLE), NAMED(D3DRS_BLENDOP),
    NAMED(D3DRS_SRCBLEND), NAMED(D3DRS_DESTBLEND), NAMED(D3DRS_SEPARATEALPHABLENDENABLE),
    NAMED(D3DRS_SRCBLENDALPHA), NAMED(D3DRS_DESTBLENDALPHA), NAMED(D3DRS_SCISSORTESTENABLE),
    NAMED(D3DRS_FOGENABLE), NAMED(D3DRS_RANGEFOGENABLE), NAMED(D3DRS_SPECULARENABLE), NAMED(D3DRS_STENCILENABLE),
    NAMED(D3DRS_CLIPPING), NAMED(D3DRS_LIGHTING),
};
const std::pair<const char*, D3DTEXTURESTAGESTATETYPE> kStageStates[] = {
    NAMED(D3DTSS_COLOROP), NAMED(D3DTSS_COLORARG1), NAMED(D3DTSS_COLORARG2),
    NAMED(D3DTSS_ALPHAOP), NAMED(D3DTSS_ALPHAARG1), NAMED(D3DTSS_ALPHAARG2),
};
const std::pair<const char*, D3DSAMPLERSTATETYPE> kSamplerStates[] = {
    NAMED(D3DSAMP_MINFILTER), NAMED(D3DSAMP_MAGFILTER),
};
const std::pair<const char*, D3DTRANSFORMSTATETYPE> kTransforms[] = {
    NAMED(D3DTS_WORLD), NAMED(D3DTS_VIEW), NAMED(D3DTS_PROJECTION),
};

#undef NAMED

// An object's identity; releases the reference the Get call added.
uint64_t Identity(IUnknown* object) {
    if (object) object->Release();
    return uint64_t(reinterpret_cast<uintptr_t>(object));
}

uint64_t Hash(const void* data, size_t size) {
    uint64_t hash = 14695981039346656037ull;  // FNV-1a
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
    return hash;
}

}  // namespace

DeviceStateSnapshot TakeDeviceStateSnapshot(IDirect3DDevice9* device) {
    DeviceStateSnapshot snapshot;
    auto add = [&](std::string what, uint64_t value) { snapshot.values.emplace_back(std::move(what), value); };
    for (const auto& [name, state] : kRenderStates) {
        DWORD value = 0;
        device->GetRenderState(state, &value);
        add(name, value);
    }
    for (DWORD stage = 0; stage < 2; ++stage) {
        for (const auto& [name, state] : kStageStates) {
            DWORD value = 0;
            device->GetTextureStageState(stage, state, &value);
            add("stage " + std::to_string(stage) + " " + name, value);
        }
    }
    for (const auto& [name, state] : kSamplerStates) {
        DWORD value = 0;
        device->GetSamplerState(0, state, &value);
        add(std::string("sampler 0 ") + name, value);
    }
    for (const auto& [name, state] : kTransforms) {
        D3DMATRIX matrix;
        std::memset(&matrix, 0, sizeof(matrix));
        device->GetTransform(state, &matrix);
        add(name, Hash(&matrix, sizeof(matrix)));
    }
    IDirect3DBaseTexture9* texture = nullptr;
    device->GetTexture(0, &texture);
    add("texture 0", Identity(texture));
    IDirect3DVertexBuffer9* stream = nullptr;
    UINT offset = 0, stride = 0;
    device->GetStreamSource(0, &stream, &offset, &stride);
    add("stream 0", Identity(stream));
    add("stream 0 offset", offset);
    add("stream 0 stride", stride);
    IDirect3DIndexBuffer9* indices = nullptr;
    device->GetIndices(&indices);
    add("index buffer", Identity(indices));
    DWORD fvf = 0;
    device->GetFVF(&fvf);
    add("FVF", fvf);
    IDirect3DVertexShader9* vertexShader = nullptr;
    device->GetVertexShader(&vertexShader);
    add("vertex shader", Identity(vertexShader));
    IDirect3DPixelShader9* pixelShader = nullptr;
    device->GetPixelShader(&pixelShader);
    add("pixel shader", Identity(pixelShader));
    D3DVIEWPORT9 viewport;
    std::memset(&viewport, 0, sizeof(viewport));
    device->GetViewport(&viewport);
    add("viewport", Hash(&viewport, sizeof(viewport)));
    RECT scissor = {0, 0, 0, 0};
    device->GetScissorRect(&scissor);
    add("scissor rectangle", Hash(&scissor, sizeof(scissor)));
    return snapshot;
}

std::string FirstDifference(const DeviceStateSnapshot& before, const DeviceStateSnapshot& after) {
    if (before.values.size() != after.values.size()) return "the snapshots differ in size";
    for (size_t i = 0; i < before.values.size(); ++i) {
        if (before.values[i].second == after.values[i].second) continue;
        return before.values[i].first + ": " + std::to_string(before.values[i].second) + " before, " +
               std::to_string(after.values[i].second) + " after";
    }
    return "";
}

}  // namespace imgui_client
