#include "core/raster/clear.h"

#include "core/sched/worker_pool.h"

#include <algorithm>
#include <cstring>

namespace soft9 {
namespace {

// Below this many bytes a fill runs on the calling thread: waking workers
// costs more than writing a few hundred kilobytes.
constexpr size_t kParallelBytes = size_t(256) << 10;
// Rows per band: small enough to balance the workers, large enough that a
// band is many cache lines.
constexpr unsigned kMinBandRows = 16;

// Runs rows(top, bottom) over [rect.top, rect.bottom) in bands, in parallel
// when the rect is large.
template <class RowsFn>
void ForEachBand(const ClearRect& rect, size_t rowBytes, const RowsFn& rows) {
    const unsigned height = rect.bottom - rect.top;
    const size_t bytes = rowBytes * height;
    WorkerPool& pool = WorkerPool::Instance();
    const unsigned threads = pool.ThreadCount();
    if (bytes < kParallelBytes || threads <= 1 || height < 2 * kMinBandRows) {
        rows(rect.top, rect.bottom);
        return;
    }
    // Four bands per thread evens out threads that start late.
    unsigned bands = std::min(threads * 4, height / kMinBandRows);
    const unsigned bandRows = (height + bands - 1) / bands;
    bands = (height + bandRows - 1) / bandRows;
    pool.ParallelFor(bands, [&](unsigned band) {
        const unsigned top = rect.top + band * bandRows;
        const unsigned bottom = std::min(rect.bottom, top + bandRows);
        rows(top, bottom);
    });
}

// Fills n pixels of sizeof(T) bytes at dst with the pattern. The memcpy
// keeps the kernels correct for any alignment of dst; compilers turn the
// loops into (unaligned) vector stores all the same.
template <class T>
void FillPixels(uint8_t* dst, size_t n, T value) {
    for (size_t i = 0; i < n; ++i) std::memcpy(dst + i * sizeof(T), &value, sizeof(T));
}

template <class T>
void MaskPixels(uint8_t* dst, size_t n, T value, T keep) {
    for (size_t i = 0; i < n; ++i) {
        T pixel;
        std::memcpy(&pixel, dst + i * sizeof(T), sizeof(T));
        pixel = T((pixel & keep) | value);
        std::memcpy(dst + i * sizeof(T), &pixel, sizeof(T));
    }
}

}  // namespace

void FillRects(const ClearTarget& target, const ClearRect* rects, size_t count, const void* pixel) {
    const unsigned bpp = target.bytesPerPixel;
    uint8_t pattern[16] = {};
    std::memcpy(pattern, pixel, std::min(bpp, 16u));
    // Pixels whose bytes are all equal (0, 0xffffffff, gray levels...) are
    // plain memsets, the fastest fill there is.
    const bool uniform = std::all_of(pattern, pattern + bpp, [&](uint8_t b) { return b == pattern[0]; });
    for (size_t r = 0; r < count; ++r) {
        const ClearRect& rect = rects[r];
        const size_t n = rect.right - rect.left;
        const size_t rowBytes = n * bpp;
        ForEachBand(rect, rowBytes, [&](unsigned top, unsigned bottom) {
            for (unsigned y = top; y < bottom; ++y) {
                uint8_t* dst = target.data + y * target.pitch + size_t(rect.left) * bpp;
                if (uniform) {
                    std::memset(dst, pattern[0], rowBytes);
                    continue;
                }
                switch (bpp) {
                case 2: {
                    uint16_t v;
                    std::memcpy(&v, pattern, 2);
                    FillPixels(dst, n, v);
                    break;
                }
                case 4: {
                    uint32_t v;
                    std::memcpy(&v, pattern, 4);
                    FillPixels(dst, n, v);
                    break;
                }
                case 8: {
                    uint64_t v;
                    std::memcpy(&v, pattern, 8);
                    FillPixels(dst, n, v);
                    break;
                }
                default:
                    // 3, 6, 12, 16 byte pixels: copy the pattern forward,
                    // doubling the filled span each step.
                    std::memcpy(dst, pattern, bpp);
                    for (size_t done = bpp; done < rowBytes;) {
                        const size_t chunk = std::min(done, rowBytes - done);
                        std::memcpy(dst + done, dst, chunk);
                        done += chunk;
                    }
                    break;
                }
            }
        });
    }
}

void FillRectsMasked(const ClearTarget& target, const ClearRect* rects, size_t count, uint64_t value,
                     uint64_t mask) {
    const unsigned bpp = target.bytesPerPixel;
    const uint64_t keep = ~mask;
    value &= mask;
    for (size_t r = 0; r < count; ++r) {
        const ClearRect& rect = rects[r];
        const size_t n = rect.right - rect.left;
        ForEachBand(rect, n * bpp, [&](unsigned top, unsigned bottom) {
            for (unsigned y = top; y < bottom; ++y) {
                uint8_t* dst = target.data + y * target.pitch + size_t(rect.left) * bpp;
                switch (bpp) {
                case 1:
                    MaskPixels(dst, n, uint8_t(value), uint8_t(keep));
                    break;
                case 2:
                    MaskPixels(dst, n, uint16_t(value), uint16_t(keep));
                    break;
                case 4:
                    MaskPixels(dst, n, uint32_t(value), uint32_t(keep));
                    break;
                case 8:
                    MaskPixels(dst, n, value, keep);
                    break;
                default:
                    break;  // no depth/stencil format has other sizes
                }
            }
        });
    }
}

}  // namespace soft9
