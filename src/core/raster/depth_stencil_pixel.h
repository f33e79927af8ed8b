// One pixel of depth-stencil surface memory (1, 2 or 4 bytes, little-endian)
// as a 32-bit value, for depth_stencil_test.cpp and its depth-only routine
// (depth_only_quad.h).
#pragma once

#include <cstdint>
#include <cstring>

namespace soft9 {
namespace depth_stencil_pixel {

template <unsigned Bytes>
inline uint32_t Load(const uint8_t* p) {
    if constexpr (Bytes == 1) {
        return *p;
    } else if constexpr (Bytes == 2) {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
    } else {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }
}

template <unsigned Bytes>
inline void Store(uint8_t* p, uint32_t v) {
    if constexpr (Bytes == 1) {
        *p = uint8_t(v);
    } else if constexpr (Bytes == 2) {
        const uint16_t narrow = uint16_t(v);
        std::memcpy(p, &narrow, 2);
    } else {
        std::memcpy(p, &v, 4);
    }
}

}  // namespace depth_stencil_pixel
}  // namespace soft9
