#include "api/vertex_declaration.h"

#include "api/device.h"

#include <algorithm>
#include <utility>

namespace soft9 {
namespace {

std::vector<D3DVERTEXELEMENT9> WithRealEndMarker(std::vector<D3DVERTEXELEMENT9> elements) {
    const D3DVERTEXELEMENT9 end = D3DDECL_END();
    elements.back() = end;
    return elements;
}

}  // namespace

VertexDeclaration* VertexDeclaration::Create(Device* device, std::vector<D3DVERTEXELEMENT9> elements, DWORD fvf) {
    return new VertexDeclaration(device, std::move(elements), fvf);
}

VertexDeclaration::VertexDeclaration(Device* device, std::vector<D3DVERTEXELEMENT9> elements, DWORD fvf)
    : DeviceChildLifetime(device), device_(device), elements_(WithRealEndMarker(std::move(elements))), fvf_(fvf) {}

HRESULT STDMETHODCALLTYPE VertexDeclaration::QueryInterface(REFIID riid, void** object) {
    if (!object) return E_POINTER;
    if (IsEqualGUID(riid, IID_IUnknown) || IsEqualGUID(riid, IID_IDirect3DVertexDeclaration9)) {
        *object = static_cast<IDirect3DVertexDeclaration9*>(this);
        AddRef();
        return S_OK;
    }
    *object = nullptr;
    return E_NOINTERFACE;
}

HRESULT STDMETHODCALLTYPE VertexDeclaration::GetDevice(IDirect3DDevice9** device) {
    if (!device) return D3DERR_INVALIDCALL;
    *device = device_;
    device_->AddRef();
    return D3D_OK;
}

HRESULT STDMETHODCALLTYPE VertexDeclaration::GetDeclaration(D3DVERTEXELEMENT9* pElements, UINT* pNumElements) {
    if (!pNumElements) return D3DERR_INVALIDCALL;
    const UINT count = UINT(elements_.size());
    if (pElements) std::copy(elements_.begin(), elements_.end(), pElements);
    *pNumElements = count;
    return D3D_OK;
}

}  // namespace soft9
