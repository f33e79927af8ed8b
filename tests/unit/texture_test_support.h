// Helpers for the texture tests: a device fixture, and whether the device's
// caps let a test create textures outside D3DPOOL_SCRATCH (the caps that
// allow it are raised by the formats work of issue 3; until they are,
// those tests skip).
#pragma once

#include "device_test_support.h"

namespace texture_test {

using namespace device_test;

inline D3DCAPS9 Caps(IDirect3DDevice9* device) {
    D3DCAPS9 caps{};
    EXPECT_EQ(device->GetDeviceCaps(&caps), D3D_OK);
    return caps;
}

// Device textures of 256x256 A8R8G8B8 with mipmaps can be made.
inline bool DeviceTexturesAvailable(IDirect3DDevice9* device) {
    const D3DCAPS9 caps = Caps(device);
    return caps.MaxTextureWidth >= 256 && caps.MaxTextureHeight >= 256 &&
           (caps.TextureCaps & D3DPTEXTURECAPS_MIPMAP);
}

#define TEXTURE_TEST_REQUIRE_DEVICE_TEXTURES(device)                                   \
    do {                                                                               \
        if (!texture_test::DeviceTexturesAvailable(device))                            \
            GTEST_SKIP() << "device caps do not allow textures yet (MaxTextureWidth)"; \
    } while (0)

inline ComPtr<IDirect3DTexture9> MakeTexture(IDirect3DDevice9* device, UINT w, UINT h, UINT levels, DWORD usage,
                                             D3DFORMAT format, D3DPOOL pool) {
    IDirect3DTexture9* texture = nullptr;
    EXPECT_EQ(device->CreateTexture(w, h, levels, usage, format, pool, &texture, nullptr), D3D_OK);
    return ComPtr<IDirect3DTexture9>(texture);
}

}  // namespace texture_test
