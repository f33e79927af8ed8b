// UpdateSurface, StretchRect and ColorFill on texture levels: the rows of
// their reference pages' tables that involve textures. Texture levels in
// D3DPOOL_DEFAULT are not lockable, so pixels are read back through a
// lockable render target (StretchRect) or GetRenderTargetData.
#include "copy_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace copy_test;
using device_test::DeviceFixture;

class CopyTextureLevelsTest : public ::testing::Test {
protected:
    DeviceFixture f{64, 48, D3DFMT_X8R8G8B8};
    IDirect3DDevice9* device = f.device.get();

    ComPtr<IDirect3DTexture9> Texture(UINT size, DWORD usage, D3DPOOL pool) {
        IDirect3DTexture9* texture = nullptr;
        EXPECT_EQ(device->CreateTexture(size, size, 1, usage, D3DFMT_A8R8G8B8, pool, &texture, nullptr), D3D_OK);
        return ComPtr<IDirect3DTexture9>(texture);
    }
    static ComPtr<IDirect3DSurface9> Level(IDirect3DTexture9* texture) {
        IDirect3DSurface9* level = nullptr;
        EXPECT_EQ(texture->GetSurfaceLevel(0, &level), D3D_OK);
        return ComPtr<IDirect3DSurface9>(level);
    }
};

TEST_F(CopyTextureLevelsTest, UpdateSurfaceFromSystemMemoryTextureToDefaultTexture) {
    auto sysTexture = Texture(16, 0, D3DPOOL_SYSTEMMEM);
    auto defTexture = Texture(16, 0, D3DPOOL_DEFAULT);
    if (!sysTexture || !defTexture) GTEST_SKIP() << "textures not available";
    auto sys = Level(sysTexture.get());
    auto def = Level(defTexture.get());
    const Pixels p = Fill(sys.get(), 4, 1);
    ASSERT_EQ(device->UpdateSurface(sys.get(), nullptr, def.get(), nullptr), D3D_OK);
    // Non-render-target texture levels are StretchRect sources
    // (D3DDEVCAPS2_CAN_STRETCHRECT_FROM_TEXTURES) but never destinations.
    auto rt = Target(device, 16, 16, D3DFMT_A8R8G8B8);
    ASSERT_EQ(device->StretchRect(def.get(), nullptr, rt.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(Read(rt.get(), 4).values, p.values);
    EXPECT_EQ(device->StretchRect(rt.get(), nullptr, def.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
    // ColorFill takes render-target texture levels only.
    EXPECT_EQ(device->ColorFill(def.get(), nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(device->ColorFill(sys.get(), nullptr, 0), D3DERR_INVALIDCALL);
    // A system-memory level is no StretchRect source.
    EXPECT_EQ(device->StretchRect(sys.get(), nullptr, rt.get(), nullptr, D3DTEXF_NONE), D3DERR_INVALIDCALL);
}

TEST_F(CopyTextureLevelsTest, RenderTargetTextureLevelsTakeStretchRectAndColorFill) {
    auto rtTexture = Texture(8, D3DUSAGE_RENDERTARGET, D3DPOOL_DEFAULT);
    if (!rtTexture) GTEST_SKIP() << "render target textures not available";
    auto level = Level(rtTexture.get());
    auto src = Target(device, 16, 16, D3DFMT_A8R8G8B8);
    const Pixels s = Fill(src.get(), 4, 2);
    auto back = Offscreen(device, 8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    // 16x16 -> 8x8 POINT: texel (2x, 2y) + (1, 1), the one under each center.
    ASSERT_EQ(device->StretchRect(src.get(), nullptr, level.get(), nullptr, D3DTEXF_POINT), D3D_OK);
    ASSERT_EQ(device->GetRenderTargetData(level.get(), back.get()), D3D_OK);
    const Pixels got = Read(back.get(), 4);
    for (UINT y = 0; y < 8; ++y) {
        for (UINT x = 0; x < 8; ++x) EXPECT_EQ(got.At(x, y), s.At(2 * x + 1, 2 * y + 1)) << x << "," << y;
    }
    const RECT rect = {2, 2, 6, 5};
    ASSERT_EQ(device->ColorFill(level.get(), &rect, 0x80112233u), D3D_OK);
    ASSERT_EQ(device->GetRenderTargetData(level.get(), back.get()), D3D_OK);
    const Pixels filled = Read(back.get(), 4);
    for (UINT y = 0; y < 8; ++y) {
        for (UINT x = 0; x < 8; ++x) {
            const bool inside = x >= 2 && x < 6 && y >= 2 && y < 5;
            EXPECT_EQ(filled.At(x, y), inside ? 0x80112233u : got.At(x, y)) << x << "," << y;
        }
    }
    // A render-target texture level is a source too.
    auto dst = Target(device, 8, 8, D3DFMT_A8R8G8B8);
    ASSERT_EQ(device->StretchRect(level.get(), nullptr, dst.get(), nullptr, D3DTEXF_NONE), D3D_OK);
    EXPECT_EQ(Read(dst.get(), 4).values, filled.values);
}

}  // namespace
