// Reference counting of soft9's COM objects, as D3D9 defines it.
//
// D3D9 objects that belong to a device (surfaces, swap chains, later
// textures, buffers, shaders...) follow one rule set, implemented once here:
//
//  - AddRef/Release work on a public count, the number they return.
//  - While its public count is above 0 an object holds one reference on its
//    device, taken when the count goes 0 -> 1 and dropped when it goes
//    1 -> 0. So the device outlives every object the application still holds,
//    and "GetBackBuffer adds a device reference" falls out of the rule.
//  - Besides the public count an object can be kept alive internally: by its
//    owner (the device owns the implicit swap chain and the automatic depth
//    stencil surface, a swap chain owns its back buffers) and by bindings
//    (the device keeps its render target and depth stencil surface alive
//    while they are set, without touching their public count, as D3D9 does).
//    Owned objects start with a public count of 0.
//  - The object is deleted when it has no public count and no internal hold.
//
// This keeps the device free of reference cycles: bound objects do not hold
// the device through their public count once the application released them.
#pragma once

#include <d3d9.h>

#include <atomic>
#include <new>

namespace soft9 {

class DeviceChildLifetime {
public:
    DeviceChildLifetime(const DeviceChildLifetime&) = delete;
    DeviceChildLifetime& operator=(const DeviceChildLifetime&) = delete;

    // The public count. The first AddRef (0 -> 1) takes a device reference.
    ULONG AddRefPublic() {
        const ULONG count = ++publicRefs_;
        if (count == 1) {
            ++holds_;
            if (device_) device_->AddRef();
        }
        return count;
    }
    // The last Release (1 -> 0) drops the device reference, and deletes the
    // object unless an owner or a binding still holds it. A Release past 0 is
    // an application bug; it is ignored rather than wrapping the count.
    ULONG ReleasePublic() {
        ULONG count = publicRefs_.load();
        do {
            if (count == 0) return 0;
        } while (!publicRefs_.compare_exchange_weak(count, count - 1));
        if (count - 1 == 0) {
            IUnknown* const device = device_;  // `this` may be gone below
            ReleaseHold();
            if (device) device->Release();
        }
        return count - 1;
    }
    ULONG PublicRefs() const { return publicRefs_.load(); }

    // Internal holds (owner, bindings). They never touch the device's count.
    void AddHold() { ++holds_; }
    void ReleaseHold() {
        if (--holds_ == 0) DestroySelf();
    }

protected:
    // `device` is the object whose reference the public count carries
    // (nullptr: none, for objects that forward their count elsewhere).
    explicit DeviceChildLifetime(IUnknown* device) : device_(device) {}
    virtual ~DeviceChildLifetime() = default;
    // Deletes the complete object (each class does `delete this` on its own
    // type, so the deallocation sees the pointer it allocated).
    virtual void DestroySelf() = 0;

    // Changing the device reference target is only valid while the public
    // count is 0 (used when an object is re-parented before it is handed out).
    void SetReferencedDevice(IUnknown* device) { device_ = device; }

private:
    IUnknown* device_;
    std::atomic<ULONG> publicRefs_{0};
    std::atomic<ULONG> holds_{0};
};

// Holds an internal hold on a DeviceChildLifetime-derived object for a scope
// or a member: the binding form of a reference (see above).
template <class T>
class HoldPtr {
public:
    HoldPtr() = default;
    explicit HoldPtr(T* object) : object_(object) {
        if (object_) object_->AddHold();
    }
    HoldPtr(const HoldPtr& other) : HoldPtr(other.object_) {}
    HoldPtr(HoldPtr&& other) noexcept : object_(other.object_) { other.object_ = nullptr; }
    HoldPtr& operator=(HoldPtr other) noexcept {
        T* old = object_;
        object_ = other.object_;
        other.object_ = old;
        return *this;
    }
    ~HoldPtr() { Reset(); }

    void Reset() {
        T* old = object_;
        object_ = nullptr;
        if (old) old->ReleaseHold();
    }
    T* Get() const { return object_; }
    T* operator->() const { return object_; }
    T& operator*() const { return *object_; }
    explicit operator bool() const { return object_ != nullptr; }

private:
    T* object_ = nullptr;
};

// An ordinary COM reference (AddRef/Release) for a member that keeps another
// COM object alive, such as the device's reference on its IDirect3D9.
template <class T>
class ComRef {
public:
    ComRef() = default;
    explicit ComRef(T* object) : object_(object) {
        if (object_) object_->AddRef();
    }
    ComRef(const ComRef&) = delete;
    ComRef& operator=(const ComRef&) = delete;
    ~ComRef() { Reset(); }

    void Reset() {
        T* old = object_;
        object_ = nullptr;
        if (old) old->Release();
    }
    T* Get() const { return object_; }
    T* operator->() const { return object_; }

private:
    T* object_ = nullptr;
};

// Runs `body` (returning HRESULT) and turns an allocation failure into
// E_OUTOFMEMORY, so that no exception leaves a COM method.
template <class Body>
HRESULT GuardAllocation(Body&& body) {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        return E_OUTOFMEMORY;
    }
}

}  // namespace soft9
