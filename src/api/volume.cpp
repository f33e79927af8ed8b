// IDirect3DVolume9 (see volume.h).
#include "api/volume.h"

#include "api/device.h"
#include "api/volume_texture.h"

#include <new>

namespace soft9 {
namespace {

constexpr DWORD kKnownLockFlags = D3DLOCK_READONLY | D3DLOCK_DISCARD | D3DLOCK_NOOVERWRITE | D3DLOCK_NOSYSLOCK |
                                  D3DLOCK_DONOTWAIT | D3DLOCK_NO_DIRTY_UPDATE;

}  // namespace

Volume::Volume(Device* device, IDirect3DVolumeTexture9* container, const D3DVOLUME_DESC& desc,
               const FormatInfo& info, std::unique_ptr<SurfaceMemory> memory, bool lockable, bool partialBlockLocks)
    : device_(device),
      container_(container),
      desc_(desc),
      info_(&info),
      memory_(std::move(memory)),
      blockRows_((desc.Height + info.blockHeight - 1) / info.blockHeight),
      lockable_(lockable),
      partialBlockLocks_(partialBlockLocks) {}

Volume::~Volume() = default;

std::unique_ptr<Volume> Volume::Create(Device* device, IDirect3DVolumeTexture9* container, const D3DVOLUME_DESC& desc,
                                       bool lockable, bool partialBlockLocks) {
    const FormatInfo* info = FindFormat(desc.Format);
    if (!info) return nullptr;
    // The slices are stacked as one tall surface of whole block rows.
    const unsigned blockRows = (desc.Height + info->blockHeight - 1) / info->blockHeight;
    const unsigned long long rows = (unsigned long long)blockRows * info->blockHeight * desc.Depth;
    if (rows > 0xffffffffull) return nullptr;
    std::unique_ptr<SurfaceMemory> memory = SurfaceMemory::Allocate(*info, desc.Width, unsigned(rows));
    if (!memory) return nullptr;
    return std::unique_ptr<Volume>(
        new (std::nothrow) Volume(device, container, desc, *info, std::move(memory), lockable, partialBlockLocks));
}

HRESULT STDMETHODCALLTYPE Volume::QueryInterface(REFIID riid, void** object) {
    if (!object) return E_POINTER;
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DVolume9)) {
        *object = static_cast<IDirect3DVolume9*>(this);
        AddRef();
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

ULONG STDMETHODCALLTYPE Volume::AddRef() { return container_->AddRef(); }
ULONG STDMETHODCALLTYPE Volume::Release() { return container_->Release(); }

HRESULT STDMETHODCALLTYPE Volume::GetDevice(IDirect3DDevice9** device) {
    if (!device) return D3DERR_INVALIDCALL;
    *device = device_;
    device_->AddRef();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Volume::SetPrivateData(REFGUID guid, const void* data, DWORD size, DWORD flags) {
    return privateData_.Set(guid, data, size, flags);
}

HRESULT STDMETHODCALLTYPE Volume::GetPrivateData(REFGUID guid, void* data, DWORD* size) {
    return privateData_.Get(guid, data, size);
}

HRESULT STDMETHODCALLTYPE Volume::FreePrivateData(REFGUID guid) { return privateData_.Free(guid); }

HRESULT STDMETHODCALLTYPE Volume::GetContainer(REFIID riid, void** container) {
    if (!container) return D3DERR_INVALIDCALL;
    return container_->QueryInterface(riid, container);
}

HRESULT STDMETHODCALLTYPE Volume::GetDesc(D3DVOLUME_DESC* desc) {
    if (!desc) return D3DERR_INVALIDCALL;
    *desc = desc_;
    return D3D_OK;
}

// A box must be non-empty and inside the volume; in D3DPOOL_DEFAULT its
// width/height edges fall on DXT block boundaries (or the volume's edge).
bool Volume::ValidBox(const D3DBOX& box) const {
    if (box.Left >= box.Right || box.Top >= box.Bottom || box.Front >= box.Back) return false;
    if (box.Right > desc_.Width || box.Bottom > desc_.Height || box.Back > desc_.Depth) return false;
    if (partialBlockLocks_) return true;
    const auto aligned = [](UINT value, unsigned block, UINT edge) { return value % block == 0 || value == edge; };
    return aligned(box.Left, info_->blockWidth, desc_.Width) && aligned(box.Right, info_->blockWidth, desc_.Width) &&
           aligned(box.Top, info_->blockHeight, desc_.Height) &&
           aligned(box.Bottom, info_->blockHeight, desc_.Height);
}

HRESULT STDMETHODCALLTYPE Volume::LockBox(D3DLOCKED_BOX* lockedVolume, const D3DBOX* box, DWORD flags) {
    if (!lockedVolume) return D3DERR_INVALIDCALL;
    const auto guard = device_->Guard();
    *lockedVolume = D3DLOCKED_BOX{0, 0, nullptr};
    if (!lockable_ || locked_ || (flags & ~kKnownLockFlags)) return D3DERR_INVALIDCALL;
    D3DBOX area = {0, 0, desc_.Width, desc_.Height, 0, desc_.Depth};
    if (box) {
        if (!ValidBox(*box)) return D3DERR_INVALIDCALL;
        area = *box;
    }
    const size_t offset = size_t(area.Front) * SlicePitch() + size_t(area.Top / info_->blockHeight) * RowPitch() +
                          size_t(area.Left / info_->blockWidth) * info_->bytesPerBlock;
    lockedVolume->RowPitch = INT(RowPitch());
    lockedVolume->SlicePitch = INT(SlicePitch());
    lockedVolume->pBits = Data() + offset;
    locked_ = true;
    VolumeTexture::FromVolumeContainer(container_)->VolumeLocked(*this, box, flags);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Volume::UnlockBox() {
    const auto guard = device_->Guard();
    if (!locked_) return D3DERR_INVALIDCALL;
    locked_ = false;
    return D3D_OK;
}

}  // namespace soft9
