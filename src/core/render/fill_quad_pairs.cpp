#include "core/render/fill_quad_pairs.h"

#include <atomic>

namespace soft9 {

namespace {

bool CpuHasAvx2() {
#if SOFT9_FILL_PAIRS
    return __builtin_cpu_supports("avx2") != 0;
#else
    return false;
#endif
}

std::atomic<bool> g_fillQuadPairs{CpuHasAvx2()};

}  // namespace

bool FillQuadPairsEnabled() { return g_fillQuadPairs.load(std::memory_order_relaxed); }

bool UseFillQuadPairs(bool enable) {
    g_fillQuadPairs.store(enable && CpuHasAvx2(), std::memory_order_relaxed);
    return FillQuadPairsEnabled();
}

}  // namespace soft9
