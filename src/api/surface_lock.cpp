// IDirect3DSurface9::LockRect / UnlockRect / GetDC / ReleaseDC.
#include "api/device.h"
#include "api/surface.h"

namespace soft9 {
namespace {

constexpr DWORD kKnownLockFlags = D3DLOCK_READONLY | D3DLOCK_DISCARD | D3DLOCK_NOOVERWRITE | D3DLOCK_NOSYSLOCK |
                                  D3DLOCK_DONOTWAIT | D3DLOCK_NO_DIRTY_UPDATE;

// A lock rectangle must lie inside the surface and not be empty; for block
// formats (DXT, 4:2:2 video) its edges must fall on block boundaries (or the
// surface edge). Right and bottom are exclusive, as everywhere in D3D9.
bool IsValidLockRect(const RECT& rect, const Surface& surface, bool partialBlocks) {
    if (rect.left < 0 || rect.top < 0 || rect.left >= rect.right || rect.top >= rect.bottom) return false;
    if (UINT(rect.right) > surface.Width() || UINT(rect.bottom) > surface.Height()) return false;
    if (partialBlocks) return true;
    const FormatInfo& info = surface.Info();
    const auto aligned = [](LONG value, unsigned block, UINT edge) {
        return UINT(value) % block == 0 || UINT(value) == edge;
    };
    return aligned(rect.left, info.blockWidth, surface.Width()) &&
           aligned(rect.top, info.blockHeight, surface.Height()) &&
           aligned(rect.right, info.blockWidth, surface.Width()) &&
           aligned(rect.bottom, info.blockHeight, surface.Height());
}

}  // namespace

// LockRect fails with D3DERR_INVALIDCALL when the surface cannot be locked:
// back buffers without D3DPRESENTFLAG_LOCKABLE_BACKBUFFER, render targets
// created with Lockable FALSE, depth formats that are not lockable
// (D16_LOCKABLE, D32F_LOCKABLE, D32_LOCKABLE and S8_LOCKABLE are), any
// multisampled surface; when it is already locked; for a rect outside the
// surface or flags D3D9 does not define. pLockedRect is cleared on failure.
HRESULT STDMETHODCALLTYPE Surface::LockRect(D3DLOCKED_RECT* lockedRect, const RECT* rect, DWORD flags) {
    if (!lockedRect) return D3DERR_INVALIDCALL;
    const auto guard = device_->Guard();
    lockedRect->Pitch = 0;
    lockedRect->pBits = nullptr;
    if (!lockable_ || locked_ || (flags & ~kKnownLockFlags)) return D3DERR_INVALIDCALL;
    RECT area = {0, 0, LONG(desc_.Width), LONG(desc_.Height)};
    if (rect) {
        if (!IsValidLockRect(*rect, *this, partialBlockLocks_)) return D3DERR_INVALIDCALL;
        area = *rect;
    }
    const FormatInfo& info = *info_;
    const size_t offset = size_t(area.top / info.blockHeight) * memory_->Pitch() +
                          size_t(area.left / info.blockWidth) * info.bytesPerBlock;
    lockedRect->Pitch = INT(memory_->Pitch());
    lockedRect->pBits = memory_->Data() + offset;
    locked_ = true;
    if (levelOwner_) levelOwner_->LevelLocked(*this, rect, flags);
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE Surface::UnlockRect() {
    const auto guard = device_->Guard();
    if (!locked_) return D3DERR_INVALIDCALL;
    locked_ = false;
    if (levelOwner_) levelOwner_->LevelUnlocked(*this);
    return D3D_OK;
}

// soft9 has no GDI, so there is no device context to hand out. GetDC
// documents D3DERR_INVALIDCALL for surfaces it cannot serve (formats without
// a GDI equivalent, locked surfaces...), which is what every soft9 surface
// is; *phdc is set to NULL.
HRESULT STDMETHODCALLTYPE Surface::GetDC(HDC* dc) {
    if (dc) *dc = nullptr;
    return D3DERR_INVALIDCALL;
}

// Without a GetDC that succeeds there is never a DC to release.
HRESULT STDMETHODCALLTYPE Surface::ReleaseDC(HDC /*dc*/) { return D3DERR_INVALIDCALL; }

}  // namespace soft9
