#include "image_compare.h"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace imgui_client {
namespace {

int ChannelDifference(const Image& a, const Image& b, size_t pixel) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(int(a.rgb[pixel * 3 + c]) - int(b.rgb[pixel * 3 + c])));
    return largest;
}

struct Box {
    int left, top, right, bottom;  // inclusive
};

// The bounding box of the 8-connected region of marked pixels that holds
// (x, y); clears the region's marks.
Box FloodRegion(std::vector<uint8_t>& marked, int width, int height, int x, int y) {
    Box box = {x, y, x, y};
    std::vector<std::pair<int, int>> pending = {{x, y}};
    marked[size_t(y) * width + x] = 0;
    while (!pending.empty()) {
        const auto [px, py] = pending.back();
        pending.pop_back();
        box = {std::min(box.left, px), std::min(box.top, py), std::max(box.right, px), std::max(box.bottom, py)};
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = px + dx, ny = py + dy;
                if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                uint8_t& mark = marked[size_t(ny) * width + nx];
                if (!mark) continue;
                mark = 0;
                pending.push_back({nx, ny});
            }
        }
    }
    return box;
}

}  // namespace

bool Comparison::passes() const {
    return sameSize && matchingFraction >= kMinMatchingFraction && largestRegionWidth <= kMaxRegionSize &&
           largestRegionHeight <= kMaxRegionSize;
}

Comparison CompareImages(const Image& actual, const Image& reference) {
    Comparison result;
    result.sameSize = actual.width == reference.width && actual.height == reference.height &&
                      actual.rgb.size() == reference.rgb.size() && !actual.rgb.empty();
    if (!result.sameSize) return result;
    const int width = actual.width, height = actual.height;
    const size_t pixels = size_t(width) * height;
    std::vector<uint8_t> marked(pixels, 0);
    for (size_t i = 0; i < pixels; ++i) {
        const int difference = ChannelDifference(actual, reference, i);
        result.maxChannelDifference = std::max(result.maxChannelDifference, difference);
        if (difference > kChannelTolerance) {
            marked[i] = 1;
            ++result.differing;
        }
    }
    result.matchingFraction = double(pixels - size_t(result.differing)) / double(pixels);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            if (!marked[size_t(y) * width + x]) continue;
            const Box box = FloodRegion(marked, width, height, x, y);
            const int w = box.right - box.left + 1, h = box.bottom - box.top + 1;
            if (std::max(w, h) > std::max(result.largestRegionWidth, result.largestRegionHeight)) {
                result.largestRegionWidth = w;
                result.largestRegionHeight = h;
                result.largestRegionX = box.left;
                result.largestRegionY = box.top;
            }
        }
    }
    return result;
}

Image DifferenceImage(const Image& actual, const Image& reference) {
    Image out = reference;
    if (actual.rgb.size() != reference.rgb.size()) return out;
    for (size_t i = 0; i < out.rgb.size() / 3; ++i) {
        const bool differs = ChannelDifference(actual, reference, i) > kChannelTolerance;
        for (int c = 0; c < 3; ++c) out.rgb[i * 3 + c] = differs ? 255 : uint8_t(reference.rgb[i * 3 + c] / 4);
    }
    return out;
}

bool WritePng(const Image& image, const std::string& path) {
    FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return false;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    bool ok = png && info && !setjmp(png_jmpbuf(png));
    if (ok) {
        png_init_io(png, file);
        png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB,
                     PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_write_info(png, info);
        for (int y = 0; y < image.height; ++y)
            png_write_row(png, const_cast<png_bytep>(image.rgb.data() + size_t(y) * image.width * 3));
        png_write_end(png, nullptr);
    }
    png_destroy_write_struct(&png, &info);
    return std::fclose(file) == 0 && ok;
}

}  // namespace imgui_client
