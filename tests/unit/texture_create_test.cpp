// CreateTexture: level chains, usages and pools, the invalid combinations.
#include "texture_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace texture_test;

class TextureCreateTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* dev() { return f.device.get(); }
    HRESULT Create(UINT w, UINT h, UINT levels, DWORD usage, D3DFORMAT format, D3DPOOL pool) {
        IDirect3DTexture9* texture = reinterpret_cast<IDirect3DTexture9*>(1);
        const HRESULT hr = dev()->CreateTexture(w, h, levels, usage, format, pool, &texture, nullptr);
        if (SUCCEEDED(hr)) {
            texture->Release();
        } else {
            EXPECT_EQ(texture, nullptr);
        }
        return hr;
    }
};

// Expected level count: floor(log2(max(w, h))) + 1, computed independently.
UINT ExpectedLevels(UINT w, UINT h) {
    UINT n = 1;
    for (UINT m = w > h ? w : h; m > 1; m /= 2) ++n;
    return n;
}

// Seed L5717-L5728 (spec D23): 256x256 with 5 levels is 256..16.
TEST_F(TextureCreateTest, SeedL5717FiveLevelChain) {
    auto t = MakeTexture(dev(), 256, 256, 5, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->GetLevelCount(), 5u);
    for (UINT level = 0; level < 5; ++level) {
        D3DSURFACE_DESC desc;
        ASSERT_EQ(t->GetLevelDesc(level, &desc), D3D_OK);
        EXPECT_EQ(desc.Width, 256u / (1u << level));
        EXPECT_EQ(desc.Height, 256u / (1u << level));
        EXPECT_EQ(desc.Type, D3DRTYPE_SURFACE);
        EXPECT_EQ(desc.Pool, D3DPOOL_SCRATCH);
        EXPECT_EQ(desc.Format, D3DFMT_A8R8G8B8);
    }
    D3DSURFACE_DESC desc;
    EXPECT_EQ(t->GetLevelDesc(5, &desc), D3DERR_INVALIDCALL);
}

TEST_F(TextureCreateTest, LevelsZeroIsTheFullChain) {
    const UINT sizes[][2] = {{256, 256}, {256, 128}, {4, 2}, {1, 1}, {7, 3}, {1, 300}};
    for (const auto& size : sizes) {
        auto t = MakeTexture(dev(), size[0], size[1], 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
        ASSERT_TRUE(t);
        const UINT levels = ExpectedLevels(size[0], size[1]);
        EXPECT_EQ(t->GetLevelCount(), levels);
        for (UINT level = 0; level < levels; ++level) {
            D3DSURFACE_DESC desc;
            ASSERT_EQ(t->GetLevelDesc(level, &desc), D3D_OK);
            EXPECT_EQ(desc.Width, std::max(1u, size[0] >> level));
            EXPECT_EQ(desc.Height, std::max(1u, size[1] >> level));
        }
    }
}

// Spec D23: 4x2 has at most 3 levels.
TEST_F(TextureCreateTest, SeedL5717TooManyLevelsFail) {
    EXPECT_EQ(Create(4, 2, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH), D3D_OK);
    EXPECT_EQ(Create(4, 2, 4, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
}

TEST_F(TextureCreateTest, InvalidArguments) {
    EXPECT_EQ(dev()->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH, nullptr, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(0, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(4, 0, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(4, 4, 1, 0, D3DFMT_UNKNOWN, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(4, 4, 1, 0, D3DFMT_INDEX16, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(4, 4, 1, 0, D3DFMT_VERTEXDATA, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL(7)), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(4, 4, 1, D3DUSAGE_POINTS, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    HANDLE shared = nullptr;
    IDirect3DTexture9* texture = nullptr;
    EXPECT_EQ(dev()->CreateTexture(4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH, &texture, &shared),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(texture, nullptr);
}

// The pool matrix: RENDERTARGET and DEPTHSTENCIL need D3DPOOL_DEFAULT,
// DYNAMIC is invalid in MANAGED, AUTOGENMIPMAP only in DEFAULT/MANAGED.
TEST_F(TextureCreateTest, UsageNeedsItsPool) {
    for (D3DPOOL pool : {D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM, D3DPOOL_SCRATCH}) {
        EXPECT_EQ(Create(16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, pool), D3DERR_INVALIDCALL) << pool;
        EXPECT_EQ(Create(16, 16, 1, D3DUSAGE_DEPTHSTENCIL, D3DFMT_D24S8, pool), D3DERR_INVALIDCALL) << pool;
    }
    EXPECT_EQ(Create(16, 16, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(16, 16, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(16, 16, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(16, 16, 1, D3DUSAGE_RENDERTARGET | D3DUSAGE_DEPTHSTENCIL, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT),
              D3DERR_INVALIDCALL);
}

TEST_F(TextureCreateTest, ScratchTakesAnyKnownFormatAndSize) {
    EXPECT_EQ(Create(5, 3, 0, 0, D3DFMT_DXT1, D3DPOOL_SCRATCH), D3D_OK);
    EXPECT_EQ(Create(4096, 4, 1, 0, D3DFMT_L8, D3DPOOL_SCRATCH), D3D_OK);
    EXPECT_EQ(Create(16, 16, 1, 0, D3DFMT_D24S8, D3DPOOL_SCRATCH), D3D_OK);
}

// DXT: levels below 4x4 still hold one block (8 bytes for DXT1, 16 for DXT5).
TEST_F(TextureCreateTest, DxtSmallLevelsHoldOneBlock) {
    auto t = MakeTexture(dev(), 8, 8, 0, 0, D3DFMT_DXT1, D3DPOOL_SCRATCH);
    ASSERT_TRUE(t);
    ASSERT_EQ(t->GetLevelCount(), 4u);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(t->LockRect(3, &locked, nullptr, 0), D3D_OK);  // 1x1
    ASSERT_NE(locked.pBits, nullptr);
    EXPECT_GE(locked.Pitch, 8);
    std::memset(locked.pBits, 0xab, 8);  // one whole block is writable
    EXPECT_EQ(t->UnlockRect(3), D3D_OK);
    ASSERT_EQ(t->LockRect(0, &locked, nullptr, 0), D3D_OK);  // 8x8: two blocks per row
    EXPECT_GE(locked.Pitch, 16);
    EXPECT_EQ(t->UnlockRect(0), D3D_OK);
}

TEST_F(TextureCreateTest, DeviceTexturesFollowCapsAndFormats) {
    TEXTURE_TEST_REQUIRE_DEVICE_TEXTURES(dev());
    const D3DCAPS9 caps = Caps(dev());
    EXPECT_EQ(Create(caps.MaxTextureWidth, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM), D3D_OK);
    EXPECT_EQ(Create(caps.MaxTextureWidth + 1, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    EXPECT_EQ(Create(1, caps.MaxTextureHeight + 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT), D3DERR_INVALIDCALL);
    for (D3DPOOL pool : {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM}) {
        const HRESULT check = f.d3d->CheckDeviceFormat(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, D3DFMT_A8R8G8B8, 0,
                                                       D3DRTYPE_TEXTURE, D3DFMT_INDEX32);
        EXPECT_TRUE(FAILED(check));
        EXPECT_EQ(Create(16, 16, 1, 0, D3DFMT_INDEX32, pool), D3DERR_INVALIDCALL);
        EXPECT_EQ(Create(16, 16, 0, 0, D3DFMT_A8R8G8B8, pool), D3D_OK);
    }
    if (SUCCEEDED(f.d3d->CheckDeviceFormat(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, D3DFMT_A8R8G8B8,
                                           D3DUSAGE_RENDERTARGET, D3DRTYPE_TEXTURE, D3DFMT_A8R8G8B8))) {
        auto rt = MakeTexture(dev(), 16, 16, 1, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
        ASSERT_TRUE(rt);
        D3DSURFACE_DESC desc;
        ASSERT_EQ(rt->GetLevelDesc(0, &desc), D3D_OK);
        EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_RENDERTARGET));
        EXPECT_EQ(desc.Pool, D3DPOOL_DEFAULT);
    }
}

// "If D3DUSAGE_AUTOGENMIPMAP is set, GetLevelCount returns 1"; Levels above 1
// are refused.
TEST_F(TextureCreateTest, AutoGenMipmapReportsOneLevel) {
    TEXTURE_TEST_REQUIRE_DEVICE_TEXTURES(dev());
    EXPECT_EQ(Create(16, 16, 2, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    auto t = MakeTexture(dev(), 16, 16, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->GetLevelCount(), 1u);
    IDirect3DSurface9* level = nullptr;
    EXPECT_EQ(t->GetSurfaceLevel(1, &level), D3DERR_INVALIDCALL);
    EXPECT_EQ(level, nullptr);
}

}  // namespace
