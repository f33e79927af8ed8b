#include "core/shader/shader_ir.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>

namespace soft9 {

namespace {

bool Fail(std::string* error, const std::string& what) {
    if (error) *error = what;
    return false;
}

// The lane file a register type lives in, for this version; false for the
// uniform and special registers (constants, a0, aL, p0, samplers, labels).
bool LaneFileOf(D3DSHADER_PARAM_REGISTER_TYPE type, const ShaderVersion& v, LaneFile* file) {
    switch (type) {
    case D3DSPR_TEMP: *file = LaneFile::Temp; return true;
    case D3DSPR_INPUT: *file = LaneFile::Input; return true;
    case D3DSPR_TEXTURE:  // == D3DSPR_ADDR
        if (!v.pixel) return false;
        *file = LaneFile::Texture;
        return true;
    case D3DSPR_RASTOUT:
        if (v.pixel || v.major >= 3) return false;
        *file = LaneFile::RastOut;
        return true;
    case D3DSPR_ATTROUT:
        if (v.pixel || v.major >= 3) return false;
        *file = LaneFile::AttrOut;
        return true;
    case D3DSPR_TEXCRDOUT:  // == D3DSPR_OUTPUT
        if (v.pixel) return false;
        *file = v.major >= 3 ? LaneFile::Output : LaneFile::TexCrdOut;
        return true;
    case D3DSPR_COLOROUT:
        if (!v.pixel) return false;
        *file = LaneFile::ColorOut;
        return true;
    case D3DSPR_DEPTHOUT:
        if (!v.pixel) return false;
        *file = LaneFile::DepthOut;
        return true;
    case D3DSPR_MISCTYPE:
        if (!v.pixel) return false;
        *file = LaneFile::Misc;
        return true;
    default:
        return false;
    }
}

// The most registers of each lane file any version has (the validator
// enforces the exact per-version counts; these bound the engine's arrays).
unsigned MaxRegisters(LaneFile file, const ShaderVersion& v) {
    switch (file) {
    case LaneFile::Temp: return 32;
    case LaneFile::Input: return v.pixel ? (v.major >= 3 ? 10 : 2) : 16;
    case LaneFile::Texture: return v.pixel ? 8 : 0;
    case LaneFile::TexCoordIn: return v.pixel && v.major < 3 ? 8 : 0;
    case LaneFile::Output: return !v.pixel && v.major >= 3 ? 12 : 0;
    case LaneFile::RastOut: return !v.pixel && v.major < 3 ? 3 : 0;
    case LaneFile::AttrOut: return !v.pixel && v.major < 3 ? 2 : 0;
    case LaneFile::TexCrdOut: return !v.pixel && v.major < 3 ? 8 : 0;
    case LaneFile::ColorOut: return v.pixel ? 4 : 0;
    case LaneFile::DepthOut: return v.pixel ? 1 : 0;
    case LaneFile::Misc: return v.pixel ? 2 : 0;
    default: return 0;
    }
}

void Use(unsigned counts[kLaneFileCount], LaneFile file, unsigned number) {
    unsigned& c = counts[unsigned(file)];
    if (number + 1 > c) c = number + 1;
}

bool NoteParameter(const ShaderParameter& p, const ShaderVersion& v, unsigned counts[kLaneFileCount],
                   unsigned extraRows, std::string* error) {
    LaneFile file;
    if (!LaneFileOf(p.Type(), v, &file)) return true;
    const unsigned max = MaxRegisters(file, v);
    if (p.Relative()) {
        if (max) Use(counts, file, max - 1);
        return true;
    }
    const unsigned last = p.Number() + extraRows;
    if (last >= max) {
        char message[96];
        std::snprintf(message, sizeof message, "register type %u number %u is out of range", unsigned(p.Type()),
                      last);
        return Fail(error, message);
    }
    Use(counts, file, last);
    return true;
}

// Matrix ops read src1 and the registers after it.
unsigned MatrixRows(unsigned opcode) {
    switch (opcode) {
    case D3DSIO_M4x4: case D3DSIO_M3x4: return 4;
    case D3DSIO_M4x3: case D3DSIO_M3x3: return 3;
    case D3DSIO_M3x2: return 2;
    default: return 0;
    }
}

bool BuildLayout(const ParsedShader& shader, LaneLayout* layout, std::string* error) {
    const ShaderVersion& v = shader.version;
    unsigned counts[kLaneFileCount] = {};
    for (const ShaderInstruction& in : shader.instructions) {
        if (in.opcode == D3DSIO_DEF || in.opcode == D3DSIO_DEFI || in.opcode == D3DSIO_DEFB) continue;
        if (in.hasDestination && !NoteParameter(in.destination, v, counts, 0, error)) return false;
        const unsigned rows = MatrixRows(in.opcode);
        for (size_t s = 0; s < in.sources.size(); ++s) {
            if (!NoteParameter(in.sources[s], v, counts, s == 1 && rows ? rows - 1 : 0, error)) return false;
        }
    }
    if (v.pixel) {
        if (v.major < 2 && counts[unsigned(LaneFile::Temp)] < 1) counts[unsigned(LaneFile::Temp)] = 1;  // r0 is oC0
        counts[unsigned(LaneFile::DepthOut)] = 1;  // holds the interpolated depth
        if (v.major < 3) counts[unsigned(LaneFile::TexCoordIn)] = counts[unsigned(LaneFile::Texture)];
    }
    unsigned base = 0;
    for (unsigned f = 0; f < kLaneFileCount; ++f) {
        layout->base[f] = uint16_t(base);
        layout->count[f] = uint16_t(counts[f]);
        base += counts[f];
    }
    layout->total = base;
    return true;
}

// The constant number a CONST / CONST2..4 register names.
unsigned ConstantNumber(const ShaderParameter& p) {
    switch (p.Type()) {
    case D3DSPR_CONST2: return p.Number() + 2048;
    case D3DSPR_CONST3: return p.Number() + 4096;
    case D3DSPR_CONST4: return p.Number() + 6144;
    default: return p.Number();
    }
}

bool IsConstantType(D3DSHADER_PARAM_REGISTER_TYPE t) {
    return t == D3DSPR_CONST || t == D3DSPR_CONST2 || t == D3DSPR_CONST3 || t == D3DSPR_CONST4;
}

class Translator {
public:
    Translator(const ParsedShader& shader, ShaderProgramData* out, std::string* error)
        : shader_(shader), v_(shader.version), out_(out), error_(error) {}

    bool Run();

private:
    bool Source(const ShaderParameter& p, unsigned row, IrSource* s);
    bool Dest(const ShaderParameter& p, IrDest* d);
    bool Relative(const ShaderParameter& p, IrRelative* kind, uint8_t* component);
    bool Definition(const ShaderInstruction& in);
    bool Instruction(const ShaderInstruction& in);
    bool TextureOpSlots(const ShaderInstruction& in, IrOp* op);
    bool ResolveFlow();
    bool CheckCallGraph();

    const ParsedShader& shader_;
    const ShaderVersion& v_;
    ShaderProgramData* out_;
    std::string* error_;
    std::vector<int> labels_;  // label number -> op index
};

bool Translator::Relative(const ShaderParameter& p, IrRelative* kind, uint8_t* component) {
    *kind = IrRelative::None;
    *component = 0;
    if (!p.Relative()) return true;
    if (v_.major < 2) {  // vs_1_1: c[a0.x + n]
        *kind = IrRelative::Address;
        return true;
    }
    const ShaderParameter rel{p.relativeToken, 0};
    *component = uint8_t(rel.SwizzleComponent(0));
    if (rel.Type() == D3DSPR_ADDR && !v_.pixel) {
        *kind = IrRelative::Address;
    } else if (rel.Type() == D3DSPR_LOOP) {
        *kind = IrRelative::Loop;
    } else {
        return Fail(error_, "relative addressing through a register that is not a0 or aL");
    }
    return true;
}

bool Translator::Source(const ShaderParameter& p, unsigned row, IrSource* s) {
    *s = IrSource{};
    for (unsigned c = 0; c < 4; ++c) s->swizzle[c] = uint8_t(p.SwizzleComponent(c));
    s->modifier = p.SourceModifier();
    s->number = uint16_t(p.Number());
    if (!Relative(p, &s->relative, &s->relativeComponent)) return false;
    const D3DSHADER_PARAM_REGISTER_TYPE type = p.Type();
    LaneFile file;
    if (LaneFileOf(type, v_, &file)) {
        // Outputs are not readable: they read 0 rather than fail.
        if (file == LaneFile::RastOut || file == LaneFile::AttrOut || file == LaneFile::TexCrdOut ||
            file == LaneFile::Output || file == LaneFile::ColorOut || file == LaneFile::DepthOut) {
            s->kind = IrSourceKind::Zero;
            return true;
        }
        s->kind = IrSourceKind::Lane;
        if (s->relative != IrRelative::None) {
            s->base = out_->layout.base[unsigned(file)];
            s->limit = out_->layout.count[unsigned(file)];
            s->index = uint16_t(p.Number() + row);
            return true;
        }
        const int slot = out_->layout.Slot(file, p.Number() + row);
        if (slot < 0) return Fail(error_, "a register beyond the lane file");
        s->index = uint16_t(slot);
        return true;
    }
    if (IsConstantType(type)) {
        const unsigned n = ConstantNumber(p) + row;
        if (n >= kMaxFloatConstants) return Fail(error_, "a constant number out of range");
        s->kind = s->relative != IrRelative::None ? IrSourceKind::ConstantRelative : IrSourceKind::Constant;
        s->index = uint16_t(n);
        return true;
    }
    switch (type) {
    case D3DSPR_CONSTINT:
        if (p.Number() >= 16) return Fail(error_, "an integer constant out of range");
        s->kind = IrSourceKind::IntConstant;
        s->index = uint16_t(p.Number());
        return true;
    case D3DSPR_CONSTBOOL:
        if (p.Number() >= 16) return Fail(error_, "a boolean constant out of range");
        s->kind = IrSourceKind::BoolConstant;
        s->index = uint16_t(p.Number());
        return true;
    case D3DSPR_PREDICATE:
        s->kind = IrSourceKind::Predicate;
        return true;
    default:
        // Samplers, labels, aL as an operand of loop: only the number matters.
        s->kind = IrSourceKind::Zero;
        return true;
    }
}

bool Translator::Dest(const ShaderParameter& p, IrDest* d) {
    *d = IrDest{};
    d->mask = uint8_t(p.WriteMask());
    d->saturate = (p.ResultModifier() & (D3DSPDM_SATURATE >> D3DSP_DSTMOD_SHIFT)) != 0;
    d->shift = v_.pixel && v_.major < 2 ? int8_t(p.Shift()) : 0;
    d->number = uint16_t(p.Number());
    const D3DSHADER_PARAM_REGISTER_TYPE type = p.Type();
    if (!v_.pixel && type == D3DSPR_ADDR) {
        d->kind = IrDestKind::Address;
        return true;
    }
    if (type == D3DSPR_PREDICATE) {
        d->kind = IrDestKind::Predicate;
        return true;
    }
    LaneFile file;
    if (!LaneFileOf(type, v_, &file)) return true;  // not writable: dropped
    if (p.Relative()) {
        IrRelative kind;
        uint8_t component;
        if (!Relative(p, &kind, &component)) return false;
        if (kind != IrRelative::Loop) return Fail(error_, "a relative destination not indexed by aL");
        d->kind = IrDestKind::Lane;
        d->relativeLoop = true;
        d->base = out_->layout.base[unsigned(file)];
        d->limit = out_->layout.count[unsigned(file)];
        d->index = uint16_t(p.Number());
        return true;
    }
    const int slot = out_->layout.Slot(file, p.Number());
    if (slot < 0) return Fail(error_, "a destination beyond the lane file");
    d->kind = IrDestKind::Lane;
    d->index = uint16_t(slot);
    return true;
}

bool Translator::Definition(const ShaderInstruction& in) {
    const ShaderParameter& p = in.destination;
    if (in.opcode == D3DSIO_DEF) {
        if (!IsConstantType(p.Type())) return Fail(error_, "def of a register that is not a constant");
        const unsigned n = ConstantNumber(p);
        if (n >= kMaxFloatConstants) return Fail(error_, "def of a constant out of range");
        std::array<float, 4> value;
        std::memcpy(value.data(), in.immediate, sizeof value);
        if (out_->floatDefSlot.size() <= n) out_->floatDefSlot.resize(n + 1, -1);
        if (out_->floatDefSlot[n] < 0) {
            out_->floatDefSlot[n] = int16_t(out_->defFloatValue.size());
            out_->defFloatIndex.push_back(uint16_t(n));
            out_->defFloatValue.push_back(value);
        } else {
            out_->defFloatValue[size_t(out_->floatDefSlot[n])] = value;
        }
        return true;
    }
    const unsigned n = p.Number();
    if (n >= 16) return Fail(error_, "defi / defb of a register out of range");
    if (in.opcode == D3DSIO_DEFI) {
        if (p.Type() != D3DSPR_CONSTINT) return Fail(error_, "defi of a register that is not i#");
        out_->intDefined[n] = true;
        for (int c = 0; c < 4; ++c) out_->intValue[n][c] = int32_t(in.immediate[c]);
    } else {
        if (p.Type() != D3DSPR_CONSTBOOL) return Fail(error_, "defb of a register that is not b#");
        out_->boolDefined[n] = true;
        out_->boolValue[n] = in.immediate[0] != 0;
    }
    return true;
}

// ps_1_x texture-addressing ops name texture coordinate sets and earlier
// "pad" registers by number.
bool Translator::TextureOpSlots(const ShaderInstruction& in, IrOp* op) {
    if (!v_.pixel) return true;
    const unsigned m = in.destination.Number();
    op->stage = uint8_t(m & 15);
    unsigned pads = 0;
    switch (in.opcode) {
    case D3DSIO_TEXM3x2TEX: case D3DSIO_TEXM3x2DEPTH: pads = 1; break;
    case D3DSIO_TEXM3x3TEX: case D3DSIO_TEXM3x3SPEC: case D3DSIO_TEXM3x3VSPEC: case D3DSIO_TEXM3x3: pads = 2; break;
    default: break;
    }
    if (m < pads) return Fail(error_, "a texm3x* op without its pad registers");
    const unsigned first = m - pads;
    const LaneLayout& layout = out_->layout;
    for (unsigned k = 0; k < 3; ++k) {
        const int slot = layout.Slot(LaneFile::TexCoordIn, first + k);
        op->texcoordSlot[k] = uint16_t(slot >= 0 ? slot : 0xFFFF);
    }
    for (unsigned k = 0; k < pads; ++k) {
        const int slot = layout.Slot(LaneFile::Texture, first + k);
        if (slot < 0) return Fail(error_, "a pad register beyond the lane file");
        op->padSlot[k] = uint16_t(slot);
    }
    return true;
}

bool Translator::Instruction(const ShaderInstruction& in) {
    switch (in.opcode) {
    case D3DSIO_NOP: case D3DSIO_DCL: return true;
    case D3DSIO_DEF: case D3DSIO_DEFI: case D3DSIO_DEFB: return Definition(in);
    default: break;
    }
    IrOp op;
    op.opcode = uint16_t(in.opcode);
    op.controls = uint8_t(in.Controls());
    op.coissue = in.coissue && v_.pixel && v_.major < 2;
    if (in.predicated) {
        op.predicated = true;
        op.predicateNot = in.predicate.SourceModifier() == D3DSPSM_NOT;
        for (unsigned c = 0; c < 4; ++c) op.predicateSwizzle[c] = uint8_t(in.predicate.SwizzleComponent(c));
    }
    if (in.hasDestination && !Dest(in.destination, &op.dst)) return false;
    const unsigned rows = MatrixRows(in.opcode);
    if (rows) {
        if (in.sources.size() != 2) return Fail(error_, "a matrix op without two sources");
        if (!Source(in.sources[0], 0, &op.src[0])) return false;
        for (unsigned r = 0; r < rows; ++r) {
            if (!Source(in.sources[1], r, &op.src[1 + r])) return false;
        }
        op.sourceCount = uint8_t(1 + rows);
    } else {
        if (in.sources.size() > 4) return Fail(error_, "more than four sources");
        for (size_t s = 0; s < in.sources.size(); ++s) {
            if (!Source(in.sources[s], 0, &op.src[s])) return false;
        }
        op.sourceCount = uint8_t(in.sources.size());
    }
    switch (in.opcode) {
    case D3DSIO_TEX:
        if (v_.pixel && v_.major >= 2) {
            if (in.sources.size() < 2) return Fail(error_, "texld without a sampler");
            op.stage = uint8_t(in.sources[1].Number() & 15);
        } else if (!TextureOpSlots(in, &op)) {
            return false;
        }
        break;
    case D3DSIO_TEXLDL:
    case D3DSIO_TEXLDD:
        if (in.sources.size() < 2) return Fail(error_, "a texture op without a sampler");
        op.stage = uint8_t(in.sources[1].Number() & 15);
        break;
    case D3DSIO_TEXCOORD: case D3DSIO_TEXKILL: case D3DSIO_TEXBEM: case D3DSIO_TEXBEML: case D3DSIO_TEXREG2AR:
    case D3DSIO_TEXREG2GB: case D3DSIO_TEXREG2RGB: case D3DSIO_TEXM3x2PAD: case D3DSIO_TEXM3x2TEX:
    case D3DSIO_TEXM3x3PAD: case D3DSIO_TEXM3x3TEX: case D3DSIO_TEXM3x3SPEC: case D3DSIO_TEXM3x3VSPEC:
    case D3DSIO_TEXM3x2DEPTH: case D3DSIO_TEXDP3: case D3DSIO_TEXDP3TEX: case D3DSIO_TEXM3x3: case D3DSIO_TEXDEPTH:
    case D3DSIO_BEM:
        if (!in.hasDestination) return Fail(error_, "a texture op without a destination");
        if (!TextureOpSlots(in, &op)) return false;
        if (in.opcode == D3DSIO_TEXKILL || in.opcode == D3DSIO_TEXDEPTH) {
            // These read the register they name: src[0] is it (for t# in
            // ps_1_x, the texture coordinate set as it came in).
            if (op.dst.kind != IrDestKind::Lane || op.dst.relativeLoop) return Fail(error_, "texkill of a register it cannot read");
            IrSource read;
            read.kind = IrSourceKind::Lane;
            read.index = op.dst.index;
            read.number = op.dst.number;
            if (v_.pixel && v_.major < 2 && in.destination.Type() == D3DSPR_TEXTURE) {
                if (op.texcoordSlot[0] == 0xFFFF) return Fail(error_, "texkill of a missing texture coordinate");
                read.index = op.texcoordSlot[0];
            }
            op.src[0] = read;
            op.sourceCount = 1;
            op.dst.kind = IrDestKind::None;  // nothing is written
        }
        break;
    case D3DSIO_LABEL: {
        if (in.sources.empty()) return Fail(error_, "label without a register");
        const unsigned n = in.sources[0].Number();
        if (n >= 2048) return Fail(error_, "label number out of range");
        if (labels_.size() <= n) labels_.resize(n + 1, -1);
        if (labels_[n] >= 0) return Fail(error_, "a label defined twice");
        labels_[n] = int(out_->ops.size());
        break;
    }
    default:
        break;
    }
    out_->ops.push_back(op);
    return true;
}

// Matches if / else / endif, loop / endloop, rep / endrep; points breaks at
// their loop's end and calls at their labels.
bool Translator::ResolveFlow() {
    std::vector<uint32_t> stack;
    std::vector<IrOp>& ops = out_->ops;
    for (uint32_t i = 0; i < ops.size(); ++i) {
        IrOp& op = ops[i];
        switch (op.opcode) {
        case D3DSIO_IF: case D3DSIO_IFC: case D3DSIO_LOOP: case D3DSIO_REP:
            stack.push_back(i);
            break;
        case D3DSIO_ELSE:
            if (stack.empty() || (ops[stack.back()].opcode != D3DSIO_IF && ops[stack.back()].opcode != D3DSIO_IFC))
                return Fail(error_, "else without if");
            ops[stack.back()].target = i;
            stack.back() = i;  // endif then points the else at itself
            break;
        case D3DSIO_ENDIF: {
            if (stack.empty()) return Fail(error_, "endif without if");
            IrOp& open = ops[stack.back()];
            if (open.opcode != D3DSIO_IF && open.opcode != D3DSIO_IFC && open.opcode != D3DSIO_ELSE)
                return Fail(error_, "endif closes a loop");
            open.target = i;
            stack.pop_back();
            break;
        }
        case D3DSIO_ENDLOOP: case D3DSIO_ENDREP: {
            const uint16_t want = op.opcode == D3DSIO_ENDLOOP ? D3DSIO_LOOP : D3DSIO_REP;
            if (stack.empty() || ops[stack.back()].opcode != want) return Fail(error_, "a loop end without its loop");
            ops[stack.back()].target = i;
            op.target = stack.back();
            stack.pop_back();
            break;
        }
        case D3DSIO_BREAK: case D3DSIO_BREAKC: case D3DSIO_BREAKP: {
            int loop = -1;
            for (size_t k = stack.size(); k-- > 0;) {
                if (ops[stack[k]].opcode == D3DSIO_LOOP || ops[stack[k]].opcode == D3DSIO_REP) {
                    loop = int(stack[k]);
                    break;
                }
            }
            if (loop < 0) return Fail(error_, "break outside a loop");
            op.target = uint32_t(loop);  // the loop op; its target is the end
            break;
        }
        case D3DSIO_LABEL: case D3DSIO_RET:
            // Labels start subroutines at the top level only.
            if (op.opcode == D3DSIO_LABEL && !stack.empty()) return Fail(error_, "label inside a block");
            break;
        default:
            break;
        }
    }
    if (!stack.empty()) return Fail(error_, "an if or loop without its end");
    for (IrOp& op : ops) {
        if (op.opcode != D3DSIO_CALL && op.opcode != D3DSIO_CALLNZ) continue;
        const unsigned n = op.src[0].number;
        if (n >= labels_.size() || labels_[n] < 0) return Fail(error_, "call of a label that is not defined");
        op.target = uint32_t(labels_[n]);
    }
    return CheckCallGraph();
}

// D3D9 calls nest a few levels deep and never recurse (the validator's
// rule); the engine refuses a recursive or too deeply nested call graph
// rather than run an exponential number of calls.
bool Translator::CheckCallGraph() {
    const std::vector<IrOp>& ops = out_->ops;
    // Function f: the ops after label op f (or from 0 for the main program)
    // up to the next label. callees[f]: the label ops it calls.
    std::vector<uint32_t> starts = {0};
    for (uint32_t i = 0; i < ops.size(); ++i) {
        if (ops[i].opcode == D3DSIO_LABEL) starts.push_back(i);
    }
    std::vector<std::vector<size_t>> callees(starts.size());
    const auto functionOf = [&](uint32_t op) {
        size_t f = 0;
        while (f + 1 < starts.size() && starts[f + 1] <= op) ++f;
        return f;
    };
    for (uint32_t i = 0; i < ops.size(); ++i) {
        if (ops[i].opcode == D3DSIO_CALL || ops[i].opcode == D3DSIO_CALLNZ)
            callees[functionOf(i)].push_back(functionOf(ops[i].target));
    }
    // Depth-first: 0 unvisited, 1 on the path, 2 done (with its depth).
    std::vector<uint8_t> state(starts.size(), 0);
    std::vector<unsigned> depth(starts.size(), 0);
    bool ok = true;
    const std::function<unsigned(size_t)> visit = [&](size_t f) -> unsigned {
        if (state[f] == 1) {
            ok = false;
            return 0;
        }
        if (state[f] == 2) return depth[f];
        state[f] = 1;
        unsigned d = 0;
        for (size_t callee : callees[f]) d = std::max(d, 1 + visit(callee));
        state[f] = 2;
        depth[f] = d;
        return d;
    };
    const unsigned mainDepth = visit(0);
    if (!ok) return Fail(error_, "a subroutine calls itself");
    if (mainDepth > kMaxShaderCallDepth) return Fail(error_, "calls nest deeper than the engine runs");
    out_->maxCallDepth = mainDepth;
    return true;
}

bool Translator::Run() {
    if (!BuildLayout(shader_, &out_->layout, error_)) return false;
    out_->laneRegisters = out_->layout.total;
    out_->ps1x = v_.pixel && v_.major < 2;
    out_->ps14 = v_.pixel && v_.major == 1 && v_.minor == 4;
    if (!ComputeShaderInterface(shader_, out_, error_)) return false;
    for (const ShaderInstruction& in : shader_.instructions) {
        if (!Instruction(in)) return false;
    }
    // A co-issued op pairs with the one before it.
    for (size_t i = 0; i < out_->ops.size(); ++i) {
        if (out_->ops[i].coissue && (i == 0 || out_->ops[i - 1].coissue)) out_->ops[i].coissue = false;
    }
    if (!ResolveFlow()) return false;
    ComputeLaneInitialization(out_);
    return true;
}

}  // namespace

bool TranslateShader(const ParsedShader& shader, ShaderProgramData* out, std::string* error) {
    Translator translator(shader, out, error);
    return translator.Run();
}

}  // namespace soft9
