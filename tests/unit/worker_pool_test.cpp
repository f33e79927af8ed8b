// WorkerPool: every index runs exactly once, on any thread count, nested
// calls do not deadlock, and the thread count API of soft9.h round-trips.
#include <gtest/gtest.h>
#include <soft9/soft9.h>

#include <atomic>
#include <string>
#include <vector>

#include "core/sched/worker_pool.h"

namespace soft9 {
namespace {

class WorkerPoolTest : public ::testing::TestWithParam<unsigned> {
protected:
    void SetUp() override { WorkerPool::Instance().SetThreadCount(GetParam()); }
    void TearDown() override { WorkerPool::Instance().SetThreadCount(0); }
};

TEST_P(WorkerPoolTest, RunsEveryIndexExactlyOnce) {
    EXPECT_EQ(WorkerPool::Instance().ThreadCount(), GetParam());
    for (unsigned count : {1u, 2u, 7u, 64u, 1000u}) {
        std::vector<std::atomic<int>> hits(count);
        WorkerPool::Instance().ParallelFor(count, [&](unsigned i) { hits[i].fetch_add(1); });
        for (unsigned i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << "index " << i << " of " << count;
    }
}

TEST_P(WorkerPoolTest, NestedParallelForRunsInline) {
    std::atomic<int> total{0};
    WorkerPool::Instance().ParallelFor(8, [&](unsigned) {
        WorkerPool::Instance().ParallelFor(4, [&](unsigned) { total.fetch_add(1); });
    });
    EXPECT_EQ(total.load(), 32);
}

TEST_P(WorkerPoolTest, ZeroTasksReturnsAtOnce) {
    bool ran = false;
    WorkerPool::Instance().ParallelFor(0, [&](unsigned) { ran = true; });
    EXPECT_FALSE(ran);
}

INSTANTIATE_TEST_SUITE_P(ThreadCounts, WorkerPoolTest, ::testing::Values(1u, 2u, 3u, 8u));

TEST(WorkerThreadApi, SetAndGetRoundTrip) {
    EXPECT_EQ(Soft9SetWorkerThreadCount(3), D3D_OK);
    EXPECT_EQ(Soft9GetWorkerThreadCount(), 3u);
    EXPECT_EQ(Soft9SetWorkerThreadCount(1), D3D_OK);
    EXPECT_EQ(Soft9GetWorkerThreadCount(), 1u);
    EXPECT_EQ(Soft9SetWorkerThreadCount(257), D3DERR_INVALIDCALL);
    EXPECT_EQ(Soft9GetWorkerThreadCount(), 1u);
    EXPECT_EQ(Soft9SetWorkerThreadCount(0), D3D_OK);  // back to the default
    EXPECT_GE(Soft9GetWorkerThreadCount(), 1u);
}

TEST(VersionApi, MatchesHeader) {
    EXPECT_EQ(Soft9GetVersion(), DWORD(SOFT9_VERSION));
    const std::string expected = std::to_string(SOFT9_VERSION_MAJOR) + "." + std::to_string(SOFT9_VERSION_MINOR) +
                                 "." + std::to_string(SOFT9_VERSION_PATCH);
    EXPECT_EQ(Soft9GetVersionString(), expected);
}

}  // namespace
}  // namespace soft9
