#include "core/render/pixel_shader_stage.h"

#include "core/geometry/processed_vertex.h"
#include "core/geometry/shader_vertex_stage.h"

#include <algorithm>
#include <cstring>
#include <memory>

namespace soft9 {

void LinkPixelShaderInputs(const ShaderProgram& program, PixelShaderSetup* setup) {
    const ShaderInterface& io = InterfaceOf(program);
    setup->program = &program;
    setup->inputVaryings.clear();
    setup->readVaryings = 0;
    for (const ShaderIoSlot& input : io.inputs) {
        const int8_t slot = int8_t(VaryingSlotForSemantic(input.semantic));
        setup->inputVaryings.push_back(slot);
        if (slot >= 0) setup->readVaryings |= 1u << slot;
    }
    setup->saturateColor = !io.version.AtLeast(2, 0);
}

void RunPixelShaderQuads(const PixelShaderSetup& setup, const QuadInterpolants* quads, const int32_t* quadX,
                         const int32_t* quadY, unsigned count, bool counterClockwise, unsigned targetCount,
                         QuadFragments* fragments) {
    const bool frontFacing = counterClockwise == (setup.cullMode == D3DCULL_CW);
    const ShaderInterface& io = InterfaceOf(*setup.program);
    const size_t inputCount = setup.inputVaryings.size();
    // A batch is a few KiB: one per thread, kept between calls, rather than
    // on the stack of every call.
    thread_local std::unique_ptr<ShaderBatch> batch;
    thread_local std::vector<LaneVec4> inputs;
    if (!batch) batch = std::make_unique<ShaderBatch>();
    if (inputs.size() < std::max<size_t>(inputCount, 1)) inputs.resize(std::max<size_t>(inputCount, 1));

    count = std::min(count, 4u);
    for (size_t i = 0; i < inputCount; ++i) {
        const int8_t slot = setup.inputVaryings[i];
        LaneVec4& r = inputs[i];
        if (slot < 0) {
            std::memset(&r, 0, sizeof r);
            continue;
        }
        for (unsigned q = 0; q < 4; ++q) {
            // Lanes of absent quads repeat the last quad (run, never read).
            const QuadInterpolants& quad = quads[std::min(q, count - 1)];
            for (unsigned c = 0; c < 4; ++c) std::memcpy(&r.c[c][q * 4], quad.varying[slot * 4 + c], 4 * sizeof(float));
        }
    }
    ShaderBatch& b = *batch;
    b.inputs = inputs.data();
    b.outputs = nullptr;
    // vPos and vFace only for programs that read them (the lane registers
    // that hold them are read by nothing otherwise).
    for (unsigned q = 0; q < 4; ++q) {
        const unsigned source = std::min(q, count - 1);
        std::memcpy(&b.depth[q * 4], quads[source].z, 4 * sizeof(float));
        if (io.readsPosition) {
            for (unsigned p = 0; p < 4; ++p) {
                b.position[0][q * 4 + p] = float(quadX[source] + int32_t(p & 1));
                b.position[1][q * 4 + p] = float(quadY[source] + int32_t(p >> 1));
            }
        }
    }
    if (io.readsFace) std::fill(b.face, b.face + kShaderLanes, frontFacing ? 1.0f : -1.0f);
    // The run fills the targets the shader writes; below, the others read
    // oC0, which reads 0 when the shader does not write it either.
    if (!(io.colorOutputs & 1u)) std::memset(&b.color[0], 0, sizeof b.color[0]);
    b.laneMask = count >= 4 ? 0xFFFFu : (1u << (4 * count)) - 1u;
    b.killed = 0;
    RunShader(*setup.program, setup.constants, setup.samplers, &b);

    for (unsigned q = 0; q < count; ++q) {
        QuadFragments& f = fragments[q];
        f.coverage &= ~QuadMask((b.killed >> (4 * q)) & 0xFu);
        for (unsigned t = 0; t < std::max(1u, targetCount); ++t) {
            const LaneVec4& color = b.color[((io.colorOutputs >> t) & 1u) ? t : 0];
            float* const out[4] = {f.color[t].r, f.color[t].g, f.color[t].b, f.color[t].a};
            for (unsigned c = 0; c < 4; ++c) {
                const float* in = &color.c[c][q * 4];
                if (setup.saturateColor) {
                    for (unsigned p = 0; p < 4; ++p) out[c][p] = std::clamp(in[p], 0.0f, 1.0f);
                } else {
                    std::memcpy(out[c], in, 4 * sizeof(float));
                }
            }
        }
        if (io.writesDepth) {
            for (unsigned p = 0; p < 4; ++p) f.z[p] = std::clamp(b.depth[q * 4 + p], 0.0f, 1.0f);
        }
    }
}

}  // namespace soft9
