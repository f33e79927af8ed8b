// WorkerPool: the process-wide set of threads that rasterize (soft9's "GPU").
//
// ParallelFor hands out indices [0, count) to the workers and the calling
// thread and returns when every task has run. Work is split by index, so a
// caller that maps an index to a screen tile keeps each tile on one thread at
// a time, and results do not depend on the thread count.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace soft9 {

class WorkerPool {
public:
    static constexpr unsigned kMaxThreads = 256;

    static WorkerPool& Instance();

    // Threads that run a ParallelFor, the calling thread included.
    unsigned ThreadCount() const;
    // 0 restores the default (SOFT9_THREADS, else the number of cores).
    // Waits for a running ParallelFor to finish first.
    void SetThreadCount(unsigned count);

    void ParallelFor(unsigned count, const std::function<void(unsigned)>& task);

    ~WorkerPool();

private:
    WorkerPool();
    void StartWorkers(unsigned workers);
    void StopWorkers();
    void WorkerLoop();
    void RunTasks();

    static unsigned DefaultThreadCount();

    // Held by a ParallelFor for its whole run: one job at a time, so two
    // devices on two threads share the workers instead of oversubscribing.
    std::mutex jobMutex_;

    mutable std::mutex stateMutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    std::vector<std::thread> workers_;
    unsigned threadCount_ = 1;
    bool stopping_ = false;

    // The current job, guarded by stateMutex_.
    const std::function<void(unsigned)>* task_ = nullptr;
    unsigned taskCount_ = 0;
    unsigned nextTask_ = 0;
    unsigned tasksFinished_ = 0;
    unsigned long long generation_ = 0;

    // Copies of generation_ and of "the current job's tasks have all
    // finished", written under stateMutex_ and read without it by the
    // short spins before a wait (SpinFor): a frame runs hundreds of jobs in
    // quick succession, and a worker put to sleep between them costs a
    // futex call to wake and its scheduling latency for each.
    std::atomic<unsigned long long> publishedGeneration_{0};
    std::atomic<bool> jobFinished_{true};
};

}  // namespace soft9
