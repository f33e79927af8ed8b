#include "core/texture/decoded_shadow.h"

#include "core/format/format_info.h"
#include "core/format/texel_codec.h"
#include "core/texture/srgb.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

namespace soft9 {
namespace {

std::atomic<size_t> g_totalBytes{0};

bool ReserveBytes(size_t bytes) {
    size_t held = g_totalBytes.load(std::memory_order_relaxed);
    do {
        if (bytes > DecodedShadow::kShadowBudgetBytes - std::min(held, DecodedShadow::kShadowBudgetBytes)) {
            return false;
        }
    } while (!g_totalBytes.compare_exchange_weak(held, held + bytes, std::memory_order_relaxed));
    return true;
}

unsigned FaceCount(const TextureView& view) { return view.type == TextureType::Cube ? 6 : 1; }

size_t LevelTexels(const TextureLevelView& level) {
    return size_t(level.width) * level.height * std::max(level.depth, 1u);
}

// The byte b whose UnormByteTable value is exactly x (bit for bit: -0.0 and
// NaN have none), or -1.
int ExactByte(float x, const float* unorm) {
    if (!(x >= 0.0f && x <= 1.0f)) return -1;
    const int b = int(x * 255.0f + 0.5f);
    uint32_t want, have;
    std::memcpy(&want, &x, 4);
    std::memcpy(&have, &unorm[b], 4);
    return want == have ? b : -1;
}

// Calls texel(x, y, z, value) for every texel of the level, decoded block by
// block with DecodeBlock (a block that fails to decode reads (0, 0, 0, 1),
// as the per-tap decoder gives). Stops and returns false when texel does.
template <class TexelFn>
bool ForEachTexel(const TextureView& source, const TextureLevelView& level, unsigned bw, unsigned bh, unsigned bytes,
                  TexelFn texel) {
    Float4 block[16];
    const unsigned depth = std::max(level.depth, 1u);
    for (unsigned z = 0; z < depth; ++z) {
        for (unsigned by = 0; by < level.height; by += bh) {
            const uint8_t* row = level.data + size_t(z) * level.slicePitch + size_t(by / bh) * level.rowPitch;
            for (unsigned bx = 0; bx < level.width; bx += bw) {
                if (!DecodeBlock(source.format, row + size_t(bx / bw) * bytes, block, source.palette)) {
                    for (Float4& t : block) t = {0, 0, 0, 1};
                }
                for (unsigned y = by; y < std::min(by + bh, level.height); ++y) {
                    for (unsigned x = bx; x < std::min(bx + bw, level.width); ++x) {
                        if (!texel(x, y, z, block[(y - by) * bw + (x - bx)])) return false;
                    }
                }
            }
        }
    }
    return true;
}

}  // namespace

DecodedShadow::~DecodedShadow() {
    if (built_) Release(built_.get());
}

size_t DecodedShadow::TotalBytes() { return g_totalBytes.load(std::memory_order_relaxed); }

bool DecodedShadow::Shadows(D3DFORMAT format) {
    if (format == D3DFMT_A8R8G8B8 || format == D3DFMT_X8R8G8B8) return false;  // sampled directly
    const FormatInfo* info = FindFormat(format);
    return info && !info->palettized && CanDecodeTexels(format);
}

void DecodedShadow::Release(Built* built) {
    std::vector<uint8_t>().swap(built->storage);
    if (built->reserved) g_totalBytes.fetch_sub(built->reserved, std::memory_order_relaxed);
    built->reserved = 0;
    built->generation = 0;
}

bool DecodedShadow::SameSource(const TextureView& source, const TextureView& built) {
    if (source.format != built.format || source.type != built.type || source.levelCount != built.levelCount) {
        return false;
    }
    for (unsigned f = 0; f < FaceCount(source); ++f) {
        for (unsigned l = 0; l < source.levelCount; ++l) {
            const TextureLevelView& a = source.levels[f][l];
            const TextureLevelView& b = built.levels[f][l];
            if (a.data != b.data || a.rowPitch != b.rowPitch || a.slicePitch != b.slicePitch || a.width != b.width ||
                a.height != b.height || a.depth != b.depth) {
                return false;
            }
        }
    }
    return true;
}

const TextureView* DecodedShadow::Acquire(const TextureView& source) {
    if (!Shadows(source.format)) return nullptr;
    const std::lock_guard<std::mutex> lock(mutex_);
    const uint64_t generation = generation_.load(std::memory_order_relaxed);
    if (built_ && built_->generation == generation && SameSource(source, built_->source)) return &built_->view;
    if (!built_) {
        built_.reset(new (std::nothrow) Built);
        if (!built_) return nullptr;
    }
    Release(built_.get());
    if (!Build(source, built_.get())) {
        Release(built_.get());
        return nullptr;
    }
    built_->generation = generation;
    return &built_->view;
}

bool DecodedShadow::Build(const TextureView& source, Built* built) {
    const FormatInfo* info = FindFormat(source.format);
    unsigned bw = 1, bh = 1;
    if (!info || !TexelBlockSize(source.format, &bw, &bh) || bw * bh > 16) return false;
    const unsigned levels = std::min(source.levelCount, TextureView::kMaxLevels);
    const unsigned faces = FaceCount(source);
    size_t texels = 0;
    for (unsigned f = 0; f < faces; ++f) {
        for (unsigned l = 0; l < levels; ++l) {
            if (!source.levels[f][l].data) return false;
            texels += LevelTexels(source.levels[f][l]);
        }
    }

    // First try bytes: every channel of every texel an exact byte value.
    const float* unorm = UnormByteTable();
    bool bytes = true;
    for (unsigned f = 0; f < faces && bytes; ++f) {
        for (unsigned l = 0; l < levels && bytes; ++l) {
            bytes = ForEachTexel(source, source.levels[f][l], bw, bh, info->bytesPerBlock,
                                 [&](unsigned, unsigned, unsigned, const Float4& t) {
                                     return ExactByte(t.r, unorm) >= 0 && ExactByte(t.g, unorm) >= 0 &&
                                            ExactByte(t.b, unorm) >= 0 && ExactByte(t.a, unorm) >= 0;
                                 });
        }
    }
    const size_t texelBytes = bytes ? 4 : sizeof(Float4);
    if (texels > SIZE_MAX / texelBytes) return false;
    const size_t total = texels * texelBytes;
    if (!ReserveBytes(total)) return false;
    built->reserved = total;
    try {
        built->storage.resize(total);
    } catch (const std::bad_alloc&) {
        return false;
    }

    TextureView& view = built->view;
    view = TextureView{};
    view.format = bytes ? D3DFMT_A8R8G8B8 : D3DFMT_A32B32G32R32F;
    view.type = source.type;
    view.levelCount = levels;
    size_t offset = 0;
    for (unsigned f = 0; f < faces; ++f) {
        for (unsigned l = 0; l < levels; ++l) {
            const TextureLevelView& from = source.levels[f][l];
            TextureLevelView& to = view.levels[f][l];
            uint8_t* data = built->storage.data() + offset;
            to.data = data;
            to.width = from.width;
            to.height = from.height;
            to.depth = std::max(from.depth, 1u);
            to.rowPitch = size_t(from.width) * texelBytes;
            to.slicePitch = to.rowPitch * from.height;
            offset += LevelTexels(from) * texelBytes;
            const size_t rowPitch = to.rowPitch, slicePitch = to.slicePitch;
            ForEachTexel(source, from, bw, bh, info->bytesPerBlock,
                         [&](unsigned x, unsigned y, unsigned z, const Float4& t) {
                             uint8_t* p = data + size_t(z) * slicePitch + size_t(y) * rowPitch + size_t(x) * texelBytes;
                             if (bytes) {
                                 // A8R8G8B8: the DWORD 0xAARRGGBB, bytes B, G, R, A.
                                 p[0] = uint8_t(ExactByte(t.b, unorm));
                                 p[1] = uint8_t(ExactByte(t.g, unorm));
                                 p[2] = uint8_t(ExactByte(t.r, unorm));
                                 p[3] = uint8_t(ExactByte(t.a, unorm));
                             } else {
                                 std::memcpy(p, &t, sizeof t);
                             }
                             return true;
                         });
        }
    }
    built->source = source;
    return true;
}

}  // namespace soft9
