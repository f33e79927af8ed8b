// Regression tests for what the sanitizer runs and fuzzers found
// (docs/robustness.md, "Findings"). Each names its finding.
#include "device_test_support.h"

#include <d3dx9.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

using device_test::ComPtr;
using device_test::DeviceFixture;
using device_test::RenderTargetReader;

// A JPEG whose one DHT segment holds a table with 16 code counts of 17
// (272 symbols). JPEG allows at most 256 symbols per Huffman table (each
// symbol is one byte value); Debian's stb_image 2.27 wrote past its
// 257-entry arrays on such a table (UBSan, d3dx_texture_fuzz_test under
// scripts/asan.sh). The file is invalid data, before and after the frame
// header.
std::vector<uint8_t> JpegWithOversizedHuffmanTable(bool frameFirst) {
    std::vector<uint8_t> file = {0xFF, 0xD8};
    const std::vector<uint8_t> frame = {0xFF, 0xC0, 0x00, 0x0B, 0x08, 0x00, 0x08, 0x00, 0x08,
                                        0x01, 0x01, 0x11, 0x00};  // SOF0: 8x8, one component
    if (frameFirst) file.insert(file.end(), frame.begin(), frame.end());
    const size_t symbols = 16 * 17;
    const size_t length = 2 + 1 + 16 + symbols;
    file.insert(file.end(), {0xFF, 0xC4, uint8_t(length >> 8), uint8_t(length & 0xFF), 0x00});
    for (int i = 0; i < 16; ++i) file.push_back(17);
    for (size_t i = 0; i < symbols; ++i) file.push_back(uint8_t(i));
    if (!frameFirst) file.insert(file.end(), frame.begin(), frame.end());
    file.insert(file.end(), {0xFF, 0xD9});
    return file;
}

TEST(RobustnessRegression, JpegHuffmanTableOfMoreThan256SymbolsIsInvalidData) {
    DeviceFixture f;
    for (bool frameFirst : {false, true}) {
        const std::vector<uint8_t> file = JpegWithOversizedHuffmanTable(frameFirst);
        D3DXIMAGE_INFO info;
        EXPECT_EQ(D3DXGetImageInfoFromFileInMemory(file.data(), UINT(file.size()), &info), D3DXERR_INVALIDDATA);
        IDirect3DTexture9* texture = nullptr;
        EXPECT_EQ(D3DXCreateTextureFromFileInMemory(f.device.get(), file.data(), UINT(file.size()), &texture),
                  D3DXERR_INVALIDDATA);
        EXPECT_EQ(texture, nullptr);
    }
}

// d3dx_image fuzzer (finding 8): the same table after "FF FF D8". stb
// reads the start-of-image marker as it reads every marker, skipping 0xFF
// fill bytes, so this is a JPEG to it; the guard took it for another kind
// of file. The fuzzer's minimized input: a DHT segment whose first table
// counts 0xFE + 0x04 = 258 symbols (bytes past the end read as 0).
TEST(RobustnessRegression, JpegHuffmanTableAfterFillBytesBeforeTheStartMarkerIsInvalidData) {
    DeviceFixture f;
    const uint8_t file[] = {0xFF, 0xFF, 0xD8, 0xFF, 0xC4, 0x00, 0xFE, 0x00, 0xFE, 0x04};
    D3DXIMAGE_INFO info;
    EXPECT_EQ(D3DXGetImageInfoFromFileInMemory(file, UINT(sizeof file), &info), D3DXERR_INVALIDDATA);
    IDirect3DTexture9* texture = nullptr;
    EXPECT_EQ(D3DXCreateTextureFromFileInMemory(f.device.get(), file, UINT(sizeof file), &texture),
              D3DXERR_INVALIDDATA);
    EXPECT_EQ(texture, nullptr);
}

// A table of exactly 256 symbols is legal and is left to the decoder (which
// then finds no scan: still invalid data, but no out-of-bounds write).
TEST(RobustnessRegression, JpegHuffmanTableOf256SymbolsIsNotRefusedForItsSize) {
    std::vector<uint8_t> file = {0xFF, 0xD8};
    const size_t length = 2 + 1 + 16 + 256;
    file.insert(file.end(), {0xFF, 0xC4, uint8_t(length >> 8), uint8_t(length & 0xFF), 0x00});
    for (int i = 0; i < 16; ++i) file.push_back(16);
    for (int i = 0; i < 256; ++i) file.push_back(uint8_t(i));
    file.insert(file.end(), {0xFF, 0xD9});
    D3DXIMAGE_INFO info;
    const HRESULT hr = D3DXGetImageInfoFromFileInMemory(file.data(), UINT(file.size()), &info);
    EXPECT_EQ(hr, D3DXERR_INVALIDDATA);  // no frame header: stb's own answer
}

// state_sequence fuzzer (docs/robustness.md, finding 4): D3DRS_FILLMODE
// takes any DWORD (SetRenderState checks no values), and a triangle drawn
// with a value other than D3DFILL_POINT (1), D3DFILL_WIREFRAME (2) or
// D3DFILL_SOLID (3) made the renderer convert it to itself again and again
// until the stack overflowed. D3D9 leaves such values undefined; soft9
// fills (docs/robustness.md). The draw succeeds, fills, and the device
// draws a wireframe afterwards.
TEST(RobustnessRegression, FillModesOutsideTheEnumFillInsteadOfRecursing) {
    DeviceFixture f(16, 16);
    struct Vertex {
        float x, y, z, rhw;
        D3DCOLOR color;
    };
    // A pre-transformed triangle over the upper left half: (4, 4) is well
    // inside it, (14, 14) outside.
    const Vertex triangle[3] = {
        {0, 0, 0.5f, 1, 0xffff0000}, {16, 0, 0.5f, 1, 0xffff0000}, {0, 16, 0.5f, 1, 0xffff0000}};
    ComPtr<IDirect3DSurface9> backBuffer = f.BackBuffer();
    RenderTargetReader reader(f.device.get(), backBuffer.get(), 4);
    ASSERT_EQ(f.device->SetFVF(D3DFVF_XYZRHW | D3DFVF_DIFFUSE), D3D_OK);
    ASSERT_EQ(f.device->SetRenderState(D3DRS_CULLMODE, D3DCULL_NONE), D3D_OK);
    for (DWORD fillMode : {DWORD(0), DWORD(4), DWORD(0x7fffffff), DWORD(0xffffffff)}) {
        SCOPED_TRACE(fillMode);
        EXPECT_EQ(f.device->SetRenderState(D3DRS_FILLMODE, fillMode), D3D_OK);
        ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
        ASSERT_EQ(f.device->BeginScene(), D3D_OK);
        EXPECT_EQ(f.device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, sizeof triangle[0]), D3D_OK);
        ASSERT_EQ(f.device->EndScene(), D3D_OK);
        reader.Update();
        EXPECT_EQ(uint32_t(reader.At(4, 4)), 0xffff0000u);
        EXPECT_EQ(uint32_t(reader.At(14, 14)), 0xff000000u);
    }
    // Wireframe still outlines: the inside of the triangle stays clear.
    EXPECT_EQ(f.device->SetRenderState(D3DRS_FILLMODE, D3DFILL_WIREFRAME), D3D_OK);
    ASSERT_EQ(f.device->Clear(0, nullptr, D3DCLEAR_TARGET, 0xff000000, 1.0f, 0), D3D_OK);
    ASSERT_EQ(f.device->BeginScene(), D3D_OK);
    EXPECT_EQ(f.device->DrawPrimitiveUP(D3DPT_TRIANGLELIST, 1, triangle, sizeof triangle[0]), D3D_OK);
    ASSERT_EQ(f.device->EndScene(), D3D_OK);
    reader.Update();
    EXPECT_EQ(uint32_t(reader.At(4, 4)), 0xff000000u);
}

// d3dx_image fuzzer (finding 5): a PNG whose first IDAT chunk is empty.
// Debian's stb_image 2.27 then copied the chunk's 0 bytes into a buffer it
// had not allocated (memcpy to NULL: undefined behaviour, UBSan). An empty
// IDAT adds nothing to the image data, the concatenation of the IDAT
// chunks (PNG 11.2.4), so the file is the image of its other chunks.
// This is the fuzzer's minimized input (IHDR 5x3, 8-bit grey, with CRCs
// of 0, which stb does not check) ...
const uint8_t kPngEndingInAnEmptyIdat[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
    0x44, 0x52, 0x00, 0x00, 0x00, 0x05, 0x00, 0x00, 0x00, 0x03, 0x08, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x49, 0x44, 0x41, 0x54};

// ... and a valid 1x1 grey PNG (zlib stream of the one row: filter 0,
// grey 0x80, written as a stored block) with an empty IDAT before the one
// that holds the data.
std::vector<uint8_t> GreyPngWithEmptyFirstIdat() {
    auto be32 = [](std::vector<uint8_t>* out, uint32_t v) {
        for (int shift = 24; shift >= 0; shift -= 8) out->push_back(uint8_t(v >> shift));
    };
    auto chunk = [&](std::vector<uint8_t>* out, const char* type, const std::vector<uint8_t>& data) {
        be32(out, uint32_t(data.size()));
        out->insert(out->end(), type, type + 4);
        out->insert(out->end(), data.begin(), data.end());
        be32(out, 0);  // CRC: stb does not check it
    };
    std::vector<uint8_t> file = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a};
    chunk(&file, "IHDR", {0, 0, 0, 1, 0, 0, 0, 1, 8, 0, 0, 0, 0});  // 1x1, 8-bit grey
    chunk(&file, "IDAT", {});
    // zlib: header 0x78 0x01; a final stored block of 2 bytes (LEN 2,
    // NLEN ~2); the row; Adler-32 of {0x00, 0x80}: a = 1 + 0 + 0x80 = 0x81,
    // b = 1 + 0x81 = 0x82.
    chunk(&file, "IDAT", {0x78, 0x01, 0x01, 0x02, 0x00, 0xfd, 0xff, 0x00, 0x80, 0x00, 0x82, 0x00, 0x81});
    chunk(&file, "IEND", {});
    return file;
}

TEST(RobustnessRegression, PngWithAnEmptyFirstIdatChunk) {
    DeviceFixture f;
    IDirect3DTexture9* texture = nullptr;
    // No image data at all: invalid data, without undefined behaviour.
    EXPECT_EQ(D3DXCreateTextureFromFileInMemory(f.device.get(), kPngEndingInAnEmptyIdat,
                                                UINT(sizeof kPngEndingInAnEmptyIdat), &texture),
              D3DXERR_INVALIDDATA);
    EXPECT_EQ(texture, nullptr);

    // The empty chunk before the data changes nothing: one grey texel.
    const std::vector<uint8_t> file = GreyPngWithEmptyFirstIdat();
    D3DXIMAGE_INFO info;
    ASSERT_EQ(D3DXGetImageInfoFromFileInMemory(file.data(), UINT(file.size()), &info), D3D_OK);
    EXPECT_EQ(info.Width, 1u);
    EXPECT_EQ(info.Height, 1u);
    EXPECT_EQ(info.ImageFileFormat, D3DXIFF_PNG);
    ASSERT_EQ(D3DXCreateTextureFromFileInMemoryEx(f.device.get(), file.data(), UINT(file.size()), 1, 1, 1, 0,
                                                  D3DFMT_A8R8G8B8, D3DPOOL_MANAGED, D3DX_FILTER_NONE,
                                                  D3DX_FILTER_NONE, 0, nullptr, nullptr, &texture),
              D3D_OK);
    ComPtr<IDirect3DTexture9> held(texture);
    D3DLOCKED_RECT locked;
    ASSERT_EQ(texture->LockRect(0, &locked, nullptr, D3DLOCK_READONLY), D3D_OK);
    uint32_t texel = 0;
    std::memcpy(&texel, locked.pBits, 4);
    texture->UnlockRect(0);
    EXPECT_EQ(texel, 0xff808080u);  // grey 0x80 in every channel, opaque
}

// d3dx_image fuzzer (finding 9): a small PNG whose second IDAT claims
// 0x5500001B bytes. Debian's stb_image 2.27 grew its data buffer to that
// size (a 2 GiB realloc, over the fuzzer's memory limit) before finding
// the data missing. The file is invalid data, now refused before stb
// allocates (the allocation itself shows only under a memory limit, as in
// the fuzzer).
TEST(RobustnessRegression, PngWithAnIdatChunkLongerThanTheFileIsInvalidData) {
    DeviceFixture f;
    std::vector<uint8_t> file = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a,
                                 0x00, 0x00, 0x00, 0x0d, 'I', 'H', 'D', 'R', 0, 0, 0, 5, 0, 0, 0, 3, 8, 0, 0, 0, 0,
                                 0, 0, 0, 0,                                           // IHDR's CRC (unchecked)
                                 0x55, 0x00, 0x00, 0x1b, 'I', 'D', 'A', 'T', 0x78, 0x5e};  // 2 of 0x5500001B bytes
    IDirect3DTexture9* texture = nullptr;
    EXPECT_EQ(D3DXCreateTextureFromFileInMemory(f.device.get(), file.data(), UINT(file.size()), &texture),
              D3DXERR_INVALIDDATA);
    EXPECT_EQ(texture, nullptr);
}

}  // namespace
