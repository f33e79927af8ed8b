// libFuzzer target: shader bytecode. The input is a token stream (little-
// endian DWORDs) given to CreateVertexShader and CreatePixelShader; a shader
// the device accepts is then drawn (shader_draw.h) with constants from the
// input.
// CreateVertexShader takes no length, so the stream is followed by end
// tokens up to the most tokens soft9 reads (kMaxShaderTokens): any read the
// parser makes is inside the buffer unless it is a real overrun.
#include "shader_draw.h"

#include "core/shader/shader_bytecode.h"

#include <vector>

namespace {

std::vector<DWORD>& TokenBuffer() {
    static std::vector<DWORD> tokens(soft9::kMaxShaderTokens, 0x0000FFFF);
    return tokens;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    IDirect3DDevice9* device = fuzz::SharedDevice();
    if (!device || size < 4) return 0;
    // At most 4096 tokens from the input.
    const size_t tokenCount = std::min<size_t>(size / 4, 4096);
    std::vector<DWORD>& tokens = TokenBuffer();
    std::memcpy(tokens.data(), data, tokenCount * 4);
    fuzz::InputReader in(data, size);  // the constants reuse the input bytes

    IDirect3DVertexShader9* vs = nullptr;
    IDirect3DPixelShader9* ps = nullptr;
    device->CreateVertexShader(tokens.data(), &vs);
    device->CreatePixelShader(tokens.data(), &ps);
    if (vs || ps) fuzz::DrawWithShaders(device, vs, ps, in);
    if (vs) vs->Release();
    if (ps) ps->Release();
    std::fill(tokens.begin(), tokens.begin() + tokenCount, 0x0000FFFF);
    return 0;
}
