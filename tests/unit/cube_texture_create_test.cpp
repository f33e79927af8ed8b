// CreateCubeTexture: faces, levels, locks, counting through the container.
#include "texture_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace texture_test;

TEST(CubeTextureCreate, FacesLevelsAndLocks) {
    DeviceFixture f;
    IDirect3DCubeTexture9* cube = nullptr;
    EXPECT_EQ(f.device->CreateCubeTexture(0, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube, nullptr),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(f.device->CreateCubeTexture(16, 0, D3DUSAGE_RENDERTARGET, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube,
                                          nullptr),
              D3DERR_INVALIDCALL);
    ASSERT_EQ(f.device->CreateCubeTexture(16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, &cube, nullptr), D3D_OK);
    ComPtr<IDirect3DCubeTexture9> owner(cube);
    EXPECT_EQ(cube->GetLevelCount(), 5u);
    EXPECT_EQ(cube->GetType(), D3DRTYPE_CUBETEXTURE);
    D3DSURFACE_DESC desc;
    ASSERT_EQ(cube->GetLevelDesc(4, &desc), D3D_OK);
    EXPECT_EQ(desc.Width, 1u);
    EXPECT_EQ(cube->GetLevelDesc(5, &desc), D3DERR_INVALIDCALL);
    IDirect3DSurface9* face = nullptr;
    ASSERT_EQ(cube->GetCubeMapSurface(D3DCUBEMAP_FACE_NEGATIVE_Z, 1, &face), D3D_OK);
    EXPECT_EQ(RefCount(cube), 2u);
    IDirect3DCubeTexture9* container = nullptr;
    ASSERT_EQ(face->GetContainer(IID_IDirect3DCubeTexture9, reinterpret_cast<void**>(&container)), D3D_OK);
    EXPECT_EQ(container, cube);
    container->Release();
    face->Release();
    EXPECT_EQ(RefCount(cube), 1u);
    EXPECT_EQ(cube->GetCubeMapSurface(D3DCUBEMAP_FACES(6), 0, &face), D3DERR_INVALIDCALL);
    EXPECT_EQ(face, nullptr);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(cube->LockRect(D3DCUBEMAP_FACE_POSITIVE_Y, 0, &locked, nullptr, 0), D3D_OK);
    EXPECT_GE(locked.Pitch, 64);
    EXPECT_EQ(cube->LockRect(D3DCUBEMAP_FACE_POSITIVE_Y, 0, &locked, nullptr, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(cube->LockRect(D3DCUBEMAP_FACE_NEGATIVE_Y, 0, &locked, nullptr, 0), D3D_OK);  // other face
    EXPECT_EQ(cube->UnlockRect(D3DCUBEMAP_FACE_NEGATIVE_Y, 0), D3D_OK);
    EXPECT_EQ(cube->UnlockRect(D3DCUBEMAP_FACE_POSITIVE_Y, 0), D3D_OK);
    EXPECT_EQ(cube->UnlockRect(D3DCUBEMAP_FACE_POSITIVE_Y, 0), D3DERR_INVALIDCALL);
    EXPECT_EQ(cube->AddDirtyRect(D3DCUBEMAP_FACE_POSITIVE_X, nullptr), D3D_OK);
    EXPECT_EQ(cube->AddDirtyRect(D3DCUBEMAP_FACES(6), nullptr), D3DERR_INVALIDCALL);
}

TEST(CubeTextureCreate, UpdateCopiesEveryFace) {
    DeviceFixture f;
    IDirect3DCubeTexture9* src = nullptr;
    IDirect3DCubeTexture9* dst = nullptr;
    ASSERT_EQ(f.device->CreateCubeTexture(4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM, &src, nullptr), D3D_OK);
    ASSERT_EQ(f.device->CreateCubeTexture(4, 1, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &dst, nullptr),
              D3D_OK);
    ComPtr<IDirect3DCubeTexture9> a(src), b(dst);
    for (int face = 0; face < 6; ++face) {
        D3DLOCKED_RECT locked;
        ASSERT_EQ(src->LockRect(D3DCUBEMAP_FACES(face), 0, &locked, nullptr, 0), D3D_OK);
        *static_cast<DWORD*>(locked.pBits) = 0x01010101u * DWORD(face + 1);
        src->UnlockRect(D3DCUBEMAP_FACES(face), 0);
    }
    ASSERT_EQ(f.device->UpdateTexture(src, dst), D3D_OK);
    for (int face = 0; face < 6; ++face) {
        D3DLOCKED_RECT locked;
        ASSERT_EQ(dst->LockRect(D3DCUBEMAP_FACES(face), 0, &locked, nullptr, D3DLOCK_READONLY), D3D_OK);
        EXPECT_EQ(*static_cast<DWORD*>(locked.pBits), 0x01010101u * DWORD(face + 1));
        dst->UnlockRect(D3DCUBEMAP_FACES(face), 0);
    }
}

}  // namespace
