// CreateVertexBuffer and IDirect3DVertexBuffer9::GetDesc: lengths, FVF
// codes, usages and pools, as the D3D9 reference and the seed define them.
#include "buffer_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace device_test;
using namespace buffer_test;

// The seed's CUSTOMVERTEX: FLOAT x, y, z, rhw; DWORD color; FLOAT tu, tv.
constexpr DWORD kCustomVertexFvf = D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_TEX1;
constexpr UINT kCustomVertexSize = 4 * 4 + 4 + 2 * 4;

class VertexBufferCreateTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* device = f.device.get();
};

// Seed L2000-L2041 (T-B1.1.c): three CUSTOMVERTEX in the default pool.
TEST_F(VertexBufferCreateTest, SeedL2000ClippableBufferOfThreeVertices) {
    EXPECT_EQ(kCustomVertexFvf, 0x144u);
    EXPECT_EQ(kCustomVertexSize, 28u);
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 3 * kCustomVertexSize, 0, kCustomVertexFvf,
                                                         D3DPOOL_DEFAULT);
    ASSERT_TRUE(vb);
    D3DVERTEXBUFFER_DESC desc;
    ASSERT_EQ(vb->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Format, D3DFMT_VERTEXDATA);
    EXPECT_EQ(desc.Type, D3DRTYPE_VERTEXBUFFER);
    EXPECT_EQ(desc.Usage, 0u);
    EXPECT_EQ(desc.Pool, D3DPOOL_DEFAULT);
    EXPECT_EQ(desc.Size, 84u);
    EXPECT_EQ(desc.FVF, 0x144u);
    EXPECT_EQ(vb->GetType(), D3DRTYPE_VERTEXBUFFER);
    EXPECT_EQ(vb->GetDesc(nullptr), D3DERR_INVALIDCALL);
}

// Seed L1937 (A2.42): WRITEONLY system-memory FVF buffer; non-FVF has FVF 0.
TEST_F(VertexBufferCreateTest, SeedL1937DescriptionReportsCreationValues) {
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 4 * kCustomVertexSize, D3DUSAGE_WRITEONLY,
                                                         kCustomVertexFvf, D3DPOOL_SYSTEMMEM);
    ASSERT_TRUE(vb);
    D3DVERTEXBUFFER_DESC desc;
    ASSERT_EQ(vb->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_WRITEONLY));
    EXPECT_EQ(desc.Pool, D3DPOOL_SYSTEMMEM);
    EXPECT_EQ(desc.Size, 112u);
    EXPECT_EQ(desc.FVF, 0x144u);

    ComPtr<IDirect3DVertexBuffer9> plain = MakeVertexBuffer(device, 100);
    ASSERT_TRUE(plain);
    ASSERT_EQ(plain->GetDesc(&desc), D3D_OK);
    EXPECT_EQ(desc.FVF, 0u);
    EXPECT_EQ(desc.Size, 100u);
    EXPECT_EQ(desc.Pool, D3DPOOL_MANAGED);
}

TEST_F(VertexBufferCreateTest, LengthZeroIsInvalidAndNonFvfLengthIsNotValidated) {
    EXPECT_EQ(TryCreateVertexBuffer(device, 0, 0, 0, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 0, 0, kCustomVertexFvf, D3DPOOL_DEFAULT), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 1, 0, 0, D3DPOOL_MANAGED), D3D_OK);
    EXPECT_EQ(TryCreateVertexBuffer(device, 3, 0, 0, D3DPOOL_SYSTEMMEM), D3D_OK);
}

// "For FVF vertex buffers, Length must be large enough to contain at least
// one vertex, but it need not be a multiple of the vertex size."
TEST_F(VertexBufferCreateTest, FvfLengthMustHoldOneVertex) {
    EXPECT_EQ(TryCreateVertexBuffer(device, kCustomVertexSize - 1, 0, kCustomVertexFvf, D3DPOOL_MANAGED),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, kCustomVertexSize, 0, kCustomVertexFvf, D3DPOOL_MANAGED), D3D_OK);
    EXPECT_EQ(TryCreateVertexBuffer(device, kCustomVertexSize + 1, 0, kCustomVertexFvf, D3DPOOL_MANAGED), D3D_OK);
    // XYZ | NORMAL | TEX1: 12 + 12 + 8.
    const DWORD fvf = D3DFVF_XYZ | D3DFVF_NORMAL | D3DFVF_TEX1;
    EXPECT_EQ(TryCreateVertexBuffer(device, 31, 0, fvf, D3DPOOL_DEFAULT), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 32, 0, fvf, D3DPOOL_DEFAULT), D3D_OK);
    // XYZB5 | LASTBETA_UBYTE4: 12 + 5 * 4; TEX8 with 4-float sets: 8 * 16.
    EXPECT_EQ(TryCreateVertexBuffer(device, 31, 0, D3DFVF_XYZB5 | D3DFVF_LASTBETA_UBYTE4, D3DPOOL_MANAGED),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 32, 0, D3DFVF_XYZB5 | D3DFVF_LASTBETA_UBYTE4, D3DPOOL_MANAGED), D3D_OK);
    DWORD tex8 = D3DFVF_XYZW | D3DFVF_TEX8;
    for (int set = 0; set < 8; ++set) tex8 |= D3DFVF_TEXCOORDSIZE4(set);
    EXPECT_EQ(TryCreateVertexBuffer(device, 16 + 8 * 16 - 1, 0, tex8, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 16 + 8 * 16, 0, tex8, D3DPOOL_MANAGED), D3D_OK);
}

TEST_F(VertexBufferCreateTest, InvalidFvfCodesAreRefused) {
    const DWORD invalid[] = {
        D3DFVF_XYZRHW | D3DFVF_NORMAL,          // "cannot be used with ... D3DFVF_NORMAL"
        D3DFVF_XYZ | D3DFVF_RESERVED0,          // reserved bit
        D3DFVF_XYZ | 0x2000,                    // reserved bit of D3DFVF_RESERVED2
        D3DFVF_XYZB1 | 0x4000,                  // XYZW's high bit with another position: 0x4002 is XYZW...
        D3DFVF_XYZRHW | 0x4000,                 // ...0x4004 is nothing
        D3DFVF_XYZ | (9u << D3DFVF_TEXCOUNT_SHIFT),   // nine texture sets
        D3DFVF_XYZ | (15u << D3DFVF_TEXCOUNT_SHIFT),
        D3DFVF_XYZ | D3DFVF_LASTBETA_UBYTE4,    // no blend weights for a last beta
        D3DFVF_XYZB2 | D3DFVF_LASTBETA_UBYTE4 | D3DFVF_LASTBETA_D3DCOLOR,
    };
    for (DWORD fvf : invalid) {
        SCOPED_TRACE(fvf);
        EXPECT_EQ(TryCreateVertexBuffer(device, 4096, 0, fvf, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    }
}

TEST_F(VertexBufferCreateTest, ValidFvfCodesAreRecorded) {
    const DWORD valid[] = {
        D3DFVF_XYZ,
        D3DFVF_XYZW,
        D3DFVF_XYZRHW | D3DFVF_DIFFUSE | D3DFVF_SPECULAR,
        D3DFVF_XYZB1,
        D3DFVF_XYZB5 | D3DFVF_LASTBETA_D3DCOLOR | D3DFVF_NORMAL,
        D3DFVF_XYZ | D3DFVF_PSIZE | D3DFVF_TEX2 | D3DFVF_TEXCOORDSIZE3(0) | D3DFVF_TEXCOORDSIZE1(1),
        D3DFVF_XYZ | D3DFVF_TEX8,
        D3DFVF_TEX1,  // no position: a stream a vertex shader reads beside others
    };
    for (DWORD fvf : valid) {
        SCOPED_TRACE(fvf);
        ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 4096, 0, fvf);
        ASSERT_TRUE(vb);
        D3DVERTEXBUFFER_DESC desc;
        ASSERT_EQ(vb->GetDesc(&desc), D3D_OK);
        EXPECT_EQ(desc.FVF, fvf);
    }
}

// Seed T-B1.5.a (inventory of L2129) expects XYZ | XYZRHW to fail as "two
// position types", but the position field is a number, not bits: 0x2 | 0x4
// is 0x6, D3DFVF_XYZB1, which D3D9 accepts. The D3D9 definition wins.
TEST_F(VertexBufferCreateTest, SeedL2129XyzOrXyzrhwIsTheBlendWeightCode) {
    EXPECT_EQ(DWORD(D3DFVF_XYZ | D3DFVF_XYZRHW), DWORD(D3DFVF_XYZB1));
    EXPECT_EQ(TryCreateVertexBuffer(device, 15, 0, D3DFVF_XYZ | D3DFVF_XYZRHW, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 16, 0, D3DFVF_XYZ | D3DFVF_XYZRHW, D3DPOOL_MANAGED), D3D_OK);
}

// Every buffer usage is accepted, recorded and returned by GetDesc
// (seed L1006: POINTS, RTPATCHES, NPATCHES are hints).
TEST_F(VertexBufferCreateTest, BufferUsagesAreRecorded) {
    const DWORD usages[] = {D3DUSAGE_WRITEONLY,
                            D3DUSAGE_SOFTWAREPROCESSING,
                            D3DUSAGE_DONOTCLIP,
                            D3DUSAGE_POINTS,
                            D3DUSAGE_RTPATCHES,
                            D3DUSAGE_NPATCHES,
                            D3DUSAGE_POINTS | D3DUSAGE_WRITEONLY,
                            D3DUSAGE_WRITEONLY | D3DUSAGE_SOFTWAREPROCESSING | D3DUSAGE_DONOTCLIP |
                                D3DUSAGE_POINTS | D3DUSAGE_RTPATCHES | D3DUSAGE_NPATCHES};
    const D3DPOOL pools[] = {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM};
    for (D3DPOOL pool : pools) {
        for (DWORD usage : usages) {
            SCOPED_TRACE(testing::Message() << "pool " << pool << " usage " << usage);
            ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 84, usage, D3DFVF_XYZ, pool);
            ASSERT_TRUE(vb);
            D3DVERTEXBUFFER_DESC desc;
            ASSERT_EQ(vb->GetDesc(&desc), D3D_OK);
            EXPECT_EQ(desc.Usage, usage);
            EXPECT_EQ(desc.Pool, pool);
        }
    }
}

// Seed L1106 (R-A2.6.1): a managed buffer cannot be dynamic.
TEST_F(VertexBufferCreateTest, SeedL1106DynamicIsValidExceptInTheManagedPool) {
    EXPECT_EQ(TryCreateVertexBuffer(device, 1024, D3DUSAGE_DYNAMIC, 0, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 1024, D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY, 0, D3DPOOL_MANAGED),
              D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 1024, D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY, 0, D3DPOOL_DEFAULT), D3D_OK);
    EXPECT_EQ(TryCreateVertexBuffer(device, 1024, D3DUSAGE_DYNAMIC, 0, D3DPOOL_SYSTEMMEM), D3D_OK);
}

TEST_F(VertexBufferCreateTest, NonBufferUsagesAreRefused) {
    const DWORD invalid[] = {D3DUSAGE_RENDERTARGET, D3DUSAGE_DEPTHSTENCIL, D3DUSAGE_AUTOGENMIPMAP, D3DUSAGE_DMAP,
                             D3DUSAGE_QUERY_FILTER, D3DUSAGE_RESTRICTED_CONTENT, 0x80000000u,
                             D3DUSAGE_WRITEONLY | D3DUSAGE_RENDERTARGET};
    const D3DPOOL pools[] = {D3DPOOL_DEFAULT, D3DPOOL_MANAGED, D3DPOOL_SYSTEMMEM};
    for (D3DPOOL pool : pools) {
        for (DWORD usage : invalid) {
            SCOPED_TRACE(testing::Message() << "pool " << pool << " usage " << usage);
            EXPECT_EQ(TryCreateVertexBuffer(device, 64, usage, 0, pool), D3DERR_INVALIDCALL);
        }
    }
}

// "Do not set to D3DPOOL_SCRATCH"; undefined pools are refused too.
TEST_F(VertexBufferCreateTest, ScratchAndUndefinedPoolsAreRefused) {
    EXPECT_EQ(TryCreateVertexBuffer(device, 64, 0, 0, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 64, D3DUSAGE_DYNAMIC, 0, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 64, 0, 0, D3DPOOL(4)), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 64, 0, 0, D3DPOOL(0x7fffffff)), D3DERR_INVALIDCALL);
}

TEST_F(VertexBufferCreateTest, NullOutputAndSharedHandleAreRefused) {
    EXPECT_EQ(device->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, nullptr, nullptr), D3DERR_INVALIDCALL);
    HANDLE shared = nullptr;
    EXPECT_EQ(TryCreateVertexBuffer(device, 64, 0, 0, D3DPOOL_DEFAULT, &shared), D3DERR_INVALIDCALL);
}

TEST_F(VertexBufferCreateTest, AnInvalidCallChangesNothing) {
    const ULONG deviceRefs = RefCount(device);
    EXPECT_EQ(TryCreateVertexBuffer(device, 0, 0, 0, D3DPOOL_DEFAULT), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device, 64, 0, 0, D3DPOOL_SCRATCH), D3DERR_INVALIDCALL);
    EXPECT_EQ(RefCount(device), deviceRefs);
    // No DEFAULT-pool buffer was counted: Reset still succeeds.
    D3DPRESENT_PARAMETERS pp = WindowedParams(f.window.get());
    pp.BackBufferFormat = D3DFMT_A8R8G8B8;
    EXPECT_EQ(device->Reset(&pp), D3D_OK);
}

// D3DPOOL_MANAGED "is not valid with IDirect3DDevice9Ex".
TEST(VertexBufferCreateExTest, ManagedPoolIsInvalidOnA9ExDevice) {
    Window window = MakeWindow(64, 48);
    ComPtr<IDirect3D9Ex> d3d = MakeD3DEx();
    D3DPRESENT_PARAMETERS pp = WindowedParams(window.get());
    IDirect3DDevice9Ex* raw = nullptr;
    ASSERT_EQ(d3d->CreateDeviceEx(D3DADAPTER_DEFAULT, D3DDEVTYPE_HAL, window.get(),
                                  D3DCREATE_SOFTWARE_VERTEXPROCESSING, &pp, nullptr, &raw),
              D3D_OK);
    ComPtr<IDirect3DDevice9Ex> device(raw);
    EXPECT_EQ(TryCreateVertexBuffer(device.get(), 64, 0, 0, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateIndexBuffer(device.get(), 64, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED), D3DERR_INVALIDCALL);
    EXPECT_EQ(TryCreateVertexBuffer(device.get(), 64, D3DUSAGE_DYNAMIC, 0, D3DPOOL_DEFAULT), D3D_OK);
    EXPECT_EQ(TryCreateVertexBuffer(device.get(), 64, 0, 0, D3DPOOL_SYSTEMMEM), D3D_OK);
    EXPECT_EQ(TryCreateIndexBuffer(device.get(), 64, 0, D3DFMT_INDEX32, D3DPOOL_SYSTEMMEM), D3D_OK);
}

// Seed L1943 (A2.43): SOFTWAREPROCESSING on a software device, and accepted
// on a hardware-processing device too (all processing is on the CPU).
TEST(VertexBufferCreateVertexProcessingTest, SoftwareProcessingUsageOnEveryDevice) {
    const DWORD behaviors[] = {D3DCREATE_SOFTWARE_VERTEXPROCESSING, D3DCREATE_HARDWARE_VERTEXPROCESSING,
                               D3DCREATE_MIXED_VERTEXPROCESSING};
    Window window = MakeWindow(64, 48);
    ComPtr<IDirect3D9> d3d = MakeD3D();
    for (DWORD behavior : behaviors) {
        ComPtr<IDirect3DDevice9> device = MakeDevice(d3d.get(), window.get(), WindowedParams(window.get()), behavior);
        ASSERT_TRUE(device);
        ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device.get(), 64, D3DUSAGE_SOFTWAREPROCESSING, 0,
                                                             D3DPOOL_DEFAULT);
        ASSERT_TRUE(vb);
        D3DVERTEXBUFFER_DESC desc;
        ASSERT_EQ(vb->GetDesc(&desc), D3D_OK);
        EXPECT_EQ(desc.Usage, DWORD(D3DUSAGE_SOFTWAREPROCESSING));
    }
}

}  // namespace
