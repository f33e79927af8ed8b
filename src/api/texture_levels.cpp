#include "api/texture_levels.h"

namespace soft9 {

UINT FullChainLevels(UINT width, UINT height, UINT depth) {
    UINT largest = width > height ? width : height;
    if (depth > largest) largest = depth;
    UINT levels = 1;
    while (largest > 1) {
        largest >>= 1;
        ++levels;
    }
    return levels;
}

}  // namespace soft9
