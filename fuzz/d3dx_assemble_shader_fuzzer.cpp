// libFuzzer target: shader assembly. The input is the source text given to
// D3DXAssembleShader (with one macro defined and an include handler that
// answers every #include with a short fragment, so the preprocessor's
// paths run too). Text that assembles is disassembled again
// (D3DXDisassembleShader) and created as a vertex or pixel shader, which is
// then drawn (shader_draw.h). D3DXERR_INVALIDDATA for text the assembler
// refuses is fine; a crash, an out-of-bounds access or a leak is a finding.
#include "shader_draw.h"

#include <d3dx9shader.h>

namespace {

// Every #include gets the same two lines: a macro and an instruction the
// including listing may or may not accept where it stands.
class FragmentInclude : public ID3DXInclude {
public:
    STDMETHOD(Open)(D3DXINCLUDE_TYPE, LPCSTR, LPCVOID, LPCVOID* ppData, UINT* pBytes) override {
        static const char kFragment[] = "#define INCLUDED 1\nmov r0, c0\n";
        *ppData = kFragment;
        *pBytes = sizeof kFragment - 1;
        return D3D_OK;
    }
    STDMETHOD(Close)(LPCVOID) override { return D3D_OK; }
};

const D3DXMACRO kDefines[] = {{"FUZZ_ONE", "1"}, {"FUZZ_REG", "r1"}, {nullptr, nullptr}};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    IDirect3DDevice9* device = fuzz::SharedDevice();
    if (!device || size > 65536) return 0;
    FragmentInclude include;
    ID3DXBuffer* shader = nullptr;
    ID3DXBuffer* errors = nullptr;
    const HRESULT hr = D3DXAssembleShader(reinterpret_cast<const char*>(data), UINT(size), kDefines, &include, 0,
                                          &shader, &errors);
    if (errors) errors->Release();
    if (FAILED(hr) || !shader) {
        if (shader) shader->Release();
        return 0;
    }
    const auto* tokens = static_cast<const DWORD*>(shader->GetBufferPointer());
    ID3DXBuffer* listing = nullptr;
    if (SUCCEEDED(D3DXDisassembleShader(tokens, FALSE, nullptr, &listing))) listing->Release();

    IDirect3DVertexShader9* vs = nullptr;
    IDirect3DPixelShader9* ps = nullptr;
    if (shader->GetBufferSize() >= 4) {
        if ((tokens[0] >> 16) == 0xFFFE) device->CreateVertexShader(tokens, &vs);
        if ((tokens[0] >> 16) == 0xFFFF) device->CreatePixelShader(tokens, &ps);
    }
    // The constants come from the text's own bytes.
    fuzz::InputReader in(data, size);
    if (vs || ps) fuzz::DrawWithShaders(device, vs, ps, in);
    if (vs) vs->Release();
    if (ps) ps->Release();
    shader->Release();
    return 0;
}
