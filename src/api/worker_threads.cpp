// Soft9GetWorkerThreadCount / Soft9SetWorkerThreadCount (soft9/soft9.h).
#include <soft9/soft9.h>

#include "api/export.h"
#include "core/sched/worker_pool.h"

SOFT9_EXPORT UINT Soft9GetWorkerThreadCount(void) { return soft9::WorkerPool::Instance().ThreadCount(); }

SOFT9_EXPORT HRESULT Soft9SetWorkerThreadCount(UINT count) {
    if (count > soft9::WorkerPool::kMaxThreads) return D3DERR_INVALIDCALL;
    soft9::WorkerPool::Instance().SetThreadCount(count);
    return D3D_OK;
}
