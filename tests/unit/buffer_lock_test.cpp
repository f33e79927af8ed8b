// Lock / Unlock of vertex and index buffers (the same rules for both):
// ranges, nesting, flags, contents.
#include "buffer_test_support.h"

#include <gtest/gtest.h>

#include <cstring>

namespace {

using namespace device_test;
using namespace buffer_test;

// Makes a buffer of either kind with the same length, usage and pool.
struct VertexBufferKind {
    using Interface = IDirect3DVertexBuffer9;
    static ComPtr<Interface> Make(IDirect3DDevice9* device, UINT length, DWORD usage, D3DPOOL pool) {
        return MakeVertexBuffer(device, length, usage, 0, pool);
    }
};
struct IndexBufferKind {
    using Interface = IDirect3DIndexBuffer9;
    static ComPtr<Interface> Make(IDirect3DDevice9* device, UINT length, DWORD usage, D3DPOOL pool) {
        return MakeIndexBuffer(device, length, usage, D3DFMT_INDEX16, pool);
    }
};

template <class Kind>
class BufferLockTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* device = f.device.get();
    ComPtr<typename Kind::Interface> Make(UINT length, DWORD usage = 0, D3DPOOL pool = D3DPOOL_MANAGED) {
        return Kind::Make(device, length, usage, pool);
    }
};

using BufferKinds = ::testing::Types<VertexBufferKind, IndexBufferKind>;
TYPED_TEST_SUITE(BufferLockTest, BufferKinds);

// Seed L2054 (T-B1.2.a): fill through a lock, read back through a
// READONLY whole-buffer lock.
TYPED_TEST(BufferLockTest, SeedL2054FillAndReadBack) {
    auto buffer = this->Make(84);
    ASSERT_TRUE(buffer);
    uint8_t pattern[84];
    for (int i = 0; i < 84; ++i) pattern[i] = uint8_t(i * 3 + 1);
    void* data = nullptr;
    ASSERT_EQ(buffer->Lock(0, sizeof pattern, &data, 0), D3D_OK);
    ASSERT_NE(data, nullptr);
    std::memcpy(data, pattern, sizeof pattern);
    ASSERT_EQ(buffer->Unlock(), D3D_OK);
    ASSERT_EQ(buffer->Lock(0, 0, &data, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(std::memcmp(data, pattern, sizeof pattern), 0);
    EXPECT_EQ(buffer->Unlock(), D3D_OK);
}

TYPED_TEST(BufferLockTest, NewBuffersAreZeroAndAligned) {
    auto buffer = this->Make(100);
    void* data = nullptr;
    ASSERT_EQ(buffer->Lock(0, 0, &data, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(data) % 16, 0u);  // what Windows returns (SSE loads)
    const uint8_t* bytes = static_cast<const uint8_t*>(data);
    for (int i = 0; i < 100; ++i) EXPECT_EQ(bytes[i], 0) << i;
    EXPECT_EQ(buffer->Unlock(), D3D_OK);
}

// T-B1.2.c / T-B1.13.a: the pointer is the start plus OffsetToLock; a
// partial write changes only its range.
TYPED_TEST(BufferLockTest, SeedL2311OffsetLocksPointIntoTheBuffer) {
    auto buffer = this->Make(84);
    void* whole = nullptr;
    ASSERT_EQ(buffer->Lock(0, 0, &whole, 0), D3D_OK);
    std::memset(whole, 0x11, 84);
    ASSERT_EQ(buffer->Unlock(), D3D_OK);
    void* part = nullptr;
    ASSERT_EQ(buffer->Lock(28, 28, &part, 0), D3D_OK);
    EXPECT_EQ(static_cast<uint8_t*>(part), static_cast<uint8_t*>(whole) + 28);
    std::memset(part, 0x22, 28);
    ASSERT_EQ(buffer->Unlock(), D3D_OK);
    ASSERT_EQ(buffer->Lock(0, 0, &whole, D3DLOCK_READONLY), D3D_OK);
    const uint8_t* bytes = static_cast<const uint8_t*>(whole);
    for (int i = 0; i < 84; ++i) EXPECT_EQ(bytes[i], (i >= 28 && i < 56) ? 0x22 : 0x11) << i;
    ASSERT_EQ(buffer->Unlock(), D3D_OK);
    // SizeToLock 0 with an offset locks from the offset to the end.
    ASSERT_EQ(buffer->Lock(16, 0, &part, 0), D3D_OK);
    EXPECT_EQ(static_cast<uint8_t*>(part), static_cast<const uint8_t*>(whole) + 16);
    EXPECT_EQ(buffer->Unlock(), D3D_OK);
}

// Windows does not validate the range (Wine, probed, neither): ranges
// running past the end succeed. soft9 clamps the pointer to the end, so it
// never points outside the buffer's memory. (The seed inventory's T-B1.13.b
// expects D3DERR_INVALIDCALL; Windows wins.)
TYPED_TEST(BufferLockTest, RangesPastTheEndSucceedWithAClampedPointer) {
    auto buffer = this->Make(12);
    void* base = nullptr;
    ASSERT_EQ(buffer->Lock(0, 0, &base, D3DLOCK_READONLY), D3D_OK);
    ASSERT_EQ(buffer->Unlock(), D3D_OK);
    struct Range {
        UINT offset, size, expectedOffset;
    };
    const Range ranges[] = {{10, 8, 10}, {0, 13, 0}, {0, 0xffffffffu, 0}, {11, 0xffffffffu, 11},
                            {12, 0, 12}, {12, 1, 12}, {300, 4, 12},       {0xffffffffu, 1, 12}};
    for (const Range& range : ranges) {
        SCOPED_TRACE(testing::Message() << range.offset << "+" << range.size);
        void* data = nullptr;
        ASSERT_EQ(buffer->Lock(range.offset, range.size, &data, 0), D3D_OK);
        EXPECT_EQ(static_cast<uint8_t*>(data), static_cast<uint8_t*>(base) + range.expectedOffset);
        EXPECT_EQ(buffer->Unlock(), D3D_OK);
    }
}

// Seed L1080 (R-A2.3.11): nested locks are allowed; lock and unlock calls
// must match. An Unlock with no Lock outstanding is D3DERR_INVALIDCALL.
TYPED_TEST(BufferLockTest, SeedL1080NestedLocksAreCounted) {
    auto buffer = this->Make(64);
    EXPECT_EQ(buffer->Unlock(), D3DERR_INVALIDCALL);
    void* first = nullptr;
    void* second = nullptr;
    void* third = nullptr;
    ASSERT_EQ(buffer->Lock(0, 0, &first, 0), D3D_OK);
    ASSERT_EQ(buffer->Lock(16, 16, &second, 0), D3D_OK);
    ASSERT_EQ(buffer->Lock(0, 0, &third, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<uint8_t*>(second), static_cast<uint8_t*>(first) + 16);
    EXPECT_EQ(third, first);
    EXPECT_EQ(buffer->Unlock(), D3D_OK);
    EXPECT_EQ(buffer->Unlock(), D3D_OK);
    EXPECT_EQ(buffer->Unlock(), D3D_OK);
    EXPECT_EQ(buffer->Unlock(), D3DERR_INVALIDCALL);
}

TYPED_TEST(BufferLockTest, NullPointerAndUndefinedFlagsAreRefused) {
    auto buffer = this->Make(64);
    EXPECT_EQ(buffer->Lock(0, 0, nullptr, 0), D3DERR_INVALIDCALL);
    const DWORD invalid[] = {0x1, 0x20, 0x80000000u, D3DLOCK_READONLY | 0x2};
    for (DWORD flags : invalid) {
        SCOPED_TRACE(flags);
        void* data = reinterpret_cast<void*>(0x1);
        EXPECT_EQ(buffer->Lock(0, 0, &data, flags), D3DERR_INVALIDCALL);
        EXPECT_EQ(data, nullptr);
    }
    // None of them counted as a lock.
    EXPECT_EQ(buffer->Unlock(), D3DERR_INVALIDCALL);
}

// Every documented flag (and DONOTWAIT) on static and dynamic buffers.
// DISCARD and NOOVERWRITE are "valid only on buffers created with
// D3DUSAGE_DYNAMIC": Windows ignores them on other buffers, so a static
// buffer keeps its memory and its contents.
TYPED_TEST(BufferLockTest, EveryFlagIsAcceptedAndStaticBuffersIgnoreDiscard) {
    const DWORD flags[] = {0,
                           D3DLOCK_READONLY,
                           D3DLOCK_DISCARD,
                           D3DLOCK_NOOVERWRITE,
                           D3DLOCK_NOSYSLOCK,
                           D3DLOCK_DONOTWAIT,
                           D3DLOCK_NO_DIRTY_UPDATE,
                           D3DLOCK_DISCARD | D3DLOCK_NOOVERWRITE,
                           D3DLOCK_NOOVERWRITE | D3DLOCK_NOSYSLOCK | D3DLOCK_DONOTWAIT};
    const D3DPOOL pools[] = {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM};
    for (D3DPOOL pool : pools) {
        for (DWORD usage : {DWORD(0), DWORD(D3DUSAGE_WRITEONLY), DWORD(D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY)}) {
            if (pool == D3DPOOL_MANAGED && (usage & D3DUSAGE_DYNAMIC)) continue;
            auto buffer = this->Make(32, usage, pool);
            ASSERT_TRUE(buffer);
            void* base = nullptr;
            ASSERT_EQ(buffer->Lock(0, 0, &base, 0), D3D_OK);
            std::memset(base, 0x5a, 32);
            ASSERT_EQ(buffer->Unlock(), D3D_OK);
            for (DWORD flag : flags) {
                SCOPED_TRACE(testing::Message() << "pool " << pool << " usage " << usage << " flags " << flag);
                void* data = nullptr;
                ASSERT_EQ(buffer->Lock(0, 0, &data, flag), D3D_OK);
                // Nothing else reads the buffer, so even DISCARD need not move it.
                EXPECT_EQ(data, base);
                if (!(usage & D3DUSAGE_DYNAMIC)) {
                    EXPECT_EQ(static_cast<uint8_t*>(data)[31], 0x5a);
                }
                EXPECT_EQ(buffer->Unlock(), D3D_OK);
            }
        }
    }
}

// The seed's READONLY-on-WRITEONLY advice (L2081) is a hint: the lock works.
TYPED_TEST(BufferLockTest, SeedL2081ReadOnlyLockOfAWriteOnlyBufferWorks) {
    auto buffer = this->Make(16, D3DUSAGE_WRITEONLY, D3DPOOL_DEFAULT);
    void* data = nullptr;
    EXPECT_EQ(buffer->Lock(0, 0, &data, D3DLOCK_READONLY), D3D_OK);
    EXPECT_NE(data, nullptr);
    EXPECT_EQ(buffer->Unlock(), D3D_OK);
}

// Releasing a buffer that is still locked frees it (no leak, no crash).
TYPED_TEST(BufferLockTest, ReleasingALockedBufferIsFine) {
    auto buffer = this->Make(16);
    void* data = nullptr;
    ASSERT_EQ(buffer->Lock(0, 0, &data, 0), D3D_OK);
    const ULONG deviceRefs = RefCount(this->device);
    EXPECT_EQ(buffer.release()->Release(), 0u);
    EXPECT_EQ(RefCount(this->device), deviceRefs - 1);
}

}  // namespace
