// Helpers for the UpdateSurface, StretchRect and ColorFill tests: surfaces
// made in one line, whole-surface pixel writes and read-backs through
// LockRect (every surface these tests read is lockable: offscreen plain
// surfaces, render targets created lockable, lockable depth formats).
#pragma once

#include "device_test_support.h"

#include <cstdint>
#include <cstring>
#include <vector>

namespace copy_test {

using device_test::ComPtr;

inline ComPtr<IDirect3DSurface9> Offscreen(IDirect3DDevice9* device, UINT w, UINT h, D3DFORMAT format,
                                           D3DPOOL pool) {
    IDirect3DSurface9* surface = nullptr;
    EXPECT_EQ(device->CreateOffscreenPlainSurface(w, h, format, pool, &surface, nullptr), D3D_OK);
    return ComPtr<IDirect3DSurface9>(surface);
}

inline ComPtr<IDirect3DSurface9> Target(IDirect3DDevice9* device, UINT w, UINT h, D3DFORMAT format) {
    IDirect3DSurface9* surface = nullptr;
    EXPECT_EQ(device->CreateRenderTarget(w, h, format, D3DMULTISAMPLE_NONE, 0, TRUE, &surface, nullptr), D3D_OK);
    return ComPtr<IDirect3DSurface9>(surface);
}

inline ComPtr<IDirect3DSurface9> Depth(IDirect3DDevice9* device, UINT w, UINT h, D3DFORMAT format,
                                       BOOL discard = FALSE) {
    IDirect3DSurface9* surface = nullptr;
    EXPECT_EQ(device->CreateDepthStencilSurface(w, h, format, D3DMULTISAMPLE_NONE, 0, discard, &surface, nullptr),
              D3D_OK);
    return ComPtr<IDirect3DSurface9>(surface);
}

// The pixels of a surface with bytesPerPixel-byte pixels (1..8), as
// little-endian integers, row-major.
struct Pixels {
    UINT width = 0, height = 0;
    std::vector<uint64_t> values;
    uint64_t At(UINT x, UINT y) const { return values[size_t(y) * width + x]; }
    uint64_t& At(UINT x, UINT y) { return values[size_t(y) * width + x]; }
};

inline Pixels Read(IDirect3DSurface9* surface, UINT bytesPerPixel) {
    D3DSURFACE_DESC desc;
    EXPECT_EQ(surface->GetDesc(&desc), D3D_OK);
    Pixels out;
    out.width = desc.Width;
    out.height = desc.Height;
    out.values.assign(size_t(desc.Width) * desc.Height, 0);
    D3DLOCKED_RECT locked{};
    EXPECT_EQ(surface->LockRect(&locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    if (!locked.pBits) return out;
    for (UINT y = 0; y < desc.Height; ++y) {
        for (UINT x = 0; x < desc.Width; ++x) {
            uint64_t v = 0;
            std::memcpy(&v, static_cast<const uint8_t*>(locked.pBits) + size_t(y) * locked.Pitch + x * bytesPerPixel,
                        bytesPerPixel);
            out.At(x, y) = v;
        }
    }
    surface->UnlockRect();
    return out;
}

inline void Write(IDirect3DSurface9* surface, UINT bytesPerPixel, const Pixels& pixels) {
    D3DLOCKED_RECT locked{};
    ASSERT_EQ(surface->LockRect(&locked, nullptr, 0), D3D_OK);
    for (UINT y = 0; y < pixels.height; ++y) {
        for (UINT x = 0; x < pixels.width; ++x) {
            const uint64_t v = pixels.At(x, y);
            std::memcpy(static_cast<uint8_t*>(locked.pBits) + size_t(y) * locked.Pitch + x * bytesPerPixel, &v,
                        bytesPerPixel);
        }
    }
    surface->UnlockRect();
}

// A w x h image whose every pixel differs: value(x, y) from `seed`.
inline Pixels Pattern(UINT w, UINT h, uint64_t mask, uint32_t seed = 1) {
    Pixels p;
    p.width = w;
    p.height = h;
    p.values.resize(size_t(w) * h);
    uint32_t state = seed * 2654435761u + 12345u;
    for (auto& v : p.values) {
        state = state * 1664525u + 1013904223u;
        v = (uint64_t(state) * 0x9e3779b97f4a7c15ull) & mask;
    }
    return p;
}

// Fills a surface with a pattern and returns what was written.
inline Pixels Fill(IDirect3DSurface9* surface, UINT bytesPerPixel, uint32_t seed = 1) {
    D3DSURFACE_DESC desc;
    EXPECT_EQ(surface->GetDesc(&desc), D3D_OK);
    const uint64_t mask = bytesPerPixel >= 8 ? ~uint64_t(0) : (uint64_t(1) << (8 * bytesPerPixel)) - 1;
    Pixels p = Pattern(desc.Width, desc.Height, mask, seed);
    Write(surface, bytesPerPixel, p);
    return p;
}

}  // namespace copy_test
