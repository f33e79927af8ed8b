// CreateVolumeTexture and IDirect3DVolume9: levels, LockBox, counting.
#include "texture_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace texture_test;

TEST(VolumeTexture, LevelsBoxesAndCounts) {
    DeviceFixture f;
    IDirect3DVolumeTexture9* volume = nullptr;
    EXPECT_EQ(f.device->CreateVolumeTexture(8, 4, 2, 0, D3DUSAGE_AUTOGENMIPMAP, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED,
                                            &volume, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(f.device->CreateVolumeTexture(8, 4, 0, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(f.device->CreateVolumeTexture(8, 4, 2, 5, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume, nullptr),
              D3DERR_INVALIDCALL);
    const UINT maxExtent = Caps(f.device.get()).MaxVolumeExtent;
    EXPECT_EQ(f.device->CreateVolumeTexture(maxExtent + 1, 1, 1, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume,
                                            nullptr),
              D3DERR_INVALIDCALL);
    ASSERT_EQ(f.device->CreateVolumeTexture(8, 4, 2, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &volume, nullptr),
              D3D_OK);
    ComPtr<IDirect3DVolumeTexture9> owner(volume);
    EXPECT_EQ(volume->GetLevelCount(), 4u);  // 8x4x2, 4x2x1, 2x1x1, 1x1x1
    EXPECT_EQ(volume->GetType(), D3DRTYPE_VOLUMETEXTURE);
    D3DVOLUME_DESC desc;
    ASSERT_EQ(volume->GetLevelDesc(1, &desc), D3D_OK);
    EXPECT_EQ(desc.Width, 4u);
    EXPECT_EQ(desc.Height, 2u);
    EXPECT_EQ(desc.Depth, 1u);
    EXPECT_EQ(desc.Type, D3DRTYPE_VOLUME);
    EXPECT_EQ(desc.Pool, D3DPOOL_MANAGED);
    EXPECT_EQ(volume->GetLevelDesc(4, &desc), D3DERR_INVALIDCALL);

    IDirect3DVolume9* level = nullptr;
    ASSERT_EQ(volume->GetVolumeLevel(0, &level), D3D_OK);
    EXPECT_EQ(RefCount(volume), 2u);
    IDirect3DVolumeTexture9* container = nullptr;
    ASSERT_EQ(level->GetContainer(IID_IDirect3DVolumeTexture9, reinterpret_cast<void**>(&container)), D3D_OK);
    EXPECT_EQ(container, volume);
    container->Release();
    const GUID guid = {0x1, 0x2, 0x3, {4, 5, 6, 7, 8, 9, 10, 11}};
    const int value = 42;
    EXPECT_EQ(level->SetPrivateData(guid, &value, sizeof value, 0), D3D_OK);
    int out = 0;
    DWORD size = sizeof out;
    EXPECT_EQ(level->GetPrivateData(guid, &out, &size), D3D_OK);
    EXPECT_EQ(out, 42);

    D3DLOCKED_BOX whole, part;
    ASSERT_EQ(level->LockBox(&whole, nullptr, 0), D3D_OK);
    EXPECT_GE(whole.RowPitch, 8 * 4);
    EXPECT_GE(whole.SlicePitch, whole.RowPitch * 4);
    EXPECT_EQ(level->LockBox(&part, nullptr, 0), D3DERR_INVALIDCALL);  // double lock
    ASSERT_EQ(level->UnlockBox(), D3D_OK);
    EXPECT_EQ(level->UnlockBox(), D3DERR_INVALIDCALL);
    const D3DBOX box = {1, 2, 3, 4, 1, 2};
    ASSERT_EQ(volume->LockBox(0, &part, &box, 0), D3D_OK);
    EXPECT_EQ(static_cast<BYTE*>(part.pBits) - static_cast<BYTE*>(whole.pBits),
              whole.SlicePitch + 2 * whole.RowPitch + 1 * 4);
    ASSERT_EQ(volume->UnlockBox(0), D3D_OK);
    const D3DBOX outside = {0, 0, 8, 4, 0, 3};
    EXPECT_EQ(volume->LockBox(0, &part, &outside, 0), D3DERR_INVALIDCALL);
    const D3DBOX empty = {1, 1, 1, 2, 0, 1};
    EXPECT_EQ(volume->LockBox(0, &part, &empty, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(volume->LockBox(4, &part, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(volume->AddDirtyBox(nullptr), D3D_OK);
    EXPECT_EQ(volume->AddDirtyBox(&outside), D3DERR_INVALIDCALL);
    EXPECT_EQ(level->Release(), 1u);
}

TEST(VolumeTexture, UpdateCopiesDirtyBoxes) {
    DeviceFixture f;
    IDirect3DVolumeTexture9* src = nullptr;
    IDirect3DVolumeTexture9* dst = nullptr;
    ASSERT_EQ(f.device->CreateVolumeTexture(4, 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &src, nullptr),
              D3D_OK);
    ASSERT_EQ(f.device->CreateVolumeTexture(4, 4, 4, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &dst,
                                            nullptr),
              D3D_OK);
    ComPtr<IDirect3DVolumeTexture9> a(src), b(dst);
    ASSERT_EQ(f.device->UpdateTexture(src, dst), D3D_OK);  // clears the initial dirt
    D3DLOCKED_BOX locked;
    ASSERT_EQ(src->LockBox(0, &locked, nullptr, D3DLOCK_NO_DIRTY_UPDATE), D3D_OK);
    for (int z = 0; z < 4; ++z)
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x)
                reinterpret_cast<DWORD*>(static_cast<BYTE*>(locked.pBits) + z * locked.SlicePitch +
                                         y * locked.RowPitch)[x] = 0x77777777;
    src->UnlockBox(0);
    const D3DBOX box = {1, 1, 2, 2, 3, 4};
    ASSERT_EQ(src->AddDirtyBox(&box), D3D_OK);
    ASSERT_EQ(f.device->UpdateTexture(src, dst), D3D_OK);
    ASSERT_EQ(dst->LockBox(0, &locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    const auto at = [&](int x, int y, int z) {
        return reinterpret_cast<DWORD*>(static_cast<BYTE*>(locked.pBits) + z * locked.SlicePitch +
                                        y * locked.RowPitch)[x];
    };
    EXPECT_EQ(at(1, 1, 3), 0x77777777u);
    EXPECT_EQ(at(0, 1, 3), 0u);
    EXPECT_EQ(at(1, 1, 2), 0u);
    dst->UnlockBox(0);
}

}  // namespace
