// A decoded copy ("shadow") of a texture whose format the sampler cannot
// read directly (DXT1-5, the packed 16-bit and float formats, luminance,
// bump, YUV): decoding a whole 4x4 DXT block, or going through the packed
// codec, for every filter tap made such textures ten times slower to sample
// than A8R8G8B8. The shadow holds exactly what DecodeBlock gives for every
// texel, so sampling it gives the same bits as decoding per tap:
//  - as A8R8G8B8 when every decoded channel of every texel is some byte b's
//    value UnormByteTable()[b] (bit for bit; DXT colours are 8-bit palette
//    entries divided by 255, so DXT1-5 always are), sampled then by the
//    A8R8G8B8 path (the same tables, sRGB included);
//  - otherwise as Float4 texels (D3DFMT_A32B32G32R32F layout: r, g, b, a
//    floats), sRGB applied per tap as the per-tap decoder does.
//
// Ownership and invalidation: the texture resource (src/api TextureBase)
// owns one shadow and calls NoteContentChanged on every write to its memory
// (locks, copies into a level, mipmap generation, dirty regions); draw setup
// (BuildSamplerSetup, on the calling thread, before any worker samples)
// calls Acquire, which rebuilds the copy when the content generation moved
// since the last build. While a draw samples the shadow it must not change,
// the same rule as for the texture's memory itself: writes to the texture
// come between draws.
//
// Palettized formats are not shadowed (their texels depend on the device's
// palette, state that changes without a write to the texture), nor are
// textures a draw can write (render targets: the resource does not offer a
// shadow for them). The shadows of all textures share a byte budget
// (kShadowBudgetBytes); past it a texture is sampled from its memory as
// before.
#pragma once

#include "core/texture/texture_view.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace soft9 {

class DecodedShadow {
public:
    // The bytes all shadows together may hold.
    static constexpr size_t kShadowBudgetBytes = size_t(512) << 20;

    DecodedShadow() = default;
    ~DecodedShadow();
    DecodedShadow(const DecodedShadow&) = delete;
    DecodedShadow& operator=(const DecodedShadow&) = delete;

    // Any write to the texture's memory.
    void NoteContentChanged() { generation_.fetch_add(1, std::memory_order_relaxed); }

    // Whether Acquire would shadow a texture of this format.
    static bool Shadows(D3DFORMAT format);

    // The decoded view of `source` (the same type, level count and sizes;
    // format D3DFMT_A8R8G8B8 or D3DFMT_A32B32G32R32F), decoded now if the
    // content changed since the last call or `source` describes other
    // memory. nullptr: not shadowed (format, budget, memory); sample
    // `source` itself.
    const TextureView* Acquire(const TextureView& source);

    // Bytes held by all shadows (for tests and diagnostics).
    static size_t TotalBytes();

private:
    // What a build made; allocated at the first Acquire, so that the many
    // textures never sampled pay a mutex and a counter only.
    struct Built {
        uint64_t generation = 0;        // 0: nothing built
        TextureView source;             // what the shadow was built from
        TextureView view;               // the decoded levels
        std::vector<uint8_t> storage;   // the levels' texels
        size_t reserved = 0;            // bytes counted in the budget
    };

    static bool SameSource(const TextureView& a, const TextureView& b);
    static bool Build(const TextureView& source, Built* built);
    static void Release(Built* built);

    std::mutex mutex_;
    std::atomic<uint64_t> generation_{1};
    std::unique_ptr<Built> built_;
};

}  // namespace soft9
