// PNG output: Soft9SaveSurfacePNG and SOFT9_CAPTURE_DIR, read back with
// libpng.
#include "device_test_support.h"

#include <png.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using namespace device_test;

// A directory of this test's own (SOFT9_TEST_OUTPUT_DIR under CTest, else
// /tmp), emptied of the files the test writes.
std::string OutputDir(const std::string& name) {
    const char* base = std::getenv("SOFT9_TEST_OUTPUT_DIR");
    std::string dir = base && *base ? base : "/tmp";
    mkdir(dir.c_str(), 0755);
    dir += "/" + name + "_" + std::to_string(getpid());
    mkdir(dir.c_str(), 0755);
    return dir;
}

struct Png {
    bool ok = false;
    png_uint_32 width = 0, height = 0;
    int bitDepth = 0, colorType = 0;
    std::vector<uint8_t> rgba;  // rows of RGBA bytes
    uint32_t At(unsigned x, unsigned y) const {  // as 0xAARRGGBB
        const uint8_t* p = &rgba[(size_t(y) * width + x) * 4];
        return uint32_t(p[3]) << 24 | uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2];
    }
};

Png ReadPng(const std::string& path) {
    Png result;
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) return result;
    // Read the header with the classic API to check what was written...
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        std::fclose(file);
        return result;
    }
    png_init_io(png, file);
    png_read_info(png, info);
    result.width = png_get_image_width(png, info);
    result.height = png_get_image_height(png, info);
    result.bitDepth = png_get_bit_depth(png, info);
    result.colorType = png_get_color_type(png, info);
    result.rgba.resize(size_t(result.width) * result.height * 4);
    std::vector<png_bytep> rows(result.height);
    for (png_uint_32 y = 0; y < result.height; ++y) rows[y] = &result.rgba[size_t(y) * result.width * 4];
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    result.ok = true;
    return result;
}

TEST(SaveSurfacePngTest, WritesTheSurfaceAsRgba) {
    DeviceFixture f(20, 10, D3DFMT_X8R8G8B8);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff102030, 1.0f, 0), D3D_OK);
    const D3DRECT rect = {5, 2, 6, 3};
    ASSERT_EQ(f.device->Clear(1, &rect, D3DCLEAR_TARGET, 0xffa0b0c0, 1.0f, 0), D3D_OK);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    const std::string path = OutputDir("save_png") + "/back_buffer.png";
    ASSERT_EQ(Soft9SaveSurfacePNG(backBuffer.get(), path.c_str()), D3D_OK);
    const Png png = ReadPng(path);
    ASSERT_TRUE(png.ok);
    EXPECT_EQ(png.width, 20u);
    EXPECT_EQ(png.height, 10u);
    EXPECT_EQ(png.bitDepth, 8);
    EXPECT_EQ(png.colorType, PNG_COLOR_TYPE_RGB_ALPHA);
    EXPECT_EQ(png.At(0, 0), 0xff102030u);
    EXPECT_EQ(png.At(5, 2), 0xffa0b0c0u);
    EXPECT_EQ(png.At(6, 2), 0xff102030u);
    EXPECT_EQ(png.At(19, 9), 0xff102030u);
    std::remove(path.c_str());
}

TEST(SaveSurfacePngTest, KeepsAlphaAndConvertsFormats) {
    DeviceFixture f(4, 4);
    ComPtr<IDirect3DSurface9> plain = f.SystemMemorySurface(3, 2, D3DFMT_A4R4G4B4);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(plain->LockRect(&locked, nullptr, 0), D3D_OK);
    for (int y = 0; y < 2; ++y) {
        auto* row = reinterpret_cast<uint16_t*>(static_cast<BYTE*>(locked.pBits) + y * locked.Pitch);
        for (int x = 0; x < 3; ++x) row[x] = 0x8f0f;  // alpha 8/15, red full, blue full
    }
    // Saving works while the application holds a lock.
    const std::string path = OutputDir("save_png_4444") + "/plain.png";
    ASSERT_EQ(Soft9SaveSurfacePNG(plain.get(), path.c_str()), D3D_OK);
    ASSERT_EQ(plain->UnlockRect(), D3D_OK);
    const Png png = ReadPng(path);
    ASSERT_TRUE(png.ok);
    EXPECT_EQ(png.width, 3u);
    EXPECT_EQ(png.At(2, 1), 0x88ff00ffu);  // 8/15 -> 136 = 0x88
    std::remove(path.c_str());
}

TEST(SaveSurfacePngTest, RejectsWhatItCannotWrite) {
    DeviceFixture f(4, 4, D3DFMT_X8R8G8B8, D3DFMT_D24S8);
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    EXPECT_EQ(Soft9SaveSurfacePNG(nullptr, "/tmp/x.png"), D3DERR_INVALIDCALL);
    EXPECT_EQ(Soft9SaveSurfacePNG(backBuffer.get(), nullptr), D3DERR_INVALIDCALL);
    IDirect3DSurface9* depth = nullptr;
    ASSERT_EQ(f.device->GetDepthStencilSurface(&depth), D3D_OK);
    EXPECT_EQ(Soft9SaveSurfacePNG(depth, "/tmp/depth.png"), D3DERR_INVALIDCALL);
    depth->Release();
    IDirect3DSurface9* dxt = nullptr;
    ASSERT_EQ(f.device->CreateOffscreenPlainSurface(4, 4, D3DFMT_DXT1, D3DPOOL_SCRATCH, &dxt, nullptr), D3D_OK);
    EXPECT_EQ(Soft9SaveSurfacePNG(dxt, "/tmp/dxt.png"), D3DERR_INVALIDCALL);
    dxt->Release();
    EXPECT_EQ(Soft9SaveSurfacePNG(backBuffer.get(), "/nonexistent-dir/sub/x.png"), E_FAIL);
}

TEST(CaptureDirTest, EveryPresentWritesANumberedFrame) {
    const std::string dir = OutputDir("capture");
    ASSERT_EQ(setenv("SOFT9_CAPTURE_DIR", dir.c_str(), 1), 0);
    DeviceFixture f(16, 8);
    const D3DCOLOR colors[3] = {0xffff0000, 0xff00ff00, 0xff0000ff};
    for (D3DCOLOR color : colors) {
        ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, color, 1.0f, 0), D3D_OK);
        ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);
    }
    unsetenv("SOFT9_CAPTURE_DIR");
    ASSERT_EQ(f.device->Present(nullptr, nullptr, nullptr, nullptr), D3D_OK);  // not captured

    // The counter is per process: find the three files in order.
    std::vector<std::string> found;
    for (int i = 0; i < 100000 && found.size() < 4; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%06d.png", i);
        const std::string path = dir + name;
        if (access(path.c_str(), F_OK) == 0) found.push_back(path);
    }
    ASSERT_EQ(found.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        const Png png = ReadPng(found[i]);
        ASSERT_TRUE(png.ok) << found[i];
        EXPECT_EQ(png.width, 16u);
        EXPECT_EQ(png.height, 8u);
        EXPECT_EQ(png.At(7, 3), colors[i]) << found[i];
        std::remove(found[i].c_str());
    }
    rmdir(dir.c_str());
}

}  // namespace
