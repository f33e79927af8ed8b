// Mipmap chain sizes, as CreateTexture documents them: each level is the
// previous one halved (truncated) per dimension, each dimension clamped at
// 1, and Levels 0 means every level down to 1x1(x1).
#pragma once

#include <d3d9.h>

namespace soft9 {

// max(1, size >> level), safe for any level.
inline UINT LevelExtent(UINT size, UINT level) {
    if (level >= 32) return 1;
    const UINT extent = size >> level;
    return extent ? extent : 1;
}

// The number of levels of a full chain: floor(log2(max dimension)) + 1.
UINT FullChainLevels(UINT width, UINT height, UINT depth = 1);

inline bool IsPowerOfTwo(UINT value) { return value != 0 && (value & (value - 1)) == 0; }

}  // namespace soft9
