#include "core/sched/worker_pool.h"

#include <chrono>
#include <cstdlib>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace soft9 {

namespace {
// Set while a thread runs a task, so a nested ParallelFor runs inline
// instead of waiting on the workers it is occupying.
thread_local bool t_insideTask = false;

// Runs every task on the calling thread, marked as inside a task so that
// nested calls also stay inline (and never wait on the job mutex we hold).
void RunInline(unsigned count, const std::function<void(unsigned)>& task) {
    const bool wasInside = t_insideTask;
    t_insideTask = true;
    for (unsigned i = 0; i < count; ++i) task(i);
    t_insideTask = wasInside;
}

// How long a thread spins on its condition before it waits: about the gap
// between two jobs of a draw (a few microseconds) several times over, and
// short against a frame, so an idle pool sleeps almost at once.
constexpr std::chrono::microseconds kSpin{50};

// Spins until ready() or kSpin has passed; returns ready().
template <class Ready>
bool SpinFor(Ready ready) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (unsigned i = 1;; ++i) {
        if (ready()) return true;
#if defined(__SSE2__)
        _mm_pause();
#endif
        if (i % 64 == 0 && std::chrono::steady_clock::now() >= until) return ready();
    }
}
}  // namespace

WorkerPool& WorkerPool::Instance() {
    static WorkerPool pool;
    return pool;
}

WorkerPool::WorkerPool() { StartWorkers(DefaultThreadCount() - 1); }

WorkerPool::~WorkerPool() { StopWorkers(); }

unsigned WorkerPool::DefaultThreadCount() {
    if (const char* env = std::getenv("SOFT9_THREADS")) {
        char* end = nullptr;
        long value = std::strtol(env, &end, 10);
        if (end != env && *end == '\0' && value > 0)
            return value > long(kMaxThreads) ? kMaxThreads : unsigned(value);
    }
    unsigned cores = std::thread::hardware_concurrency();
    if (cores == 0) return 1;
    return cores > kMaxThreads ? kMaxThreads : cores;
}

unsigned WorkerPool::ThreadCount() const {
    std::lock_guard<std::mutex> lock(stateMutex_);
    return threadCount_;
}

void WorkerPool::SetThreadCount(unsigned count) {
    if (count == 0) count = DefaultThreadCount();
    if (count > kMaxThreads) count = kMaxThreads;
    std::lock_guard<std::mutex> job(jobMutex_);
    if (count == ThreadCount()) return;
    StopWorkers();
    StartWorkers(count - 1);
}

void WorkerPool::StartWorkers(unsigned workers) {
    {
        std::lock_guard<std::mutex> lock(stateMutex_);
        stopping_ = false;
        threadCount_ = workers + 1;
    }
    workers_.reserve(workers);
    for (unsigned i = 0; i < workers; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

void WorkerPool::StopWorkers() {
    {
        std::lock_guard<std::mutex> lock(stateMutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& worker : workers_) worker.join();
    workers_.clear();
}

void WorkerPool::WorkerLoop() {
    unsigned long long seen = 0;
    for (;;) {
        SpinFor([&] { return publishedGeneration_.load(std::memory_order_acquire) != seen; });
        {
            std::unique_lock<std::mutex> lock(stateMutex_);
            wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
            if (stopping_) return;
            seen = generation_;
        }
        RunTasks();
    }
}

// Takes tasks of the current job until none is left.
void WorkerPool::RunTasks() {
    for (;;) {
        const std::function<void(unsigned)>* task;
        unsigned index;
        {
            std::lock_guard<std::mutex> lock(stateMutex_);
            if (task_ == nullptr || nextTask_ >= taskCount_) return;
            task = task_;
            index = nextTask_++;
        }
        t_insideTask = true;
        (*task)(index);
        t_insideTask = false;
        bool last;
        {
            std::lock_guard<std::mutex> lock(stateMutex_);
            last = ++tasksFinished_ == taskCount_;
            if (last) jobFinished_.store(true, std::memory_order_release);
        }
        if (last) done_.notify_all();
    }
}

void WorkerPool::ParallelFor(unsigned count, const std::function<void(unsigned)>& task) {
    if (count == 0) return;
    if (count == 1 || t_insideTask) {
        RunInline(count, task);
        return;
    }
    std::lock_guard<std::mutex> job(jobMutex_);
    if (workers_.empty()) {
        RunInline(count, task);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(stateMutex_);
        task_ = &task;
        taskCount_ = count;
        nextTask_ = 0;
        tasksFinished_ = 0;
        ++generation_;
        jobFinished_.store(false, std::memory_order_relaxed);
        publishedGeneration_.store(generation_, std::memory_order_release);
    }
    wake_.notify_all();
    RunTasks();
    SpinFor([&] { return jobFinished_.load(std::memory_order_acquire); });
    std::unique_lock<std::mutex> lock(stateMutex_);
    done_.wait(lock, [&] { return tasksFinished_ == taskCount_; });
    task_ = nullptr;
}

}  // namespace soft9
