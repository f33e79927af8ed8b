// The device's vertex input state: the current vertex declaration and FVF
// (issue 4). Owned by Device (member vertexInput_); Reset() restores what
// CreateDevice and Device::Reset leave (no declaration, FVF 0).
#pragma once

#include "api/com_object.h"
#include "api/vertex_declaration.h"

#include <d3d9.h>

#include <map>

namespace soft9 {

struct VertexInputState {
    // The current declaration, kept alive without touching its public count
    // (SetVertexDeclaration leaves the application's count as it was).
    HoldPtr<VertexDeclaration> declaration;
    // What GetFVF answers: the SetFVF code, or the FVF equivalent of the
    // declaration set by SetVertexDeclaration (usually 0).
    DWORD fvf = 0;
    // The declarations SetFVF made, one per FVF code, so that setting the
    // same code again gives the same object (as D3D9 does).
    std::map<DWORD, HoldPtr<VertexDeclaration>> fvfDeclarations;

    void Reset() {
        declaration.Reset();
        fvf = 0;
        fvfDeclarations.clear();
    }
};

}  // namespace soft9
