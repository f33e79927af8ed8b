#include "core/raster/blit.h"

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

// One pixel as four channels (r, g, b, a).
//
// The conversion goes through D3DCOLOR (DecodeToD3DColor/EncodeD3DColor),
// the codec issue 2 landed: exact for formats of up to 8 bits per channel,
// 8-bit precision for wider ones. When the float4 codec of issue 3 lands,
// these two functions are the only place to switch.
//
// Channels are kept on the 0..255 scale of D3DCOLOR, not normalized: with
// dyadic filter weights (0.25, 0.5, ...) the interpolation is then exact in
// doubles, so ties round the way the definition says (half up).
struct Texel {
    double c[4];
};

bool DecodeTexel(D3DFORMAT format, const uint8_t* src, Texel* out) {
    D3DCOLOR color;
    if (!DecodeToD3DColor(format, src, &color)) return false;
    out->c[0] = double((color >> 16) & 0xff);
    out->c[1] = double((color >> 8) & 0xff);
    out->c[2] = double(color & 0xff);
    out->c[3] = double((color >> 24) & 0xff);
    return true;
}

D3DCOLOR ToByte(double x) {
    if (!(x > 0.0)) return 0;  // also NaN
    if (x >= 255.0) return 255;
    return D3DCOLOR(std::floor(x + 0.5));
}

void EncodeTexel(D3DFORMAT format, const Texel& texel, uint8_t* dst) {
    const D3DCOLOR color = (ToByte(texel.c[3]) << 24) | (ToByte(texel.c[0]) << 16) | (ToByte(texel.c[1]) << 8) |
                           ToByte(texel.c[2]);
    EncodeD3DColor(format, color, dst);
}

bool Decodable(D3DFORMAT format) {
    const FormatInfo* info = FindFormat(format);
    if (!info || info->blockWidth != 1 || info->blockHeight != 1 || info->bytesPerBlock > 16) return false;
    uint8_t zero[16] = {};
    D3DCOLOR ignored;
    return DecodeToD3DColor(format, zero, &ignored);
}

bool Encodable(D3DFORMAT format) {
    const FormatInfo* info = FindFormat(format);
    if (!info || info->blockWidth != 1 || info->blockHeight != 1 || info->bytesPerBlock > 16) return false;
    uint8_t scratch[16];
    return EncodeD3DColor(format, 0, scratch);
}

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
    return Decodable(from) && Encodable(to);
}

void StretchPixels(const BlitSurface& src, const BlitRect& srcRect, const BlitSurface& dst, const BlitRect& dstRect,
                   BlitFilter filter) {
    const unsigned sw = srcRect.Width(), sh = srcRect.Height();
    const unsigned dw = dstRect.Width(), dh = dstRect.Height();
    const unsigned srcBpp = src.info->bytesPerBlock, dstBpp = dst.info->bytesPerBlock;
    const D3DFORMAT srcFormat = src.info->format, dstFormat = dst.info->format;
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
                        DecodeTexel(srcFormat, in, &t);
                        EncodeTexel(dstFormat, t, out);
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
                DecodeTexel(srcFormat, srcPixel(x, v.i0), &row0[x]);
                DecodeTexel(srcFormat, srcPixel(x, v.i1), &row1[x]);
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
                EncodeTexel(dstFormat, t, out);
            }
        }
    });
}

}  // namespace soft9
