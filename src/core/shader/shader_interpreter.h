// The interpreter's state over one batch (shader_interpreter.cpp: loads,
// writes, flow control; shader_arithmetic_ops.cpp; shader_texture_ops.cpp).
// Internal to the shader engine.
#pragma once

#include "core/shader/shader_ir.h"
#include "core/shader/shader_math.h"
#include "core/texture/sample_quad.h"

#include <cstring>
#include <vector>

namespace soft9 {
namespace shader_engine {

namespace sm = shader_math;

constexpr unsigned kMaxCallDepth = kMaxShaderCallDepth;  // the translator refuses deeper graphs
constexpr uint32_t kAllLanes = (1u << kShaderLanes) - 1;

struct Frame {
    enum Kind : uint8_t { If, Loop, Call } kind = If;
    uint32_t prev = 0;    // the execution mask when the block began
    uint32_t cond = 0;    // If: the lanes whose condition held
    uint32_t broken = 0;  // Loop: the lanes that left by break
    int iteration = 0, count = 0, step = 0, savedLoop = 0;
    uint32_t start = 0;  // Loop: the body's first op; Call: the op to return to
    uint32_t end = 0;    // Loop: its endloop / endrep
};

inline const LaneVec4& ZeroRegister() {
    static const LaneVec4 zero = {};
    return zero;
}

inline void Broadcast(float value, float* lanes) {
    for (unsigned l = 0; l < kShaderLanes; ++l) lanes[l] = value;
}

// out[l] = f(l) for the 16 lanes, computed into a local array first: the
// compiler then knows the result does not alias the sources and vectorizes
// the loop (GCC's -O2 cost model refuses loops that need alias checks).
template <class F>
inline void EachLane(float* out, F f) {
    float v[kShaderLanes];
    for (unsigned l = 0; l < kShaderLanes; ++l) v[l] = f(l);
    std::memcpy(out, v, sizeof v);
}

// The sources of one op: each points at the register itself where the
// source reads a lane register as it is (no swizzle, modifier or relative
// index: nothing to copy), at a scratch register holding the loaded value
// otherwise. s[i].c[c][l] reads like the LaneVec4 it stands for.
struct Sources {
    const LaneVec4* p[5];
    const LaneVec4& operator[](unsigned i) const { return *p[i]; }
};

// Whether a source reads its lane register as it is: no relative index,
// modifier or swizzle (the four swizzle bytes 0, 1, 2, 3).
inline bool ReadsRegisterAsIs(const IrSource& s) {
    uint32_t swizzle;
    std::memcpy(&swizzle, s.swizzle, sizeof swizzle);
    uint32_t identity;
    const uint8_t order[4] = {0, 1, 2, 3};
    std::memcpy(&identity, order, sizeof identity);
    return s.kind == IrSourceKind::Lane && s.relative == IrRelative::None && s.modifier == D3DSPSM_NONE &&
           swizzle == identity;
}

class Interpreter {
public:
    // sources[5] and results[2] are the thread's scratch registers.
    Interpreter(const ShaderProgramData& p, const ShaderConstants& k, const SamplerSetup* const* samplers,
                ShaderBatch* batch, LaneVec4* lanes, std::vector<Frame>& stack, LaneVec4* sources, LaneVec4* results)
        : p_(p), k_(k), samplers_(samplers), batch_(batch), lanes_(lanes), stack_(stack), sources_(sources),
          results_(results) {}

    void Run();
    uint32_t Killed() const { return killed_; }

private:
    // Registers and constants.
    void ConstantValue(unsigned n, float out[4]) const;
    const int* IntValue(unsigned n) const;
    bool BoolValue(unsigned n) const;
    // The register a source reads: the lane register itself when it is read
    // as it is, else `scratch` filled with the swizzled, modified value.
    const LaneVec4* Load(const IrSource& s, LaneVec4& scratch) const {
        if (ReadsRegisterAsIs(s)) return &LaneAt(s.index);
        LoadInto(s, scratch);
        return &scratch;
    }
    void LoadInto(const IrSource& s, LaneVec4& out) const;
    void ApplyModifier(const IrSource& s, LaneVec4& out) const;
    uint32_t PredicateLanes(const IrSource& s) const;
    uint32_t WriteLanes(const IrOp& op, unsigned component) const;
    void Write(const IrOp& op, LaneVec4& r, unsigned mask);
    bool WritesInPlace(const IrOp& op) const;
    const LaneVec4& LaneAt(uint16_t slot) const { return slot < p_.laneRegisters ? lanes_[slot] : ZeroRegister(); }

    // Ops.
    bool Arithmetic(const IrOp& op, const Sources& s, LaneVec4& r, unsigned* mask);
    bool Texture(const IrOp& op, const Sources& s, LaneVec4& r, unsigned* mask);
    void Sample(unsigned stage, const LaneVec4& coords, LodInput mode, const float* extra, LaneVec4& out) const;
    void WriteDepth(const float* depth);
    // Vertex shaders have D3DVERTEXTEXTURESAMPLER0-3, pixel shaders s0-s15.
    unsigned SamplerCount() const { return p_.io.version.pixel ? 16 : 4; }
    uint32_t Condition(const IrOp& op, unsigned first) const;
    void LeaveLanes(uint32_t lanes, Frame::Kind stopAt);

    const ShaderProgramData& p_;
    const ShaderConstants& k_;
    const SamplerSetup* const* samplers_;
    ShaderBatch* batch_;
    LaneVec4* lanes_;
    std::vector<Frame>& stack_;
    LaneVec4* sources_;
    LaneVec4* results_;
    int a0_[4][kShaderLanes] = {};
    int aL_ = 0;
    uint32_t predicate_[4] = {};
    uint32_t exec_ = 0;
    uint32_t killed_ = 0;
    unsigned callDepth_ = 0;
};

inline const float* Scalar(const LaneVec4& s) { return s.c[3]; }

inline void Dot(const LaneVec4& a, const LaneVec4& b, unsigned n, float* out) {
    float sum[kShaderLanes];
    for (unsigned l = 0; l < kShaderLanes; ++l) sum[l] = a.c[0][l] * b.c[0][l];
    for (unsigned c = 1; c < n; ++c)
        for (unsigned l = 0; l < kShaderLanes; ++l) sum[l] += a.c[c][l] * b.c[c][l];
    std::memcpy(out, sum, sizeof sum);
}

inline void Replicate(LaneVec4& r, const float* value) {
    for (unsigned c = 0; c < 4; ++c) std::memcpy(r.c[c], value, sizeof r.c[c]);
}

// Arithmetic ops: r gets the result, *mask the components it defines.
}  // namespace shader_engine
}  // namespace soft9
