// libFuzzer target: state sequences. The input is decoded as a sequence of
// device calls (one opcode byte, then the call's arguments from the
// following bytes): Set*State, SetTexture, SetTransform/MultiplyTransform,
// viewport, scissor, clip planes, material, lights, palettes, FVF and
// declarations, streams and indices, shaders and their constants, render
// targets and depth buffers, Begin/EndScene, Clear, the Draw* calls and
// state blocks (BeginStateBlock/EndStateBlock, CreateStateBlock, Capture,
// Apply), with arguments mostly plausible and sometimes anything (invalid
// enums, indices, counts, pointers the API allows to be NULL). No Reset.
//
// After the sequence the device is brought back (EndScene, an open state
// block recording ended, render target 0 and the depth buffer rebound, the
// state block of every default state captured at start applied, N-patches
// off) and must still render a known triangle correctly: cleared black, a
// red pre-transformed triangle over the upper left half of the 16x16 back
// buffer, read back with GetRenderTargetData. A wrong pixel aborts (a
// finding, like a crash or an out-of-bounds access).
#include "fuzz_device.h"

#include <d3dx9shader.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <type_traits>
#include <vector>

namespace {

constexpr UINT kBufferBytes = 256;
constexpr size_t kStateBlockSlots = 4;

// Large enough for any count soft9 may accept: software vertex processing
// allows 8192 float constants, and every palette has 256 entries.
float g_floats[8192 * 4];
int g_ints[8192 * 4];
BOOL g_bools[8192];
PALETTEENTRY g_palette[256];

struct Resources {
    IDirect3DSurface9* backBuffer = nullptr;
    IDirect3DSurface9* autoDepth = nullptr;
    IDirect3DSurface9* renderTarget = nullptr;  // 16x16 A8R8G8B8
    IDirect3DSurface9* smallDepth = nullptr;    // 8x8: smaller than the targets
    IDirect3DSurface9* readBack = nullptr;      // system memory, for GetRenderTargetData
    IDirect3DTexture9* texture = nullptr;
    IDirect3DTexture9* targetTexture = nullptr;
    IDirect3DCubeTexture9* cube = nullptr;
    IDirect3DVertexBuffer9* vertices = nullptr;
    IDirect3DIndexBuffer9* indices16 = nullptr;
    IDirect3DIndexBuffer9* indices32 = nullptr;
    IDirect3DVertexDeclaration9* declarations[2] = {};
    IDirect3DVertexShader9* vertexShaders[2] = {};
    IDirect3DPixelShader9* pixelShaders[2] = {};
    IDirect3DStateBlock9* defaults = nullptr;  // D3DSBT_ALL of the fresh device
};

template <class Shader>
void Assemble(IDirect3DDevice9* device, const char* text, Shader** shader) {
    ID3DXBuffer* tokens = nullptr;
    if (FAILED(D3DXAssembleShader(text, UINT(std::strlen(text)), nullptr, nullptr, 0, &tokens, nullptr))) return;
    const auto* code = static_cast<const DWORD*>(tokens->GetBufferPointer());
    if constexpr (std::is_same_v<Shader, IDirect3DVertexShader9>) {
        device->CreateVertexShader(code, shader);
    } else {
        device->CreatePixelShader(code, shader);
    }
    tokens->Release();
}

Resources& SharedResources(IDirect3DDevice9* device) {
    static Resources r = [device] {
        Resources made;
        device->CreateStateBlock(D3DSBT_ALL, &made.defaults);
        device->GetBackBuffer(0, 0, D3DBACKBUFFER_TYPE_MONO, &made.backBuffer);
        device->GetDepthStencilSurface(&made.autoDepth);
        device->CreateRenderTarget(16, 16, D3DFMT_A8R8G8B8, D3DMULTISAMPLE_NONE, 0, FALSE, &made.renderTarget,
                                   nullptr);
        device->CreateDepthStencilSurface(8, 8, D3DFMT_D16, D3DMULTISAMPLE_NONE, 0, FALSE, &made.smallDepth, nullptr);
        device->CreateOffscreenPlainSurface(16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &made.readBack, nullptr);
        made.texture = fuzz::MakeCheckerTexture(device);
        device->CreateTexture(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &made.targetTexture,
                              nullptr);
        device->CreateCubeTexture(4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &made.cube, nullptr);
        device->CreateVertexBuffer(kBufferBytes, 0, 0, D3DPOOL_MANAGED, &made.vertices, nullptr);
        device->CreateIndexBuffer(kBufferBytes, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &made.indices16, nullptr);
        device->CreateIndexBuffer(kBufferBytes, 0, D3DFMT_INDEX32, D3DPOOL_MANAGED, &made.indices32, nullptr);
        // Buffers of small values: indices 0-15 mostly, coordinates -2..2.
        for (IDirect3DIndexBuffer9* ib : {made.indices16, made.indices32}) {
            void* data = nullptr;
            if (ib && SUCCEEDED(ib->Lock(0, 0, &data, 0))) {
                for (UINT i = 0; i < kBufferBytes; ++i) static_cast<uint8_t*>(data)[i] = uint8_t(i * 7 % 16);
                ib->Unlock();
            }
        }
        void* data = nullptr;
        if (made.vertices && SUCCEEDED(made.vertices->Lock(0, 0, &data, 0))) {
            auto* floats = static_cast<float*>(data);
            for (UINT i = 0; i < kBufferBytes / 4; ++i) floats[i] = float(int(i * 37 % 9) - 4) * 0.5f;
            made.vertices->Unlock();
        }
        const D3DVERTEXELEMENT9 positionColor[] = {
            {0, 0, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_POSITION, 0},
            {0, 12, D3DDECLTYPE_D3DCOLOR, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_COLOR, 0},
            D3DDECL_END()};
        const D3DVERTEXELEMENT9 transformedTexcoord[] = {
            {0, 0, D3DDECLTYPE_FLOAT4, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_POSITIONT, 0},
            {0, 16, D3DDECLTYPE_FLOAT2, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_TEXCOORD, 0},
            D3DDECL_END()};
        device->CreateVertexDeclaration(positionColor, &made.declarations[0]);
        device->CreateVertexDeclaration(transformedTexcoord, &made.declarations[1]);
        Assemble(device, "vs_1_1\ndcl_position v0\ndcl_color v1\nm4x4 oPos, v0, c0\nmov oD0, v1\n",
                 &made.vertexShaders[0]);
        Assemble(device,
                 "vs_3_0\ndcl_position v0\ndcl_texcoord v1\ndcl_position o0\ndcl_texcoord o1\n"
                 "mov o0, v0\nmov o1, v1\n",
                 &made.vertexShaders[1]);
        Assemble(device, "ps_2_0\ndcl t0\ndcl_2d s0\ntexld r0, t0, s0\nmul r0, r0, c0\nmov oC0, r0\n",
                 &made.pixelShaders[0]);
        Assemble(device, "ps_3_0\ndcl_texcoord v0\ndcl_2d s0\ntexld r0, v0, s0\nmov oC0, r0\n",
                 &made.pixelShaders[1]);
        return made;
    }();
    return r;
}

// Argument helpers: `wild` values come from 32 input bits, the others from
// a small range of mostly legal values. Every call reads its arguments
// into locals first (C++ leaves the order of argument evaluation open, and
// gcc's replay must decode an input as clang's libFuzzer build does).
UINT Small(fuzz::InputReader& in, UINT range) { return in.Byte() % 8 == 0 ? in.U32() : in.Byte() % range; }
float SmallFloat(fuzz::InputReader& in) {
    return in.Byte() % 8 == 0 ? in.Float() : float(int(in.Byte()) - 128) / 32.0f;
}
void ReadMatrix(fuzz::InputReader& in, D3DMATRIX* m) {
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) m->m[i][j] = (i == j ? 1.0f : 0.0f) + (in.Byte() % 4 == 0 ? SmallFloat(in) : 0);
    }
}
RECT ReadRect(fuzz::InputReader& in) {
    RECT rect;
    // Unsigned arithmetic: a wild value near 2^31 must not overflow here.
    rect.left = LONG(Small(in, 20) - 2u);
    rect.top = LONG(Small(in, 20) - 2u);
    rect.right = LONG(Small(in, 20));
    rect.bottom = LONG(Small(in, 20));
    return rect;
}
template <class T>
T* Pick(fuzz::InputReader& in, T* const* choices, size_t count) {
    const uint8_t which = in.Byte();
    return which % (count + 1) == count ? nullptr : choices[which % (count + 1)];
}

D3DTRANSFORMSTATETYPE TransformType(fuzz::InputReader& in) {
    switch (in.Byte() % 5) {
    case 0: return D3DTS_VIEW;
    case 1: return D3DTS_PROJECTION;
    case 2: return D3DTRANSFORMSTATETYPE(D3DTS_TEXTURE0 + in.Byte() % 8);
    case 3: return D3DTRANSFORMSTATETYPE(256 + in.Byte() % 4);  // D3DTS_WORLDMATRIX(0-3)
    default: return D3DTRANSFORMSTATETYPE(in.U32());
    }
}
DWORD Sampler(fuzz::InputReader& in) {
    const uint8_t which = in.Byte();
    if (which < 160) return which % 16;
    if (which < 240) return D3DDMAPSAMPLER + which % 5;  // the displacement map and vertex samplers
    return in.U32();
}

// A vertex array for the UP draws: at most 48 vertices (16 primitives) of
// a stride of at most 64, plus what an FVF or declaration places past the
// last stride (an FVF vertex is at most 188 bytes). Each draw starts from
// the same floats (-2..2 and 1s), so that inputs do not depend on each
// other, and overwrites some of its bytes from the input.
uint8_t g_upVertices[48 * 64 + 256];

void ResetUpVertices() {
    static const auto pristine = [] {
        std::vector<float> floats(sizeof g_upVertices / sizeof(float));
        for (size_t i = 0; i < floats.size(); ++i) floats[i] = i % 4 == 3 ? 1.0f : float(int(i * 37 % 9) - 4) * 0.5f;
        return floats;
    }();
    std::memcpy(g_upVertices, pristine.data(), sizeof g_upVertices);
}

// A primitive count: small, or 32 bits of input (CapAcceptedPrimitiveCount).
UINT PrimitiveCount(fuzz::InputReader& in) { return fuzz::CapAcceptedPrimitiveCount(Small(in, 20)); }

void Draw(IDirect3DDevice9* device, fuzz::InputReader& in) {
    const D3DPRIMITIVETYPE type = D3DPRIMITIVETYPE(in.Byte() % 8);
    switch (in.Byte() % 4) {
    case 0: {
        const UINT start = Small(in, 32);
        device->DrawPrimitive(type, start, PrimitiveCount(in));
        break;
    }
    case 1: {
        const INT baseVertex = INT(Small(in, 16) - 4u);
        const UINT minIndex = Small(in, 16);
        const UINT vertices = Small(in, 32);
        const UINT start = Small(in, 64);
        device->DrawIndexedPrimitive(type, baseVertex, minIndex, vertices, start, PrimitiveCount(in));
        break;
    }
    case 2: {
        const UINT stride = Small(in, 65) % 65;
        ResetUpVertices();
        for (size_t i = 0; i < 64; ++i) {
            const size_t at = in.U16() % sizeof g_upVertices;
            g_upVertices[at] = in.Byte();
        }
        device->DrawPrimitiveUP(type, Small(in, 17) % 17, g_upVertices, stride);
        break;
    }
    default: {
        uint16_t indices[48];
        for (uint16_t& index : indices) index = in.Byte() % 16;
        const UINT stride = Small(in, 65) % 65;
        ResetUpVertices();
        device->DrawIndexedPrimitiveUP(type, 0, 16, Small(in, 17) % 17, indices, D3DFMT_INDEX16, g_upVertices,
                                       stride);
        break;
    }
    }
}

void StateBlockCall(IDirect3DDevice9* device, fuzz::InputReader& in, IDirect3DStateBlock9** slots) {
    IDirect3DStateBlock9*& slot = slots[in.Byte() % kStateBlockSlots];
    switch (in.Byte() % 6) {
    case 0: device->BeginStateBlock(); break;
    case 1: {
        IDirect3DStateBlock9* recorded = nullptr;
        if (SUCCEEDED(device->EndStateBlock(&recorded)) && recorded) {
            if (slot) slot->Release();
            slot = recorded;
        }
        break;
    }
    case 2: {
        IDirect3DStateBlock9* created = nullptr;
        const D3DSTATEBLOCKTYPE type = D3DSTATEBLOCKTYPE(in.Byte() % 8 == 0 ? in.U32() : in.Byte() % 4);
        if (SUCCEEDED(device->CreateStateBlock(type, &created)) && created) {
            if (slot) slot->Release();
            slot = created;
        }
        break;
    }
    case 3:
        if (slot) slot->Capture();
        break;
    case 4:
        if (slot) slot->Apply();
        break;
    default:
        if (slot) slot->Release();
        slot = nullptr;
        break;
    }
}

void ShaderCall(IDirect3DDevice9* device, Resources& r, fuzz::InputReader& in) {
    const UINT start = Small(in, 260);
    const UINT count = Small(in, 8);
    for (UINT i = 0; i < 8; ++i) g_floats[i] = SmallFloat(in);
    switch (in.Byte() % 8) {
    case 0: device->SetVertexShader(Pick(in, r.vertexShaders, 2)); break;
    case 1: device->SetPixelShader(Pick(in, r.pixelShaders, 2)); break;
    case 2: device->SetVertexShaderConstantF(start, in.Byte() % 16 ? g_floats : nullptr, count); break;
    case 3: device->SetPixelShaderConstantF(start, in.Byte() % 16 ? g_floats : nullptr, count); break;
    case 4: device->SetVertexShaderConstantI(start % 20, g_ints, count); break;
    case 5: device->SetPixelShaderConstantI(start % 20, g_ints, count); break;
    case 6: device->SetVertexShaderConstantB(start, g_bools, count); break;
    default: device->SetPixelShaderConstantB(start % 20, g_bools, count); break;
    }
}

void TargetCall(IDirect3DDevice9* device, Resources& r, fuzz::InputReader& in) {
    IDirect3DSurface9* targetLevel = nullptr;
    if (r.targetTexture) r.targetTexture->GetSurfaceLevel(0, &targetLevel);
    IDirect3DSurface9* const surfaces[] = {r.backBuffer, r.renderTarget, targetLevel, r.autoDepth, r.smallDepth};
    IDirect3DSurface9* surface = Pick(in, surfaces, 5);
    if (in.Byte() & 1) {
        device->SetRenderTarget(in.Byte() % 8 == 0 ? in.U32() : in.Byte() % 5, surface);
    } else {
        device->SetDepthStencilSurface(surface);
    }
    if (targetLevel) targetLevel->Release();
}

void Clear(IDirect3DDevice9* device, fuzz::InputReader& in) {
    RECT rects[3];
    D3DRECT d3dRects[3];
    for (int i = 0; i < 3; ++i) {
        rects[i] = ReadRect(in);
        d3dRects[i] = {rects[i].left, rects[i].top, rects[i].right, rects[i].bottom};
    }
    const DWORD count = in.Byte() % 4;  // more rects than given would be the application's error
    const DWORD flags = in.Byte() % 8 == 0 ? in.U32() : in.Byte() % 8;
    const D3DRECT* given = in.Byte() % 4 ? d3dRects : nullptr;
    const D3DCOLOR color = in.U32();
    const float z = SmallFloat(in);
    device->Clear(count, given, flags, color, z, in.U32());
}

void Call(IDirect3DDevice9* device, Resources& r, fuzz::InputReader& in, IDirect3DStateBlock9** slots) {
    switch (in.Byte() % 24) {
    case 0: {
        const DWORD state = in.Byte() % 8 == 0 ? in.U32() : in.Byte();
        const DWORD value = in.Byte() % 4 == 0 ? in.U32() : in.Byte() % 16;
        device->SetRenderState(D3DRENDERSTATETYPE(state), value);
        break;
    }
    case 1: {
        const DWORD sampler = Sampler(in);
        const DWORD type = in.Byte() % 8 == 0 ? in.U32() : in.Byte() % 15;
        device->SetSamplerState(sampler, D3DSAMPLERSTATETYPE(type), in.Byte() % 4 == 0 ? in.U32() : in.Byte() % 12);
        break;
    }
    case 2: {
        const DWORD stage = Small(in, 9);
        const DWORD type = in.Byte() % 8 == 0 ? in.U32() : in.Byte() % 34;
        device->SetTextureStageState(stage, D3DTEXTURESTAGESTATETYPE(type),
                                     in.Byte() % 4 == 0 ? in.U32() : in.Byte() % 40);
        break;
    }
    case 3: {
        IDirect3DBaseTexture9* const textures[] = {r.texture, r.targetTexture, r.cube};
        device->SetTexture(Sampler(in), Pick(in, textures, 3));
        break;
    }
    case 4: {
        D3DMATRIX m;
        ReadMatrix(in, &m);
        const D3DTRANSFORMSTATETYPE type = TransformType(in);
        if (in.Byte() & 1) {
            device->SetTransform(type, in.Byte() % 16 ? &m : nullptr);
        } else {
            device->MultiplyTransform(type, &m);
        }
        break;
    }
    case 5: {
        D3DVIEWPORT9 vp = {Small(in, 20), Small(in, 20), Small(in, 20), Small(in, 20), SmallFloat(in),
                           SmallFloat(in)};
        device->SetViewport(in.Byte() % 16 ? &vp : nullptr);
        break;
    }
    case 6: {
        const RECT rect = ReadRect(in);
        device->SetScissorRect(in.Byte() % 16 ? &rect : nullptr);
        break;
    }
    case 7: {
        const float plane[4] = {SmallFloat(in), SmallFloat(in), SmallFloat(in), SmallFloat(in)};
        const DWORD index = Small(in, 8);
        device->SetClipPlane(index, in.Byte() % 16 ? plane : nullptr);
        break;
    }
    case 8: {
        D3DMATERIAL9 material;
        float* f = &material.Diffuse.r;
        for (size_t i = 0; i < sizeof material / sizeof(float); ++i) f[i] = SmallFloat(in);
        device->SetMaterial(in.Byte() % 16 ? &material : nullptr);
        break;
    }
    case 9: {
        D3DLIGHT9 light;
        std::memset(&light, 0, sizeof light);
        light.Type = D3DLIGHTTYPE(Small(in, 4));
        float* f = &light.Diffuse.r;
        for (size_t i = 0; i < (sizeof light - sizeof light.Type) / sizeof(float); ++i) f[i] = SmallFloat(in);
        const DWORD index = Small(in, 10);
        if (in.Byte() & 1) {
            device->SetLight(index, in.Byte() % 16 ? &light : nullptr);
        } else {
            device->LightEnable(index, in.Byte() & 1);
        }
        break;
    }
    case 10:
        for (PALETTEENTRY& e : g_palette) e = {in.Byte(), in.Byte(), in.Byte(), in.Byte()};
        if (in.Byte() & 1) {
            const UINT palette = Small(in, 4);
            device->SetPaletteEntries(palette, in.Byte() % 16 ? g_palette : nullptr);
        } else {
            device->SetCurrentTexturePalette(Small(in, 4));
        }
        break;
    case 11:
        if (in.Byte() & 1) {
            DWORD fvf = 0;
            if (in.Byte() % 4 == 0) {
                fvf = in.U32();
            } else {
                fvf = in.Byte() << 1 & 0x1fe;  // position kind, normal, point size, colours
                fvf |= (in.Byte() % 9) << 8;   // 0-8 texture coordinate sets
            }
            device->SetFVF(fvf);
        } else {
            device->SetVertexDeclaration(Pick(in, r.declarations, 2));
        }
        break;
    case 12: {
        const UINT stream = Small(in, 17);
        switch (in.Byte() % 3) {
        case 0: {
            IDirect3DVertexBuffer9* buffer = in.Byte() & 1 ? r.vertices : nullptr;
            const UINT offset = Small(in, 64);
            device->SetStreamSource(stream, buffer, offset, Small(in, 40));
            break;
        }
        case 1: {
            const UINT divider = Small(in, 4);
            const UINT flag = in.Byte() % 3 == 0 ? D3DSTREAMSOURCE_INDEXEDDATA
                                                 : (in.Byte() % 3 == 0 ? D3DSTREAMSOURCE_INSTANCEDATA : 0);
            // At most 15 instances (vertex_declaration_draw_fuzzer.cpp says why).
            const UINT frequency = flag | divider;
            const bool indexed = (frequency & D3DSTREAMSOURCE_INDEXEDDATA) != 0;
            device->SetStreamSourceFreq(stream, indexed ? frequency & 0xC000000F : frequency);
            break;
        }
        default: {
            IDirect3DIndexBuffer9* const buffers[] = {r.indices16, r.indices32};
            device->SetIndices(Pick(in, buffers, 2));
            break;
        }
        }
        break;
    }
    case 13:
    case 14: ShaderCall(device, r, in); break;
    case 15: TargetCall(device, r, in); break;
    case 16: device->BeginScene(); break;
    case 17: device->EndScene(); break;
    case 18: Clear(device, in); break;
    case 19:
    case 20: Draw(device, in); break;
    case 21:
    case 22: StateBlockCall(device, in, slots); break;
    default:
        switch (in.Byte() % 4) {
        case 0: device->SetNPatchMode(SmallFloat(in)); break;
        case 1: device->SetSoftwareVertexProcessing(in.Byte() & 1); break;
        case 2: {
            D3DCLIPSTATUS9 status = {in.U32(), in.U32()};
            device->SetClipStatus(in.Byte() % 16 ? &status : nullptr);
            break;
        }
        default: {
            const RECT rect = ReadRect(in);
            const RECT* given = in.Byte() & 1 ? &rect : nullptr;
            device->ColorFill(r.renderTarget, given, in.U32());
            break;
        }
        }
        break;
    }
}

struct TransformedVertex {
    float x, y, z, rhw;
    D3DCOLOR color;
};

// The known triangle: the pixel at (x, y) of the 16x16 target is red where
// x, y >= 1 and x + y < 14 (well inside the triangle (0,0), (16,0),
// (0,16)), black (the clear colour) where x + y > 18, and is not checked
// along the edges, where the fill rule decides.
void CheckKnownTriangle(IDirect3DDevice9* device, Resources& r) {
    device->SetRenderTarget(0, r.backBuffer);
    for (DWORD i = 1; i < 4; ++i) device->SetRenderTarget(i, nullptr);
    device->SetDepthStencilSurface(r.autoDepth);
    r.defaults->Apply();
    device->SetNPatchMode(0);
    device->SetSoftwareVertexProcessing(TRUE);
    // Stage 0 passes the vertex colour (its default, MODULATE of an unbound
    // texture, is left out of the check on purpose).
    device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1);
    device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_DIFFUSE);
    device->SetTextureStageState(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    device->SetTextureStageState(0, D3DTSS_ALPHAARG1, D3DTA_DIFFUSE);
    device->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE);
    const TransformedVertex triangle[3] = {
        {0, 0, 0.5f, 1, 0xffff0000}, {16, 0, 0.5f, 1, 0xffff0000}, {0, 16, 0.5f, 1, 0xffff0000}};
    bool drawn = SUCCEEDED(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER | D3DCLEAR_STENCIL,
                                         0xff000000, 1.0f, 0)) &&
                 SUCCEEDED(device->BeginScene());
    drawn = drawn && SUCCEEDED(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, sizeof triangle[0]));
    drawn = SUCCEEDED(device->EndScene()) && drawn;
    drawn = drawn && SUCCEEDED(device->GetRenderTargetData(r.backBuffer, r.readBack));
    D3DLOCKED_RECT locked;
    if (!drawn || FAILED(r.readBack->LockRect(&locked, nullptr, D3DLOCK_READONLY))) {
        std::fprintf(stderr, "state_sequence: the known triangle could not be drawn and read back\n");
        std::abort();
    }
    for (int y = 0; y < 16; ++y) {
        const auto* bytes = static_cast<const uint8_t*>(locked.pBits) + y * locked.Pitch;
        const auto* row = reinterpret_cast<const uint32_t*>(bytes);
        for (int x = 0; x < 16; ++x) {
            const bool inside = x >= 1 && y >= 1 && x + y < 14, outside = x + y > 18;
            if ((inside && row[x] != 0xffff0000u) || (outside && row[x] != 0xff000000u)) {
                std::fprintf(stderr, "state_sequence: pixel (%d, %d) of the known triangle is %08x\n", x, y,
                             unsigned(row[x]));
                std::abort();
            }
        }
    }
    r.readBack->UnlockRect();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    IDirect3DDevice9* device = fuzz::SharedDevice();
    if (!device || size > 4096) return 0;
    Resources& r = SharedResources(device);
    if (!r.defaults || !r.readBack) return 0;
    fuzz::InputReader in(data, size);
    IDirect3DStateBlock9* slots[kStateBlockSlots] = {};
    for (unsigned calls = 0; in.Remaining() > 0 && calls < 256; ++calls) Call(device, r, in, slots);

    device->EndScene();
    IDirect3DStateBlock9* recording = nullptr;
    if (SUCCEEDED(device->EndStateBlock(&recording)) && recording) recording->Release();
    for (IDirect3DStateBlock9* slot : slots) {
        if (slot) slot->Release();
    }
    CheckKnownTriangle(device, r);
    // Unbind what the sequence bound, so no input keeps another's objects.
    r.defaults->Apply();
    return 0;
}
