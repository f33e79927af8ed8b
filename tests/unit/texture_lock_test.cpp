// Texture levels: reference counting through the container, locking rules
// per pool, private data, LOD and priority.
#include "texture_test_support.h"

#include "api/base_texture.h"

#include <gtest/gtest.h>

namespace {

using namespace texture_test;

class TextureLockTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* dev() { return f.device.get(); }
};

TEST_F(TextureLockTest, LevelsCountThroughTheTexture) {
    auto t = MakeTexture(dev(), 16, 16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
    ASSERT_TRUE(t);
    EXPECT_EQ(RefCount(t.get()), 1u);
    IDirect3DSurface9* level = nullptr;
    ASSERT_EQ(t->GetSurfaceLevel(2, &level), D3D_OK);
    EXPECT_EQ(RefCount(t.get()), 2u);
    EXPECT_EQ(level->AddRef(), 3u);
    EXPECT_EQ(level->Release(), 2u);
    IDirect3DTexture9* container = nullptr;
    ASSERT_EQ(level->GetContainer(IID_IDirect3DTexture9, reinterpret_cast<void**>(&container)), D3D_OK);
    EXPECT_EQ(container, t.get());
    container->Release();
    IDirect3DDevice9* notContainer = nullptr;
    EXPECT_EQ(level->GetContainer(IID_IDirect3DDevice9, reinterpret_cast<void**>(&notContainer)), E_NOINTERFACE);
    D3DSURFACE_DESC desc;
    ASSERT_EQ(level->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Width, 4u);
    EXPECT_EQ(desc.Pool, D3DPOOL_SCRATCH);
    // The level outlives the application's texture reference.
    IDirect3DTexture9* raw = t.release();
    EXPECT_EQ(raw->Release(), 1u);
    EXPECT_EQ(level->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(level->Release(), 0u);
}

TEST_F(TextureLockTest, LevelIndexOutOfRange) {
    auto t = MakeTexture(dev(), 8, 8, 2, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
    IDirect3DSurface9* level = reinterpret_cast<IDirect3DSurface9*>(1);
    EXPECT_EQ(t->GetSurfaceLevel(2, &level), D3DERR_INVALIDCALL);
    EXPECT_EQ(level, nullptr);
    D3DLOCKED_RECT locked;
    EXPECT_EQ(t->LockRect(2, &locked, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(t->UnlockRect(2), D3DERR_INVALIDCALL);
}

TEST_F(TextureLockTest, LockRectPitchSubRectsAndDoubleLock) {
    auto t = MakeTexture(dev(), 32, 16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    ASSERT_TRUE(t);
    D3DLOCKED_RECT whole, part;
    ASSERT_EQ(t->LockRect(1, &whole, nullptr, 0), D3D_OK);
    EXPECT_GE(whole.Pitch, 16 * 4);
    EXPECT_EQ(t->LockRect(1, &part, nullptr, 0), D3DERR_INVALIDCALL);  // double lock
    ASSERT_EQ(t->UnlockRect(1), D3D_OK);
    EXPECT_EQ(t->UnlockRect(1), D3DERR_INVALIDCALL);  // not locked
    const RECT rect = {2, 3, 6, 8};
    ASSERT_EQ(t->LockRect(1, &part, &rect, 0), D3D_OK);
    EXPECT_EQ(static_cast<BYTE*>(part.pBits) - static_cast<BYTE*>(whole.pBits), 3 * whole.Pitch + 2 * 4);
    ASSERT_EQ(t->UnlockRect(1), D3D_OK);
    const RECT outside = {0, 0, 17, 8};  // level 1 is 16x8
    EXPECT_EQ(t->LockRect(1, &part, &outside, 0), D3DERR_INVALIDCALL);
    const RECT empty = {4, 4, 4, 6};
    EXPECT_EQ(t->LockRect(1, &part, &empty, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(t->LockRect(1, nullptr, nullptr, 0), D3DERR_INVALIDCALL);
}

// Partial-block DXT locks: refused in D3DPOOL_DEFAULT, allowed elsewhere.
TEST_F(TextureLockTest, PartialBlockDxtLocksPerPool) {
    const RECT partial = {1, 1, 3, 3};
    const RECT whole = {4, 4, 8, 8};
    D3DLOCKED_RECT locked;
    for (D3DPOOL pool : {D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM, D3DPOOL_SCRATCH}) {
        auto t = MakeTexture(dev(), 16, 16, 1, 0, D3DFMT_DXT1, pool);
        ASSERT_TRUE(t);
        EXPECT_EQ(t->LockRect(0, &locked, &partial, 0), D3D_OK) << pool;
        EXPECT_EQ(t->UnlockRect(0), D3D_OK);
    }
    auto dynamic = MakeTexture(dev(), 16, 16, 1, D3DUSAGE_DYNAMIC, D3DFMT_DXT1, D3DPOOL_DEFAULT);
    ASSERT_TRUE(dynamic);
    EXPECT_EQ(dynamic->LockRect(0, &locked, &partial, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(locked.pBits, nullptr);
    EXPECT_EQ(dynamic->LockRect(0, &locked, &whole, 0), D3D_OK);
    EXPECT_EQ(dynamic->UnlockRect(0), D3D_OK);
}

// D3DPOOL_DEFAULT textures lock only when dynamic.
TEST_F(TextureLockTest, DefaultPoolLocksOnlyWhenDynamic) {
    auto t = MakeTexture(dev(), 16, 16, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    ASSERT_TRUE(t);
    D3DLOCKED_RECT locked;
    EXPECT_EQ(t->LockRect(0, &locked, nullptr, 0), D3DERR_INVALIDCALL);
    auto d = MakeTexture(dev(), 16, 16, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->LockRect(0, &locked, nullptr, D3DLOCK_DISCARD), D3D_OK);
    EXPECT_EQ(d->UnlockRect(0), D3D_OK);
}

TEST_F(TextureLockTest, LodPriorityTypeAndPrivateData) {
    auto managed = MakeTexture(dev(), 16, 16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
    auto system = MakeTexture(dev(), 16, 16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    ASSERT_TRUE(managed && system);
    EXPECT_EQ(managed->SetLOD(2), 0u);
    EXPECT_EQ(managed->GetLOD(), 2u);
    EXPECT_EQ(managed->SetLOD(100), 2u);
    EXPECT_EQ(managed->GetLOD(), 4u);  // clamped to the last of 5 levels
    EXPECT_EQ(system->SetLOD(2), 0u);
    EXPECT_EQ(system->GetLOD(), 0u);
    EXPECT_EQ(managed->SetPriority(7), 0u);
    EXPECT_EQ(managed->GetPriority(), 7u);
    EXPECT_EQ(system->SetPriority(7), 0u);
    EXPECT_EQ(system->GetPriority(), 0u);
    EXPECT_EQ(managed->GetType(), D3DRTYPE_TEXTURE);
    managed->PreLoad();
    EXPECT_EQ(managed->GetAutoGenFilterType(), D3DTEXF_NONE);
    EXPECT_EQ(managed->SetAutoGenFilterType(D3DTEXF_POINT), D3D_OK);  // no effect, no failure
    const GUID guid = {0x12345678, 0x1234, 0x1234, {1, 2, 3, 4, 5, 6, 7, 8}};
    const DWORD value = 0xdeadbeef;
    ASSERT_EQ(managed->SetPrivateData(guid, &value, sizeof value, 0), D3D_OK);
    DWORD out = 0, size = 2;
    EXPECT_EQ(managed->GetPrivateData(guid, &out, &size), D3DERR_MOREDATA);
    EXPECT_EQ(size, sizeof value);
    EXPECT_EQ(managed->GetPrivateData(guid, &out, &size), D3D_OK);
    EXPECT_EQ(out, value);
    EXPECT_EQ(managed->FreePrivateData(guid), D3D_OK);
    EXPECT_EQ(managed->GetPrivateData(guid, &out, &size), D3DERR_NOTFOUND);
    // D3DSPD_IUNKNOWN keeps a reference.
    const ULONG before = RefCount(system.get());
    ASSERT_EQ(managed->SetPrivateData(guid, system.get(), sizeof(IUnknown*), D3DSPD_IUNKNOWN), D3D_OK);
    EXPECT_EQ(RefCount(system.get()), before + 1);
    EXPECT_EQ(managed->FreePrivateData(guid), D3D_OK);
    EXPECT_EQ(RefCount(system.get()), before);
    IUnknown* unknown = nullptr;
    ASSERT_EQ(managed->QueryInterface(IID_IDirect3DBaseTexture9, reinterpret_cast<void**>(&unknown)), S_OK);
    EXPECT_EQ(unknown, static_cast<IUnknown*>(managed.get()));
    unknown->Release();
}

TEST_F(TextureLockTest, AutoGenRegeneratesSubLevelsWithABoxFilter) {
    auto t = MakeTexture(dev(), 4, 4, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->GetAutoGenFilterType(), D3DTEXF_LINEAR);
    EXPECT_EQ(t->SetAutoGenFilterType(D3DTEXF_NONE), D3DERR_INVALIDCALL);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(t->LockRect(0, &locked, nullptr, 0), D3D_OK);
    // Top-left 2x2 quad: red channel 10, 20, 30, 41 -> average 25.25 -> 25.
    const DWORD quad[4] = {0xff0a0000, 0xff140000, 0xff1e0000, 0xff290000};
    for (int y = 0; y < 4; ++y) {
        auto* row = reinterpret_cast<DWORD*>(static_cast<BYTE*>(locked.pBits) + y * locked.Pitch);
        for (int x = 0; x < 4; ++x) row[x] = (x < 2 && y < 2) ? quad[y * 2 + x] : 0xff000000;
    }
    ASSERT_EQ(t->UnlockRect(0), D3D_OK);
    t->GenerateMipSubLevels();
    EXPECT_EQ(t->GetLevelCount(), 1u);
    // The sub-levels are internal: read them through the implementation.
    soft9::TextureBase* impl = soft9::TextureBase::FromInterface(t.get());
    ASSERT_NE(impl, nullptr);
    const soft9::LevelMemory level1 = impl->Level(0, 1);
    ASSERT_EQ(level1.width, 2u);
    DWORD texel = 0;
    std::memcpy(&texel, level1.data, 4);
    EXPECT_EQ(texel, 0xff000000u | (((10u + 20u + 30u + 41u + 2u) / 4u) << 16));
    std::memcpy(&texel, level1.data + 4, 4);
    EXPECT_EQ(texel, 0xff000000u);
    const soft9::LevelMemory level2 = impl->Level(0, 2);
    std::memcpy(&texel, level2.data, 4);
    // Level 2 averages level 1's (25, 0, 0, 0) red values: (25 + 2) / 4 = 6.
    EXPECT_EQ(texel, 0xff000000u | (((25u + 0u + 0u + 0u + 2u) / 4u) << 16));
}

}  // namespace
