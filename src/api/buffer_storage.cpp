#include "api/buffer_storage.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <new>

namespace soft9 {

std::shared_ptr<BufferStorage> BufferStorage::Allocate(size_t size) {
    constexpr size_t kMax = std::numeric_limits<size_t>::max() - 2 * kAlignment - kTailPadding;
    if (size > kMax) return nullptr;
    const size_t capacity = (size + kAlignment - 1) / kAlignment * kAlignment + kTailPadding;
    // calloc: large buffers get lazily zeroed pages instead of a memset, and
    // the alignment is made by hand from kAlignment - 1 spare bytes.
    void* block = std::calloc(capacity + kAlignment - 1, 1);
    if (!block) return nullptr;
    const uintptr_t address = reinterpret_cast<uintptr_t>(block);
    uint8_t* data = reinterpret_cast<uint8_t*>((address + kAlignment - 1) / kAlignment * kAlignment);
    BufferStorage* storage = new (std::nothrow) BufferStorage(block, data, size, capacity);
    if (!storage) {
        std::free(block);
        return nullptr;
    }
    try {
        return std::shared_ptr<BufferStorage>(storage);
    } catch (const std::bad_alloc&) {  // the control block; shared_ptr deleted `storage`
        return nullptr;
    }
}

BufferStorage::~BufferStorage() { std::free(block_); }

namespace {

// The flags IDirect3D{Vertex,Index}Buffer9::Lock documents (DISCARD,
// NO_DIRTY_UPDATE, NOSYSLOCK, READONLY, NOOVERWRITE), plus DONOTWAIT, which
// D3DLOCK defines for surfaces and soft9 honours for buffers too (a lock
// that would wait for a draw returns D3DERR_WASSTILLDRAWING). Other bits are
// refused, as surface locks refuse them.
constexpr DWORD kKnownLockFlags = D3DLOCK_READONLY | D3DLOCK_DISCARD | D3DLOCK_NOOVERWRITE | D3DLOCK_NOSYSLOCK |
                                  D3DLOCK_DONOTWAIT | D3DLOCK_NO_DIRTY_UPDATE;

}  // namespace

// Lock, as D3D9 defines it for buffers:
//  - OffsetToLock = SizeToLock = 0 locks the whole buffer; the pointer
//    returned is the start of the storage plus OffsetToLock.
//  - The range is not validated: Windows (and Wine, probed) return D3D_OK
//    for ranges that run past the end, SizeToLock included. soft9 follows it
//    but clamps the pointer to the end of the buffer, so an offset past the
//    end gives a pointer into the storage's tail padding, never a wild one.
//    (The seed inventory's [INTERPRET] suggests D3DERR_INVALIDCALL; Windows
//    wins.)
//  - Locks nest: each Lock counts, each Unlock uncounts; only the outermost
//    Lock may change the storage, since the application still uses the
//    pointers earlier Locks returned.
//  - DISCARD and NOOVERWRITE are "valid only on buffers created with
//    D3DUSAGE_DYNAMIC"; Windows ignores them on other buffers (the lock
//    succeeds as a plain one, probed on Wine), and so does soft9.
//  - DISCARD (dynamic): if a draw still holds the storage, the buffer
//    renames to a fresh one and the draw keeps reading the old bytes; the
//    lock never waits. The new contents are undefined (a reused storage has
//    old bytes), as D3D9 says.
//  - NOOVERWRITE: the application promises not to touch what pending draws
//    read, so the current storage is returned without a copy or a wait.
//  - READONLY: readers do not conflict with draws, no wait.
//  - Otherwise the lock must see the contents after the pending draws:
//    WaitForReaders, or D3DERR_WASSTILLDRAWING with DONOTWAIT.
//  - NOSYSLOCK (no system-wide lock is held) and NO_DIRTY_UPDATE (buffers
//    have no dirty regions) change nothing.
HRESULT BufferContents::Lock(UINT offset, UINT size, void** data, DWORD flags) {
    static_cast<void>(size);  // not validated (above): the pointer is all a lock returns
    if (!data) return D3DERR_INVALIDCALL;
    *data = nullptr;
    if (flags & ~kKnownLockFlags) return D3DERR_INVALIDCALL;
    if (!dynamic_) flags &= ~(D3DLOCK_DISCARD | D3DLOCK_NOOVERWRITE);
    if (lockCount_ == 0 && current_.use_count() > 1) {
        bool mustWait = !(flags & (D3DLOCK_NOOVERWRITE | D3DLOCK_READONLY));
        if (flags & D3DLOCK_DISCARD) {
            std::shared_ptr<BufferStorage> fresh = TakeFreshStorage();
            if (fresh) {
                if (retired_.size() == kMaxRetiredStorages) retired_.erase(retired_.begin());
                retired_.push_back(std::move(current_));  // fits: capacity reserved in TakeFreshStorage
                current_ = std::move(fresh);
                mustWait = false;
            } else {
                mustWait = true;  // no memory to rename to: wait like a plain lock
            }
        }
        if (mustWait) {
            if (flags & D3DLOCK_DONOTWAIT) return D3DERR_WASSTILLDRAWING;
            WaitForReaders();
        }
    }
    ++lockCount_;
    *data = current_->Data() + std::min<size_t>(offset, current_->Size());
    return D3D_OK;
}

// "The number of lock calls must match the number of unlock calls"; an
// Unlock without a Lock is refused (D3DERR_INVALIDCALL, as for surfaces).
// Wine returns D3D_OK here; the reference documents D3DERR_INVALIDCALL as
// Unlock's failure and soft9 reports the misuse.
HRESULT BufferContents::Unlock() {
    if (lockCount_ == 0) return D3DERR_INVALIDCALL;
    --lockCount_;
    return D3D_OK;
}

std::shared_ptr<BufferStorage> BufferContents::TakeFreshStorage() {
    for (auto it = retired_.begin(); it != retired_.end(); ++it) {
        if (it->use_count() == 1) {  // only this list holds it: its readers are done
            std::shared_ptr<BufferStorage> reused = std::move(*it);
            retired_.erase(it);
            return reused;
        }
    }
    try {
        retired_.reserve(kMaxRetiredStorages);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
    std::shared_ptr<BufferStorage> fresh = BufferStorage::Allocate(current_->Size());
    if (fresh) ++allocated_;
    return fresh;
}

// The renderer's wait goes here: when draws run asynchronously (issue 4 and
// later), a lock that must see the buffer after its pending draws blocks
// until the draws recorded with current_ have finished (the device drains
// its queue up to the last of them); then use_count() is back to 1.
// Today every draw completes before its Draw* call returns, so no reader is
// ever pending here; what can still hold the storage is synchronous code on
// the calling thread (the unit tests simulating a pending draw), which a
// wait would deadlock on, so the lock goes ahead.
void BufferContents::WaitForReaders() {}

}  // namespace soft9
