#include "api/device_resource.h"

#include <cstring>

namespace soft9 {

PrivateDataStore::~PrivateDataStore() {
    for (Entry& entry : entries_) ReleaseEntry(entry);
}

void PrivateDataStore::ReleaseEntry(Entry& entry) {
    if (entry.object) {
        IUnknown* object = entry.object;
        entry.object = nullptr;
        object->Release();
    }
}

PrivateDataStore::Entry* PrivateDataStore::Find(REFGUID guid) {
    for (Entry& entry : entries_) {
        if (IsEqualGUID(entry.guid, guid)) return &entry;
    }
    return nullptr;
}

HRESULT PrivateDataStore::Set(REFGUID guid, const void* data, DWORD size, DWORD flags) {
    const bool isObject = (flags & D3DSPD_IUNKNOWN) != 0;
    if (isObject) {
        if (!data || size != sizeof(IUnknown*)) return D3DERR_INVALIDCALL;
    } else if (!data && size != 0) {
        return D3DERR_INVALIDCALL;
    }
    try {
        Entry fresh;
        fresh.guid = guid;
        if (isObject) {
            // pData points at the interface itself (not at a pointer to it).
            fresh.object = static_cast<IUnknown*>(const_cast<void*>(data));
        } else if (size) {
            const auto* bytes = static_cast<const uint8_t*>(data);
            fresh.bytes.assign(bytes, bytes + size);
        }
        IUnknown* released = nullptr;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (fresh.object) fresh.object->AddRef();
            if (Entry* old = Find(guid)) {
                released = old->object;
                *old = std::move(fresh);
            } else {
                entries_.push_back(std::move(fresh));
            }
        }
        // Released outside the lock: the object may be another resource whose
        // destruction reaches back into this store's owner.
        if (released) released->Release();
        return D3D_OK;
    } catch (const std::bad_alloc&) {
        return E_OUTOFMEMORY;
    }
}

HRESULT PrivateDataStore::Get(REFGUID guid, void* data, DWORD* size) {
    if (!size) return D3DERR_INVALIDCALL;
    std::lock_guard<std::mutex> lock(mutex_);
    Entry* entry = Find(guid);
    if (!entry) return D3DERR_NOTFOUND;
    const DWORD needed = entry->object ? DWORD(sizeof(IUnknown*)) : DWORD(entry->bytes.size());
    if (!data) {
        *size = needed;
        return D3D_OK;
    }
    if (*size < needed) {
        *size = needed;
        return D3DERR_MOREDATA;
    }
    if (entry->object) {
        entry->object->AddRef();
        std::memcpy(data, &entry->object, sizeof(IUnknown*));
    } else if (needed) {
        std::memcpy(data, entry->bytes.data(), needed);
    }
    *size = needed;
    return D3D_OK;
}

HRESULT PrivateDataStore::Free(REFGUID guid) {
    IUnknown* released = nullptr;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        Entry* entry = Find(guid);
        if (!entry) return D3DERR_NOTFOUND;
        released = entry->object;
        entry->object = nullptr;
        if (entry != &entries_.back()) *entry = std::move(entries_.back());
        entries_.pop_back();
    }
    if (released) released->Release();
    return D3D_OK;
}

}  // namespace soft9
