// The allocator of a draw's large per-vertex buffers (processed vertices,
// their screen vertices and clip codes): resize leaves new elements
// default-initialized, so trivial elements are not zeroed. The workers that
// process the vertices write every one, and zeroing them first on the
// calling thread (100 MB for a 500,000-vertex draw) was serial work for
// nothing.
#pragma once

#include <memory>
#include <type_traits>
#include <utility>

namespace soft9 {

template <typename T>
struct DrawBufferAllocator : std::allocator<T> {
    template <typename U>
    struct rebind {
        using other = DrawBufferAllocator<U>;
    };

    DrawBufferAllocator() = default;
    template <typename U>
    DrawBufferAllocator(const DrawBufferAllocator<U>&) noexcept {}

    template <typename U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value) {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

}  // namespace soft9
