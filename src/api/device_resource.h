// What every IDirect3DResource9 of a device shares, apart from reference
// counting (com_object.h): private data and the resource priority.
//
// Surfaces use it now; textures, volumes and buffers (issue 3) reuse it, so
// the IDirect3DResource9 rules live here once.
#pragma once

#include <d3d9.h>

#include <cstdint>
#include <mutex>
#include <vector>

namespace soft9 {

// SetPrivateData / GetPrivateData / FreePrivateData, as D3D9 documents them:
//  - data is stored per GUID; setting a GUID again replaces (and frees) the
//    old data;
//  - D3DSPD_IUNKNOWN stores an IUnknown* (SizeOfData must be sizeof(IUnknown*)),
//    AddRef'ed while stored and Release'd when replaced, freed or when the
//    resource goes away; GetPrivateData of such data returns the pointer with
//    a new reference (as a mature implementation does);
//  - GetPrivateData with pData NULL reports the size; a buffer that is too
//    small gets the size and D3DERR_MOREDATA; an unknown GUID is
//    D3DERR_NOTFOUND.
// Flag bits other than D3DSPD_IUNKNOWN are ignored, as Windows does.
class PrivateDataStore {
public:
    PrivateDataStore() = default;
    PrivateDataStore(const PrivateDataStore&) = delete;
    PrivateDataStore& operator=(const PrivateDataStore&) = delete;
    ~PrivateDataStore();

    HRESULT Set(REFGUID guid, const void* data, DWORD size, DWORD flags);
    HRESULT Get(REFGUID guid, void* data, DWORD* size);
    HRESULT Free(REFGUID guid);

private:
    struct Entry {
        GUID guid;
        IUnknown* object = nullptr;  // D3DSPD_IUNKNOWN data
        std::vector<uint8_t> bytes;  // plain data
    };
    static void ReleaseEntry(Entry& entry);
    Entry* Find(REFGUID guid);

    std::mutex mutex_;
    std::vector<Entry> entries_;
};

// SetPriority / GetPriority: priorities only matter for D3DPOOL_MANAGED
// resources; for every other pool D3D9 ignores the call and reports 0.
class ResourcePriority {
public:
    explicit ResourcePriority(D3DPOOL pool) : managed_(pool == D3DPOOL_MANAGED) {}
    DWORD Set(DWORD priority) {
        if (!managed_) return 0;
        const DWORD old = priority_;
        priority_ = priority;
        return old;
    }
    DWORD Get() const { return managed_ ? priority_ : 0; }

private:
    bool managed_;
    DWORD priority_ = 0;
};

}  // namespace soft9
