// API misuse table (issue 10, point 1): vertex input, draws, shaders and
// their constants, vertex declarations, patches and queries. Each row calls
// one method with one invalid argument; after each group the device still
// clears and draws and the objects still work (misuse_table.h). The rules:
// docs/robustness.md, "API misuse table".
#include "misuse_table.h"

#include <climits>

namespace {

using namespace misuse;

constexpr const char* kInvalid = "MS reference: D3DERR_INVALIDCALL if a parameter is invalid";
constexpr const char* kDraw = "MS reference DrawPrimitive*: D3DERR_INVALIDCALL for invalid parameters or state";

// Binds the context's vertex buffer (3 vertices, XYZRHW|DIFFUSE) and index
// buffer, so that a row's one invalid argument is the only thing wrong.
void BindStreams(Objects& o) {
    EXPECT_EQ(o.device->SetFVF(kScreenFvf), D3D_OK);
    EXPECT_EQ(o.device->SetStreamSource(0, o.vertices.get(), 0, sizeof(ScreenVertex)), D3D_OK);
    EXPECT_EQ(o.device->SetIndices(o.indices.get()), D3D_OK);
}

const ScreenVertex kTriangle[3] = {{0, 0, 0.5f, 1, 0xFF00FF00}, {8, 0, 0.5f, 1, 0xFF00FF00}, {0, 8, 0.5f, 1, 0xFF00FF00}};
const WORD kIndices[3] = {0, 1, 2};

std::vector<Row> VertexInputRows() {
    const char* d = "IDirect3DDevice9";
    return {
        {d, "SetStreamSource", "StreamNumber 16 (MaxStreams is 16)", D3DERR_INVALIDCALL,
         "MS reference SetStreamSource: StreamNumber below MaxStreams",
         [](Objects& o) { return o.device->SetStreamSource(16, o.vertices.get(), 0, sizeof(ScreenVertex)); }},
        {d, "SetStreamSource", "Stride 512 (MaxStreamStride is 508)", D3DERR_INVALIDCALL,
         "MS reference D3DCAPS9 MaxStreamStride: the largest stride SetStreamSource takes; Wine: D3D_OK",
         [](Objects& o) { return o.device->SetStreamSource(0, o.vertices.get(), 0, 512); }},
        {d, "GetStreamSource", "StreamNumber 16", D3DERR_INVALIDCALL, "as SetStreamSource",
         [](Objects& o) {
             IDirect3DVertexBuffer9* vb = nullptr;
             UINT offset, stride;
             return o.device->GetStreamSource(16, &vb, &offset, &stride);
         }},
        {d, "GetStreamSource", "NULL ppStreamData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             UINT offset, stride;
             return o.device->GetStreamSource(0, nullptr, &offset, &stride);
         }},
        {d, "GetStreamSource", "NULL pStride", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             IDirect3DVertexBuffer9* vb = nullptr;
             UINT offset;
             return o.device->GetStreamSource(0, &vb, &offset, nullptr);
         }},
        {d, "SetStreamSourceFreq", "StreamNumber 16", D3DERR_INVALIDCALL, "MS reference SetStreamSourceFreq",
         [](Objects& o) { return o.device->SetStreamSourceFreq(16, 1); }},
        {d, "SetStreamSourceFreq", "INDEXEDDATA | INSTANCEDATA together", D3DERR_INVALIDCALL,
         "MS reference Efficiently Drawing Multiple Instances: a stream is indexed or instance data, not both",
         [](Objects& o) {
             return o.device->SetStreamSourceFreq(1, D3DSTREAMSOURCE_INDEXEDDATA | D3DSTREAMSOURCE_INSTANCEDATA | 1);
         }},
        {d, "SetStreamSourceFreq", "INSTANCEDATA on stream 0", D3DERR_INVALIDCALL,
         "MS reference Efficiently Drawing Multiple Instances: stream 0 holds the indexed geometry",
         [](Objects& o) { return o.device->SetStreamSourceFreq(0, D3DSTREAMSOURCE_INSTANCEDATA | 1); }},
        {d, "GetStreamSourceFreq", "NULL pSetting", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetStreamSourceFreq(0, nullptr); }},
        {d, "GetStreamSourceFreq", "StreamNumber 16", D3DERR_INVALIDCALL, "as SetStreamSourceFreq",
         [](Objects& o) {
             UINT setting;
             return o.device->GetStreamSourceFreq(16, &setting);
         }},
        {d, "GetIndices", "NULL ppIndexData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetIndices(nullptr); }},
        {d, "SetFVF", "0xFFFFFFFF (undefined bits)", D3DERR_INVALIDCALL,
         "MS reference D3DFVF: the defined flags only; SetFVF: D3DERR_INVALIDCALL",
         [](Objects& o) { return o.device->SetFVF(0xFFFFFFFF); }},
        {d, "SetFVF", "XYZ with a texture coordinate count of 15 (at most 8)", D3DERR_INVALIDCALL,
         "MS reference D3DFVF: D3DFVF_TEX0 to D3DFVF_TEX8",
         [](Objects& o) { return o.device->SetFVF(D3DFVF_XYZ | (15u << D3DFVF_TEXCOUNT_SHIFT)); }},
        {d, "SetFVF", "position bits 0x00E with XYZW's 0x4000 (no such position)", D3DERR_INVALIDCALL,
         "MS reference D3DFVF: D3DFVF_XYZW is 0x4002",
         [](Objects& o) { return o.device->SetFVF(0x400E); }},
        {d, "GetFVF", "NULL pFVF", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetFVF(nullptr); }},
        {d, "GetVertexDeclaration", "NULL ppDecl", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetVertexDeclaration(nullptr); }},
        {d, "CreateVertexDeclaration", "NULL pVertexElements", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             IDirect3DVertexDeclaration9* decl = nullptr;
             return o.device->CreateVertexDeclaration(nullptr, &decl);
         }},
        {d, "CreateVertexDeclaration", "NULL ppDecl", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             const D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, D3DDECL_END()};
             return o.device->CreateVertexDeclaration(e, nullptr);
         }},
        {d, "CreateVertexDeclaration", "Type 17 (past D3DDECLTYPE_FLOAT16_4)", D3DERR_INVALIDCALL,
         "MS reference D3DDECLTYPE: 0 to 16 (D3DDECLTYPE_UNUSED only ends the list)",
         [](Objects& o) {
             const D3DVERTEXELEMENT9 e[] = {{0, 0, 17, 0, D3DDECLUSAGE_POSITION, 0}, D3DDECL_END()};
             IDirect3DVertexDeclaration9* decl = nullptr;
             return o.device->CreateVertexDeclaration(e, &decl);
         }},
        {d, "CreateVertexDeclaration", "the same usage and index twice", D3DERR_INVALIDCALL,
         "MS reference D3DVERTEXELEMENT9 / spec vertex declaration rules: each (usage, index) once",
         [](Objects& o) {
             const D3DVERTEXELEMENT9 e[] = {{0, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                            {0, 12, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0},
                                            D3DDECL_END()};
             IDirect3DVertexDeclaration9* decl = nullptr;
             return o.device->CreateVertexDeclaration(e, &decl);
         }},
        {d, "CreateVertexDeclaration", "Stream 16", D3DERR_INVALIDCALL, "MS reference D3DVERTEXELEMENT9: Stream below MaxStreams",
         [](Objects& o) {
             const D3DVERTEXELEMENT9 e[] = {{16, 0, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, D3DDECL_END()};
             IDirect3DVertexDeclaration9* decl = nullptr;
             return o.device->CreateVertexDeclaration(e, &decl);
         }},
        {d, "CreateVertexDeclaration", "Offset 2 (not 4-byte aligned)", D3DERR_INVALIDCALL,
         "MS reference D3DVERTEXELEMENT9: offsets are multiples of 4",
         [](Objects& o) {
             const D3DVERTEXELEMENT9 e[] = {{0, 2, D3DDECLTYPE_FLOAT3, 0, D3DDECLUSAGE_POSITION, 0}, D3DDECL_END()};
             IDirect3DVertexDeclaration9* decl = nullptr;
             return o.device->CreateVertexDeclaration(e, &decl);
         }},
        {"IDirect3DVertexDeclaration9", "GetDevice", "NULL ppDevice", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.declaration->GetDevice(nullptr); }},
        {"IDirect3DVertexDeclaration9", "GetDeclaration", "NULL pNumElements", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             D3DVERTEXELEMENT9 e[MAXD3DDECLLENGTH + 1];
             return o.declaration->GetDeclaration(e, nullptr);
         }},
    };
}

TEST(ApiMisuseTable, VertexInput) {
    Objects o;
    RunRows(o, VertexInputRows());
}

std::vector<Row> DrawRows() {
    const char* d = "IDirect3DDevice9";
    return {
        {d, "DrawPrimitive", "PrimitiveType 0", D3DERR_INVALIDCALL, "MS reference D3DPRIMITIVETYPE: 1 to 6",
         [](Objects& o) {
             BindStreams(o);
             return o.device->DrawPrimitive(D3DPRIMITIVETYPE(0), 0, 1);
         }},
        {d, "DrawPrimitive", "PrimitiveType 7", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) {
             BindStreams(o);
             return o.device->DrawPrimitive(D3DPRIMITIVETYPE(7), 0, 1);
         }},
        {d, "DrawPrimitive", "no vertex declaration and no FVF", D3DERR_INVALIDCALL, kDraw,
         [](Objects& o) -> HRESULT {
             BindStreams(o);
             EXPECT_EQ(o.device->SetVertexDeclaration(nullptr), D3D_OK);
             const HRESULT hr = o.device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
             EXPECT_EQ(o.device->SetFVF(kScreenFvf), D3D_OK);
             return hr;
         }},
        {d, "DrawPrimitive", "StartVertex + count wraps (UINT_MAX)", D3D_OK,
         "robust access (docs/robustness.md): vertices past the stream's end read as zeros; nothing is read out "
         "of bounds",
         [](Objects& o) {
             BindStreams(o);
             return o.device->DrawPrimitive(D3DPT_TRIANGLELIST, UINT_MAX - 1, 1);
         }},
        {d, "DrawPrimitive", "PrimitiveCount UINT_MAX (vertex count overflows)", D3DERR_INVALIDCALL,
         "MS reference DrawPrimitive: PrimitiveCount at most MaxPrimitiveCount",
         [](Objects& o) {
             BindStreams(o);
             return o.device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, UINT_MAX);
         }},
        {d, "DrawPrimitive", "the bound vertex buffer locked", D3DERR_INVALIDCALL,
         "docs/api-behaviour.md Vertex pipeline: a draw reading a locked buffer",
         [](Objects& o) -> HRESULT {
             BindStreams(o);
             void* data = nullptr;
             EXPECT_EQ(o.vertices->Lock(0, 0, &data, 0), D3D_OK);
             const HRESULT hr = o.device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1);
             EXPECT_EQ(o.vertices->Unlock(), D3D_OK);
             return hr;
         }},
        {d, "DrawIndexedPrimitive", "the bound index buffer locked", D3DERR_INVALIDCALL, "as above",
         [](Objects& o) -> HRESULT {
             BindStreams(o);
             void* data = nullptr;
             EXPECT_EQ(o.indices->Lock(0, 0, &data, 0), D3D_OK);
             const HRESULT hr = o.device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 3, 0, 1);
             EXPECT_EQ(o.indices->Unlock(), D3D_OK);
             return hr;
         }},
        {d, "DrawIndexedPrimitive", "no index buffer bound", D3DERR_INVALIDCALL,
         "MS reference DrawIndexedPrimitive: needs SetIndices",
         [](Objects& o) -> HRESULT {
             BindStreams(o);
             EXPECT_EQ(o.device->SetIndices(nullptr), D3D_OK);
             return o.device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 3, 0, 1);
         }},
        {d, "DrawIndexedPrimitive", "PrimitiveType 0", D3DERR_INVALIDCALL, "MS reference D3DPRIMITIVETYPE",
         [](Objects& o) {
             BindStreams(o);
             return o.device->DrawIndexedPrimitive(D3DPRIMITIVETYPE(0), 0, 0, 3, 0, 1);
         }},
        {d, "DrawIndexedPrimitive", "D3DPT_POINTLIST: drawn", D3D_OK,
         "MS reference D3DPRIMITIVETYPE calls POINTLIST 'unsupported for indexed primitives'; soft9 draws "
         "indexed points, as the D3D9 runtime is reported to (not confirmed on Windows here; Wine: D3D_OK)",
         [](Objects& o) {
             BindStreams(o);
             return o.device->DrawIndexedPrimitive(D3DPT_POINTLIST, 0, 0, 3, 0, 1);
         }},
        {d, "DrawIndexedPrimitive", "PrimitiveCount UINT_MAX", D3DERR_INVALIDCALL,
         "MS reference DrawIndexedPrimitive: primCount at most MaxPrimitiveCount",
         [](Objects& o) {
             BindStreams(o);
             return o.device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 3, 0, UINT_MAX);
         }},
        {d, "DrawPrimitiveUP", "NULL pVertexStreamZeroData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, nullptr, sizeof(ScreenVertex)); }},
        {d, "DrawPrimitiveUP", "VertexStreamZeroStride 0: drawn, every vertex the first", D3D_OK,
         "MS reference DrawPrimitiveUP gives no rule for a stride of 0; robust access: no read past the data; "
         "Wine: D3DERR_INVALIDCALL",
         [](Objects& o) { return o.device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, kTriangle, 0); }},
        {d, "DrawPrimitiveUP", "PrimitiveType 0", D3DERR_INVALIDCALL, "MS reference D3DPRIMITIVETYPE",
         [](Objects& o) {
             return o.device->DrawPrimitiveUP(D3DPRIMITIVETYPE(0), 1, kTriangle, sizeof(ScreenVertex));
         }},
        {d, "DrawIndexedPrimitiveUP", "NULL pIndexData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, nullptr, D3DFMT_INDEX16, kTriangle,
                                                     sizeof(ScreenVertex));
         }},
        {d, "DrawIndexedPrimitiveUP", "NULL pVertexStreamZeroData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             return o.device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, kIndices, D3DFMT_INDEX16, nullptr,
                                                     sizeof(ScreenVertex));
         }},
        {d, "DrawIndexedPrimitiveUP", "IndexDataFormat D3DFMT_A8R8G8B8", D3DERR_INVALIDCALL,
         "MS reference DrawIndexedPrimitiveUP: D3DFMT_INDEX16 or D3DFMT_INDEX32",
         [](Objects& o) {
             return o.device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, kIndices, D3DFMT_A8R8G8B8,
                                                     kTriangle, sizeof(ScreenVertex));
         }},
        {d, "DrawIndexedPrimitiveUP", "VertexStreamZeroStride 0: drawn", D3D_OK, "as DrawPrimitiveUP",
         [](Objects& o) {
             return o.device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 3, 1, kIndices, D3DFMT_INDEX16, kTriangle,
                                                     0);
         }},
        {d, "ProcessVertices", "NULL pDestBuffer", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             BindStreams(o);
             return o.device->ProcessVertices(0, 0, 3, nullptr, nullptr, 0);
         }},
        {d, "ProcessVertices", "DestIndex + VertexCount past the destination", D3DERR_INVALIDCALL,
         "MS reference ProcessVertices: the destination holds the vertices written",
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.device->SetFVF(D3DFVF_XYZ), D3D_OK);
             IDirect3DVertexBuffer9* src = nullptr;
             EXPECT_EQ(o.device->CreateVertexBuffer(3 * 12, 0, D3DFVF_XYZ, D3DPOOL_SYSTEMMEM, &src, nullptr), D3D_OK);
             ComPtr<IDirect3DVertexBuffer9> source(src);
             IDirect3DVertexBuffer9* dst = nullptr;
             EXPECT_EQ(o.device->CreateVertexBuffer(3 * 16, 0, D3DFVF_XYZRHW, D3DPOOL_SYSTEMMEM, &dst, nullptr),
                       D3D_OK);
             ComPtr<IDirect3DVertexBuffer9> destination(dst);
             EXPECT_EQ(o.device->SetStreamSource(0, source.get(), 0, 12), D3D_OK);
             return o.device->ProcessVertices(0, 1, 3, destination.get(), nullptr, 0);
         }},
    };
}

TEST(ApiMisuseTable, Draws) {
    Objects o;
    RunRows(o, DrawRows());
}

std::vector<DWORD> PixelShaderTokens() {
    using namespace shader_tokens;
    ShaderTokens ps(D3DPS_VERSION(2, 0));
    ps.Op(D3DSIO_MOV, {Dst(D3DSPR_COLOROUT, 0), Src(D3DSPR_CONST, 0)});
    return ps.Build();
}

std::vector<Row> ShaderRows() {
    const char* d = "IDirect3DDevice9";
    return {
        {d, "CreateVertexShader", "NULL pFunction", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             IDirect3DVertexShader9* s = nullptr;
             return o.device->CreateVertexShader(nullptr, &s);
         }},
        {d, "CreateVertexShader", "NULL ppShader", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             const std::vector<DWORD> tokens = PixelShaderTokens();
             return o.device->CreateVertexShader(tokens.data(), nullptr);
         }},
        {d, "CreateVertexShader", "pixel shader tokens", D3DERR_INVALIDCALL,
         "MS reference CreateVertexShader: a vertex shader version token",
         [](Objects& o) {
             const std::vector<DWORD> tokens = PixelShaderTokens();
             IDirect3DVertexShader9* s = reinterpret_cast<IDirect3DVertexShader9*>(0x1);
             const HRESULT hr = o.device->CreateVertexShader(tokens.data(), &s);
             EXPECT_EQ(s, nullptr);
             return hr;
         }},
        {d, "CreateVertexShader", "version vs_4_0", D3DERR_INVALIDCALL,
         "MS reference D3DCAPS9 VertexShaderVersion: at most vs_3_0",
         [](Objects& o) {
             const DWORD tokens[] = {D3DVS_VERSION(4, 0), 0x0000FFFF};
             IDirect3DVertexShader9* s = nullptr;
             return o.device->CreateVertexShader(tokens, &s);
         }},
        {d, "CreatePixelShader", "NULL pFunction", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             IDirect3DPixelShader9* s = nullptr;
             return o.device->CreatePixelShader(nullptr, &s);
         }},
        {d, "CreatePixelShader", "an unknown opcode (0x7777)", D3DERR_INVALIDCALL,
         "MS reference Shader Binary Format: opcodes are D3DSIO_*",
         [](Objects& o) {
             const DWORD tokens[] = {D3DPS_VERSION(2, 0), 0x7777, 0x0000FFFF};
             IDirect3DPixelShader9* s = nullptr;
             return o.device->CreatePixelShader(tokens, &s);
         }},
        {d, "CreatePixelShader", "NULL ppShader", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             const std::vector<DWORD> tokens = PixelShaderTokens();
             return o.device->CreatePixelShader(tokens.data(), nullptr);
         }},
        {d, "GetVertexShader", "NULL ppShader", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetVertexShader(nullptr); }},
        {d, "GetPixelShader", "NULL ppShader", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetPixelShader(nullptr); }},
        {d, "SetVertexShaderConstantF", "StartRegister 256 (MaxVertexShaderConst is 256)", D3DERR_INVALIDCALL,
         "MS reference SetVertexShaderConstantF: registers below MaxVertexShaderConst",
         [](Objects& o) {
             const float c[4] = {};
             return o.device->SetVertexShaderConstantF(256, c, 1);
         }},
        {d, "SetVertexShaderConstantF", "StartRegister 1, count UINT_MAX (the end wraps)", D3DERR_INVALIDCALL,
         "as above",
         [](Objects& o) {
             const float c[4] = {};
             return o.device->SetVertexShaderConstantF(1, c, UINT_MAX);
         }},
        {d, "SetVertexShaderConstantF", "NULL pConstantData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetVertexShaderConstantF(0, nullptr, 1); }},
        {d, "GetVertexShaderConstantF", "StartRegister 255, count 2", D3DERR_INVALIDCALL, "as Set",
         [](Objects& o) {
             float c[8];
             return o.device->GetVertexShaderConstantF(255, c, 2);
         }},
        {d, "GetVertexShaderConstantF", "NULL pConstantData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetVertexShaderConstantF(0, nullptr, 1); }},
        {d, "SetVertexShaderConstantI", "StartRegister 16 (16 integer registers)", D3DERR_INVALIDCALL,
         "MS reference vs_2_0 registers: i0-i15",
         [](Objects& o) {
             const int c[4] = {};
             return o.device->SetVertexShaderConstantI(16, c, 1);
         }},
        {d, "SetVertexShaderConstantI", "NULL pConstantData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetVertexShaderConstantI(0, nullptr, 1); }},
        {d, "GetVertexShaderConstantI", "StartRegister 0, count UINT_MAX", D3DERR_INVALIDCALL, "as Set",
         [](Objects& o) {
             int c[4];
             return o.device->GetVertexShaderConstantI(0, c, UINT_MAX);
         }},
        {d, "SetVertexShaderConstantB", "StartRegister 16 (16 boolean registers)", D3DERR_INVALIDCALL,
         "MS reference vs_2_0 registers: b0-b15",
         [](Objects& o) {
             const BOOL b[1] = {TRUE};
             return o.device->SetVertexShaderConstantB(16, b, 1);
         }},
        {d, "GetVertexShaderConstantB", "NULL pConstantData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetVertexShaderConstantB(0, nullptr, 1); }},
        {d, "SetPixelShaderConstantF", "StartRegister 224 (ps_3_0 has c0-c223)", D3DERR_INVALIDCALL,
         "MS reference ps_3_0 registers: 224 float constants",
         [](Objects& o) {
             const float c[4] = {};
             return o.device->SetPixelShaderConstantF(224, c, 1);
         }},
        {d, "SetPixelShaderConstantF", "NULL pConstantData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->SetPixelShaderConstantF(0, nullptr, 1); }},
        {d, "GetPixelShaderConstantF", "StartRegister UINT_MAX", D3DERR_INVALIDCALL, "as Set",
         [](Objects& o) {
             float c[4];
             return o.device->GetPixelShaderConstantF(UINT_MAX, c, 1);
         }},
        {d, "SetPixelShaderConstantI", "StartRegister 16", D3DERR_INVALIDCALL, "MS reference ps_3_0 registers: i0-i15",
         [](Objects& o) {
             const int c[4] = {};
             return o.device->SetPixelShaderConstantI(16, c, 1);
         }},
        {d, "GetPixelShaderConstantI", "NULL pConstantData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.device->GetPixelShaderConstantI(0, nullptr, 1); }},
        {d, "SetPixelShaderConstantB", "StartRegister 15, count 2", D3DERR_INVALIDCALL,
         "MS reference ps_3_0 registers: b0-b15",
         [](Objects& o) {
             const BOOL b[2] = {TRUE, TRUE};
             return o.device->SetPixelShaderConstantB(15, b, 2);
         }},
        {d, "GetPixelShaderConstantB", "StartRegister 16", D3DERR_INVALIDCALL, "as Set",
         [](Objects& o) {
             BOOL b[1];
             return o.device->GetPixelShaderConstantB(16, b, 1);
         }},
        {d, "SetVertexShaderConstantF", "StartRegister 256 while recording a state block", D3DERR_INVALIDCALL,
         "as above: the range rule holds while recording",
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.device->BeginStateBlock(), D3D_OK);
             const float c[4] = {};
             const HRESULT hr = o.device->SetVertexShaderConstantF(256, c, 1);
             IDirect3DStateBlock9* sb = nullptr;
             EXPECT_EQ(o.device->EndStateBlock(&sb), D3D_OK);
             if (sb) sb->Release();
             return hr;
         }},
        {d, "SetPixelShaderConstantB", "NULL pConstantData while recording a state block", D3DERR_INVALIDCALL,
         kBadPointer,
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.device->BeginStateBlock(), D3D_OK);
             const HRESULT hr = o.device->SetPixelShaderConstantB(0, nullptr, 1);
             IDirect3DStateBlock9* sb = nullptr;
             EXPECT_EQ(o.device->EndStateBlock(&sb), D3D_OK);
             if (sb) sb->Release();
             return hr;
         }},
        {"IDirect3DVertexShader9", "GetDevice", "NULL ppDevice", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.vertexShader->GetDevice(nullptr); }},
        {"IDirect3DVertexShader9", "GetFunction", "NULL pSizeOfData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             DWORD buffer[64];
             return o.vertexShader->GetFunction(buffer, nullptr);
         }},
        {"IDirect3DVertexShader9", "GetFunction", "a buffer too small", D3DERR_INVALIDCALL,
         "MS reference GetFunction: pSizeOfData holds the buffer's size; a smaller one is refused",
         [](Objects& o) {
             DWORD buffer[1];
             UINT size = sizeof buffer;
             return o.vertexShader->GetFunction(buffer, &size);
         }},
        {"IDirect3DPixelShader9", "GetDevice", "NULL ppDevice", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.pixelShader->GetDevice(nullptr); }},
        {"IDirect3DPixelShader9", "GetFunction", "NULL pSizeOfData", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) {
             DWORD buffer[64];
             return o.pixelShader->GetFunction(buffer, nullptr);
         }},
    };
}

TEST(ApiMisuseTable, Shaders) {
    Objects o;
    RunRows(o, ShaderRows());
}

std::vector<Row> PatchAndQueryRows() {
    const char* d = "IDirect3DDevice9";
    const char* q = "IDirect3DQuery9";
    return {
        {d, "DrawRectPatch", "NULL pRectPatchInfo with a new Handle", D3DERR_INVALIDCALL,
         "MS reference DrawRectPatch: a new handle needs pRectPatchInfo (and soft9 reports no RTPATCHES caps)",
         [](Objects& o) { return o.device->DrawRectPatch(1, nullptr, nullptr); }},
        {d, "DrawTriPatch", "NULL pTriPatchInfo with a new Handle", D3DERR_INVALIDCALL, "as DrawRectPatch",
         [](Objects& o) { return o.device->DrawTriPatch(1, nullptr, nullptr); }},
        {d, "DeletePatch", "Handle 0", D3DERR_INVALIDCALL, "MS reference DeletePatch: a handle DrawRectPatch cached",
         [](Objects& o) { return o.device->DeletePatch(0); }},
        {d, "CreateQuery", "Type 100 (no such query)", D3DERR_NOTAVAILABLE,
         "MS reference CreateQuery: D3DERR_NOTAVAILABLE for an unsupported type",
         [](Objects& o) {
             IDirect3DQuery9* query = nullptr;
             return o.device->CreateQuery(D3DQUERYTYPE(100), &query);
         }},
        {q, "GetDevice", "NULL ppDevice", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) { return o.query->GetDevice(nullptr); }},
        {q, "Issue", "D3DISSUE_BEGIN on an event query", D3DERR_INVALIDCALL,
         "MS reference Queries (Direct3D 9): an event query takes D3DISSUE_END only",
         [](Objects& o) { return o.query->Issue(D3DISSUE_BEGIN); }},
        {q, "Issue", "dwIssueFlags 4 (undefined)", D3DERR_INVALIDCALL, "MS reference Issue: D3DISSUE_BEGIN or END",
         [](Objects& o) { return o.query->Issue(4); }},
        {q, "GetData", "dwSize 1 (smaller than GetDataSize)", D3DERR_INVALIDCALL,
         "MS reference GetData: dwSize is GetDataSize or 0",
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.query->Issue(D3DISSUE_END), D3D_OK);
             BYTE data[4];
             return o.query->GetData(data, 1, D3DGETDATA_FLUSH);
         }},
        {q, "GetData", "NULL pData with dwSize 4", D3DERR_INVALIDCALL, kBadPointer,
         [](Objects& o) -> HRESULT {
             EXPECT_EQ(o.query->Issue(D3DISSUE_END), D3D_OK);
             return o.query->GetData(nullptr, 4, D3DGETDATA_FLUSH);
         }},
        {q, "GetData", "dwGetDataFlags 2 (undefined)", D3DERR_INVALIDCALL,
         "MS reference GetData: 0 or D3DGETDATA_FLUSH",
         [](Objects& o) -> HRESULT {
             BOOL done;
             return o.query->GetData(&done, sizeof done, 2);
         }},
    };
}

TEST(ApiMisuseTable, PatchesAndQueries) {
    Objects o;
    RunRows(o, PatchAndQueryRows());
}

}  // namespace

namespace {

// Objects of another device: "resources ... are owned by the device that
// created them" (MS reference, Direct3D Resources); a device refuses
// another device's objects with D3DERR_INVALIDCALL (and keeps nothing
// of them bound).
struct TwoDevices {
    Objects a;  // the device called
    Objects b;  // the owner of the objects passed
};

std::vector<std::function<HRESULT(TwoDevices&)>> ForeignCalls(std::vector<const char*>* names) {
    std::vector<std::function<HRESULT(TwoDevices&)>> calls;
    auto add = [&](const char* name, std::function<HRESULT(TwoDevices&)> call) {
        names->push_back(name);
        calls.push_back(std::move(call));
    };
    add("SetTexture", [](TwoDevices& t) { return t.a.device->SetTexture(0, t.b.texture.get()); });
    add("SetStreamSource",
        [](TwoDevices& t) { return t.a.device->SetStreamSource(0, t.b.vertices.get(), 0, sizeof(ScreenVertex)); });
    add("SetIndices", [](TwoDevices& t) { return t.a.device->SetIndices(t.b.indices.get()); });
    add("SetRenderTarget", [](TwoDevices& t) { return t.a.device->SetRenderTarget(1, t.b.renderTarget.get()); });
    add("SetDepthStencilSurface", [](TwoDevices& t) -> HRESULT {
        IDirect3DSurface9* ds = nullptr;
        EXPECT_EQ(t.b.device->GetDepthStencilSurface(&ds), D3D_OK);
        ComPtr<IDirect3DSurface9> depth(ds);
        return t.a.device->SetDepthStencilSurface(depth.get());
    });
    add("SetVertexDeclaration", [](TwoDevices& t) { return t.a.device->SetVertexDeclaration(t.b.declaration.get()); });
    add("SetVertexShader", [](TwoDevices& t) { return t.a.device->SetVertexShader(t.b.vertexShader.get()); });
    add("SetPixelShader", [](TwoDevices& t) { return t.a.device->SetPixelShader(t.b.pixelShader.get()); });
    add("UpdateSurface", [](TwoDevices& t) {
        return t.a.device->UpdateSurface(t.b.plain.get(), nullptr, t.a.renderTarget.get(), nullptr);
    });
    add("UpdateTexture",
        [](TwoDevices& t) { return t.a.device->UpdateTexture(t.b.systemTexture.get(), t.a.defaultTexture.get()); });
    add("GetRenderTargetData",
        [](TwoDevices& t) { return t.a.device->GetRenderTargetData(t.b.renderTarget.get(), t.a.plain.get()); });
    add("StretchRect", [](TwoDevices& t) {
        return t.a.device->StretchRect(t.b.renderTarget.get(), nullptr, t.a.renderTarget.get(), nullptr,
                                       D3DTEXF_NONE);
    });
    add("ColorFill", [](TwoDevices& t) { return t.a.device->ColorFill(t.b.renderTarget.get(), nullptr, 0); });
    add("GetFrontBufferData", [](TwoDevices& t) { return t.a.device->GetFrontBufferData(0, t.b.plain.get()); });
    add("SetCursorProperties", [](TwoDevices& t) -> HRESULT {
        IDirect3DSurface9* s = nullptr;
        EXPECT_EQ(t.b.device->CreateOffscreenPlainSurface(16, 16, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH, &s, nullptr),
                  D3D_OK);
        ComPtr<IDirect3DSurface9> bitmap(s);
        return t.a.device->SetCursorProperties(0, 0, bitmap.get());
    });
    add("ProcessVertices", [](TwoDevices& t) -> HRESULT {
        EXPECT_EQ(t.a.device->SetFVF(D3DFVF_XYZ), D3D_OK);
        IDirect3DVertexBuffer9* src = nullptr;
        EXPECT_EQ(t.a.device->CreateVertexBuffer(3 * 12, 0, D3DFVF_XYZ, D3DPOOL_SYSTEMMEM, &src, nullptr), D3D_OK);
        ComPtr<IDirect3DVertexBuffer9> source(src);
        EXPECT_EQ(t.a.device->SetStreamSource(0, source.get(), 0, 12), D3D_OK);
        IDirect3DVertexBuffer9* dst = nullptr;
        EXPECT_EQ(t.b.device->CreateVertexBuffer(3 * 16, 0, D3DFVF_XYZRHW, D3DPOOL_SYSTEMMEM, &dst, nullptr), D3D_OK);
        ComPtr<IDirect3DVertexBuffer9> destination(dst);
        return t.a.device->ProcessVertices(0, 0, 3, destination.get(), nullptr, 0);
    });
    return calls;
}

TEST(ApiMisuseTable, ObjectsOfAnotherDevice) {
    TwoDevices t;
    std::vector<const char*> names;
    const auto calls = ForeignCalls(&names);
    for (size_t i = 0; i < calls.size(); ++i) {
        SCOPED_TRACE(std::string("IDirect3DDevice9::") + names[i] +
                     " (an object of another device; MS reference Direct3D Resources: a device's objects)");
        EXPECT_EQ(calls[i](t), D3DERR_INVALIDCALL);
    }
    // Nothing of device b stayed bound on a.
    IDirect3DBaseTexture9* texture = nullptr;
    EXPECT_EQ(t.a.device->GetTexture(0, &texture), D3D_OK);
    EXPECT_EQ(texture, nullptr);
    if (texture) texture->Release();
    ExpectObjectsUsable(t.a);
    ExpectDeviceRenders(t.a.device);
    ExpectObjectsUsable(t.b);
    ExpectDeviceRenders(t.b.device);
}

}  // namespace
