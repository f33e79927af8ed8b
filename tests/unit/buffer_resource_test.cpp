// The IDirect3DResource9 side of vertex and index buffers: COM identity,
// reference counts (a buffer holds a device reference), GetDevice, private
// data, priority, PreLoad, and the pools across Reset.
#include "buffer_test_support.h"

#include <gtest/gtest.h>

namespace {

using namespace device_test;
using namespace buffer_test;

constexpr GUID kTestGuid = {0x6a1f0b2c, 0x1d2e, 0x4f3a, {0x8b, 0x9c, 0x0d, 0x1e, 0x2f, 0x3a, 0x4b, 0x5c}};

class BufferResourceTest : public ::testing::Test {
protected:
    DeviceFixture f;
    IDirect3DDevice9* device = f.device.get();

    D3DPRESENT_PARAMETERS Params() {
        D3DPRESENT_PARAMETERS pp = WindowedParams(f.window.get());
        pp.BackBufferFormat = D3DFMT_A8R8G8B8;
        return pp;
    }
};

TEST_F(BufferResourceTest, QueryInterfaceAnswersTheBufferInterfacesOnly) {
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 64);
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 64);
    void* object = nullptr;
    for (REFIID iid : {IID_IUnknown, IID_IDirect3DResource9, IID_IDirect3DVertexBuffer9}) {
        ASSERT_EQ(vb->QueryInterface(iid, &object), S_OK);
        EXPECT_EQ(object, static_cast<void*>(vb.get()));
        EXPECT_EQ(RefCount(vb.get()), 2u);
        static_cast<IUnknown*>(object)->Release();
    }
    for (REFIID iid : {IID_IUnknown, IID_IDirect3DResource9, IID_IDirect3DIndexBuffer9}) {
        ASSERT_EQ(ib->QueryInterface(iid, &object), S_OK);
        EXPECT_EQ(object, static_cast<void*>(ib.get()));
        static_cast<IUnknown*>(object)->Release();
    }
    for (REFIID iid : {IID_IDirect3DIndexBuffer9, IID_IDirect3DBaseTexture9, IID_IDirect3DSurface9,
                       IID_IDirect3DDevice9}) {
        object = reinterpret_cast<void*>(0x1);
        EXPECT_EQ(vb->QueryInterface(iid, &object), E_NOINTERFACE);
        EXPECT_EQ(object, nullptr);
    }
    object = reinterpret_cast<void*>(0x1);
    EXPECT_EQ(ib->QueryInterface(IID_IDirect3DVertexBuffer9, &object), E_NOINTERFACE);
    EXPECT_EQ(object, nullptr);
    EXPECT_EQ(vb->QueryInterface(IID_IUnknown, nullptr), E_POINTER);
    EXPECT_EQ(RefCount(vb.get()), 1u);
    EXPECT_EQ(RefCount(ib.get()), 1u);
}

// A buffer starts at 1 and holds one device reference while it lives (the
// device reference goes when the last buffer reference does).
TEST_F(BufferResourceTest, BuffersHoldADeviceReference) {
    const ULONG deviceRefs = RefCount(device);
    IDirect3DVertexBuffer9* vb = nullptr;
    ASSERT_EQ(device->CreateVertexBuffer(64, 0, 0, D3DPOOL_DEFAULT, &vb, nullptr), D3D_OK);
    EXPECT_EQ(RefCount(vb), 1u);
    EXPECT_EQ(RefCount(device), deviceRefs + 1);
    IDirect3DIndexBuffer9* ib = nullptr;
    ASSERT_EQ(device->CreateIndexBuffer(64, 0, D3DFMT_INDEX32, D3DPOOL_SYSTEMMEM, &ib, nullptr), D3D_OK);
    EXPECT_EQ(RefCount(device), deviceRefs + 2);
    EXPECT_EQ(vb->AddRef(), 2u);
    EXPECT_EQ(RefCount(device), deviceRefs + 2);  // only the first reference carries one
    EXPECT_EQ(vb->Release(), 1u);
    EXPECT_EQ(vb->Release(), 0u);
    EXPECT_EQ(RefCount(device), deviceRefs + 1);
    EXPECT_EQ(ib->Release(), 0u);
    EXPECT_EQ(RefCount(device), deviceRefs);
}

// The device outlives a buffer the application still holds.
TEST_F(BufferResourceTest, ABufferKeepsItsDeviceAlive) {
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 64);
    IDirect3DDevice9* raw = f.device.release();
    EXPECT_EQ(raw->Release(), 1u);  // the buffer's reference
    IDirect3DDevice9* fromBuffer = nullptr;
    ASSERT_EQ(vb->GetDevice(&fromBuffer), D3D_OK);
    EXPECT_EQ(fromBuffer, raw);
    EXPECT_EQ(fromBuffer->Release(), 1u);
    void* data = nullptr;
    EXPECT_EQ(vb->Lock(0, 0, &data, 0), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    vb.reset();  // last reference: the device goes with it
}

TEST_F(BufferResourceTest, GetDeviceAddsAReference) {
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 64);
    const ULONG deviceRefs = RefCount(device);
    IDirect3DDevice9* fromBuffer = nullptr;
    ASSERT_EQ(ib->GetDevice(&fromBuffer), D3D_OK);
    EXPECT_EQ(fromBuffer, device);
    EXPECT_EQ(RefCount(device), deviceRefs + 1);
    fromBuffer->Release();
    EXPECT_EQ(ib->GetDevice(nullptr), D3DERR_INVALIDCALL);
}

TEST_F(BufferResourceTest, PrivateData) {
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 64);
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 64);
    const DWORD value = 0xdeadbeef;
    ASSERT_EQ(vb->SetPrivateData(kTestGuid, &value, sizeof value, 0), D3D_OK);
    DWORD out = 0;
    DWORD size = 2;
    EXPECT_EQ(vb->GetPrivateData(kTestGuid, &out, &size), D3DERR_MOREDATA);
    EXPECT_EQ(size, sizeof value);
    EXPECT_EQ(vb->GetPrivateData(kTestGuid, &out, &size), D3D_OK);
    EXPECT_EQ(out, value);
    // D3DSPD_IUNKNOWN: the index buffer is kept referenced while stored.
    IUnknown* object = ib.get();
    ASSERT_EQ(vb->SetPrivateData(kTestGuid, object, sizeof object, D3DSPD_IUNKNOWN), D3D_OK);
    EXPECT_EQ(RefCount(ib.get()), 2u);
    EXPECT_EQ(vb->FreePrivateData(kTestGuid), D3D_OK);
    EXPECT_EQ(RefCount(ib.get()), 1u);
    EXPECT_EQ(vb->FreePrivateData(kTestGuid), D3DERR_NOTFOUND);
    size = sizeof out;
    EXPECT_EQ(ib->GetPrivateData(kTestGuid, &out, &size), D3DERR_NOTFOUND);
    ASSERT_EQ(ib->SetPrivateData(kTestGuid, &value, sizeof value, 0), D3D_OK);
    EXPECT_EQ(ib->GetPrivateData(kTestGuid, nullptr, &size), D3D_OK);
    EXPECT_EQ(size, sizeof value);
    EXPECT_EQ(ib->FreePrivateData(kTestGuid), D3D_OK);
}

// Priorities only exist for managed resources; other pools report 0.
TEST_F(BufferResourceTest, PriorityCountsOnlyForManagedBuffers) {
    ComPtr<IDirect3DVertexBuffer9> managed = MakeVertexBuffer(device, 64, 0, 0, D3DPOOL_MANAGED);
    EXPECT_EQ(managed->SetPriority(7), 0u);
    EXPECT_EQ(managed->SetPriority(9), 7u);
    EXPECT_EQ(managed->GetPriority(), 9u);
    ComPtr<IDirect3DIndexBuffer9> managedIndices = MakeIndexBuffer(device, 64, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED);
    EXPECT_EQ(managedIndices->SetPriority(3), 0u);
    EXPECT_EQ(managedIndices->GetPriority(), 3u);
    for (D3DPOOL pool : {D3DPOOL_DEFAULT, D3DPOOL_SYSTEMMEM}) {
        ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 64, 0, 0, pool);
        EXPECT_EQ(vb->SetPriority(7), 0u);
        EXPECT_EQ(vb->GetPriority(), 0u);
        ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 64, 0, D3DFMT_INDEX16, pool);
        EXPECT_EQ(ib->SetPriority(7), 0u);
        EXPECT_EQ(ib->GetPriority(), 0u);
    }
    managed->PreLoad();  // nothing to do, and nothing changes
    managedIndices->PreLoad();
    EXPECT_EQ(managed->GetPriority(), 9u);
}

// Seed L1098-L1100 (R-A2.5.4, R-A2.5.6): DEFAULT-pool buffers must be
// released before Reset; MANAGED and SYSTEMMEM buffers survive it, contents
// included.
TEST_F(BufferResourceTest, SeedL1100DefaultBuffersBlockResetOthersSurviveIt) {
    ComPtr<IDirect3DVertexBuffer9> managed = MakeVertexBuffer(device, 16, 0, 0, D3DPOOL_MANAGED);
    ComPtr<IDirect3DIndexBuffer9> system = MakeIndexBuffer(device, 16, 0, D3DFMT_INDEX16, D3DPOOL_SYSTEMMEM);
    void* data = nullptr;
    ASSERT_EQ(managed->Lock(0, 0, &data, 0), D3D_OK);
    static_cast<uint8_t*>(data)[5] = 0xa5;
    ASSERT_EQ(managed->Unlock(), D3D_OK);
    ASSERT_EQ(system->Lock(0, 0, &data, 0), D3D_OK);
    static_cast<uint8_t*>(data)[7] = 0x5a;
    ASSERT_EQ(system->Unlock(), D3D_OK);

    D3DPRESENT_PARAMETERS pp = Params();
    {
        ComPtr<IDirect3DVertexBuffer9> defaultVb = MakeVertexBuffer(device, 16, 0, 0, D3DPOOL_DEFAULT);
        EXPECT_EQ(device->Reset(&pp), D3DERR_INVALIDCALL);
    }
    {
        ComPtr<IDirect3DIndexBuffer9> defaultIb =
            MakeIndexBuffer(device, 16, D3DUSAGE_DYNAMIC, D3DFMT_INDEX32, D3DPOOL_DEFAULT);
        pp = Params();
        EXPECT_EQ(device->Reset(&pp), D3DERR_INVALIDCALL);
    }
    pp = Params();
    ASSERT_EQ(device->Reset(&pp), D3D_OK);
    ASSERT_EQ(managed->Lock(0, 0, &data, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<uint8_t*>(data)[5], 0xa5);
    ASSERT_EQ(managed->Unlock(), D3D_OK);
    ASSERT_EQ(system->Lock(0, 0, &data, D3DLOCK_READONLY), D3D_OK);
    EXPECT_EQ(static_cast<uint8_t*>(data)[7], 0x5a);
    ASSERT_EQ(system->Unlock(), D3D_OK);
    // And buffers can still be created in every pool afterwards.
    EXPECT_TRUE(MakeVertexBuffer(device, 16, 0, 0, D3DPOOL_DEFAULT));
}

// Buffers are not texture memory: GetAvailableTextureMem does not move.
TEST_F(BufferResourceTest, GetAvailableTextureMemIgnoresBuffers) {
    const UINT before = device->GetAvailableTextureMem();
    ComPtr<IDirect3DVertexBuffer9> vb = MakeVertexBuffer(device, 1 << 20, 0, 0, D3DPOOL_DEFAULT);
    ComPtr<IDirect3DIndexBuffer9> ib = MakeIndexBuffer(device, 1 << 20, 0, D3DFMT_INDEX16, D3DPOOL_MANAGED);
    EXPECT_EQ(device->GetAvailableTextureMem(), before);
    EXPECT_EQ(device->EvictManagedResources(), D3D_OK);
    void* data = nullptr;
    EXPECT_EQ(ib->Lock(0, 0, &data, D3DLOCK_READONLY), D3D_OK);  // eviction keeps managed contents
    EXPECT_EQ(ib->Unlock(), D3D_OK);
}

// A multithreaded device guards buffer methods with its lock (smoke test).
TEST(BufferMultithreadedTest, LocksWorkOnAMultithreadedDevice) {
    Window window = MakeWindow(64, 48);
    ComPtr<IDirect3D9> d3d = MakeD3D();
    ComPtr<IDirect3DDevice9> device = MakeDevice(d3d.get(), window.get(), WindowedParams(window.get()),
                                                 D3DCREATE_SOFTWARE_VERTEXPROCESSING | D3DCREATE_MULTITHREADED);
    ComPtr<IDirect3DVertexBuffer9> vb =
        MakeVertexBuffer(device.get(), 64, D3DUSAGE_DYNAMIC | D3DUSAGE_WRITEONLY, 0, D3DPOOL_DEFAULT);
    void* data = nullptr;
    EXPECT_EQ(vb->Lock(0, 0, &data, D3DLOCK_DISCARD), D3D_OK);
    EXPECT_EQ(vb->Unlock(), D3D_OK);
    EXPECT_EQ(vb->SetPriority(1), 0u);
}

}  // namespace
