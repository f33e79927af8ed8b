// IDirect3DVertexDeclaration9: an immutable list of D3DVERTEXELEMENT9, as
// CreateVertexDeclaration received it (validated) or as SetFVF built it.
//
// Lifetime follows DeviceChildLifetime: the public count carries a device
// reference; the device keeps its current declaration (and the ones it made
// for FVF codes) alive with a hold, which leaves the public count alone, as
// D3D9 does for SetVertexDeclaration.
#pragma once

#include "api/com_object.h"

#include <d3d9.h>

#include <vector>

namespace soft9 {

class Device;

class VertexDeclaration final : public IDirect3DVertexDeclaration9, public DeviceChildLifetime {
public:
    // `elements` ends with its end marker; it is stored as D3DDECL_END() so
    // GetDeclaration's output compares equal (memcmp) to the real macro.
    // `fvf` is what GetFVF answers while this declaration is current. The
    // new object has public count 0 and no hold: the caller takes one.
    static VertexDeclaration* Create(Device* device, std::vector<D3DVERTEXELEMENT9> elements, DWORD fvf);

    // ---- IUnknown ----
    HRESULT STDMETHODCALLTYPE QueryInterface(REFIID riid, void** object) override;
    ULONG STDMETHODCALLTYPE AddRef() override { return AddRefPublic(); }
    ULONG STDMETHODCALLTYPE Release() override { return ReleasePublic(); }

    // ---- IDirect3DVertexDeclaration9 ----
    HRESULT STDMETHODCALLTYPE GetDevice(IDirect3DDevice9** device) override;
    // pElements NULL: *pNumElements = the element count, end marker included.
    // Otherwise copies that many elements (the caller's array must hold them,
    // as in D3D9) and sets *pNumElements to the count.
    HRESULT STDMETHODCALLTYPE GetDeclaration(D3DVERTEXELEMENT9* pElements, UINT* pNumElements) override;

    // ---- soft9 internals ----
    Device* OwnerDevice() const { return device_; }
    // The elements without the end marker.
    const D3DVERTEXELEMENT9* Elements() const { return elements_.data(); }
    UINT ElementCount() const { return UINT(elements_.size() - 1); }
    DWORD Fvf() const { return fvf_; }

private:
    VertexDeclaration(Device* device, std::vector<D3DVERTEXELEMENT9> elements, DWORD fvf);
    ~VertexDeclaration() override = default;
    void DestroySelf() override { delete this; }

    Device* const device_;
    const std::vector<D3DVERTEXELEMENT9> elements_;  // end marker included
    const DWORD fvf_;
};

}  // namespace soft9
