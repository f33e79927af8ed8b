// DISCARD renaming and NOOVERWRITE on dynamic buffers, with a pending draw
// simulated by holding the buffer's current storage (what a recorded draw
// keeps, issue 4), through the internal accessors.
#include "api/index_buffer.h"
#include "api/vertex_buffer.h"
#include "buffer_test_support.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

namespace {

using namespace device_test;
using namespace buffer_test;
using soft9::BufferContents;
using soft9::BufferStorage;
using soft9::IndexBuffer;
using soft9::VertexBuffer;

constexpr DWORD kDynamic = D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY;

class BufferRenamingTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* device = f.device.get();
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 256, kDynamic, 0, D3DPOOL_DEFAULT);
    VertexBuffer* impl = VertexBuffer::FromInterface(vb.get());

    void Fill(IDirect3DVertexBuffer9* buffer, uint8_t value, DWORD flags) {
        void* data = nullptr;
        ASSERT_EQ(buffer->Lock(0, 0, &data, flags), D3D_OK);
        std::memset(data, value, 256);
        ASSERT_EQ(buffer->Unlock(), D3D_OK);
    }
};

TEST_F(BufferRenamingTest, FromInterfaceFindsTheImplementation) {
    ASSERT_NE(impl, nullptr);
    EXPECT_EQ(VertexBuffer::FromInterface(nullptr), nullptr);
    EXPECT_EQ(impl->Size(), 256u);
    EXPECT_EQ(impl->Fvf(), 0u);
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 64, 0, D3DFMT_INDEX32);
    IndexBuffer* index = IndexBuffer::FromInterface(ib.get());
    ASSERT_NE(index, nullptr);
    EXPECT_EQ(index->IndexSize(), 4u);
    EXPECT_EQ(index->Format(), D3DFMT_INDEX32);
    // The internal query adds no reference.
    EXPECT_EQ(RefCount(vb.get()), 1u);
}

TEST_F(BufferRenamingTest, StorageIsAlignedAndPaddedForSimd) {
    std::shared_ptr<BufferStorage> storage = impl->CurrentStorage();
    EXPECT_EQ(reinterpret_cast<uintptr_t>(storage->Data()) % 64, 0u);
    EXPECT_EQ(storage->Size(), 256u);
    EXPECT_GE(storage->Capacity(), 256u + 64u);
    EXPECT_EQ(storage->Capacity() % 64, 0u);
    // The padding is readable (and zero).
    for (size_t i = storage->Size(); i < storage->Capacity(); ++i) EXPECT_EQ(storage->Data()[i], 0) << i;
}

// A DISCARD lock while a draw holds the storage gives new memory; the draw
// still reads the old contents, untouched.
TEST_F(BufferRenamingTest, DiscardRenamesAwayFromAPendingDraw) {
    Fill(vb.get(), 0x11, 0);
    std::shared_ptr<BufferStorage> pendingDraw = impl->CurrentStorage();
    void* data = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, &data, D3DLOCK_DISCARD), D3D_OK);
    EXPECT_NE(data, static_cast<void*>(pendingDraw->Data()));
    std::memset(data, 0x22, 256);
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    for (size_t i = 0; i < 256; ++i) ASSERT_EQ(pendingDraw->Data()[i], 0x11) << i;
    EXPECT_NE(impl->CurrentStorage(), pendingDraw);
    EXPECT_EQ(impl->CurrentStorage()->Data()[0], 0x22);
    EXPECT_EQ(impl->CurrentStorage()->Size(), 256u);
}

// Without a pending draw DISCARD keeps the storage (nothing to protect).
TEST_F(BufferRenamingTest, DiscardWithoutReadersKeepsTheStorage) {
    BufferStorage* before = impl->CurrentStorage().get();
    Fill(vb.get(), 0x33, D3DLOCK_DISCARD);
    EXPECT_EQ(impl->CurrentStorage().get(), before);
    EXPECT_EQ(impl->Contents().StoragesAllocated(), 1u);
}

// NOOVERWRITE: the same memory, no copy, no wait, even with a reader.
TEST_F(BufferRenamingTest, NoOverwriteReturnsTheSameMemory) {
    Fill(vb.get(), 0x44, 0);
    std::shared_ptr<BufferStorage> pendingDraw = impl->CurrentStorage();
    void* data = nullptr;
    ASSERT_EQ(vb->Lock(128, 64, &data, D3DLOCK_NOOVERWRITE), D3D_OK);
    EXPECT_EQ(data, static_cast<void*>(pendingDraw->Data() + 128));
    ASSERT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(impl->CurrentStorage(), pendingDraw);
    EXPECT_EQ(impl->Contents().StoragesAllocated(), 1u);
}

// A nested DISCARD must not move the memory the outer lock handed out.
TEST_F(BufferRenamingTest, OnlyTheOutermostLockRenames) {
    std::shared_ptr<BufferStorage> pendingDraw = impl->CurrentStorage();
    void* outer = nullptr;
    void* inner = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, &outer, D3DLOCK_NOOVERWRITE), D3D_OK);
    ASSERT_EQ(vb->Lock(0, 0, &inner, D3DLOCK_DISCARD), D3D_OK);
    EXPECT_EQ(inner, outer);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
}

// A lock that must see the contents after the pending draws: with
// DONOTWAIT it reports D3DERR_WASSTILLDRAWING instead of waiting, and
// counts no lock; READONLY does not conflict with a reader.
TEST_F(BufferRenamingTest, DoNotWaitReportsStillDrawing) {
    std::shared_ptr<BufferStorage> pendingDraw = impl->CurrentStorage();
    void* data = reinterpret_cast<void*>(0x1);
    EXPECT_EQ(vb->Lock(0, 0, &data, D3DLOCK_DONOTWAIT), D3DERR_WASSTILLDRAWING);
    EXPECT_EQ(data, nullptr);
    EXPECT_EQ(vb->Unlock(), D3DERR_INVALIDCALL);
    EXPECT_EQ(vb->Lock(0, 0, &data, D3DLOCK_READONLY | D3DLOCK_DONOTWAIT), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(vb->Lock(0, 0, &data, D3DLOCK_NOOVERWRITE | D3DLOCK_DONOTWAIT), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(vb->Lock(0, 0, &data, D3DLOCK_DISCARD | D3DLOCK_DONOTWAIT), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    pendingDraw.reset();  // the draw finished
    EXPECT_EQ(vb->Lock(0, 0, &data, D3DLOCK_DONOTWAIT), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
}

// A plain lock while a draw is pending goes where the renderer's wait will
// be (BufferContents::WaitForReaders); today it keeps the storage.
TEST_F(BufferRenamingTest, PlainLockKeepsTheStorage) {
    std::shared_ptr<BufferStorage> pendingDraw = impl->CurrentStorage();
    void* data = nullptr;
    ASSERT_EQ(vb->Lock(0, 0, &data, 0), D3D_OK);
    EXPECT_EQ(data, static_cast<void*>(pendingDraw->Data()));
    EXPECT_EQ(vb->Unlock(), D3D_OK);
}

// DISCARD on a static buffer is ignored, so a reader keeps the storage.
TEST_F(BufferRenamingTest, StaticBuffersNeverRename) {
    ComPtr<IDirect3DVertexBuffer9> fixed = MakeVertexBuffer(device, 64, D3DUSAGE_WRITEONLY, 0, D3DPOOL_DEFAULT);
    VertexBuffer* fixedImpl = VertexBuffer::FromInterface(fixed.get());
    std::shared_ptr<BufferStorage> pendingDraw = fixedImpl->CurrentStorage();
    void* data = nullptr;
    ASSERT_EQ(fixed->Lock(0, 0, &data, D3DLOCK_DISCARD), D3D_OK);
    EXPECT_EQ(data, static_cast<void*>(pendingDraw->Data()));
    EXPECT_EQ(fixed->Unlock(), D3D_OK);
    EXPECT_EQ(fixedImpl->Contents().StoragesAllocated(), 1u);
}

// 1,000 draws, each recorded with the current storage and finishing one
// draw later, with a DISCARD lock before each: every lock renames, the
// retired storages are reused, and memory stays bounded.
TEST_F(BufferRenamingTest, ThousandDiscardLocksReuseRetiredStorage) {
    std::shared_ptr<BufferStorage> previousDraw;
    for (int draw = 0; draw < 1000; ++draw) {
        std::shared_ptr<BufferStorage> pendingDraw = impl->CurrentStorage();
        void* data = nullptr;
        ASSERT_EQ(vb->Lock(0, 0, &data, D3DLOCK_DISCARD), D3D_OK);
        ASSERT_NE(data, static_cast<void*>(pendingDraw->Data())) << draw;
        std::memset(data, draw & 0xff, 256);
        ASSERT_EQ(vb->Unlock(), D3D_OK);
        // What the pending draw reads is what was written before it.
        if (draw > 0) {
            ASSERT_EQ(pendingDraw->Data()[255], uint8_t((draw - 1) & 0xff)) << draw;
        }
        previousDraw = std::move(pendingDraw);  // the older draw completes
    }
    EXPECT_LE(impl->Contents().StoragesAllocated(), 3u);
    EXPECT_LE(impl->Contents().RetiredStorages(), BufferContents::kMaxRetiredStorages);
}

// Draws that never finish force new storage each time (nothing can be
// reused), but the buffer itself keeps only a bounded list of them.
TEST_F(BufferRenamingTest, RetiredListIsBoundedWhileDrawsStayPending) {
    std::vector<std::shared_ptr<BufferStorage>> pending;
    for (int draw = 0; draw < 20; ++draw) {
        pending.push_back(impl->CurrentStorage());
        void* data = nullptr;
        ASSERT_EQ(vb->Lock(0, 0, &data, D3DLOCK_DISCARD), D3D_OK);
        ASSERT_EQ(vb->Unlock(), D3D_OK);
        EXPECT_LE(impl->Contents().RetiredStorages(), BufferContents::kMaxRetiredStorages);
    }
    EXPECT_EQ(impl->Contents().StoragesAllocated(), 21u);
    pending.clear();
    // Now the retired ones are free again: no new allocation.
    for (int draw = 0; draw < 10; ++draw) {
        std::shared_ptr<BufferStorage> pendingDraw = impl->CurrentStorage();
        Fill(vb.get(), 1, D3DLOCK_DISCARD);
    }
    EXPECT_EQ(impl->Contents().StoragesAllocated(), 21u);
}

// Index buffers rename the same way.
TEST_F(BufferRenamingTest, IndexBuffersRenameToo) {
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 64, kDynamic, D3DFMT_INDEX16, D3DPOOL_DEFAULT);
    IndexBuffer* index = IndexBuffer::FromInterface(ib.get());
    void* data = nullptr;
    ASSERT_EQ(ib->Lock(0, 0, &data, 0), D3D_OK);
    std::memset(data, 0x7e, 64);
    ASSERT_EQ(ib->Unlock(), D3D_OK);
    std::shared_ptr<BufferStorage> pendingDraw = index->CurrentStorage();
    ASSERT_EQ(ib->Lock(0, 0, &data, D3DLOCK_DISCARD), D3D_OK);
    EXPECT_NE(data, static_cast<void*>(pendingDraw->Data()));
    std::memset(data, 0, 64);
    ASSERT_EQ(ib->Unlock(), D3D_OK);
    EXPECT_EQ(pendingDraw->Data()[63], 0x7e);
    ASSERT_EQ(ib->Lock(0, 0, &data, D3DLOCK_NOOVERWRITE), D3D_OK);
    EXPECT_EQ(data, static_cast<void*>(index->CurrentStorage()->Data()));
    ASSERT_EQ(ib->Unlock(), D3D_OK);
}

// A storage a draw still holds outlives the buffer.
TEST_F(BufferRenamingTest, PendingStorageOutlivesTheBuffer) {
    Fill(vb.get(), 0x5c, 0);
    std::shared_ptr<BufferStorage> pendingDraw = impl->CurrentStorage();
    vb.reset();
    EXPECT_EQ(pendingDraw->Data()[100], 0x5c);
}

}  // namespace
