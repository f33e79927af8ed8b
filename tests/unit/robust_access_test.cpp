// Robust access (issue 10, point 4): draws that name vertices, indices,
// stream bytes, textures or constants that are not there have a defined
// result and read nothing out of bounds (this file runs under the ASan
// build too: docs/robustness.md). The rules, and where D3D9 leaves the
// result undefined soft9's choice, are in docs/robustness.md, "Robust
// access". Every expected pixel is computed here from those rules.
#include "misuse_table.h"

#include <climits>
#include <limits>
#include <cstring>
#include <vector>

namespace {

using namespace misuse;
using namespace shader_tokens;

constexpr D3DCOLOR kBlue = 0xFF0000FF;
constexpr D3DCOLOR kRed = 0xFFFF0000;
constexpr D3DCOLOR kGreen = 0xFF00FF00;

// A screen-space vertex with one texture coordinate set of three floats.
struct TexturedVertex {
    float x, y, z, rhw;
    float u, v, w;
};
constexpr DWORD kTexturedFvf = D3DFVF_XYZRHW | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0);

class RobustAccessTest : public ::testing::Test {
protected:
    device_test::DeviceFixture f{64, 48};
    IDirect3DDevice9* device = f.device.get();
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();

    void SetUp() override {
        SetDrawState(device, backBuffer.get());
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, kBlue, 1.0f, 0), D3D_OK);
        ASSERT_EQ(device->BeginScene(), D3D_OK);
    }

    // Ends the scene and reads pixel (x, y) of the back buffer.
    D3DCOLOR PixelAfterScene(UINT x, UINT y) {
        EXPECT_EQ(device->EndScene(), D3D_OK);
        device_test::RenderTargetReader reader(device, backBuffer.get(), 4);
        reader.Update();
        return D3DCOLOR(reader.At(x, y));
    }

    template <typename T>
    ComPtr<IDirect3DVertexBuffer9> Buffer(const std::vector<T>& data) {
        IDirect3DVertexBuffer9* vb = nullptr;
        EXPECT_EQ(device->CreateVertexBuffer(UINT(data.size() * sizeof(T)), 0, 0, D3DPOOL_MANAGED, &vb, nullptr),
                  D3D_OK);
        void* p = nullptr;
        EXPECT_EQ(vb->Lock(0, 0, &p, 0), D3D_OK);
        std::memcpy(p, data.data(), data.size() * sizeof(T));
        EXPECT_EQ(vb->Unlock(), D3D_OK);
        return ComPtr<IDirect3DVertexBuffer9>(vb);
    }

    ComPtr<IDirect3DIndexBuffer9> Indices(const std::vector<WORD>& indices) {
        IDirect3DIndexBuffer9* ib = nullptr;
        EXPECT_EQ(device->CreateIndexBuffer(UINT(indices.size() * 2), 0, D3DFMT_INDEX16, D3DPOOL_MANAGED, &ib,
                                            nullptr),
                  D3D_OK);
        void* p = nullptr;
        EXPECT_EQ(ib->Lock(0, 0, &p, 0), D3D_OK);
        std::memcpy(p, indices.data(), indices.size() * 2);
        EXPECT_EQ(ib->Unlock(), D3D_OK);
        return ComPtr<IDirect3DIndexBuffer9>(ib);
    }

    ComPtr<IDirect3DVertexShader9> VertexShader(const ShaderTokens& tokens) {
        const std::vector<DWORD> code = tokens.Build();
        IDirect3DVertexShader9* shader = nullptr;
        EXPECT_EQ(device->CreateVertexShader(code.data(), &shader), D3D_OK);
        return ComPtr<IDirect3DVertexShader9>(shader);
    }

    ComPtr<IDirect3DPixelShader9> PixelShader(const ShaderTokens& tokens) {
        const std::vector<DWORD> code = tokens.Build();
        IDirect3DPixelShader9* shader = nullptr;
        EXPECT_EQ(device->CreatePixelShader(code.data(), &shader), D3D_OK);
        return ComPtr<IDirect3DPixelShader9>(shader);
    }

    // A texture of `type` (2D 4x4, cube edge 4, volume 4x4x4), one level,
    // every texel `color`.
    ComPtr<IDirect3DBaseTexture9> SolidTexture(D3DRESOURCETYPE type, D3DCOLOR color) {
        IDirect3DBaseTexture9* result = nullptr;
        if (type == D3DRTYPE_TEXTURE) {
            IDirect3DTexture9* t = nullptr;
            EXPECT_EQ(device->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
            D3DLOCKED_RECT r;
            EXPECT_EQ(t->LockRect(0, &r, nullptr, 0), D3D_OK);
            for (int y = 0; y < 4; ++y)
                for (int x = 0; x < 4; ++x) static_cast<DWORD*>(r.pBits)[y * r.Pitch / 4 + x] = color;
            EXPECT_EQ(t->UnlockRect(0), D3D_OK);
            result = t;
        } else if (type == D3DRTYPE_CUBETEXTURE) {
            IDirect3DCubeTexture9* t = nullptr;
            EXPECT_EQ(device->CreateCubeTexture(4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr), D3D_OK);
            for (int face = 0; face < 6; ++face) {
                D3DLOCKED_RECT r;
                EXPECT_EQ(t->LockRect(D3DCUBEMAP_FACES(face), 0, &r, nullptr, 0), D3D_OK);
                for (int y = 0; y < 4; ++y)
                    for (int x = 0; x < 4; ++x) static_cast<DWORD*>(r.pBits)[y * r.Pitch / 4 + x] = color;
                EXPECT_EQ(t->UnlockRect(D3DCUBEMAP_FACES(face), 0), D3D_OK);
            }
            result = t;
        } else {
            IDirect3DVolumeTexture9* t = nullptr;
            EXPECT_EQ(device->CreateVolumeTexture(4, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &t, nullptr),
                      D3D_OK);
            D3DLOCKED_BOX b;
            EXPECT_EQ(t->LockBox(0, &b, nullptr, 0), D3D_OK);
            for (int z = 0; z < 4; ++z)
                for (int y = 0; y < 4; ++y)
                    for (int x = 0; x < 4; ++x)
                        static_cast<DWORD*>(b.pBits)[z * b.SlicePitch / 4 + y * b.RowPitch / 4 + x] = color;
            EXPECT_EQ(t->UnlockBox(0), D3D_OK);
            result = t;
        }
        return ComPtr<IDirect3DBaseTexture9>(result);
    }

    // Two screen-space triangles over the whole 64x48 target with texture
    // coordinates (u, v, w) everywhere.
    void DrawTexturedQuad(float u, float v, float w) {
        const TexturedVertex quad[4] = {{0, 0, 0.5f, 1, u, v, w},
                                        {64, 0, 0.5f, 1, u, v, w},
                                        {0, 48, 0.5f, 1, u, v, w},
                                        {64, 48, 0.5f, 1, u, v, w}};
        EXPECT_EQ(device->SetFVF(kTexturedFvf), D3D_OK);
        EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
    }
};

// Triangle A covers pixel (4, 4) (x + y < 31 for the triangle (0,0),
// (32,0), (0,32)); triangle B, the same shape moved right by 32, covers
// pixel (36, 4).
std::vector<ScreenVertex> TwoTriangles(D3DCOLOR color) {
    return {{0, 0, 0.5f, 1, color},  {32, 0, 0.5f, 1, color}, {0, 32, 0.5f, 1, color},
            {32, 0, 0.5f, 1, color}, {64, 0, 0.5f, 1, color}, {32, 32, 0.5f, 1, color}};
}

// Vertex read rules: an element outside its stream reads as zeros and the
// vertex counts as not read; a primitive with such a vertex is not drawn
// (docs/api-behaviour.md "Reads past buffers"; D3D9 leaves such draws
// undefined). Triangle A's indices are in range, triangle B names vertex 9
// of a six-vertex buffer: A is drawn, B is not.
TEST_F(RobustAccessTest, IndicesPastTheVertexBufferDropTheirPrimitiveOnly) {
    ComPtr<IDirect3DVertexBuffer9> vb = Buffer(TwoTriangles(kRed));
    ComPtr<IDirect3DIndexBuffer9> ib = Indices({0, 1, 2, 3, 9, 5});
    ASSERT_EQ(device->SetFVF(kScreenFvf), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, sizeof(ScreenVertex)), D3D_OK);
    ASSERT_EQ(device->SetIndices(ib.get()), D3D_OK);
    // NumVertices 6 is honest; a larger one (1000) is only a hint.
    EXPECT_EQ(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 1000, 0, 2), D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    device_test::RenderTargetReader reader(device, backBuffer.get(), 4);
    reader.Update();
    EXPECT_EQ(reader.At(4, 4), uint64_t(kRed));
    EXPECT_EQ(reader.At(36, 4), uint64_t(kBlue));
}

// Indices inside the buffer but outside MinVertexIndex..+NumVertices: the
// range is a hint (docs/api-behaviour.md "Draws"), the vertices the indices
// name are read and triangle B (3, 4, 5) is drawn with NumVertices 3.
TEST_F(RobustAccessTest, IndicesPastNumVerticesButInsideTheBufferAreDrawn) {
    ComPtr<IDirect3DVertexBuffer9> vb = Buffer(TwoTriangles(kRed));
    ComPtr<IDirect3DIndexBuffer9> ib = Indices({0, 1, 2, 3, 4, 5});
    ASSERT_EQ(device->SetFVF(kScreenFvf), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, sizeof(ScreenVertex)), D3D_OK);
    ASSERT_EQ(device->SetIndices(ib.get()), D3D_OK);
    EXPECT_EQ(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 3, 3, 1), D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    device_test::RenderTargetReader reader(device, backBuffer.get(), 4);
    reader.Update();
    EXPECT_EQ(reader.At(4, 4), uint64_t(kBlue));
    EXPECT_EQ(reader.At(36, 4), uint64_t(kRed));
}

// BaseVertexIndex moves every index: 3 + 3 = 6 is past the end, and so is
// a negative one (0 - 4).
TEST_F(RobustAccessTest, BaseVertexIndexPastEitherEndDrawsNothing) {
    ComPtr<IDirect3DVertexBuffer9> vb = Buffer(TwoTriangles(kRed));
    ComPtr<IDirect3DIndexBuffer9> ib = Indices({0, 1, 2, 3, 4, 5});
    ASSERT_EQ(device->SetFVF(kScreenFvf), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, sizeof(ScreenVertex)), D3D_OK);
    ASSERT_EQ(device->SetIndices(ib.get()), D3D_OK);
    EXPECT_EQ(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 3, 0, 6, 3, 1), D3D_OK);  // 6, 7, 8
    EXPECT_EQ(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, -4, 0, 6, 0, 1), D3D_OK);  // -4, -3, -2
    EXPECT_EQ(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, INT_MAX, 0, 6, 0, 1), D3D_OK);
    EXPECT_EQ(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, INT_MIN, 0, 6, 0, 1), D3D_OK);
    EXPECT_EQ(PixelAfterScene(4, 4), kBlue);
}

// Index positions past the index buffer read nothing: of two triangles
// asked for from index 3 of a six-index buffer, the first (3, 4, 5) draws
// and the second (6, 7, 8) is not there.
TEST_F(RobustAccessTest, IndexPositionsPastTheIndexBufferDrawNothing) {
    ComPtr<IDirect3DVertexBuffer9> vb = Buffer(TwoTriangles(kRed));
    ComPtr<IDirect3DIndexBuffer9> ib = Indices({0, 1, 2, 3, 4, 5});
    ASSERT_EQ(device->SetFVF(kScreenFvf), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, sizeof(ScreenVertex)), D3D_OK);
    ASSERT_EQ(device->SetIndices(ib.get()), D3D_OK);
    EXPECT_EQ(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 6, 3, 2), D3D_OK);
    EXPECT_EQ(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, 6, UINT_MAX - 1, 1), D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    device_test::RenderTargetReader reader(device, backBuffer.get(), 4);
    reader.Update();
    EXPECT_EQ(reader.At(4, 4), uint64_t(kBlue));
    EXPECT_EQ(reader.At(36, 4), uint64_t(kRed));
}

// StartVertex + the vertices a draw needs past the buffer's end (stride *
// count past the end): the primitives with a vertex outside are not
// drawn, those inside are; a StartVertex near UINT_MAX does not wrap back.
TEST_F(RobustAccessTest, VerticesPastTheStreamEndDropTheirPrimitives) {
    ComPtr<IDirect3DVertexBuffer9> vb = Buffer(TwoTriangles(kRed));
    ASSERT_EQ(device->SetFVF(kScreenFvf), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, sizeof(ScreenVertex)), D3D_OK);
    // Triangles at vertices 3-5 (B) and 6-8 (past the end).
    EXPECT_EQ(device->DrawPrimitive(D3DPT_TRIANGLELIST, 3, 2), D3D_OK);
    EXPECT_EQ(device->DrawPrimitive(D3DPT_TRIANGLELIST, UINT_MAX - 2, 1), D3D_OK);
    EXPECT_EQ(device->DrawPrimitive(D3DPT_TRIANGLELIST, 0x80000000u, 1), D3D_OK);
    // A stream offset that leaves less than one vertex.
    EXPECT_EQ(device->SetStreamSource(0, vb.get(), 6 * sizeof(ScreenVertex) - 4, sizeof(ScreenVertex)), D3D_OK);
    EXPECT_EQ(device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    device_test::RenderTargetReader reader(device, backBuffer.get(), 4);
    reader.Update();
    EXPECT_EQ(reader.At(4, 4), uint64_t(kBlue));
    EXPECT_EQ(reader.At(36, 4), uint64_t(kRed));
}

// Triangle A of TwoTriangles in clip space for the untransformed path
// (identity world, view and projection, lighting off): screen x = (x + 1)
// * 32, y = (1 - y) * 24 on the 64x48 viewport, so (0,0), (32,0), (0,32)
// are (-1, 1), (0, 1), (-1, -1/3).
struct ClipPosition {
    float x, y, z;
};
const std::vector<ClipPosition> kTriangleAInClipSpace = {{-1, 1, 0.5f}, {0, 1, 0.5f}, {-1, -1.0f / 3, 0.5f}};

ComPtr<IDirect3DVertexDeclaration9> PositionAndColorFromStream(IDirect3DDevice9* device, WORD colorStream) {
    const D3DVERTEXELEMENT9 elements[] = {
        {0, 0, D3DDECLTYPE_FLOAT3, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_POSITION, 0},
        {colorStream, 0, D3DDECLTYPE_D3DCOLOR, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_COLOR, 0},
        D3DDECL_END()};
    IDirect3DVertexDeclaration9* raw = nullptr;
    EXPECT_EQ(device->CreateVertexDeclaration(elements, &raw), D3D_OK);
    return ComPtr<IDirect3DVertexDeclaration9>(raw);
}

// A declaration whose second stream is shorter than the draw needs: the
// colour of vertex 2 lies past stream 1's end, so triangle A (vertices
// 0-2) is not drawn; with stream 1 long enough it is.
TEST_F(RobustAccessTest, AStreamShorterThanTheDeclarationNeedsDropsThePrimitive) {
    ComPtr<IDirect3DVertexBuffer9> pos = Buffer(kTriangleAInClipSpace);
    ComPtr<IDirect3DVertexBuffer9> twoColors = Buffer(std::vector<D3DCOLOR>{kRed, kRed});
    ComPtr<IDirect3DVertexBuffer9> threeColors = Buffer(std::vector<D3DCOLOR>{kGreen, kGreen, kGreen});
    ComPtr<IDirect3DVertexDeclaration9> declaration = PositionAndColorFromStream(device, 1);
    ASSERT_EQ(device->SetVertexDeclaration(declaration.get()), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, pos.get(), 0, sizeof(ClipPosition)), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(1, twoColors.get(), 0, sizeof(D3DCOLOR)), D3D_OK);
    EXPECT_EQ(device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    device_test::RenderTargetReader reader(device, backBuffer.get(), 4);
    reader.Update();
    EXPECT_EQ(reader.At(4, 4), uint64_t(kBlue));

    EXPECT_EQ(device->BeginScene(), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(1, threeColors.get(), 0, sizeof(D3DCOLOR)), D3D_OK);
    EXPECT_EQ(device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    reader.Update();
    EXPECT_EQ(reader.At(4, 4), uint64_t(kGreen));
}

// A declaration that names a stream with nothing bound: its elements read
// as zeros and the vertices count as not read, so nothing is drawn (the
// same rule as a stream too short).
TEST_F(RobustAccessTest, AnUnboundStreamDrawsNothing) {
    ComPtr<IDirect3DVertexBuffer9> pos = Buffer(kTriangleAInClipSpace);
    ComPtr<IDirect3DVertexDeclaration9> declaration = PositionAndColorFromStream(device, 3);
    ASSERT_EQ(device->SetVertexDeclaration(declaration.get()), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, pos.get(), 0, sizeof(ClipPosition)), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(3, nullptr, 0, 0), D3D_OK);
    EXPECT_EQ(device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK);
    EXPECT_EQ(PixelAfterScene(4, 4), kBlue);
}

// An element whose bytes straddle the stream's end (an offset 16 D3DCOLOR
// in a 16-byte stride: the last vertex's colour is the 4 bytes after the
// buffer) reads nothing past it.
TEST_F(RobustAccessTest, AnElementStraddlingTheBufferEndIsNotRead) {
    // Three 16-byte vertices in a 48-byte buffer; the colour element sits
    // at offset 16, that is in the next vertex's position.
    const std::vector<ScreenVertex> vertices = {{0, 0, 0.5f, 1, kRed}, {32, 0, 0.5f, 1, kRed}, {0, 32, 0.5f, 1, kRed}};
    std::vector<float> packed;
    for (const ScreenVertex& v : vertices) packed.insert(packed.end(), {v.x, v.y, v.z, v.rhw});
    ComPtr<IDirect3DVertexBuffer9> vb = Buffer(packed);
    const D3DVERTEXELEMENT9 elements[] = {
        {0, 0, D3DDECLTYPE_FLOAT4, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_POSITIONT, 0},
        {0, 16, D3DDECLTYPE_D3DCOLOR, D3DDECLMETHOD_DEFAULT, D3DDECLUSAGE_COLOR, 0},
        D3DDECL_END()};
    IDirect3DVertexDeclaration9* raw = nullptr;
    ASSERT_EQ(device->CreateVertexDeclaration(elements, &raw), D3D_OK);
    ComPtr<IDirect3DVertexDeclaration9> declaration(raw);
    ASSERT_EQ(device->SetVertexDeclaration(declaration.get()), D3D_OK);
    ASSERT_EQ(device->SetStreamSource(0, vb.get(), 0, 16), D3D_OK);
    EXPECT_EQ(device->DrawPrimitive(D3DPT_TRIANGLELIST, 0, 1), D3D_OK);
    EXPECT_EQ(PixelAfterScene(4, 4), kBlue);
}

// vs_2_0 over a full-screen triangle in clip space: oPos = v0, oD0 = `color`
// source. Returns the tokens.
ShaderTokens ColorVertexShader(DWORD colorSource, bool declareColorInput) {
    ShaderTokens vs(D3DVS_VERSION(2, 0));
    vs.Op(D3DSIO_DCL, {DclUsage(D3DDECLUSAGE_POSITION), Dst(D3DSPR_INPUT, 0)});
    if (declareColorInput) vs.Op(D3DSIO_DCL, {DclUsage(D3DDECLUSAGE_COLOR), Dst(D3DSPR_INPUT, 1)});
    vs.Op(D3DSIO_MOV, {Dst(D3DSPR_RASTOUT, 0), Src(D3DSPR_INPUT, 0)});
    vs.Op(D3DSIO_MOV, {Dst(D3DSPR_ATTROUT, 0), colorSource});
    return vs;
}

// Draws the clip-space triangle (-1,-1), (-1,3), (3,-1), which covers the
// whole viewport, with a POSITION-only FLOAT3 declaration.
void DrawFullScreenWithShader(IDirect3DDevice9* device, IDirect3DVertexShader9* shader) {
    const float vertices[9] = {-1, -1, 0.5f, -1, 3, 0.5f, 3, -1, 0.5f};
    EXPECT_EQ(device->SetFVF(D3DFVF_XYZ), D3D_OK);
    EXPECT_EQ(device->SetVertexShader(shader), D3D_OK);
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, vertices, 12), D3D_OK);
}

// "inputs no element matches read (0, 0, 0, 1)" (docs/api-behaviour.md
// Shaders; spec partE L7720): a vertex shader reading COLOR0 from a
// declaration without one gives opaque black.
TEST_F(RobustAccessTest, VertexShaderInputWithoutAnElementReads0001) {
    ComPtr<IDirect3DVertexShader9> vs = VertexShader(ColorVertexShader(Src(D3DSPR_INPUT, 1), true));
    DrawFullScreenWithShader(device, vs.get());
    EXPECT_EQ(PixelAfterScene(32, 24), D3DCOLOR(0xFF000000));
}

// Constants never set read 0 (every constant is 0 after CreateDevice and
// Reset: docs/api-behaviour.md Shaders, "Constants"): oD0 = c10 is
// transparent black.
TEST_F(RobustAccessTest, VertexShaderConstantsNeverSetReadZero) {
    ComPtr<IDirect3DVertexShader9> vs = VertexShader(ColorVertexShader(Src(D3DSPR_CONST, 10), false));
    DrawFullScreenWithShader(device, vs.get());
    EXPECT_EQ(PixelAfterScene(32, 24), D3DCOLOR(0x00000000));
}

// A relative constant read outside the file reads (0, 0, 0, 0)
// (docs/api-behaviour.md Shaders, "Arithmetic"): a0.x = 1000 from c0, then
// oD0 = c[a0.x + 0]; and c[a0.x] with a0.x = -1000.
TEST_F(RobustAccessTest, RelativeConstantReadsOutsideTheFileReadZero) {
    for (float address : {1000.0f, -1000.0f, 255.6f}) {
        SCOPED_TRACE(address);
        ShaderTokens vs(D3DVS_VERSION(2, 0));
        vs.Op(D3DSIO_DCL, {DclUsage(D3DDECLUSAGE_POSITION), Dst(D3DSPR_INPUT, 0)});
        vs.Op(D3DSIO_MOV, {Dst(D3DSPR_RASTOUT, 0), Src(D3DSPR_INPUT, 0)});
        vs.Op(D3DSIO_MOVA, {Dst(D3DSPR_ADDR, 0, D3DSP_WRITEMASK_0), Src(D3DSPR_CONST, 0, Replicate(0))});
        vs.Op(D3DSIO_MOV, {Dst(D3DSPR_ATTROUT, 0), Relative(Src(D3DSPR_CONST, 0)), AddressA0X()});
        ComPtr<IDirect3DVertexShader9> shader = VertexShader(vs);
        // 255.6 rounds to 256 (mova rounds to nearest), one past c255.
        const float c0[4] = {address, 0, 0, 0};
        const float white[4] = {1, 1, 1, 1};
        ASSERT_EQ(device->SetVertexShaderConstantF(0, c0, 1), D3D_OK);
        ASSERT_EQ(device->SetVertexShaderConstantF(255, white, 1), D3D_OK);  // the last register, not read
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, kBlue, 1.0f, 0), D3D_OK);
        DrawFullScreenWithShader(device, shader.get());
        EXPECT_EQ(PixelAfterScene(32, 24), D3DCOLOR(0x00000000));
        ASSERT_EQ(device->BeginScene(), D3D_OK);
    }
}

// ps_2_0 reading a constant never set: oC0 = c7 is (0, 0, 0, 0).
TEST_F(RobustAccessTest, PixelShaderConstantsNeverSetReadZero) {
    ShaderTokens ps(D3DPS_VERSION(2, 0));
    ps.Op(D3DSIO_MOV, {Dst(D3DSPR_COLOROUT, 0), Src(D3DSPR_CONST, 7)});
    ComPtr<IDirect3DPixelShader9> shader = PixelShader(ps);
    ASSERT_EQ(device->SetPixelShader(shader.get()), D3D_OK);
    DrawTexturedQuad(0.5f, 0.5f, 0.5f);
    EXPECT_EQ(PixelAfterScene(32, 24), D3DCOLOR(0x00000000));
}

// ps_2_0: dcl t0.xyz, dcl_<type> s0, texld r0, t0, s0, mov oC0, r0.
ComPtr<IDirect3DPixelShader9> SamplingShader(IDirect3DDevice9* device, D3DSAMPLER_TEXTURE_TYPE type) {
    ShaderTokens ps(D3DPS_VERSION(2, 0));
    ps.Op(D3DSIO_DCL, {kDclPlain, Dst(D3DSPR_TEXTURE, 0, D3DSP_WRITEMASK_0 | D3DSP_WRITEMASK_1 | D3DSP_WRITEMASK_2)});
    ps.Op(D3DSIO_DCL, {DclSampler(type), Dst(D3DSPR_SAMPLER, 0)});
    ps.Op(D3DSIO_TEX, {Dst(D3DSPR_TEMP, 0), Src(D3DSPR_TEXTURE, 0), Src(D3DSPR_SAMPLER, 0)});
    ps.Op(D3DSIO_MOV, {Dst(D3DSPR_COLOROUT, 0), Src(D3DSPR_TEMP, 0)});
    const std::vector<DWORD> code = ps.Build();
    IDirect3DPixelShader9* shader = nullptr;
    EXPECT_EQ(device->CreatePixelShader(code.data(), &shader), D3D_OK);
    return ComPtr<IDirect3DPixelShader9>(shader);
}

// A texture whose type differs from its sampler's dcl type (a cube where
// dcl_2d samples, a 2D where dcl_cube or dcl_volume samples, ...): D3D9
// leaves the result undefined (dcl_samplerType: the type "determines how
// many coordinates are required"); soft9 reads such a sampler as if no
// texture were bound: (0, 0, 0, 1), opaque black. A matching texture reads
// its texels (green).
TEST_F(RobustAccessTest, PixelShaderSamplerOfTheWrongTypeReadsAsUnbound) {
    struct Case {
        D3DSAMPLER_TEXTURE_TYPE declared;
        D3DRESOURCETYPE bound;
        D3DCOLOR expected;
    };
    const Case cases[] = {
        {D3DSTT_2D, D3DRTYPE_TEXTURE, kGreen},          {D3DSTT_CUBE, D3DRTYPE_CUBETEXTURE, kGreen},
        {D3DSTT_VOLUME, D3DRTYPE_VOLUMETEXTURE, kGreen}, {D3DSTT_2D, D3DRTYPE_CUBETEXTURE, 0xFF000000},
        {D3DSTT_2D, D3DRTYPE_VOLUMETEXTURE, 0xFF000000}, {D3DSTT_CUBE, D3DRTYPE_TEXTURE, 0xFF000000},
        {D3DSTT_CUBE, D3DRTYPE_VOLUMETEXTURE, 0xFF000000}, {D3DSTT_VOLUME, D3DRTYPE_TEXTURE, 0xFF000000},
        {D3DSTT_VOLUME, D3DRTYPE_CUBETEXTURE, 0xFF000000},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(testing::Message() << "dcl type " << c.declared << ", texture type " << c.bound);
        ComPtr<IDirect3DPixelShader9> shader = SamplingShader(device, c.declared);
        ComPtr<IDirect3DBaseTexture9> texture = SolidTexture(c.bound, kGreen);
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, kBlue, 1.0f, 0), D3D_OK);
        ASSERT_EQ(device->SetPixelShader(shader.get()), D3D_OK);
        ASSERT_EQ(device->SetTexture(0, texture.get()), D3D_OK);
        // (0.5, 0.5, 0.5): inside a 2D texture and a volume; a cube direction.
        DrawTexturedQuad(0.5f, 0.5f, 0.5f);
        EXPECT_EQ(PixelAfterScene(32, 24), c.expected);
        ASSERT_EQ(device->BeginScene(), D3D_OK);
    }
    ASSERT_EQ(device->SetTexture(0, nullptr), D3D_OK);
}

// The same rule for vs_3_0 vertex texture fetch: texldl through a dcl_2d
// vertex sampler reads a 2D texture and reads a cube or volume texture as
// unbound (0, 0, 0, 1). The colour goes to the pixels through ps_3_0.
TEST_F(RobustAccessTest, VertexShaderSamplerOfTheWrongTypeReadsAsUnbound) {
    ShaderTokens vs(D3DVS_VERSION(3, 0));
    vs.Op(D3DSIO_DCL, {DclUsage(D3DDECLUSAGE_POSITION), Dst(D3DSPR_INPUT, 0)});
    vs.Op(D3DSIO_DCL, {DclUsage(D3DDECLUSAGE_POSITION), Dst(D3DSPR_OUTPUT, 0)});
    vs.Op(D3DSIO_DCL, {DclUsage(D3DDECLUSAGE_COLOR), Dst(D3DSPR_OUTPUT, 1)});
    vs.Op(D3DSIO_DCL, {DclSampler(D3DSTT_2D), Dst(D3DSPR_SAMPLER, 0)});
    vs.Op(D3DSIO_MOV, {Dst(D3DSPR_OUTPUT, 0), Src(D3DSPR_INPUT, 0)});
    vs.Op(D3DSIO_MOV, {Dst(D3DSPR_TEMP, 0), Src(D3DSPR_CONST, 0)});
    vs.Op(D3DSIO_TEXLDL, {Dst(D3DSPR_TEMP, 1), Src(D3DSPR_TEMP, 0), Src(D3DSPR_SAMPLER, 0)});
    vs.Op(D3DSIO_MOV, {Dst(D3DSPR_OUTPUT, 1), Src(D3DSPR_TEMP, 1)});
    ComPtr<IDirect3DVertexShader9> vertexShader = VertexShader(vs);
    ShaderTokens ps(D3DPS_VERSION(3, 0));
    ps.Op(D3DSIO_DCL, {DclUsage(D3DDECLUSAGE_COLOR), Dst(D3DSPR_INPUT, 0)});
    ps.Op(D3DSIO_MOV, {Dst(D3DSPR_COLOROUT, 0), Src(D3DSPR_INPUT, 0)});
    ComPtr<IDirect3DPixelShader9> pixelShader = PixelShader(ps);
    const float c0[4] = {0.5f, 0.5f, 0.5f, 0.0f};  // (u, v, w, lod 0)
    ASSERT_EQ(device->SetVertexShaderConstantF(0, c0, 1), D3D_OK);
    ASSERT_EQ(device->SetPixelShader(pixelShader.get()), D3D_OK);
    for (D3DRESOURCETYPE type : {D3DRTYPE_TEXTURE, D3DRTYPE_CUBETEXTURE, D3DRTYPE_VOLUMETEXTURE}) {
        SCOPED_TRACE(testing::Message() << "texture type " << type);
        ComPtr<IDirect3DBaseTexture9> texture = SolidTexture(type, kGreen);
        ASSERT_EQ(device->SetTexture(D3DVERTEXTEXTURESAMPLER0, texture.get()), D3D_OK);
        ASSERT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET, kBlue, 1.0f, 0), D3D_OK);
        DrawFullScreenWithShader(device, vertexShader.get());
        EXPECT_EQ(PixelAfterScene(32, 24), type == D3DRTYPE_TEXTURE ? kGreen : D3DCOLOR(0xFF000000));
        ASSERT_EQ(device->BeginScene(), D3D_OK);
    }
    ASSERT_EQ(device->SetTexture(D3DVERTEXTEXTURESAMPLER0, nullptr), D3D_OK);
}

// And a sampler with no texture at all reads (0, 0, 0, 1) (the rule the
// mismatch follows; shader_program.h).
TEST_F(RobustAccessTest, PixelShaderSamplerWithNoTextureReads0001) {
    ComPtr<IDirect3DPixelShader9> shader = SamplingShader(device, D3DSTT_2D);
    ASSERT_EQ(device->SetPixelShader(shader.get()), D3D_OK);
    DrawTexturedQuad(0.5f, 0.5f, 0.5f);
    EXPECT_EQ(PixelAfterScene(32, 24), D3DCOLOR(0xFF000000));
}

// Fixed function has no sampler declaration: the bound texture's type
// decides how the stage samples (a volume texture takes u, v, w). With only
// two coordinates in the vertex, w reads 0 (a FLOAT2 set expands to
// (u, v, 0, 1): D3DDECLTYPE), so POINT sampling at w = 0 picks slice 0.
TEST_F(RobustAccessTest, FixedFunctionVolumeTextureWithTwoCoordinatesSamplesSliceZero) {
    IDirect3DVolumeTexture9* raw = nullptr;
    ASSERT_EQ(device->CreateVolumeTexture(2, 2, 2, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &raw, nullptr), D3D_OK);
    ComPtr<IDirect3DVolumeTexture9> volume(raw);
    D3DLOCKED_BOX box;
    ASSERT_EQ(volume->LockBox(0, &box, nullptr, 0), D3D_OK);
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 2; ++x)
                static_cast<DWORD*>(box.pBits)[z * box.SlicePitch / 4 + y * box.RowPitch / 4 + x] =
                    z == 0 ? kRed : kGreen;
    ASSERT_EQ(volume->UnlockBox(0), D3D_OK);
    ASSERT_EQ(device->SetTexture(0, volume.get()), D3D_OK);
    ASSERT_EQ(device->SetSamplerState(0, D3DSAMP_MINFILTER, D3DTEXF_POINT), D3D_OK);
    ASSERT_EQ(device->SetSamplerState(0, D3DSAMP_MAGFILTER, D3DTEXF_POINT), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE), D3D_OK);
    struct Vertex2 {
        float x, y, z, rhw, u, v;
    };
    const Vertex2 quad[4] = {{0, 0, 0.5f, 1, 0.25f, 0.25f},
                             {64, 0, 0.5f, 1, 0.25f, 0.25f},
                             {0, 48, 0.5f, 1, 0.25f, 0.25f},
                             {64, 48, 0.5f, 1, 0.25f, 0.25f}};
    ASSERT_EQ(device->SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1), D3D_OK);
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
    EXPECT_EQ(PixelAfterScene(32, 24), kRed);
    ASSERT_EQ(device->SetTexture(0, nullptr), D3D_OK);
}

// User-pointer draws with a stride of 0 read the first vertex for every
// vertex (a zero-area triangle: nothing drawn) and nothing past the data.
TEST_F(RobustAccessTest, UserPointerStrideZeroReadsOnlyTheFirstVertex) {
    const ScreenVertex one = {4, 4, 0.5f, 1, kRed};
    EXPECT_EQ(device->SetFVF(kScreenFvf), D3D_OK);
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 100, &one, 0), D3D_OK);
    const WORD indices[3] = {0, 5, 9};
    EXPECT_EQ(device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 10, 1, indices, D3DFMT_INDEX16, &one, 0),
              D3D_OK);
    EXPECT_EQ(PixelAfterScene(4, 4), kBlue);
}

// DrawIndexedPrimitiveUP names its vertex range with MinVertexIndex +
// NumVertices: an index past that range reads nothing from the caller's
// array (soft9 reads only MinVertexIndex + NumVertices vertices).
TEST_F(RobustAccessTest, UserPointerIndicesPastTheirRangeReadNothing) {
    const std::vector<ScreenVertex> v = TwoTriangles(kRed);
    const WORD indices[6] = {0, 1, 2, 3, 40000, 5};
    EXPECT_EQ(device->SetFVF(kScreenFvf), D3D_OK);
    EXPECT_EQ(device->DrawIndexedPrimitiveUP(D3DPT_TRIANGLELIST, 0, 6, 2, indices, D3DFMT_INDEX16, v.data(),
                                             sizeof(ScreenVertex)),
              D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    device_test::RenderTargetReader reader(device, backBuffer.get(), 4);
    reader.Update();
    EXPECT_EQ(reader.At(4, 4), uint64_t(kRed));
    EXPECT_EQ(reader.At(36, 4), uint64_t(kBlue));
}

}  // namespace

namespace {

// The vertex of the state sweep: untransformed, lit, coloured, textured.
struct LitVertex {
    float x, y, z;
    float nx, ny, nz;
    D3DCOLOR diffuse, specular;
    float u, v;
};
constexpr DWORD kLitFvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_DIFFUSE | D3DFVF_SPECULAR | D3DFVF_TEX1;

// A scene that reaches most of the fixed-function pipeline: a light,
// vertex fog, a texture on stages 0 and 1, blending, depth and stencil.
void SetBusyState(IDirect3DDevice9* device, IDirect3DBaseTexture9* texture) {
    D3DLIGHT9 light{};
    light.Type = D3DLIGHT_POINT;
    light.Diffuse = {1, 1, 1, 1};
    light.Specular = {1, 1, 1, 1};
    light.Position = {0, 0, -2};
    light.Range = 10;
    light.Attenuation0 = 1;
    EXPECT_EQ(device->SetLight(0, &light), D3D_OK);
    EXPECT_EQ(device->LightEnable(0, TRUE), D3D_OK);
    D3DMATERIAL9 material{};
    material.Diffuse = {1, 1, 1, 1};
    material.Specular = {1, 1, 1, 1};
    material.Power = 8;
    EXPECT_EQ(device->SetMaterial(&material), D3D_OK);
    const DWORD states[][2] = {{D3DRS_LIGHTING, TRUE},         {D3DRS_SPECULARENABLE, TRUE},
                               {D3DRS_FOGENABLE, TRUE},        {D3DRS_FOGVERTEXMODE, D3DFOG_LINEAR},
                               {D3DRS_ALPHABLENDENABLE, TRUE}, {D3DRS_ZENABLE, D3DZB_TRUE},
                               {D3DRS_STENCILENABLE, TRUE},    {D3DRS_ALPHATESTENABLE, TRUE},
                               {D3DRS_CLIPPLANEENABLE, 1},     {D3DRS_NORMALIZENORMALS, TRUE}};
    for (const auto& s : states) EXPECT_EQ(device->SetRenderState(D3DRENDERSTATETYPE(s[0]), s[1]), D3D_OK);
    const float plane[4] = {0, 0, 1, 1};
    EXPECT_EQ(device->SetClipPlane(0, plane), D3D_OK);
    for (DWORD stage = 0; stage < 2; ++stage) {
        EXPECT_EQ(device->SetTexture(stage, texture), D3D_OK);
        EXPECT_EQ(device->SetTextureStageState(stage, D3DTSS_COLOROP, D3DTOP_MODULATE), D3D_OK);
        EXPECT_EQ(device->SetTextureStageState(stage, D3DTSS_COLORARG1, D3DTA_TEXTURE), D3D_OK);
        EXPECT_EQ(device->SetTextureStageState(stage, D3DTSS_COLORARG2, stage ? D3DTA_CURRENT : D3DTA_DIFFUSE),
                  D3D_OK);
    }
}

void DrawLitTriangle(IDirect3DDevice9* device) {
    const LitVertex triangle[3] = {{-1, -1, 0.5f, 0, 0, -1, 0xFFFF0000, 0xFF202020, 0, 0},
                                   {-1, 1, 0.5f, 0, 0, -1, 0xFF00FF00, 0xFF202020, 0, 1},
                                   {1, -1, 0.5f, 0, 0, -1, 0xFF0000FF, 0xFF202020, 1, 0}};
    EXPECT_EQ(device->SetFVF(kLitFvf), D3D_OK);
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, sizeof triangle[0]), D3D_OK);
    // The same vertices as points (sizes, sprites, scale) and lines.
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_POINTLIST, 3, triangle, sizeof triangle[0]), D3D_OK);
    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_LINESTRIP, 2, triangle, sizeof triangle[0]), D3D_OK);
}

// Values outside a state's enum (SetRenderState, SetTextureStageState and
// SetSamplerState take any DWORD: the references document no error for a
// value) are stored, and a draw reading them succeeds and reads nothing
// out of bounds (D3D9 leaves what it draws undefined; soft9 draws
// something of its own choosing, which this test does not pin down).
const DWORD kBadValues[] = {0, 100, 0x7FFFFFFF, 0xFFFFFFFF, 0x7F800000 /* +inf */, 0xFFC00000 /* NaN */};

TEST(RobustStateValues, RenderStatesOutsideTheirEnumsDrawSafely) {
    Objects o;
    IDirect3DDevice9* device = o.device;
    SetBusyState(device, o.texture.get());
    unsigned swept = 0;
    for (DWORD state = 0; state < 256; ++state) {
        DWORD saved = 0;
        if (device->GetRenderState(D3DRENDERSTATETYPE(state), &saved) != D3D_OK) continue;
        ++swept;
        for (DWORD value : kBadValues) {
            SCOPED_TRACE(testing::Message() << "render state " << state << " = " << std::hex << value);
            ASSERT_EQ(device->SetRenderState(D3DRENDERSTATETYPE(state), value), D3D_OK);
            EXPECT_EQ(device->BeginScene(), D3D_OK);
            DrawLitTriangle(device);
            EXPECT_EQ(device->EndScene(), D3D_OK);
        }
        ASSERT_EQ(device->SetRenderState(D3DRENDERSTATETYPE(state), saved), D3D_OK);
    }
    EXPECT_GT(swept, 100u);  // D3DRS_ZENABLE (7) to D3DRS_BLENDOPALPHA (209), with gaps
    ExpectObjectsUsable(o);
    ExpectDeviceRenders(device);
}

TEST(RobustStateValues, TextureStageAndSamplerStatesOutsideTheirEnumsDrawSafely) {
    Objects o;
    IDirect3DDevice9* device = o.device;
    SetBusyState(device, o.texture.get());
    for (DWORD stage = 0; stage < 2; ++stage) {
        for (DWORD type = D3DTSS_COLOROP; type <= D3DTSS_CONSTANT; ++type) {
            DWORD saved = 0;
            if (device->GetTextureStageState(stage, D3DTEXTURESTAGESTATETYPE(type), &saved) != D3D_OK) continue;
            for (DWORD value : kBadValues) {
                SCOPED_TRACE(testing::Message() << "stage " << stage << " state " << type << " = " << std::hex << value);
                ASSERT_EQ(device->SetTextureStageState(stage, D3DTEXTURESTAGESTATETYPE(type), value), D3D_OK);
                EXPECT_EQ(device->BeginScene(), D3D_OK);
                DrawLitTriangle(device);
                EXPECT_EQ(device->EndScene(), D3D_OK);
            }
            ASSERT_EQ(device->SetTextureStageState(stage, D3DTEXTURESTAGESTATETYPE(type), saved), D3D_OK);
        }
    }
    for (DWORD type = D3DSAMP_ADDRESSU; type <= D3DSAMP_DMAPOFFSET; ++type) {
        DWORD saved = 0;
        ASSERT_EQ(device->GetSamplerState(0, D3DSAMPLERSTATETYPE(type), &saved), D3D_OK);
        for (DWORD value : kBadValues) {
            SCOPED_TRACE(testing::Message() << "sampler state " << type << " = " << std::hex << value);
            ASSERT_EQ(device->SetSamplerState(0, D3DSAMPLERSTATETYPE(type), value), D3D_OK);
            EXPECT_EQ(device->BeginScene(), D3D_OK);
            DrawLitTriangle(device);
            EXPECT_EQ(device->EndScene(), D3D_OK);
        }
        ASSERT_EQ(device->SetSamplerState(0, D3DSAMPLERSTATETYPE(type), saved), D3D_OK);
    }
    ExpectObjectsUsable(o);
    ExpectDeviceRenders(device);
}

}  // namespace

namespace {

// Vertices with extreme coordinates (NaN, infinities, FLT_MAX, 1e30, rhw 0
// or negative) in every primitive type, pre-transformed and through the
// fixed-function transform: the draws succeed and write nothing outside
// the render target (what they draw is not specified; NaN vertices give
// no pixels in soft9). Point sizes take extreme values too.
TEST(RobustStateValues, ExtremeVertexValuesDrawSafely) {
    Objects o;
    IDirect3DDevice9* device = o.device;
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float big = std::numeric_limits<float>::max();
    const float values[] = {nan, inf, -inf, big, -big, 1e30f, -1e30f, 0.0f, -0.0f, 1e-30f, 32.0f};
    const D3DPRIMITIVETYPE types[] = {D3DPT_POINTLIST, D3DPT_LINELIST, D3DPT_LINESTRIP, D3DPT_TRIANGLELIST,
                                      D3DPT_TRIANGLESTRIP, D3DPT_TRIANGLEFAN};
    const DWORD pointSizes[] = {0x3F800000 /* 1 */, 0x7F7FFFFF /* FLT_MAX */, 0x4F000000 /* 2^31 */};
    ASSERT_EQ(device->SetRenderState(D3DRS_POINTSIZE_MAX, 0x7F7FFFFF), D3D_OK);
    for (DWORD pointSize : pointSizes) {
        ASSERT_EQ(device->SetRenderState(D3DRS_POINTSIZE, pointSize), D3D_OK);
        for (BOOL sprites : {FALSE, TRUE}) {
            ASSERT_EQ(device->SetRenderState(D3DRS_POINTSPRITEENABLE, sprites), D3D_OK);
            for (float a : values) {
                for (float b : values) {
                    // One extreme value per vertex component in turn, the
                    // rest a plain triangle.
                    ScreenVertex v[3] = {{0, 0, 0.5f, 1, kRed}, {32, 0, 0.5f, 1, kRed}, {0, 32, 0.5f, 1, kRed}};
                    v[0].x = a;
                    v[1].y = b;
                    v[2].rhw = a;
                    v[2].z = b;
                    EXPECT_EQ(device->BeginScene(), D3D_OK);
                    ASSERT_EQ(device->SetFVF(kScreenFvf), D3D_OK);
                    for (D3DPRIMITIVETYPE type : types) {
                        const UINT count = type == D3DPT_POINTLIST ? 3 : type == D3DPT_LINELIST ? 1
                                           : type == D3DPT_LINESTRIP ? 2 : 1;
                        EXPECT_EQ(device->DrawPrimitiveUP(type, count, v, sizeof v[0]), D3D_OK);
                    }
                    // Untransformed: the same numbers as x, y, z.
                    const float xyz[9] = {a, 0, 0.5f, 0, b, 0.5f, b, a, a};
                    ASSERT_EQ(device->SetFVF(D3DFVF_XYZ), D3D_OK);
                    for (D3DPRIMITIVETYPE type : types) {
                        const UINT count = type == D3DPT_POINTLIST ? 3 : type == D3DPT_LINELIST ? 1
                                           : type == D3DPT_LINESTRIP ? 2 : 1;
                        EXPECT_EQ(device->DrawPrimitiveUP(type, count, xyz, 12), D3D_OK);
                    }
                    EXPECT_EQ(device->EndScene(), D3D_OK);
                }
            }
        }
    }
    ExpectObjectsUsable(o);
    ExpectDeviceRenders(device);
}

}  // namespace

namespace {

// Texture coordinates that are NaN, infinite or huge, under every address
// mode and filter, on a mipmapped 2D texture, a cube and a volume, in fixed
// function and through ps_2_0 texld/texldp/texldb: the texel fetch stays
// inside the texture (ASan) and the draw succeeds. Which texel such a
// coordinate picks is not specified.
TEST(RobustStateValues, ExtremeTextureCoordinatesSampleInsideTheTexture) {
    Objects o;
    IDirect3DDevice9* device = o.device;
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float coords[] = {nan, inf, -inf, 1e30f, -1e30f, 3.4e38f, 16777217.0f, -0.5f};
    const DWORD addresses[] = {D3DTADDRESS_WRAP, D3DTADDRESS_MIRROR, D3DTADDRESS_CLAMP, D3DTADDRESS_BORDER,
                               D3DTADDRESS_MIRRORONCE};
    const DWORD filters[] = {D3DTEXF_POINT, D3DTEXF_LINEAR, D3DTEXF_ANISOTROPIC};
    IDirect3DBaseTexture9* textures[] = {o.texture.get(), o.cube.get(), o.volumeTexture.get()};
    // ps_2_0 texld, texldp and texldb of t0 through a sampler of each type.
    std::vector<ComPtr<IDirect3DPixelShader9>> shaders[3];
    const D3DSAMPLER_TEXTURE_TYPE samplerTypes[3] = {D3DSTT_2D, D3DSTT_CUBE, D3DSTT_VOLUME};
    for (int k = 0; k < 3; ++k) {
        for (DWORD control : {DWORD(0), DWORD(D3DSI_TEXLD_PROJECT), DWORD(D3DSI_TEXLD_BIAS)}) {
            ShaderTokens ps(D3DPS_VERSION(2, 0));
            ps.Op(D3DSIO_DCL, {kDclPlain, Dst(D3DSPR_TEXTURE, 0)});
            ps.Op(D3DSIO_DCL, {DclSampler(samplerTypes[k]), Dst(D3DSPR_SAMPLER, 0)});
            ps.Op(D3DSIO_TEX | control, {Dst(D3DSPR_TEMP, 0), Src(D3DSPR_TEXTURE, 0), Src(D3DSPR_SAMPLER, 0)});
            ps.Op(D3DSIO_MOV, {Dst(D3DSPR_COLOROUT, 0), Src(D3DSPR_TEMP, 0)});
            const std::vector<DWORD> code = ps.Build();
            IDirect3DPixelShader9* shader = nullptr;
            EXPECT_EQ(device->CreatePixelShader(code.data(), &shader), D3D_OK);
            shaders[k].emplace_back(shader);
        }
    }
    struct Vertex {
        float x, y, z, rhw, u, v, w, q;
    };
    ASSERT_EQ(device->SetFVF(D3DFVF_XYZRHW | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE4(0)), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLOROP, D3DTOP_SELECTARG1), D3D_OK);
    ASSERT_EQ(device->SetTextureStageState(0, D3DTSS_COLORARG1, D3DTA_TEXTURE), D3D_OK);
    ASSERT_EQ(device->SetSamplerState(0, D3DSAMP_MIPFILTER, D3DTEXF_LINEAR), D3D_OK);
    for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(device->SetTexture(0, textures[k]), D3D_OK);
        for (DWORD address : addresses) {
            for (DWORD state : {D3DSAMP_ADDRESSU, D3DSAMP_ADDRESSV, D3DSAMP_ADDRESSW})
                ASSERT_EQ(device->SetSamplerState(0, D3DSAMPLERSTATETYPE(state), address), D3D_OK);
            for (DWORD filter : filters) {
                ASSERT_EQ(device->SetSamplerState(0, D3DSAMP_MINFILTER, filter), D3D_OK);
                ASSERT_EQ(device->SetSamplerState(0, D3DSAMP_MAGFILTER, filter), D3D_OK);
                for (float c : coords) {
                    // The extreme value at one corner (derivatives huge or
                    // NaN too) and everywhere.
                    const Vertex quad[4] = {{0, 0, 0.5f, 1, c, 0.5f, 0.5f, c},
                                            {64, 0, 0.5f, 1, 0.5f, c, c, 1},
                                            {0, 48, 0.5f, 1, c, c, c, c},
                                            {64, 48, 0.5f, 1, 0.5f, 0.5f, 0.5f, 0}};
                    EXPECT_EQ(device->BeginScene(), D3D_OK);
                    EXPECT_EQ(device->SetPixelShader(nullptr), D3D_OK);
                    EXPECT_EQ(device->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_COUNT4 | D3DTTFF_PROJECTED),
                              D3D_OK);
                    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
                    EXPECT_EQ(device->SetTextureStageState(0, D3DTSS_TEXTURETRANSFORMFLAGS, D3DTTFF_DISABLE), D3D_OK);
                    EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
                    for (const auto& shader : shaders[k]) {
                        EXPECT_EQ(device->SetPixelShader(shader.get()), D3D_OK);
                        EXPECT_EQ(device->DrawPrimitiveUP(D3DPT_TRIANGLESTRIP, 2, quad, sizeof quad[0]), D3D_OK);
                    }
                    EXPECT_EQ(device->EndScene(), D3D_OK);
                }
            }
        }
    }
    EXPECT_EQ(device->SetPixelShader(nullptr), D3D_OK);
    EXPECT_EQ(device->SetTexture(0, nullptr), D3D_OK);
    ExpectObjectsUsable(o);
    ExpectDeviceRenders(device);
}

}  // namespace
