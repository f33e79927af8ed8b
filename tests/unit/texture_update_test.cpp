// UpdateTexture (dirty regions, level matching, the error list), texture
// bindings, palettes, and DEFAULT-pool textures across Reset.
#include "texture_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace texture_test;

class TextureUpdateTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* dev() { return f.device.get(); }

    static void Fill(IDirect3DTexture9* t, UINT level, DWORD value, DWORD flags = 0) {
        D3DLOCKED_RECT locked;
        ASSERT_EQ(t->LockRect(level, &locked, nullptr, flags), D3D_OK);
        D3DSURFACE_DESC desc;
        t->GetLevelDesc(level, &desc);
        for (UINT y = 0; y < desc.Height; ++y) {
            auto* row = reinterpret_cast<DWORD*>(static_cast<BYTE*>(locked.pBits) + y * locked.Pitch);
            for (UINT x = 0; x < desc.Width; ++x) row[x] = value;
        }
        ASSERT_EQ(t->UnlockRect(level), D3D_OK);
    }
    // Reads a texel of a DEFAULT texture by copying it back with UpdateTexture
    // is impossible (DEFAULT is never a source), so a dynamic destination is
    // used and locked read-only.
    static DWORD Texel(IDirect3DTexture9* t, UINT level, UINT x, UINT y) {
        D3DLOCKED_RECT locked;
        EXPECT_EQ(t->LockRect(level, &locked, nullptr, D3DLOCK_READONLY), D3D_OK);
        DWORD value = 0;
        if (locked.pBits) {
            value = reinterpret_cast<DWORD*>(static_cast<BYTE*>(locked.pBits) + y * locked.Pitch)[x];
            t->UnlockRect(level);
        }
        return value;
    }
    ComPtr<IDirect3DTexture9> Src(UINT size = 4, UINT levels = 0) {
        return MakeTexture(dev(), size, size, levels, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    }
    ComPtr<IDirect3DTexture9> Dst(UINT size = 4, UINT levels = 0) {
        return MakeTexture(dev(), size, size, levels, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    }
};

// Spec D7 [TEST]s (seed L5179-L5207).
TEST_F(TextureUpdateTest, SeedL5179NewSourceIsEntirelyDirty) {
    auto s = Src(), d = Dst();
    ASSERT_TRUE(s && d);
    Fill(s.get(), 0, 0x11111111, D3DLOCK_NO_DIRTY_UPDATE);
    Fill(s.get(), 1, 0x22222222);
    ASSERT_EQ(dev()->UpdateTexture(s.get(), d.get()), D3D_OK);
    EXPECT_EQ(Texel(d.get(), 0, 3, 3), 0x11111111u);
    EXPECT_EQ(Texel(d.get(), 1, 1, 1), 0x22222222u);
    // Now clean: a NO_DIRTY_UPDATE lock changes nothing in the destination.
    Fill(s.get(), 0, 0x33333333, D3DLOCK_NO_DIRTY_UPDATE);
    ASSERT_EQ(dev()->UpdateTexture(s.get(), d.get()), D3D_OK);
    EXPECT_EQ(Texel(d.get(), 0, 0, 0), 0x11111111u);
    // AddDirtyRect {1,1,3,3}: level 0 copies that rect, level 1 (2x2) the
    // outward-expanded {0,0,2,2} (spec D7's rounding example).
    Fill(s.get(), 1, 0x44444444);
    const RECT r = {1, 1, 3, 3};
    ASSERT_EQ(s->AddDirtyRect(&r), D3D_OK);
    ASSERT_EQ(dev()->UpdateTexture(s.get(), d.get()), D3D_OK);
    EXPECT_EQ(Texel(d.get(), 0, 0, 0), 0x11111111u);
    EXPECT_EQ(Texel(d.get(), 0, 1, 1), 0x33333333u);
    EXPECT_EQ(Texel(d.get(), 0, 2, 2), 0x33333333u);
    EXPECT_EQ(Texel(d.get(), 0, 3, 3), 0x11111111u);
    EXPECT_EQ(Texel(d.get(), 1, 0, 0), 0x44444444u);
    EXPECT_EQ(Texel(d.get(), 1, 1, 1), 0x44444444u);
}

// a sub-level lock does not dirty anything.
TEST_F(TextureUpdateTest, SeedL5179SubLevelLockDoesNotDirty) {
    auto s = Src(), d = Dst();
    ASSERT_EQ(dev()->UpdateTexture(s.get(), d.get()), D3D_OK);
    Fill(s.get(), 1, 0x55555555);
    ASSERT_EQ(dev()->UpdateTexture(s.get(), d.get()), D3D_OK);
    EXPECT_EQ(Texel(d.get(), 1, 0, 0), 0u);
    ASSERT_EQ(s->AddDirtyRect(nullptr), D3D_OK);
    ASSERT_EQ(dev()->UpdateTexture(s.get(), d.get()), D3D_OK);
    EXPECT_EQ(Texel(d.get(), 1, 0, 0), 0x55555555u);
    const RECT bad = {0, 0, 5, 1};
    EXPECT_EQ(s->AddDirtyRect(&bad), D3DERR_INVALIDCALL);
}

// The documented level matching: a 6-level 32x16 source feeds 1-, 2- and
// 3-level destinations of its bottom levels; fewer source levels fail.
TEST_F(TextureUpdateTest, LevelMatchingFromTheBottom) {
    auto s = MakeTexture(dev(), 32, 16, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_SYSTEMMEM);
    ASSERT_EQ(s->GetLevelCount(), 6u);
    Fill(s.get(), 4, 0x66666666);
    const UINT sizes[][3] = {{1, 1, 1}, {2, 1, 2}, {4, 2, 3}};
    for (const auto& size : sizes) {
        auto d = MakeTexture(dev(), size[0], size[1], size[2], D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
        ASSERT_TRUE(d);
        ASSERT_EQ(s->AddDirtyRect(nullptr), D3D_OK);
        EXPECT_EQ(dev()->UpdateTexture(s.get(), d.get()), D3D_OK);
    }
    auto tooMany = MakeTexture(dev(), 64, 32, 0, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    EXPECT_EQ(dev()->UpdateTexture(s.get(), tooMany.get()), D3DERR_INVALIDCALL);
    auto mismatch = MakeTexture(dev(), 32, 16, 2, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT);
    EXPECT_EQ(dev()->UpdateTexture(s.get(), mismatch.get()), D3DERR_INVALIDCALL);
}

TEST_F(TextureUpdateTest, ErrorList) {
    auto s = Src(), d = Dst();
    EXPECT_EQ(dev()->UpdateTexture(nullptr, d.get()), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev()->UpdateTexture(s.get(), nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev()->UpdateTexture(d.get(), s.get()), D3DERR_INVALIDCALL);  // pools swapped
    auto managed = MakeTexture(dev(), 4, 4, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
    EXPECT_EQ(dev()->UpdateTexture(managed.get(), d.get()), D3DERR_INVALIDCALL);
    auto s2 = Src();
    EXPECT_EQ(dev()->UpdateTexture(s.get(), s2.get()), D3DERR_INVALIDCALL);  // SYSTEMMEM destination
    auto otherFormat = MakeTexture(dev(), 4, 4, 0, D3DUSAGE_DYNAMIC, D3DFMT_X8R8G8B8, D3DPOOL_DEFAULT);
    EXPECT_EQ(dev()->UpdateTexture(s.get(), otherFormat.get()), D3DERR_INVALIDCALL);
    IDirect3DCubeTexture9* cube = nullptr;
    ASSERT_EQ(dev()->CreateCubeTexture(4, 0, D3DUSAGE_DYNAMIC, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &cube, nullptr),
              D3D_OK);
    EXPECT_EQ(dev()->UpdateTexture(s.get(), cube), D3DERR_INVALIDCALL);  // types differ
    cube->Release();
    D3DLOCKED_RECT locked;
    ASSERT_EQ(s->LockRect(0, &locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(dev()->UpdateTexture(s.get(), d.get()), D3DERR_INVALIDCALL);  // locked level
    s->UnlockRect(0);
    EXPECT_EQ(dev()->UpdateTexture(s.get(), d.get()), D3D_OK);
}

TEST_F(TextureUpdateTest, SetTextureBindsAndKeepsAlive) {
    auto t = MakeTexture(dev(), 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
    const DWORD stages[] = {0, 15, D3DDMAPSAMPLER, D3DVERTEXTEXTURESAMPLER0, D3DVERTEXTEXTURESAMPLER3};
    for (DWORD stage : stages) {
        ASSERT_EQ(dev()->SetTexture(stage, t.get()), D3D_OK) << stage;
        IDirect3DBaseTexture9* bound = nullptr;
        ASSERT_EQ(dev()->GetTexture(stage, &bound), D3D_OK);
        EXPECT_EQ(bound, static_cast<IDirect3DBaseTexture9*>(t.get()));
        bound->Release();
    }
    EXPECT_EQ(RefCount(t.get()), 1u);  // bindings do not count publicly
    EXPECT_EQ(dev()->SetTexture(16, t.get()), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev()->SetTexture(D3DVERTEXTEXTURESAMPLER3 + 1, t.get()), D3DERR_INVALIDCALL);
    IDirect3DBaseTexture9* bound = reinterpret_cast<IDirect3DBaseTexture9*>(1);
    EXPECT_EQ(dev()->GetTexture(16, &bound), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev()->GetTexture(1, &bound), D3D_OK);
    EXPECT_EQ(bound, nullptr);
    auto scratch = MakeTexture(dev(), 4, 4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_SCRATCH);
    EXPECT_EQ(dev()->SetTexture(1, scratch.get()), D3DERR_INVALIDCALL);
    // Released by the application, still bound: GetTexture hands it back.
    t.reset();
    ASSERT_EQ(dev()->GetTexture(0, &bound), D3D_OK);
    ASSERT_NE(bound, nullptr);
    EXPECT_EQ(bound->GetType(), D3DRTYPE_TEXTURE);
    EXPECT_EQ(bound->Release(), 0u);
    for (DWORD stage : stages) EXPECT_EQ(dev()->SetTexture(stage, nullptr), D3D_OK);
}

// Reset refuses while a DEFAULT-pool texture lives; MANAGED and SYSTEMMEM
// textures survive it; a bound DEFAULT texture the application released
// does not block it.
TEST_F(TextureUpdateTest, DefaultPoolTexturesBlockReset) {
    auto managed = MakeTexture(dev(), 4, 4, 0, 0, D3DFMT_A8R8G8B8, D3DPOOL_MANAGED);
    auto system = Src();
    auto d = Dst();
    D3DPRESENT_PARAMETERS pp = WindowedParams(f.window.get());
    EXPECT_EQ(dev()->Reset(&pp), D3DERR_INVALIDCALL);
    IDirect3DSurface9* level = nullptr;
    ASSERT_EQ(d->GetSurfaceLevel(0, &level), D3D_OK);
    d.reset();
    EXPECT_EQ(dev()->Reset(&pp), D3DERR_INVALIDCALL);  // the level still holds it
    level->Release();
    IDirect3DCubeTexture9* cube = nullptr;
    ASSERT_EQ(dev()->CreateCubeTexture(4, 1, 0, D3DFMT_A8R8G8B8, D3DPOOL_DEFAULT, &cube, nullptr), D3D_OK);
    ASSERT_EQ(dev()->SetTexture(0, cube), D3D_OK);
    cube->Release();
    EXPECT_EQ(dev()->Reset(&pp), D3D_OK);
    IDirect3DBaseTexture9* bound = reinterpret_cast<IDirect3DBaseTexture9*>(1);
    EXPECT_EQ(dev()->GetTexture(0, &bound), D3D_OK);
    EXPECT_EQ(bound, nullptr);  // Reset unbinds
    D3DLOCKED_RECT locked;
    EXPECT_EQ(managed->LockRect(0, &locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(managed->UnlockRect(0), D3D_OK);
    EXPECT_EQ(system->LockRect(0, &locked, nullptr, 0), D3D_OK);
    EXPECT_EQ(system->UnlockRect(0), D3D_OK);
    EXPECT_EQ(dev()->EvictManagedResources(), D3D_OK);
}

TEST_F(TextureUpdateTest, Palettes) {
    PALETTEENTRY entries[256];
    for (int k = 0; k < 256; ++k) entries[k] = PALETTEENTRY{BYTE(k), BYTE(255 - k), 0, BYTE(k)};
    const bool alphaPalette = (Caps(dev()).TextureCaps & D3DPTEXTURECAPS_ALPHAPALETTE) != 0;
    EXPECT_EQ(dev()->SetPaletteEntries(0, entries), alphaPalette ? D3D_OK : D3DERR_INVALIDCALL);
    for (auto& e : entries) e.peFlags = 0xff;
    EXPECT_EQ(dev()->SetPaletteEntries(65535, entries), D3D_OK);
    EXPECT_EQ(dev()->SetPaletteEntries(65536, entries), D3DERR_INVALIDCALL);
    EXPECT_EQ(dev()->SetPaletteEntries(1, nullptr), D3DERR_INVALIDCALL);
    PALETTEENTRY out[256];
    ASSERT_EQ(dev()->GetPaletteEntries(65535, out), D3D_OK);
    EXPECT_EQ(out[7].peRed, 7);
    EXPECT_EQ(out[7].peGreen, 248);
    ASSERT_EQ(dev()->GetPaletteEntries(3, out), D3D_OK);  // never set: all 0xFFFFFFFF
    EXPECT_EQ(out[0].peRed, 0xff);
    EXPECT_EQ(out[255].peFlags, 0xff);
    EXPECT_EQ(dev()->GetPaletteEntries(65536, out), D3DERR_INVALIDCALL);
    UINT current = 99;
    ASSERT_EQ(dev()->GetCurrentTexturePalette(&current), D3D_OK);
    EXPECT_EQ(current, 0u);
    EXPECT_EQ(dev()->SetCurrentTexturePalette(65535), D3D_OK);
    EXPECT_EQ(dev()->SetCurrentTexturePalette(65536), D3DERR_INVALIDCALL);
    ASSERT_EQ(dev()->GetCurrentTexturePalette(&current), D3D_OK);
    EXPECT_EQ(current, 65535u);
    EXPECT_EQ(dev()->GetCurrentTexturePalette(nullptr), D3DERR_INVALIDCALL);
}

}  // namespace
