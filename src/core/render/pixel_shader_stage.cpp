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

PixelShaderLanes ThreadPixelShaderLanes(size_t inputCount) {
    thread_local std::unique_ptr<PixelShaderScratch> scratch;
    if (!scratch) scratch = std::make_unique<PixelShaderScratch>();
    std::vector<LaneVec4>& inputs = scratch->inputs;
    if (inputs.size() < std::max<size_t>(inputCount, 1)) inputs.resize(std::max<size_t>(inputCount, 1));
    return {&scratch->batch, inputs.data()};
}

// Per batch of up to 4 quads: the inputs' declared components gathered
// into the lanes, the shader run, its outputs scattered back to the quads.
// Everything the loops read is loaded into locals first: the copies go
// through memcpy, which may alias anything, so the compiler would reload
// the setup's and the interface's fields after every one otherwise.
void RunPixelShaderQuads(const PixelShaderSetup& setup, const QuadInterpolants* quads, const int32_t* quadX,
                         const int32_t* quadY, unsigned count, bool counterClockwise, unsigned targetCount,
                         QuadFragments* fragments) {
    const bool frontFacing = counterClockwise == (setup.cullMode == D3DCULL_CW);
    const ShaderInterface& io = InterfaceOf(*setup.program);
    const size_t inputCount = setup.inputVaryings.size();
    const PixelShaderLanes lanes = ThreadPixelShaderLanes(inputCount);

    count = std::min(count, 4u);
    // Lanes of absent quads repeat the last quad (run, never read).
    const unsigned source[4] = {0, std::min(1u, count - 1), std::min(2u, count - 1), count - 1};
    const QuadInterpolants* const from[4] = {&quads[source[0]], &quads[source[1]], &quads[source[2]],
                                             &quads[source[3]]};
    // Only the components an input declares: the interpreter and the JIT
    // read no others of ShaderBatch::inputs (ShaderIoSlot::mask).
    const int8_t* const varyings = setup.inputVaryings.data();
    const ShaderIoSlot* const declared = io.inputs.data();
    LaneVec4* const in = lanes.inputs;
    for (size_t i = 0; i < inputCount; ++i) {
        const int slot = varyings[i];
        const unsigned mask = declared[i].mask;
        LaneVec4& r = in[i];
        if (slot < 0) {
            for (unsigned c = 0; c < 4; ++c) {
                if (mask & (1u << c)) std::memset(r.c[c], 0, sizeof r.c[c]);
            }
            continue;
        }
        const float(*const q0)[4] = &from[0]->varying[size_t(slot) * 4];
        const float(*const q1)[4] = &from[1]->varying[size_t(slot) * 4];
        const float(*const q2)[4] = &from[2]->varying[size_t(slot) * 4];
        const float(*const q3)[4] = &from[3]->varying[size_t(slot) * 4];
#if defined(__GNUC__)
#pragma GCC unroll 4
#endif
        for (unsigned c = 0; c < 4; ++c) {
            if (!(mask & (1u << c))) continue;
            std::memcpy(&r.c[c][0], q0[c], 4 * sizeof(float));
            std::memcpy(&r.c[c][4], q1[c], 4 * sizeof(float));
            std::memcpy(&r.c[c][8], q2[c], 4 * sizeof(float));
            std::memcpy(&r.c[c][12], q3[c], 4 * sizeof(float));
        }
    }
    ShaderBatch& b = *lanes.batch;
    b.inputs = in;
    b.outputs = nullptr;
    const bool writesDepth = io.writesDepth;
    const unsigned colorOutputs = io.colorOutputs;
    // The interpolated z is oDepth's starting value, which leaves the shader
    // only where it writes depth (the interpreter's and the JIT's outputs).
    if (writesDepth) {
        for (unsigned q = 0; q < 4; ++q) std::memcpy(&b.depth[q * 4], from[q]->z, 4 * sizeof(float));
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
    if (!(colorOutputs & 1u)) std::memset(&b.color[0], 0, sizeof b.color[0]);
    b.laneMask = count >= 4 ? 0xFFFFu : (1u << (4 * count)) - 1u;
    b.killed = 0;
    RunShader(*setup.program, setup.constants, setup.samplers, &b);

    const unsigned targets = std::min(std::max(1u, targetCount), 4u);
    const bool saturate = setup.saturateColor;
    const uint32_t killed = b.killed;
    if (killed) {
        for (unsigned q = 0; q < count; ++q) fragments[q].coverage &= ~QuadMask((killed >> (4 * q)) & 0xFu);
    }
    // Target t reads oC<t> where the shader writes it, else oC0 (target 0
    // reads oC0 either way).
    for (unsigned t = 0; t < targets; ++t) {
        const LaneVec4& color = b.color[((colorOutputs >> t) & 1u) ? t : 0];
        for (unsigned q = 0; q < count; ++q) {
            // Channel c of quad q is 4 contiguous floats in both.
            char* const out = reinterpret_cast<char*>(&fragments[q].color[t]);
            if (saturate) {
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
    }
    if (writesDepth) {
        for (unsigned q = 0; q < count; ++q) {
            for (unsigned p = 0; p < 4; ++p) fragments[q].z[p] = std::clamp(b.depth[q * 4 + p], 0.0f, 1.0f);
        }
    }
}

}  // namespace soft9
