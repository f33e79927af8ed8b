// CreateIndexBuffer and IDirect3DIndexBuffer9::GetDesc.
#include "buffer_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace device_test;
using namespace buffer_test;

class IndexBufferCreateTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* device = f.device.get();
};

// Seed L2289 (T-B1.11.a): 16384 WORD indices, WRITEONLY, default pool.
TEST_F(IndexBufferCreateTest, SeedL2289SixteenBitWriteOnlyBuffer) {
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 16384 * sizeof(WORD), D3DUSAGE_WRITEONLY,
                                                       D3DFMT_INDEX16, D3DPOOL_DEFAULT);
    ASSERT_TRUE(ib);
    D3DINDEXBUFFER_DESC desc;
    ASSERT_EQ(ib->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Format, D3DFMT_INDEX16);
    EXPECT_EQ(desc.Type, D3DRTYPE_INDEXBUFFER);
    EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_WRITEONLY));
    EXPECT_EQ(desc.Pool, D3DPOOL_DEFAULT);
    EXPECT_EQ(desc.Size, 32768u);
    EXPECT_EQ(ib->GetType(), D3DRTYPE_INDEXBUFFER);
    EXPECT_EQ(ib->GetDesc(nullptr), D3DERR_INVALIDCALL);
}

// T-B1.11.c: 100 32-bit indices in system memory.
TEST_F(IndexBufferCreateTest, SeedL2271ThirtyTwoBitSystemMemoryBuffer) {
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 400, 0, D3DFMT_INDEX32, D3DPOOL_SYSTEMMEM);
    ASSERT_TRUE(ib);
    D3DINDEXBUFFER_DESC desc;
    ASSERT_EQ(ib->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Format, D3DFMT_INDEX32);
    EXPECT_EQ(desc.Pool, D3DPOOL_SYSTEMMEM);
    EXPECT_EQ(desc.Size, 400u);
    EXPECT_EQ(desc.Usage, 0u);
}

// T-B1.11.b: only INDEX16 and INDEX32 are index formats.
TEST_F(IndexBufferCreateTest, OnlyIndexFormatsAreAccepted) {
    const D3DFORMAT invalid[] = {D3DFMT_UNKNOWN, D3DFMT_A8R8G8B8, D3DFMT_VERTEXDATA, D3DFMT_D16, D3DFMT_L16,
                                 D3DFMT_G16R16, D3DFORMAT(103)};
    for (D3DFORMAT format : invalid) {
        SCOPED_TRACE(format);
        EXPECT_EQ(TryCreateIndexBuffer(device, 64, 0, format, D3DPOOL_DEFAULT), D3DERR_INVALIDCALL);
        EXPECT_EQ(TryCreateIndexBuffer(device, 64, 0, format, D3DPOOL_SYSTEMMEM), D3DERR_INVALIDCALL);
    }
    EXPECT_EQ(device->CreateIndexBuffer(64, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, nullptr, nullptr),
              D3DERR_INVALIDCALL);
}

TEST_F(IndexBufferCreateTest, LengthZeroIsInvalidAndOtherLengthsAreNotValidated) {
    EXPECT_EQ(TryCreateIndexBuffer(device, 0, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateIndexBuffer(device, 0, 0, D3DFMT_INDEX32, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateIndexBuffer(device, 1, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED), D3D_OK);
    EXPECT_EQ(TryCreateIndexBuffer(device, 3, 0, D3DFMT_INDEX32, D3DPOOL_MANAGED), D3D_OK);
}

TEST_F(IndexBufferCreateTest, UsagesAndPoolsFollowTheBufferRules) {
    const DWORD valid[] = {0,
                           D3DUSAGE_WRITEONLY,
                           D3DUSAGE_SOFTWAREPROCESSING,
                           D3DUSAGE_DONOTCLIP,
                           D3DUSAGE_POINTS,
                           D3DUSAGE_RTPATCHES,
                           D3DUSAGE_NPATCHES,
                           D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY};
    for (DWORD usage : valid) {
        SCOPED_TRACE(usage);
        ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 64, usage, D3DFMT_INDEX16, D3DPOOL_DEFAULT);
        ASSERT_TRUE(ib);
        D3DINDEXBUFFER_DESC desc;
        ASSERT_EQ(ib->GetDesc(&desc), D3D_OK);
        EXPECT_EQ(desc.Usage, usage);
    }
    // Seed L1106: "same for CreateIndexBuffer" -- no dynamic managed buffer.
    EXPECT_EQ(TryCreateIndexBuffer(device, 64, D3DUSAGE_DYNAMIC, D3DFMT_INDEX16, D3DPOOL_MANAGED),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateIndexBuffer(device, 64, D3DUSAGE_DYNAMIC, D3DFMT_INDEX16, D3DPOOL_SYSTEMMEM), D3D_OK);
    EXPECT_EQ(TryCreateIndexBuffer(device, 64, 0, D3DFMT_INDEX16, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateIndexBuffer(device, 64, 0, D3DFMT_INDEX16, D3DPOOL(4)), D3DERR_INVALIDCALL);
    const DWORD invalid[] = {D3DUSAGE_RENDERTARGET, D3DUSAGE_DEPTHSTENCIL, D3DUSAGE_AUTOGENMIPMAP, D3DUSAGE_DMAP,
                             0x80000000u};
    for (DWORD usage : invalid) {
        SCOPED_TRACE(usage);
        EXPECT_EQ(TryCreateIndexBuffer(device, 64, usage, D3DFMT_INDEX16, D3DPOOL_DEFAULT), D3DERR_INVALIDCALL);
    }
    HANDLE shared = nullptr;
    EXPECT_EQ(TryCreateIndexBuffer(device, 64, 0, D3DFMT_INDEX16, D3DPOOL_DEFAULT, &shared), D3DERR_INVALIDCALL);
}

}  // namespace
