#include "core/raster/blit.h"

#include "core/raster/grid_texel.h"

#include "core/sched/worker_pool.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace soft9 {
namespace {

// Below this many destination pixels a blit runs on the calling thread.
constexpr size_t kParallelPixels = size_t(64) << 10;
constexpr unsigned kMinBandRows = 16;

// Runs rows(top, bottom) over [0, height) in bands, on the worker pool when
// the job is large. Bands never share destination rows, so the result does
// not depend on the thread count.
template <class RowsFn>
void ForEachBand(unsigned height, size_t pixels, const RowsFn& rows) {
    WorkerPool& pool = WorkerPool::Instance();
    const unsigned threads = pool.ThreadCount();
    if (pixels < kParallelPixels || threads <= 1 || height < 2 * kMinBandRows) {
        rows(0u, height);
        return;
    }
    unsigned bands = std::min(threads * 4, height / kMinBandRows);
    const unsigned bandRows = (height + bands - 1) / bands;
    bands = (height + bandRows - 1) / bandRows;
    pool.ParallelFor(bands, [&](unsigned band) {
        const unsigned top = band * bandRows;
        rows(top, std::min(height, top + bandRows));
    });
}

// Conversion and filtering go through the float4 codec with channels held
// on their format's integer grid (grid_texel.h): full precision for 10-bit,
// 16-bit and float formats, and exact ties (rounded half up) for the
// dyadic weights of 2:1 and 1:2 stretches.
using Texel = GridTexel;

// Point sampling: the source texel whose area [i, i+1) holds the center of
// destination pixel d, that is floor((d + 0.5) * srcSize / dstSize), in
// exact integer arithmetic.
unsigned PointIndex(unsigned d, unsigned srcSize, unsigned dstSize) {
    const unsigned long long i = ((2ull * d + 1) * srcSize) / (2ull * dstSize);
    return unsigned(std::min<unsigned long long>(i, srcSize - 1));
}

// Linear sampling along one axis: the two texels around the center's
// position u = (d + 0.5) * srcSize / dstSize - 0.5 (texel centers at
// i + 0.5) and the weight of the second one, clamped to [0, srcSize - 1].
struct LinearTap {
    unsigned i0, i1;
    double w1;
};

LinearTap LinearIndex(unsigned d, unsigned srcSize, unsigned dstSize) {
    const double u = (double(d) + 0.5) * double(srcSize) / double(dstSize) - 0.5;
    const double fl = std::floor(u);
    const long long base = (long long)fl;
    const double w1 = u - fl;
    const long long last = (long long)srcSize - 1;
    const auto clamp = [&](long long i) { return unsigned(std::max(0ll, std::min(last, i))); };
    return {clamp(base), clamp(base + 1), w1};
}

}  // namespace

bool BlockAligned(const FormatInfo& info, const BlitRect& rect, unsigned surfaceWidth, unsigned surfaceHeight) {
    const unsigned bw = info.blockWidth, bh = info.blockHeight;
    return rect.left % bw == 0 && rect.top % bh == 0 && (rect.right % bw == 0 || rect.right == surfaceWidth) &&
           (rect.bottom % bh == 0 || rect.bottom == surfaceHeight);
}

void CopyPixels(const BlitSurface& src, const BlitRect& srcRect, const BlitSurface& dst, unsigned dstX,
                unsigned dstY) {
    const FormatInfo& info = *src.info;
    const unsigned bw = info.blockWidth, bh = info.blockHeight;
    const unsigned blocksWide = (srcRect.Width() + bw - 1) / bw;
    const unsigned blockRows = (srcRect.Height() + bh - 1) / bh;
    const size_t rowBytes = size_t(blocksWide) * info.bytesPerBlock;
    const size_t srcX = size_t(srcRect.left / bw) * info.bytesPerBlock;
    const size_t dstXBytes = size_t(dstX / bw) * info.bytesPerBlock;
    const unsigned srcRow0 = srcRect.top / bh, dstRow0 = dstY / bh;
    ForEachBand(blockRows, size_t(blocksWide) * blockRows * bw * bh, [&](unsigned top, unsigned bottom) {
        for (unsigned y = top; y < bottom; ++y) {
            // memmove: the same surface may hold both rectangles side by side.
            std::memmove(dst.data + (dstRow0 + y) * dst.pitch + dstXBytes, src.data + (srcRow0 + y) * src.pitch + srcX,
                         rowBytes);
        }
    });
}

bool CanStretchPixels(D3DFORMAT from, D3DFORMAT to) {
    const FormatInfo* info = FindFormat(from);
    if (from == to && info && info->blockWidth == 1 && info->blockHeight == 1) return true;
    const FormatInfo* out = FindFormat(to);
    return info && out && CanDecodeGridTexels(*info) && CanEncodeGridTexels(*out);
}

void StretchPixels(const BlitSurface& src, const BlitRect& srcRect, const BlitSurface& dst, const BlitRect& dstRect,
                   BlitFilter filter) {
    const unsigned sw = srcRect.Width(), sh = srcRect.Height();
    const unsigned dw = dstRect.Width(), dh = dstRect.Height();
    const unsigned srcBpp = src.info->bytesPerBlock, dstBpp = dst.info->bytesPerBlock;
    const D3DFORMAT srcFormat = src.info->format, dstFormat = dst.info->format;
    const TexelGrid srcGrid = GridOf(*src.info), dstGrid = GridOf(*dst.info);
    const size_t pixels = size_t(dw) * dh;
    const auto srcPixel = [&](unsigned x, unsigned y) {
        return src.data + size_t(srcRect.top + y) * src.pitch + size_t(srcRect.left + x) * srcBpp;
    };
    const auto dstRow = [&](unsigned y) {
        return dst.data + size_t(dstRect.top + y) * dst.pitch + size_t(dstRect.left) * dstBpp;
    };

    if (filter == BlitFilter::Point) {
        std::vector<unsigned> columns(dw);
        for (unsigned x = 0; x < dw; ++x) columns[x] = PointIndex(x, sw, dw);
        const bool raw = srcFormat == dstFormat;
        ForEachBand(dh, pixels, [&](unsigned top, unsigned bottom) {
            for (unsigned y = top; y < bottom; ++y) {
                const unsigned sy = PointIndex(y, sh, dh);
                uint8_t* out = dstRow(y);
                for (unsigned x = 0; x < dw; ++x, out += dstBpp) {
                    const uint8_t* in = srcPixel(columns[x], sy);
                    if (raw) {
                        std::memcpy(out, in, dstBpp);
                    } else {
                        Texel t;
                        DecodeGridTexel(srcGrid, in, &t);
                        EncodeGridTexel(srcGrid, t, dstGrid, out);
                    }
                }
            }
        });
        return;
    }

    std::vector<LinearTap> columns(dw);
    for (unsigned x = 0; x < dw; ++x) columns[x] = LinearIndex(x, sw, dw);
    ForEachBand(dh, pixels, [&](unsigned top, unsigned bottom) {
        // The two source rows a destination row reads, decoded once.
        std::vector<Texel> row0(sw), row1(sw);
        for (unsigned y = top; y < bottom; ++y) {
            const LinearTap v = LinearIndex(y, sh, dh);
            for (unsigned x = 0; x < sw; ++x) {
                DecodeGridTexel(srcGrid, srcPixel(x, v.i0), &row0[x]);
                DecodeGridTexel(srcGrid, srcPixel(x, v.i1), &row1[x]);
            }
            uint8_t* out = dstRow(y);
            for (unsigned x = 0; x < dw; ++x, out += dstBpp) {
                const LinearTap& h = columns[x];
                Texel t;
                for (unsigned c = 0; c < 4; ++c) {
                    const double top0 = row0[h.i0].c[c] * (1.0 - h.w1) + row0[h.i1].c[c] * h.w1;
                    const double bot0 = row1[h.i0].c[c] * (1.0 - h.w1) + row1[h.i1].c[c] * h.w1;
                    t.c[c] = top0 * (1.0 - v.w1) + bot0 * v.w1;
                }
                EncodeGridTexel(srcGrid, t, dstGrid, out);
            }
        }
    });
}

}  // namespace soft9
