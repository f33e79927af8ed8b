#include "core/render/pixel_shader_stage.h"

#include "core/geometry/processed_vertex.h"
#include "core/geometry/shader_vertex_stage.h"

#include <algorithm>
#include <cstddef>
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

namespace {

// What a thread keeps between batches: the batch is a few KiB, so one per
// thread rather than on the stack of every call; one thread_local so that
// one TLS look-up a call finds both.
struct PixelShaderScratch {
    ShaderBatch batch;
    std::vector<LaneVec4> inputs;
};

// Quad channel `c` of a QuadColor (r, g, b, a: 4 floats each, in order).
static_assert(sizeof(QuadColor) == 16 * sizeof(float) && offsetof(QuadColor, a) == 12 * sizeof(float),
              "QuadColor is r[4] g[4] b[4] a[4]");

}  // namespace

void RunPixelShaderQuads(const PixelShaderSetup& setup, const QuadInterpolants* quads, const int32_t* quadX,
                         const int32_t* quadY, unsigned count, bool counterClockwise, unsigned targetCount,
                         QuadFragments* fragments) {
    const bool frontFacing = counterClockwise == (setup.cullMode == D3DCULL_CW);
    const ShaderInterface& io = InterfaceOf(*setup.program);
    const size_t inputCount = setup.inputVaryings.size();
    thread_local std::unique_ptr<PixelShaderScratch> scratch;
    if (!scratch) scratch = std::make_unique<PixelShaderScratch>();
    std::vector<LaneVec4>& inputs = scratch->inputs;
    if (inputs.size() < std::max<size_t>(inputCount, 1)) inputs.resize(std::max<size_t>(inputCount, 1));

    count = std::min(count, 4u);
    // Lanes of absent quads repeat the last quad (run, never read).
    const unsigned source[4] = {0, std::min(1u, count - 1), std::min(2u, count - 1), count - 1};
    for (size_t i = 0; i < inputCount; ++i) {
        const int8_t slot = setup.inputVaryings[i];
        LaneVec4& r = inputs[i];
        if (slot < 0) {
            std::memset(&r, 0, sizeof r);
            continue;
        }
        for (unsigned q = 0; q < 4; ++q) {
            const float(*in)[4] = &quads[source[q]].varying[slot * 4];
            std::memcpy(&r.c[0][q * 4], in[0], 4 * sizeof(float));
            std::memcpy(&r.c[1][q * 4], in[1], 4 * sizeof(float));
            std::memcpy(&r.c[2][q * 4], in[2], 4 * sizeof(float));
            std::memcpy(&r.c[3][q * 4], in[3], 4 * sizeof(float));
        }
    }
    ShaderBatch& b = scratch->batch;
    b.inputs = inputs.data();
    b.outputs = nullptr;
    // The interpolated z is oDepth's starting value, which leaves the shader
    // only where it writes depth (the interpreter's and the JIT's outputs).
    if (io.writesDepth) {
        for (unsigned q = 0; q < 4; ++q) std::memcpy(&b.depth[q * 4], quads[source[q]].z, 4 * sizeof(float));
    }
    // vPos and vFace only for programs that read them (the lane registers
    // that hold them are read by nothing otherwise).
    if (io.readsPosition) {
        for (unsigned q = 0; q < 4; ++q) {
            for (unsigned p = 0; p < 4; ++p) {
                b.position[0][q * 4 + p] = float(quadX[source[q]] + int32_t(p & 1));
                b.position[1][q * 4 + p] = float(quadY[source[q]] + int32_t(p >> 1));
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

    const unsigned targets = std::max(1u, targetCount);
    for (unsigned q = 0; q < count; ++q) {
        QuadFragments& f = fragments[q];
        f.coverage &= ~QuadMask((b.killed >> (4 * q)) & 0xFu);
        for (unsigned t = 0; t < targets; ++t) {
            const LaneVec4& color = b.color[((io.colorOutputs >> t) & 1u) ? t : 0];
            // Channel c of quad q is 4 contiguous floats in both.
            char* const out = reinterpret_cast<char*>(&f.color[t]);
            if (setup.saturateColor) {
                for (unsigned c = 0; c < 4; ++c) {
                    float v[4];
                    for (unsigned p = 0; p < 4; ++p) v[p] = std::clamp(color.c[c][q * 4 + p], 0.0f, 1.0f);
                    std::memcpy(out + c * sizeof v, v, sizeof v);
                }
            } else {
                std::memcpy(out + 0 * 4 * sizeof(float), &color.c[0][q * 4], 4 * sizeof(float));
                std::memcpy(out + 1 * 4 * sizeof(float), &color.c[1][q * 4], 4 * sizeof(float));
                std::memcpy(out + 2 * 4 * sizeof(float), &color.c[2][q * 4], 4 * sizeof(float));
                std::memcpy(out + 3 * 4 * sizeof(float), &color.c[3][q * 4], 4 * sizeof(float));
            }
        }
        if (io.writesDepth) {
            for (unsigned p = 0; p < 4; ++p) f.z[p] = std::clamp(b.depth[q * 4 + p], 0.0f, 1.0f);
        }
    }
}

}  // namespace soft9
