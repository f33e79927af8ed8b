// Device methods for fixed-function state: transforms, material, lights, clip planes, clip status.
// issue 4: not implemented yet; each returns D3DERR_INVALIDCALL.
#include "api/device.h"

namespace soft9 {

HRESULT STDMETHODCALLTYPE Device::SetTransform(D3DTRANSFORMSTATETYPE /*State*/, const D3DMATRIX* /*pMatrix*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::GetTransform(D3DTRANSFORMSTATETYPE /*State*/, D3DMATRIX* /*pMatrix*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::MultiplyTransform(D3DTRANSFORMSTATETYPE /*State*/, const D3DMATRIX* /*pMatrix*/) {
    return D3DERR_INVALIDCALL;
}

HRESULT STDMETHODCALLTYPE Device::SetMaterial(const D3DMATERIAL9* /*pMaterial*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::GetMaterial(D3DMATERIAL9* /*pMaterial*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::SetLight(DWORD /*Index*/, const D3DLIGHT9* /*pLight*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::GetLight(DWORD /*Index*/, D3DLIGHT9* /*pLight*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::LightEnable(DWORD /*Index*/, BOOL /*Enable*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::GetLightEnable(DWORD /*Index*/, BOOL* /*pEnable*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::SetClipPlane(DWORD /*Index*/, const float* /*pPlane*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::GetClipPlane(DWORD /*Index*/, float* /*pPlane*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::SetClipStatus(const D3DCLIPSTATUS9* /*pClipStatus*/) { return D3DERR_INVALIDCALL; }

HRESULT STDMETHODCALLTYPE Device::GetClipStatus(D3DCLIPSTATUS9* /*pClipStatus*/) { return D3DERR_INVALIDCALL; }

}  // namespace soft9
