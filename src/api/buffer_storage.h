// The bytes of a vertex or index buffer, and the renaming that lets
// D3DLOCK_DISCARD hand out fresh memory while draws still read the old.
//
// A buffer's contents live in a reference-counted BufferStorage. A draw
// (issue 4) records a copy of the buffer's current std::shared_ptr when it is
// recorded, so whatever happens to the buffer afterwards, the draw reads the
// bytes it was recorded with. "Someone besides the buffer holds the storage"
// is therefore simply use_count() > 1.
//
// Thread safety: the buffer methods run under the device guard; readers
// (draws on worker threads) only ever drop their copies. A use_count() of 1
// read under the guard thus means no reader is left and none can appear.
#pragma once

#include <d3d9.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace soft9 {

class BufferStorage {
public:
    static constexpr size_t kAlignment = 64;
    // Readable bytes past Size(): a SIMD load of a whole cache line that
    // starts at the last byte of the buffer stays inside the allocation.
    static constexpr size_t kTailPadding = 64;

    // Zero-filled storage of `size` bytes; nullptr when it cannot be allocated.
    static std::shared_ptr<BufferStorage> Allocate(size_t size);

    ~BufferStorage();
    BufferStorage(const BufferStorage&) = delete;
    BufferStorage& operator=(const BufferStorage&) = delete;

    uint8_t* Data() const { return data_; }
    size_t Size() const { return size_; }
    // Size() rounded up to kAlignment, plus kTailPadding: all of it readable.
    size_t Capacity() const { return capacity_; }

private:
    BufferStorage(void* block, uint8_t* data, size_t size, size_t capacity)
        : block_(block), data_(data), size_(size), capacity_(capacity) {}

    void* block_;  // what calloc returned
    uint8_t* data_;
    size_t size_;
    size_t capacity_;
};

// The lock state and storage of one buffer: IDirect3D{Vertex,Index}Buffer9
// Lock/Unlock as D3D9 defines them, shared by both buffer kinds.
class BufferContents {
public:
    // At most this many retired storages are kept for reuse by DISCARD. A
    // retired storage is reused once its last reader let go; keeping a few
    // covers the frames of draws in flight, and dropping the rest (their
    // readers free them) bounds the memory a DISCARD-every-draw loop uses.
    static constexpr size_t kMaxRetiredStorages = 4;

    BufferContents(std::shared_ptr<BufferStorage> storage, bool dynamic)
        : current_(std::move(storage)), dynamic_(dynamic) {}

    // Lock(OffsetToLock, SizeToLock, ppbData, Flags); see buffer_storage.cpp.
    HRESULT Lock(UINT offset, UINT size, void** data, DWORD flags);
    HRESULT Unlock();

    UINT Size() const { return UINT(current_->Size()); }
    bool IsLocked() const { return lockCount_ != 0; }
    unsigned LockCount() const { return lockCount_; }
    // The storage a draw recorded now must read (issue 4 copies it).
    const std::shared_ptr<BufferStorage>& Current() const { return current_; }
    // Storages this buffer allocated over its life (the first included).
    size_t StoragesAllocated() const { return allocated_; }
    size_t RetiredStorages() const { return retired_.size(); }

private:
    // A storage for DISCARD to rename to: a retired one nobody reads any
    // more, or a new one (nullptr when none can be allocated).
    std::shared_ptr<BufferStorage> TakeFreshStorage();
    // Where a lock that must see the contents (not DISCARD or NOOVERWRITE)
    // waits for the draws still reading them; see buffer_storage.cpp.
    void WaitForReaders();

    std::shared_ptr<BufferStorage> current_;
    std::vector<std::shared_ptr<BufferStorage>> retired_;
    const bool dynamic_;
    unsigned lockCount_ = 0;
    size_t allocated_ = 1;
};

}  // namespace soft9
