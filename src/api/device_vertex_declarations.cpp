// Device methods for vertex declarations and FVF: CreateVertexDeclaration, Set/GetVertexDeclaration, Set/GetFVF.
// issue 4: not implemented yet; each returns D3DERR_INVALIDCALL.
#include "api/device.h"

namespace soft9 {

HRESULT STDMETHODCALLTYPE Device::CreateVertexDeclaration(const D3DVERTEXELEMENT9* /*pVertexElements*/,
                                                          IDirect3DVertexDeclaration9** ppDecl) {
    if (ppDecl) *ppDecl = nullptr;
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::SetVertexDeclaration(IDirect3DVertexDeclaration9* /*pDecl*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::GetVertexDeclaration(IDirect3DVertexDeclaration9** ppDecl) {
    if (ppDecl) *ppDecl = nullptr;
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::SetFVF(DWORD /*FVF*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::GetFVF(DWORD* /*pFVF*/) { return D3DERR_INVALIDCALL; }

}  // namespace soft9
