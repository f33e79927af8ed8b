// Large triangle draws are built into screen primitives, set up and binned
// in pieces on the worker threads (RenderScreenTrianglePieces, device_draws'
// RunDraw). The image must be the one the serial path gives (the one a draw
// observer sees: the whole draw built at once, then drawn), bit for bit,
// for every thread count, with lighting, clipping, culling and the z-buffer
// all taking part (design.md: "the image is bit-identical for any thread
// count").
#include "api/device.h"
#include "core/sched/worker_pool.h"
#include "device_test_support.h"

#include <d3d9.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace {

using namespace device_test;

constexpr UINT kWidth = 256, kHeight = 192;
constexpr unsigned kCellsX = 96, kCellsY = 64;  // 12,288 triangles: more than one group of pieces

struct Vertex {
    float x, y, z;
    float nx, ny, nz;
};

struct Rendered {
    std::vector<uint8_t> pixels;
    D3DCLIPSTATUS9 clipStatus{};
};

D3DCOLORVALUE Color(float r, float g, float b) { return D3DCOLORVALUE{r, g, b, 1.0f}; }

// A wavy grid that runs from behind the near plane to far away and past
// the sides of the view, so that some triangles are clipped, some culled
// (the waves turn some away), some rejected, most drawn.
std::vector<Vertex> GridVertices() {
    std::vector<Vertex> vertices;
    for (unsigned j = 0; j <= kCellsY; ++j) {
        for (unsigned i = 0; i <= kCellsX; ++i) {
            const float u = float(i) / kCellsX, v = float(j) / kCellsY;
            const float x = -3.0f + 6.0f * u;
            const float z = 0.3f + 6.0f * v;
            const float y = -0.8f + 0.35f * std::sin(13.0f * u) * std::cos(7.0f * v);
            vertices.push_back({x, y, z, 0.3f * std::cos(13.0f * u), 1.0f, -0.2f});
        }
    }
    return vertices;
}

std::vector<uint32_t> GridIndices() {
    std::vector<uint32_t> indices;
    const unsigned columns = kCellsX + 1;
    for (unsigned j = 0; j < kCellsY; ++j) {
        for (unsigned i = 0; i < kCellsX; ++i) {
            const uint32_t a = j * columns + i, b = a + 1, c = a + columns, d = c + 1;
            // Alternate windings row by row, so CCW culling drops some.
            if (j % 5 == 3) {
                indices.insert(indices.end(), {a, b, c, b, d, c});
            } else {
                indices.insert(indices.end(), {a, c, b, b, c, d});
            }
        }
    }
    return indices;
}

void SetUpState(IDirect3DDevice9* device, DWORD fillMode, BOOL clipping) {
    D3DMATRIX identity{};
    identity._11 = identity._22 = identity._33 = identity._44 = 1.0f;
    ASSERT_EQ(device->SetTransform(D3DTS_WORLD, &identity), D3D_OK);
    ASSERT_EQ(device->SetTransform(D3DTS_VIEW, &identity), D3D_OK);
    // A left-handed perspective projection, near 1, far 20, 60 degrees.
    const float yScale = 1.0f / std::tan(3.14159265f / 6.0f), xScale = yScale * kHeight / kWidth;
    D3DMATRIX projection{};
    projection._11 = xScale;
    projection._22 = yScale;
    projection._33 = 20.0f / 19.0f;
    projection._34 = 1.0f;
    projection._43 = -20.0f / 19.0f;
    ASSERT_EQ(device->SetTransform(D3DTS_PROJECTION, &projection), D3D_OK);

    D3DMATERIAL9 material{};
    material.Diffuse = Color(0.7f, 0.6f, 0.5f);
    material.Ambient = Color(0.3f, 0.3f, 0.3f);
    material.Specular = Color(0.9f, 0.9f, 0.9f);
    material.Power = 12.0f;
    ASSERT_EQ(device->SetMaterial(&material), D3D_OK);
    D3DLIGHT9 directional{};
    directional.Type = D3DLIGHT_DIRECTIONAL;
    directional.Diffuse = Color(0.6f, 0.6f, 0.6f);
    directional.Specular = Color(0.4f, 0.4f, 0.4f);
    directional.Direction = D3DVECTOR{0.2f, -1.0f, 0.5f};
    D3DLIGHT9 point{};
    point.Type = D3DLIGHT_POINT;
    point.Diffuse = Color(1.0f, 0.5f, 0.2f);
    point.Specular = Color(1.0f, 1.0f, 1.0f);
    point.Position = D3DVECTOR{0.5f, 0.5f, 2.5f};
    point.Range = 30.0f;
    point.Attenuation0 = 0.3f;
    point.Attenuation1 = 0.4f;
    ASSERT_EQ(device->SetLight(0, &directional), D3D_OK);
    ASSERT_EQ(device->SetLight(1, &point), D3D_OK);
    ASSERT_EQ(device->LightEnable(0, TRUE), D3D_OK);
    ASSERT_EQ(device->LightEnable(1, TRUE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_LIGHTING, TRUE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_SPECULARENABLE, TRUE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_AMBIENT, 0x00303030), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_ZENABLE, D3DZB_TRUE), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_CULLMODE, D3DCULL_CCW), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_FILLMODE, fillMode), D3D_OK);
    ASSERT_EQ(device->SetRenderState(D3DRS_CLIPPING, clipping), D3D_OK);
}

// Renders the grid with `threads` threads; `observed` sets a draw observer,
// which makes the device build and draw the draw serially in one piece.
Rendered RenderGrid(bool observed, unsigned threads, DWORD fillMode, BOOL clipping) {
    soft9::WorkerPool::Instance().SetThreadCount(threads);
    DeviceFixture f(kWidth, kHeight, D3DFMT_A8R8G8B8, D3DFMT_D24S8);
    IDirect3DDevice9* device = f.device.get();
    size_t observedTriangles = 0;
    if (observed) {
        static_cast<soft9::Device*>(device)->SetDrawObserver(
            [&](const soft9::ScreenPrimitives& screen) { observedTriangles += screen.primitives.size(); });
    }
    Rendered out;
    SetUpState(device, fillMode, clipping);
    const std::vector<Vertex> vertices = GridVertices();
    const std::vector<uint32_t> indices = GridIndices();
    IDirect3DVertexBuffer9* vb = nullptr;
    IDirect3DIndexBuffer9* ib = nullptr;
    EXPECT_EQ(device->CreateVertexBuffer(UINT(vertices.size() * sizeof(Vertex)), 0, 0, D3DPOOL_MANAGED, &vb, nullptr),
              D3D_OK);
    EXPECT_EQ(device->CreateIndexBuffer(UINT(indices.size() * 4), 0, D3DFMT_INDEX32, D3DPOOL_MANAGED, &ib, nullptr),
              D3D_OK);
    if (!vb || !ib) return out;
    void* p = nullptr;
    EXPECT_EQ(vb->Lock(0, 0, &p, 0), D3D_OK);
    std::memcpy(p, vertices.data(), vertices.size() * sizeof(Vertex));
    vb->Unlock();
    EXPECT_EQ(ib->Lock(0, 0, &p, 0), D3D_OK);
    std::memcpy(p, indices.data(), indices.size() * 4);
    ib->Unlock();

    EXPECT_EQ(device->Clear(0, nullptr, D3DCLEAR_TARGET | D3DCLEAR_ZBUFFER, 0xff102030, 1.0f, 0), D3D_OK);
    EXPECT_EQ(device->SetFVF(D3DFVF_XYZ | D3DFVF_NORMAL), D3D_OK);
    EXPECT_EQ(device->SetStreamSource(0, vb, 0, sizeof(Vertex)), D3D_OK);
    EXPECT_EQ(device->SetIndices(ib), D3D_OK);
    EXPECT_EQ(device->BeginScene(), D3D_OK);
    EXPECT_EQ(device->DrawIndexedPrimitive(D3DPT_TRIANGLELIST, 0, 0, UINT(vertices.size()), 0,
                                           UINT(indices.size() / 3)),
              D3D_OK);
    EXPECT_EQ(device->EndScene(), D3D_OK);
    EXPECT_EQ(device->GetClipStatus(&out.clipStatus), D3D_OK);
    if (observed) {
        EXPECT_GT(observedTriangles, size_t(1000));
    }

    ComPtr<IDirect3DSurface9> copy = f.SystemMemorySurface(kWidth, kHeight, D3DFMT_A8R8G8B8);
    EXPECT_EQ(device->GetRenderTargetData(f.BackBuffer().get(), copy.get()), D3D_OK);
    D3DLOCKED_RECT locked{};
    EXPECT_EQ(copy->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    if (locked.pBits) {
        for (UINT y = 0; y < kHeight; ++y) {
            const uint8_t* row = static_cast<const uint8_t*>(locked.pBits) + size_t(y) * locked.Pitch;
            out.pixels.insert(out.pixels.end(), row, row + kWidth * 4);
        }
        copy->UnlockRect();
    }
    ib->Release();
    vb->Release();
    soft9::WorkerPool::Instance().SetThreadCount(0);
    return out;
}

// How many pixels differ from the clear colour: the scene must draw.
size_t DrawnPixels(const Rendered& image) {
    size_t drawn = 0;
    for (size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
        uint32_t pixel;
        std::memcpy(&pixel, &image.pixels[i], 4);
        drawn += pixel != 0xff102030u;
    }
    return drawn;
}

void ExpectSameAsSerial(DWORD fillMode, BOOL clipping = TRUE) {
    const Rendered serial = RenderGrid(true, 1, fillMode, clipping);
    ASSERT_EQ(serial.pixels.size(), size_t(kWidth) * kHeight * 4);
    EXPECT_GT(DrawnPixels(serial), size_t(kWidth) * kHeight / 10);
    for (unsigned threads : {1u, 2u, 4u}) {
        const Rendered pieces = RenderGrid(false, threads, fillMode, clipping);
        EXPECT_TRUE(pieces.pixels == serial.pixels) << threads << " threads";
        EXPECT_EQ(pieces.clipStatus.ClipUnion, serial.clipStatus.ClipUnion);
        EXPECT_EQ(pieces.clipStatus.ClipIntersection, serial.clipStatus.ClipIntersection);
    }
    // The near plane and the sides clip the grid (it starts at z = 0.3 and is
    // wider than the view): clipping took part.
    EXPECT_NE(serial.clipStatus.ClipUnion & D3DCS_FRONT, 0u);
    EXPECT_NE(serial.clipStatus.ClipUnion & (D3DCS_LEFT | D3DCS_RIGHT), 0u);
}

TEST(TrianglePiecesTest, SolidDrawMatchesTheSerialPathForEveryThreadCount) { ExpectSameAsSerial(D3DFILL_SOLID); }

TEST(TrianglePiecesTest, WireframeDrawMatchesTheSerialPathForEveryThreadCount) {
    ExpectSameAsSerial(D3DFILL_WIREFRAME);
}

// D3DRS_CLIPPING FALSE: nothing is clipped (the grid's near part is drawn
// in front of the near plane), the clip status is still accumulated.
TEST(TrianglePiecesTest, UnclippedDrawMatchesTheSerialPathForEveryThreadCount) {
    ExpectSameAsSerial(D3DFILL_SOLID, FALSE);
}

}  // namespace
