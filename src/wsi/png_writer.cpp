#include "wsi/png_writer.h"

#include <png.h>

#include <cstdio>
#include <vector>

namespace soft9 {
namespace {

// libpng reports errors by longjmp; everything that must be cleaned up after
// one lives outside the function that calls setjmp.
struct PngWriteState {
    FILE* file = nullptr;
    png_structp png = nullptr;
    png_infop info = nullptr;
    std::vector<png_byte> row;
};

bool WriteRows(PngWriteState& state, UINT width, UINT height, const uint32_t* pixels, size_t stride) {
    if (setjmp(png_jmpbuf(state.png))) return false;
    png_init_io(state.png, state.file);
    png_set_IHDR(state.png, state.info, width, height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // Frames are captured often: favour speed over the last few percent of size.
    png_set_compression_level(state.png, 3);
    png_write_info(state.png, state.info);
    for (UINT y = 0; y < height; ++y) {
        const uint32_t* src = pixels + size_t(y) * stride;
        png_byte* dst = state.row.data();
        for (UINT x = 0; x < width; ++x) {
            const uint32_t c = src[x];
            dst[4 * x + 0] = png_byte(c >> 16);
            dst[4 * x + 1] = png_byte(c >> 8);
            dst[4 * x + 2] = png_byte(c);
            dst[4 * x + 3] = png_byte(c >> 24);
        }
        png_write_row(state.png, dst);
    }
    png_write_end(state.png, nullptr);
    return true;
}

}  // namespace

bool WritePngFile(const char* path, UINT width, UINT height, const uint32_t* pixels, size_t stride) {
    if (!path || !pixels || width == 0 || height == 0) return false;
    PngWriteState state;
    try {
        state.row.resize(size_t(width) * 4);
    } catch (const std::bad_alloc&) {
        return false;
    }
    state.file = std::fopen(path, "wb");
    if (!state.file) return false;
    bool ok = false;
    state.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    if (state.png) state.info = png_create_info_struct(state.png);
    if (state.png && state.info) ok = WriteRows(state, width, height, pixels, stride);
    png_destroy_write_struct(state.png ? &state.png : nullptr, state.info ? &state.info : nullptr);
    if (std::fclose(state.file) != 0) ok = false;
    if (!ok) std::remove(path);
    return ok;
}

}  // namespace soft9
