// The draw the shader fuzzers (shader_bytecode, d3dx_assemble_shader) give
// an accepted shader: a two-triangle list from a vertex buffer with
// position, normal, colour and two texture coordinates, constants read from
// the input, and a texture on samplers 0-3 and vertex sampler 0. The
// shaders are unbound again afterwards.
#pragma once

#include "fuzz_device.h"

#include <algorithm>

namespace fuzz {

struct ShaderDrawVertex {
    float position[3];
    float normal[3];
    D3DCOLOR color;
    float uv0[2];
    float uv1[4];
};

inline const D3DVERTEXELEMENT9 kShaderDrawElements[] = {
    {0, 0, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_POSITION, 0},
    {0, 12, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_NORMAL, 0},
    {0, 24, D3DDECLTYPE_D3DCOLOR, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_COLOR, 0},
    {0, 28, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_TEXCOORD, 0},
    {0, 36, D3DDECLTYPE_FLOAT4, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_TEXCOORD, 1},
    D3DDECL_END()};

inline void DrawWithShaders(IDirect3DDevice9* device, IDirect3DVertexShader9* vs, IDirect3DPixelShader9* ps,
                            InputReader& in) {
    static IDirect3DVertexBuffer9* buffer = nullptr;
    static IDirect3DVertexDeclaration9* declaration = nullptr;
    static IDirect3DTexture9* texture = nullptr;
    if (!buffer) {
        const ShaderDrawVertex vertices[6] = {
            {{-1, -1, 0.5f}, {0, 0, 1}, 0xffff0000, {0, 0}, {0, 0, 0, 1}},
            {{-1, 1, 0.5f}, {0, 0, 1}, 0xff00ff00, {0, 1}, {0, 1, 0, 1}},
            {{1, -1, 0.5f}, {0, 0, 1}, 0xff0000ff, {1, 0}, {1, 0, 0, 1}},
            {{1, -1, 0.5f}, {0, 0, 1}, 0xff0000ff, {1, 0}, {1, 0, 0, 1}},
            {{-1, 1, 0.5f}, {0, 0, 1}, 0xff00ff00, {0, 1}, {0, 1, 0, 1}},
            {{1, 1, 0.5f}, {0, 0, 1}, 0xffffffff, {1, 1}, {1, 1, 1, 1}},
        };
        if (FAILED(device->CreateVertexBuffer(sizeof vertices, 0, 0, D3DPOOL_MANAGED, &buffer, nullptr))) return;
        void* data = nullptr;
        if (SUCCEEDED(buffer->Lock(0, 0, &data, 0))) {
            std::memcpy(data, vertices, sizeof vertices);
            buffer->Unlock();
        }
        device->CreateVertexDeclaration(kShaderDrawElements, &declaration);
        texture = MakeCheckerTexture(device);
    }
    // Constants from the rest of the input (the shader's own defs win).
    float constants[8 * 4];
    for (float& c : constants) c = in.Float();
    int integers[4 * 4];
    for (int& i : integers) i = int(in.U32() % 256) - 128;
    BOOL booleans[4];
    for (BOOL& b : booleans) b = in.Byte() & 1;
    device->SetVertexShaderConstantF(0, constants, 8);
    device->SetPixelShaderConstantF(0, constants, 8);
    device->SetVertexShaderConstantI(0, integers, 4);
    device->SetPixelShaderConstantI(0, integers, 4);
    device->SetVertexShaderConstantB(0, booleans, 4);
    device->SetPixelShaderConstantB(0, booleans, 4);
    for (DWORD stage = 0; stage < 4; ++stage) device->SetTexture(stage, texture);
    device->SetTexture(D3DVERTEXTEXTURESAMPLER0, texture);
    device->SetVertexDeclaration(declaration);
    device->SetStreamSource(0, buffer, 0, sizeof(ShaderDrawVertex));
    device->SetVertexShader(vs);
    device->SetPixelShader(ps);
    device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE);
    if (SUCCEEDED(device->BeginScene())) {
        device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 2);
        device->EndScene();
    }
    device->SetVertexShader(nullptr);
    device->SetPixelShader(nullptr);
}

}  // namespace fuzz
