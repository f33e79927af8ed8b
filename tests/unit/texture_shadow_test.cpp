// The decoded copy of compressed and other non-A8R8G8B8 textures
// (core/texture/decoded_shadow.h) follows every write to the texture: draw,
// change the texture through one write path, draw again, and the new texels
// are what the second draw shows. Expected texels come from the formats'
// D3D9 definitions computed here: DXT1 per the S3TC block layout (R5G6B5
// endpoints widened by bit replication; c2 = (2 c0 + c1 + 1) / 3, c3 = (c0 +
// 2 c1 + 1) / 3 when color0 > color1, else c2 = (c0 + c1) / 2 and c3
// transparent black; seed L6540-L6550), R5G6B5 and L8 as UNORM channels.
//
// Each draw is an 8x8 pixel quad over an 8x8 texture with point filtering,
// so pixel (x, y) shows texel (x, y) (partD D12, D19), modulated by white.
#include "seed_pixel_test_support.h"

#include "core/texture/decoded_shadow.h"

#include <array>

namespace {

using namespace seed_pixel;

constexpr UINT kSize = 8;

unsigned Widen(unsigned value, unsigned bits) { return (value << (8 - bits)) | (value >> (2 * bits - 8)); }

struct Rgb {
    unsigned r, g, b;
};

Rgb Expand565(unsigned c) { return {Widen(c >> 11, 5), Widen((c >> 5) & 63, 6), Widen(c & 31, 5)}; }

// A DXT1 block with endpoints c0, c1 and texel (x, y) taking code (x + y +
// shift) & 3; what the block decodes to, as A8R8G8B8.
struct Dxt1Block {
    uint8_t bytes[8];
    std::array<uint32_t, 16> texels;
};

Dxt1Block MakeDxt1(unsigned c0, unsigned c1, unsigned shift) {
    Dxt1Block block{};
    block.bytes[0] = uint8_t(c0), block.bytes[1] = uint8_t(c0 >> 8);
    block.bytes[2] = uint8_t(c1), block.bytes[3] = uint8_t(c1 >> 8);
    const Rgb a = Expand565(c0), b = Expand565(c1);
    uint32_t palette[4];
    palette[0] = Argb(255, a.r, a.g, a.b);
    palette[1] = Argb(255, b.r, b.g, b.b);
    if (c0 > c1) {
        palette[2] = Argb(255, (2 * a.r + b.r + 1) / 3, (2 * a.g + b.g + 1) / 3, (2 * a.b + b.b + 1) / 3);
        palette[3] = Argb(255, (a.r + 2 * b.r + 1) / 3, (a.g + 2 * b.g + 1) / 3, (a.b + 2 * b.b + 1) / 3);
    } else {
        palette[2] = Argb(255, (a.r + b.r) / 2, (a.g + b.g) / 2, (a.b + b.b) / 2);
        palette[3] = 0;  // transparent black
    }
    uint32_t codes = 0;
    for (unsigned y = 0; y < 4; ++y) {
        for (unsigned x = 0; x < 4; ++x) {
            const unsigned code = (x + y + shift) & 3;
            codes |= code << (2 * (4 * y + x));
            block.texels[4 * y + x] = palette[code];
        }
    }
    for (int i = 0; i < 4; ++i) block.bytes[4 + i] = uint8_t(codes >> (8 * i));
    return block;
}

// Two different contents for the tests: a four-colour and a three-colour
// (transparent) block.
const Dxt1Block kFirst = MakeDxt1(0xf800, 0x07e0, 0);
const Dxt1Block kSecond = MakeDxt1(0x001f, 0xffff, 1);

// Writes `block` into every block of a locked DXT1 level of kSize / 2^level
// texels (at least one block).
void FillDxt1(const D3DLOCKED_RECT& locked, UINT level, const Dxt1Block& block) {
    const UINT blocks = std::max(1u, (kSize >> level) / 4);
    for (UINT by = 0; by < blocks; ++by) {
        for (UINT bx = 0; bx < blocks; ++bx) {
            std::memcpy(static_cast<BYTE*>(locked.pBits) + size_t(by) * locked.Pitch + bx * 8, block.bytes, 8);
        }
    }
}

void LockAndFill(IDirect3DTexture9* texture, UINT level, const Dxt1Block& block, DWORD flags = 0) {
    D3DLOCKED_RECT locked;
    ASSERT_EQ(texture->LockRect(level, &locked, nullptr, flags), D3D_OK);
    FillDxt1(locked, level, block);
    ASSERT_EQ(texture->UnlockRect(level), D3D_OK);
}

ComPtr<IDirect3DTexture9> MakeTexture(IDirect3DDevice9* device, D3DFORMAT format, D3DPOOL pool, UINT levels = 1) {
    IDirect3DTexture9* texture = nullptr;
    EXPECT_EQ(device->CreateTexture(kSize, kSize, levels, 0, format, pool, &texture, nullptr), D3D_OK);
    return ComPtr<IDirect3DTexture9>(texture);
}

// Point sampling, pixel (x, y) on texel (x, y) of level 0.
void DrawTexels(Scene& s, IDirect3DBaseTexture9* texture) {
    EXPECT_EQ(s.device->SetTexture(0, texture), D3D_OK);
    s.Tss(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    s.Tss(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
    s.ClearTarget(0xff404040);
    s.TexRect(-0.5f, -0.5f, kSize - 0.5f, kSize - 0.5f, 0, 0, 1, 1);
}

void ExpectDxt1Image(Scene& s, const Dxt1Block& block, const char* what) {
    const auto image = s.Image();
    for (UINT y = 0; y < kSize; ++y) {
        for (UINT x = 0; x < kSize; ++x) {
            EXPECT_EQ(image[y * s.Width() + x], block.texels[(y % 4) * 4 + x % 4])
                << what << " at " << x << "," << y;
        }
    }
}

TEST(TextureShadow, Dxt1LockRectAgainShowsTheNewBlocks) {
    Scene s(kSize, kSize);
    auto texture = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_MANAGED);
    LockAndFill(texture.get(), 0, kFirst);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kFirst, "first");
    LockAndFill(texture.get(), 0, kSecond);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kSecond, "after LockRect");
}

// D3DLOCK_NO_DIRTY_UPDATE records no dirty region, but the texels changed.
TEST(TextureShadow, Dxt1LockWithoutDirtyUpdateIsSeen) {
    Scene s(kSize, kSize);
    auto texture = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_MANAGED);
    LockAndFill(texture.get(), 0, kFirst);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kFirst, "first");
    LockAndFill(texture.get(), 0, kSecond, D3DLOCK_NO_DIRTY_UPDATE);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kSecond, "after a NO_DIRTY_UPDATE lock");
}

TEST(TextureShadow, Dxt1SurfaceLevelLockIsSeen) {
    Scene s(kSize, kSize);
    auto texture = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_MANAGED);
    LockAndFill(texture.get(), 0, kFirst);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kFirst, "first");
    IDirect3DSurface9* level = nullptr;
    ASSERT_EQ(texture->GetSurfaceLevel(0, &level), D3D_OK);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(level->LockRect(&locked, nullptr, 0), D3D_OK);
    FillDxt1(locked, 0, kSecond);
    ASSERT_EQ(level->UnlockRect(), D3D_OK);
    level->Release();
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kSecond, "after the surface's LockRect");
}

// A draw while the level is locked, then more writes before the unlock.
TEST(TextureShadow, Dxt1WritesAfterADrawDuringTheLockAreSeen) {
    Scene s(kSize, kSize);
    auto texture = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_MANAGED);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(texture->LockRect(0, &locked, nullptr, 0), D3D_OK);
    FillDxt1(locked, 0, kFirst);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kFirst, "drawn while locked");
    FillDxt1(locked, 0, kSecond);
    ASSERT_EQ(texture->UnlockRect(0), D3D_OK);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kSecond, "after the unlock");
}

// Level 1 (4x4) drawn on 8x8 pixels with u, v in 0..2 and LOD pinned by
// MAXMIPLEVEL = 1: a sub-level's lock is seen too.
TEST(TextureShadow, Dxt1SubLevelLockIsSeen) {
    Scene s(kSize, kSize);
    auto texture = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_MANAGED, 2);
    LockAndFill(texture.get(), 0, kSecond);
    LockAndFill(texture.get(), 1, kFirst);
    s.Samp(0, D3DSAMP_MIPFILTER, D3DTEXF_POINT);
    s.Samp(0, D3DSAMP_MAXMIPLEVEL, 1);
    EXPECT_EQ(s.device->SetTexture(0, texture.get()), D3D_OK);
    s.Tss(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
    s.Tss(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
    s.TexRect(-0.5f, -0.5f, kSize - 0.5f, kSize - 0.5f, 0, 0, 2, 2);
    // Pixel (x, y) at u = (x + 0.5) / 8 * 2 reads texel floor(u * 4) % 4 = x % 4... of level 1.
    ExpectDxt1Image(s, kFirst, "level 1");
    LockAndFill(texture.get(), 1, kSecond);
    s.TexRect(-0.5f, -0.5f, kSize - 0.5f, kSize - 0.5f, 0, 0, 2, 2);
    ExpectDxt1Image(s, kSecond, "level 1 after its lock");
}

// A DYNAMIC texture (sampled from its memory, not shadowed) rewritten with
// D3DLOCK_DISCARD.
TEST(TextureShadow, Dxt1DynamicDiscardLockIsSeen) {
    Scene s(kSize, kSize);
    IDirect3DTexture9* texture = nullptr;
    ASSERT_EQ(s.device->CreateTexture(kSize, kSize, 1, D3DUSAGE_DYNAMIC, D3DFMT_DXT1, D3DPOOL_DEFAULT, &texture,
                                      nullptr),
              D3D_OK);
    ComPtr<IDirect3DTexture9> owned(texture);
    LockAndFill(texture, 0, kFirst, D3DLOCK_DISCARD);
    DrawTexels(s, texture);
    ExpectDxt1Image(s, kFirst, "first");
    LockAndFill(texture, 0, kSecond, D3DLOCK_DISCARD);
    DrawTexels(s, texture);
    ExpectDxt1Image(s, kSecond, "after a DISCARD lock");
}

// UpdateSurface and UpdateTexture write a D3DPOOL_DEFAULT texture.
TEST(TextureShadow, Dxt1UpdateSurfaceIsSeen) {
    Scene s(kSize, kSize);
    auto texture = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_DEFAULT);
    auto staging = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_SYSTEMMEM);
    LockAndFill(staging.get(), 0, kFirst);
    ASSERT_EQ(s.device->UpdateTexture(staging.get(), texture.get()), D3D_OK);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kFirst, "first");
    LockAndFill(staging.get(), 0, kSecond);
    IDirect3DSurface9 *from = nullptr, *to = nullptr;
    ASSERT_EQ(staging->GetSurfaceLevel(0, &from), D3D_OK);
    ASSERT_EQ(texture->GetSurfaceLevel(0, &to), D3D_OK);
    ASSERT_EQ(s.device->UpdateSurface(from, nullptr, to, nullptr), D3D_OK);
    from->Release();
    to->Release();
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kSecond, "after UpdateSurface");
}

TEST(TextureShadow, Dxt1UpdateTextureIsSeen) {
    Scene s(kSize, kSize);
    auto texture = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_DEFAULT);
    auto staging = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_SYSTEMMEM);
    LockAndFill(staging.get(), 0, kFirst);
    ASSERT_EQ(s.device->UpdateTexture(staging.get(), texture.get()), D3D_OK);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kFirst, "first");
    LockAndFill(staging.get(), 0, kSecond);
    ASSERT_EQ(s.device->UpdateTexture(staging.get(), texture.get()), D3D_OK);
    DrawTexels(s, texture.get());
    ExpectDxt1Image(s, kSecond, "after UpdateTexture");
}

TEST(TextureShadow, Dxt1CubeFaceLockIsSeen) {
    Scene s(kSize, kSize);
    IDirect3DCubeTexture9* cube = nullptr;
    ASSERT_EQ(s.device->CreateCubeTexture(kSize, 1, 0, D3DFMT_DXT1, D3DPOOL_MANAGED, &cube, nullptr), D3D_OK);
    ComPtr<IDirect3DCubeTexture9> owned(cube);
    auto fill = [&](const Dxt1Block& block) {
        for (UINT face = 0; face < 6; ++face) {
            D3DLOCKED_RECT locked;
            ASSERT_EQ(cube->LockRect(D3DCUBEMAP_FACES(face), 0, &locked, nullptr, 0), D3D_OK);
            FillDxt1(locked, 0, block);
            ASSERT_EQ(cube->UnlockRect(D3DCUBEMAP_FACES(face), 0), D3D_OK);
        }
    };
    // Direction (1, 1 - 2 t, 1 - 2 s)... is face +X: s = (-z + 1) / 2, t = (-y + 1) / 2
    // (D3D9 cube-map face orientation), so texel (x, y) is at z = 1 - 2 (x + 0.5) / 8,
    // y = 1 - 2 (y + 0.5) / 8.
    struct Vertex {
        float x, y, z, rhw;
        D3DCOLOR diffuse;
        float s, t, r;
    };
    auto draw = [&]() {
        EXPECT_EQ(s.device->SetTexture(0, cube), D3D_OK);
        s.Tss(0, D3DTSS_ALPHAOP, D3DTOP_SELECTARG1);
        s.Tss(0, D3DTSS_ALPHAARG1, D3DTA_TEXTURE);
        s.ClearTarget(0xff404040);
        const float e = kSize - 0.5f;
        const Vertex v[4] = {{-0.5f, -0.5f, 0.5f, 1, 0xffffffff, 1, 1, 1},
                             {e, -0.5f, 0.5f, 1, 0xffffffff, 1, 1, -1},
                             {-0.5f, e, 0.5f, 1, 0xffffffff, 1, -1, 1},
                             {e, e, 0.5f, 1, 0xffffffff, 1, -1, -1}};
        s.Draw(D3DPT_TRIANGLESTRIP, 2, v, D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0));
    };
    fill(kFirst);
    draw();
    ExpectDxt1Image(s, kFirst, "first");
    fill(kSecond);
    draw();
    ExpectDxt1Image(s, kSecond, "after the faces' LockRect");
}

// L8 (a byte per texel: shadowed as 8-bit values) in a volume texture, LockBox.
TEST(TextureShadow, L8VolumeLockBoxIsSeen) {
    Scene s(kSize, kSize);
    IDirect3DVolumeTexture9* volume = nullptr;
    ASSERT_EQ(s.device->CreateVolumeTexture(kSize, kSize, 2, 1, 0, D3DFMT_L8, D3DPOOL_MANAGED, &volume, nullptr),
              D3D_OK);
    ComPtr<IDirect3DVolumeTexture9> owned(volume);
    auto luminance = [](unsigned x, unsigned y, unsigned z, unsigned salt) { return (x * 29 + y * 7 + z * 100 + salt) & 0xff; };
    auto fill = [&](unsigned salt) {
        D3DLOCKED_BOX locked;
        ASSERT_EQ(volume->LockBox(0, &locked, nullptr, 0), D3D_OK);
        for (unsigned z = 0; z < 2; ++z)
            for (unsigned y = 0; y < kSize; ++y)
                for (unsigned x = 0; x < kSize; ++x)
                    static_cast<BYTE*>(locked.pBits)[z * locked.SlicePitch + y * locked.RowPitch + x] =
                        BYTE(luminance(x, y, z, salt));
        ASSERT_EQ(volume->UnlockBox(0), D3D_OK);
    };
    struct Vertex {
        float x, y, z, rhw;
        D3DCOLOR diffuse;
        float u, v, w;
    };
    auto drawAndCheck = [&](unsigned salt, const char* what) {
        EXPECT_EQ(s.device->SetTexture(0, volume), D3D_OK);
        s.ClearTarget(0xff404040);
        const float e = kSize - 0.5f, w = 0.75f;  // slice 1 of 2
        const Vertex v[4] = {{-0.5f, -0.5f, 0.5f, 1, 0xffffffff, 0, 0, w},
                             {e, -0.5f, 0.5f, 1, 0xffffffff, 1, 0, w},
                             {-0.5f, e, 0.5f, 1, 0xffffffff, 0, 1, w},
                             {e, e, 0.5f, 1, 0xffffffff, 1, 1, w}};
        s.Draw(D3DPT_TRIANGLESTRIP, 2, v, D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1 | D3DFVF_TEXCOORDSIZE3(0));
        const auto image = s.Image();
        for (UINT y = 0; y < kSize; ++y) {
            for (UINT x = 0; x < kSize; ++x) {
                const unsigned l = luminance(x, y, 1, salt);
                EXPECT_EQ(image[y * s.Width() + x], Argb(255, l, l, l)) << what << " at " << x << "," << y;
            }
        }
    };
    fill(0);
    drawAndCheck(0, "first");
    fill(50);
    drawAndCheck(50, "after LockBox");
}

// R5G6B5: 5- and 6-bit channels are no 8-bit values (r / 31 is no b / 255),
// so the shadow keeps floats; the merger rounds them to the target's bytes.
TEST(TextureShadow, R5G6B5LockRectAgainShowsTheNewTexels) {
    Scene s(kSize, kSize);
    auto texture = MakeTexture(s.device, D3DFMT_R5G6B5, D3DPOOL_MANAGED);
    auto texel = [](unsigned x, unsigned y, unsigned salt) {
        return uint16_t((((x * 4 + salt) & 31) << 11) | (((y * 8 + salt) & 63) << 5) | ((x + y + salt) & 31));
    };
    auto fill = [&](unsigned salt) {
        D3DLOCKED_RECT locked;
        ASSERT_EQ(texture->LockRect(0, &locked, nullptr, 0), D3D_OK);
        for (unsigned y = 0; y < kSize; ++y)
            for (unsigned x = 0; x < kSize; ++x) {
                const uint16_t t = texel(x, y, salt);
                std::memcpy(static_cast<BYTE*>(locked.pBits) + y * locked.Pitch + x * 2, &t, 2);
            }
        ASSERT_EQ(texture->UnlockRect(0), D3D_OK);
    };
    auto check = [&](unsigned salt, const char* what) {
        const auto image = s.Image();
        for (UINT y = 0; y < kSize; ++y) {
            for (UINT x = 0; x < kSize; ++x) {
                const unsigned t = texel(x, y, salt);
                const uint32_t expected = Argb(255, Unorm8((t >> 11) / 31.0), Unorm8(((t >> 5) & 63) / 63.0),
                                               Unorm8((t & 31) / 31.0));
                EXPECT_TRUE(NearColor(image[y * s.Width() + x], expected, 0)) << what << " at " << x << "," << y;
            }
        }
    };
    fill(0);
    DrawTexels(s, texture.get());
    check(0, "first");
    fill(3);
    DrawTexels(s, texture.get());
    check(3, "after LockRect");
}

// A render-target texture is written by draws and Clear, which do not go
// through the texture: it is never shadowed, so a Clear into it is seen.
TEST(TextureShadow, RenderTargetTextureWrittenByClearIsSeen) {
    Scene s(kSize, kSize);
    IDirect3DTexture9* texture = nullptr;
    ASSERT_EQ(s.device->CreateTexture(kSize, kSize, 1, D3DUSAGE_RENDERTARGET, D3DFMT_R5G6B5, D3DPOOL_DEFAULT,
                                      &texture, nullptr),
              D3D_OK);
    ComPtr<IDirect3DTexture9> owned(texture);
    IDirect3DSurface9 *level = nullptr, *back = nullptr;
    ASSERT_EQ(texture->GetSurfaceLevel(0, &level), D3D_OK);
    ASSERT_EQ(s.device->GetRenderTarget(0, &back), D3D_OK);
    auto clearTexture = [&](D3DCOLOR color) {
        EXPECT_EQ(s.device->SetRenderTarget(0, level), D3D_OK);
        EXPECT_EQ(s.device->Clear(0, nullptr, D3DCLEAR_TARGET, color, 1.0f, 0), D3D_OK);
        EXPECT_EQ(s.device->SetRenderTarget(0, back), D3D_OK);
    };
    clearTexture(0xffff0000);  // red: R5 = 31
    DrawTexels(s, texture);
    EXPECT_EQ(s.Pixel(3, 3), 0xffff0000u);
    clearTexture(0xff0000ff);  // blue
    DrawTexels(s, texture);
    EXPECT_EQ(s.Pixel(3, 3), 0xff0000ffu);
    EXPECT_EQ(s.device->SetTexture(0, nullptr), D3D_OK);
    level->Release();
    back->Release();
}

// Shadows live as long as their texture: releasing it returns the bytes.
TEST(TextureShadow, ReleasedTextureGivesItsShadowBack) {
    const size_t before = soft9::DecodedShadow::TotalBytes();
    {
        Scene s(kSize, kSize);
        auto texture = MakeTexture(s.device, D3DFMT_DXT1, D3DPOOL_MANAGED);
        LockAndFill(texture.get(), 0, kFirst);
        DrawTexels(s, texture.get());
        ExpectDxt1Image(s, kFirst, "first");
        EXPECT_EQ(soft9::DecodedShadow::TotalBytes(), before + kSize * kSize * 4);
        EXPECT_EQ(s.device->SetTexture(0, nullptr), D3D_OK);
    }
    EXPECT_EQ(soft9::DecodedShadow::TotalBytes(), before);
}

}  // namespace
