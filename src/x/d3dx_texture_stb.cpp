// stb_image and stb_image_write, compiled here once (static functions, so
// libsoft9x exports none of them and a program's own stb copy cannot clash).
// Only the decoders of the file formats D3DX9 reads are built; images
// larger than kMaxImageDimension on a side are refused by stb itself.
#include "x/d3dx_texture_stb.h"

#include "x/d3dx_texture_image.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_JPEG
#define STBI_ONLY_PNG
#define STBI_ONLY_BMP
#define STBI_ONLY_TGA
#define STBI_ONLY_HDR
#define STBI_ONLY_PNM
#define STBI_NO_STDIO
#define STBI_MAX_DIMENSIONS 16384
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
// Not STBI_WRITE_NO_STDIO: this stb_image_write version puts the HDR
// encoder under it too.

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace soft9 {
namespace d3dx {
namespace {

static_assert(kMaxImageDimension == 16384, "STBI_MAX_DIMENSIONS above follows kMaxImageDimension");

// stb takes int sizes.
bool FitsInt(size_t size) { return size > 0 && size <= 0x7fffffff; }

void AppendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<uint8_t>*>(context);
    const auto* bytes = static_cast<const uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

// stb_image's Radiance RLE decoder loops forever on a run count of 0,
// which is also what it reads past the end of the data. This walks the
// scanlines the way stb will and refuses files that would make it do so;
// files stb rejects by itself (bad header, wrong scanline length) are left
// to it.
bool HdrRunsTerminate(const uint8_t* data, size_t size) {
    const uint8_t* end = data + size;
    const uint8_t* p = data;
    auto nextLine = [&](std::string* line) {
        line->clear();
        while (p < end && *p != '\n') line->push_back(char(*p++));
        if (p == end) return false;
        ++p;
        return true;
    };
    std::string line;
    if (!nextLine(&line)) return true;  // stb rejects the header itself
    do {
        if (!nextLine(&line)) return true;
    } while (!line.empty());
    if (!nextLine(&line)) return true;
    int height = 0, width = 0;
    if (std::sscanf(line.c_str(), "-Y %d +X %d", &height, &width) != 2 || height <= 0 || width <= 0) return true;
    if (width < 8 || width >= 32768) return true;  // flat pixels: bounded loops
    for (int row = 0; row < height; ++row) {
        if (end - p < 4) return false;
        if (p[0] != 2 || p[1] != 2 || (p[2] & 0x80)) return true;  // flat from here on
        if (((p[2] << 8) | p[3]) != width) return true;               // stb: "invalid decoded scanline length"
        p += 4;
        for (int channel = 0; channel < 4; ++channel) {
            int filled = 0;
            while (filled < width) {
                if (p == end) return false;
                int count = *p++;
                if (count > 128) {
                    if (p == end) return false;
                    ++p;
                    count -= 128;
                } else {
                    if (count == 0) return false;
                    if (count <= width - filled && end - p < count) return false;
                    p += std::min<ptrdiff_t>(count, end - p);
                }
                if (count > width - filled) return true;  // stb: "bad RLE data in HDR"
                filled += count;
            }
        }
    }
    return true;
}

// stb_image 2.27 (Debian 12's) builds each JPEG Huffman table into arrays
// of 257 entries without checking that the table's 16 code counts add up
// to at most 256: a DHT segment with larger counts makes it write past
// them (UBSan: "index 257 out of bounds", found by d3dx_texture_fuzz_test
// under scripts/asan.sh). The JPEG format allows at most 256 symbols per
// table, so this walks the file's marker segments the way a decoder does
// and refuses a file with a table that claims more; everything else is
// left to stb.
bool JpegHuffmanTablesFit(const uint8_t* data, size_t size) {
    // The start-of-image marker as stb reads every marker: 0xFF, any
    // number of 0xFF fill bytes, the code (the d3dx_image fuzzer found a
    // table past "FF FF D8", which an FF D8 test missed).
    size_t at = 0;
    while (at < size && data[at] == 0xFF) ++at;
    if (at < 1 || at >= size || data[at] != 0xD8) return true;  // not a JPEG
    ++at;
    while (at + 4 <= size) {
        if (data[at] != 0xFF) {  // entropy-coded data: skip to the next marker
            ++at;
            continue;
        }
        const uint8_t marker = data[at + 1];
        // Fill bytes, stuffed zeros and the markers without a length.
        if (marker == 0xFF || marker == 0x00 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD8)) {
            at += marker == 0xFF ? 1 : 2;
            continue;
        }
        if (marker == 0xD9) return true;  // end of image
        const size_t length = size_t(data[at + 2]) << 8 | data[at + 3];
        if (length < 2) return true;  // stb refuses it itself
        if (marker == 0xC4) {
            // As stb reads it: a table starting inside the segment is read
            // whole, past the segment's end if need be, and bytes past the
            // end of the file read as 0.
            const size_t end = at + 2 + length;
            for (size_t table = at + 4; table < end;) {
                size_t symbols = 0;
                for (size_t i = table + 1; i < table + 17; ++i) symbols += i < size ? data[i] : 0;
                if (symbols > 256) return false;
                table += 17 + symbols;
            }
        }
        at += 2 + length;
    }
    return true;
}

// stb_image 2.27 copies each PNG IDAT chunk into a buffer it allocates
// only for a non-empty chunk: an empty first IDAT makes it memcpy to a
// null pointer (undefined behaviour; UBSan, d3dx_image fuzzer). The image
// data is the concatenation of the IDAT chunks' data (PNG, 11.2.4 IDAT),
// so empty ones carry nothing: this copies a PNG without them, and
// returns false (no copy needed) for other files and PNGs without one.
bool CopyWithoutEmptyPngDataChunks(const uint8_t* data, size_t size, std::vector<uint8_t>* copy) {
    static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    if (size < 8 || std::memcmp(data, kSignature, 8) != 0) return false;
    copy->assign(data, data + 8);
    bool dropped = false;
    size_t at = 8;
    // Chunks: a big-endian length, a 4-byte type, the data, a CRC (which
    // stb reads after the data, so an empty IDAT at the very end of the
    // file reaches the copy without one).
    while (at + 8 <= size) {
        const size_t length = size_t(data[at]) << 24 | size_t(data[at + 1]) << 16 | size_t(data[at + 2]) << 8 |
                              data[at + 3];
        if (length == 0 && std::memcmp(data + at + 4, "IDAT", 4) == 0) {
            dropped = true;
            at += std::min<size_t>(12, size - at);
            continue;
        }
        if (at + 12 > size || length > size - at - 12) break;  // a truncated chunk: left to stb as it is
        copy->insert(copy->end(), data + at, data + at + 12 + length);
        at += 12 + length;
    }
    copy->insert(copy->end(), data + at, data + size);
    return dropped;
}

// stb_image 2.27 grows its PNG data buffer to an IDAT chunk's claimed
// length before reading the chunk: a 300-byte file claiming a chunk of a
// gigabyte made it allocate 2 GiB (d3dx_image fuzzer), and then fail, the
// data not being there. A PNG with an IDAT longer than the rest of the file
// is refused first: the same answer, without the allocation.
bool PngDataChunksFit(const uint8_t* data, size_t size) {
    static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    if (size < 8 || std::memcmp(data, kSignature, 8) != 0) return true;  // not a PNG
    for (size_t at = 8; at + 8 <= size;) {
        const size_t length = size_t(data[at]) << 24 | size_t(data[at + 1]) << 16 | size_t(data[at + 2]) << 8 |
                              data[at + 3];
        if (length > size - at - 8) return std::memcmp(data + at + 4, "IDAT", 4) != 0;
        at += 12 + length;
    }
    return true;
}

}  // namespace

bool StbImageInfo(const uint8_t* data, size_t size, int* width, int* height, int* channels, bool* isHdr) {
    if (!FitsInt(size) || !JpegHuffmanTablesFit(data, size)) return false;
    if (!stbi_info_from_memory(data, int(size), width, height, channels)) return false;
    *isHdr = stbi_is_hdr_from_memory(data, int(size)) != 0;
    return *width > 0 && *height > 0;
}

bool StbLoadRgba8(const uint8_t* data, size_t size, int* width, int* height, std::vector<uint8_t>* rgba) {
    std::vector<uint8_t> cleaned;
    if (CopyWithoutEmptyPngDataChunks(data, size, &cleaned)) {
        data = cleaned.data();
        size = cleaned.size();
    }
    if (!FitsInt(size) || !JpegHuffmanTablesFit(data, size) || !PngDataChunksFit(data, size)) return false;
    int channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(data, int(size), width, height, &channels, 4);
    if (!pixels) return false;
    rgba->assign(pixels, pixels + size_t(*width) * size_t(*height) * 4);
    stbi_image_free(pixels);
    return true;
}

bool StbLoadRgbaFloat(const uint8_t* data, size_t size, int* width, int* height, std::vector<float>* rgba) {
    std::vector<uint8_t> cleaned;
    if (CopyWithoutEmptyPngDataChunks(data, size, &cleaned)) {
        data = cleaned.data();
        size = cleaned.size();
    }
    if (!FitsInt(size) || !HdrRunsTerminate(data, size) || !JpegHuffmanTablesFit(data, size) ||
        !PngDataChunksFit(data, size))
        return false;
    int channels = 0;
    float* pixels = stbi_loadf_from_memory(data, int(size), width, height, &channels, 4);
    if (!pixels) return false;
    rgba->assign(pixels, pixels + size_t(*width) * size_t(*height) * 4);
    stbi_image_free(pixels);
    return true;
}

bool StbWriteImage(StbFileKind kind, int width, int height, const void* rgba, std::vector<uint8_t>* out) {
    out->clear();
    int ok = 0;
    switch (kind) {
        case StbFileKind::Png:
            ok = stbi_write_png_to_func(AppendBytes, out, width, height, 4, rgba, width * 4);
            break;
        case StbFileKind::Bmp:
            ok = stbi_write_bmp_to_func(AppendBytes, out, width, height, 4, rgba);
            break;
        case StbFileKind::Tga:
            ok = stbi_write_tga_to_func(AppendBytes, out, width, height, 4, rgba);
            break;
        case StbFileKind::Jpg:
            ok = stbi_write_jpg_to_func(AppendBytes, out, width, height, 4, rgba, 95);
            break;
        case StbFileKind::Hdr:
            ok = stbi_write_hdr_to_func(AppendBytes, out, width, height, 4, static_cast<const float*>(rgba));
            break;
    }
    return ok != 0 && !out->empty();
}

}  // namespace d3dx
}  // namespace soft9
