// UpdateSurface into a texture level marks it dirty: "The destination
// surface of IDirect3DDevice9::UpdateSurface is also marked dirty
// automatically" (IDirect3DTexture9::AddDirtyRect), with dirty regions kept
// on level 0 ("for sublevels, it is assumed that the corresponding (scaled)
// rectangle ... is also dirty").
//
// The destination of UpdateSurface is always in D3DPOOL_DEFAULT, and
// UpdateTexture reads only its (SYSTEMMEM) source's dirty regions, so no
// public call observes these regions: the tests read them through the
// implementation (TextureBase::DirtyBoxes).
#include "copy_test_support.h"
#include "texture_test_support.h"

#include "api/base_texture.h"

#include <gtest/gtest.h>

#include <cstring>

namespace {

using namespace copy_test;
using device_test::DeviceFixture;

class UpdateSurfaceDirtyTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* dev() { return f.device.get(); }
};

bool SameBox(const D3DBOX& a, const D3DBOX& b) {
    return a.Left == b.Left && a.Top == b.Top && a.Right == b.Right && a.Bottom == b.Bottom && a.Front == b.Front &&
           a.Back == b.Back;
}

ComPtr<IDirect3DSurface9> Level(IDirect3DTexture9* texture, UINT level) {
    IDirect3DSurface9* surface = nullptr;
    EXPECT_EQ(texture->GetSurfaceLevel(level, &surface), D3D_OK);
    return ComPtr<IDirect3DSurface9>(surface);
}

TEST_F(UpdateSurfaceDirtyTest, MarksTheWrittenRectangleOfLevelZero) {
    auto t = texture_test::MakeTexture(dev(), 16, 16, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    ASSERT_TRUE(t);
    soft9::TextureBase* impl = soft9::TextureBase::FromInterface(t.get());
    ASSERT_NE(impl, nullptr);
    EXPECT_TRUE(impl->WholeDirty(0));  // a new texture is entirely dirty
    impl->ClearDirty();
    ASSERT_FALSE(impl->WholeDirty(0));
    ASSERT_TRUE(impl->DirtyBoxes(0).empty());

    auto src = Offscreen(dev(), 8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    const RECT from = {1, 2, 6, 5};
    const POINT at = {9, 10};
    auto top = Level(t.get(), 0);
    ASSERT_EQ(dev()->UpdateSurface(src.get(), &from, top.get(), &at), D3D_OK);
    ASSERT_EQ(impl->DirtyBoxes(0).size(), 1u);
    EXPECT_TRUE(SameBox(impl->DirtyBoxes(0)[0], D3DBOX{9, 10, 14, 13, 0, 1}));

    // A refused call marks nothing.
    const POINT outside = {14, 14};
    EXPECT_EQ(dev()->UpdateSurface(src.get(), &from, top.get(), &outside), D3DERR_INVALIDCALL);
    EXPECT_EQ(impl->DirtyBoxes(0).size(), 1u);
}

TEST_F(UpdateSurfaceDirtyTest, SubLevelRectanglesAreScaledToLevelZero) {
    auto t = texture_test::MakeTexture(dev(), 16, 16, 3, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    ASSERT_TRUE(t);
    soft9::TextureBase* impl = soft9::TextureBase::FromInterface(t.get());
    impl->ClearDirty();
    auto src = Offscreen(dev(), 4, 4, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    const RECT from = {0, 0, 2, 1};
    const POINT at = {1, 3};  // level 2 is 4x4
    auto level2 = Level(t.get(), 2);
    ASSERT_EQ(dev()->UpdateSurface(src.get(), &from, level2.get(), &at), D3D_OK);
    ASSERT_EQ(impl->DirtyBoxes(0).size(), 1u);
    // Level-2 texels (1..3, 3..4) cover level-0 texels (4..12, 12..16).
    EXPECT_TRUE(SameBox(impl->DirtyBoxes(0)[0], D3DBOX{4, 12, 12, 16, 0, 1}));
}

TEST_F(UpdateSurfaceDirtyTest, CubeFacesAreMarkedSeparately) {
    IDirect3DCubeTexture9* raw = nullptr;
    ASSERT_EQ(dev()->CreateCubeTexture(8, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &raw, nullptr), D3D_OK);
    ComPtr<IDirect3DCubeTexture9> cube(raw);
    soft9::TextureBase* impl = soft9::TextureBase::FromInterface(cube.get());
    ASSERT_NE(impl, nullptr);
    impl->ClearDirty();
    IDirect3DSurface9* face = nullptr;
    ASSERT_EQ(cube->GetCubeMapSurface(D3DCUBEMAP_FACE_NEGATIVE_Y, 0, &face), D3D_OK);
    ComPtr<IDirect3DSurface9> faceSurface(face);
    auto src = Offscreen(dev(), 8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    ASSERT_EQ(dev()->UpdateSurface(src.get(), nullptr, faceSurface.get(), nullptr), D3D_OK);
    for (UINT f = 0; f < 6; ++f) {
        if (f == UINT(D3DCUBEMAP_FACE_NEGATIVE_Y)) {
            ASSERT_EQ(impl->DirtyBoxes(f).size(), 1u);
            EXPECT_TRUE(SameBox(impl->DirtyBoxes(f)[0], D3DBOX{0, 0, 8, 8, 0, 1}));
        } else {
            EXPECT_TRUE(impl->DirtyBoxes(f).empty()) << f;
            EXPECT_FALSE(impl->WholeDirty(f)) << f;
        }
    }
}

TEST_F(UpdateSurfaceDirtyTest, PlainSurfacesHaveNoTexture) {
    auto src = Offscreen(dev(), 8, 8, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    auto dst = Offscreen(dev(), 8, 8, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    EXPECT_EQ(dev()->UpdateSurface(src.get(), nullptr, dst.get(), nullptr), D3D_OK);
}

TEST_F(UpdateSurfaceDirtyTest, LevelZeroOfAnAutoGenTextureRegeneratesItsSubLevels) {
    auto t = texture_test::MakeTexture(dev(), 2, 2, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    ASSERT_TRUE(t);
    auto src = Offscreen(dev(), 2, 2, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    const DWORD texels[4] = {0xff100000u, 0xff200000u, 0xff300000u, 0xff410000u};
    D3DLOCKED_RECT locked;
    ASSERT_EQ(src->LockRect(&locked, nullptr, 0), D3D_OK);
    for (int i = 0; i < 4; ++i) {
        std::memcpy(static_cast<uint8_t*>(locked.pBits) + (i / 2) * locked.Pitch + (i % 2) * 4, &texels[i], 4);
    }
    ASSERT_EQ(src->UnlockRect(), D3D_OK);
    auto top = Level(t.get(), 0);
    ASSERT_EQ(dev()->UpdateSurface(src.get(), nullptr, top.get(), nullptr), D3D_OK);
    soft9::TextureBase* impl = soft9::TextureBase::FromInterface(t.get());
    DWORD texel = 0;
    std::memcpy(&texel, impl->Level(0, 1).data, 4);
    EXPECT_EQ(texel, 0xff000000u | ((0x10u + 0x20u + 0x30u + 0x41u + 2u) / 4u) << 16);
}

}  // namespace
