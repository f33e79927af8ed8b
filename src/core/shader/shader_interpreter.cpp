// Running a ShaderProgramData over a batch of 16 lanes (docs/shader-engine-
// plan.md, piece 3). Structure of arrays: every op is dispatched once per
// batch and its work is plain loops over 16 floats.
//
// Choices where D3D9 leaves things open (each noted where it is made):
//   - registers not written yet read 0 (temporaries, outputs, a0, p0);
//   - relative constant reads outside the constant file read (0, 0, 0, 0)
//     (the vs Address Register page; D3D9 calls it undefined for ps);
//   - relative lane reads / writes (v[aL + n], o[aL + n]) outside the
//     register file read 0 / write nothing;
//   - dsx / dsy are "fine" per row / column of the quad: dsx of lanes 0, 1
//     is lane 1 - lane 0, of lanes 2, 3 lane 3 - lane 2; dsy of lanes 0, 2
//     is lane 2 - lane 0, of lanes 1, 3 lane 3 - lane 1;
//   - texldd: lambda = log2(max(|ddx * size|, |ddy * size|)) with the
//     level-0 size of the texture, sampled through SampleQuadLod (which adds
//     MIPMAPLODBIAS);
//   - a ps_1_4 phase marker sets the alpha of the temporaries to 0 (the
//     reference says it does not persist);
//   - ps_1_x constants are clamped to [-1, 1] when read, registers to
//     [-pixelShader1xMaxValue, +pixelShader1xMaxValue] when written;
//   - recursive calls and call graphs deeper than kMaxShaderCallDepth are
//     refused when the program is built;
//   - texkill only records the lane in ShaderBatch::killed: the lane keeps
//     running so that its quad's derivatives stay defined.
#include "core/shader/shader_interpreter.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace soft9 {
namespace shader_engine {

void Interpreter::ConstantValue(unsigned n, float out[4]) const {
    if (n < p_.floatDefSlot.size() && p_.floatDefSlot[n] >= 0) {
        const auto& v = p_.defFloatValue[size_t(p_.floatDefSlot[n])];
        for (int c = 0; c < 4; ++c) out[c] = v[size_t(c)];
    } else if (k_.f && n < k_.fCount) {
        for (int c = 0; c < 4; ++c) out[c] = k_.f[n][c];
    } else {
        for (int c = 0; c < 4; ++c) out[c] = 0.0f;
    }
    if (p_.ps1x) {
        for (int c = 0; c < 4; ++c) out[c] = std::min(1.0f, std::max(-1.0f, out[c]));
    }
}

const int* Interpreter::IntValue(unsigned n) const {
    static const int zero[4] = {0, 0, 0, 0};
    if (n >= 16) return zero;
    if (p_.intDefined[n]) return p_.intValue[n];
    return k_.i ? k_.i[n] : zero;
}

bool Interpreter::BoolValue(unsigned n) const {
    if (n >= 16) return false;
    if (p_.boolDefined[n]) return p_.boolValue[n];
    return k_.b ? k_.b[n] != 0 : false;
}

void Interpreter::LoadInto(const IrSource& s, LaneVec4& out) const {
    switch (s.kind) {
    case IrSourceKind::Lane:
        if (s.relative == IrRelative::None) {
            const LaneVec4& reg = LaneAt(s.index);
            for (unsigned c = 0; c < 4; ++c) std::memcpy(out.c[c], reg.c[s.swizzle[c]], sizeof out.c[c]);
        } else {
            for (unsigned l = 0; l < kShaderLanes; ++l) {
                const int offset = s.relative == IrRelative::Loop ? aL_ : a0_[s.relativeComponent & 3][l];
                const long index = long(s.index) + offset;
                const bool inside = index >= 0 && index < long(s.limit);
                const LaneVec4& reg = inside ? LaneAt(uint16_t(s.base + index)) : ZeroRegister();
                for (unsigned c = 0; c < 4; ++c) out.c[c][l] = reg.c[s.swizzle[c]][l];
            }
        }
        break;
    case IrSourceKind::Constant: {
        float v[4];
        ConstantValue(s.index, v);
        for (unsigned c = 0; c < 4; ++c) Broadcast(v[s.swizzle[c]], out.c[c]);
        break;
    }
    case IrSourceKind::ConstantRelative:
        for (unsigned l = 0; l < kShaderLanes; ++l) {
            const int offset = s.relative == IrRelative::Loop ? aL_ : a0_[s.relativeComponent & 3][l];
            const long index = long(s.index) + offset;
            float v[4] = {0, 0, 0, 0};
            if (index >= 0 && index < long(kMaxFloatConstants)) ConstantValue(unsigned(index), v);
            for (unsigned c = 0; c < 4; ++c) out.c[c][l] = v[s.swizzle[c]];
        }
        break;
    case IrSourceKind::IntConstant: {
        const int* v = IntValue(s.index);
        for (unsigned c = 0; c < 4; ++c) Broadcast(float(v[s.swizzle[c]]), out.c[c]);
        break;
    }
    case IrSourceKind::BoolConstant: {
        const float v = BoolValue(s.index) ? 1.0f : 0.0f;
        for (unsigned c = 0; c < 4; ++c) Broadcast(v, out.c[c]);
        break;
    }
    case IrSourceKind::Predicate:
        for (unsigned c = 0; c < 4; ++c) {
            const uint32_t bits = predicate_[s.swizzle[c]];
            for (unsigned l = 0; l < kShaderLanes; ++l) out.c[c][l] = (bits >> l) & 1 ? 1.0f : 0.0f;
        }
        break;
    case IrSourceKind::Zero:
        std::memset(&out, 0, sizeof out);
        break;
    }
    if (s.modifier != D3DSPSM_NONE) ApplyModifier(s, out);
}

void Interpreter::ApplyModifier(const IrSource& s, LaneVec4& out) const {
    if (s.modifier == D3DSPSM_DZ || s.modifier == D3DSPSM_DW) {
        // ps_1_4 texld / texcrd: divide by z (x, y) or by w (x, y, z).
        const unsigned by = s.modifier == D3DSPSM_DZ ? 2 : 3;
        for (unsigned c = 0; c < by; ++c) {
            for (unsigned l = 0; l < kShaderLanes; ++l) out.c[c][l] = out.c[c][l] / out.c[by][l];
        }
        return;
    }
    // The switch outside, plain loops inside (vectorized).
    const auto each = [&](auto f) {
        for (unsigned c = 0; c < 4; ++c) {
            float* v = out.c[c];
            for (unsigned l = 0; l < kShaderLanes; ++l) v[l] = f(v[l]);
        }
    };
    switch (s.modifier) {
    case D3DSPSM_NEG: each([](float x) { return -x; }); break;
    case D3DSPSM_ABS: each([](float x) { return std::fabs(x); }); break;
    case D3DSPSM_ABSNEG: each([](float x) { return -std::fabs(x); }); break;
    default: {
        const uint32_t m = s.modifier;
        each([m](float x) { return sm::ApplySourceModifier(m, x); });
        break;
    }
    }
}

uint32_t Interpreter::PredicateLanes(const IrSource& s) const {
    const uint32_t bits = predicate_[s.swizzle[0]];
    return s.modifier == D3DSPSM_NOT ? ~bits & kAllLanes : bits;
}

uint32_t Interpreter::WriteLanes(const IrOp& op, unsigned component) const {
    uint32_t lanes = exec_;
    if (op.predicated) {
        const uint32_t bits = predicate_[op.predicateSwizzle[component]];
        lanes &= op.predicateNot ? ~bits : bits;
    }
    return lanes;
}

void Interpreter::Write(const IrOp& op, LaneVec4& r, unsigned mask) {
    const IrDest& d = op.dst;
    mask &= d.mask;
    if (d.kind == IrDestKind::None || !mask) return;
    if (d.kind == IrDestKind::Lane && !d.relativeLoop && !op.predicated && !d.shift && !p_.ps1x &&
        exec_ == kAllLanes && d.index < p_.laneRegisters) {
        // The usual case: every lane written, at most _sat (applied on the
        // way into the register rather than in r first: the same values).
        LaneVec4& reg = lanes_[d.index];
        for (unsigned c = 0; c < 4; ++c) {
            if (!(mask & (1u << c))) continue;
            if (d.saturate) {
                float v[kShaderLanes];
                for (unsigned l = 0; l < kShaderLanes; ++l) v[l] = sm::Saturate(r.c[c][l]);
                std::memcpy(reg.c[c], v, sizeof v);
            } else {
                std::memcpy(reg.c[c], r.c[c], sizeof reg.c[c]);
            }
        }
        return;
    }
    // Result modifiers: ps_1_x shift, the ps_1_x range, _sat.
    for (unsigned c = 0; c < 4; ++c) {
        if (!(mask & (1u << c))) continue;
        float* v = r.c[c];
        if (d.shift) {
            const float scale = std::ldexp(1.0f, d.shift);
            for (unsigned l = 0; l < kShaderLanes; ++l) v[l] *= scale;
        }
        if (p_.ps1x) {
            // MaxPixelShaderValue is at least 1 in D3D9.
            const float max = k_.pixelShader1xMaxValue >= 1.0f ? k_.pixelShader1xMaxValue : 1.0f;
            for (unsigned l = 0; l < kShaderLanes; ++l) v[l] = std::min(max, std::max(-max, v[l]));
        }
        if (d.saturate) {
            for (unsigned l = 0; l < kShaderLanes; ++l) v[l] = sm::Saturate(v[l]);
        }
    }
    switch (d.kind) {
    case IrDestKind::Lane: {
        unsigned slot = d.index;
        if (d.relativeLoop) {
            const long index = long(d.index) + aL_;
            if (index < 0 || index >= long(d.limit)) return;  // outside o#: nothing written
            slot = unsigned(d.base + index);
        }
        if (slot >= p_.laneRegisters) return;
        LaneVec4& reg = lanes_[slot];
        for (unsigned c = 0; c < 4; ++c) {
            if (!(mask & (1u << c))) continue;
            const uint32_t lanes = WriteLanes(op, c);
            if (lanes == kAllLanes) {
                std::memcpy(reg.c[c], r.c[c], sizeof reg.c[c]);
            } else {
                for (unsigned l = 0; l < kShaderLanes; ++l) {
                    if ((lanes >> l) & 1) reg.c[c][l] = r.c[c][l];
                }
            }
        }
        break;
    }
    case IrDestKind::Address:
        for (unsigned c = 0; c < 4; ++c) {
            if (!(mask & (1u << c))) continue;
            const uint32_t lanes = WriteLanes(op, c);
            for (unsigned l = 0; l < kShaderLanes; ++l) {
                if ((lanes >> l) & 1) a0_[c][l] = sm::RoundToNearest(r.c[c][l]);
            }
        }
        break;
    case IrDestKind::Predicate:
        for (unsigned c = 0; c < 4; ++c) {
            if (!(mask & (1u << c))) continue;
            const uint32_t lanes = WriteLanes(op, c);
            uint32_t bits = 0;
            for (unsigned l = 0; l < kShaderLanes; ++l) bits |= (r.c[c][l] != 0.0f ? 1u : 0u) << l;
            predicate_[c] = (predicate_[c] & ~lanes) | (bits & lanes);
        }
        break;
    case IrDestKind::None:
        break;
    }
}

// The scalar a "replicate swizzle" source gives: the last swizzled
// component (the one rcp / rsq / exp / log use in vs_1_1 when no swizzle is
// written, and any component of a replicate swizzle).

uint32_t Interpreter::Condition(const IrOp& op, unsigned first) const {
    const IrSource& s = op.src[first];
    if (s.kind == IrSourceKind::BoolConstant) {
        bool b = BoolValue(s.index);
        if (s.modifier == D3DSPSM_NOT) b = !b;
        return b ? kAllLanes : 0;
    }
    if (s.kind == IrSourceKind::Predicate) return PredicateLanes(s);
    return 0;
}

// Lanes that leave the innermost block of kind stopAt (break: Loop; ret:
// Call) stay off in every block opened inside it.
void Interpreter::LeaveLanes(uint32_t lanes, Frame::Kind stopAt) {
    for (size_t k = stack_.size(); k-- > 0;) {
        Frame& f = stack_[k];
        if (f.kind == stopAt) {
            if (stopAt == Frame::Loop) f.broken |= lanes;
            return;
        }
        f.prev &= ~lanes;
    }
}

// Ops that compute each written component c of the result from component
// c of their sources only, and write no other component of r (nrm reads
// x, y, z first, then writes).
static bool IsComponentwise(unsigned opcode) {
    switch (opcode) {
    case D3DSIO_ADD: case D3DSIO_SUB: case D3DSIO_MUL: case D3DSIO_MAD: case D3DSIO_LRP: case D3DSIO_MIN:
    case D3DSIO_MAX: case D3DSIO_SLT: case D3DSIO_SGE: case D3DSIO_SGN: case D3DSIO_ABS: case D3DSIO_FRC:
    case D3DSIO_CMP: case D3DSIO_CND: case D3DSIO_NRM:
        return true;
    default:
        return false;
    }
}

// Whether op may compute straight into its destination register instead of
// a result that Write copies: a componentwise op (a source that is the
// destination itself is read at component c before c is written; swizzled
// sources are copies) writing every lane with no result modifier.
inline bool Interpreter::WritesInPlace(const IrOp& op) const {
    const IrDest& d = op.dst;
    return d.kind == IrDestKind::Lane && !d.relativeLoop && !op.predicated && !d.shift && !d.saturate && !p_.ps1x &&
           exec_ == kAllLanes && d.index < p_.laneRegisters && IsComponentwise(op.opcode);
}

static bool IsTextureOp(unsigned opcode) {
    switch (opcode) {
    case D3DSIO_TEX: case D3DSIO_TEXLDL: case D3DSIO_TEXLDD: case D3DSIO_TEXCOORD: case D3DSIO_TEXKILL:
    case D3DSIO_TEXDEPTH: case D3DSIO_TEXBEM: case D3DSIO_TEXBEML: case D3DSIO_TEXREG2AR: case D3DSIO_TEXREG2GB:
    case D3DSIO_TEXREG2RGB: case D3DSIO_TEXM3x2PAD: case D3DSIO_TEXM3x3PAD: case D3DSIO_TEXDP3:
    case D3DSIO_TEXDP3TEX: case D3DSIO_TEXM3x2TEX: case D3DSIO_TEXM3x2DEPTH: case D3DSIO_TEXM3x3TEX:
    case D3DSIO_TEXM3x3SPEC: case D3DSIO_TEXM3x3VSPEC: case D3DSIO_TEXM3x3:
        return true;
    default:
        return false;
    }
}

void Interpreter::Run() {
    const std::vector<IrOp>& ops = p_.ops;
    exec_ = batch_->laneMask & kAllLanes;
    stack_.clear();
    LaneVec4* const sources = sources_;
    LaneVec4* const results = results_;
    uint32_t pc = 0;
    const uint32_t count = uint32_t(ops.size());
    while (pc < count) {
        const IrOp& op = ops[pc];
        switch (op.opcode) {
        case D3DSIO_IF: case D3DSIO_IFC: {
            uint32_t cond;
            if (op.opcode == D3DSIO_IF) {
                cond = Condition(op, 0);
            } else {
                const LaneVec4& a = *Load(op.src[0], sources[0]);
                const LaneVec4& b = *Load(op.src[1], sources[1]);
                cond = 0;
                for (unsigned l = 0; l < kShaderLanes; ++l)
                    cond |= (sm::Compare(op.controls, a.c[0][l], b.c[0][l]) ? 1u : 0u) << l;
            }
            Frame f;
            f.kind = Frame::If;
            f.prev = exec_;
            f.cond = cond;
            stack_.push_back(f);
            exec_ &= cond;
            if (!exec_) {
                pc = op.target;  // run the else (or endif) itself
                continue;
            }
            break;
        }
        case D3DSIO_ELSE: {
            if (stack_.empty()) return;
            const Frame& f = stack_.back();
            exec_ = f.prev & ~f.cond;
            if (!exec_) {
                pc = op.target;
                continue;
            }
            break;
        }
        case D3DSIO_ENDIF:
            if (stack_.empty()) return;
            exec_ = stack_.back().prev;
            stack_.pop_back();
            break;
        case D3DSIO_REP: case D3DSIO_LOOP: {
            const bool loop = op.opcode == D3DSIO_LOOP;
            const int* i = IntValue(op.src[loop ? 1 : 0].index);
            const int iterations = std::min(255, std::max(0, i[0]));
            if (iterations == 0 || !exec_) {
                pc = op.target + 1;
                continue;
            }
            Frame f;
            f.kind = Frame::Loop;
            f.prev = exec_;
            f.count = iterations;
            // aL's start and step are small in D3D9 (i#.y, i#.z); clamped so
            // that 255 steps cannot overflow.
            f.step = loop ? std::min(4096, std::max(-4096, i[2])) : 0;
            f.savedLoop = aL_;
            f.start = pc + 1;
            f.end = op.target;
            stack_.push_back(f);
            if (loop) aL_ = std::min(4096, std::max(-4096, i[1]));
            break;
        }
        case D3DSIO_ENDREP: case D3DSIO_ENDLOOP: {
            if (stack_.empty() || stack_.back().kind != Frame::Loop) return;
            Frame& f = stack_.back();
            ++f.iteration;
            aL_ += f.step;
            const uint32_t active = f.prev & ~f.broken;
            if (f.iteration < f.count && active) {
                exec_ = active;
                pc = f.start;
                continue;
            }
            exec_ = f.prev;
            aL_ = f.savedLoop;
            stack_.pop_back();
            break;
        }
        case D3DSIO_BREAK: case D3DSIO_BREAKC: case D3DSIO_BREAKP: {
            uint32_t leaving = exec_;
            if (op.opcode == D3DSIO_BREAKP) {
                leaving &= PredicateLanes(op.src[0]);
            } else if (op.opcode == D3DSIO_BREAKC) {
                const LaneVec4& a = *Load(op.src[0], sources[0]);
                const LaneVec4& b = *Load(op.src[1], sources[1]);
                uint32_t cond = 0;
                for (unsigned l = 0; l < kShaderLanes; ++l)
                    cond |= (sm::Compare(op.controls, a.c[0][l], b.c[0][l]) ? 1u : 0u) << l;
                leaving &= cond;
            }
            if (!leaving) break;
            LeaveLanes(leaving, Frame::Loop);
            exec_ &= ~leaving;
            if (!exec_) {
                // Nobody is left in this iteration: go to the loop's end.
                while (!stack_.empty() && stack_.back().kind != Frame::Loop) stack_.pop_back();
                if (stack_.empty()) return;
                pc = stack_.back().end;
                continue;
            }
            break;
        }
        case D3DSIO_CALL: case D3DSIO_CALLNZ: {
            const uint32_t lanes = op.opcode == D3DSIO_CALL ? exec_ : exec_ & Condition(op, 1);
            if (!lanes || callDepth_ >= kMaxCallDepth) break;
            Frame f;
            f.kind = Frame::Call;
            f.prev = exec_;
            f.start = pc + 1;
            stack_.push_back(f);
            ++callDepth_;
            exec_ = lanes;
            pc = op.target + 1;
            continue;
        }
        case D3DSIO_RET: case D3DSIO_LABEL: {
            // ret (or running into the next label) ends the subroutine, or
            // the program at the top level.
            if (!stack_.empty() && stack_.back().kind == Frame::Call) {
                exec_ = stack_.back().prev;
                pc = stack_.back().start;
                stack_.pop_back();
                --callDepth_;
                continue;
            }
            bool inCall = false;
            for (const Frame& f : stack_) inCall |= f.kind == Frame::Call;
            if (!inCall && (stack_.empty() || op.opcode == D3DSIO_LABEL)) {
                pc = count;  // the end of the program
                continue;
            }
            // A ret inside a block: these lanes are done with the subroutine.
            LeaveLanes(exec_, Frame::Call);
            exec_ = 0;
            break;
        }
        case D3DSIO_PHASE:
            if (p_.ps14) {
                const unsigned base = p_.layout.base[unsigned(LaneFile::Temp)];
                for (unsigned t = 0; t < p_.layout.count[unsigned(LaneFile::Temp)]; ++t)
                    Broadcast(0.0f, lanes_[base + t].c[3]);
            }
            break;
        case D3DSIO_NOP: case D3DSIO_DCL: case D3DSIO_DEF: case D3DSIO_DEFI: case D3DSIO_DEFB:
            break;
        default: {
            if (!exec_) break;
            // A co-issued pair reads all its sources before either writes.
            const bool pair = pc + 1 < count && ops[pc + 1].coissue;
            if (!pair && WritesInPlace(op)) {
                Sources s = {{&sources[0], &sources[1], &sources[2], &sources[3], &sources[4]}};
                for (unsigned i = 0; i < op.sourceCount && i < 5; ++i) s.p[i] = Load(op.src[i], sources[i]);
                unsigned mask;
                Arithmetic(op, s, lanes_[op.dst.index], &mask);
                ++pc;
                continue;
            }
            const unsigned n = pair ? 2 : 1;
            unsigned masks[2] = {0, 0};
            bool writes[2] = {false, false};
            for (unsigned k = 0; k < n; ++k) {
                const IrOp& o = ops[pc + k];
                // Sources an op lacks point at the scratch registers, as before.
                // Sources an op lacks point at the scratch registers, as before.
                Sources s = {{&sources[0], &sources[1], &sources[2], &sources[3], &sources[4]}};
                for (unsigned i = 0; i < o.sourceCount && i < 5; ++i) s.p[i] = Load(o.src[i], sources[i]);
                writes[k] = IsTextureOp(o.opcode) ? Texture(o, s, results[k], &masks[k])
                                                  : Arithmetic(o, s, results[k], &masks[k]);
            }
            for (unsigned k = 0; k < n; ++k) {
                if (writes[k]) Write(ops[pc + k], results[k], masks[k]);
            }
            pc += n;
            continue;
        }
        }
        ++pc;
    }
}


}  // namespace shader_engine

void RunShaderProgram(const ShaderProgramData& p, const ShaderConstants& constants,
                      const SamplerSetup* const* samplers, ShaderBatch* batch) {
    // The thread's lane file, flow-control stack and scratch registers, in
    // one thread_local (each access to one in a shared library is a call).
    // The scratch registers are zeroed once per thread (a source an op
    // lacks reads what an earlier op left there, never uninitialized
    // memory).
    struct ThreadState {
        std::vector<LaneVec4> lanes;
        std::vector<shader_engine::Frame> stack;
        LaneVec4 sources[5] = {};
        LaneVec4 results[2] = {};
    };
    thread_local ThreadState state;
    ThreadState& thread = state;
    std::vector<LaneVec4>& lanes = thread.lanes;
    if (lanes.size() < p.laneRegisters) lanes.resize(p.laneRegisters);
    // Registers read before they are written read 0 (only those are
    // cleared, shader_lane_init.cpp; every one without inputs, and in a
    // partial batch, whose absent lanes then read 0 too, as they always did).
    if (p.zeroAllLanes || !batch->inputs || (batch->laneMask & shader_engine::kAllLanes) != shader_engine::kAllLanes) {
        if (p.laneRegisters) std::memset(lanes.data(), 0, sizeof(LaneVec4) * p.laneRegisters);
    } else {
        for (const uint16_t slot : p.zeroSlots) std::memset(&lanes[slot], 0, sizeof(LaneVec4));
    }
    const ShaderInterface& face = p.io;
    for (size_t i = 0; i < p.inputSlots.size() && batch->inputs; ++i) {
        const unsigned mask = p.inputSlots[i].mask;
        for (const uint16_t slot : {p.inputSlots[i].slot, p.inputCopies[i].slot}) {
            if (slot >= p.laneRegisters) continue;
            if (mask == 0xF) {
                lanes[slot] = batch->inputs[i];
                continue;
            }
            // A packed semantic fills its own components of the register.
            for (unsigned c = 0; c < 4; ++c) {
                if (mask & (1u << c)) std::memcpy(lanes[slot].c[c], batch->inputs[i].c[c], sizeof lanes[slot].c[c]);
            }
        }
    }
    if (face.version.pixel) {
        if (p.positionSlot >= 0) {
            LaneVec4& pos = lanes[size_t(p.positionSlot)];
            std::memcpy(pos.c[0], batch->position[0], sizeof pos.c[0]);
            std::memcpy(pos.c[1], batch->position[1], sizeof pos.c[1]);
        }
        if (p.faceSlot >= 0) {
            for (unsigned c = 0; c < 4; ++c) std::memcpy(lanes[size_t(p.faceSlot)].c[c], batch->face, sizeof batch->face);
        }
        if (p.depthSlot >= 0) std::memcpy(lanes[size_t(p.depthSlot)].c[0], batch->depth, sizeof batch->depth);
    }

    shader_engine::Interpreter interpreter(p, constants, samplers, batch, lanes.data(), thread.stack, thread.sources,
                                           thread.results);
    interpreter.Run();
    batch->killed = interpreter.Killed();

    if (face.version.pixel) {
        for (unsigned t = 0; t < 4; ++t) {
            if (p.colorSlot[t] >= 0) batch->color[t] = lanes[size_t(p.colorSlot[t])];
        }
        if (face.writesDepth && p.depthSlot >= 0)
            std::memcpy(batch->depth, lanes[size_t(p.depthSlot)].c[0], sizeof batch->depth);
    } else if (batch->outputs) {
        for (size_t i = 0; i < p.outputSlots.size(); ++i) {
            if (p.outputSlots[i].slot < p.laneRegisters) batch->outputs[i] = lanes[p.outputSlots[i].slot];
            else batch->outputs[i] = LaneVec4{};
        }
    }
}

}  // namespace soft9
